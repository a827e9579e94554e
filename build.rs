//! Converts the built-in aircraft, `assets/aircraft/*.toml` (the files that give each number its
//! source), to JSON in OUT_DIR, which `src/aircraft/definition.rs` embeds: the program reads
//! its built-in aircraft with serde_json and the web build carries no TOML parser.

use std::path::PathBuf;

const AIRCRAFT: [&str; 2] = ["extra300", "aerosonde"];

fn main() {
    let out =
        PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("aircraft");
    std::fs::create_dir_all(&out).expect("OUT_DIR is writable");
    for name in AIRCRAFT {
        let path = format!("assets/aircraft/{name}.toml");
        println!("cargo::rerun-if-changed={path}");
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let value: toml::Value = toml::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        let json = serde_json::to_string(&value).expect("a TOML document is a JSON value");
        std::fs::write(out.join(format!("{name}.json")), json).expect("OUT_DIR is writable");
    }
}
