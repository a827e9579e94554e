//! A figure as a sequence of named phases, flown by one executor.
//!
//! Every figure we fly lives in one vertical plane, fixed at entry: forward `f` (the entry
//! heading), `up`, and the normal `n = f × up` (the entry's right wing). The executor
//! tracks the *ideal* path angle a about n (0 = entry heading, 90° = straight up, 180° = heading
//! reversed) and which way the wings face (`side`: body y along +n or −n), and flies each phase
//! with four primitives:
//! - **Line**: hold the ideal direction; the nose leads it by the α the line needs.
//! - **Level**: a line held level, climbing or descending back to the entry altitude.
//! - **Pull**: turn the velocity by a given angle about the wing axis at a given load factor (or,
//!   on a loop's back half, on the arc that ends level at the entry altitude).
//! - **Roll**: roll about the nose by a given angle while holding the line.
//! - **Pivot**: yaw the nose from straight up to straight down (the hammerhead's stall turn).
//!
//! Guidance uses body-frame vectors only (no Euler angles), so it is the same at the vertical as
//! anywhere else; its output is body-rate commands for [`rate_control`](super::rate_control).

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::rate_control::inputs_for_rates;
use super::{FlightContext, Maneuver};
use crate::aircraft::ControlInputs;
use crate::aircraft::aero::air_angles;
use crate::attitude::angle::wrap_pi;
use crate::dynamics::atmosphere::G0;

/// What a phase does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Step {
    /// Hold the ideal line until a condition holds.
    Line { until: Until, throttle: f64 },
    /// Level flight on the ideal heading, climbing or descending gently back to the entry
    /// altitude.
    Level { until: Until, throttle: f64 },
    /// Turn the path by `turn_deg` about the wing axis at `load_g` (normal load factor), or on
    /// the arc that ends level at the entry altitude when `to_entry_altitude`.
    Pull {
        turn_deg: f64,
        load_g: f64,
        to_entry_altitude: bool,
        throttle: f64,
    },
    /// Roll `angle_deg` (positive: to the right) at `rate_deg_s`, holding the line.
    Roll {
        angle_deg: f64,
        rate_deg_s: f64,
        throttle: f64,
    },
    /// Yaw the nose from up, through the horizon, to down at `rate_deg_s`.
    Pivot { rate_deg_s: f64, throttle: f64 },
}

/// When a line ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Until {
    Seconds(f64),
    /// Airspeed below this fraction of the entry speed.
    SlowerThan(f64),
    /// Airspeed above this fraction of the entry speed.
    FasterThan(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phase {
    pub name: &'static str,
    pub step: Step,
}

impl Phase {
    pub const fn line(name: &'static str, until: Until, throttle: f64) -> Self {
        Self {
            name,
            step: Step::Line { until, throttle },
        }
    }

    pub const fn level(name: &'static str, until: Until, throttle: f64) -> Self {
        Self {
            name,
            step: Step::Level { until, throttle },
        }
    }

    pub const fn pull(name: &'static str, turn_deg: f64, load_g: f64, throttle: f64) -> Self {
        Self {
            name,
            step: Step::Pull {
                turn_deg,
                load_g,
                to_entry_altitude: false,
                throttle,
            },
        }
    }

    /// A pull that ends level at the entry altitude (a loop's back half).
    pub const fn pull_to_entry_altitude(
        name: &'static str,
        turn_deg: f64,
        load_g: f64,
        throttle: f64,
    ) -> Self {
        Self {
            name,
            step: Step::Pull {
                turn_deg,
                load_g,
                to_entry_altitude: true,
                throttle,
            },
        }
    }

    pub const fn roll(name: &'static str, angle_deg: f64, rate_deg_s: f64, throttle: f64) -> Self {
        Self {
            name,
            step: Step::Roll {
                angle_deg,
                rate_deg_s,
                throttle,
            },
        }
    }

    pub const fn pivot(name: &'static str, rate_deg_s: f64, throttle: f64) -> Self {
        Self {
            name,
            step: Step::Pivot {
                rate_deg_s,
                throttle,
            },
        }
    }

    /// One second of the entry line at full power: every figure starts so.
    pub const ENTRY: Phase = Phase::line("entry", Until::Seconds(1.0), 1.0);

    /// The end of a figure: three seconds of level flight on the line it has reached.
    pub const EXIT: Phase = Phase::line("exit", Until::Seconds(3.0), 0.6);
}

/// From an inverted 45° down line: a half roll upright on the line, and the pull-out to level
/// (the back half of a Cuban eight).
pub fn half_roll_and_pull_out(load_g: f64) -> [Phase; 5] {
    [
        Phase::line("down-line", Until::Seconds(0.6), 0.4),
        Phase::roll("half-roll", 180.0, 180.0, 0.4),
        Phase::line("down-line", Until::Seconds(0.6), 0.4),
        Phase::pull("pull-out", 45.0, load_g, 0.6),
        Phase::EXIT,
    ]
}

/// The plane of the figure, fixed at entry (NED unit vectors).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Plane {
    forward: Vector3<f64>,
    up: Vector3<f64>,
    normal: Vector3<f64>,
    entry_altitude: f64,
    entry_speed: f64,
}

