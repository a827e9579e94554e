//! Flight scenario files (TOML or JSON) for `stereoflight simulate`: an aircraft, how it starts,
//! and either a figure for the autopilot or a schedule of control inputs.
//!
//! ```toml
//! aircraft = "extra300"          # a built-in name or a path to an aircraft .toml
//! maneuver = "hammerhead"        # loop, hammerhead, vertical-roll, immelmann, split-s, cuban-eight
//! duration = 30.0                # s; with a maneuver, optional (until the figure is done)
//! dt = 0.004166666666666667      # s, optional (default 1/240)
//! scheme = "three-regime"        # optional: three-regime, two-regime, euler, quaternion
//! threshold_deg = 60.0           # optional
//! hysteresis_deg = 0.0           # optional
//! output_interval = 0.05         # s between output rows, optional (default: every step)
//! ground = true                  # optional: the flight ends on reaching altitude 0 m (false: flies on)
//!
//! [initial]                      # optional; default: trimmed at the figure's entry speed
//! trim_speed = 75.0              # m/s, trimmed level flight …
//! altitude_m = 1500.0
//! heading_deg = 0.0
//! # … or an explicit state instead of trim_speed:
//! # euler_deg = [0, 80, 0]
//! # velocity_body = [30, 0, 0]   # m/s (u, v, w)
//! # omega_body_deg_s = [0, 0, 0]
//! # throttle = 1.0
//!
//! [[inputs]]                     # instead of a maneuver: held from time t until the next entry
//! t = 0.0
//! pitch = 0.2                    # −1…1, +1 nose up
//! roll = 0.0                     # −1…1, +1 right
//! yaw = 0.0                      # −1…1, +1 nose right
//! throttle = 1.0                 # 0…1
//! ```

use std::ops::ControlFlow;

use nalgebra::Vector3;
use serde::Deserialize;

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::attitude::{Attitude, Euler, Scheme, SwitchingConfig};
use crate::autopilot::Figure;
use crate::dynamics::FlightState;
use crate::number_text::Shown;
use crate::sim::{DEFAULT_DT, FlightStop, Halt, START_ALTITUDE, SimConfig, Simulation};

/// A flight scenario that could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FlightScenarioError {
    #[error("{0}")]
    Syntax(String),
    #[error("{0}")]
    Invalid(String),
}

fn invalid(message: impl Into<String>) -> FlightScenarioError {
    FlightScenarioError::Invalid(message.into())
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    #[serde(default)]
    description: Option<String>,
    aircraft: String,
    #[serde(default)]
    maneuver: Option<String>,
    #[serde(default)]
    duration: Option<f64>,
    #[serde(default)]
    dt: Option<f64>,
    #[serde(default)]
    scheme: Option<String>,
    #[serde(default)]
    threshold_deg: Option<f64>,
    #[serde(default)]
    hysteresis_deg: Option<f64>,
    #[serde(default)]
    output_interval: Option<f64>,
    #[serde(default)]
    ground: Option<bool>,
    #[serde(default)]
    initial: Option<InitialFile>,
    #[serde(default)]
    inputs: Vec<InputFile>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialFile {
    trim_speed: Option<f64>,
    altitude_m: Option<f64>,
    heading_deg: Option<f64>,
    euler_deg: Option<[f64; 3]>,
    velocity_body: Option<[f64; 3]>,
    omega_body_deg_s: Option<[f64; 3]>,
    throttle: Option<f64>,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct InputFile {
    t: f64,
    #[serde(default)]
    pitch: f64,
    #[serde(default)]
    roll: f64,
    #[serde(default)]
    yaw: f64,
    #[serde(default)]
    throttle: f64,
}

/// How the flight starts.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Trim {
        speed: f64,
        altitude: f64,
        heading: f64,
    },
    State {
        state: FlightState,
        throttle: f64,
    },
}

/// Who flies.
#[derive(Debug, Clone, PartialEq)]
pub enum Pilot {
    Figure(Figure),
    /// (t, inputs) pairs, sorted by t.
    Schedule(Vec<(f64, ControlInputs)>),
}

