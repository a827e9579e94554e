//! stereoflight flies a fixed-wing aircraft through the vertical with its attitude in the
//! *extended Euler angles* of "Mathematical Simulation of Near-Vertical Flight of Fixed-Wing
//! Aircraft": classic Euler angles (ψ, θ, φ) in normal flight, zenith coordinates
//! (λ_z, μ_z, δ) nose-up and nadir coordinates (λ_n, μ_n, σ) nose-down — stereographic
//! projections of the sphere S around the c.g. — switched at a threshold pitch ±Θ so that no
//! chart is ever used at its own pole.
//!
//! # The library
//!
//! The simulation core is pure f64 `nalgebra` and knows nothing of rendering or the browser;
//! it builds alone with `default-features = false`:
//!
//! - [`attitude`]: every chart, the conversions among them by the most exact path, their
//!   kinematics (the paper's Eqs. (3)–(5), (12)–(13), (18)–(19)) and the quaternion's, RK4 in
//!   any chart, the three- and two-regime switching schemes, and the Euler chart's conditioning;
//! - [`dynamics`]: the 6-DOF rigid body with the attitude in those charts;
//! - [`aircraft`]: aircraft data, forces and moments over the whole envelope, trim;
//! - [`autopilot`]: the aerobatic figures;
//! - [`sim`]: a [`sim::Simulation`] that flies an aircraft by a pilot's inputs or a figure;
//! - [`scenario`]: the kinematic and flight scenario files of the command line;
//! - [`log`]: real flight logs (PX4 ULog, JSBSim and other CSV) and their analysis;
//! - [`input_mapping`]: a gamepad's or joystick's axes, and the keyboard's ramp, to the controls;
//! - [`recorder`]: a flight kept as its start and its controls, replayed to the last bit;
//! - [`sphere`]: the geometry of S and its projections onto the planes p_n and p_z;
//! - [`app_model`] and [`options`]: what an app instance drives, and its page options.
//!
//! Behind the default `app` feature: [`scene`] (what a frame draws), [`render`] (wgpu), [`ui`]
//! (egui), [`app`] (eframe), and in the browser build `web`. Conventions: Earth NED, body FRD,
//! `R = earth_from_body = Rz(ψ)·Ry(θ)·Rx(φ)`, `dR/dt = R [ω]×`, Hamilton quaternions scalar
//! first, radians. `docs/spec/formulas.md` gives every formula and equation number.
//!
//! # Converting an attitude
//!
//! The attitude of the paper's Fig. 1 in every chart:
//!
//! ```
//! use stereoflight::attitude::{Attitude, Euler};
//!
//! let fig1 = Attitude::Euler(Euler::from_degrees(15.0, 0.0, 35.0));
//! let nadir = fig1.to_nadir().expect("only nose-up has no nadir coordinates");
//! let zenith = fig1.to_zenith().expect("only nose-down has no zenith coordinates");
//! assert!((nadir.sigma - 50f64.to_radians()).abs() < 1e-15); // σ = ψ + φ, Eq. (8)
//! assert!((zenith.delta + 20f64.to_radians()).abs() < 1e-15); // δ = ψ − φ, Eq. (14)
//! // On the horizon A_n lies on the unit circle, at bearing ψ.
//! assert!((nadir.lambda.hypot(nadir.mu) - 1.0).abs() < 1e-15);
//!
//! // Nose-up, the nadir chart is singular; the zenith chart keeps δ exactly.
//! let up = Attitude::Euler(Euler::from_degrees(15.0, 90.0, 35.0));
//! assert!(up.to_nadir().is_err());
//! assert!((up.to_zenith().unwrap().delta + 20f64.to_radians()).abs() < 1e-15);
//! ```
//!
//! # Integrating through the vertical
//!
//! A hammerhead of piecewise-constant body rates — pull to the vertical, pivot in yaw, pull out
//! — integrated with three-regime switching at Θ = 60°, and its switch log:
//!
//! ```
//! use nalgebra::Vector3;
//! use stereoflight::attitude::{
//!     Attitude, AttitudeIntegrator, Chart, Euler, Scheme, SwitchingConfig, exact,
//! };
//!
//! let start = Attitude::Euler(Euler::new(0.0, 0.0, 0.0));
//! let mut run = AttitudeIntegrator::new(&start, Scheme::ThreeRegime, SwitchingConfig::default());
//! let quarter = std::f64::consts::PI; // each segment lasts π s
//! for omega_body in [Vector3::new(0.0, 0.5, 0.0), Vector3::new(0.0, 0.0, 1.0), Vector3::new(0.0, 0.5, 0.0)] {
//!     let steps = 314;
//!     for _ in 0..steps {
//!         run.step(&omega_body, quarter / steps as f64);
//!     }
//! }
//! let charts: Vec<(Chart, Chart)> = run.switches().iter().map(|s| (s.from, s.to)).collect();
//! assert_eq!(
//!     charts,
//!     [
//!         (Chart::Euler, Chart::Zenith),
//!         (Chart::Zenith, Chart::Euler),
//!         (Chart::Euler, Chart::Nadir),
//!         (Chart::Nadir, Chart::Euler),
//!     ]
//! );
//! // Every switch happened where |θ| crossed Θ, within one step.
//! assert!(run.switches().iter().all(|s| (s.theta.abs().to_degrees() - 60.0).abs() < 1.0));
//! // Level again on the reverse heading, against the exact solution R0·exp(t[ω]×).
//! let end = run.attitude().to_euler();
//! assert!((end.psi.abs() - std::f64::consts::PI).abs() < 1e-9);
//! ```
//!
//! # Flying a figure
//!
//! The Extra 300 flies a hammerhead through the 6-DOF model, from trimmed level flight at the
//! figure's entry speed:
//!
//! ```
//! use stereoflight::aircraft::Aircraft;
//! use stereoflight::autopilot::Figure;
//! use stereoflight::sim::{SimConfig, Simulation};
//!
//! let extra = Aircraft::builtin("extra300").unwrap();
//! let speed = Figure::Hammerhead.entry_speed(&extra);
//! let mut sim = Simulation::trimmed(extra, speed, SimConfig::default()).unwrap();
//! sim.start_figure(Figure::Hammerhead);
//! while !sim.maneuver().is_some_and(|(_, done)| done) && sim.t() < 60.0 {
//!     sim.step();
//! }
//! // Up through the zenith chart, down through the nadir chart.
//! let charts: Vec<_> = sim.switches().iter().map(|s| s.to.name()).collect();
//! assert_eq!(&charts[..4], ["zenith", "euler", "nadir", "euler"]);
//! // The chart attitude and a quaternion integrated beside it agree to 1e-9 rad.
//! assert!(sim.history().iter().all(|s| s.shadow_error < 1e-9));
//! ```

