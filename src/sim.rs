//! The `Simulation` the UI and the command line drive: one fixed-step clock with an
//! accumulator, the aircraft and its pilot (manual inputs or a figure's controller), the history,
//! the chart-switch log, and the running difference between the extended-Euler attitude and its
//! shadow quaternion.

// Part of the library's public API: every public item says what it is.
#![warn(missing_docs)]

use std::collections::VecDeque;
use std::ops::ControlFlow;

use nalgebra::Vector3;

use crate::aircraft::{Aircraft, ControlInputs, Surfaces, TrimError};
use crate::attitude::{Attitude, Chart, ChartSwitch, Scheme, SwitchingConfig};
use crate::autopilot::{Figure, FlightContext, Maneuver};
use crate::dynamics::{FlightState, RigidBodyIntegrator};
use crate::number_text::Shown;

/// Default step: 1/240 s.
pub const DEFAULT_DT: f64 = 1.0 / 240.0;
/// Default altitude of a trimmed start, m (the figures need room above the ground).
pub const START_ALTITUDE: f64 = 1500.0;

/// Why [`Simulation::fly`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlightStop<B> {
    /// Its caller asked, for this reason.
    Asked(B),
    /// The flight halted ([`Simulation::halt`]).
    Halted(Halt),
    /// It flew the most steps it was allowed.
    StepLimit,
}

/// Why a simulation stopped stepping on its own; it stays stopped until it is reset, rewound
/// or given a new state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Halt {
    /// The aircraft reached the ground, altitude 0 m (flat ground at sea level; see
    /// [`SimConfig::ground`]).
    GroundContact {
        /// The time of the step that reached the ground, s.
        t: f64,
        /// Airspeed there, m/s.
        airspeed: f64,
        /// Descent rate there, m/s (positive down).
        descent_rate: f64,
    },
    /// A quantity of the state left the finite numbers. Nothing is guessed about the cause: the
    /// quantity, the time and the last finite state are what is known.
    NonFinite {
        /// The time of the step that produced it, s.
        t: f64,
        /// The first quantity that was not finite: attitude, angular velocity, velocity,
        /// position.
        quantity: &'static str,
        /// The state one step before.
        last: FlightState,
    },
}

impl std::fmt::Display for Halt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::GroundContact {
                t,
                airspeed,
                descent_rate,
            } => write!(
                f,
                "ground contact at t = {t:.3} s (airspeed {airspeed:.1} m/s, descending at \
                 {descent_rate:.1} m/s); the flight ends there"
            ),
            Self::NonFinite { t, quantity, last } => {
                let omega = scaled_norm(&last.omega_body).to_degrees();
                write!(
                    f,
                    "the {quantity} became non-finite at t = {t:.3} s; one step before, the \
                     attitude was θ = {:.4}° in the {} chart, airspeed {} m/s, |ω| = {} °/s, \
                     altitude {} m",
                    last.attitude.theta().to_degrees(),
                    last.attitude.chart(),
                    Shown(round6(scaled_norm(&last.velocity_body))),
                    Shown(round6(omega)),
                    Shown(round6(last.altitude())),
                )
            }
        }
    }
}

/// |v| without overflow: [1e155, 0, 0] is 1e155, not inf.
fn scaled_norm(v: &Vector3<f64>) -> f64 {
    let largest = v.amax();
    if largest > 0.0 && largest.is_finite() {
        largest * (v / largest).norm()
    } else {
        v.norm()
    }
}

/// Six significant digits, for messages.
fn round6(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.5e}").parse().unwrap_or(x)
}

/// How a simulation is set up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimConfig {
    /// Fixed step, s.
    pub dt: f64,
    /// How the attitude is integrated.
    pub scheme: Scheme,
    /// Θ and the hysteresis.
    pub switching: SwitchingConfig,
    /// At most this many steps per call of [`Simulation::advance`] (no spiral of death after a
    /// hidden tab or a slow frame).
    pub max_steps_per_advance: u32,
    /// Samples kept in the history ring buffer.
    pub history_capacity: usize,
    /// Whether the flight ends on reaching the ground (altitude 0 m): true by default; false
    /// flies on through it, as the flight model itself would.
    pub ground: bool,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            dt: DEFAULT_DT,
            scheme: Scheme::ThreeRegime,
            switching: SwitchingConfig::default(),
            max_steps_per_advance: 64,
            history_capacity: 240 * 120,
            ground: true,
        }
    }
}

