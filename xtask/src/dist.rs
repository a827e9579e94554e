//! `dist`: the package for authors, `dist/stereoflight-VERSION/` and its npm tarball.
//!
//! The folder holds the built browser app (`web/pkg/`), the embedding module with its
//! TypeScript declarations, the iframe page and the whole app, a `package.json` with ES-module
//! `exports` and `types`, `integrity.json` (each file's SHA-384 as an `integrity` attribute
//! takes it), a README with the three ways to embed (its hashes filled in), the licences and
//! the examples for docs tools (`web/package/`). The WebAssembly module's hash is written into
//! the packaged `stereoflight.js`, which fetches the module with it, so the hash on the page's
//! script tag covers the module too. The tarball is `npm pack`'s, so what `npm install` takes.

use std::path::{Path, PathBuf};
use std::process::Command;

use base64::Engine;
use sha2::{Digest, Sha384};

use crate::files::{copy, copy_tree, files_under};
use crate::web::{Profile, build_web, web_dir};
use crate::{root, run, succeeds};

/// The web files the package carries, from `web/` (and all of `web/pkg/`).
const WEB_FILES: [&str; 16] = [
    "stereoflight.js",
    "stereoflight/budget.js",
    "stereoflight/element.js",
    "stereoflight/instance.js",
    "stereoflight/loader.js",
    "stereoflight/live_socket.js",
    "stereoflight/log_source.js",
    "stereoflight/options.js",
    "stereoflight.d.ts",
    "embed.html",
    "embed.js",
    "embed.css",
    "index.html",
    "main.js",
    "app.css",
    "favicon.svg",
];

/// The module that fetches the WebAssembly, and its line the package fills with the hash.
const WASM_LOADER: &str = "stereoflight/loader.js";
const WASM_INTEGRITY_LINE: &str = "const WASM_INTEGRITY = '';";

/// A package made: its folder and its tarball.
pub struct Package {
    pub dir: PathBuf,
    pub tarball: PathBuf,
}

/// `cargo xtask dist [--dev]`: the release build (LTO, wasm-opt) unless `--dev`, packaged in
/// `dist/`.
pub fn dist(args: &[String]) -> Result<(), String> {
    let profile = match args {
        [] => Profile::Release,
        [flag] if flag == "--dev" => Profile::Dev,
        other => return Err(format!("dist takes --dev or nothing, got {other:?}")),
    };
    build_web(profile)?;
    let package = assemble(&root().join("dist"))?;
    println!(
        "xtask: the package is {} and {}",
        package.dir.display(),
        package.tarball.display()
    );
    Ok(())
}

/// The version in the root `Cargo.toml`'s `[package]`.
pub fn version() -> Result<String, String> {
    let path = root().join("Cargo.toml");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut in_package = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_package = line == "[package]";
        } else if in_package && let Some(value) = line.strip_prefix("version") {
            let value = value
                .trim_start()
                .strip_prefix('=')
                .unwrap_or_default()
                .trim();
            return Ok(value.trim_matches('"').to_string());
        }
    }
    Err(format!("no version in the [package] of {}", path.display()))
}

/// `bytes`' SHA-384 as an `integrity` attribute takes it.
pub fn integrity(bytes: &[u8]) -> String {
    let digest = Sha384::digest(bytes);
    format!(
        "sha384-{}",
        base64::engine::general_purpose::STANDARD.encode(digest)
    )
}

