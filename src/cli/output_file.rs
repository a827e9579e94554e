//! Output files written whole or not at all: the bytes go to a temporary file beside the
//! target, which is renamed over it only once everything is written, so a full disk or a
//! failed run leaves the old file as it was and no truncated one.

use std::io::Write;
use std::path::Path;

use super::CliError;

/// Writes `bytes` to `path` atomically (a rename on the same file system).
#[cfg(feature = "app")]
pub(super) fn write_whole(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    write_streamed(path, |w| {
        w.write_all(bytes)
            .map_err(|e| CliError::Failure(format!("cannot write '{}': {e}", path.display())))
    })
}

/// Lets `write` stream into a temporary file beside `path`, buffered, and renames it over `path`
/// only when `write` succeeded and everything reached the disk; otherwise the temporary file is
/// removed and `path` is left as it was.
pub(super) fn write_streamed<T>(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<T, CliError>,
) -> Result<T, CliError> {
    let shown = path.display();
    let cannot = |e: std::io::Error| CliError::Failure(format!("cannot write '{shown}': {e}"));
    // A symbolic link is followed: the file it names is written (whole), the link kept.
    let resolved;
    let path = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            resolved = std::fs::canonicalize(path).map_err(|e| {
                CliError::Usage(format!(
                    "--out '{shown}' is a symbolic link to a file that cannot be reached ({e})"
                ))
            })?;
            resolved.as_path()
        }
        _ => path,
    };
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => {
            return Err(CliError::Failure(format!(
                "cannot write '{shown}': it is a folder; name a file in it"
            )));
        }
        // A device, a FIFO or a socket (/dev/stdout, a named pipe) is written to as it is:
        // renaming a file over it would replace it.
        Ok(m) if !m.is_file() => {
            let file = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(cannot)?;
            let mut buffered = std::io::BufWriter::with_capacity(1 << 16, file);
            let value = write(&mut buffered)?;
            buffered
                .flush()
                .map_err(|e| cannot(std::io::Error::other(e.to_string())))?;
            return Ok(value);
        }
        _ => {}
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| CliError::Usage(format!("'{shown}' names no file")))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let partial = dir.join(format!(".{name}.partial-{}", std::process::id()));
    let (file, _removed_on_interrupt) = Partial::create(&partial).map_err(cannot)?;
    let mut buffered = std::io::BufWriter::with_capacity(1 << 16, file);
    let result = write(&mut buffered).and_then(|value| {
        let file = buffered
            .into_inner()
            .map_err(|e| cannot(std::io::Error::other(e.to_string())))?;
        file.sync_all()
            .and_then(|()| std::fs::rename(&partial, path))
            .map_err(cannot)?;
        Ok(value)
    });
    if result.is_err() {
        std::fs::remove_file(&partial).ok();
    }
    result
}

/// The temporary files being written, removed if the user interrupts the command (Ctrl-C):
/// an interrupted run leaves nothing behind, as a failed one does.
static PARTIALS: std::sync::Mutex<Vec<std::path::PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Removes the temporary files being written and ends the process, as an interrupt (Ctrl-C)
/// does; a command with its own interrupt handler calls it on the interrupt that should end it.
pub(super) fn interrupted() -> ! {
    let partials = PARTIALS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    for p in partials.iter() {
        std::fs::remove_file(p).ok();
    }
    eprintln!("stereoflight: interrupted; no output written");
    std::process::exit(130);
}

/// A temporary file registered for removal on interrupt while it lives.
struct Partial(std::path::PathBuf);

impl Partial {
    /// Creates the file at `path` and registers it, both under the registry's lock: an interrupt
    /// handled at any moment either finds the file registered or runs before it exists, so
    /// none is left behind.
    fn create(path: &Path) -> std::io::Result<(std::fs::File, Self)> {
        static HANDLER: std::sync::Once = std::sync::Once::new();
        HANDLER.call_once(|| {
            // If no handler can be set (one is already), Ctrl-C ends the process as before.
            ctrlc::set_handler(|| interrupted()).ok();
        });
        let mut partials = PARTIALS
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        partials.push(path.to_path_buf());
        match std::fs::File::create(path) {
            Ok(file) => Ok((file, Self(path.to_path_buf()))),
            Err(e) => {
                partials.pop();
                Err(e)
            }
        }
    }
}

impl Drop for Partial {
    fn drop(&mut self) {
        if let Ok(mut partials) = PARTIALS.lock() {
            partials.retain(|p| p != &self.0);
        }
    }
}

/// Whether `--out` names a JSON file (else CSV): by its extension, `.csv` or `.json` in any
/// case, anything else refused with the valid ones.
pub(super) fn is_json(out: &Path) -> Result<bool, CliError> {
    let extension = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match extension.as_deref() {
        Some("csv") => Ok(false),
        Some("json") => Ok(true),
        other => Err(CliError::Usage(format!(
            "--out '{}' has extension {:?}; valid: .csv, .json",
            out.display(),
            other.unwrap_or_default()
        ))),
    }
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
