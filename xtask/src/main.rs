//! Build tasks for stereoflight: `cargo xtask <task>`.
//!
//! No downloaded binaries: everything it runs comes from the Rust toolchain, Debian packages or
//! the npm registry, and it installs what it can (rustup components; system packages when run
//! as root) or says exactly what is missing.

mod dist;
mod e2e;
mod files;
mod node;
mod python;
mod rustc_wrapper;
mod vendor;
mod venv;
mod web;

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

const USAGE: &str = "usage: cargo xtask <task>

tasks:
  test    the whole test suite: cargo fmt --check, the vendored crate against its patch,
          every build linted by clippy -D warnings (natively and for wasm), every test, each
          benchmark run once, the doctests, the API docs (rustdoc -D warnings), the core
          alone without the renderer, the Python package's wheel and its tests, and the
          browser tests on WebGPU and WebGL2 (installs what it needs first)
  bench   run the benchmarks (criterion) and print their figures
  build-web [--release]
          build the browser app into web/pkg (wasm-bindgen as a library; release adds LTO
          and wasm-opt)
  bench-web
          the web build's gzipped size, cold load to first frame and CPU time per frame
          in headless Chromium, a one-hour log dropped on the page, and a live vehicle
          through the bridge (after cargo xtask test, whose native binary and pymavlink
          it uses)
  dist [--dev]
          the package for authors: dist/stereoflight-VERSION/ (the release build, or --dev's,
          with package.json, TypeScript declarations, integrity hashes, README, licences and
          examples for mdBook, Sphinx and Docusaurus) and its npm tarball
  test-dist
          the package's tests alone (part of test): the dev build packaged in target/dist-test,
          its mdBook example built and drawn in Chromium, tsc on its typed example
  wheel   the Python package's wheel (release build, abi3: one for every CPython from 3.9;
          linked by Zig for manylinux2014) in target/wheels/release, with maturin and Zig
          from target/tools/python-wheel
  bench-python
          the Python package's speed beside SciPy's and the command line's (release builds)
  serve [--dev] [--port N]
          build the browser app (release unless --dev) and serve web/ on 127.0.0.1:8080
  fuzz [--seconds N]
          every parser of outside bytes fuzzed for N seconds each (default 600; the suite
          gives each 3); a failing input is written to target/fuzz-crashes/
  vendor [--check]
          make vendor/egui-wgpu and vendor/px4-ulog again from the published crates and their
          patches (--check: only compare)";

fn main() -> ExitCode {
    let raw: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    if let Some(code) = rustc_wrapper::invoked(&raw) {
        return code;
    }
    let args: Vec<String> = raw
        .iter()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    let result = match args.first().map(String::as_str) {
        Some("test") => test(),
        Some("bench") => bench(),
        Some("build-web") => match &args[1..] {
            [] => web::build_web(web::Profile::Dev).map(|_| ()),
            [flag] if flag == "--release" => web::build_web(web::Profile::Release).map(|_| ()),
            other => Err(format!(
                "unknown option '{}' for build-web (valid: --release)",
                other.join(" ")
            )),
        },
        Some("serve") => web::serve(&args[1..]),
        Some("dist") => dist::dist(&args[1..]),
        Some("test-dist") => e2e::test_dist(),
        Some("bench-web") => e2e::bench(),
        Some("wheel") => python::wheel(),
        Some("bench-python") => python::bench(),
        Some("vendor") => vendor::vendor(&args[1..]),
        Some("fuzz") => fuzz(&args[1..]),
        Some("-h" | "--help" | "help") => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!(
            "unknown task '{other}' (valid: test, bench, build-web, bench-web, dist, test-dist, serve, wheel, bench-python, fuzz, vendor)\n\n{USAGE}"
        )),
        None => Err(USAGE.to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("xtask: {message}");
            ExitCode::FAILURE
        }
    }
}

pub(crate) fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives one folder below the repository root")
        .to_path_buf()
}

/// Cargo's build folder: `CARGO_TARGET_DIR` when set, else `target/` in the repository.
pub(crate) fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => root().join(dir),
        _ => root().join("target"),
    }
}

pub(crate) fn cargo() -> Command {
    let mut command = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    command.current_dir(root());
    command
}

