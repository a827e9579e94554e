//! The flight recorder: a flight kept as the start of each of its stretches and the controls of
//! every step, from which the same build flies the same flight again, state for state, to the
//! last bit; and its file, which is the `simulate` CSV of every step with the controls beside
//! it and the starts in a comment above (docs/spec/interfaces.md, "Flight recordings"), so the
//! log reader replays it like any log.
//!
//! A figure flown by the autopilot and a flight flown by hand are recorded alike: what is kept
//! is the controls the step used (the autopilot's output, or the pilot's), and a replay flies
//! them as a manual pilot would. Whatever moves the aircraft other than a step (a reset, a
//! figure's trimmed entry, teach mode's attitude, a change of scheme, a rewind) starts a new
//! stretch, found by comparing the simulation with where the last step left it, so no command
//! has to remember to tell the recorder.

use std::io::{self, Write};

use serde::{Deserialize, Serialize};

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::attitude::{Attitude, Euler, Nadir, Quaternion, Scheme, SwitchingConfig, Zenith};
use crate::dynamics::FlightState;
use crate::scenario::TrajectoryRow;
use crate::scenario::trajectory::{CSV_HEADER, write_csv_fields};
use crate::sim::{SimConfig, Simulation};

/// The first line of a recording's file.
pub const MAGIC: &str = "# stereoflight flight recording";

/// Whether bytes starting so are a recording's file (its first line is [`MAGIC`]).
pub fn starts_as_recording(bytes: &[u8]) -> bool {
    bytes.starts_with(MAGIC.as_bytes())
}

/// Whether `path` is a regular file whose first line is [`MAGIC`]. A pipe, a FIFO or a device
/// is never one: it can be read only once, and is read as a log.
pub fn file_is_recording(path: &std::path::Path) -> bool {
    use std::io::Read;
    if !std::fs::metadata(path).is_ok_and(|m| m.is_file()) {
        return false;
    }
    let mut head = [0u8; MAGIC.len()];
    std::fs::File::open(path)
        .and_then(|mut f| f.read_exact(&mut head))
        .is_ok()
        && starts_as_recording(&head)
}
/// The file format this build writes and reads.
pub const FORMAT: u32 = 1;
/// The most steps one recording keeps: 20 minutes at the default 240 Hz (the file of that is
/// about 180 MB). A full recorder stops recording and says so; a reset starts a new one.
pub const MAX_STEPS: usize = 240 * 60 * 20;
/// The columns a recording adds after the `simulate` CSV's.
const INPUT_COLUMNS: &str = "segment,pitch_input,roll_input,yaw_input,throttle_input";

/// One stretch of a flight: where it started and the controls of each step from there.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// The aircraft's name (a built-in).
    pub aircraft: String,
    /// The step, scheme and switching.
    pub config: SimConfig,
    pub start: FlightState,
    pub start_surfaces: Surfaces,
    /// The clock at the start, s.
    pub start_t: f64,
    /// The controls of each step, in order.
    pub inputs: Vec<ControlInputs>,
    /// (first step, phase) at each change of the flight's phase ("pull", "manual"…), for the
    /// file's phase column (a replay flies as a manual pilot, so it cannot know them).
    pub phases: Vec<(usize, String)>,
}

impl Segment {
    fn starting(sim: &Simulation) -> Self {
        Self {
            aircraft: sim.aircraft().name.clone(),
            config: *sim.config(),
            start: *sim.state(),
            start_surfaces: *sim.surfaces(),
            start_t: sim.t(),
            inputs: Vec::new(),
            phases: Vec::new(),
        }
    }

    /// The phase of step `i`.
    fn phase(&self, i: usize) -> &str {
        let at = self.phases.partition_point(|(first, _)| *first <= i);
        at.checked_sub(1)
            .map_or("manual", |k| self.phases[k].1.as_str())
    }
}

