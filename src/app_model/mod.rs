//! The model an app instance drives: the live [`Simulation`], its settings (aircraft, trim
//! speed, scheme, Θ, hysteresis), the Euler-only twin of compare mode, the scrub position in the
//! history, and what the views and readouts read off it each frame.
//!
//! It is the one model behind the native window, the web page and every embedded instance, so
//! it stays pure: no egui, no wgpu, no browser. The UI turns keys and clicks into [`Command`]s,
//! which the app applies once a frame after the layout ([`AppModel::execute`]); the scene and
//! the readouts are computed from here ([`readout`]); [`history_memo`] keeps the trails' and
//! plots' derived points from one frame to the next.

mod command;
pub mod history_memo;
pub mod lessons;
pub mod live;
pub mod readout;
pub mod replay;
mod settings;
pub mod share;

use nalgebra::Vector2;

use crate::aircraft::{Aircraft, ControlInputs, builtin_names};
use crate::attitude::{Attitude, Euler, Scheme, SwitchingConfig};
use crate::autopilot::Figure;
use crate::notice::Notice;
use crate::options::{AppOptions, AppView};
use crate::recorder::FlightRecording;
pub use crate::sim::FigureEntry;
use crate::sim::{START_ALTITUDE, SimConfig, Simulation};
use history_memo::Memo;

pub use command::Command;
pub use lessons::Lessons;
pub use readout::{PlotPoint, Readout};
pub use replay::{Pose, Replay};
pub use settings::{AppSettings, COMPARE_STEPS, SettingsError};

/// Seconds of trail shown on the nadir and zenith planes.
pub const TRAIL_SECONDS: f64 = 30.0;
/// At most this many points in the flight path (the rest are skipped evenly).
pub const MAX_POINTS: usize = 1200;
/// At most this many points in a trail: 30 s of 240 Hz samples come to 450 (every 16th), 15 a
/// second, whose chords stray from a loop's arc on the plane by well under a pixel, and each
/// is a segment drawn in three views every frame.
pub const TRAIL_POINTS: usize = 600;
/// At most this many points in a plotted series: a plot is a few hundred pixels wide, and each
/// point costs egui_plot time every frame.
pub const PLOT_POINTS: usize = 400;

/// A's projection on the nadir and on the zenith plane at one sample (where it is finite and
/// near enough to draw).
type TrailPoint = (Option<Vector2<f64>>, Option<Vector2<f64>>);

/// The model.
#[derive(Debug)]
pub struct AppModel {
    settings: AppSettings,
    sim: Simulation,
    /// Compare mode: the same aircraft and pilot inputs, integrated in plain Euler angles.
    twin: Option<Simulation>,
    /// Looking back: an index into the history (the simulation is paused meanwhile).
    scrub: Option<usize>,
    /// Inputs the keyboard pilot flies about (the trim of the moment the keys took over).
    manual_base: ControlInputs,
    throttle: f64,
    /// A's projections on the nadir and zenith planes, per trail pick, from the last frame.
    trail_memo: Memo<TrailPoint>,
    plot_memo: Memo<PlotPoint>,
    twin_plot_memo: Memo<PlotPoint>,
    /// A flight log shown instead of the live flight (which waits, paused).
    replay: Option<Replay>,
    live: Option<live::LiveSession>,
    /// Whether the live flight was running when a log was opened: closing the log lets it run
    /// on as it was.
    live_was_running: bool,
    /// Every step of the live flight since the start or the last reset.
    recording: FlightRecording,
    /// The figure the autopilot flies and where it was entered, until the pilot takes over.
    figure_flight: Option<FigureFlight>,
    /// The lessons offered, the one followed and its goals done, checked every frame.
    lessons: Lessons,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct FigureFlight {
    figure: Figure,
    entry: FigureEntry,
}

/// A moment of the live flight, as a shared link gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Moment {
    /// `steps` of `dt` into `figure`, entered at `entry`.
    Figure {
        figure: Figure,
        entry: FigureEntry,
        steps: u64,
        dt: f64,
    },
    /// Not in a figure: the attitude.
    Attitude(Euler),
}

fn notice(key: &str, message: String) -> Notice {
    Notice {
        key: key.into(),
        message,
    }
}

