//! stereoflight: a fixed-wing aircraft flown through the vertical, with its attitude in the
//! extended Euler angles of "Mathematical Simulation of Near-Vertical Flight of Fixed-Wing
//! Aircraft": Euler angles in normal flight, zenith coordinates nose-up, nadir coordinates
//! nose-down, switched so that no singularity is ever met.
//!
//! The simulation core ([`attitude`], [`scenario`]) is pure f64 `nalgebra` and knows nothing of
//! rendering or the browser.

pub mod aircraft;
pub mod attitude;
pub mod autopilot;
pub mod cli;
pub mod dynamics;
#[cfg(feature = "app")]
pub mod render;
pub mod scenario;
#[cfg(feature = "app")]
pub mod scene;
pub mod sim;
pub mod sphere;
