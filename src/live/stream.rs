//! A vehicle's attitude as it arrives: the messages of the followed system made into the same
//! time series a log is ([`FlightLog`]), with the chart the three-regime scheme holds each
//! sample in followed as it comes, and bounded: the samples of the last
//! [`LiveConfig::window_s`] seconds are kept, the switch log is bounded as
//! [`SwitchLog`](crate::attitude::SwitchLog) is.
//!
//! - **Attitude**: `ATTITUDE_QUATERNION` (with its `repr_offset_q` applied in the as-logged
//!   frame) is preferred; `ATTITUDE`, itself Euler angles and so singular at θ = ±90°, is used
//!   only until the first quaternion arrives, and said so in [`LiveStream::notes`].
//! - **Time**: the message's `time_boot_ms`, as seconds from the followed system's first
//!   sample. A sample not after the last is skipped and counted (as a log's are); a sender
//!   whose clock goes back for good (a reboot) is followed on its new clock after
//!   [`REBOOT_SAMPLES`] such samples, continuing the series where it stopped.
//! - **Beside it**: body rates from the attitude message itself; position
//!   (`LOCAL_POSITION_NED`), altitude (`GLOBAL_POSITION_INT`, else `VFR_HUD`) and airspeed
//!   (`VFR_HUD`) arrive at their own times and are held at each attitude sample.
//! - **Who**: the system the user picked, else the first flight controller heard
//!   (a `HEARTBEAT` with an autopilot other than `MAV_AUTOPILOT_INVALID`), else, before any
//!   heartbeat, the first system that sends an attitude. Every system heard is listed.
//! - **Frame**: the user's, else the tailsitter frame for a vehicle whose heartbeat says it is
//!   a tailsitter, else as the vehicle reports (module [`crate::log::body_frame`]). Each sample
//!   keeps what the vehicle reported, so a change of frame (the vehicle's type heard late, the
//!   user's choice) turns every kept sample into the new frame from the report itself, exactly
//!   as if it had been shown so from the start.

use std::collections::VecDeque;

use nalgebra::Vector3;
use serde::Serialize;

use crate::attitude::{Attitude, Chart, ChartSwitch, ChartSwitching, Euler, Quaternion, Scheme};
use crate::log::body_frame::BodyFrame;
use crate::log::series::SkipCounts;
use crate::log::{
    AnalysisConfig, FlightLog, LogFormat, LogSource, MAX_LOG_SAMPLES, SideChannels, SkipReason,
};

use super::decoder::{LinkCounts, MavlinkDecoder, Received, Telemetry};

/// Samples in a row with a time before the last that make the sender's clock taken as reset.
pub const REBOOT_SAMPLES: u32 = 25;

/// The most systems listed on one link.
pub const MAX_SYSTEMS: usize = 64;

/// The most notes kept.
const MAX_NOTES: usize = 32;

/// `MAV_TYPE`s of tailsitters: duorotor, quadrotor, and the generic one.
pub const TAILSITTER_TYPES: [u32; 3] = [19, 20, 23];

/// `MAV_AUTOPILOT_INVALID`: a sender that is not a flight controller.
const AUTOPILOT_INVALID: u32 = 8;

/// How a stream is followed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiveConfig {
    /// The body frame; `None` chooses by the vehicle's type.
    pub frame: Option<BodyFrame>,
    /// The system id to follow; `None` follows the first flight controller heard.
    pub system: Option<u32>,
    /// Θ, hysteresis and k, as for a log.
    pub analysis: AnalysisConfig,
    /// Samples older than this many seconds (stream time) are let go.
    pub window_s: f64,
}

impl LiveConfig {
    /// The views' window unless set: ten minutes (150 000 samples at 250 Hz, about 15 MB).
    pub const WINDOW_DEFAULT_S: f64 = 600.0;
}

