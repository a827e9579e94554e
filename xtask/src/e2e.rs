//! The browser tests and the web benchmark: Playwright (npm `playwright-core`) driving Debian's
//! chromium headless against the app served by this xtask on 127.0.0.1, on the WebGPU path
//! (SwiftShader's Vulkan) and on the WebGL2 path.

use std::path::PathBuf;
use std::process::Command;

use crate::web::{Profile, build_web, serve_in_background};
use crate::{apt_install, root, run, run_counting, succeeds, target_dir};

fn e2e_dir() -> PathBuf {
    root().join("tests/e2e")
}

/// Node.js and Debian's chromium, installed with apt-get when run as root.
fn ensure_browser() -> Result<(), String> {
    let mut packages = vec![];
    if !succeeds("node", &["--version"]) || !succeeds("npm", &["--version"]) {
        packages.extend(["nodejs", "npm"]);
    }
    if !std::path::Path::new("/usr/bin/chromium").exists() {
        packages.push("chromium");
    }
    if packages.is_empty() {
        return Ok(());
    }
    if let Some(result) = apt_install(&packages) {
        return result;
    }
    Err(format!(
        "the browser tests need {}: install them with: sudo apt-get install {}",
        packages.join(", "),
        packages.join(" ")
    ))
}

/// `npm ci` in tests/e2e when its node_modules is missing or older than the lock file.
pub fn ensure_node_modules() -> Result<(), String> {
    let dir = e2e_dir();
    let modules = dir.join("node_modules/.package-lock.json");
    let lock = dir.join("package-lock.json");
    let fresh = match (std::fs::metadata(&modules), std::fs::metadata(&lock)) {
        (Ok(m), Ok(l)) => m.modified().ok() >= l.modified().ok(),
        _ => false,
    };
    if fresh {
        return Ok(());
    }
    let mut npm = Command::new("npm");
    npm.args(["ci", "--no-audit", "--no-fund"])
        .current_dir(&dir);
    run(npm)
}

/// Prepares everything the browser needs and serves the app; returns the base URL.
pub fn prepare(profile: Profile) -> Result<String, String> {
    ensure_browser()?;
    ensure_node_modules()?;
    build_web(profile)?;
    let port = serve_in_background(0)?;
    Ok(format!("http://127.0.0.1:{port}"))
}

/// Runs a node script, passing its output through; returns the counts of its closing
/// "…: N passed, M failed" line.
fn run_node(script: &str, args: &[&str]) -> Result<(u64, u64, bool), String> {
    let mut node = Command::new("node");
    node.arg(e2e_dir().join(script))
        .args(args)
        .current_dir(e2e_dir());
    run_counting(node, |line| line.starts_with("e2e "))
}

/// The browser tests of the app and of embedding, on both paths; screenshots go to
/// target/e2e-shots.
pub fn test() -> Result<(u64, u64), String> {
    let base = prepare(Profile::Dev)?;
    let shots = target_dir().join("e2e-shots");
    let shots = shots.to_string_lossy();
    let (mut passed, mut failed, mut ok) = (0, 0, true);
    for script in ["app.test.mjs", "embed.test.mjs"] {
        for variant in ["webgpu", "webgl"] {
            let (p, f, success) = run_node(script, &[&base, variant, &shots])?;
            passed += p;
            failed += f;
            ok &= success;
        }
    }
    println!("xtask: browser screenshots are in {shots}");
    if ok {
        Ok((passed, failed))
    } else {
        println!("xtask: browser tests: {passed} passed, {failed} failed");
        Err("the browser tests failed".into())
    }
}

/// `cargo xtask bench-web`: the release build's transfer size, cold load to first frame, and
/// CPU time per frame during a hammerhead with every view showing.
pub fn bench() -> Result<(), String> {
    let base = prepare(Profile::Release)?;
    let wasm = root().join("web/pkg/stereoflight_bg.wasm");
    let wasm = wasm.to_string_lossy();
    let (_, _, ok) = run_node("bench.mjs", &[&base, &wasm])?;
    if ok {
        Ok(())
    } else {
        Err("the web benchmark failed".into())
    }
}