/// A recorded flight.
///
/// A flight recorded step by step, written to its file, read back and flown again from its
/// controls: every state equal to the last bit.
///
/// ```
/// use stereoflight::aircraft::Aircraft;
/// use stereoflight::autopilot::Figure;
/// use stereoflight::recorder::{FlightRecording, Verdict};
/// use stereoflight::sim::{SimConfig, Simulation};
///
/// let extra = Aircraft::builtin("extra300").unwrap();
/// let speed = extra.speeds.trim;
/// let mut sim = Simulation::trimmed(extra, speed, SimConfig::default()).unwrap();
/// sim.start_figure(Figure::Loop);
/// let mut recording = FlightRecording::start(&sim);
/// for _ in 0..240 {
///     sim.step();
///     recording.record_step(&sim);
/// }
/// let mut file = Vec::new();
/// recording.write(&mut file, |_, _| {}).unwrap();
/// let (read, rows) = FlightRecording::read("loop.csv", &String::from_utf8(file).unwrap()).unwrap();
/// assert_eq!(read.verify(&rows).unwrap(), Verdict::Same { steps: 240 });
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FlightRecording {
    pub segments: Vec<Segment>,
    /// Where the last recorded step left the simulation: (t, state, surfaces), to tell a step
    /// from a jump.
    last: Option<(f64, FlightState, Surfaces)>,
    /// Stopped at [`MAX_STEPS`].
    pub full: bool,
    /// Steps in all segments.
    total: usize,
}

/// A recording's file that cannot be used, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordingError {
    #[error("{0} is not a stereoflight flight recording (its first line is not '{MAGIC}')")]
    NotARecording(String),
    #[error(
        "{name} is a flight recording of format {found}; this build reads format {FORMAT} (a newer stereoflight wrote it)"
    )]
    OtherVersion { name: String, found: u32 },
    #[error("{name}: {message}")]
    Damaged { name: String, message: String },
    #[error(
        "{name} is truncated: its segment {segment} has {found} of its {expected} steps (the file ends at line {line})"
    )]
    Truncated {
        name: String,
        segment: usize,
        found: usize,
        expected: usize,
        line: usize,
    },
    /// A segment that reads but cannot be flown (its aircraft does not trim).
    #[error("segment {segment} cannot be flown again: {reason}")]
    Unflyable { segment: usize, reason: String },
}