impl Default for LiveConfig {
    fn default() -> Self {
        Self {
            frame: None,
            system: None,
            analysis: AnalysisConfig::default(),
            window_s: Self::WINDOW_DEFAULT_S,
        }
    }
}

/// A system heard on the link.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Vehicle {
    /// Its MAVLink system id.
    pub system: u32,
    /// `MAV_TYPE` from its heartbeat, once heard.
    pub vehicle_type: Option<u32>,
    /// `MAV_AUTOPILOT` from its heartbeat, once heard.
    pub autopilot: Option<u32>,
    /// Messages decoded from it.
    pub messages: u64,
}

impl Vehicle {
    /// Whether its heartbeat says it is a tailsitter.
    pub fn is_tailsitter(&self) -> bool {
        self.vehicle_type
            .is_some_and(|t| TAILSITTER_TYPES.contains(&t))
    }

    /// Its type in words, from `MAV_TYPE`.
    pub fn describe(&self) -> String {
        let kind = match self.vehicle_type {
            None => "no heartbeat yet",
            Some(1) => "fixed wing",
            Some(2) => "quadrotor",
            Some(4) => "helicopter",
            Some(6) => "ground station",
            Some(13) => "hexarotor",
            Some(14) => "octorotor",
            Some(16) => "flapping wing",
            Some(19) => "tailsitter (duorotor)",
            Some(20) => "tailsitter (quadrotor)",
            Some(21) => "VTOL tiltrotor",
            Some(22) => "VTOL fixed rotor",
            Some(23) => "tailsitter",
            Some(24) => "VTOL tiltwing",
            Some(_) => "other type",
        };
        match self.vehicle_type {
            Some(t) => format!("system {}: {kind} (MAV_TYPE {t})", self.system),
            None => format!("system {}: {kind}", self.system),
        }
    }
}

/// What the stream's messages gave, beside the link's own counts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct StreamCounts {
    /// The link's bytes and frames.
    pub link: LinkCounts,
    /// `ATTITUDE_QUATERNION` messages from the followed system.
    pub attitude_quaternion: u64,
    /// `ATTITUDE` messages from the followed system.
    pub attitude_euler: u64,
    /// Attitude samples kept.
    pub samples: u64,
    /// Attitude samples skipped (a zero or non-finite quaternion, a time not after the last).
    pub skipped: u64,
    /// Messages from systems not followed.
    pub other_systems: u64,
    /// Samples let go from the window's start.
    pub let_go: u64,
}

/// One attitude as the vehicle sent it (its float32 numbers, 48 bytes): what a sample in any
/// frame is made from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reported {
    /// `ATTITUDE_QUATERNION`: q1…q4, the body rates, and `repr_offset_q` (all zero: none).
    Quaternion {
        /// w x y z, earth_from_body in the reported frame.
        q: [f32; 4],
        /// p q r, rad/s.
        rates: [f32; 3],
        /// The display offset.
        offset: [f32; 4],
    },
    /// `ATTITUDE`: Euler angles and the body rates.
    Euler {
        /// φ θ ψ, rad.
        roll_pitch_yaw: [f32; 3],
        /// p q r, rad/s.
        rates: [f32; 3],
    },
}

impl Reported {
    /// The estimate (not normalised), the rates (zeros where not finite) and the display offset
    /// (normalised; `None` where not set), in the reported frame.
    fn parts(&self) -> (Quaternion, Vector3<f64>, Option<Quaternion>) {
        let (q, rates, offset) = match *self {
            Reported::Quaternion { q, rates, offset } => {
                let offset = quaternion_of(offset);
                (
                    quaternion_of(q),
                    vector_of(rates),
                    (offset.norm() > 0.0).then(|| offset.normalized()),
                )
            }
            Reported::Euler {
                roll_pitch_yaw: [roll, pitch, yaw],
                rates,
            } => {
                let euler = Euler::new(f64::from(yaw), f64::from(pitch), f64::from(roll));
                (Quaternion::from_euler(&euler), vector_of(rates), None)
            }
        };
        let rates = if rates.iter().all(|c| c.is_finite()) {
            rates
        } else {
            Vector3::zeros()
        };
        (q, rates, offset)
    }

