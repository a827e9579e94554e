//! Python virtual environments under target/tools, each made once for a list of pinned
//! packages and made again when the list changes (Debian's python3 needs python3-venv for them;
//! installed when run as root).

use std::path::PathBuf;
use std::process::Command;

use crate::{apt_install, run, target_dir};

/// The file in a venv that holds the packages it was made with.
const STAMP: &str = "stereoflight-packages.txt";

/// The venv target/tools/`name` with `packages` (pip requirement lines) installed: its folder.
pub fn venv(name: &str, packages: &[&str]) -> Result<PathBuf, String> {
    let dir = target_dir().join("tools").join(name);
    let wanted = packages.join("\n");
    let stamp = dir.join(STAMP);
    if dir.join("bin/python").exists() && std::fs::read_to_string(&stamp).is_ok_and(|s| s == wanted)
    {
        return Ok(dir);
    }
    let make = || {
        let mut command = Command::new("python3");
        command.args(["-m", "venv", "--clear"]).arg(&dir);
        run(command)
    };
    if make().is_err() {
        match apt_install(&["python3-venv"]) {
            Some(result) => result?,
            None => {
                return Err(format!(
                    "target/tools/{name} needs python3 with venv: sudo apt-get install python3-venv"
                ));
            }
        }
        make()?;
    }
    let mut pip = Command::new(dir.join("bin/pip"));
    // Without compiling every module of every package to bytecode up front (half of the
    // install's time for JupyterLab's): what runs is compiled when it is first imported.
    pip.args([
        "install",
        "--quiet",
        "--disable-pip-version-check",
        "--no-compile",
    ])
    .args(packages);
    run(pip)?;
    std::fs::write(&stamp, wanted).map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    Ok(dir)
}
