//! The rustc wrapper of every linted build (`RUSTC_WORKSPACE_WRAPPER`): the workspace's crates
//! are compiled by clippy-driver (rustc with clippy's lints), and, in the suite's native build,
//! the library's API docs are written by rustdoc beside that compile.
//!
//! Why rustdoc here and not `cargo doc`: `cargo doc` checks every dependency once more for
//! the metadata rustdoc reads (271 crates, 100 s of a fresh clone's suite), though the build
//! has just made that metadata. The wrapper sees the library's compile with every dependency's
//! `--extern` path, so rustdoc reads the build's own files. It runs at the same time as the
//! compile, its diagnostics are cargo's diagnostics of the library, and with `-D warnings` a
//! broken link or a missing doc fails the build as it fails `cargo doc -D warnings`.
//!
//! The same binary as the tasks: `cargo xtask` copies itself into target/tools (a fixed path,
//! as cargo's fingerprints want) and names the copy as the wrapper; cargo calls it as
//! `WRAPPER /path/to/rustc ARGS…`, which [`invoked`] recognises by that second argument.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

/// The clippy-driver the wrapper runs (set by [`crate::lint_env`]).
pub const CLIPPY_DRIVER: &str = "STEREOFLIGHT_CLIPPY_DRIVER";

/// Where the library's docs go; only the build that sets it writes them.
pub const DOC_DIR: &str = "STEREOFLIGHT_DOC_DIR";

/// The file the wrapper writes into [`DOC_DIR`] once rustdoc has passed, so that the suite
/// knows the docs were written by this build (a library that was already built is not
/// compiled again, and then the suite runs `cargo doc`).
pub const STAMP: &str = "documented-by-the-build";

/// The crate whose docs the suite checks.
const LIBRARY: &str = "stereoflight";

/// When this process is cargo's call of the wrapper, compiles (and documents) and gives the
/// exit code; `None` when it is a task.
pub fn invoked(args: &[OsString]) -> Option<ExitCode> {
    let driver = std::env::var_os(CLIPPY_DRIVER)?;
    let rustc = args.first()?;
    let is_rustc = Path::new(rustc)
        .file_stem()
        .is_some_and(|stem| stem == "rustc");
    if !is_rustc {
        return None;
    }
    Some(compile(Path::new(&driver), Path::new(rustc), &args[1..]))
}

fn compile(driver: &Path, rustc: &Path, args: &[OsString]) -> ExitCode {
    let doc = std::env::var_os(DOC_DIR)
        .map(PathBuf::from)
        .and_then(|dir| rustdoc_args(args, &dir).map(|a| (dir, a)));
    // rustdoc starts first and runs beside the compile; its output is held until the compile
    // is done, so the two never interleave in cargo's reading of the diagnostics.
    let rustdoc = doc.and_then(|(dir, doc_args)| {
        let program = rustc.with_file_name(format!("rustdoc{}", std::env::consts::EXE_SUFFIX));
        Command::new(&program)
            .args(&doc_args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| eprintln!("xtask: cannot start {}: {e}", program.display()))
            .ok()
            .map(|child| (dir, child))
    });
    let compiled = Command::new(driver).arg(rustc).args(args).status();
    let compiled = match compiled {
        Ok(status) => status.code().unwrap_or(1),
        Err(e) => {
            eprintln!("xtask: cannot start {}: {e}", driver.display());
            1
        }
    };
    let documented = match rustdoc {
        None => 0,
        Some((dir, child)) => match child.wait_with_output() {
            Ok(output) => {
                use std::io::Write;
                let _ = std::io::stderr().write_all(&output.stderr);
                let _ = std::io::stderr().write_all(&output.stdout);
                if output.status.success() {
                    let _ = std::fs::write(dir.join(STAMP), "");
                    0
                } else {
                    output.status.code().unwrap_or(1)
                }
            }
            Err(e) => {
                eprintln!("xtask: rustdoc failed to finish: {e}");
                1
            }
        },
    };
    let code = if compiled != 0 { compiled } else { documented };
    ExitCode::from(u8::try_from(code).unwrap_or(1))
}

