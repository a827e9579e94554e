//! What the readouts, plots, the JS API and the tests read off one moment of a flight.

use serde::Serialize;

use crate::attitude::{Attitude, Chart, EulerConditioning, Representations};
use crate::autopilot::Figure;
use crate::sim::{Sample, Simulation};

/// The attitude of one moment in every chart, for readouts, the JS API and tests.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Readout {
    pub t: f64,
    /// The chart the state is held in.
    pub chart: Chart,
    /// ψ θ φ, degrees.
    pub euler_deg: [f64; 3],
    /// λ_n, μ_n, σ (σ in degrees); `None` nose-up.
    pub nadir: Option<[f64; 3]>,
    /// λ_z, μ_z, δ (δ in degrees); `None` nose-down.
    pub zenith: Option<[f64; 3]>,
    /// w x y z
    pub quaternion: [f64; 4],
    pub phase: &'static str,
    /// The figure being flown (written as its name).
    pub maneuver: Option<Figure>,
    pub paused: bool,
    /// Distance of the chart attitude from the shadow quaternion, rad.
    pub shadow_error: f64,
    /// sec²θ and tan θ sec θ: how much the Euler chart amplifies errors here (Eqs. (3), (5)).
    pub amplification: f64,
    pub digits_lost: f64,
    pub airspeed: f64,
    pub altitude: f64,
}

/// One point of a plotted series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotPoint {
    pub t: f64,
    pub euler_deg: [f64; 3],
    /// The coordinates of the chart in use at that moment (angles in degrees).
    pub chart_coordinates: [f64; 3],
    pub chart: Chart,
    /// log₁₀ of the distance from the quaternion reference, rad (floored at 1e-17).
    pub log_error: f64,
}

/// One sample as a plot point.
pub(super) fn plot_point(s: &Sample) -> PlotPoint {
    let euler = s.state.attitude.to_euler().to_degrees();
    let chart_coordinates = match s.state.attitude {
        Attitude::Euler(_) => euler,
        Attitude::Nadir(n) => [n.lambda, n.mu, n.sigma.to_degrees()],
        Attitude::Zenith(z) => [z.lambda, z.mu, z.delta.to_degrees()],
        Attitude::Quaternion(q) => [q.x, q.y, q.z],
    };
    PlotPoint {
        t: s.t,
        euler_deg: euler,
        chart_coordinates,
        chart: s.chart,
        log_error: s.shadow_error.max(1e-17).log10(),
    }
}

/// One sample of `sim` in every chart.
pub(super) fn readout_of(sample: &Sample, sim: &Simulation) -> Readout {
    let r: Representations = sample.state.attitude.representations();
    let q = r.quaternion.canonical_sign();
    let conditioning = EulerConditioning::at(sample.state.attitude.theta());
    Readout {
        t: sample.t,
        chart: sample.chart,
        euler_deg: r.euler.to_degrees(),
        nadir: r.nadir.map(|n| [n.lambda, n.mu, n.sigma.to_degrees()]),
        zenith: r.zenith.map(|z| [z.lambda, z.mu, z.delta.to_degrees()]),
        quaternion: [q.w, q.x, q.y, q.z],
        phase: sample.phase,
        maneuver: sim.maneuver().map(|(figure, _)| figure),
        paused: sim.paused(),
        shadow_error: sample.shadow_error,
        amplification: conditioning.amplification(),
        digits_lost: conditioning.digits_lost,
        airspeed: sample.state.velocity_body.norm(),
        altitude: sample.state.altitude(),
    }
}
