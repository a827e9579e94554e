//! The Python package (python/): its wheel built by maturin from the workspace's core,
//! installed into a virtual environment of its own (target/tools/python) from the wheel file,
//! and its pytest suite run against what was installed, beside SciPy, pandas and Dask.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{root, run, target_dir};

/// The pinned packages the tests run with, from python/requirements-test.txt.
fn requirements() -> Result<Vec<String>, String> {
    let path = root().join("python/requirements-test.txt");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    Ok(text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_string)
        .collect())
}

/// The test venv, made (or made again, when the requirements changed) with them.
pub fn test_venv() -> Result<PathBuf, String> {
    let packages = requirements()?;
    let packages: Vec<&str> = packages.iter().map(String::as_str).collect();
    crate::venv::venv("python", &packages)
}

/// Zig, from PyPI, for maturin to link the release wheel against glibc 2.17 (manylinux2014)
/// whatever the glibc of the machine that builds it: a wheel linked by the system's own
/// linker needs that system's glibc or newer (Debian 12's: manylinux_2_35).
const ZIG: &str = "ziglang==0.17.1";

/// The venv the release wheel is built in: the tests' maturin, and Zig.
fn wheel_venv() -> Result<PathBuf, String> {
    let maturin = requirements()?
        .into_iter()
        .find(|p| p.starts_with("maturin=="))
        .ok_or("python/requirements-test.txt pins no maturin")?;
    crate::venv::venv("python-wheel", &[&maturin, ZIG])
}

/// How portable a wheel is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Linking {
    /// The system's linker: for the machine that builds it (the suite's wheel).
    Here,
    /// Zig's, against glibc 2.17: manylinux2014, for every Linux of the last decade.
    Manylinux2014,
}

/// The widget's assets, which the wheel carries: its front end (python/widget/widget.js with
/// the page's modules it imports, bundled by esbuild from tests/e2e's npm packages into one ES
/// module, as anywidget loads it) and the WebAssembly module of web/pkg (the build there now:
/// the browser tests' dev build in the suite, the release build for `cargo xtask wheel`), into
/// python/stereoflight/static.
pub fn widget_assets() -> Result<(), String> {
    let pkg = crate::web::web_dir().join("pkg/stereoflight_bg.wasm");
    if !pkg.exists() {
        return Err(format!(
            "{} is missing: the widget needs the web build (cargo xtask build-web)",
            pkg.display()
        ));
    }
    crate::node::ensure_node_modules()?;
    let static_dir = root().join("python/stereoflight/static");
    std::fs::create_dir_all(&static_dir)
        .map_err(|e| format!("cannot create {}: {e}", static_dir.display()))?;
    crate::files::copy(&pkg, &static_dir.join("stereoflight_bg.wasm"))?;
    let mut esbuild = Command::new(crate::node::e2e_dir().join("node_modules/.bin/esbuild"));
    esbuild
        .current_dir(root())
        .args([
            "python/widget/widget.js",
            "--bundle",
            "--format=esm",
            "--log-level=warning",
        ])
        .arg(format!(
            "--outfile={}",
            static_dir.join("widget.js").display()
        ));
    run(esbuild)
}

/// Builds the wheel with cargo's `profile` (linted like every build of the suite) into
/// target/wheels/PROFILE, and returns its file.
pub fn build_wheel(venv: &Path, profile: &str, linking: Linking) -> Result<PathBuf, String> {
    let out = target_dir().join("wheels").join(profile);
    if out.exists() {
        std::fs::remove_dir_all(&out)
            .map_err(|e| format!("cannot empty {}: {e}", out.display()))?;
    }
    let mut maturin = Command::new(venv.join("bin/maturin"));
    maturin
        .current_dir(root())
        .args(["build", "--quiet", "--manifest-path", "python/Cargo.toml"])
        .args(["--profile", profile, "--interpreter"])
        .arg(venv.join("bin/python"))
        .arg("--out")
        .arg(&out);
    if linking == Linking::Manylinux2014 {
        // maturin runs the venv's `python -m ziglang`.
        let path = std::env::var("PATH").unwrap_or_default();
        maturin
            .args(["--zig", "--compatibility", "manylinux2014"])
            .env("PATH", format!("{}:{path}", venv.join("bin").display()));
    }
    for (key, value) in crate::lint_env()? {
        maturin.env(key, value);
    }
    run(maturin)?;
    let wheels: Vec<PathBuf> = std::fs::read_dir(&out)
        .map_err(|e| format!("cannot list {}: {e}", out.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "whl"))
        .collect();
    match &wheels[..] {
        [wheel] => Ok(wheel.clone()),
        other => Err(format!(
            "maturin left {} wheels in {}, not one",
            other.len(),
            out.display()
        )),
    }
}

