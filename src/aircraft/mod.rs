//! The aircraft: its data (from `assets/aircraft/*.toml`), its full-envelope forces and
//! moments, its controls, and trim for level flight.

// Part of the library's public API: every public item says what it is.
#![warn(missing_docs)]

pub mod aero;
pub mod controls;
pub mod definition;
pub mod trim;

pub use aero::{AirData, air_angles};
pub use controls::{ControlInputs, Surfaces};
pub use definition::{Aircraft, AircraftError, builtin_names};
pub use trim::{Trim, TrimError};
