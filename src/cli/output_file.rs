//! Output files written whole or not at all: the bytes go to a temporary file beside the
//! target, which is renamed over it only once everything is written, so a full disk or a
//! failed run leaves the old file as it was and no truncated one.

use std::io::Write;
use std::path::Path;

use super::CliError;

/// Writes `bytes` to `path` atomically (a rename on the same file system).
pub(super) fn write_whole(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let shown = path.display();
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| CliError::Usage(format!("'{shown}' names no file")))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let partial = dir.join(format!(".{name}.partial-{}", std::process::id()));
    let written = std::fs::File::create(&partial)
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
        .and_then(|()| std::fs::rename(&partial, path));
    written.map_err(|e| {
        std::fs::remove_file(&partial).ok();
        CliError::Failure(format!("cannot write '{shown}': {e}"))
    })
}

/// Refuses an output that is one of the command's inputs (it would be destroyed).
pub(super) fn not_an_input(out: &Path, input: &Path) -> Result<(), CliError> {
    let same = match (std::fs::canonicalize(out), std::fs::canonicalize(input)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if same {
        return Err(CliError::Usage(format!(
            "--out '{}' is the input file; choose another name",
            out.display()
        )));
    }
    Ok(())
}