    /// The attitude and rates shown in `frame`.
    fn in_frame(&self, frame: BodyFrame) -> (Quaternion, Vector3<f64>) {
        Self::shown(self.parts(), frame)
    }

    /// The attitude and rates of the report's [`parts`](Self::parts) shown in `frame`: the
    /// display offset applied in the as-logged frame only (the tailsitter frame and a stated
    /// rotation are taken from the estimate itself), then the frame's rotation.
    fn shown(
        (q, rates, offset): (Quaternion, Vector3<f64>, Option<Quaternion>),
        frame: BodyFrame,
    ) -> (Quaternion, Vector3<f64>) {
        let (q, rates) = match offset {
            Some(offset) if frame == BodyFrame::AsLogged => {
                (q.mul(&offset), offset.earth_from_body().transpose() * rates)
            }
            _ => (q, rates),
        };
        let q = frame.attitude(&q.normalized());
        let q = if frame == BodyFrame::AsLogged {
            q
        } else {
            q.normalized()
        };
        (q, frame.rates(&rates))
    }
}

/// How a log is made of the kept samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LogFill {
    /// For the analysis and a recording: times from the first kept sample, each side channel
    /// held from its first value (a channel is a column of the whole log).
    Held,
    /// For a log that grows as samples arrive (the views' replay): the stream's own times, and
    /// NaN where a channel had no value yet, so later samples append as they are.
    AsArrived,
}

/// One attitude sample in the shown frame, with what was known beside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Seconds from the followed system's first sample.
    pub t: f64,
    /// earth_from_body, unit.
    pub q: Quaternion,
    /// p q r, rad/s.
    pub rates: Vector3<f64>,
    /// The latest position, north east down, m.
    pub position: Option<Vector3<f64>>,
    /// The latest altitude, m.
    pub altitude: Option<f64>,
    /// The latest airspeed, m/s.
    pub airspeed: Option<f64>,
    /// What the vehicle sent, which `q` and `rates` were made from.
    pub reported: Reported,
}

impl Sample {
    /// What came beside the attitude, as a log's sample holds it.
    pub fn side(&self) -> crate::log::SampleSide {
        crate::log::SampleSide {
            rates: Some(self.rates),
            position: self.position,
            altitude: self.altitude,
            airspeed: self.airspeed,
        }
    }
}

/// A live vehicle's stream: bytes in, the followed vehicle's samples and chart switches out.
///
/// ```
/// use mavlink::dialects::common::{ATTITUDE_QUATERNION_DATA, HEARTBEAT_DATA, MavAutopilot, MavMessage, MavType};
/// use stereoflight::live::{LiveConfig, LiveStream};
///
/// let mut bytes = Vec::new();
/// let header = mavlink::MavHeader { system_id: 1, component_id: 1, sequence: 0 };
/// let heartbeat = MavMessage::HEARTBEAT(HEARTBEAT_DATA {
///     mavtype: MavType::MAV_TYPE_FIXED_WING,
///     autopilot: MavAutopilot::MAV_AUTOPILOT_PX4,
///     ..Default::default()
/// });
/// mavlink::write_v2_msg(&mut bytes, header, &heartbeat).unwrap();
/// // Pitching up through 80° at 100 Hz: past Θ = 60° into the zenith chart.
/// for i in 0..100u32 {
///     let half = (0.8 * i as f32).to_radians() / 2.0;
///     let q = MavMessage::ATTITUDE_QUATERNION(ATTITUDE_QUATERNION_DATA {
///         time_boot_ms: 10 * i,
///         q1: half.cos(),
///         q3: half.sin(),
///         ..Default::default()
///     });
///     mavlink::write_v2_msg(&mut bytes, header, &q).unwrap();
/// }
/// let mut stream = LiveStream::new(LiveConfig::default());
/// stream.feed(&bytes);
/// assert_eq!(stream.len(), 100);
/// let switches = stream.take_switches();
/// assert_eq!(switches.len(), 1);
/// assert_eq!(switches[0].to, stereoflight::attitude::Chart::Zenith);
/// assert_eq!(stream.followed(), Some(1));
/// ```
pub struct LiveStream {
    config: LiveConfig,
    decoder: MavlinkDecoder,
    received: Vec<Received>,
    vehicles: Vec<Vehicle>,
    followed: Option<u32>,
    frame: BodyFrame,
    samples: VecDeque<Sample>,
    clock: Option<Clock>,
    has_quaternion: bool,
    held: Chart,
    switching: ChartSwitching,
    new_switches: Vec<ChartSwitch>,
    skipped: SkipCounts,
    counts: StreamCounts,
    notes: Vec<String>,
    position: Option<Vector3<f64>>,
    altitude_gps: Option<f64>,
    altitude_hud: Option<f64>,
    airspeed: Option<f64>,
    generation: u64,
}

