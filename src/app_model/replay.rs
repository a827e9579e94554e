//! A flight log replayed in place of the live flight: the views, readouts, plots and switch log
//! follow a playhead over the whole log, with play/pause, a time scale and a scrub position of
//! their own, while the live simulation waits, paused, to be taken up again as it was.
//!
//! The log is analysed once when opened ([`LogAnalysis`]) and again when Θ or the hysteresis
//! change; a frame only looks up the sample at the playhead and the picks around it.

use nalgebra::{Matrix3, Vector2, Vector3};

use super::history_memo::pick_indices;
use super::readout::{Circumstances, attitude_readout, chart_coordinates, trail_point};
use super::{MAX_POINTS, PLOT_POINTS, PlotPoint, Readout, TRAIL_POINTS, TRAIL_SECONDS, TrailPoint};
use crate::attitude::{Attitude, Chart, Quaternion, SwitchingConfig};
use crate::log::analysis::{DriftRun, DriftScheme};
use crate::log::{AnalysisConfig, FlightLog, LogAnalysis};

/// Intervals of the logged rates integrated a frame, over all five drift schemes: about 5 ms
/// natively, so an hour at 250 Hz has its drift 120 frames after it opened.
pub const DRIFT_STEPS_PER_FRAME: usize = 40_000;

/// The fastest replay, log seconds per second: an hour's log in a minute.
pub const MAX_REPLAY_SCALE: f64 = 64.0;
/// The slowest.
pub const MIN_REPLAY_SCALE: f64 = 0.1;

/// A log being replayed.
#[derive(Debug, Clone)]
pub struct Replay {
    log: FlightLog,
    analysis: LogAnalysis,
    /// The drift integrations still running (none once done, or without logged rates); a live
    /// stream's never end: they go on as samples arrive.
    pending: Vec<DriftRun>,
    /// The playhead, s from the first sample.
    t: f64,
    playing: bool,
    time_scale: f64,
    /// A live stream's log: it grows, and the playhead stays at its end while playing.
    live: bool,
}

/// One scheme's drift from a live stream's attitude, its received rates integrated from the
/// first sample the views hold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveDrift {
    /// The scheme.
    pub scheme: DriftScheme,
    /// At the latest sample, rad (NaN once it diverged).
    pub latest: f64,
    /// The largest over the samples in view, rad.
    pub largest: f64,
}

/// Where the aircraft is at the playhead, for the views.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// earth_from_body.
    pub earth_from_body: Matrix3<f64>,
    /// The chart the three-regime scheme holds it in.
    pub chart: Chart,
    /// NED position, m (the log's, or straight above the origin at its altitude).
    pub position_ned: Vector3<f64>,
}

impl Replay {
    /// Opens `log` at its start, playing, analysed with `switching`.
    pub fn new(log: FlightLog, switching: SwitchingConfig) -> Self {
        let analysis = LogAnalysis::without_drift(&log, config(switching));
        let pending = drift_runs(&log, switching);
        Self {
            log,
            analysis,
            pending,
            t: 0.0,
            playing: true,
            time_scale: 1.0,
            live: false,
        }
    }

    /// A live stream's growing log, its playhead at the end. The received rates are
    /// integrated in every scheme from its first sample as samples arrive, so each scheme's
    /// drift from the received attitude is known up to the latest sample
    /// ([`Self::live_drift`]).
    pub fn live(log: FlightLog, switching: SwitchingConfig) -> Self {
        let analysis = LogAnalysis::without_drift(&log, config(switching));
        let pending = drift_runs(&log, switching);
        let t = log.duration();
        let mut replay = Self {
            log,
            analysis,
            pending,
            t,
            playing: true,
            time_scale: 1.0,
            live: true,
        };
        replay.follow_live_drift();
        replay
    }

    /// Each drift integration of a live log taken to its latest sample: a frame's few new
    /// intervals.
    fn follow_live_drift(&mut self) {
        if let Some(rates) = self.log.rates() {
            let (t, q) = (self.log.times(), self.log.attitudes());
            for run in &mut self.pending {
                run.advance(t, q, rates, usize::MAX);
            }
        }
    }

