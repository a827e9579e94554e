//! What the app hands out: a file saved (a flight recording, its CSV export, a picture of the
//! views: the save dialog or a download, `save_file`), a link to the moment copied, and the
//! picture of the views the page's `snapshot()` or "Save picture…" asked for.

use eframe::egui;

use super::{save_file, snapshot};
use crate::app_model::AppModel;
use crate::options::{AppView, UiMode};

/// Who asked for a picture of the views.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SnapshotFor {
    /// "Save picture…": the save dialog, or a download.
    Save,
    /// The page's `snapshot()`.
    Page,
}

/// The saves, links and pictures of one app instance.
#[derive(Debug, Default)]
pub struct Outbox {
    /// How the last save of a file went.
    pub save_status: save_file::SaveStatus,
    /// The page a shared link opens (the web app's `index.html`); natively a link is the
    /// `stereoflight app` command line.
    pub link_base: Option<String>,
    /// When the last link was copied (the top bar says so for a moment), s ago.
    link_copied: Option<f64>,
    /// A picture of the views asked for this frame, and who wants it.
    pub snapshot_wanted: Option<SnapshotFor>,
}

/// How long the top bar says "copied" after a link was copied, s.
const COPIED_SHOWN_S: f64 = 3.0;

impl Outbox {
    /// A link to this moment: the page with the options that show it again (natively, the
    /// command that opens it).
    pub fn share_link(&self, model: &AppModel, view: AppView, mode: UiMode) -> String {
        let query = model.moment_query(view, mode);
        match &self.link_base {
            Some(base) => format!("{base}?{query}"),
            None => format!("stereoflight app \"{query}\""),
        }
    }

    /// A link was copied just now.
    pub fn link_copied(&mut self) {
        self.link_copied = Some(0.0);
    }

    /// Whether to say "copied" this frame, `dt` s after the last.
    pub fn show_link_copied(&mut self, dt: f64) -> bool {
        let Some(age) = &mut self.link_copied else {
            return false;
        };
        *age += dt;
        if *age < COPIED_SHOWN_S {
            true
        } else {
            self.link_copied = None;
            false
        }
    }

    /// Hands a finished picture of the views to whoever asked: the save dialog (or a
    /// download), or the page (returned).
    pub fn snapshot_taken(
        &self,
        ctx: &egui::Context,
        purpose: SnapshotFor,
        png: Result<Vec<u8>, snapshot::PictureError>,
    ) -> Option<Result<Vec<u8>, snapshot::PictureError>> {
        match purpose {
            SnapshotFor::Page => Some(png),
            SnapshotFor::Save => {
                save_file::save(
                    save_file::SaveRequest {
                        file_name: "stereoflight-views.png".into(),
                        kind: ("PNG", "png"),
                        mime: "image/png",
                        bytes: Box::new(move || {
                            png.map_err(|e| save_file::SaveError::Make {
                                what: "picture",
                                reason: e.to_string(),
                            })
                        }),
                    },
                    self.save_status.clone(),
                    ctx.clone(),
                );
                None
            }
        }
    }

    /// Saves the live flight's recording (its own file, or `export`ed as simulate's CSV).
    pub fn save_recording(&self, ctx: &egui::Context, model: &AppModel, export: bool) {
        let recording = model.recording().clone();
        let stem = format!("stereoflight-{}", model.sim().aircraft().name);
        let (file_name, bytes): (String, save_file::MakeBytes) = if export {
            (
                format!("{stem}-states.csv"),
                Box::new(move || {
                    let mut out = Vec::new();
                    recording
                        .write_simulate_csv(&mut out)
                        .map(|()| out)
                        .map_err(|e| save_file::SaveError::Make {
                            what: "CSV",
                            reason: e.to_string(),
                        })
                }),
            )
        } else {
            (
                format!("{stem}-flight.csv"),
                Box::new(move || {
                    let mut out = Vec::new();
                    recording
                        .write(&mut out, |_, _| {})
                        .map(|()| out)
                        .map_err(|e| save_file::SaveError::Make {
                            what: "recording",
                            reason: e.to_string(),
                        })
                }),
            )
        };
        save_file::save(
            save_file::SaveRequest {
                file_name,
                kind: ("CSV", "csv"),
                mime: "text/csv",
                bytes,
            },
            self.save_status.clone(),
            ctx.clone(),
        );
    }

    /// Saves what the live source sent so far as this program's CSV (which `stereoflight log`
    /// and the app read).
    pub fn save_live_recording(&self, ctx: &egui::Context, model: &AppModel) {
        let Some(text) = model.live_recording() else {
            return;
        };
        save_file::save(
            save_file::SaveRequest {
                file_name: "stereoflight-live.csv".to_string(),
                kind: ("CSV", "csv"),
                mime: "text/csv",
                bytes: Box::new(move || Ok(text.into_bytes())),
            },
            self.save_status.clone(),
            ctx.clone(),
        );
    }
}