/// Packages the app built in `web/pkg/` as `out/stereoflight-VERSION/` and
/// `out/stereoflight-VERSION.tgz` (both made anew).
pub fn assemble(out: &Path) -> Result<Package, String> {
    let version = version()?;
    let name = format!("stereoflight-{version}");
    let dir = out.join(&name);
    if dir.exists() {
        std::fs::remove_dir_all(&dir)
            .map_err(|e| format!("cannot remove the old {}: {e}", dir.display()))?;
    }
    let web = web_dir();
    let wasm = web.join("pkg/stereoflight_bg.wasm");
    let wasm_bytes = std::fs::read(&wasm).map_err(|e| {
        format!(
            "cannot read {} ({e}): build the app first (cargo xtask build-web)",
            wasm.display()
        )
    })?;
    copy_tree(&web.join("pkg"), &dir.join("pkg"))?;
    for file in WEB_FILES {
        copy(&web.join(file), &dir.join(file))?;
    }
    // The module fetches the WebAssembly with its hash.
    let module = dir.join(WASM_LOADER);
    let text = std::fs::read_to_string(&module).map_err(|e| e.to_string())?;
    if text.matches(WASM_INTEGRITY_LINE).count() != 1 {
        return Err(format!(
            "web/{WASM_LOADER} must hold the line `{WASM_INTEGRITY_LINE}` once, for the package to fill"
        ));
    }
    let filled = text.replace(
        WASM_INTEGRITY_LINE,
        &format!("const WASM_INTEGRITY = '{}';", integrity(&wasm_bytes)),
    );
    std::fs::write(&module, filled).map_err(|e| e.to_string())?;
    copy_tree(&root().join("web/package/examples"), &dir.join("examples"))?;
    for licence in ["LICENSE-MIT", "LICENSE-APACHE"] {
        copy(&root().join(licence), &dir.join(licence))?;
    }
    // The wasm carries three fonts (subsets of Ubuntu Light, Hack and DejaVu Sans), each under
    // its own licence, which must go with it.
    for licence in ["UFL.txt", "Hack-LICENSE.txt", "DejaVu-LICENSE.txt"] {
        copy(
            &root().join("assets/fonts").join(licence),
            &dir.join("fonts").join(licence),
        )?;
    }
    std::fs::write(dir.join("package.json"), package_json(&version)).map_err(|e| e.to_string())?;
    // The README quotes hashes of the files above, then is hashed with them.
    let mut hashes: Vec<(String, String)> = Vec::new();
    for file in files_under(&dir)? {
        let bytes = std::fs::read(dir.join(&file)).map_err(|e| e.to_string())?;
        hashes.push((file, integrity(&bytes)));
    }
    let readme = fill_readme(&version, &hashes)?;
    std::fs::write(dir.join("README.md"), &readme).map_err(|e| e.to_string())?;
    hashes.push(("README.md".into(), integrity(readme.as_bytes())));
    hashes.sort();
    let entries: Vec<String> = hashes
        .iter()
        .map(|(file, hash)| format!("    \"{file}\": \"{hash}\""))
        .collect();
    std::fs::write(
        dir.join("integrity.json"),
        format!(
            "{{\n  \"algorithm\": \"sha384\",\n  \"files\": {{\n{}\n  }}\n}}\n",
            entries.join(",\n")
        ),
    )
    .map_err(|e| e.to_string())?;
    let tarball = pack(&dir, out, &name)?;
    Ok(Package { dir, tarball })
}

/// The package's manifest: an ES module with its types; the element's definition is a side
/// effect of importing it.
fn package_json(version: &str) -> String {
    format!(
        r#"{{
  "name": "stereoflight",
  "version": "{version}",
  "description": "A live aircraft flying through the vertical, its attitude on the sphere S and in the extended Euler angles (Euler, nadir and zenith charts with switching), for any page: <stereo-flight>, mount() or an iframe",
  "license": "MIT OR Apache-2.0",
  "type": "module",
  "main": "./stereoflight.js",
  "types": "./stereoflight.d.ts",
  "exports": {{
    ".": {{
      "types": "./stereoflight.d.ts",
      "default": "./stereoflight.js"
    }},
    "./embed.html": "./embed.html",
    "./embed.js": "./embed.js",
    "./index.html": "./index.html",
    "./pkg/*": "./pkg/*",
    "./stereoflight/*": "./stereoflight/*",
    "./integrity.json": "./integrity.json",
    "./package.json": "./package.json"
  }},
  "sideEffects": ["./stereoflight.js", "./stereoflight/element.js"],
  "keywords": ["attitude", "euler-angles", "stereographic-projection", "flight-mechanics", "webassembly", "web-component"]
}}
"#
    )
}

/// `web/package/README.md` with `{{version}}` and each `{{integrity:FILE}}` filled in.
fn fill_readme(version: &str, hashes: &[(String, String)]) -> Result<String, String> {
    let path = root().join("web/package/README.md");
    let mut text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?
        .replace("{{version}}", version);
    while let Some(start) = text.find("{{integrity:") {
        let end = text[start..]
            .find("}}")
            .map(|e| start + e)
            .ok_or("an unclosed {{integrity: in web/package/README.md")?;
        let file = &text[start + "{{integrity:".len()..end];
        let hash = hashes
            .iter()
            .find(|(f, _)| f == file)
            .map(|(_, h)| h.clone())
            .ok_or_else(|| format!("web/package/README.md names {file}, not in the package"))?;
        text.replace_range(start..end + 2, &hash);
    }
    Ok(text)
}

/// `npm pack` of `dir` into `out`; returns the tarball.
fn pack(dir: &Path, out: &Path, name: &str) -> Result<PathBuf, String> {
    if !succeeds("npm", &["--version"]) {
        return Err(
            "the package's tarball is made by npm pack: install npm (sudo apt-get install npm)"
                .into(),
        );
    }
    let tarball = out.join(format!("{name}.tgz"));
    if tarball.exists() {
        std::fs::remove_file(&tarball).map_err(|e| e.to_string())?;
    }
    let mut npm = Command::new("npm");
    npm.args(["pack", "--silent", "--pack-destination"])
        .arg(out)
        .current_dir(dir);
    run(npm)?;
    if !tarball.exists() {
        return Err(format!("npm pack did not write {}", tarball.display()));
    }
    Ok(tarball)
}
