//! The browser tests and the web benchmark: Playwright (npm `playwright-core`) driving Debian's
//! chromium headless against the app served by this xtask on 127.0.0.1, on the WebGPU path
//! (SwiftShader's Vulkan) and on the WebGL2 path.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::dist::assemble;
use crate::files::copy_tree;
use crate::node::{e2e_dir, ensure_node_modules};
use crate::web::{
    Profile, build_wasm, build_web, build_web_linted, serve_folder_in_background,
    serve_in_background,
};
use crate::{apt_install, cargo, root, run, run_counting, succeeds, target_dir};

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

/// Prepares everything the browser needs and serves the app; returns the base URL.
pub fn prepare(profile: Profile) -> Result<String, String> {
    ensure_browser()?;
    ensure_node_modules()?;
    build_web(profile)?;
    let port = serve_in_background(0)?;
    Ok(format!("http://127.0.0.1:{port}"))
}

/// What the browser tests need, made while the suite's native part runs: chromium and the npm
/// packages, the app's wasm dev build (linted), mdBook and Sphinx for the package's examples.
/// Each cargo's output goes to a file under target/ (shown when it fails).
pub fn prepare_in_background() -> Result<Prepared, String> {
    ensure_browser()?;
    ensure_node_modules()?;
    let (build_log, install_log) = (
        target_dir().join("web-build.log"),
        target_dir().join("mdbook-install.log"),
    );
    for log in [&build_log, &install_log] {
        let _ = std::fs::remove_file(log);
    }
    build_web_linted(Profile::Dev, &build_log)?;
    let mdbook = mdbook(Some(&install_log))?;
    let sphinx = sphinx_build()?;
    Ok(Prepared { mdbook, sphinx })
}

/// The tools [`prepare_in_background`] made ready.
pub struct Prepared {
    mdbook: PathBuf,
    sphinx: PathBuf,
}

/// Runs a node script, passing its output through; returns the counts of its closing
/// "…: N passed, M failed" line.
fn run_node(script: &str, args: &[&str]) -> Result<(u64, u64, bool), String> {
    run_node_with(script, args, &[])
}

/// [`run_node`] with environment variables set.
fn run_node_with(
    script: &str,
    args: &[&str],
    env: &[(&str, &Path)],
) -> Result<(u64, u64, bool), String> {
    let mut node = Command::new("node");
    node.arg(e2e_dir().join(script))
        .args(args)
        .current_dir(e2e_dir());
    for (key, value) in env {
        node.env(key, value);
    }
    run_counting(node, |line| line.starts_with("e2e "))
}

/// What a live vehicle through the bridge needs: the suite's native binary, and the pymavlink
/// the native live tests install (tests/live_peer.rs).
fn live_tools(what: &str) -> Result<(PathBuf, PathBuf), String> {
    let binary = target_dir().join("ci/stereoflight");
    let python = target_dir().join("tools/pymavlink/bin/python");
    for needed in [&binary, &python] {
        if !needed.exists() {
            return Err(format!(
                "{what} needs {} (made by `cargo xtask test`, or by `cargo test --profile ci --test live_peer`)",
                needed.display()
            ));
        }
    }
    Ok((binary, python))
}

/// web/ served on a free port for a browser suite, and the folder of its screenshots
/// (target/e2e-shots): the suite's two arguments besides the path.
fn served() -> Result<(String, String), String> {
    let base = format!("http://127.0.0.1:{}", serve_in_background(0)?);
    let shots = target_dir().join("e2e-shots");
    Ok((base, shots.to_string_lossy().into_owned()))
}

/// The browser tests that leave a core idle, run beside the Python package's tests: a live
/// vehicle through the bridge on both paths, and the package for authors (made from the same
/// build). Returns the counts and whether every check passed; screenshots go to
/// target/e2e-shots.
pub fn test_live_and_package(prepared: &Prepared) -> Result<(u64, u64, bool), String> {
    let (base, shots) = served()?;
    let (mut passed, mut failed, mut ok) = (0, 0, true);
    let (binary, python) = live_tools("the live browser test")?;
    for variant in ["webgpu", "webgl"] {
        let (p, f, success) = run_node_with(
            "live.test.mjs",
            &[&base, variant, &shots],
            &[("STEREOFLIGHT_BIN", &binary), ("PYMAVLINK_PYTHON", &python)],
        )?;
        passed += p;
        failed += f;
        ok &= success;
    }
    let (p, f, success) = dist_checks(&shots, prepared)?;
    Ok((passed + p, failed + f, ok && success))
}