/// Runs a command, echoing it, and fails with its exit status.
pub(crate) fn run(mut command: Command) -> Result<(), String> {
    let shown = format!("{command:?}");
    eprintln!("xtask: running {shown}");
    let start = std::time::Instant::now();
    let status = command
        .status()
        .map_err(|e| format!("cannot start {shown}: {e}"))?;
    eprintln!("xtask: took {:.0} s", start.elapsed().as_secs_f64());
    if status.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed with {status}"))
    }
}

/// [`run`], with the command's output added to the end of the file `log` instead of shown (a
/// command run beside another, whose output would be mixed with it).
pub(crate) fn run_logged(mut command: Command, log: &Path) -> Result<(), String> {
    let shown = format!("{command:?}");
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(|e| format!("cannot open {}: {e}", log.display()))?;
    let copy = file.try_clone().map_err(|e| e.to_string())?;
    eprintln!("xtask: running {shown} (its output: {})", log.display());
    let start = std::time::Instant::now();
    let status = command
        .stdout(copy)
        .stderr(file)
        .status()
        .map_err(|e| format!("cannot start {shown}: {e}"))?;
    eprintln!(
        "xtask: took {:.0} s: {shown}",
        start.elapsed().as_secs_f64()
    );
    if status.success() {
        Ok(())
    } else {
        let tail = std::fs::read_to_string(log).unwrap_or_default();
        let lines: Vec<&str> = tail.lines().collect();
        let from = lines.len().saturating_sub(60);
        Err(format!(
            "{shown} failed with {status}; the end of its output ({}):\n{}",
            log.display(),
            lines[from..].join("\n")
        ))
    }
}

/// [`run`], or [`run_logged`] into `log` when given.
pub(crate) fn run_to(command: Command, log: Option<&Path>) -> Result<(), String> {
    match log {
        Some(log) => run_logged(command, log),
        None => run(command),
    }
}

pub(crate) fn succeeds(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// rustfmt and clippy come with rustup's default profile; add them if they are missing.
fn ensure_components() -> Result<(), String> {
    for (component, probe) in [("rustfmt", "fmt"), ("clippy", "clippy")] {
        if succeeds("cargo", &[probe, "--version"]) {
            continue;
        }
        if succeeds("rustup", &["--version"]) {
            let mut add = Command::new("rustup");
            add.args(["component", "add", component]);
            run(add)?;
        } else {
            return Err(format!(
                "cargo {probe} is missing and rustup is not installed: install the Rust component '{component}'"
            ));
        }
    }
    Ok(())
}

/// Debian packages the tests need, with why, and a file that shows each is installed.
const SYSTEM_PACKAGES: [(&str, &str, &str); 5] = [
    (
        "libvulkan1",
        "the Vulkan loader, for the offscreen rendering tests",
        "/usr/lib/x86_64-linux-gnu/libvulkan.so.1",
    ),
    (
        "mesa-vulkan-drivers",
        "Mesa's lavapipe, a software GPU for the offscreen rendering tests",
        "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json",
    ),
    (
        "curl",
        "downloads the published egui-wgpu to check vendor/ against its patch",
        "/usr/bin/curl",
    ),
    (
        "libudev-dev",
        "the native app reads gamepads through libudev (gilrs), so it links against it",
        "/usr/include/libudev.h",
    ),
    (
        "pkg-config",
        "finds libudev for the gamepad crate's build",
        "/usr/bin/pkg-config",
    ),
];

pub(crate) fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
        .unwrap_or(false)
}

/// `apt-get install` of `packages` when run as root on a Debian-like system; `None` where it
/// cannot be done here (the caller then says what to install).
pub(crate) fn apt_install(packages: &[&str]) -> Option<Result<(), String>> {
    if !(is_root() && succeeds("apt-get", &["--version"])) {
        return None;
    }
    let mut update = Command::new("apt-get");
    update.args(["update", "-qq"]);
    if let Err(e) = run(update) {
        return Some(Err(e));
    }
    let mut install = Command::new("apt-get");
    install
        .args(["install", "-y", "-qq", "--no-install-recommends"])
        .args(packages)
        .env("DEBIAN_FRONTEND", "noninteractive");
    Some(run(install))
}