    /// A live log's drift so far, each scheme's: at the latest sample and the largest over the
    /// samples in view (rad; NaN once a scheme diverged); empty for a log or without rates.
    pub fn live_drift(&self) -> Vec<LiveDrift> {
        if !self.live {
            return Vec::new();
        }
        self.pending
            .iter()
            .map(|run| LiveDrift {
                scheme: run.scheme(),
                latest: run.last(),
                largest: run.max(),
            })
            .collect()
    }

    /// Whether this is a live stream's log.
    pub fn is_live(&self) -> bool {
        self.live
    }

    /// Adds a live stream's new samples, analysed as they come, and lets go of those older
    /// than `window_s` before the latest; a playing playhead moves to the new end.
    pub fn append<'a>(
        &mut self,
        samples: impl Iterator<Item = &'a crate::live::stream::Sample>,
        window_s: f64,
    ) {
        for s in samples {
            if self.log.times().last().is_some_and(|&last| s.t <= last) {
                continue;
            }
            self.log.push(s.t, s.q, s.side());
        }
        self.analysis.extend(&self.log);
        self.follow_live_drift();
        let end = self.log.duration();
        let old = self.log.times().partition_point(|&t| end - t > window_s);
        // Let go in slices of a tenth of the window, not a sample a frame.
        if old > self.log.len() / 10 {
            self.log.drop_front(old);
            self.analysis.drop_front(old, self.log.times()[0]);
            for run in &mut self.pending {
                run.drop_front(old);
            }
        }
        if self.playing {
            self.t = end;
        }
    }

    /// Integrates the next slice of the logged rates (`steps` intervals over all schemes); the
    /// drift joins the analysis when every scheme reached the end.
    pub fn work(&mut self, steps: usize) {
        if self.pending.is_empty() || self.live {
            return;
        }
        let Some(rates) = self.log.rates() else {
            self.pending.clear();
            return;
        };
        let each = (steps / self.pending.len()).max(1);
        let (t, q) = (self.log.times(), self.log.attitudes());
        let mut done = true;
        for run in &mut self.pending {
            done &= run.advance(t, q, rates, each);
        }
        if done {
            let drift = std::mem::take(&mut self.pending)
                .into_iter()
                .map(DriftRun::finish)
                .collect();
            self.analysis.set_drift(drift);
        }
    }

    /// Integrates what is left of the drift at once.
    pub fn finish_drift(&mut self) {
        self.work(usize::MAX);
    }

    /// How far the drift integration has come, 0…1; `None` once done, without logged rates,
    /// or live (where it keeps up with the samples).
    pub fn drift_progress(&self) -> Option<f64> {
        if self.live {
            return None;
        }
        let least = self.pending.iter().map(DriftRun::done).min()?;
        Some(least as f64 / self.log.len() as f64)
    }

    /// The log.
    pub fn log(&self) -> &FlightLog {
        &self.log
    }

    /// Its analysis.
    pub fn analysis(&self) -> &LogAnalysis {
        &self.analysis
    }

    /// Analyses again for new switching parameters (Θ, hysteresis).
    pub fn reanalyse(&mut self, switching: SwitchingConfig) {
        if self.analysis.config.switching != switching {
            self.analysis = LogAnalysis::without_drift(&self.log, config(switching));
            self.pending = drift_runs(&self.log, switching);
            if self.live {
                self.follow_live_drift();
            }
        }
    }

    /// The playhead, s.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// The sample at or before the playhead.
    pub fn index(&self) -> usize {
        self.log.index_at(self.t)
    }

    /// True unless playing.
    pub fn paused(&self) -> bool {
        !self.playing
    }

    /// Plays on (from the start again if at the end); live, at the latest sample.
    pub fn play(&mut self) {
        if self.live {
            self.t = self.log.duration();
        } else if self.t >= self.log.duration() {
            self.t = 0.0;
        }
        self.playing = true;
    }

    /// Stops the playhead.
    pub fn pause(&mut self) {
        self.playing = false;
    }

    /// Log seconds per second of wall time.
    pub fn time_scale(&self) -> f64 {
        self.time_scale
    }

    /// Sets the time scale, clamped to [`MIN_REPLAY_SCALE`]…[`MAX_REPLAY_SCALE`] (NaN keeps it).
    pub fn set_time_scale(&mut self, scale: f64) {
        if scale.is_finite() {
            self.time_scale = scale.clamp(MIN_REPLAY_SCALE, MAX_REPLAY_SCALE);
        }
    }

    /// Moves the playhead by `real_dt` s of wall time at the time scale, stopping at the end.
    pub fn advance(&mut self, real_dt: f64) {
        if self.live {
            if self.playing {
                self.t = self.log.duration();
            }
            return;
        }
        if self.playing && real_dt.is_finite() {
            self.t += real_dt * self.time_scale;
            if self.t >= self.log.duration() {
                self.t = self.log.duration();
                self.playing = false;
            }
        }
    }

    /// Puts the playhead at `t` (clamped to the log), paused.
    pub fn seek(&mut self, t: f64) {
        if t.is_finite() {
            self.t = t.clamp(0.0, self.log.duration());
        }
        self.playing = false;
    }

    /// One sample on (the single-step key), paused.
    pub fn step_sample(&mut self) {
        let next = (self.index() + 1).min(self.log.len() - 1);
        self.t = self.log.times()[next];
        self.playing = false;
    }

    /// The attitude at the playhead, between the samples around it.
    fn attitude(&self) -> Quaternion {
        self.log.attitude_at(self.t)
    }

    /// The position at sample `i`: the log's, else straight above the origin at its altitude.
    fn position(&self, i: usize) -> Vector3<f64> {
        let position = self
            .log
            .positions()
            .map(|p| p[i])
            .filter(|p| p.iter().all(|c| c.is_finite()));
        let altitude = self.log.altitudes().map(|a| a[i]).filter(|a| a.is_finite());
        match (position, altitude) {
            (Some(p), _) => p,
            (None, Some(a)) => Vector3::new(0.0, 0.0, -a),
            (None, None) => Vector3::new(0.0, 0.0, -crate::sim::START_ALTITUDE),
        }
    }

    /// The pose the views draw.
    pub fn pose(&self) -> Pose {
        let i = self.index();
        Pose {
            earth_from_body: self.attitude().earth_from_body(),
            chart: self.analysis.charts()[i],
            position_ned: self.position(i),
        }
    }

    /// The three-regime scheme's drift from the log at sample `i`, where it has been integrated.
    fn drift_at(&self, i: usize) -> Option<f64> {
        let done = self
            .analysis
            .drift
            .iter()
            .find(|d| d.scheme == DriftScheme::ThreeRegime)
            .map(|d| d.values.as_slice());
        let running = self
            .pending
            .iter()
            .find(|r| r.scheme() == DriftScheme::ThreeRegime)
            .map(DriftRun::values);
        done.or(running)?.get(i).copied()
    }

    /// The playhead's attitude in every chart, as the live flight's readout has it: the phase
    /// is "log", the shadow error the three-regime integration's drift from the log (0 without
    /// logged rates), airspeed and altitude the log's (NaN where not logged).
    pub fn readout(&self) -> Readout {
        let i = self.index();
        attitude_readout(
            self.t,
            self.analysis.charts()[i],
            &Attitude::Quaternion(self.attitude()),
            Circumstances {
                phase: "log",
                maneuver: None,
                paused: !self.playing,
                shadow_error: self.drift_at(i).filter(|d| d.is_finite()).unwrap_or(0.0),
                airspeed: self.log.airspeeds().map_or(f64::NAN, |a| a[i]),
                altitude: match (self.log.altitudes(), self.log.positions()) {
                    (Some(a), _) => a[i],
                    (None, Some(p)) => -p[i].z,
                    (None, None) => f64::NAN,
                },
            },
        )
    }

    /// A's projections on the nadir and zenith planes over the last [`TRAIL_SECONDS`] up to the
    /// playhead.
    pub fn trails(&self) -> (Vec<Vector2<f64>>, Vec<Vector2<f64>>) {
        let end = self.index();
        let start = self.log.index_at(self.t - TRAIL_SECONDS);
        let points: Vec<TrailPoint> = pick_indices(0, start, end + 1, TRAIL_POINTS)
            .map(|i| self.log.attitudes()[i])
            .chain(std::iter::once(self.attitude()))
            .map(|q| trail_point(&q.earth_from_body()))
            .collect();
        (
            points.iter().filter_map(|p| p.0).collect(),
            points.iter().filter_map(|p| p.1).collect(),
        )
    }

    /// The path flown up to the playhead, where the log has positions or altitudes.
    pub fn flight_path(&self) -> Vec<Vector3<f64>> {
        if self.log.positions().is_none() && self.log.altitudes().is_none() {
            return Vec::new();
        }
        pick_indices(0, 0, self.index() + 1, MAX_POINTS)
            .map(|i| self.position(i))
            .collect()
    }

    /// The log up to the playhead as plot points; the error plot shows the three-regime
    /// integration's drift from the log.
    pub fn plot_points(&self) -> Vec<PlotPoint> {
        pick_indices(0, 0, self.index() + 1, PLOT_POINTS)
            .map(|i| {
                let attitude = Attitude::Quaternion(self.log.attitudes()[i]);
                let chart = self.analysis.charts()[i];
                let euler = attitude.to_euler().to_degrees();
                let chart_coordinates = attitude
                    .in_chart(chart)
                    .map_or(euler, |held| chart_coordinates(&held, euler));
                PlotPoint {
                    t: self.log.times()[i],
                    euler_deg: euler,
                    chart_coordinates,
                    chart,
                    log_error: self.drift_at(i).unwrap_or(0.0).max(1e-17).log10(),
                }
            })
            .collect()
    }
}