/// One recorded step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// s
    pub t: f64,
    /// The state after the step.
    pub state: FlightState,
    /// The chart the attitude was held in.
    pub chart: Chart,
    /// The surfaces and throttle as they were (after the actuators).
    pub surfaces: Surfaces,
    /// The pilot's or the autopilot's inputs.
    pub inputs: ControlInputs,
    /// The figure phase, or "manual".
    pub phase: &'static str,
    /// Geodesic distance between the chart attitude and the shadow quaternion, rad.
    pub shadow_error: f64,
}

/// Who flies.
#[derive(Debug)]
enum Pilot {
    Manual,
    /// A figure, and the controller flying it.
    Figure(Figure, Box<dyn Maneuver>),
}

/// A running flight.
///
/// The Extra 300 trimmed in level flight, the stick pulled back for two seconds of wall
/// time (the simulation takes fixed steps of 1/240 s), climbing:
///
/// ```
/// use stereoflight::aircraft::{Aircraft, ControlInputs};
/// use stereoflight::sim::{SimConfig, Simulation};
///
/// let extra = Aircraft::builtin("extra300").unwrap();
/// let speed = extra.speeds.trim;
/// let mut sim = Simulation::trimmed(extra, speed, SimConfig::default()).unwrap();
/// let trim = *sim.inputs();
/// sim.set_manual_inputs(ControlInputs { pitch: 0.5, ..trim });
/// for _ in 0..120 {
///     sim.advance(1.0 / 60.0);
/// }
/// assert!((sim.t() - 2.0).abs() < 1e-9);
/// assert!(sim.state().attitude.theta() > 20f64.to_radians());
/// assert!(sim.halt().is_none());
/// ```
#[derive(Debug)]
pub struct Simulation {
    aircraft: Aircraft,
    config: SimConfig,
    integrator: RigidBodyIntegrator,
    surfaces: Surfaces,
    inputs: ControlInputs,
    pilot: Pilot,
    accumulator: f64,
    paused: bool,
    time_scale: f64,
    history: VecDeque<Sample>,
    /// Samples the ring buffer has dropped from its front since the last reset.
    dropped: u64,
    start: FlightState,
    start_surfaces: Surfaces,
    halt: Option<Halt>,
}

/// A time scale outside ×0.1–×4.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("time scale {} is out of range (allowed 0.1–4)", crate::number_text::Shown(*.0))]
pub struct BadTimeScale(pub f64);

impl Simulation {
    /// Starts in trimmed level flight at `speed` m/s, heading north, at [`START_ALTITUDE`].
    pub fn trimmed(aircraft: Aircraft, speed: f64, config: SimConfig) -> Result<Self, TrimError> {
        let trim = aircraft.trim(speed, START_ALTITUDE, 0.0)?;
        Ok(Self::from_state(
            aircraft,
            trim.state,
            trim.surfaces,
            config,
        ))
    }

    /// Starts from any state, with the surfaces at `surfaces`.
    pub fn from_state(
        aircraft: Aircraft,
        state: FlightState,
        surfaces: Surfaces,
        config: SimConfig,
    ) -> Self {
        let integrator = RigidBodyIntegrator::new(state, config.scheme, config.switching);
        let inputs = surfaces.to_inputs(&aircraft.controls);
        let mut sim = Self {
            start: *integrator.state(),
            start_surfaces: surfaces,
            aircraft,
            config,
            integrator,
            surfaces,
            inputs,
            pilot: Pilot::Manual,
            accumulator: 0.0,
            paused: false,
            time_scale: 1.0,
            history: VecDeque::with_capacity(config.history_capacity.min(1 << 20)),
            dropped: 0,
            halt: None,
        };
        sim.record();
        sim
    }

    /// The aircraft flown.
    pub fn aircraft(&self) -> &Aircraft {
        &self.aircraft
    }

    /// How it is set up.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The state now.
    pub fn state(&self) -> &FlightState {
        self.integrator.state()
    }

