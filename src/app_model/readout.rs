//! What the views, readouts, plots, the JS API and the tests read off the model: the moment
//! shown (the latest, or the one scrubbed to), in every chart; the trails, the path flown and
//! the plotted series up to it; and compare mode's twin beside it.

use nalgebra::{Matrix3, Vector2, Vector3};
use serde::Serialize;

use super::history_memo;
use super::{AppModel, MAX_POINTS, PLOT_POINTS, Pose, TRAIL_POINTS, TRAIL_SECONDS, TrailPoint};
use crate::attitude::{
    Attitude, Chart, ChartDigitsLost, ChartSwitch, EulerConditioning, Representations, exact,
};
use crate::autopilot::Figure;
use crate::sim::{Sample, Simulation};
use crate::sphere::{Plane, Symbol};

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
    /// Decimal digits the Euler chart has lost here (log₁₀ of `amplification`).
    pub digits_lost: f64,
    /// Decimal digits the nadir chart has lost here ([`ChartDigitsLost`]); `None` nose-up.
    pub nadir_digits_lost: Option<f64>,
    /// Decimal digits the zenith chart has lost here; `None` nose-down.
    pub zenith_digits_lost: Option<f64>,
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

/// The coordinates of the chart `attitude` is held in, angles in degrees (`euler_deg` for the
/// Euler chart), as the plots show them.
pub(super) fn chart_coordinates(attitude: &Attitude, euler_deg: [f64; 3]) -> [f64; 3] {
    match attitude {
        Attitude::Euler(_) => euler_deg,
        Attitude::Nadir(n) => [n.lambda, n.mu, n.sigma.to_degrees()],
        Attitude::Zenith(z) => [z.lambda, z.mu, z.delta.to_degrees()],
        Attitude::Quaternion(q) => [q.x, q.y, q.z],
    }
}

/// A's projection on the nadir and on the zenith plane for the attitude `earth_from_body`,
/// where it is finite and within 50 of the centre (a trail's point).
pub(super) fn trail_point(earth_from_body: &Matrix3<f64>) -> TrailPoint {
    let a = Symbol::from_matrix(earth_from_body).a;
    let on = |plane: Plane| plane.project(&a).filter(|p| p.norm() < 50.0);
    (on(Plane::Nadir), on(Plane::Zenith))
}

/// One sample as a plot point.
pub(super) fn plot_point(s: &Sample) -> PlotPoint {
    let euler = s.state.attitude.to_euler().to_degrees();
    let chart_coordinates = chart_coordinates(&s.state.attitude, euler);
    PlotPoint {
        t: s.t,
        euler_deg: euler,
        chart_coordinates,
        chart: s.chart,
        log_error: s.shadow_error.max(1e-17).log10(),
    }
}

/// What the views draw of one sample.
fn pose_of(sample: &Sample) -> Pose {
    Pose {
        earth_from_body: sample.state.attitude.earth_from_body(),
        chart: sample.chart,
        position_ned: sample.state.position_ned,
    }
}

/// What a readout says beside the attitude: where the moment stands in the flight (or log).
pub(super) struct Circumstances {
    pub phase: &'static str,
    pub maneuver: Option<Figure>,
    pub paused: bool,
    pub shadow_error: f64,
    pub airspeed: f64,
    pub altitude: f64,
}

/// The readout of `attitude` at `t`, held in `chart`: every chart, the Euler chart's
/// amplification and each chart's digits lost.
pub(super) fn attitude_readout(
    t: f64,
    chart: Chart,
    attitude: &Attitude,
    around: Circumstances,
) -> Readout {
    let r: Representations = attitude.representations();
    let q = r.quaternion.canonical_sign();
    let conditioning = EulerConditioning::at(attitude.theta());
    let lost = ChartDigitsLost::of(&r);
    Readout {
        t,
        chart,
        euler_deg: r.euler.to_degrees(),
        nadir: r.nadir.map(|n| [n.lambda, n.mu, n.sigma.to_degrees()]),
        zenith: r.zenith.map(|z| [z.lambda, z.mu, z.delta.to_degrees()]),
        quaternion: [q.w, q.x, q.y, q.z],
        phase: around.phase,
        maneuver: around.maneuver,
        paused: around.paused,
        shadow_error: around.shadow_error,
        amplification: conditioning.amplification(),
        digits_lost: conditioning.digits_lost,
        nadir_digits_lost: lost.nadir,
        zenith_digits_lost: lost.zenith,
        airspeed: around.airspeed,
        altitude: around.altitude,
    }
}

/// One sample of `sim` in every chart.
pub(super) fn readout_of(sample: &Sample, sim: &Simulation) -> Readout {
    attitude_readout(
        sample.t,
        sample.chart,
        &sample.state.attitude,
        Circumstances {
            phase: sample.phase,
            maneuver: sim.maneuver().map(|(figure, _)| figure),
            paused: sim.paused(),
            shadow_error: sample.shadow_error,
            airspeed: sample.state.velocity_body.norm(),
            altitude: sample.state.altitude(),
        },
    )
}