/// The followed sender's clock: its `time_boot_ms` at our t = `offset_s`.
#[derive(Debug, Clone, Copy)]
struct Clock {
    base_ms: u32,
    offset_s: f64,
    last_ms: u32,
    backwards_run: u32,
}

impl LiveStream {
    /// A stream that has heard nothing.
    pub fn new(config: LiveConfig) -> Self {
        Self {
            config,
            decoder: MavlinkDecoder::new(),
            received: Vec::new(),
            vehicles: Vec::new(),
            followed: config.system,
            frame: config.frame.unwrap_or(BodyFrame::AsLogged),
            samples: VecDeque::new(),
            clock: None,
            has_quaternion: false,
            held: Chart::Quaternion,
            switching: ChartSwitching::new(Scheme::ThreeRegime, config.analysis.switching),
            new_switches: Vec::new(),
            skipped: SkipCounts::default(),
            counts: StreamCounts::default(),
            notes: Vec::new(),
            position: None,
            altitude_gps: None,
            altitude_hud: None,
            airspeed: None,
            generation: 0,
        }
    }

    /// Decodes `bytes` and takes in every message.
    pub fn feed(&mut self, bytes: &[u8]) {
        let mut received = std::mem::take(&mut self.received);
        received.clear();
        self.decoder.feed(bytes, &mut received);
        for r in &received {
            self.take_in(r);
        }
        self.received = received;
        self.counts.link = self.decoder.counts();
    }