/// A validated flight scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightScenario {
    pub description: Option<String>,
    pub aircraft: Aircraft,
    pub start: Start,
    pub pilot: Pilot,
    /// s; `None`: until the figure is done.
    pub duration: Option<f64>,
    pub config: SimConfig,
    /// s between output rows; 0 = every step.
    pub output_interval: f64,
}

/// The longest flight one scenario may ask for, s of simulated time.
pub const MAX_DURATION: f64 = 4.0 * 3600.0;

/// The most steps one flight may take (an hour at dt = 0.18 ms; about 30 s of computing).
/// `dt = 1e-7` once passed and ran on without end; a duration that needs more is refused when
/// the file is read, and a figure that has not ended by then stops with an error.
pub const MAX_FLIGHT_STEPS: u64 = 20_000_000;

/// The time a figure flown to its end (no `duration`) is allowed for: the longest, the Cuban
/// eight, ends well inside it. With [`MAX_FLIGHT_STEPS`] it sets the finest `dt` such a flight
/// accepts, refused at once rather than after a minute of computing.
pub const FIGURE_ALLOWANCE_S: f64 = 120.0;

/// The finest `dt` of a figure without a `duration`: [`FIGURE_ALLOWANCE_S`] in
/// [`MAX_FLIGHT_STEPS`] steps, 6 µs.
pub const MIN_FIGURE_DT: f64 = FIGURE_ALLOWANCE_S / MAX_FLIGHT_STEPS as f64;

/// The physical ranges an explicit initial state must lie in (the flight model's own: the
/// atmosphere is tabulated from −500 m to 20 km, and no aircraft here flies faster than
/// 150 m/s or rolls faster than 720 °/s).
pub const ALTITUDE_RANGE_M: (f64, f64) = (0.0, 20_000.0);
/// See [`ALTITUDE_RANGE_M`]: the largest airspeed of an initial state, m/s.
pub const MAX_INITIAL_SPEED: f64 = 300.0;
/// See [`ALTITUDE_RANGE_M`]: the largest body rate of an initial state, °/s, per axis.
pub const MAX_INITIAL_RATE_DEG_S: f64 = 2000.0;

impl FlightScenario {
    /// Parses TOML (`is_json` false) or JSON text and validates it.
    pub fn parse(text: &str, is_json: bool) -> Result<Self, FlightScenarioError> {
        // A byte-order mark (as some Windows editors write) is not part of the text.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let file: File = if is_json {
            serde_json::from_str(text).map_err(|e| {
                let message = super::kinematic::strip_position(&e.to_string());
                FlightScenarioError::Syntax(format!(
                    "line {}, column {}: {message}",
                    e.line(),
                    e.column()
                ))
            })?
        } else {
            toml::from_str(text).map_err(|e| {
                let location = e
                    .span()
                    .map(|span| {
                        let before = &text[..span.start.min(text.len())];
                        let line = before.matches('\n').count() + 1;
                        let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
                        format!("line {line}, column {column}: ")
                    })
                    .unwrap_or_default();
                FlightScenarioError::Syntax(format!("{location}{}", e.message()))
            })?
        };
        file.validate()
    }

    /// A simulation at the scenario's start, with its pilot not yet engaged.
    pub fn simulation(&self) -> Result<Simulation, FlightScenarioError> {
        let aircraft = self.aircraft.clone();
        let mut sim = match &self.start {
            Start::Trim {
                speed,
                altitude,
                heading,
            } => {
                let trim = aircraft
                    .trim(*speed, *altitude, *heading)
                    .map_err(|e| invalid(e.to_string()))?;
                Simulation::from_state(aircraft, trim.state, trim.surfaces, self.config)
            }
            Start::State { state, throttle } => {
                let surfaces = Surfaces {
                    throttle: *throttle,
                    ..Surfaces::default()
                };
                Simulation::from_state(aircraft, *state, surfaces, self.config)
            }
        };
        if let Pilot::Figure(figure) = self.pilot {
            sim.start_figure(figure);
        }
        Ok(sim)
    }

    /// The inputs of a schedule at time `t`: those of the last entry that has begun, found by
    /// binary search (a linear scan from the end made a 200 000-entry schedule ten times slower).
    pub fn scheduled_inputs(schedule: &[(f64, ControlInputs)], t: f64) -> ControlInputs {
        let begun = schedule.partition_point(|(start, _)| *start <= t + 1e-12);
        begun
            .checked_sub(1)
            .map(|i| schedule[i].1)
            .unwrap_or_default()
    }
}