impl AppModel {
    /// A model from page options. Every notice names what was wrong; the model falls back to the
    /// defaults and always starts.
    pub fn new(options: &AppOptions) -> (Self, Vec<Notice>) {
        let mut notices = Vec::new();
        let aircraft = match Aircraft::builtin(&options.aircraft) {
            Ok(a) => a,
            Err(_) => {
                let unknown = crate::named_enum::UnknownName::new(
                    "aircraft",
                    &options.aircraft,
                    builtin_names(),
                );
                notices.push(notice("aircraft", format!("{unknown}; using extra300")));
                Aircraft::builtin("extra300").expect("the built-in Extra 300 loads")
            }
        };
        let mut settings = AppSettings {
            aircraft: aircraft.name.clone(),
            trim_speed: aircraft.speeds.trim,
            scheme: options.scheme.unwrap_or(Scheme::ThreeRegime),
            threshold_deg: options.threshold_deg,
            hysteresis_deg: options.hysteresis_deg,
            // The compare view flies the plain-Euler twin from the start, at a step where the
            // difference shows.
            compare: options.view == AppView::Compare,
            compare_dt: if options.view == AppView::Compare {
                COMPARE_STEPS[2]
            } else {
                COMPARE_STEPS[0]
            },
        };
        if let Err(n) = settings.switching_or_notice() {
            notices.push(n);
            settings.threshold_deg = SwitchingConfig::THRESHOLD_DEFAULT_DEG;
            settings.hysteresis_deg = 0.0;
        }
        if settings.compare && settings.scheme == Scheme::EulerOnly {
            notices.push(notice(
                "scheme",
                "euler is the compare view's twin; the run it is compared with flies three-regime"
                    .to_string(),
            ));
            settings.scheme = Scheme::ThreeRegime;
        }
        let dt = if settings.compare {
            settings.compare_dt
        } else {
            crate::sim::DEFAULT_DT
        };
        let sim = Self::fresh(&aircraft, &settings, settings.scheme, dt);
        let twin = settings
            .compare
            .then(|| Self::fresh(&aircraft, &settings, Scheme::EulerOnly, dt));
        let throttle = sim.inputs().throttle;
        let mut model = Self {
            manual_base: *sim.inputs(),
            settings,
            sim,
            twin,
            scrub: None,
            throttle,
            trail_memo: Memo::new(),
            plot_memo: Memo::new(),
            twin_plot_memo: Memo::new(),
            replay: None,
            live: None,
            live_was_running: false,
            recording: FlightRecording::default(),
            figure_flight: None,
            lessons: Lessons::default(),
        };
        if let Some(text) = &options.goals {
            notices.extend(model.lessons.set_goals(text));
        }
        // A built-in lesson asked for by name is followed, rather than the page's own goals.
        if let Some(id) = &options.lesson
            && let Err(notice) = model.lessons.follow_builtin(id)
        {
            notices.push(notice);
        }
        if let Some(euler) = options.attitude {
            model.set_attitude(euler);
        }
        match (options.maneuver, options.entry) {
            (Some(figure), Some(entry)) => model.start_figure_at(figure, entry),
            (Some(figure), None) => model.start_figure(figure),
            (None, entry) => {
                for (key, given) in [
                    ("entry", entry.is_some()),
                    ("t", options.figure_time.is_some()),
                ] {
                    if given {
                        notices.push(notice(
                            key,
                            "says where in a figure to start, but no maneuver is given; ignored"
                                .to_string(),
                        ));
                    }
                }
            }
        }
        if let (Some(_), Some(t)) = (options.maneuver, options.figure_time) {
            model.fly_for(t);
        }
        // Checked by the options against the time slider's range, which a replayed log's
        // range contains.
        if let Err(e) = model.set_time_scale(options.speed) {
            notices.push(notice("speed", format!("{e}; using 1")));
        }
        if !options.autoplay {
            model.pause();
        }
        if let Some(address) = &options.live {
            model.connect_live(
                &address.to_string(),
                crate::live::LiveConfig {
                    frame: options.frame,
                    system: options.system,
                    ..Default::default()
                },
            );
        } else {
            for (key, given) in [
                ("frame", options.frame.is_some()),
                ("system", options.system.is_some()),
            ] {
                if given {
                    notices.push(notice(
                        key,
                        "says how to follow a live vehicle, but no live source is given; ignored"
                            .to_string(),
                    ));
                }
            }
        }
        (model, notices)
    }