    /// Takes in one decoded message.
    pub fn take_in(&mut self, r: &Received) {
        self.hear(r);
        if self.followed.is_none() {
            let is_attitude = matches!(
                r.telemetry,
                Telemetry::AttitudeQuaternion { .. } | Telemetry::Attitude { .. }
            );
            let is_autopilot = matches!(
                r.telemetry,
                Telemetry::Heartbeat { autopilot, .. } if autopilot != AUTOPILOT_INVALID
            );
            if is_autopilot || is_attitude {
                self.followed = Some(r.system);
            }
        }
        if self.followed != Some(r.system) {
            self.counts.other_systems += 1;
            return;
        }
        match r.telemetry {
            Telemetry::Heartbeat { .. } => self.choose_frame(),
            Telemetry::AttitudeQuaternion {
                time_boot_ms,
                q,
                rates,
                repr_offset_q,
            } => {
                self.counts.attitude_quaternion += 1;
                if !self.has_quaternion {
                    self.has_quaternion = true;
                    if self.counts.attitude_euler > 0 {
                        self.note(format!(
                            "ATTITUDE_QUATERNION arrived at t = {:.3} s: the attitude comes from it from then on, not from ATTITUDE's Euler angles",
                            self.last_t().unwrap_or(0.0)
                        ));
                    }
                }
                self.sample(
                    time_boot_ms,
                    Reported::Quaternion {
                        q,
                        rates,
                        offset: repr_offset_q,
                    },
                );
            }
            Telemetry::Attitude {
                time_boot_ms,
                roll_pitch_yaw: [roll, pitch, yaw],
                rates,
            } => {
                self.counts.attitude_euler += 1;
                if self.has_quaternion {
                    return;
                }
                if self.counts.attitude_euler == 1 {
                    self.note("the attitude comes from ATTITUDE, Euler angles: singular at θ = ±90°, where its ψ and φ mean nothing; a vehicle that sends ATTITUDE_QUATERNION is followed through the vertical".to_string());
                }
                self.sample(
                    time_boot_ms,
                    Reported::Euler {
                        roll_pitch_yaw: [roll, pitch, yaw],
                        rates,
                    },
                );
            }
            Telemetry::LocalPosition { ned, .. } => {
                let v = vector_of(ned);
                self.position = v.iter().all(|c| c.is_finite()).then_some(v);
            }
            Telemetry::GlobalPosition { altitude_mm, .. } => {
                self.altitude_gps = Some(f64::from(altitude_mm) / 1000.0);
            }
            Telemetry::VfrHud { airspeed, altitude } => {
                self.airspeed = Some(f64::from(airspeed)).filter(|a| a.is_finite());
                self.altitude_hud = Some(f64::from(altitude)).filter(|a| a.is_finite());
            }
            Telemetry::Other { .. } => {}
        }
    }

    fn hear(&mut self, r: &Received) {
        let index = match self.vehicles.iter().position(|v| v.system == r.system) {
            Some(i) => i,
            None if self.vehicles.len() < MAX_SYSTEMS => {
                self.vehicles.push(Vehicle {
                    system: r.system,
                    vehicle_type: None,
                    autopilot: None,
                    messages: 0,
                });
                self.vehicles.len() - 1
            }
            None => return,
        };
        let v = &mut self.vehicles[index];
        v.messages += 1;
        if let Telemetry::Heartbeat {
            vehicle_type,
            autopilot,
        } = r.telemetry
        {
            v.vehicle_type = Some(vehicle_type);
            v.autopilot = Some(autopilot);
        }
    }

    /// The user's frame, else the one by the vehicle's type; samples already kept are turned
    /// into it and their charts followed again.
    fn choose_frame(&mut self) {
        let tailsitter = self.vehicle().is_some_and(|v| v.is_tailsitter());
        let frame = self.config.frame.unwrap_or(if tailsitter {
            BodyFrame::Tailsitter
        } else {
            BodyFrame::AsLogged
        });
        if frame == self.frame {
            return;
        }
        for s in &mut self.samples {
            (s.q, s.rates) = s.reported.in_frame(frame);
        }
        self.frame = frame;
        self.generation += 1;
        if tailsitter && self.config.frame.is_none() {
            self.note(
                "the vehicle is a tailsitter (its heartbeat's MAV_TYPE): shown in its fixed-wing frame, the reported frame turned +90° about the pitch axis".to_string(),
            );
        }
        self.follow_again();
    }

    /// Shows the stream in `frame` from now on, or (`None`) in the frame the vehicle's type
    /// chooses: every kept sample is turned into it from what the vehicle reported, and the
    /// charts and the switch log are followed again, so the stream goes on as if it had been
    /// shown in that frame from its start.
    pub fn set_frame(&mut self, frame: Option<BodyFrame>) {
        self.config.frame = frame;
        self.choose_frame();
    }

    /// The charts of every kept sample followed from the start, and the switch log made again.
    fn follow_again(&mut self) {
        self.switching = ChartSwitching::new(Scheme::ThreeRegime, self.config.analysis.switching);
        self.new_switches.clear();
        self.held = Chart::Quaternion;
        let samples: Vec<(f64, Quaternion)> = self.samples.iter().map(|s| (s.t, s.q)).collect();
        for (i, (t, q)) in samples.into_iter().enumerate() {
            self.follow(i == 0, t, &q);
        }
    }

