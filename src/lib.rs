//! stereoflight: a fixed-wing aircraft flown through the vertical, with its attitude in the
//! extended Euler angles of "Mathematical Simulation of Near-Vertical Flight of Fixed-Wing
//! Aircraft": Euler angles in normal flight, zenith coordinates nose-up, nadir coordinates
//! nose-down, switched so that no singularity is ever met.
//!
//! The simulation core ([`attitude`], [`dynamics`], [`aircraft`], [`autopilot`], [`sim`],
//! [`scenario`], [`sphere`], [`options`]) is pure f64 `nalgebra` and knows nothing of rendering
//! or the browser; [`scene`] and [`render`] sit behind the default `app` feature.

pub mod aircraft;
pub mod app_model;
pub mod attitude;
pub mod autopilot;
/// The command line (not in the browser build).
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod dynamics;
mod named_enum;
pub mod options;
pub mod scenario;
pub mod sim;
pub mod sphere;

#[cfg(feature = "app")]
pub mod app;
#[cfg(feature = "app")]
pub mod render;
#[cfg(feature = "app")]
pub mod scene;
#[cfg(feature = "app")]
pub mod ui;
#[cfg(target_arch = "wasm32")]
mod wasm_hypot;
#[cfg(all(feature = "app", target_arch = "wasm32"))]
pub mod web;
