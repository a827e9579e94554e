//! Saving a file the app made (a flight recording, its CSV export, a picture): the system's save
//! dialog natively (rfd, on its own thread so the frames go on), a download in the browser. What
//! happened is kept in a [`SaveStatus`] the panels show ("saved to …", or why not).

use std::sync::{Arc, Mutex};

use eframe::egui;

/// Why a file was not saved.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SaveError {
    /// The file's contents could not be made (a recording that cannot be flown again, a
    /// picture that cannot be encoded).
    #[error("cannot make the {what}: {reason}")]
    Make { what: &'static str, reason: String },
    /// The chosen file could not be written.
    #[error("cannot write {path}: {reason}")]
    Write { path: String, reason: String },
    /// The browser refused the download at this step.
    #[error("the browser refused the download ({0})")]
    Download(&'static str),
}

/// The last save's outcome, written by the saving thread or task, read by the UI.
#[derive(Debug, Clone, Default)]
pub struct SaveStatus(Arc<Mutex<Option<Result<String, SaveError>>>>);

impl SaveStatus {
    /// "saved to …" or the error, if a save has finished.
    pub fn get(&self) -> Option<Result<String, SaveError>> {
        self.0.lock().ok().and_then(|s| s.clone())
    }

    fn set(&self, outcome: Result<String, SaveError>) {
        if let Ok(mut s) = self.0.lock() {
            *s = Some(outcome);
        }
    }
}

/// Makes a file's bytes (run once the user has chosen where; natively on the saving thread).
pub type MakeBytes = Box<dyn FnOnce() -> Result<Vec<u8>, SaveError> + Send>;

/// What a save writes: its suggested file name, the kind of file, and the bytes (made when
/// the user has chosen where, so a cancelled dialog costs nothing).
pub struct SaveRequest {
    pub file_name: String,
    /// The dialog's filter ("CSV", "PNG") and its extension.
    pub kind: (&'static str, &'static str),
    /// The browser's MIME type of the download.
    pub mime: &'static str,
    pub bytes: MakeBytes,
}

/// Saves `request`, reporting to `status`.
#[cfg(not(target_arch = "wasm32"))]
pub fn save(request: SaveRequest, status: SaveStatus, ctx: egui::Context) {
    std::thread::spawn(move || {
        let Some(path) = rfd::FileDialog::new()
            .set_file_name(&request.file_name)
            .add_filter(request.kind.0, &[request.kind.1])
            .save_file()
        else {
            return;
        };
        let outcome = (request.bytes)().and_then(|bytes| {
            std::fs::write(&path, &bytes)
                .map(|()| format!("saved {} to {}", size_text(bytes.len()), path.display()))
                .map_err(|e| SaveError::Write {
                    path: path.display().to_string(),
                    reason: e.to_string(),
                })
        });
        status.set(outcome);
        ctx.request_repaint();
    });
}

/// Saves `request` as a download, reporting to `status`.
#[cfg(target_arch = "wasm32")]
pub fn save(request: SaveRequest, status: SaveStatus, ctx: egui::Context) {
    let outcome = (request.bytes)().and_then(|bytes| {
        download(&request.file_name, request.mime, &bytes).map(|()| {
            format!(
                "downloaded {} as {}",
                size_text(bytes.len()),
                request.file_name
            )
        })
    });
    status.set(outcome);
    ctx.request_repaint();
}

/// Hands `bytes` to the browser as a download named `file_name`.
#[cfg(target_arch = "wasm32")]
pub fn download(file_name: &str, mime: &str, bytes: &[u8]) -> Result<(), SaveError> {
    use wasm_bindgen::JsCast;
    let fail = SaveError::Download;
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|_| fail("Blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("object URL"))?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no document"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("link"))?
        .dyn_into()
        .map_err(|_| fail("link"))?;
    anchor.set_href(&url);
    anchor.set_download(file_name);
    anchor.click();
    // The download has its own reference to the blob by now.
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// "1.2 MB", "640 kB", "312 bytes".
pub fn size_text(bytes: usize) -> String {
    match bytes {
        b if b >= 1_000_000 => format!("{:.1} MB", b as f64 / 1e6),
        b if b >= 1_000 => format!("{:.0} kB", b as f64 / 1e3),
        b => format!("{b} bytes"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_as_people_say_them() {
        assert_eq!(size_text(312), "312 bytes");
        assert_eq!(size_text(640_400), "640 kB");
        assert_eq!(size_text(181_000_000), "181.0 MB");
    }
}