    fn follow(&mut self, first: bool, t: f64, q: &Quaternion) {
        let theta = Attitude::Quaternion(*q).to_euler().theta;
        let before = self.switching.switch_log().total();
        self.held = if first {
            self.switching.regime_chart(theta)
        } else {
            self.switching.follow(self.held, theta, t)
        };
        if self.switching.switch_log().total() > before
            && let Some(s) = self.switching.switch_log().kept().last()
        {
            self.new_switches.push(*s);
        }
    }

    /// One attitude sample at the sender's `ms`, as reported.
    fn sample(&mut self, ms: u32, reported: Reported) {
        let at = |t: f64| format!("t = {t:.3} s");
        let Some(t) = self.time_of(ms) else {
            let t = self.last_t().unwrap_or(0.0);
            self.skip(SkipReason::TimeBackwards, at(t));
            return;
        };
        if let Some(last) = self.samples.back()
            && t == last.t
        {
            // ATTITUDE and ATTITUDE_QUATERNION of the same instant: the quaternion's replaces.
            if self.counts.attitude_quaternion == 1 && self.counts.attitude_euler > 0 {
                self.samples.pop_back();
                self.generation += 1;
            } else {
                self.skip(SkipReason::RepeatedTime, at(t));
                return;
            }
        }
        let parts = reported.parts();
        let q = parts.0;
        if ![q.w, q.x, q.y, q.z].iter().all(|c| c.is_finite()) {
            self.skip(SkipReason::NotFinite, at(t));
            return;
        }
        if q.norm() <= 1e-9 {
            self.skip(SkipReason::ZeroQuaternion, at(t));
            return;
        }
        let (q, rates) = Reported::shown(parts, self.frame);
        let sample = Sample {
            t,
            q,
            rates,
            position: self.position,
            altitude: self.altitude_gps.or(self.altitude_hud),
            airspeed: self.airspeed,
            reported,
        };
        if let Some(c) = &mut self.clock {
            c.last_ms = ms;
            c.backwards_run = 0;
        }
        let first = self.samples.is_empty() && self.counts.samples == 0;
        self.samples.push_back(sample);
        self.counts.samples += 1;
        self.follow(first, t, &q);
        self.let_go_old(t);
    }

    /// Seconds from the first sample for the sender's `ms`; `None` for a time not after the
    /// last (until the clock is taken as reset).
    fn time_of(&mut self, ms: u32) -> Option<f64> {
        let Some(c) = &mut self.clock else {
            self.clock = Some(Clock {
                base_ms: ms,
                offset_s: 0.0,
                last_ms: ms,
                backwards_run: 0,
            });
            return Some(0.0);
        };
        if ms < c.last_ms {
            c.backwards_run += 1;
            if c.backwards_run < REBOOT_SAMPLES {
                return None;
            }
            // The sender restarted: its new clock goes on from the last sample, one median
            // step later.
            let last_t = f64::from(c.last_ms - c.base_ms) / 1000.0 + c.offset_s;
            c.offset_s = last_t + 0.001;
            c.base_ms = ms;
            c.last_ms = ms;
            c.backwards_run = 0;
            let note = format!(
                "the vehicle's clock went back at t = {last_t:.3} s (a reboot?): followed on its new clock from there"
            );
            self.note(note);
            return self.clock.map(|c| c.offset_s);
        }
        // The difference in integer milliseconds, then divided: exact, as a log's times are.
        Some(f64::from(ms - c.base_ms) / 1000.0 + c.offset_s)
    }

    fn skip(&mut self, reason: SkipReason, at: String) {
        self.counts.skipped += 1;
        self.skipped.count(reason, || at);
    }