    fn fresh(aircraft: &Aircraft, settings: &AppSettings, scheme: Scheme, dt: f64) -> Simulation {
        let config = SimConfig {
            dt,
            scheme,
            switching: settings.switching().unwrap_or_default(),
            ..SimConfig::default()
        };
        Simulation::trimmed(aircraft.clone(), settings.trim_speed, config).unwrap_or_else(|_| {
            // The speed was checked against the aircraft before; its own trim speed always trims.
            Simulation::trimmed(aircraft.clone(), aircraft.speeds.trim, config)
                .expect("a built-in aircraft trims at its own trim speed")
        })
    }

    pub fn settings(&self) -> &AppSettings {
        &self.settings
    }

    pub fn sim(&self) -> &Simulation {
        &self.sim
    }

    pub fn twin(&self) -> Option<&Simulation> {
        self.twin.as_ref()
    }

    /// The speeds the trim-speed control offers for this aircraft, m/s.
    pub fn trim_speed_range(&self) -> (f64, f64) {
        let s = &self.sim.aircraft().speeds;
        (0.6 * s.trim, 1.4 * s.trim.max(s.loop_))
    }

    /// Applies new settings. Aircraft, trim speed, compare mode or its step start the flight
    /// again; scheme, Θ and hysteresis change in flight.
    pub fn apply(&mut self, new: AppSettings) -> Result<(), SettingsError> {
        let switching = new.switching()?;
        let aircraft = Aircraft::builtin(&new.aircraft).map_err(|_| {
            SettingsError::UnknownAircraft(crate::named_enum::UnknownName::new(
                "aircraft",
                &new.aircraft,
                builtin_names(),
            ))
        })?;
        if !new.trim_speed.is_finite()
            || aircraft.trim(new.trim_speed, START_ALTITUDE, 0.0).is_err()
        {
            return Err(SettingsError::NoTrim {
                aircraft: aircraft.title.clone(),
                speed: new.trim_speed,
            });
        }
        if !COMPARE_STEPS.contains(&new.compare_dt) {
            return Err(SettingsError::CompareStep(new.compare_dt));
        }
        let restart = new.aircraft != self.settings.aircraft
            || new.trim_speed != self.settings.trim_speed
            || new.compare != self.settings.compare
            || (new.compare && new.compare_dt != self.settings.compare_dt);
        let reconfigure =
            new.scheme != self.settings.scheme || switching != self.sim.config().switching;
        self.settings = new;
        if restart {
            let dt = if self.settings.compare {
                self.settings.compare_dt
            } else {
                crate::sim::DEFAULT_DT
            };
            let paused = self.sim.paused();
            let scheme = if self.settings.compare && self.settings.scheme == Scheme::EulerOnly {
                // Compare mode sets the extended scheme against plain Euler.
                self.settings.scheme = Scheme::ThreeRegime;
                Scheme::ThreeRegime
            } else {
                self.settings.scheme
            };
            self.sim = Self::fresh(&aircraft, &self.settings, scheme, dt);
            self.twin = self
                .settings
                .compare
                .then(|| Self::fresh(&aircraft, &self.settings, Scheme::EulerOnly, dt));
            self.after_restart();
            if paused {
                self.pause();
            }
        } else if reconfigure {
            self.sim.reconfigure(self.settings.scheme, switching);
            if let Some(twin) = &mut self.twin {
                twin.reconfigure(Scheme::EulerOnly, switching);
            }
        }
        if let Some(replay) = &mut self.replay {
            replay.reanalyse(switching);
        }
        Ok(())
    }

    fn after_restart(&mut self) {
        self.scrub = None;
        self.figure_flight = None;
        self.manual_base = *self.sim.inputs();
        self.throttle = self.manual_base.throttle;
    }

    fn each_sim(&mut self, mut f: impl FnMut(&mut Simulation)) {
        f(&mut self.sim);
        if let Some(twin) = &mut self.twin {
            f(twin);
        }
    }

    /// Advances by `real_dt` s of wall time (the flight not while paused or scrubbing), and the
    /// followed lesson's goals against the state after it (their holds run while paused).
    /// Returns the steps taken by the main run.
    pub fn advance(&mut self, real_dt: f64) -> u32 {
        let steps = self.advance_flight(real_dt);
        if self.lessons.followed().is_some() {
            let r = self.readout();
            self.lessons.advance(&r, real_dt);
        }
        steps
    }