/// The browser tests of the app and of embedding, on both paths, one suite after another:
/// SwiftShader keeps both cores busy, and two suites at a time took 744 s where one after
/// another takes about 620 s (docs/performance.md). Returns the counts and whether every check
/// passed.
pub fn test_app_and_embedding() -> Result<(u64, u64, bool), String> {
    let (base, shots) = served()?;
    let (mut passed, mut failed, mut ok) = (0, 0, true);
    for (script, variant) in [
        ("app.test.mjs", "webgpu"),
        ("app.test.mjs", "webgl"),
        ("embed.test.mjs", "webgpu"),
        ("embed.test.mjs", "webgl"),
    ] {
        let (p, f, success) = run_node(script, &[&base, variant, &shots])?;
        passed += p;
        failed += f;
        ok &= success;
    }
    println!("xtask: browser screenshots are in {shots}");
    Ok((passed, failed, ok))
}

/// The baseline app of the web benchmark (`xtask/web-baseline`: eframe and wgpu drawing one
/// triangle), built with the app's profile into `target/web-baseline/` beside its page, and
/// served; returns its base URL.
fn prepare_baseline(profile: Profile) -> Result<String, String> {
    let dir = target_dir().join("web-baseline");
    build_wasm("web-baseline", &dir.join("pkg"), profile, false)?;
    let page = root().join("xtask/web-baseline/page");
    for file in ["index.html", "main.js"] {
        std::fs::copy(page.join(file), dir.join(file))
            .map_err(|e| format!("cannot copy {file} to {}: {e}", dir.display()))?;
    }
    let port = serve_folder_in_background(dir, 0)?;
    Ok(format!("http://127.0.0.1:{port}"))
}

/// `cargo xtask bench-web`: the release build's transfer size, cold load to first frame (in
/// the page, and by the first non-blank screenshot), and CPU time per frame during a hammerhead
/// with every view showing, each beside the same measure of the baseline app and as a ratio
/// to it; then a one-hour flight log dropped on the page (`log-bench.mjs`).
pub fn bench() -> Result<(), String> {
    let base = prepare(Profile::Release)?;
    let baseline = prepare_baseline(Profile::Release)?;
    let wasm = root().join("web/pkg/stereoflight_bg.wasm");
    let wasm = wasm.to_string_lossy();
    let baseline_wasm = target_dir().join("web-baseline/pkg/web_baseline_bg.wasm");
    let baseline_wasm = baseline_wasm.to_string_lossy();
    let (_, _, ok) = run_node("bench.mjs", &[&base, &wasm, &baseline, &baseline_wasm])?;
    // A one-hour flight log dropped on the page: its first frame, and the frame rate after.
    let (_, _, logs_ok) = run_node("log-bench.mjs", &[&base, "3"])?;
    // A live vehicle at 1 250 messages a second through the bridge: the frame with and without
    // them, a message's cost, and how soon after it arrives a message is drawn.
    let (binary, python) = live_tools("the live benchmark")?;
    let (_, _, live_ok) = run_node_with(
        "live-bench.mjs",
        &[&base],
        &[("STEREOFLIGHT_BIN", &binary), ("PYMAVLINK_PYTHON", &python)],
    )?;
    if ok && logs_ok && live_ok {
        Ok(())
    } else {
        Err("the web benchmark failed".into())
    }
}

/// Whether the tool at `bin` runs and its `--version` names `version`.
fn reports_version(bin: &Path, version: &str) -> bool {
    Command::new(bin)
        .arg("--version")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains(version))
}

/// The mdBook the package's example is built with: `cargo install`ed once into target/tools
/// (without its `serve` and `watch` features, which a build does not need, and unoptimised).
const MDBOOK_VERSION: &str = "0.5.4";