    fn let_go_old(&mut self, now: f64) {
        let too_old = |s: &Sample| now - s.t > self.config.window_s;
        let mut gone = 0;
        while self.samples.len() > MAX_LOG_SAMPLES || self.samples.front().is_some_and(too_old) {
            self.samples.pop_front();
            gone += 1;
        }
        self.counts.let_go += gone;
    }

    fn note(&mut self, note: String) {
        if self.notes.len() < MAX_NOTES && !self.notes.contains(&note) {
            self.notes.push(note);
        }
    }

    fn last_t(&self) -> Option<f64> {
        self.samples.back().map(|s| s.t)
    }

    /// Changes each time the kept samples are changed rather than added to (turned into
    /// another frame, or let go for another system): a copy of them must be made again.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The kept samples that came after the first `seen` of the stream (all of
    /// [`StreamCounts::samples`] when it is 0), oldest first.
    pub fn samples_after(&self, seen: u64) -> impl Iterator<Item = &Sample> {
        let new = (self.counts.samples.saturating_sub(seen) as usize).min(self.samples.len());
        self.samples.range(self.samples.len() - new..)
    }

    /// Chart switches since the last call, in time order.
    pub fn take_switches(&mut self) -> Vec<ChartSwitch> {
        std::mem::take(&mut self.new_switches)
    }

    /// Every switch of the stream so far (bounded as [`SwitchLog`](crate::attitude::SwitchLog) is).
    pub fn switch_log(&self) -> &crate::attitude::SwitchLog {
        self.switching.switch_log()
    }

    /// The chart the latest sample is held in.
    pub fn chart(&self) -> Option<Chart> {
        (!self.samples.is_empty()).then_some(self.held)
    }

    /// Attitude samples kept now.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether no sample is kept.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// The latest sample's time and attitude (in the shown frame).
    pub fn latest(&self) -> Option<(f64, Quaternion)> {
        self.samples.back().map(|s| (s.t, s.q))
    }

    /// The system followed.
    pub fn followed(&self) -> Option<u32> {
        self.followed
    }

    /// Follows `system` from now on: the samples of the one followed before are let go.
    pub fn follow_system(&mut self, system: u32) {
        if self.followed == Some(system) {
            return;
        }
        let config = LiveConfig {
            system: Some(system),
            ..self.config
        };
        let decoder = std::mem::take(&mut self.decoder);
        let vehicles = std::mem::take(&mut self.vehicles);
        let generation = self.generation + 1;
        *self = Self::new(config);
        self.generation = generation;
        self.counts.link = decoder.counts();
        self.decoder = decoder;
        self.vehicles = vehicles;
        self.choose_frame();
    }

    /// The followed system, as heard.
    pub fn vehicle(&self) -> Option<&Vehicle> {
        let followed = self.followed?;
        self.vehicles.iter().find(|v| v.system == followed)
    }

    /// Every system heard, in the order first heard.
    pub fn vehicles(&self) -> &[Vehicle] {
        &self.vehicles
    }

    /// The frame the attitude is shown in.
    pub fn frame(&self) -> BodyFrame {
        self.frame
    }

    /// Whether the attitude comes from `ATTITUDE_QUATERNION` (else from `ATTITUDE`'s Euler
    /// angles, or nothing yet).
    pub fn has_quaternion(&self) -> bool {
        self.has_quaternion
    }

    /// The counts.
    pub fn counts(&self) -> StreamCounts {
        self.counts
    }

    /// Things worth knowing about the stream, one sentence each.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// The window as a log named `name` (times from its first kept sample, each side channel
    /// held from its first value), for the analysis and a recording; `None` before the first
    /// sample.
    pub fn to_log(&self, name: &str) -> Option<FlightLog> {
        self.log_of(name, LogFill::Held)
    }

