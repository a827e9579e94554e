//! Rigid-body 6-DOF flight dynamics: Newton–Euler equations with the full inertia tensor, the ISA
//! atmosphere, and one RK4 over the whole state with the attitude in the extended Euler angles
//! (or, for comparison, a quaternion).

// Part of the library's public API: every public item says what it is.
#![warn(missing_docs)]

pub mod atmosphere;
pub mod integrator;
pub mod rigid_body;

pub use integrator::{FlightState, RigidBodyIntegrator};
pub use rigid_body::{BodyState, MassProperties, Motion, Wrench};