impl AppModel {
    /// The sample the views show: the scrubbed one, or the latest.
    pub fn shown(&self) -> &Sample {
        let history = self.sim.history();
        let index = self
            .scrub
            .unwrap_or(history.len().saturating_sub(1))
            .min(history.len().saturating_sub(1));
        &history[index]
    }

    /// The twin's sample at the shown moment (none while a log is replayed).
    pub fn twin_shown(&self) -> Option<&Sample> {
        if self.replay.is_some() {
            return None;
        }
        let twin = self.twin.as_ref()?;
        let t = self.shown().t;
        let history = twin.history();
        let i = history.partition_point(|s| s.t < t - 1e-9);
        history.get(i.min(history.len().saturating_sub(1)))
    }

    fn shown_index(&self) -> usize {
        self.scrub
            .unwrap_or(self.sim.history().len().saturating_sub(1))
    }

    /// Switches up to the shown moment (of the log, when replaying one).
    pub fn switches(&self) -> impl Iterator<Item = &ChartSwitch> {
        let (all, t) = match &self.replay {
            Some(replay) => (replay.analysis().switch_log().kept(), replay.t()),
            None => (self.sim.switches(), self.shown().t),
        };
        all.iter().filter(move |s| s.t <= t + 1e-12)
    }

    /// The shown attitude in every chart.
    pub fn readout(&self) -> Readout {
        match &self.replay {
            Some(replay) => replay.readout(),
            None => readout_of(self.shown(), &self.sim),
        }
    }

    /// What the views draw at the shown moment.
    pub fn pose(&self) -> Pose {
        match &self.replay {
            Some(replay) => replay.pose(),
            None => pose_of(self.shown()),
        }
    }

    /// The twin's pose at the shown moment.
    pub fn twin_pose(&self) -> Option<Pose> {
        self.twin_shown().map(pose_of)
    }

    /// Readout of the twin at the shown moment.
    pub fn twin_readout(&self) -> Option<Readout> {
        Some(readout_of(self.twin_shown()?, self.twin.as_ref()?))
    }

    /// Picks of the last `seconds` up to the shown moment (see [`history_memo::picks`]).
    fn recent(&self, seconds: f64, max_points: usize) -> impl Iterator<Item = (u64, &Sample)> {
        let history = self.sim.history();
        let end = self.shown_index() + 1;
        let t_end = self.shown().t;
        let start = history.partition_point(|s| s.t < t_end - seconds);
        history_memo::picks(history, self.sim.dropped(), start, end, max_points)
    }

    /// The last [`TRAIL_SECONDS`] of A's projection on the nadir and on the zenith plane, oldest
    /// first (points where it is finite, within 50 of the centre): one attitude matrix per
    /// sample serves both planes, and a sample's points are kept for the next frame.
    pub fn trails(&self) -> (Vec<Vector2<f64>>, Vec<Vector2<f64>>) {
        if let Some(replay) = &self.replay {
            return replay.trails();
        }
        let project = |s: &Sample| trail_point(&s.state.attitude.earth_from_body());
        let points = self
            .trail_memo
            .values(self.recent(TRAIL_SECONDS, TRAIL_POINTS), project);
        (
            points.iter().filter_map(|p| p.0).collect(),
            points.iter().filter_map(|p| p.1).collect(),
        )
    }

    /// The path flown so far (NED, m), oldest first.
    pub fn flight_path(&self) -> Vec<Vector3<f64>> {
        if let Some(replay) = &self.replay {
            return replay.flight_path();
        }
        self.recent(f64::INFINITY, MAX_POINTS)
            .map(|(_, s)| s.state.position_ned)
            .collect()
    }

    /// The history as plot points, up to the shown moment.
    pub fn plot_points(&self) -> Vec<PlotPoint> {
        if let Some(replay) = &self.replay {
            return replay.plot_points();
        }
        self.plot_memo
            .values(self.recent(f64::INFINITY, PLOT_POINTS), plot_point)
    }

    /// The twin's history as plot points.
    pub fn twin_plot_points(&self) -> Vec<PlotPoint> {
        let (Some(twin), None) = (&self.twin, &self.replay) else {
            return Vec::new();
        };
        let t_end = self.shown().t;
        let history = twin.history();
        let end = history.partition_point(|s| s.t <= t_end + 1e-9);
        let picks = history_memo::picks(history, twin.dropped(), 0, end, PLOT_POINTS);
        self.twin_plot_memo.values(picks, plot_point)
    }

    /// Geodesic distance between the two runs' attitudes at the shown moment, rad.
    pub fn divergence(&self) -> Option<f64> {
        let twin = self.twin_shown()?;
        Some(exact::geodesic_distance(
            &self.shown().state.attitude.earth_from_body(),
            &twin.state.attitude.earth_from_body(),
        ))
    }
}