    /// Simulated time so far, s.
    pub fn t(&self) -> f64 {
        self.integrator.t()
    }

    /// The surfaces and throttle now.
    pub fn surfaces(&self) -> &Surfaces {
        &self.surfaces
    }

    /// The inputs of the last step.
    pub fn inputs(&self) -> &ControlInputs {
        &self.inputs
    }

    /// The chart switches so far, in order (in a very long flight the first and the latest).
    pub fn switches(&self) -> &[ChartSwitch] {
        self.integrator.switches()
    }

    /// The bounded switch log, with the count of switches it let go.
    pub fn switch_log(&self) -> &crate::attitude::SwitchLog {
        self.integrator.switch_log()
    }

    /// The recorded steps, oldest first (at most `history_capacity`).
    pub fn history(&self) -> &VecDeque<Sample> {
        &self.history
    }

    /// How many samples the ring buffer has dropped from its front since the last reset: the
    /// history's sample `i` is the flight's sample number `dropped() + i`, a number that stays
    /// with it as the ring moves on (what [`crate::app_model::history_memo`] keys its work on).
    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// Whether [`Simulation::advance`] stands still.
    pub fn paused(&self) -> bool {
        self.paused
    }

    /// Simulated seconds per second of wall time.
    pub fn time_scale(&self) -> f64 {
        self.time_scale
    }

    /// Whether the state has left the finite numbers; the simulation stops stepping until it is
    /// reset ([`Simulation::halt`] says what and when).
    pub fn blew_up(&self) -> bool {
        matches!(self.halt, Some(Halt::NonFinite { .. }))
    }

    /// Why the simulation stopped stepping on its own, if it did: ground contact or a
    /// non-finite state.
    pub fn halt(&self) -> Option<Halt> {
        self.halt
    }