impl Plane {
    /// The direction at path angle `a` about the normal.
    fn direction(&self, a: f64) -> Vector3<f64> {
        self.forward * a.cos() + self.up * a.sin()
    }
}

/// Flies a list of phases.
#[derive(Debug, Clone)]
pub struct FigureFlight {
    name: &'static str,
    phases: Vec<Phase>,
    index: usize,
    plane: Option<Plane>,
    /// Ideal path angle about the plane normal, rad (continuous, not wrapped).
    ideal: f64,
    /// +1 while the right wing points along +n, −1 along −n.
    side: f64,
    /// Time in the current phase, s.
    phase_time: f64,
    /// Angle turned or rolled in the current phase, rad.
    progress: f64,
    /// Measured path angle, continuous.
    path_angle: f64,
    /// Normal acceleration of the current pull-out arc, kept for its last part.
    arc_accel: Option<f64>,
}

/// Bandwidth of nose pointing, 1/s.
const POINTING_GAIN: f64 = 2.5;
/// Bandwidth of the wing-axis alignment, 1/s.
const ROLL_ALIGN_GAIN: f64 = 4.0;
/// Sideslip feedback into yaw rate, 1/s per rad.
const SIDESLIP_GAIN: f64 = 2.0;
/// Most pitch and yaw rate guidance may ask for, rad/s.
const MAX_PITCH_YAW_RATE: f64 = 2.0;

impl FigureFlight {
    pub fn new(name: &'static str, phases: Vec<Phase>) -> Self {
        Self {
            name,
            phases,
            index: 0,
            plane: None,
            ideal: 0.0,
            side: 1.0,
            phase_time: 0.0,
            progress: 0.0,
            path_angle: 0.0,
            arc_accel: None,
        }
    }

    fn next_phase(&mut self) {
        self.index += 1;
        self.phase_time = 0.0;
        self.progress = 0.0;
        self.arc_accel = None;
    }

    /// Nose pointing toward `target` (NED unit vector): pitch and yaw rates that rotate the body
    /// x axis onto it, proportional to the angle, with no singularity except straight behind.
    fn point(body_from_earth: &nalgebra::Matrix3<f64>, target: &Vector3<f64>) -> (f64, f64) {
        let d = body_from_earth * target;
        let lateral = (d.y * d.y + d.z * d.z).sqrt();
        let angle = lateral.atan2(d.x);
        if lateral < 1e-12 {
            return (0.0, 0.0);
        }
        let rate = POINTING_GAIN * angle;
        (
            (-d.z / lateral * rate).clamp(-MAX_PITCH_YAW_RATE, MAX_PITCH_YAW_RATE),
            (d.y / lateral * rate).clamp(-MAX_PITCH_YAW_RATE, MAX_PITCH_YAW_RATE),
        )
    }

    /// Roll rate that turns body y about the nose onto `axis` (NED).
    fn align_wings(body_from_earth: &nalgebra::Matrix3<f64>, axis: &Vector3<f64>) -> f64 {
        let a = body_from_earth * axis;
        ROLL_ALIGN_GAIN * a.z.atan2(a.y)
    }
}