    /// The window as a log that later samples are appended to as they arrive (the views'
    /// replay): the stream's own times, NaN in a side channel before its first value, and a
    /// source that says only where it comes from (the vehicle, its frame and the notes are the
    /// stream's, read from it as they change); `None` before the first sample.
    pub fn growing_log(&self, name: &str) -> Option<FlightLog> {
        self.log_of(name, LogFill::AsArrived)
    }

    fn log_of(&self, name: &str, fill: LogFill) -> Option<FlightLog> {
        let first = self.samples.front()?;
        let t0 = if fill == LogFill::Held { first.t } else { 0.0 };
        let t = self.samples.iter().map(|s| s.t - t0).collect();
        let attitude = self.samples.iter().map(|s| s.q).collect();
        let nan = f64::NAN;
        let side = match fill {
            LogFill::Held => SideChannels {
                rates: Some(self.samples.iter().map(|s| s.rates).collect()),
                position: held(&self.samples, |s| s.position),
                altitude: held(&self.samples, |s| s.altitude),
                airspeed: held(&self.samples, |s| s.airspeed),
                channels: Vec::new(),
            },
            LogFill::AsArrived => SideChannels {
                rates: Some(self.samples.iter().map(|s| s.rates).collect()),
                position: Some(
                    self.samples
                        .iter()
                        .map(|s| s.position.unwrap_or(Vector3::repeat(nan)))
                        .collect(),
                ),
                altitude: Some(
                    self.samples
                        .iter()
                        .map(|s| s.altitude.unwrap_or(nan))
                        .collect(),
                ),
                airspeed: Some(
                    self.samples
                        .iter()
                        .map(|s| s.airspeed.unwrap_or(nan))
                        .collect(),
                ),
                channels: Vec::new(),
            },
        };
        let rates_from = Some("the attitude message's rollspeed, pitchspeed, yawspeed".to_string());
        let source = match fill {
            LogFill::Held => {
                let vehicle = self.vehicle().map(Vehicle::describe);
                let mut notes = self.notes.clone();
                if self.counts.let_go > 0 {
                    notes.push(format!(
                        "the window keeps the last {} s: {} earlier samples were let go",
                        crate::number_text::Shown(self.config.window_s),
                        self.counts.let_go
                    ));
                }
                LogSource {
                    name: name.to_string(),
                    format: LogFormat::Mavlink,
                    attitude_from: format!(
                        "{} from {}, {} frame",
                        if self.has_quaternion {
                            "ATTITUDE_QUATERNION"
                        } else {
                            "ATTITUDE"
                        },
                        vehicle.unwrap_or_else(|| "an unknown system".to_string()),
                        self.frame
                    ),
                    rates_from,
                    start_time_s: t0,
                    skipped: self.skipped.clone().into_vec(),
                    notes,
                }
            }
            LogFill::AsArrived => LogSource {
                name: name.to_string(),
                format: LogFormat::Mavlink,
                attitude_from: "a live MAVLink stream".to_string(),
                rates_from,
                start_time_s: 0.0,
                skipped: Vec::new(),
                notes: Vec::new(),
            },
        };
        Some(FlightLog::new(source, t, attitude, side))
    }
}

/// A channel known from some sample on, as one value a sample: each sample's own, else the last
/// one known before it (the first known one before that); `None` if no sample has it.
fn held<T: Copy>(samples: &VecDeque<Sample>, get: impl Fn(&Sample) -> Option<T>) -> Option<Vec<T>> {
    let mut last = samples.iter().find_map(&get)?;
    Some(
        samples
            .iter()
            .map(|s| {
                last = get(s).unwrap_or(last);
                last
            })
            .collect(),
    )
}

fn quaternion_of(q: [f32; 4]) -> Quaternion {
    Quaternion::new(
        f64::from(q[0]),
        f64::from(q[1]),
        f64::from(q[2]),
        f64::from(q[3]),
    )
}

fn vector_of(v: [f32; 3]) -> Vector3<f64> {
    Vector3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
}