/// Installs the missing system packages when run as root (apt-get), else names them.
fn ensure_system_packages() -> Result<(), String> {
    let missing: Vec<_> = SYSTEM_PACKAGES
        .iter()
        .filter(|(_, _, probe)| !Path::new(probe).exists())
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let names: Vec<&str> = missing.iter().map(|(name, _, _)| *name).collect();
    if let Some(result) = apt_install(&names) {
        return result;
    }
    let reasons: Vec<String> = missing
        .iter()
        .map(|(name, why, _)| format!("  {name}: {why}"))
        .collect();
    Err(format!(
        "missing system packages:\n{}\ninstall them with: sudo apt-get install {}",
        reasons.join("\n"),
        names.join(" ")
    ))
}

/// Where the toolchain's clippy-driver is (beside rustc, in its sysroot).
fn clippy_driver() -> Result<PathBuf, String> {
    let sysroot = Command::new("rustc")
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run rustc: {e}"))?;
    let driver = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim())
        .join("bin")
        .join(if cfg!(windows) {
            "clippy-driver.exe"
        } else {
            "clippy-driver"
        });
    if driver.exists() {
        Ok(driver)
    } else {
        Err(format!(
            "{} is missing: install the Rust component 'clippy'",
            driver.display()
        ))
    }
}

/// A cargo command whose builds also lint: the workspace's crates are compiled by
/// clippy-driver (rustc with clippy's lints), every warning an error. It is `cargo clippy
/// -D warnings` and the build in one pass over the code, where `cargo clippy` alone would check
/// every dependency once more in a configuration nothing else reuses. The lint level goes to
/// clippy-driver alone (`CLIPPY_ARGS`, as `cargo clippy -- -D warnings` passes it), not through
/// `RUSTFLAGS`, which would change every dependency's build and share nothing with a plain
/// `cargo build`. clippy-driver is called through [`rustc_wrapper`], which also writes the
/// library's docs when the build asks for them.
pub(crate) fn linted_cargo() -> Result<Command, String> {
    let mut command = cargo();
    for (key, value) in lint_env()? {
        command.env(key, value);
    }
    Ok(command)
}