impl Maneuver for FigureFlight {
    fn name(&self) -> &'static str {
        self.name
    }

    fn phase(&self) -> &'static str {
        self.phases.get(self.index).map_or("done", |p| p.name)
    }

    fn is_done(&self) -> bool {
        self.index >= self.phases.len()
    }

    fn update(&mut self, ctx: &FlightContext) -> ControlInputs {
        let state = ctx.state;
        let earth_from_body = state.attitude.earth_from_body();
        let body_from_earth = earth_from_body.transpose();
        let velocity_ned = earth_from_body * state.velocity_body;
        let (airspeed, alpha, beta) = air_angles(&state.velocity_body);
        let plane = *self.plane.get_or_insert_with(|| {
            let down = Vector3::new(0.0, 0.0, 1.0);
            let horizontal = Vector3::new(velocity_ned.x, velocity_ned.y, 0.0);
            let forward = if horizontal.norm() > 1e-6 {
                horizontal.normalize()
            } else {
                let nose = earth_from_body.column(0).into_owned();
                Vector3::new(nose.x, nose.y, 0.0).normalize()
            };
            let up = -down;
            Plane {
                forward,
                up,
                normal: forward.cross(&up),
                entry_altitude: state.altitude(),
                entry_speed: airspeed.max(1.0),
            }
        });
        // The measured path angle in the plane, kept continuous.
        let raw = velocity_ned
            .dot(&plane.up)
            .atan2(velocity_ned.dot(&plane.forward));
        self.path_angle += wrap_pi(raw - self.path_angle);
        self.phase_time += ctx.dt;

        let Some(phase) = self.phases.get(self.index).copied() else {
            // Done: hold the last line, wings as they are.
            let (q, r) = Self::point(&body_from_earth, &plane.direction(self.ideal));
            let p = Self::align_wings(&body_from_earth, &(plane.normal * self.side));
            return inputs_for_rates(
                ctx.aircraft,
                state,
                &Vector3::new(p, q, r),
                ctx.surfaces.throttle,
            );
        };
        let wing_axis = plane.normal * self.side;
        let qs = 0.5
            * ctx
                .aircraft
                .air_data(
                    &crate::dynamics::Motion {
                        position_ned: state.position_ned,
                        velocity_body: state.velocity_body,
                        omega_body: state.omega_body,
                    },
                    0.0,
                )
                .density
            * airspeed
            * airspeed
            * ctx.aircraft.geometry.wing_area_m2;
        // The α a straight line needs here: lift = weight's component along the body's −z.
        let line_alpha = {
            let a33 = earth_from_body[(2, 2)];
            let aero = &ctx.aircraft.aero;
            let needed = ctx.aircraft.mass.mass * G0 * a33 / qs.max(1.0);
            ((needed - aero.lift_0) / aero.lift_alpha).clamp(-0.2, 0.2)
        };
        // Nose target for holding the ideal line: the line turned up (about the wing axis) by
        // the α it needs, plus a correction for the measured path error while there is airspeed.
        let line_target = |ideal: f64, path_angle: f64| {
            let correction = if airspeed > 0.4 * plane.entry_speed {
                (ideal - path_angle).clamp(-0.3, 0.3)
            } else {
                0.0
            };
            plane.direction(ideal + self.side * line_alpha + correction)
        };
        let coordinate = if airspeed > 10.0 {
            SIDESLIP_GAIN * beta
        } else {
            0.0
        };

        let (omega_cmd, throttle, finished) = match phase.step {
            Step::Line { until, throttle } | Step::Level { until, throttle } => {
                // Level: a climb angle of 1° per 4 m of height error, at most 8°.
                let climb = if matches!(phase.step, Step::Level { .. }) {
                    // (an increasing path angle climbs when heading along +forward)
                    ((plane.entry_altitude - state.altitude()) / 4.0)
                        .clamp(-8.0, 8.0)
                        .to_radians()
                        * self.ideal.cos().signum()
                } else {
                    0.0
                };
                let target = line_target(self.ideal + climb, self.path_angle);
                let (q, r) = Self::point(&body_from_earth, &target);
                let p = Self::align_wings(&body_from_earth, &wing_axis);
                let done = match until {
                    Until::Seconds(s) => self.phase_time >= s,
                    Until::SlowerThan(f) => airspeed < f * plane.entry_speed,
                    Until::FasterThan(f) => airspeed > f * plane.entry_speed,
                };
                (Vector3::new(p, q, r + 0.3 * coordinate), throttle, done)
            }
            Step::Pull {
                turn_deg,
                load_g,
                to_entry_altitude,
                throttle,
            } => {
                let turn = turn_deg.to_radians();
                let turned = self.side * (self.path_angle - self.ideal);
                let remaining = turn - turned;
                let aero = &ctx.aircraft.aero;
                let mass = ctx.aircraft.mass.mass;
                let alpha_max = 0.8 * aero.alpha_stall_deg.to_radians();
                // Gravity's share along the lift direction (body −z): a33·g.
                let gravity_along_lift = G0 * earth_from_body[(2, 2)];
                // The lift acceleration this pull asks for: a load factor, or on a loop's back
                // half the centripetal acceleration of the arc that ends level at the entry
                // altitude, plus what gravity takes.
                let mut lift_accel = self.arc_accel.unwrap_or(load_g * G0);
                let end = self.ideal + self.side * turn;
                if to_entry_altitude && remaining > 0.3 && (self.path_angle - end).cos() < 0.9 {
                    let drop = self.side * (self.path_angle.cos() - end.cos());
                    let height = state.altitude() - plane.entry_altitude;
                    if drop < -1e-3 && height > 0.0 {
                        let radius = height / -drop;
                        lift_accel = airspeed * airspeed / radius + gravity_along_lift;
                        self.arc_accel = Some(lift_accel);
                    }
                }
                // Lift through α: the α that gives this lift, within 80% of the stall.
                let alpha_cmd = ((mass * lift_accel / qs.max(1.0) - aero.lift_0) / aero.lift_alpha)
                    .clamp(-alpha_max, alpha_max);
                let achieved = (aero.lift_0 + aero.lift_alpha * alpha_cmd) * qs / mass;
                let path_rate = (achieved - gravity_along_lift) / airspeed.max(5.0);
                let q = if airspeed > 10.0 {
                    path_rate + 4.0 * (alpha_cmd - alpha)
                } else {
                    path_rate
                };
                let p = Self::align_wings(&body_from_earth, &wing_axis);
                // The path keeps turning while α unloads onto the line: end that much early.
                let done = remaining <= 0.02 + 0.6 * alpha.abs().min(0.3);
                if done {
                    self.ideal += self.side * turn;
                }
                (
                    Vector3::new(p, q.min(MAX_PITCH_YAW_RATE), coordinate),
                    throttle,
                    done,
                )
            }
            Step::Roll {
                angle_deg,
                rate_deg_s,
                throttle,
            } => {
                let angle = angle_deg.to_radians();
                self.progress += state.omega_body.x * ctx.dt;
                let remaining = angle - self.progress;
                let rate = rate_deg_s.to_radians();
                // Slow down over the last part so the roll stops on its angle.
                let p = (remaining * ROLL_ALIGN_GAIN * 2.0).clamp(-rate, rate);
                let (q, r) =
                    Self::point(&body_from_earth, &line_target(self.ideal, self.path_angle));
                let done = remaining.abs() < 0.03 && state.omega_body.x.abs() < 0.5;
                if done && (angle_deg / 180.0).round() as i64 % 2 != 0 {
                    self.side = -self.side;
                }
                (Vector3::new(p, q, r), throttle, done)
            }
            Step::Pivot {
                rate_deg_s,
                throttle,
            } => {
                let rate = rate_deg_s.to_radians();
                let nose = earth_from_body.column(0).into_owned();
                // Keep the nose in the plane across the figure (normal = entry forward).
                let off_plane = nose.dot(&plane.forward);
                let floor = earth_from_body.column(2).into_owned();
                let facing = floor.dot(&plane.forward).signum();
                // Pitch toward −z moves the nose away from the way the floor faces.
                let q = 3.0 * off_plane * facing;
                // Roll so the floor keeps facing along ±forward.
                let target = body_from_earth * (plane.forward * facing);
                let p = ROLL_ALIGN_GAIN * (-target.y).atan2(target.z);
                let down_ness = -nose.dot(&plane.up);
                // Slow the yaw over the last part so the nose stops on the down line.
                let to_go = down_ness.clamp(-1.0, 1.0).acos();
                let rate = rate.min(2.0 * to_go + 0.05);
                let done = to_go < (8.0_f64).to_radians() && state.omega_body.z.abs() < 0.4;
                if done {
                    self.side = -self.side;
                    self.ideal += PI;
                    self.path_angle = self.ideal;
                }
                (Vector3::new(p, q, rate), throttle, done)
            }
        };
        if finished {
            self.next_phase();
        }
        inputs_for_rates(ctx.aircraft, state, &omega_cmd, throttle)
    }
}
