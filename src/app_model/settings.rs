//! What a user may change of an app instance's flight, and the refusal of a change.

use crate::attitude::{ConfigError, Scheme, SwitchingConfig};
use crate::notice::Notice;
use crate::sim::BadTimeScale;

/// The steps compare mode offers, s: the app's own 1/240 s and coarser ones, where plain Euler
/// integration through the vertical visibly fails.
pub const COMPARE_STEPS: [f64; 4] = [1.0 / 240.0, 1.0 / 60.0, 1.0 / 30.0, 1.0 / 15.0];

/// What the user may change.
#[derive(Debug, Clone, PartialEq)]
pub struct AppSettings {
    pub aircraft: String,
    /// Speed of the trimmed start, m/s.
    pub trim_speed: f64,
    pub scheme: Scheme,
    pub threshold_deg: f64,
    pub hysteresis_deg: f64,
    /// Fly an Euler-only twin beside the extended-Euler run.
    pub compare: bool,
    /// Step of both runs in compare mode, s.
    pub compare_dt: f64,
}

impl AppSettings {
    /// The switching configuration these settings ask for.
    pub(super) fn switching(&self) -> Result<SwitchingConfig, ConfigError> {
        SwitchingConfig::from_degrees(self.threshold_deg, self.hysteresis_deg)
    }

    /// The same, or the notice a page option gets when it is refused.
    pub(super) fn switching_or_notice(&self) -> Result<SwitchingConfig, Notice> {
        self.switching().map_err(|e| Notice {
            key: "threshold".into(),
            message: format!("{e}; using the default"),
        })
    }
}

/// A settings change that could not be applied (the old settings stay).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingsError {
    /// Θ or the hysteresis out of range.
    #[error(transparent)]
    Switching(#[from] ConfigError),
    #[error(transparent)]
    UnknownAircraft(crate::named_enum::UnknownName),
    /// No trim exists at that speed (or it is not a number).
    #[error("the {aircraft} does not trim at {speed} m/s")]
    NoTrim { aircraft: String, speed: f64 },
    #[error("compare step {0} s is not one of {COMPARE_STEPS:?}")]
    CompareStep(f64),
    #[error(transparent)]
    TimeScale(#[from] BadTimeScale),
    /// A log's replay speed out of range.
    #[error("replay speed {} is out of range (allowed {min}–{max})", crate::number_text::Shown(*.0), min = super::replay::MIN_REPLAY_SCALE, max = super::replay::MAX_REPLAY_SCALE)]
    ReplayScale(f64),
}