    /// The live flight, or the log replayed in its place, by `real_dt`; the steps taken.
    fn advance_flight(&mut self, real_dt: f64) -> u32 {
        if let Some(replay) = &mut self.replay {
            replay.advance(real_dt);
            replay.work(replay::DRIFT_STEPS_PER_FRAME);
            return 0;
        }
        if self.scrub.is_some() {
            return 0;
        }
        if let Some(twin) = &mut self.twin {
            twin.advance(real_dt);
        }
        self.recording.before_steps(&self.sim);
        let steps = self.sim.advance(real_dt);
        self.recording.after_steps(&self.sim);
        steps
    }

    /// The lessons offered, the one followed and its progress.
    pub fn lessons(&self) -> &Lessons {
        &self.lessons
    }

    /// Replaces the page's exercises with `text` (the goals' JSON) and follows them; the
    /// notices name each goal that could not be used (the others still work).
    pub fn set_goals(&mut self, text: &str) -> Vec<Notice> {
        self.lessons.set_goals(text)
    }

    /// The goals done since the last call, in order (the page's `'goal'` events).
    pub fn take_goals_done(&mut self) -> Vec<lessons::GoalDone> {
        self.lessons.take_done()
    }

    /// The live flight's recording: every step since the start or the last reset.
    pub fn recording(&self) -> &FlightRecording {
        &self.recording
    }

    /// One step of both runs (the single-step button), from wherever the scrub stands.
    pub fn single_step(&mut self) {
        if let Some(replay) = &mut self.replay {
            return replay.step_sample();
        }
        self.resume_here();
        self.pause();
        self.recording.before_steps(&self.sim);
        self.each_sim(Simulation::step);
        self.recording.after_steps(&self.sim);
    }

    pub fn pause(&mut self) {
        if let Some(replay) = &mut self.replay {
            return replay.pause();
        }
        self.each_sim(Simulation::pause);
    }

    /// Resumes (from the scrubbed moment, if looking back).
    pub fn play(&mut self) {
        if let Some(replay) = &mut self.replay {
            return replay.play();
        }
        self.resume_here();
        self.each_sim(Simulation::resume);
    }

    pub fn paused(&self) -> bool {
        self.replay
            .as_ref()
            .map_or_else(|| self.sim.paused(), Replay::paused)
    }

    /// Simulated (or, replaying, logged) seconds per second of wall time.
    pub fn time_scale(&self) -> f64 {
        self.replay
            .as_ref()
            .map_or_else(|| self.sim.time_scale(), Replay::time_scale)
    }

    /// Sets the time scale: ×0.1–×4 for the live flight, ×0.1–×64 for a log.
    pub fn set_time_scale(&mut self, scale: f64) -> Result<(), SettingsError> {
        if let Some(replay) = &mut self.replay {
            if !(replay::MIN_REPLAY_SCALE..=replay::MAX_REPLAY_SCALE).contains(&scale) {
                return Err(SettingsError::ReplayScale(scale));
            }
            replay.set_time_scale(scale);
            return Ok(());
        }
        self.sim.set_time_scale(scale)?;
        if let Some(twin) = &mut self.twin {
            twin.set_time_scale(scale)?;
        }
        Ok(())
    }

    /// Back to the trimmed start (replaying: to the log's start).
    pub fn reset(&mut self) {
        if let Some(replay) = &mut self.replay {
            return replay.seek(0.0);
        }
        self.each_sim(Simulation::reset);
        self.after_restart();
        // A new flight: its own recording.
        self.recording = FlightRecording::default();
    }

    /// Starts a figure from trimmed level flight at its entry speed, where the aircraft is and
    /// on its heading (a figure entered from an arbitrary attitude would not be that figure).
    pub fn start_figure(&mut self, figure: Figure) {
        let state = *self.sim.state();
        let nose = state.attitude.earth_from_body().column(0).into_owned();
        let heading = if nose.x.hypot(nose.y) > 1e-6 {
            nose.y.atan2(nose.x)
        } else {
            state.attitude.to_euler().psi
        };
        let altitude = if FigureEntry::ALTITUDES.contains(&state.altitude()) {
            state.altitude()
        } else {
            START_ALTITUDE
        };
        let entry = FigureEntry {
            heading,
            altitude,
            north: state.position_ned.x,
            east: state.position_ned.y,
            clock: self.scrub.map_or(self.sim.t(), |i| self.sim.history()[i].t),
        };
        self.start_figure_at(figure, entry);
    }