fn finite3(what: &str, v: [f64; 3]) -> Result<Vector3<f64>, FlightScenarioError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vector3::from(v))
    } else {
        Err(invalid(format!("{what} = {v:?} has a non-finite value")))
    }
}

/// `[x, y, z]` as messages show numbers.
fn shown3(v: &Vector3<f64>) -> String {
    format!("[{}, {}, {}]", Shown(v.x), Shown(v.y), Shown(v.z))
}

fn positive(what: &str, v: f64) -> Result<f64, FlightScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(format!(
            "{what} = {} must be a positive number",
            Shown(v)
        )))
    }
}

impl File {
    fn validate(self) -> Result<FlightScenario, FlightScenarioError> {
        let aircraft = Aircraft::load(&self.aircraft).map_err(|e| invalid(e.to_string()))?;
        let figure = self
            .maneuver
            .as_deref()
            .map(|m| m.parse::<Figure>().map_err(|e| invalid(e.to_string())))
            .transpose()?;
        let pilot = match (figure, self.inputs.is_empty()) {
            (Some(_), false) => {
                return Err(invalid("give either maneuver or [[inputs]], not both"));
            }
            (Some(figure), true) => Pilot::Figure(figure),
            (None, _) => {
                let mut schedule = Vec::with_capacity(self.inputs.len());
                for (i, entry) in self.inputs.iter().enumerate() {
                    let values = [entry.t, entry.pitch, entry.roll, entry.yaw, entry.throttle];
                    if values.iter().any(|v| !v.is_finite()) {
                        return Err(invalid(format!("inputs[{i}] has a non-finite value")));
                    }
                    for (name, v) in [
                        ("pitch", entry.pitch),
                        ("roll", entry.roll),
                        ("yaw", entry.yaw),
                    ] {
                        if !(-1.0..=1.0).contains(&v) {
                            return Err(invalid(format!(
                                "inputs[{i}].{name} = {} is out of range (−1…1)",
                                Shown(v)
                            )));
                        }
                    }
                    if !(0.0..=1.0).contains(&entry.throttle) {
                        return Err(invalid(format!(
                            "inputs[{i}].throttle = {} is out of range (0…1)",
                            Shown(entry.throttle)
                        )));
                    }
                    if i > 0 && entry.t < self.inputs[i - 1].t {
                        return Err(invalid(format!(
                            "inputs[{i}].t = {} comes before inputs[{}].t",
                            Shown(entry.t),
                            i - 1
                        )));
                    }
                    schedule.push((
                        entry.t,
                        ControlInputs {
                            pitch: entry.pitch,
                            roll: entry.roll,
                            yaw: entry.yaw,
                            throttle: entry.throttle,
                        },
                    ));
                }
                Pilot::Schedule(schedule)
            }
        };
        let duration = match (self.duration, &pilot) {
            (Some(d), _) => {
                let d = positive("duration", d)?;
                if d > MAX_DURATION {
                    return Err(invalid(format!(
                        "duration = {} s is longer than {MAX_DURATION} s",
                        Shown(d)
                    )));
                }
                Some(d)
            }
            (None, Pilot::Figure(_)) => None,
            (None, Pilot::Schedule(_)) => {
                return Err(invalid("duration is required without a maneuver"));
            }
        };
        let dt = positive("dt", self.dt.unwrap_or(DEFAULT_DT))?;
        if dt > 0.1 {
            return Err(invalid(format!(
                "dt = {} s is too coarse for the flight model (at most 0.1 s)",
                Shown(dt)
            )));
        }
        if duration.is_none() && FIGURE_ALLOWANCE_S / dt > MAX_FLIGHT_STEPS as f64 {
            return Err(invalid(format!(
                "dt = {} s is too fine for a figure flown to its end: a figure is given up to \
                 {FIGURE_ALLOWANCE_S} s, {:.3e} steps at this dt, past the limit of \
                 {MAX_FLIGHT_STEPS:.0e}; the smallest dt for a figure without a duration is {} s",
                Shown(dt),
                FIGURE_ALLOWANCE_S / dt,
                Shown(MIN_FIGURE_DT)
            )));
        }
        if let Some(d) = duration {
            let steps = d / dt;
            if steps > MAX_FLIGHT_STEPS as f64 {
                return Err(invalid(format!(
                    "duration = {} s at dt = {} s is {steps:.3e} steps; the limit is \
                     {MAX_FLIGHT_STEPS:.0e} (e.g. an hour at dt = 0.18 ms): use a larger dt or a \
                     shorter duration",
                    Shown(d),
                    Shown(dt)
                )));
            }
        }
        let scheme = self
            .scheme
            .as_deref()
            .map(|s| s.parse::<Scheme>().map_err(|e| invalid(e.to_string())))
            .transpose()?
            .unwrap_or(Scheme::ThreeRegime);
        let switching = SwitchingConfig::from_degrees(
            self.threshold_deg
                .unwrap_or(SwitchingConfig::THRESHOLD_DEFAULT_DEG),
            self.hysteresis_deg.unwrap_or(0.0),
        )
        .map_err(|e| invalid(e.to_string()))?;
        let output_interval = match self.output_interval {
            Some(v) if !(v.is_finite() && v >= 0.0) => {
                return Err(invalid(format!(
                    "output_interval = {} must be a non-negative number of seconds",
                    Shown(v)
                )));
            }
            Some(v) => v,
            None => 0.0,
        };
        let start = self.start(&aircraft, figure)?;
        Ok(FlightScenario {
            description: self.description,
            aircraft,
            start,
            pilot,
            duration,
            config: SimConfig {
                dt,
                scheme,
                switching,
                ground: self.ground.unwrap_or(true),
                ..SimConfig::default()
            },
            output_interval,
        })
    }