    /// The figure phase now, or "manual".
    pub fn phase(&self) -> &'static str {
        match &self.pilot {
            Pilot::Manual => "manual",
            Pilot::Figure(_, m) => m.phase(),
        }
    }

    /// The figure being flown, if any, and whether it has finished.
    pub fn maneuver(&self) -> Option<(Figure, bool)> {
        match &self.pilot {
            Pilot::Manual => None,
            Pilot::Figure(figure, m) => Some((*figure, m.is_done())),
        }
    }

    /// Hands the controls to the pilot's `inputs` (keyboard, schedule); ends any figure.
    pub fn set_manual_inputs(&mut self, inputs: ControlInputs) {
        self.pilot = Pilot::Manual;
        self.inputs = inputs.clamped();
    }

    /// Starts flying `figure` from the current state.
    pub fn start_figure(&mut self, figure: Figure) {
        self.pilot = Pilot::Figure(figure, figure.controller(&self.aircraft));
    }

    /// Stops [`Simulation::advance`] (single steps still step).
    pub fn pause(&mut self) {
        self.paused = true;
    }

    /// Lets [`Simulation::advance`] run again.
    pub fn resume(&mut self) {
        self.paused = false;
        self.accumulator = 0.0;
    }

    /// Sets simulated seconds per second of wall time, ×0.1–×4.
    pub fn set_time_scale(&mut self, scale: f64) -> Result<(), BadTimeScale> {
        if !(0.1..=4.0).contains(&scale) {
            return Err(BadTimeScale(scale));
        }
        self.time_scale = scale;
        Ok(())
    }

    /// Back to the starting state, manual pilot, empty history and switch log.
    pub fn reset(&mut self) {
        self.integrator.reset(self.start, 0.0);
        self.surfaces = self.start_surfaces;
        self.inputs = self.surfaces.to_inputs(&self.aircraft.controls);
        self.pilot = Pilot::Manual;
        self.accumulator = 0.0;
        self.history.clear();
        self.dropped = 0;
        self.halt = None;
        self.record();
    }

    /// Teach mode: puts the aircraft at `attitude` (velocity and rates kept in body axes).
    pub fn set_attitude(&mut self, attitude: Attitude) {
        let s = *self.state();
        let t = self.t();
        self.integrator.reset(
            FlightState::new(s.position_ned, s.velocity_body, s.omega_body, attitude),
            t,
        );
        self.halt = None;
        self.record();
    }

    /// Changes the scheme and switching threshold in flight: the state is kept and converted
    /// into the new scheme's chart (the switch log starts again, the shadow restarts from it).
    pub fn reconfigure(&mut self, scheme: Scheme, switching: SwitchingConfig) {
        self.config.scheme = scheme;
        self.config.switching = switching;
        let (state, t) = (*self.state(), self.t());
        self.integrator = RigidBodyIntegrator::new(state, scheme, switching);
        self.integrator.reset(state, t);
        self.record();
    }

    /// Flies on from `state` with `surfaces` (a figure's trimmed entry) without losing the
    /// history or the clock; the switch log starts again.
    pub fn restart_from(&mut self, state: FlightState, surfaces: Surfaces) {
        self.restart_at(state, surfaces, self.t());
    }

    /// [`Self::restart_from`] with the clock set to `t` (a recorded flight's replay starts at
    /// the recording's time, so its rows read the same).
    pub fn restart_at(&mut self, state: FlightState, surfaces: Surfaces, t: f64) {
        self.integrator.reset(state, t);
        self.surfaces = surfaces;
        self.inputs = surfaces.to_inputs(&self.aircraft.controls);
        self.pilot = Pilot::Manual;
        self.accumulator = 0.0;
        self.halt = None;
        self.record();
    }

    /// Goes back to the recorded sample `index` of [`Self::history`] and forgets what came
    /// after it. A figure's controller cannot be wound back, so the pilot becomes manual with
    /// the inputs of that moment; the shadow quaternion restarts from the sample's attitude.
    /// Returns false (and changes nothing) for an index past the history.
    pub fn rewind(&mut self, index: usize) -> bool {
        let Some(sample) = self.history.get(index).copied() else {
            return false;
        };
        self.history.truncate(index);
        self.integrator.reset(sample.state, sample.t);
        self.surfaces = sample.surfaces;
        self.inputs = sample.inputs;
        self.pilot = Pilot::Manual;
        self.accumulator = 0.0;
        self.halt = None;
        self.record();
        true
    }

    /// Advances by `real_dt` seconds of wall time (scaled by the time scale), in fixed steps,
    /// at most `max_steps_per_advance` of them; time beyond that is dropped, not owed, and so is
    /// time while halted. Returns the number of steps taken. The app's clock over [`Self::fly`].
    pub fn advance(&mut self, real_dt: f64) -> u32 {
        if self.paused || !real_dt.is_finite() || real_dt <= 0.0 {
            return 0;
        }
        self.accumulator += real_dt * self.time_scale;
        let dt = self.config.dt;
        let (steps, stop) = self.fly(u64::from(self.config.max_steps_per_advance), |sim| {
            if sim.accumulator >= dt {
                sim.accumulator -= dt;
                ControlFlow::Continue(())
            } else {
                ControlFlow::Break(())
            }
        });
        match stop {
            FlightStop::StepLimit => self.accumulator = self.accumulator.min(dt),
            FlightStop::Halted(_) => self.accumulator = 0.0,
            FlightStop::Asked(()) => {}
        }
        // At most `max_steps_per_advance`, a u32.
        steps as u32
    }

    /// The one flight loop, of the app's clock ([`Self::advance`]) and of the command line's
    /// flights (a scenario flown to its end): before each step `each` sets
    /// what it must (a schedule's controls) and says whether to go on; then one fixed step
    /// ([`Self::step`]). It stops at a halt, after `max_steps` steps, or when `each` breaks, and
    /// returns the steps flown and why it stopped.
    ///
    /// ```
    /// use std::ops::ControlFlow;
    /// use stereoflight::aircraft::Aircraft;
    /// use stereoflight::sim::{FlightStop, SimConfig, Simulation};
    ///
    /// let extra = Aircraft::builtin("extra300").unwrap();
    /// let mut sim = Simulation::trimmed(extra, 60.0, SimConfig::default()).unwrap();
    /// // One second of flight, 240 steps.
    /// let (steps, stop) = sim.fly(10_000, |sim| {
    ///     if sim.t() + 1e-9 < 1.0 { ControlFlow::Continue(()) } else { ControlFlow::Break("a second") }
    /// });
    /// assert_eq!((steps, stop), (240, FlightStop::Asked("a second")));
    /// ```
    pub fn fly<B>(
        &mut self,
        max_steps: u64,
        mut each: impl FnMut(&mut Self) -> ControlFlow<B>,
    ) -> (u64, FlightStop<B>) {
        let mut steps = 0;
        loop {
            if let Some(halt) = self.halt {
                return (steps, FlightStop::Halted(halt));
            }
            if steps >= max_steps {
                return (steps, FlightStop::StepLimit);
            }
            if let ControlFlow::Break(reason) = each(self) {
                return (steps, FlightStop::Asked(reason));
            }
            self.step();
            steps += 1;
        }
    }

    /// One fixed step (also while paused: the single-step button).
    pub fn step(&mut self) {
        if self.halt.is_some() {
            return;
        }
        let before = *self.integrator.state();
        let dt = self.config.dt;
        if let Pilot::Figure(_, maneuver) = &mut self.pilot {
            let ctx = FlightContext {
                t: self.integrator.t(),
                dt,
                state: self.integrator.state(),
                aircraft: &self.aircraft,
                surfaces: &self.surfaces,
            };
            self.inputs = maneuver.update(&ctx).clamped();
        }
        let target = Surfaces::commanded(&self.inputs, &self.aircraft.controls);
        self.surfaces
            .slew_toward(&target, &self.aircraft.controls, dt);
        let (aircraft, surfaces) = (&self.aircraft, self.surfaces);
        self.integrator.step(&aircraft.mass, dt, |motion| {
            aircraft.wrench(motion, &surfaces)
        });
        let after = self.integrator.state();
        if let Some(quantity) = after.first_non_finite() {
            self.halt = Some(Halt::NonFinite {
                t: self.integrator.t(),
                quantity,
                last: before,
            });
        } else if self.config.ground && after.altitude() <= 0.0 && before.altitude() > 0.0 {
            self.halt = Some(Halt::GroundContact {
                t: self.integrator.t(),
                airspeed: after.velocity_body.norm(),
                descent_rate: after.velocity_ned().z,
            });
        }
        self.record();
    }

    fn record(&mut self) {
        if self.config.history_capacity == 0 {
            return;
        }
        if self.history.len() >= self.config.history_capacity {
            self.history.pop_front();
            self.dropped += 1;
        }
        let state = *self.integrator.state();
        self.history.push_back(Sample {
            t: self.integrator.t(),
            state,
            chart: state.attitude.chart(),
            surfaces: self.surfaces,
            inputs: self.inputs,
            phase: self.phase(),
            shadow_error: if self.integrator.with_shadow {
                state.shadow_error()
            } else {
                0.0
            },
        });
    }

    /// Airspeed, m/s.
    pub fn airspeed(&self) -> f64 {
        self.state().velocity_body.norm()
    }

    /// Velocity in NED, m/s.
    pub fn velocity_ned(&self) -> Vector3<f64> {
        self.state().velocity_ned()
    }
}

/// Where and when a figure was entered: with the figure, all a replay needs to fly it again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureEntry {
    /// Of the trimmed entry, rad.
    pub heading: f64,
    /// m
    pub altitude: f64,
    /// m, NED.
    pub north: f64,
    /// m, NED.
    pub east: f64,
    /// The simulation clock at the entry, s.
    pub clock: f64,
}

impl FigureEntry {
    /// The altitudes a figure is entered at (outside, it starts at the flight's start altitude).
    pub const ALTITUDES: std::ops::RangeInclusive<f64> = 200.0..=6000.0;
    /// The farthest a link's entry may be from the start, m, and its latest clock, s.
    const FARTHEST: f64 = 1e7;

    /// Finite, at a figure's altitude, and not absurdly far or late.
    pub fn is_valid(&self) -> bool {
        self.heading.is_finite()
            && Self::ALTITUDES.contains(&self.altitude)
            && self.north.abs() <= Self::FARTHEST
            && self.east.abs() <= Self::FARTHEST
            && (0.0..=Self::FARTHEST).contains(&self.clock)
    }
}