/// Installs `wheel` into `venv` in place of any earlier build.
pub fn install(venv: &Path, wheel: &Path) -> Result<(), String> {
    let mut pip = Command::new(venv.join("bin/pip"));
    pip.args([
        "install",
        "--quiet",
        "--disable-pip-version-check",
        "--force-reinstall",
        "--no-deps",
    ])
    .arg(wheel);
    run(pip)
}

/// The package as its tests use it: the wheel of the suite's `ci` profile (with the widget of
/// the browser tests' build), installed into the test venv; returns the venv.
pub fn install_for_tests() -> Result<PathBuf, String> {
    let venv = test_venv()?;
    widget_assets()?;
    let wheel = build_wheel(&venv, "ci", Linking::Here)?;
    install(&venv, &wheel)?;
    Ok(venv)
}

/// The package's tests and its benchmark script, on the package [`install_for_tests`] put in
/// `venv`: the counts of pytest's summary line. They run beside other steps of the suite (they
/// keep a core busy less than the time they take: JupyterLab and Notebook start, a browser
/// draws the widget), so their output goes to target/python-tests.log and is shown when they
/// are done.
pub fn test(venv: &Path) -> Result<(u64, u64), String> {
    let log = target_dir().join("python-tests.log");
    let _ = std::fs::remove_file(&log);
    let mut pytest = Command::new(venv.join("bin/pytest"));
    pytest
        .current_dir(root())
        .args(["-q", "python/tests"])
        .env("STEREOFLIGHT_BIN", target_dir().join("ci/stereoflight"));
    let tests = crate::run_logged(pytest, &log);
    let output = std::fs::read_to_string(&log).unwrap_or_default();
    print!("{output}");
    let (mut passed, mut failed) = (0, 0);
    for line in output.lines() {
        if (line.contains(" passed") || line.contains(" failed")) && line.contains(" in ") {
            let (p, f) = crate::counts_in(line);
            passed += p;
            failed += f;
        }
    }
    if let Err(e) = tests {
        return Err(format!(
            "the Python package's tests failed ({passed} passed, {failed} failed): {e}"
        ));
    }
    // The benchmark script, once on small inputs, so that it keeps working.
    let mut bench = Command::new(venv.join("bin/python"));
    bench
        .current_dir(root())
        .args(["python/bench/bench.py", "--quick"])
        .env("STEREOFLIGHT_BIN", target_dir().join("ci/stereoflight"));
    crate::run_logged(bench, &log)?;
    Ok((passed, failed))
}

/// `cargo xtask wheel`: the release wheel users install, in target/wheels/release, linked
/// for manylinux2014.
pub fn wheel() -> Result<(), String> {
    let venv = wheel_venv()?;
    crate::web::build_web(crate::web::Profile::Release)?;
    widget_assets()?;
    let wheel = build_wheel(&venv, "release", Linking::Manylinux2014)?;
    println!(
        "xtask: built {}\ninstall it with: pip install {}",
        wheel.display(),
        wheel.display()
    );
    Ok(())
}

/// `cargo xtask bench-python`: the release wheel and the release command line, and the
/// package's figures beside SciPy's and the command line's (python/bench/bench.py).
pub fn bench() -> Result<(), String> {
    let venv = test_venv()?;
    if !root().join("python/stereoflight/static/widget.js").exists() {
        crate::web::build_web(crate::web::Profile::Dev)?;
        widget_assets()?;
    }
    let wheel = build_wheel(&venv, "release", Linking::Here)?;
    install(&venv, &wheel)?;
    let mut cli = crate::cargo();
    cli.args(["build", "--release", "--bin", "stereoflight"]);
    run(cli)?;
    let mut bench = Command::new(venv.join("bin/python"));
    bench.current_dir(root()).arg("python/bench/bench.py").env(
        "STEREOFLIGHT_BIN",
        target_dir().join("release/stereoflight"),
    );
    run(bench)
}