    fn start(
        &self,
        aircraft: &Aircraft,
        figure: Option<Figure>,
    ) -> Result<Start, FlightScenarioError> {
        let initial = self.initial.clone().unwrap_or(InitialFile {
            trim_speed: None,
            altitude_m: None,
            heading_deg: None,
            euler_deg: None,
            velocity_body: None,
            omega_body_deg_s: None,
            throttle: None,
        });
        let altitude = initial.altitude_m.unwrap_or(START_ALTITUDE);
        let (low, high) = ALTITUDE_RANGE_M;
        if !(low..=high).contains(&altitude) {
            return Err(invalid(format!(
                "initial.altitude_m = {} is out of range ({low}…{high} m: the ground to \
                 the top of the tabulated atmosphere)",
                Shown(altitude)
            )));
        }
        let explicit = initial.euler_deg.is_some()
            || initial.velocity_body.is_some()
            || initial.omega_body_deg_s.is_some()
            || initial.throttle.is_some();
        if explicit {
            if initial.trim_speed.is_some() || initial.heading_deg.is_some() {
                return Err(invalid(
                    "initial: give trim_speed (and heading_deg) or an explicit state (euler_deg, velocity_body, omega_body_deg_s, throttle), not both",
                ));
            }
            let e = finite3("initial.euler_deg", initial.euler_deg.unwrap_or([0.0; 3]))?;
            let velocity = finite3(
                "initial.velocity_body",
                initial
                    .velocity_body
                    .unwrap_or([aircraft.speeds.trim, 0.0, 0.0]),
            )?;
            // Scaled, so that [1e300, 0, 0] is 1e300 m/s and not an overflow to inf.
            let largest = velocity.amax();
            let speed = if largest > 0.0 {
                largest * (velocity / largest).norm()
            } else {
                0.0
            };
            if speed > MAX_INITIAL_SPEED {
                return Err(invalid(format!(
                    "initial.velocity_body = {} has an airspeed of {} m/s; the range is \
                     0…{MAX_INITIAL_SPEED} m/s",
                    shown3(&velocity),
                    Shown(speed)
                )));
            }
            let omega = finite3(
                "initial.omega_body_deg_s",
                initial.omega_body_deg_s.unwrap_or([0.0; 3]),
            )?;
            if let Some(w) = omega.iter().find(|w| w.abs() > MAX_INITIAL_RATE_DEG_S) {
                return Err(invalid(format!(
                    "initial.omega_body_deg_s = {} has a rate of {} °/s; the range is \
                     ±{MAX_INITIAL_RATE_DEG_S} °/s per axis",
                    shown3(&omega),
                    Shown(*w)
                )));
            }
            let throttle = initial.throttle.unwrap_or(0.5);
            if !(0.0..=1.0).contains(&throttle) {
                return Err(invalid(format!(
                    "initial.throttle = {} is out of range (0…1)",
                    Shown(throttle)
                )));
            }
            return Ok(Start::State {
                state: FlightState::new(
                    Vector3::new(0.0, 0.0, -altitude),
                    velocity,
                    omega.map(f64::to_radians),
                    Attitude::Euler(Euler::from_degrees(e.x, e.y, e.z)),
                ),
                throttle,
            });
        }
        let speed = initial
            .trim_speed
            .unwrap_or_else(|| figure.map_or(aircraft.speeds.trim, |f| f.entry_speed(aircraft)));
        let heading = initial.heading_deg.unwrap_or(0.0);
        if !heading.is_finite() {
            return Err(invalid(format!(
                "initial.heading_deg = {} must be a number",
                Shown(heading)
            )));
        }
        Ok(Start::Trim {
            speed: positive("initial.trim_speed", speed)?,
            altitude,
            heading: heading.to_radians(),
        })
    }
}