impl super::AppModel {
    /// Shows `log` instead of the live flight, from its start, playing; the live flight pauses
    /// and waits as it is. Another log open before is closed.
    pub fn open_log(&mut self, log: crate::log::FlightLog) {
        self.live = None;
        if self.replay.is_none() {
            self.live_was_running = !self.paused();
        }
        self.replay = None;
        self.pause();
        self.replay = Some(Replay::new(log, self.sim.config().switching));
    }

    /// Back to the live flight where it was, running again if it was running when the log was
    /// opened (paused if it was paused); a live source followed is let go.
    pub fn close_log(&mut self) {
        self.live = None;
        if self.replay.take().is_some() && self.live_was_running {
            self.play();
        }
    }

    /// The log being replayed, if any.
    pub fn replay(&self) -> Option<&Replay> {
        self.replay.as_ref()
    }

    /// Integrates the rest of a replayed log's rates now, rather than a slice a frame.
    pub fn finish_log_drift(&mut self) {
        if let Some(replay) = &mut self.replay {
            replay.finish_drift();
        }
    }

    /// Puts a replay's playhead at `t` s (paused).
    pub fn seek_log(&mut self, t: f64) {
        if let Some(replay) = &mut self.replay {
            replay.seek(t);
        }
    }
}

/// A drift integration for each scheme, where the log has rates.
fn drift_runs(log: &FlightLog, switching: SwitchingConfig) -> Vec<DriftRun> {
    if log.rates().is_none() {
        return Vec::new();
    }
    DriftScheme::ALL
        .into_iter()
        .map(|scheme| DriftRun::new(scheme, log.attitudes()[0], switching, log.len()))
        .collect()
}

fn config(switching: SwitchingConfig) -> AnalysisConfig {
    AnalysisConfig {
        switching,
        ..AnalysisConfig::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_are_stable_bounded_and_end_at_the_playhead() {
        let picks = |start, end: usize, most| pick_indices(0, start, end + 1, most);
        let a: Vec<usize> = picks(0, 10, 4).collect();
        assert_eq!(a, [0, 4, 8, 10]);
        let b: Vec<usize> = picks(3, 11, 4).collect();
        assert_eq!(b, [4, 8, 11]);
        let c: Vec<usize> = picks(5, 5, 4).collect();
        assert_eq!(c, [5]);
        assert!(picks(0, 1_000_000, 400).count() <= 401);
    }
}