/// What is wrong with one segment of a recording's header.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SegmentError {
    #[error(transparent)]
    Name(#[from] crate::named_enum::UnknownName),
    #[error(transparent)]
    Switching(#[from] crate::attitude::ConfigError),
    #[error(transparent)]
    Aircraft(#[from] crate::aircraft::AircraftError),
    #[error("its step {0} s is not in (0, 0.1] s")]
    Step(f64),
    #[error("the {chart} chart has {wanted} coordinates, not {found}")]
    Coordinates {
        chart: String,
        wanted: usize,
        found: usize,
    },
    #[error("its start is not finite")]
    NotFinite,
}

/// How a recording's states compare with the same inputs flown again.
#[derive(Debug, Clone, PartialEq)]
pub enum Verdict {
    /// Every state equal to the last bit.
    Same { steps: usize },
    /// The first state that differs: its line in the file and the column.
    Differs {
        line: usize,
        column: String,
        recorded: String,
        flown: String,
    },
}

/// The header's description of one segment (every number as the flight had it, to the bit).
#[derive(Debug, Serialize, Deserialize)]
struct SegmentHeader {
    aircraft: String,
    steps: usize,
    dt: f64,
    scheme: String,
    threshold_rad: f64,
    hysteresis_rad: f64,
    ground: bool,
    t: f64,
    position_ned: [f64; 3],
    velocity_body: [f64; 3],
    omega_body: [f64; 3],
    chart: String,
    coordinates: Vec<f64>,
    /// w x y z
    shadow: [f64; 4],
    /// elevator, aileron, rudder (rad), throttle (0…1).
    surfaces: [f64; 4],
}

#[derive(Debug, Serialize, Deserialize)]
struct Header {
    format: u32,
    program: String,
    segments: Vec<SegmentHeader>,
}

impl FlightRecording {
    /// Starts recording `sim` from where it is now.
    pub fn start(sim: &Simulation) -> Self {
        let mut r = Self::default();
        r.begin(sim);
        r
    }

    fn begin(&mut self, sim: &Simulation) {
        self.segments.push(Segment::starting(sim));
        self.last = Some((sim.t(), *sim.state(), *sim.surfaces()));
    }

    /// Steps recorded, in all segments.
    pub fn steps(&self) -> usize {
        self.total
    }

    /// Records the step `sim` has just taken (call after each [`Simulation::step`]).
    pub fn record_step(&mut self, sim: &Simulation) {
        if self.segments.is_empty() {
            self.begin(sim);
        }
        self.push(*sim.inputs(), sim.phase());
        self.last = Some((sim.t(), *sim.state(), *sim.surfaces()));
    }

    /// Adds one step's controls to the last segment; false when the recorder is full.
    fn push(&mut self, inputs: ControlInputs, phase: &'static str) -> bool {
        if self.total >= MAX_STEPS {
            self.full = true;
            return false;
        }
        let Some(segment) = self.segments.last_mut() else {
            return false;
        };
        if segment.phases.last().map(|(_, p)| p.as_str()) != Some(phase) {
            segment
                .phases
                .push((segment.inputs.len(), phase.to_string()));
        }
        segment.inputs.push(inputs);
        self.total += 1;
        true
    }

    /// Before the simulation steps: if something other than a step moved it since the last
    /// recorded one (or it is another aircraft or configuration), a new segment starts here.
    pub fn before_steps(&mut self, sim: &Simulation) {
        let continues = self.last.is_some_and(|(t, state, surfaces)| {
            t == sim.t() && state == *sim.state() && surfaces == *sim.surfaces()
        }) && self
            .segments
            .last()
            .is_some_and(|s| s.aircraft == sim.aircraft().name && s.config == *sim.config());
        if !continues && !self.full {
            if self.segments.last().is_some_and(|s| s.inputs.is_empty()) {
                self.segments.pop();
            }
            self.begin(sim);
        }
    }

    /// After the simulation stepped: records the steps it took (read off its history, which
    /// keeps each step's controls and phase).
    pub fn after_steps(&mut self, sim: &Simulation) {
        let Some((t_last, ..)) = self.last else {
            return;
        };
        if self.full {
            return;
        }
        let history = sim.history();
        let new = history.iter().rev().take_while(|s| s.t > t_last).count();
        for sample in history.iter().skip(history.len() - new) {
            if !self.push(sample.inputs, sample.phase) {
                break;
            }
        }
        self.last = Some((sim.t(), *sim.state(), *sim.surfaces()));
    }

    /// Flies every segment again (each from its start, as a manual pilot flying the recorded
    /// controls), calling `each(segment, step, sim)` after every step.
    pub fn replay(
        &self,
        mut each: impl FnMut(usize, usize, &Simulation),
    ) -> Result<(), RecordingError> {
        for (k, segment) in self.segments.iter().enumerate() {
            let unflyable = |reason: String| RecordingError::Unflyable { segment: k, reason };
            let aircraft =
                Aircraft::builtin(&segment.aircraft).map_err(|e| unflyable(e.to_string()))?;
            let speed = aircraft.speeds.trim;
            let mut sim = Simulation::trimmed(aircraft, speed, segment.config)
                .map_err(|e| unflyable(e.to_string()))?;
            sim.restart_at(segment.start, segment.start_surfaces, segment.start_t);
            for (i, inputs) in segment.inputs.iter().enumerate() {
                sim.set_manual_inputs(*inputs);
                sim.step();
                each(k, i, &sim);
            }
        }
        Ok(())
    }

    /// Flies the recording again ([`Self::replay`]) and gives each step's row as `simulate`
    /// writes it, with the recording's own phase (a replay flies as a manual pilot), its
    /// segment and the controls it flew.
    fn replay_rows(
        &self,
        mut each: impl FnMut(usize, &TrajectoryRow, &ControlInputs),
    ) -> Result<(), RecordingError> {
        self.replay(|k, i, sim| {
            let segment = &self.segments[k];
            let mut row = TrajectoryRow::from_simulation(sim);
            row.phase = segment.phase(i).to_string().into();
            each(k, &row, &segment.inputs[i]);
        })
    }

    /// Writes the recording's file: the header comment, then one row per step (the flight
    /// flown again from its inputs, so the rows are the states it had); `progress(done,
    /// total)` is told every 10 000 rows.
    pub fn write(
        &self,
        out: &mut impl Write,
        mut progress: impl FnMut(usize, usize),
    ) -> io::Result<()> {
        writeln!(out, "{MAGIC}")?;
        writeln!(out, "# {}", self.header_json())?;
        writeln!(out, "{CSV_HEADER},{INPUT_COLUMNS}")?;
        let total = self.steps();
        let mut done = 0;
        let mut result = Ok(());
        self.replay_rows(|k, row, c| {
            if result.is_err() {
                return;
            }
            result = write_csv_fields(out, row).and_then(|_| {
                writeln!(
                    out,
                    ",{k},{:?},{:?},{:?},{:?}",
                    c.pitch, c.roll, c.yaw, c.throttle
                )
            });
            done += 1;
            if done % 10_000 == 0 {
                progress(done, total);
            }
        })
        .map_err(io::Error::other)?;
        result
    }

    /// The recorded flight as `stereoflight simulate` writes it: the same CSV, without the
    /// recording's header and control columns.
    pub fn write_simulate_csv(&self, out: &mut impl Write) -> io::Result<()> {
        writeln!(out, "{CSV_HEADER}")?;
        let mut result = Ok(());
        self.replay_rows(|_, row, _| {
            if result.is_ok() {
                result = write_csv_fields(out, row).and_then(|_| writeln!(out));
            }
        })
        .map_err(io::Error::other)?;
        result
    }

    fn header_json(&self) -> String {
        let header = Header {
            format: FORMAT,
            program: format!("stereoflight {}", env!("CARGO_PKG_VERSION")),
            segments: self
                .segments
                .iter()
                .map(|s| {
                    let q = s.start.shadow;
                    let f = &s.start_surfaces;
                    SegmentHeader {
                        aircraft: s.aircraft.clone(),
                        steps: s.inputs.len(),
                        dt: s.config.dt,
                        scheme: s.config.scheme.name().into(),
                        threshold_rad: s.config.switching.threshold(),
                        hysteresis_rad: s.config.switching.hysteresis(),
                        ground: s.config.ground,
                        t: s.start_t,
                        position_ned: s.start.position_ned.into(),
                        velocity_body: s.start.velocity_body.into(),
                        omega_body: s.start.omega_body.into(),
                        chart: s.start.attitude.chart().name().into(),
                        coordinates: s.start.attitude.coordinates(),
                        shadow: [q.w, q.x, q.y, q.z],
                        surfaces: [f.elevator, f.aileron, f.rudder, f.throttle],
                    }
                })
                .collect(),
        };
        serde_json::to_string(&header).expect("a header of numbers and names serialises")
    }

    /// Reads a recording's file (`name` for the messages): its segments' starts and controls.
    /// The rows' states are kept as text, for [`Self::verify`].
    pub fn read(name: &str, text: &str) -> Result<(Self, RecordedRows), RecordingError> {
        let damaged = |message: String| RecordingError::Damaged {
            name: name.to_string(),
            message,
        };
        let line_count = text.lines().count();
        let mut lines = text.lines().enumerate();
        match lines.next() {
            Some((_, first)) if first.trim_end() == MAGIC => {}
            _ => return Err(RecordingError::NotARecording(name.to_string())),
        }
        let (_, json) = lines
            .next()
            .ok_or_else(|| damaged("it ends after its first line".into()))?;
        let json = json.strip_prefix('#').unwrap_or(json).trim();
        #[derive(Deserialize)]
        struct Version {
            format: u32,
        }
        let version: Version = serde_json::from_str(json).map_err(|e| {
            damaged(format!(
                "its header is not readable ({})",
                crate::quoted::cut(&e.to_string(), 160)
            ))
        })?;
        if version.format != FORMAT {
            return Err(RecordingError::OtherVersion {
                name: name.to_string(),
                found: version.format,
            });
        }
        let header: Header = serde_json::from_str(json).map_err(|e| {
            damaged(format!(
                "its header is not readable ({})",
                crate::quoted::cut(&e.to_string(), 160)
            ))
        })?;
        let expected_columns = format!("{CSV_HEADER},{INPUT_COLUMNS}");
        match lines.next() {
            Some((_, columns)) if columns.trim_end() == expected_columns => {}
            Some((i, _)) => {
                return Err(damaged(format!(
                    "line {} is not the recording's column header",
                    i + 1
                )));
            }
            None => return Err(damaged("it has no column header".into())),
        }
        // A header may claim anything: no more steps than a recording holds, and no room kept
        // for more rows than the file has lines.
        let claimed = header
            .segments
            .iter()
            .fold(0usize, |sum, h| sum.saturating_add(h.steps));
        if claimed > MAX_STEPS {
            return Err(damaged(format!(
                "its header claims {claimed} steps; a recording holds at most {MAX_STEPS}"
            )));
        }
        let mut segments = Vec::with_capacity(header.segments.len());
        for (k, h) in header.segments.iter().enumerate() {
            segments.push(segment_of(h).map_err(|m| damaged(format!("segment {k}: {m}")))?);
        }
        let mut rows = RecordedRows::default();
        let mut last_line = 3;
        for (k, segment) in segments.iter_mut().enumerate() {
            let expected = header.segments[k].steps;
            segment.inputs.reserve(expected.min(line_count));
            for found in 0..expected {
                let truncated = |line| RecordingError::Truncated {
                    name: name.to_string(),
                    segment: k,
                    found,
                    expected,
                    line,
                };
                let Some((i, line)) = lines.next() else {
                    return Err(truncated(last_line));
                };
                last_line = i + 1;
                if i + 1 == line_count && !text.ends_with('\n') {
                    // A last line cut off part-way: the file was cut short.
                    return Err(truncated(last_line));
                }
                let fields: Vec<&str> = line.trim_end().rsplitn(6, ',').collect();
                let bad = |what: &str| damaged(format!("line {}: {what}", i + 1));
                if fields.len() != 6 {
                    return Err(bad("too few columns"));
                }
                if fields[4] != k.to_string() {
                    return Err(bad(&format!(
                        "its segment is '{}', not {k}",
                        crate::quoted::quoted(fields[4])
                    )));
                }
                let number = |s: &str| {
                    s.parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| {
                            bad(&format!(
                                "'{}' is not a control's value",
                                crate::quoted::quoted(s)
                            ))
                        })
                };
                segment.inputs.push(ControlInputs {
                    pitch: number(fields[3])?,
                    roll: number(fields[2])?,
                    yaw: number(fields[1])?,
                    throttle: number(fields[0])?,
                });
                let states = fields[5];
                let phase = states.rsplit(',').nth(1).unwrap_or("manual");
                if segment.phases.last().map(|(_, p)| p.as_str()) != Some(phase) {
                    segment.phases.push((found, phase.to_string()));
                }
                rows.lines.push((i + 1, states.to_string()));
            }
        }
        if let Some((i, _)) = lines.find(|(_, l)| !l.trim().is_empty()) {
            return Err(damaged(format!(
                "line {} is past the last segment's steps",
                i + 1
            )));
        }
        let total = segments.iter().map(|s| s.inputs.len()).sum();
        Ok((
            Self {
                segments,
                last: None,
                full: false,
                total,
            },
            rows,
        ))
    }

    /// Flies the recording again and compares every state with `rows` (its file's): the same
    /// build reproduces them to the last bit. (The phase column is the recording's own, not a
    /// state.)
    pub fn verify(&self, rows: &RecordedRows) -> Result<Verdict, RecordingError> {
        let columns: Vec<&str> = CSV_HEADER.split(',').collect();
        let mut n = 0;
        let mut verdict = None;
        let mut text = Vec::new();
        self.replay_rows(|_, row, _| {
            if verdict.is_some() {
                return;
            }
            let Some((line, recorded)) = rows.lines.get(n) else {
                return;
            };
            n += 1;
            let recorded_fields: Vec<&str> = recorded.split(',').collect();
            text.clear();
            let _ = write_csv_fields(&mut text, row);
            let flown = String::from_utf8_lossy(&text);
            for (c, (a, b)) in recorded_fields.iter().zip(flown.split(',')).enumerate() {
                if a != &b {
                    verdict = Some(Verdict::Differs {
                        line: *line,
                        column: columns.get(c).unwrap_or(&"?").to_string(),
                        recorded: a.to_string(),
                        flown: b.to_string(),
                    });
                    return;
                }
            }
        })?;
        Ok(verdict.unwrap_or(Verdict::Same { steps: n }))
    }
}

/// A recording file's rows as text (the `simulate` columns), with their line numbers.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RecordedRows {
    pub lines: Vec<(usize, String)>,
}