/// The result of a flown scenario, its rows held in memory ([`FlightScenario::fly`] streams them
/// instead).
#[derive(Debug, Clone)]
pub struct FlightRun {
    /// Every output row.
    pub rows: Vec<super::TrajectoryRow>,
    /// The chart switches (the first and latest ones of a very long flight).
    pub switches: Vec<crate::attitude::ChartSwitch>,
    /// How the flight ended.
    pub ended: FlightEnd,
    /// The time the run ended, s.
    pub end: f64,
}

impl FlightRun {
    /// Whether the state left the finite numbers (the run stopped there).
    pub fn blew_up(&self) -> bool {
        matches!(self.ended, FlightEnd::Halted(Halt::NonFinite { .. }))
    }
}

/// How a flight ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlightEnd {
    /// The scenario's duration was flown.
    Duration,
    /// The figure was done.
    FigureDone,
    /// The caller's stop time was reached.
    Stop,
    /// The simulation halted: ground contact or a non-finite state.
    Halted(Halt),
}

/// What a streamed flight left behind besides its rows.
#[derive(Debug, Clone)]
pub struct FlightSummary {
    /// Rows written.
    pub rows: u64,
    /// The switch log, bounded.
    pub switches: crate::attitude::SwitchLog,
    /// How the flight ended.
    pub ended: FlightEnd,
    /// The time the run ended, s.
    pub end: f64,
}

/// Why a flight could not be flown to its end.
#[derive(Debug, thiserror::Error)]
pub enum FlyError {
    /// The scenario could not start (an untrimmable entry, say).
    #[error("{0}")]
    Scenario(#[from] FlightScenarioError),
    /// A row could not be written.
    #[error("cannot write the trajectory: {0}")]
    Write(#[from] std::io::Error),
    /// A figure without a duration had not ended within [`MAX_FLIGHT_STEPS`].
    #[error(
        "the figure had not ended after {steps:.0e} steps (t = {t:.1} s at dt = {} s), the \
         limit of one flight: give a duration or a larger dt",
        Shown(*.dt)
    )]
    StepLimit {
        /// Steps taken.
        steps: u64,
        /// Time reached, s.
        t: f64,
        /// The step, s.
        dt: f64,
    },
}

