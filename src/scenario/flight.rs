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

use nalgebra::Vector3;
use serde::Deserialize;

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::attitude::{Attitude, Euler, Scheme, SwitchingConfig};
use crate::autopilot::Figure;
use crate::dynamics::FlightState;
use crate::sim::{DEFAULT_DT, START_ALTITUDE, SimConfig, Simulation};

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

impl FlightScenario {
    /// Parses TOML (`is_json` false) or JSON text and validates it.
    pub fn parse(text: &str, is_json: bool) -> Result<Self, FlightScenarioError> {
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

    /// The inputs of a schedule at time `t`.
    pub fn scheduled_inputs(schedule: &[(f64, ControlInputs)], t: f64) -> ControlInputs {
        schedule
            .iter()
            .rev()
            .find(|(start, _)| *start <= t + 1e-12)
            .map(|(_, inputs)| *inputs)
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

fn positive(what: &str, v: f64) -> Result<f64, FlightScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(format!("{what} = {v} must be a positive number")))
    }
}

impl File {
    fn validate(self) -> Result<FlightScenario, FlightScenarioError> {
        let aircraft = Aircraft::load(&self.aircraft).map_err(|e| invalid(e.to_string()))?;
        let figure = self
            .maneuver
            .as_deref()
            .map(|m| m.parse::<Figure>().map_err(invalid))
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
                                "inputs[{i}].{name} = {v} is out of range (−1…1)"
                            )));
                        }
                    }
                    if !(0.0..=1.0).contains(&entry.throttle) {
                        return Err(invalid(format!(
                            "inputs[{i}].throttle = {} is out of range (0…1)",
                            entry.throttle
                        )));
                    }
                    if i > 0 && entry.t < self.inputs[i - 1].t {
                        return Err(invalid(format!(
                            "inputs[{i}].t = {} comes before inputs[{}].t",
                            entry.t,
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
                        "duration = {d} s is longer than {MAX_DURATION} s"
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
                "dt = {dt} s is too coarse for the flight model (at most 0.1 s)"
            )));
        }
        let scheme = self
            .scheme
            .as_deref()
            .map(|s| s.parse::<Scheme>().map_err(invalid))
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
                    "output_interval = {v} must be a non-negative number of seconds"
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
        if !altitude.is_finite() {
            return Err(invalid(format!(
                "initial.altitude_m = {altitude} must be a number"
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
            let omega = finite3(
                "initial.omega_body_deg_s",
                initial.omega_body_deg_s.unwrap_or([0.0; 3]),
            )?;
            let throttle = initial.throttle.unwrap_or(0.5);
            if !(0.0..=1.0).contains(&throttle) {
                return Err(invalid(format!(
                    "initial.throttle = {throttle} is out of range (0…1)"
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
                "initial.heading_deg = {heading} must be a number"
            )));
        }
        Ok(Start::Trim {
            speed: positive("initial.trim_speed", speed)?,
            altitude,
            heading: heading.to_radians(),
        })
    }
}

/// The result of a flown scenario.
#[derive(Debug, Clone)]
pub struct FlightRun {
    pub rows: Vec<super::TrajectoryRow>,
    pub switches: Vec<crate::attitude::ChartSwitch>,
    /// Whether plain Euler angles left the finite numbers (the run stopped there).
    pub blew_up: bool,
    /// The time the run ended, s.
    pub end: f64,
}

impl FlightScenario {
    /// Flies the scenario: the figure until it is done (or `duration`), or the schedule for
    /// `duration`, recording a row every `output_interval`.
    pub fn run(&self) -> Result<FlightRun, FlightScenarioError> {
        self.run_until(None)
    }

    /// [`FlightScenario::run`], stopping early at time `stop` if it comes first.
    pub fn run_until(&self, stop: Option<f64>) -> Result<FlightRun, FlightScenarioError> {
        let mut sim = self.simulation()?;
        let dt = self.config.dt;
        let limit = self
            .duration
            .unwrap_or(MAX_DURATION)
            .min(stop.unwrap_or(f64::INFINITY));
        let mut rows = vec![super::TrajectoryRow::from_simulation(&sim)];
        let mut next_row = self.output_interval;
        while sim.t() + 0.5 * dt < limit {
            if let Pilot::Schedule(schedule) = &self.pilot {
                sim.set_manual_inputs(Self::scheduled_inputs(schedule, sim.t()));
            }
            sim.step();
            if sim.blew_up() {
                break;
            }
            if sim.t() + 1e-9 >= next_row {
                rows.push(super::TrajectoryRow::from_simulation(&sim));
                next_row += self.output_interval;
            }
            if self.duration.is_none() && sim.maneuver().is_some_and(|(_, done)| done) {
                break;
            }
        }
        if rows.last().is_none_or(|r| r.t + 0.5 * dt < sim.t()) {
            rows.push(super::TrajectoryRow::from_simulation(&sim));
        }
        Ok(FlightRun {
            rows,
            switches: sim.switches().to_vec(),
            blew_up: sim.blew_up(),
            end: sim.t(),
        })
    }
}
