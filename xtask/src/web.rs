//! `build-web` and `serve`: the wasm build of the app, and `web/` served (by the `static-files`
//! crate, as `stereoflight bridge --serve` serves it).
//!
//! The wasm is built with `cargo rustc --lib --crate-type cdylib` (a `["cdylib", "rlib"]`
//! crate type would silently skip LTO), bound with wasm-bindgen-cli-support used as a library at
//! the version in Cargo.lock, and, for release, shrunk with npm's binaryen `wasm-opt` when it
//! is installed in tests/e2e (Debian's binaryen 108 makes a wasm that Chromium rejects).

use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{cargo, root, run, target_dir};

/// Which build: a quick one for tests, or the optimised one users get.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    Dev,
    Release,
}

impl Profile {
    fn cargo_profile(self) -> &'static str {
        match self {
            Profile::Dev => "web-dev",
            Profile::Release => "web-release",
        }
    }
}

pub fn web_dir() -> PathBuf {
    root().join("web")
}

pub fn ensure_wasm_target() -> Result<(), String> {
    let installed = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).contains("wasm32-unknown-unknown"))
        .unwrap_or(false);
    if installed {
        return Ok(());
    }
    let mut add = Command::new("rustup");
    add.args(["target", "add", "wasm32-unknown-unknown"]);
    run(add).map_err(|e| {
        format!("{e}\nthe web build needs the wasm32-unknown-unknown target of rustup")
    })
}

/// Builds `web/pkg/` (stereoflight.js + stereoflight_bg.wasm), and puts the sample logs the
/// docs page replays in `web/logs/`.
pub fn build_web(profile: Profile) -> Result<PathBuf, String> {
    copy_sample_logs()?;
    build_wasm("stereoflight", &web_dir().join("pkg"), profile, false)
}

/// The same, its build linted as the tests' builds are ([`crate::linted_cargo`]), its cargo's
/// output written to `log`.
pub fn build_web_linted(profile: Profile, log: &Path) -> Result<PathBuf, String> {
    copy_sample_logs()?;
    build_wasm_to(
        "stereoflight",
        &web_dir().join("pkg"),
        profile,
        true,
        Some(log),
    )
}

/// Cargo's build folder for the browser's builds, beside the native one (`target/web/`): a
/// cargo of its own can build there while the native build runs (one folder takes one cargo
/// at a time), and nothing is shared between the two anyway but a few build scripts.
pub fn wasm_target_dir() -> PathBuf {
    target_dir().join("web")
}

/// The logs the pages replay, copied from `tests/logs/` (kept once in the repository) to
/// `web/logs/` (build output, not committed): JSBSim's F-16 over the top and the Extra's loop as
/// a PX4 ULog.
const SAMPLE_LOGS: [&str; 2] = ["jsbsim/f16-loop.csv", "ulog/loop-250hz.ulg"];

fn copy_sample_logs() -> Result<(), String> {
    let out = web_dir().join("logs");
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    for log in SAMPLE_LOGS {
        let from = root().join("tests/logs").join(log);
        let name = Path::new(log).file_name().unwrap_or_default();
        std::fs::copy(&from, out.join(name))
            .map_err(|e| format!("cannot copy {} to {}: {e}", from.display(), out.display()))?;
    }
    Ok(())
}

/// Builds workspace package `package`'s library for the browser into `out` (`<name>.js` and
/// `<name>_bg.wasm`, with `-` in the package's name as `_`), linted by clippy when `lint`, and
/// returns the wasm's path.
pub fn build_wasm(
    package: &str,
    out: &Path,
    profile: Profile,
    lint: bool,
) -> Result<PathBuf, String> {
    build_wasm_to(package, out, profile, lint, None)
}

/// [`build_wasm`], with cargo's output written to `log` when given.
fn build_wasm_to(
    package: &str,
    out: &Path,
    profile: Profile,
    lint: bool,
    log: Option<&Path>,
) -> Result<PathBuf, String> {
    ensure_wasm_target()?;
    let mut build = if lint {
        crate::linted_cargo()?
    } else {
        cargo()
    };
    build
        .args([
            "rustc",
            "-p",
            package,
            "--lib",
            "--crate-type",
            "cdylib",
            "--target",
            "wasm32-unknown-unknown",
            "--profile",
            profile.cargo_profile(),
        ])
        .env("CARGO_TARGET_DIR", wasm_target_dir());
    crate::run_to(build, log)?;
    let name = package.replace('-', "_");
    let wasm = wasm_target_dir()
        .join("wasm32-unknown-unknown")
        .join(profile.cargo_profile())
        .join(format!("{name}.wasm"));
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    eprintln!("xtask: wasm-bindgen {} → {}", wasm.display(), out.display());
    wasm_bindgen_cli_support::Bindgen::new()
        .input_path(&wasm)
        .out_name(&name)
        .web(true)
        .map_err(|e| format!("wasm-bindgen: {e}"))?
        .omit_default_module_path(false)
        .typescript(false)
        .generate(out)
        .map_err(|e| format!("wasm-bindgen: {e:#}"))?;
    let bound = out.join(format!("{name}_bg.wasm"));
    if profile == Profile::Release {
        optimise(&bound)?;
    }
    let size = std::fs::metadata(&bound).map(|m| m.len()).unwrap_or(0);
    eprintln!(
        "xtask: built {} ({:.2} MB)",
        bound.display(),
        size as f64 / 1e6
    );
    Ok(bound)
}