impl FlightScenario {
    /// Flies the scenario: the figure until it is done (or `duration`), or the schedule for
    /// `duration`, recording a row every `output_interval`.
    pub fn run(&self) -> Result<FlightRun, FlyError> {
        self.run_until(None)
    }

    /// [`FlightScenario::run`], stopping early at time `stop` if it comes first.
    pub fn run_until(&self, stop: Option<f64>) -> Result<FlightRun, FlyError> {
        let mut rows = Vec::new();
        let summary = self.fly(stop, |row| {
            rows.push(row.clone());
            Ok(())
        })?;
        Ok(FlightRun {
            rows,
            switches: summary.switches.kept().to_vec(),
            ended: summary.ended,
            end: summary.end,
        })
    }

    /// Flies the scenario, handing each output row to `row` as it is made, so that memory does
    /// not grow with the flight (a one-hour flight kept whole, a row a step, takes 715 MB). At most
    /// [`MAX_FLIGHT_STEPS`] steps; an error from `row` ends the flight with that error.
    pub fn fly(
        &self,
        stop: Option<f64>,
        row: impl FnMut(&super::TrajectoryRow) -> std::io::Result<()>,
    ) -> Result<FlightSummary, FlyError> {
        self.fly_from(self.simulation()?, stop, row)
    }

    /// [`FlightScenario::fly`] from a simulation made by [`FlightScenario::simulation`], so that
    /// a caller can learn that the scenario cannot start (an untrimmable entry) before it writes
    /// anything.
    pub fn fly_from(
        &self,
        mut sim: Simulation,
        stop: Option<f64>,
        mut row: impl FnMut(&super::TrajectoryRow) -> std::io::Result<()>,
    ) -> Result<FlightSummary, FlyError> {
        let dt = self.config.dt;
        let limit = self
            .duration
            .unwrap_or(MAX_DURATION)
            .min(stop.unwrap_or(f64::INFINITY));
        let mut written = 0u64;
        let mut emit = |sim: &Simulation, written: &mut u64| {
            *written += 1;
            row(&super::TrajectoryRow::from_simulation(sim))
        };
        emit(&sim, &mut written)?;
        let mut last_row_t = sim.t();
        let mut next_row = self.output_interval;
        let mut stepped = false;
        // Before each step: the row of the step before, when one is due; the end of a figure or
        // of the time; the schedule's controls for the step.
        let (steps, stop_reason) = sim.fly(MAX_FLIGHT_STEPS, |sim| {
            if stepped {
                if sim.t() + 1e-9 >= next_row {
                    if let Err(e) = emit(sim, &mut written) {
                        return ControlFlow::Break(Err(e));
                    }
                    last_row_t = sim.t();
                    next_row += self.output_interval;
                }
                if self.duration.is_none() && sim.maneuver().is_some_and(|(_, done)| done) {
                    return ControlFlow::Break(Ok(FlightEnd::FigureDone));
                }
            }
            stepped = true;
            if sim.t() + 0.5 * dt >= limit {
                return ControlFlow::Break(Ok(
                    if stop.is_some_and(|s| s <= self.duration.unwrap_or(MAX_DURATION)) {
                        FlightEnd::Stop
                    } else {
                        FlightEnd::Duration
                    },
                ));
            }
            if let Pilot::Schedule(schedule) = &self.pilot {
                sim.set_manual_inputs(Self::scheduled_inputs(schedule, sim.t()));
            }
            ControlFlow::Continue(())
        });
        let ended = match stop_reason {
            FlightStop::Asked(end) => end?,
            FlightStop::Halted(halt) => FlightEnd::Halted(halt),
            FlightStop::StepLimit => {
                return Err(FlyError::StepLimit {
                    steps,
                    t: sim.t(),
                    dt,
                });
            }
        };
        // The last state is always a row (a non-finite one too: it says where it went).
        if last_row_t + 0.5 * dt < sim.t() {
            emit(&sim, &mut written)?;
        }
        Ok(FlightSummary {
            rows: written,
            switches: sim.switch_log().clone(),
            ended,
            end: sim.t(),
        })
    }
}
