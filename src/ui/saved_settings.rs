//! The user's settings kept between runs: a JSON text per key, in the browser's `localStorage`,
//! natively in a file per key in the user's data folder (`~/.local/share/stereoflight/` on
//! Linux, `~/Library/Application Support/stereoflight/` on macOS, `%APPDATA%\stereoflight\` on
//! Windows).
//!
//! Our own rather than eframe's `persistence` feature: that one stores every value as RON and
//! compiles egui's serde support in, which put 233 kB of `ron` alone into the wasm (before
//! wasm-opt) for one JSON string, and took the web build past its 2.5 MB (gzipped) goal.

/// Why a setting could not be kept for the next visit.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum StoreError {
    #[error("the browser gives this page no localStorage")]
    NoLocalStorage,
    #[error("localStorage refused it ({0})")]
    Refused(String),
    #[error("this system names no data folder")]
    NoDataFolder,
    #[error("cannot create {path}: {reason}")]
    CreateFolder { path: String, reason: String },
    #[error("cannot write {path}: {reason}")]
    Write { path: String, reason: String },
    #[error("the settings cannot be written as JSON: {0}")]
    NotJson(String),
}

/// Where texts are kept by key.
pub trait SettingsStore {
    fn get(&self, key: &str) -> Option<String>;
    /// Keeps `value`; says why not when it cannot (a browser in private mode, a read-only
    /// folder).
    fn set(&mut self, key: &str, value: &str) -> Result<(), StoreError>;
}

/// The platform's store: `localStorage` in the browser.
#[cfg(target_arch = "wasm32")]
#[derive(Debug, Default, Clone, Copy)]
pub struct PlatformStore {}

/// The platform's store: a file per key in a folder (by default `stereoflight/` in the user's
/// data folder).
#[cfg(not(target_arch = "wasm32"))]
#[derive(Debug, Clone)]
pub struct PlatformStore {
    folder: Option<std::path::PathBuf>,
}

#[cfg(not(target_arch = "wasm32"))]
impl Default for PlatformStore {
    fn default() -> Self {
        Self {
            folder: dirs::data_dir().map(|d| d.join("stereoflight")),
        }
    }
}

#[cfg(target_arch = "wasm32")]
impl PlatformStore {
    fn storage() -> Option<web_sys::Storage> {
        web_sys::window()?.local_storage().ok().flatten()
    }
}

#[cfg(target_arch = "wasm32")]
impl SettingsStore for PlatformStore {
    fn get(&self, key: &str) -> Option<String> {
        Self::storage()?.get_item(key).ok().flatten()
    }

    fn set(&mut self, key: &str, value: &str) -> Result<(), StoreError> {
        let storage = Self::storage().ok_or(StoreError::NoLocalStorage)?;
        storage
            .set_item(key, value)
            .map_err(|e| StoreError::Refused(format!("{e:?}")))
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl PlatformStore {
    /// A store in `folder` instead of the data folder.
    pub fn in_folder(folder: impl Into<std::path::PathBuf>) -> Self {
        Self {
            folder: Some(folder.into()),
        }
    }

    /// The file that keeps `key` (`stereoflight.input` → `…/stereoflight/input.json`).
    pub fn path(&self, key: &str) -> Option<std::path::PathBuf> {
        let name = key.strip_prefix("stereoflight.").unwrap_or(key);
        Some(self.folder.as_ref()?.join(format!("{name}.json")))
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl SettingsStore for PlatformStore {
    fn get(&self, key: &str) -> Option<String> {
        std::fs::read_to_string(self.path(key)?).ok()
    }

    fn set(&mut self, key: &str, value: &str) -> Result<(), StoreError> {
        let path = self.path(key).ok_or(StoreError::NoDataFolder)?;
        if let Some(folder) = path.parent() {
            std::fs::create_dir_all(folder).map_err(|e| StoreError::CreateFolder {
                path: folder.display().to_string(),
                reason: e.to_string(),
            })?;
        }
        std::fs::write(&path, value).map_err(|e| StoreError::Write {
            path: path.display().to_string(),
            reason: e.to_string(),
        })
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn a_text_is_kept_in_a_file_per_key_and_read_back() {
        let folder =
            std::env::temp_dir().join(format!("stereoflight-settings-{}", std::process::id()));
        let mut store = PlatformStore::in_folder(folder.join("stereoflight"));
        assert_eq!(store.get("stereoflight.input"), None);
        store.set("stereoflight.input", "{\"a\":1}").unwrap();
        assert_eq!(
            store.get("stereoflight.input").as_deref(),
            Some("{\"a\":1}")
        );
        assert!(folder.join("stereoflight/input.json").is_file());
        store.set("stereoflight.input", "{}").unwrap();
        assert_eq!(store.get("stereoflight.input").as_deref(), Some("{}"));
        // A folder that cannot be made: said, not panicked.
        std::fs::write(folder.join("file"), "").unwrap();
        let mut blocked = PlatformStore::in_folder(folder.join("file/below"));
        let why = blocked.set("stereoflight.input", "{}").unwrap_err();
        assert!(why.to_string().starts_with("cannot create"), "{why}");
        std::fs::remove_dir_all(&folder).unwrap();
    }
}
