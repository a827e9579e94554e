//! The Node.js packages of tests/e2e (Playwright, axe-core, TypeScript, binaryen's wasm-opt),
//! which the browser tests and the release build's wasm-opt use.

use std::path::PathBuf;
use std::process::Command;

use crate::{root, run, succeeds};

/// tests/e2e: the browser tests and their `package.json`.
pub fn e2e_dir() -> PathBuf {
    root().join("tests/e2e")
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
    if !succeeds("npm", &["--version"]) {
        return Err("npm is not installed (sudo apt-get install nodejs npm)".into());
    }
    let mut npm = Command::new("npm");
    npm.args(["ci", "--no-audit", "--no-fund"])
        .current_dir(&dir);
    run(npm)
}
