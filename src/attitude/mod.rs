//! The paper's attitude mathematics in f64: Euler angles, nadir and zenith coordinates (the
//! *extended Euler angles*), quaternions, the conversions among them, their kinematics and the
//! switching scheme that avoids every singularity.
//!
//! Frames: Earth NED, body FRD; `R = earth_from_body = Rz(ψ)·Ry(θ)·Rx(φ)`; body rates (p, q, r)
//! with `dR/dt = R [ω]×`. All angles in radians. Equation numbers refer to the paper
//! "Mathematical Simulation of Near-Vertical Flight of Fixed-Wing Aircraft"; `docs/spec/formulas.md`
//! lists every one used, with the corrections to the paper's printed text.

// Part of the library's public API: every public item says what it is.
#![warn(missing_docs)]

pub mod angle;
pub mod chart;
pub mod conditioning;
pub mod euler;
pub mod exact;
pub mod integrator;
pub mod nadir;
pub mod ode;
pub mod quaternion;
pub mod switch_log;
pub mod switching;
pub mod zenith;

pub use chart::{Attitude, Chart, ChartCoordinates, ChartSingular, Representations};
pub use conditioning::{ChartDigitsLost, EulerConditioning};
pub use euler::Euler;
pub use integrator::AttitudeIntegrator;
pub use nadir::Nadir;
pub use ode::{OdeState, rk4_step};
pub use quaternion::Quaternion;
pub use switch_log::SwitchLog;
pub use switching::{ChartSwitch, ChartSwitching, ConfigError, Scheme, SwitchingConfig};
pub use zenith::Zenith;