fn segment_of(h: &SegmentHeader) -> Result<Segment, SegmentError> {
    let scheme: Scheme = h.scheme.parse()?;
    let switching = SwitchingConfig::from_radians(h.threshold_rad, h.hysteresis_rad)?;
    if !(h.dt.is_finite() && h.dt > 0.0 && h.dt <= 0.1) {
        return Err(SegmentError::Step(h.dt));
    }
    Aircraft::builtin(&h.aircraft)?;
    let c = &h.coordinates;
    let coordinates = |wanted| SegmentError::Coordinates {
        chart: crate::quoted::quoted(&h.chart),
        wanted,
        found: c.len(),
    };
    let three = || -> Result<[f64; 3], SegmentError> {
        match c.as_slice() {
            [a, b, d] => Ok([*a, *b, *d]),
            _ => Err(coordinates(3)),
        }
    };
    let attitude = match h.chart.as_str() {
        "euler" => {
            let [psi, theta, phi] = three()?;
            Attitude::Euler(Euler { psi, theta, phi })
        }
        "nadir" => {
            let [lambda, mu, sigma] = three()?;
            Attitude::Nadir(Nadir { lambda, mu, sigma })
        }
        "zenith" => {
            let [lambda, mu, delta] = three()?;
            Attitude::Zenith(Zenith { lambda, mu, delta })
        }
        "quaternion" => match c.as_slice() {
            [w, x, y, z] => Attitude::Quaternion(Quaternion::new(*w, *x, *y, *z)),
            _ => return Err(coordinates(4)),
        },
        other => {
            return Err(crate::named_enum::UnknownName::new(
                "chart",
                other,
                crate::attitude::Chart::ALL.map(crate::attitude::Chart::name),
            )
            .into());
        }
    };
    let [w, x, y, z] = h.shadow;
    let mut start = FlightState::new(
        h.position_ned.into(),
        h.velocity_body.into(),
        h.omega_body.into(),
        attitude,
    );
    start.shadow = Quaternion::new(w, x, y, z);
    if start.first_non_finite().is_some() {
        return Err(SegmentError::NotFinite);
    }
    let [elevator, aileron, rudder, throttle] = h.surfaces;
    Ok(Segment {
        aircraft: h.aircraft.clone(),
        config: SimConfig {
            dt: h.dt,
            scheme,
            switching,
            ground: h.ground,
            ..SimConfig::default()
        },
        start,
        start_surfaces: Surfaces {
            elevator,
            aileron,
            rudder,
            throttle,
        },
        start_t: h.t,
        inputs: Vec::new(),
        phases: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::autopilot::Figure;

    /// A hammerhead flown by the autopilot, then its recording flown as a manual pilot: every
    /// state of every step is the same, to the last bit.
    #[test]
    fn a_replay_reproduces_every_state_to_the_last_bit() {
        let extra = Aircraft::builtin("extra300").unwrap();
        let speed = Figure::Hammerhead.entry_speed(&extra);
        let mut sim = Simulation::trimmed(extra.clone(), speed, SimConfig::default()).unwrap();
        sim.start_figure(Figure::Hammerhead);
        let mut recording = FlightRecording::start(&sim);
        let mut flown = Vec::new();
        for _ in 0..(20 * 240) {
            sim.step();
            recording.record_step(&sim);
            flown.push((sim.t(), *sim.state()));
        }
        assert!(
            sim.switches().len() >= 2,
            "the recording passes the vertical"
        );
        let mut replayed = Vec::new();
        let mut charts = Vec::new();
        recording
            .replay(|_, _, s| {
                replayed.push((s.t(), *s.state()));
                charts = s.switches().iter().map(|w| (w.from, w.to)).collect();
            })
            .unwrap();
        assert_eq!(replayed.len(), flown.len());
        let first_difference = flown.iter().zip(&replayed).position(|(a, b)| a != b);
        assert_eq!(first_difference, None);
        let flown_charts: Vec<_> = sim.switches().iter().map(|w| (w.from, w.to)).collect();
        assert_eq!(charts, flown_charts);
    }

    #[test]
    fn a_full_recorder_stops_and_says_so() {
        let extra = Aircraft::builtin("extra300").unwrap();
        let speed = extra.speeds.trim;
        let sim = Simulation::trimmed(extra, speed, SimConfig::default()).unwrap();
        let mut recording = FlightRecording::start(&sim);
        for _ in 0..MAX_STEPS {
            recording.record_step(&sim);
        }
        assert!(!recording.full);
        assert_eq!(recording.steps(), MAX_STEPS);
        recording.record_step(&sim);
        assert!(recording.full, "one step past 20 minutes");
        assert_eq!(recording.steps(), MAX_STEPS);
    }
}
