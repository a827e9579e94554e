//! `cargo xtask vendor [--check]`: the patched copies of crates in `vendor/` (egui-wgpu,
//! px4-ulog) made again from each crate as published on crates.io and `vendor/NAME.patch`, so a
//! copy is never more than the published crate plus its patch (`vendor/README.md` says what
//! each patch does and what would let it go). With `--check` it only compares, and fails on any
//! difference.

use std::path::Path;
use std::process::Command;

use crate::files::{copy_tree, files_under};
use crate::{root, run, target_dir};

/// The patched crates: each one's name and the version its copy started from.
const CRATES: [(&str, &str); 2] = [("egui-wgpu", "0.37.0"), ("px4-ulog", "0.6.1")];
/// Files of a published crate that its vendored copy leaves out (cargo's packaging records).
const PACKAGING: [&str; 3] = [".cargo_vcs_info.json", "Cargo.lock", "Cargo.toml.orig"];

pub fn vendor(args: &[String]) -> Result<(), String> {
    let check = match args {
        [] => false,
        [flag] if flag == "--check" => true,
        other => {
            return Err(format!(
                "unknown option '{}' for vendor (valid: --check)",
                other.join(" ")
            ));
        }
    };
    CRATES
        .iter()
        .try_for_each(|&(name, version)| vendor_one(name, version, check))
}

fn vendor_one(name: &str, version: &str, check: bool) -> Result<(), String> {
    let work = target_dir().join("vendor");
    std::fs::create_dir_all(&work).map_err(|e| format!("cannot create {}: {e}", work.display()))?;
    let archive = work.join(format!("{name}-{version}.crate"));
    if !archive.exists() {
        let url = format!("https://static.crates.io/crates/{name}/{name}-{version}.crate");
        let mut curl = Command::new("curl");
        curl.args(["--fail", "--silent", "--show-error", "--location", "-o"])
            .arg(&archive)
            .arg(&url);
        run(curl).map_err(|e| format!("{e}\ncannot download {url} (needs curl and crates.io)"))?;
    }
    let fresh = work.join(format!("{name}-{version}"));
    if fresh.exists() {
        std::fs::remove_dir_all(&fresh)
            .map_err(|e| format!("cannot clear {}: {e}", fresh.display()))?;
    }
    let mut untar = Command::new("tar");
    untar.arg("xzf").arg(&archive).arg("-C").arg(&work);
    run(untar)?;
    for file in PACKAGING {
        std::fs::remove_file(fresh.join(file)).ok();
    }
    let patch = root().join(format!("vendor/{name}.patch"));
    // Inside a repository (target/ is one's) `git apply` would patch paths relative to its
    // root and skip the rest: the ceiling makes it treat the folder as no repository's.
    let mut apply = Command::new("git");
    apply
        .arg("apply")
        .arg(&patch)
        .current_dir(&fresh)
        .env("GIT_CEILING_DIRECTORIES", &work);
    run(apply).map_err(|e| {
        format!(
            "{e}\n{} no longer applies to {name} {version}",
            patch.display()
        )
    })?;
    let vendored = root().join("vendor").join(name);
    let differences = compare(&fresh, &vendored)?;
    if check {
        if differences.is_empty() {
            eprintln!(
                "xtask: vendor/{name} is {name} {version} as published, plus vendor/{name}.patch"
            );
            Ok(())
        } else {
            Err(format!(
                "vendor/{name} is not {name} {version} plus vendor/{name}.patch: {} differ \
                 (after changing the copy, write the patch again: see vendor/README.md)",
                differences.join(", ")
            ))
        }
    } else {
        std::fs::remove_dir_all(&vendored).ok();
        copy_tree(&fresh, &vendored)?;
        eprintln!("xtask: vendor/{name} made again from {name} {version} and its patch");
        Ok(())
    }
}

/// The relative paths whose contents differ between two trees (or that only one has).
fn compare(a: &Path, b: &Path) -> Result<Vec<String>, String> {
    let (fa, fb) = (files_under(a)?, files_under(b)?);
    let mut all: Vec<&String> = fa.iter().chain(fb.iter()).collect();
    all.sort();
    all.dedup();
    Ok(all
        .into_iter()
        .filter(|p| std::fs::read(a.join(p)).ok() != std::fs::read(b.join(p)).ok())
        .cloned()
        .collect())
}