/// rustdoc's arguments for the library from rustc's, or `None` when this compile is not the
/// library's (a test harness, another crate) or carries an argument not known here (then the
/// suite's `cargo doc` documents it).
fn rustdoc_args(args: &[OsString], doc_dir: &Path) -> Option<Vec<OsString>> {
    // Arguments rustdoc takes as rustc does, each with its value.
    const KEPT: [&str; 14] = [
        "--crate-name",
        "--edition",
        "--crate-type",
        "--cfg",
        "--check-cfg",
        "-L",
        "--extern",
        "--error-format",
        "--cap-lints",
        "-W",
        "-A",
        "-D",
        "-F",
        "--diagnostic-width",
    ];
    // Code generation and output: nothing rustdoc needs.
    const DROPPED: [&str; 6] = ["--emit", "--out-dir", "-C", "--codegen", "-o", "--json"];
    let mut kept = Vec::new();
    let (mut name, mut lib) = (None, false);
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        let text = arg.to_str()?;
        let (flag, inline) = match text.split_once('=') {
            Some((flag, value)) if flag.starts_with("--") => (flag, Some(value)),
            _ => (text, None),
        };
        if text.starts_with('@') {
            // A file of arguments: rustc's, which rustdoc would read too.
            return None;
        }
        if !flag.starts_with('-') {
            // The crate's root file.
            kept.push(arg.clone());
            continue;
        }
        let value = match inline {
            Some(value) => value.to_string(),
            None if KEPT.contains(&flag) || DROPPED.contains(&flag) => {
                args.next()?.to_str()?.to_string()
            }
            // `-Cfoo`, `-Lpath`: a short flag with its value attached.
            None if flag.len() > 2 && !flag.starts_with("--") => {
                let (short, value) = flag.split_at(2);
                if short == "-C" {
                    continue;
                }
                if !KEPT.contains(&short) {
                    return None;
                }
                kept.push(short.into());
                kept.push(value.into());
                continue;
            }
            None => return None,
        };
        match flag {
            "--crate-name" => name = Some(value.clone()),
            "--crate-type" => lib = value == "lib",
            "--json" => {
                // Diagnostics as JSON, as cargo reads them; artifact notices are the compile's.
                let kinds: Vec<&str> = value.split(',').filter(|k| *k != "artifacts").collect();
                if !kinds.is_empty() {
                    kept.push(format!("--json={}", kinds.join(",")).into());
                }
                continue;
            }
            _ => {}
        }
        if DROPPED.contains(&flag) {
            continue;
        }
        if !KEPT.contains(&flag) {
            return None;
        }
        kept.push(flag.into());
        kept.push(value.into());
    }
    if name.as_deref() != Some(LIBRARY) || !lib {
        return None;
    }
    kept.push("-o".into());
    kept.push(doc_dir.as_os_str().to_owned());
    kept.push("-D".into());
    kept.push("warnings".into());
    if let Some(version) = std::env::var_os("CARGO_PKG_VERSION") {
        kept.push("--crate-version".into());
        kept.push(version);
    }
    Some(kept)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(text: &str) -> Vec<OsString> {
        text.split(' ').map(OsString::from).collect()
    }

    #[test]
    fn the_library_compile_becomes_a_rustdoc_call() {
        let rustc = args(
            "--crate-name stereoflight --edition=2024 src/lib.rs --error-format=json \
             --json=diagnostic-rendered-ansi,artifacts,future-incompat --crate-type lib \
             --emit=dep-info,metadata,link -C opt-level=1 -C embed-bitcode=no \
             --cfg feature=\"app\" -C metadata=1 --out-dir /t/deps -C strip=debuginfo \
             -L dependency=/t/deps --extern nalgebra=/t/deps/libnalgebra-1.rmeta",
        );
        let doc = rustdoc_args(&rustc, Path::new("/t/doc")).expect("the library is documented");
        let doc: Vec<&str> = doc.iter().map(|a| a.to_str().unwrap()).collect();
        let expected = "--crate-name stereoflight --edition 2024 src/lib.rs --error-format json \
             --json=diagnostic-rendered-ansi,future-incompat --crate-type lib \
             --cfg feature=\"app\" -L dependency=/t/deps \
             --extern nalgebra=/t/deps/libnalgebra-1.rmeta -o /t/doc -D warnings";
        let expected: Vec<&str> = expected.split_whitespace().collect();
        assert_eq!(&doc[..expected.len()], &expected[..]);
    }

    #[test]
    fn other_compiles_are_not_documented() {
        let harness = args("--crate-name stereoflight --edition=2024 src/lib.rs --test");
        assert!(rustdoc_args(&harness, Path::new("/t/doc")).is_none());
        let other = args("--crate-name static_files src/lib.rs --crate-type lib");
        assert!(rustdoc_args(&other, Path::new("/t/doc")).is_none());
        let binary = args("--crate-name stereoflight src/main.rs --crate-type bin");
        assert!(rustdoc_args(&binary, Path::new("/t/doc")).is_none());
    }
}