//! # Reading a flight log
//!
//! JSBSim's own CSV output of its F-16 pulled over the top, and what the three-regime scheme
//! and plain Euler angles make of it:
//!
//! ```
//! use stereoflight::log::analysis::DriftScheme;
//! use stereoflight::log::{AnalysisConfig, FlightLog, LogAnalysis, LogFormat, ReadOptions};
//!
//! let path = std::path::Path::new("tests/logs/jsbsim/f16-loop.csv");
//! let log = FlightLog::read_file(path, &ReadOptions::default(), &mut |_, _| {}).unwrap();
//! assert_eq!((log.source.format, log.len()), (LogFormat::JsbsimCsv, 1921));
//! let analysis = LogAnalysis::of(&log, AnalysisConfig::default());
//! let to: Vec<_> = analysis.switch_log().kept().iter().map(|s| s.to.name()).collect();
//! assert_eq!(to, ["zenith", "euler", "nadir"]);
//! // Plain Euler angles lose almost six digits at the top of the loop…
//! assert!(analysis.summary.worst_euler.digits_lost > 5.5);
//! // …and, integrating JSBSim's logged rates, drift far more than the switching scheme.
//! let last = |scheme| analysis.drift.iter().find(|d| d.scheme == scheme).unwrap().last();
//! assert!(last(DriftScheme::EulerOnly) > 50.0 * last(DriftScheme::ThreeRegime));
//! ```

pub mod aircraft;
pub mod app_model;
pub mod attitude;
pub mod autopilot;
/// The read-only bridge from a vehicle's link to pages (not in the browser build).
#[cfg(not(target_arch = "wasm32"))]
pub mod bridge;
/// The command line (not in the browser build).
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod dynamics;
pub mod input_mapping;
pub mod live;
pub mod log;
pub mod named_enum;
pub mod notice;
pub mod number_text;
pub mod options;
pub mod quoted;
pub mod recorder;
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

/// The README's Rust examples, compiled and run as doctests so that they cannot drift from the
/// library.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