/// The largest function (in binaryen's measure of code size) that wasm-opt inlines into its only
/// caller; see [`optimise`].
const ONE_CALLER_INLINE_MAX_SIZE: u32 = 500;

/// `wasm-opt -Os` from npm's binaryen, which `npm ci` in tests/e2e installs (run here if it has
/// not been: every release build is optimised, whether or not the browser tests were run).
///
/// By default binaryen inlines every function that has one caller, whatever its size. That
/// merged egui's text layout into one 125 kB function and wgpu-core's command encoding into a
/// 102 kB one. V8 compiles a hot function again with its optimising compiler, at a cost that
/// grows faster than the function's size, and those two are hot on the first frame: optimising
/// them took 0.9 and 0.5 s of CPU in the first 3 s of a WebGL2 load, competing on two cores with
/// the page and the GPU process. With functions over [`ONE_CALLER_INLINE_MAX_SIZE`] kept apart, the
/// largest is 46 kB, the gzipped wasm is 20 kB smaller, and the cold load's median (9 loads
/// each) went 1620 → 1266 ms on WebGL2 and 847 → 752 ms on WebGPU; the steady frame stayed the
/// same (3.92 → 3.82 ms on WebGPU).
///
/// `--converge` runs the passes again until the module stops shrinking: 10 kB less gzipped
/// than one run (2 226 → 2 216 kB), where `-Oz` saved 3 kB; it takes a minute or two more.
fn optimise(wasm: &Path) -> Result<(), String> {
    let wasm_opt = root().join("tests/e2e/node_modules/.bin/wasm-opt");
    if !wasm_opt.exists() {
        eprintln!("xtask: getting binaryen's wasm-opt: npm ci in tests/e2e");
        crate::node::ensure_node_modules().map_err(|e| {
            format!(
                "{e}\nthe release build needs wasm-opt from npm's binaryen: install Node.js and npm \
                 (sudo apt-get install nodejs npm), or build with --dev"
            )
        })?;
    }
    let optimised = wasm.with_extension("opt.wasm");
    let mut opt = Command::new(&wasm_opt);
    opt.arg(wasm)
        .args([
            "-Os",
            &format!("--one-caller-inline-max-function-size={ONE_CALLER_INLINE_MAX_SIZE}"),
            "--converge",
            "--enable-bulk-memory",
            "--enable-nontrapping-float-to-int",
            "--enable-sign-ext",
            "--enable-mutable-globals",
            "--enable-reference-types",
            "--enable-multivalue",
            "-o",
        ])
        .arg(&optimised);
    run(opt)?;
    std::fs::rename(&optimised, wasm).map_err(|e| format!("cannot replace {}: {e}", wasm.display()))
}

/// Serves `web/` on 127.0.0.1:`port` (0: any free port) in background threads; returns the
/// bound port.
pub fn serve_in_background(port: u16) -> Result<u16, String> {
    serve_folder_in_background(web_dir(), port)
}

/// Serves the files under `root` on 127.0.0.1:`port` (0: any free port) in background threads;
/// returns the bound port.
pub fn serve_folder_in_background(root: PathBuf, port: u16) -> Result<u16, String> {
    let listener = TcpListener::bind(("127.0.0.1", port))
        .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
    let port = listener.local_addr().map_err(|e| e.to_string())?.port();
    std::thread::spawn(move || {
        for stream in listener.incoming().flatten() {
            let root = root.clone();
            std::thread::spawn(move || static_files::answer(stream, &root));
        }
    });
    Ok(port)
}

/// `cargo xtask serve [--dev] [--port N]`: builds, then serves until interrupted.
pub fn serve(args: &[String]) -> Result<(), String> {
    let mut profile = Profile::Release;
    let mut port = 8080u16;
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        match arg.as_str() {
            "--dev" => profile = Profile::Dev,
            "--port" => {
                let value = it.next().ok_or("--port needs a number")?;
                port = value
                    .parse()
                    .map_err(|_| format!("--port '{value}' is not a port number (0–65535)"))?;
            }
            other => {
                return Err(format!(
                    "unknown option '{other}' for serve (valid: --dev, --port N)"
                ));
            }
        }
    }
    build_web(profile)?;
    let port = serve_in_background(port)?;
    println!("stereoflight is served at http://127.0.0.1:{port}/ (Ctrl-C stops)");
    loop {
        std::thread::park();
    }
}