    /// Starts a figure from its trimmed entry at `entry` (a shared link's): the same entry
    /// and the same steps fly the same figure, state for state.
    pub fn start_figure_at(&mut self, figure: Figure, entry: FigureEntry) {
        self.close_log();
        self.resume_here();
        let restart = |sim: &mut Simulation| {
            let aircraft = sim.aircraft().clone();
            if let Ok(trim) =
                aircraft.trim(figure.entry_speed(&aircraft), entry.altitude, entry.heading)
            {
                let mut start = trim.state;
                start.position_ned.x = entry.north;
                start.position_ned.y = entry.east;
                sim.restart_at(start, trim.surfaces, entry.clock);
            }
            sim.start_figure(figure);
        };
        self.each_sim(restart);
        self.figure_flight = Some(FigureFlight { figure, entry });
    }

    /// What a shared link needs to show this moment again: the figure, its entry and how far
    /// into it (while the autopilot flies it), else the attitude.
    pub fn moment(&self) -> Moment {
        let (t, state) = match self.scrub {
            Some(i) => (self.sim.history()[i].t, self.sim.history()[i].state),
            None => (self.sim.t(), *self.sim.state()),
        };
        match self.figure_flight {
            Some(f) if t >= f.entry.clock => Moment::Figure {
                figure: f.figure,
                entry: f.entry,
                steps: ((t - f.entry.clock) / self.sim.config().dt).round() as u64,
                dt: self.sim.config().dt,
            },
            _ => Moment::Attitude(state.attitude.to_euler()),
        }
    }

    /// Flies `seconds` of steps at once (a link's moment in its figure), each recorded.
    pub fn fly_for(&mut self, seconds: f64) {
        let steps = (seconds / self.sim.config().dt).round() as u64;
        self.recording.before_steps(&self.sim);
        for _ in 0..steps {
            self.each_sim(Simulation::step);
            self.recording.after_steps(&self.sim);
        }
    }

    /// Keyboard flying: `stick` is the keys' deflection about the trim of the moment they took
    /// over (pitch, roll, yaw in −1…1); `throttle_delta` moves the throttle.
    pub fn fly_manual(&mut self, stick: ControlInputs, throttle_delta: f64) {
        if self.sim.maneuver().is_some() {
            self.figure_flight = None;
            self.manual_base = *self.sim.inputs();
            self.throttle = self.manual_base.throttle;
        }
        self.throttle = (self.throttle + throttle_delta).clamp(0.0, 1.0);
        let inputs = ControlInputs {
            pitch: self.manual_base.pitch + stick.pitch,
            roll: self.manual_base.roll + stick.roll,
            yaw: self.manual_base.yaw + stick.yaw,
            throttle: self.throttle,
        };
        self.each_sim(|sim| sim.set_manual_inputs(inputs));
    }

    /// Teach mode: puts the aircraft at `euler` (converted into the chart its θ calls for).
    pub fn set_attitude(&mut self, euler: Euler) {
        self.close_log();
        self.resume_here();
        self.figure_flight = None;
        self.each_sim(|sim| {
            let attitude = Attitude::Euler(euler);
            sim.set_attitude(attitude);
        });
    }

    /// Looks back at history sample `index` (pauses); `None` returns to the present.
    pub fn scrub_to(&mut self, index: Option<usize>) {
        match index {
            Some(i) => {
                self.pause();
                self.scrub = Some(i.min(self.sim.history().len().saturating_sub(1)));
            }
            None => self.scrub = None,
        }
    }

    pub fn scrub(&self) -> Option<usize> {
        self.scrub
    }