/// `cargo install`'s output goes to `log` when given.
fn mdbook(log: Option<&Path>) -> Result<PathBuf, String> {
    let tools = target_dir().join("tools");
    let bin = tools.join("bin/mdbook");
    if !reports_version(&bin, MDBOOK_VERSION) {
        let mut install = cargo();
        install
            .args([
                "install",
                "mdbook",
                "--locked",
                "--no-default-features",
                // Unoptimised: it installed in 61 s instead of 83 s here, and builds a two-page book
                // in no time.
                "--debug",
                "--version",
            ])
            .arg(MDBOOK_VERSION)
            .arg("--root")
            .arg(&tools);
        crate::run_to(install, log)?;
    }
    Ok(bin)
}

/// The Sphinx the package's example is built with, pip-installed once into a virtual
/// environment in target/tools/sphinx.
const SPHINX_VERSION: &str = "9.0.4";

fn sphinx_build() -> Result<PathBuf, String> {
    let venv = crate::venv::venv("sphinx", &[&format!("sphinx=={SPHINX_VERSION}")])?;
    Ok(venv.join("bin/sphinx-build"))
}

/// The package's own tests (dist.test.mjs on both paths), on the package made from the app
/// built for the browser tests, in target/dist-test: its mdBook and Sphinx examples built with
/// the package copied into them as its README says, and its typed example with the tarball
/// installed by npm.
pub fn dist_checks(shots: &str, tools: &Prepared) -> Result<(u64, u64, bool), String> {
    let work = target_dir().join("dist-test");
    if work.exists() {
        std::fs::remove_dir_all(&work)
            .map_err(|e| format!("cannot remove {}: {e}", work.display()))?;
    }
    let package = assemble(&work)?;
    let book = work.join("book-source");
    copy_tree(&package.dir.join("examples/mdbook"), &book)?;
    copy_tree(&package.dir, &book.join("src/stereoflight"))?;
    let mut build = Command::new(&tools.mdbook);
    build
        .arg("build")
        .arg(&book)
        .arg("--dest-dir")
        .arg(work.join("book"));
    run(build)?;
    let sphinx = work.join("sphinx-source");
    copy_tree(&package.dir.join("examples/sphinx"), &sphinx)?;
    copy_tree(&package.dir, &sphinx.join("_static/stereoflight"))?;
    let mut build = Command::new(&tools.sphinx);
    build
        .args(["-q", "-W", "-b", "html"])
        .arg(&sphinx)
        .arg(work.join("sphinx"));
    run(build)?;
    let typed = work.join("typed");
    copy_tree(&package.dir.join("examples/typescript"), &typed)?;
    std::fs::write(
        typed.join("package.json"),
        "{ \"name\": \"typed-example\", \"private\": true, \"type\": \"module\" }\n",
    )
    .map_err(|e| e.to_string())?;
    let mut npm = Command::new("npm");
    npm.args(["install", "--no-audit", "--no-fund", "--offline"])
        .arg(&package.tarball)
        .current_dir(&typed);
    run(npm)?;
    let work = work.to_string_lossy();
    let (mut passed, mut failed, mut ok) = (0, 0, true);
    for variant in ["webgpu", "webgl"] {
        let (p, f, success) = run_node("dist.test.mjs", &[&work, variant, shots])?;
        passed += p;
        failed += f;
        ok &= success;
    }
    Ok((passed, failed, ok))
}

/// `cargo xtask test-dist`: the package's tests alone, on a fresh dev build.
pub fn test_dist() -> Result<(), String> {
    ensure_browser()?;
    ensure_node_modules()?;
    build_web(Profile::Dev)?;
    let tools = Prepared {
        mdbook: mdbook(None)?,
        sphinx: sphinx_build()?,
    };
    let shots = target_dir().join("e2e-shots");
    let (passed, failed, ok) = dist_checks(&shots.to_string_lossy(), &tools)?;
    println!("xtask: the package's tests: {passed} passed, {failed} failed");
    if ok {
        Ok(())
    } else {
        Err("the package's tests failed".into())
    }
}