/// The environment of [`linted_cargo`], for a tool that runs cargo itself (maturin).
pub(crate) fn lint_env() -> Result<[(&'static str, std::ffi::OsString); 3], String> {
    Ok([
        ("RUSTC_WORKSPACE_WRAPPER", wrapper()?.into_os_string()),
        (
            rustc_wrapper::CLIPPY_DRIVER,
            clippy_driver()?.into_os_string(),
        ),
        (
            "CLIPPY_ARGS",
            "-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__".into(),
        ),
    ])
}

/// This program, copied once a run to target/tools/rustc-wrapper/ to be cargo's rustc wrapper
/// ([`rustc_wrapper`]): at a path of its own, which cargo's fingerprints keep, and which a
/// rebuild of xtask does not replace while cargo runs it. The copy is written beside and
/// renamed into place, so a wrapper another cargo is running is never written over.
fn wrapper() -> Result<PathBuf, String> {
    static WRAPPER: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    WRAPPER
        .get_or_init(|| {
            let me = std::env::current_exe()
                .map_err(|e| format!("cannot find this program's file: {e}"))?;
            let dir = target_dir().join("tools/rustc-wrapper");
            std::fs::create_dir_all(&dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            let name = format!("xtask{}", std::env::consts::EXE_SUFFIX);
            let (copy, path) = (dir.join(format!("{name}.new")), dir.join(name));
            std::fs::copy(&me, &copy)
                .and_then(|_| std::fs::rename(&copy, &path))
                .map_err(|e| format!("cannot copy {} to {}: {e}", me.display(), path.display()))?;
            Ok(path)
        })
        .clone()
}

/// The whole suite. Every build lints (see [`linted_cargo`]), and the native builds share one
/// configuration (the `ci` profile of Cargo.toml: release without debug info, the workspace at
/// opt-level 2 and its dependencies at 0, with the same flags): the tests, the
/// benches (run once each, as tests), the examples, the doctests, the API docs and the core
/// without the renderer reuse each other's dependencies.
fn test() -> Result<(), String> {
    let start = std::time::Instant::now();
    ensure_components()?;
    ensure_system_packages()?;
    let mut fmt = cargo();
    fmt.args(["fmt", "--all", "--", "--check"]);
    run(fmt)?;
    vendor::vendor(&["--check".to_string()])?;
    web::ensure_wasm_target()?;
    // xtask is linted in its own build and its tests (the rustc wrapper's arguments), not built
    // again for release.
    let mut xtask = linted_cargo()?;
    xtask.args(["build", "--package", "xtask"]);
    run(xtask)?;
    let mut xtask_tests = linted_cargo()?;
    xtask_tests.args(["test", "--package", "xtask"]);
    let (mut passed, mut failed) = run_counting_tests(xtask_tests)?;
    // What the browser tests need, made beside the native build and tests in cargo folders of
    // their own: the native build leaves a core idle while one crate's front end runs, a binary
    // links or the tests run, and the wasm build (target/web) and the package's tools fill it
    // (docs/performance.md: what else was tried there made the native build slower). Then the
    // Python package's venv, whose downloads and unpacking leave the cores to the build.
    let browser = std::thread::spawn(|| {
        let prepared = e2e::prepare_in_background()?;
        python::test_venv()?;
        Ok::<_, String>(prepared)
    });
    // The workspace's tests in the suite's one native configuration (xtask has none).
    // The Python package's native module links against the interpreter that loads it, so it
    // has no Rust tests of its own: its wheel is built and tested below.
    const WORKSPACE_TESTS: [&str; 8] = [
        "test",
        "--workspace",
        "--exclude",
        "xtask",
        "--exclude",
        "stereoflight-python",
        "--profile",
        "ci",
    ];
    // The library's API docs are written by rustdoc beside the library's compile, from this
    // build's dependencies ([`rustc_wrapper`]); `cargo doc` would check every dependency again.
    let doc_dir = target_dir().join("doc");
    let stamp = doc_dir.join(rustc_wrapper::STAMP);
    std::fs::create_dir_all(&doc_dir)
        .map_err(|e| format!("cannot create {}: {e}", doc_dir.display()))?;
    let _ = std::fs::remove_file(&stamp);
    let mut tests = linted_cargo()?;
    tests
        .args(WORKSPACE_TESTS)
        .arg("--all-targets")
        .env(rustc_wrapper::DOC_DIR, &doc_dir);
    let (p, f) = run_counting_tests(tests)?;
    passed += p;
    failed += f;
    let mut doctests = linted_cargo()?;
    doctests.args(WORKSPACE_TESTS).arg("--doc");
    let (p, f) = run_counting_tests(doctests)?;
    passed += p;
    failed += f;
    // The library's documentation builds without a warning (broken links, missing docs): by
    // the build above, or, when the library was built before this run, by cargo doc.
    if stamp.exists() {
        eprintln!(
            "xtask: the API docs were written beside the library's compile, without a warning ({})",
            doc_dir.display()
        );
    } else {
        let mut doc = linted_cargo()?;
        doc.args(["doc", "--profile", "ci", "--no-deps", "--lib"])
            .env("RUSTDOCFLAGS", "-D warnings");
        run(doc)?;
    }
    // What the browser tests need (the wasm build lints the browser entry point, src/web.rs
    // and src/web/, which only build for wasm).
    let prepared = browser
        .join()
        .map_err(|_| "the browser tests' preparation panicked".to_string())
        .and_then(|prepared| prepared);
    let before_browser = |passed, failed, e| {
        println!("xtask: {passed} passed, {failed} failed (before the browser tests)");
        e
    };
    let prepared = prepared.map_err(|e| before_browser(passed, failed, e))?;
    // The Python package: its wheel (on the core just built, with the widget of the browser
    // tests' build), installed; its tests run beside the core alone, the live browser suites
    // and the package's checks (docs/performance.md: they leave most of a core idle).
    let venv = python::install_for_tests().map_err(|e| before_browser(passed, failed, e))?;
    let python_tests = std::thread::spawn(move || python::test(&venv));
    // The simulation core must build and pass on its own, without the renderer.
    let mut core = linted_cargo()?;
    core.args([
        "test",
        "--profile",
        "ci",
        "--no-default-features",
        "--lib",
        "--test",
        "vectors",
        "--test",
        "lessons",
        "--test",
        "layers",
        "--test",
        "live",
    ]);
    let core = run_counting_tests(core);
    // The browser tests: first those beside the Python tests, then the app's and embedding's,
    // which keep both cores busy, alone. A failed check does not stop the suites after it.
    let beside = core.and_then(|(p, f)| {
        passed += p;
        failed += f;
        e2e::test_live_and_package(&prepared)
    });
    let python = python_tests
        .join()
        .map_err(|_| "the Python package's tests panicked".to_string())
        .and_then(|result| result);
    let alone = beside.and_then(|(p, f, beside_ok)| {
        passed += p;
        failed += f;
        let (p, f) = python?;
        passed += p;
        failed += f;
        let (p, f, alone_ok) = e2e::test_app_and_embedding()?;
        passed += p;
        failed += f;
        Ok(beside_ok && alone_ok)
    });
    let failure = match alone {
        Ok(true) => None,
        Ok(false) => Some("the browser tests failed".to_string()),
        Err(e) => Some(e),
    };
    if let Some(e) = failure {
        println!("xtask: {passed} passed, {failed} failed");
        return Err(e);
    }
    println!(
        "xtask: {passed} passed, {failed} failed in {:.0} s",
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Runs a command, passing its output through, and adds up the counts of its summary lines
/// (those `summary` picks out, e.g. "test result: ok. 8 passed; 0 failed"). Returns the
/// counts and whether the command succeeded.
pub(crate) fn run_counting(
    mut command: Command,
    summary: impl Fn(&str) -> bool,
) -> Result<(u64, u64, bool), String> {
    use std::io::{BufRead, BufReader};
    let shown = format!("{command:?}");
    eprintln!("xtask: running {shown}");
    let start = std::time::Instant::now();
    let mut child = command
        .stdout(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {shown}: {e}"))?;
    let (mut passed, mut failed) = (0, 0);
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            println!("{line}");
            if summary(&line) {
                let (p, f) = counts_in(&line);
                passed += p;
                failed += f;
            }
        }
    }
    let status = child.wait().map_err(|e| format!("{shown}: {e}"))?;
    eprintln!("xtask: took {:.0} s", start.elapsed().as_secs_f64());
    Ok((passed, failed, status.success()))
}

/// `cargo test`, with one closing count for all of its test binaries; fails with it.
fn run_counting_tests(command: Command) -> Result<(u64, u64), String> {
    let shown = format!("{command:?}");
    let (passed, failed, ok) = run_counting(command, |line| line.starts_with("test result: "))?;
    if ok {
        Ok((passed, failed))
    } else {
        println!("xtask: {passed} passed, {failed} failed");
        Err(format!("{shown} failed"))
    }
}

/// The passed and failed counts of a summary line ("ok. 8 passed; 0 failed; …").
pub(crate) fn counts_in(line: &str) -> (u64, u64) {
    (count_before(line, " passed"), count_before(line, " failed"))
}

/// The number just before `label` in "ok. 8 passed; 0 failed; …".
fn count_before(text: &str, label: &str) -> u64 {
    text.find(label)
        .and_then(|end| text[..end].rsplit([' ', '.']).next()?.parse().ok())
        .unwrap_or(0)
}

/// The fuzz targets (tests/fuzz.rs) for longer than the suite gives them: `--seconds N` each
/// (default 600), two at a time.
fn fuzz(args: &[String]) -> Result<(), String> {
    let seconds = match args {
        [] => 600.0,
        [flag, n] if flag == "--seconds" => n
            .parse::<f64>()
            .ok()
            .filter(|s| s.is_finite() && *s > 0.0)
            .ok_or_else(|| format!("--seconds '{n}' is not a positive number of seconds"))?,
        other => {
            return Err(format!(
                "unknown option '{}' for fuzz (valid: --seconds N)",
                other.join(" ")
            ));
        }
    };
    let mut fuzz = cargo();
    fuzz.args([
        "test",
        "--profile",
        "ci",
        "--test",
        "fuzz",
        "--",
        "--nocapture",
    ])
    .env("STEREOFLIGHT_FUZZ_SECONDS", seconds.to_string());
    run(fuzz)
}

/// Every benchmark target (`benches/*.rs`), each printing its figures. Built with the release
/// profile (the bench profile's settings are the same), so the benches reuse the tests' and the
/// command line's dependencies.
fn bench() -> Result<(), String> {
    let mut benches = cargo();
    benches.args(["bench", "--profile", "release", "--benches"]);
    run(benches)
}