    /// If looking back, flies on from the moment looked at (the later history is dropped).
    fn resume_here(&mut self) {
        if let Some(index) = self.scrub.take() {
            let t = self.sim.history()[index].t;
            self.sim.rewind(index);
            if let Some(twin) = &mut self.twin {
                let twin_index = twin.history().iter().position(|s| s.t >= t - 1e-9);
                if let Some(i) = twin_index {
                    twin.rewind(i);
                }
            }
            self.manual_base = *self.sim.inputs();
            self.throttle = self.manual_base.throttle;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::Chart;

    fn model() -> AppModel {
        AppModel::new(&AppOptions::default()).0
    }

    #[test]
    fn starts_trimmed_in_the_euler_chart() {
        let model = model();
        let r = model.readout();
        assert_eq!(r.chart, Chart::Euler);
        assert!(r.euler_deg[1].abs() < 10.0);
        assert!(r.nadir.is_some() && r.zenith.is_some());
    }

    #[test]
    fn an_unknown_aircraft_is_a_notice_and_the_default_flies() {
        let options = AppOptions {
            aircraft: "concorde".into(),
            ..Default::default()
        };
        let (model, notices) = AppModel::new(&options);
        assert_eq!(notices.len(), 1);
        assert!(notices[0].message.contains("concorde"));
        assert!(notices[0].message.contains("extra300"));
        assert_eq!(model.settings().aircraft, "extra300");
    }

    #[test]
    fn the_hammerhead_passes_zenith_then_nadir() {
        let mut model = model();
        model.start_figure(Figure::Hammerhead);
        let mut charts = vec![];
        for _ in 0..(40 * 60) {
            model.advance(1.0 / 60.0);
            let c = model.readout().chart;
            if charts.last() != Some(&c) {
                charts.push(c);
            }
        }
        assert_eq!(
            charts,
            [
                Chart::Euler,
                Chart::Zenith,
                Chart::Euler,
                Chart::Nadir,
                Chart::Euler
            ]
        );
        assert!(model.switches().count() >= 4);
    }

    #[test]
    fn scrubbing_shows_the_past_and_resuming_flies_on_from_it() {
        let mut model = model();
        model.start_figure(Figure::Loop);
        for _ in 0..240 {
            model.advance(1.0 / 60.0);
        }
        let now = model.readout().t;
        model.scrub_to(Some(240));
        assert!(model.paused());
        let then = model.readout().t;
        assert!((then - 1.0).abs() < 0.01 && then < now, "{then} {now}");
        model.play();
        model.advance(0.1);
        assert!(model.readout().t < then + 0.2);
        assert!(model.sim().history().back().map(|s| s.t).unwrap() < now);
    }

    #[test]
    fn keys_move_the_attitude() {
        let mut model = model();
        let before = model.readout().euler_deg;
        for _ in 0..60 {
            model.fly_manual(
                ControlInputs {
                    roll: 0.8,
                    ..Default::default()
                },
                0.0,
            );
            model.advance(1.0 / 60.0);
        }
        let after = model.readout().euler_deg;
        assert!((after[2] - before[2]).abs() > 20.0, "{before:?} {after:?}");
    }

    #[test]
    fn compare_mode_flies_an_euler_twin_from_the_same_inputs() {
        let mut model = model();
        let mut settings = model.settings().clone();
        settings.compare = true;
        settings.compare_dt = COMPARE_STEPS[2];
        model.apply(settings).unwrap();
        model.start_figure(Figure::Hammerhead);
        for _ in 0..(30 * 60) {
            model.advance(1.0 / 60.0);
        }
        let twin = model.twin_readout().unwrap();
        assert_eq!(twin.chart, Chart::Euler);
        assert!(model.divergence().unwrap() > 0.0);
        assert!(!model.twin_plot_points().is_empty());
    }

    #[test]
    fn the_compare_view_starts_with_its_twin_and_keeps_the_figure() {
        let (options, _) = AppOptions::from_query("view=compare&maneuver=hammerhead");
        let (model, _) = AppModel::new(&options);
        assert!(model.twin().is_some());
        assert_eq!(
            model.sim().maneuver().map(|m| m.0),
            Some(Figure::Hammerhead)
        );
        assert_eq!(
            model.twin().unwrap().maneuver().map(|m| m.0),
            Some(Figure::Hammerhead)
        );
    }

    #[test]
    fn bad_settings_are_refused_and_the_old_ones_kept() {
        let mut model = model();
        let before = model.settings().clone();
        let mut bad = before.clone();
        bad.threshold_deg = 85.0;
        let e = model.apply(bad).unwrap_err();
        assert!(e.to_string().contains("85"), "{e}");
        let mut bad = before.clone();
        bad.trim_speed = f64::NAN;
        assert!(model.apply(bad).is_err());
        assert_eq!(model.settings(), &before);
    }

    #[test]
    fn changing_theta_in_flight_keeps_the_attitude() {
        let mut model = model();
        model.set_attitude(Euler::from_degrees(10.0, 65.0, 20.0));
        assert_eq!(model.readout().chart, Chart::Zenith);
        let mut s = model.settings().clone();
        s.threshold_deg = 70.0;
        model.apply(s).unwrap();
        let r = model.readout();
        assert_eq!(r.chart, Chart::Euler);
        assert!((r.euler_deg[1] - 65.0).abs() < 1e-9, "{:?}", r.euler_deg);
    }
}
