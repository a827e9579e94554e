//! Real flight logs: the attitude of a flight that was flown elsewhere — a PX4 ULog, a JSBSim
//! CSV, a `stereoflight simulate` CSV or any CSV with a column mapping — as one time series, so
//! that the same analysis (which chart each sample sits in, the switch log, the digits plain
//! Euler angles lose, the drift of each integration scheme on the logged body rates) runs on
//! data from the real tools.
//!
//! Conventions are ours throughout (docs/spec/formulas.md §2): the attitude is the unit
//! quaternion of `R = earth_from_body`, Earth NED, body FRD, Hamilton, scalar first. PX4's
//! `vehicle_attitude.q` is exactly that ("rotation from the FRD body frame to the NED earth
//! frame"), and so is JSBSim's `Q(1)…Q(4)_{LOCAL}` (checked against its own ψ θ φ columns in
//! the tests). Times are seconds from the first attitude sample.
//!
//! Files are read as a stream: a ULog through `px4-ulog`'s incremental parser, a CSV record by
//! record, so only the samples are held, never the file (docs/log-replay.md).

#![warn(missing_docs)]

pub mod analysis;
pub mod body_frame;
pub mod byte_limit;
pub mod column_mapping;
pub mod csv_file;
pub mod drift;
pub mod export;
pub mod report;
pub mod series;
pub mod ulog;

use std::io::Read;

use nalgebra::Vector3;

use crate::attitude::Quaternion;
use crate::named_enum::named_enum;

pub use analysis::{AnalysisConfig, LogAnalysis, LossyInterval, SchemeDrift, Summary};
pub use column_mapping::{AngleUnit, AttitudeColumns, ColumnMapping, ColumnRef, TimeUnit};
pub use series::{SkipReason, Skipped};

/// The largest log file read (a 1 GB file is refused before a byte is parsed): a one-hour PX4
/// log with its usual topics is 50–200 MB.
pub const MAX_LOG_BYTES: u64 = 768 << 20;

/// The most attitude samples a log may hold: 5.5 hours at 250 Hz, about 0.5 GB with rates and
/// position.
pub const MAX_LOG_SAMPLES: usize = 5_000_000;

/// The kind of file a log was read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LogFormat {
    /// PX4 ULog (`.ulg`).
    Ulog,
    /// JSBSim's CSV output (`<output type="CSV">`).
    JsbsimCsv,
    /// This program's own `simulate` CSV.
    StereoflightCsv,
    /// Any other CSV, through a column mapping.
    MappedCsv,
    /// A live MAVLink stream (or a recording of one).
    Mavlink,
}

named_enum!(LogFormat, "log format", {
    Ulog => "ulog",
    JsbsimCsv => "jsbsim-csv",
    StereoflightCsv => "stereoflight-csv",
    MappedCsv => "csv",
    Mavlink => "mavlink",
});

/// Where a log came from and what was made of it: which topic or columns gave each channel,
/// what was skipped and why, and anything else a user should know (dropouts, instances, a
/// truncated file).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LogSource {
    /// The file's name as the user gave it.
    pub name: String,
    /// Its format.
    pub format: LogFormat,
    /// Where the attitude came from (a topic and its fields, or columns).
    pub attitude_from: String,
    /// Where the body rates came from, if logged.
    pub rates_from: Option<String>,
    /// The first attitude sample's time on the file's own clock, seconds (a ULog's boot
    /// time; a CSV's first time value).
    pub start_time_s: f64,
    /// Samples left out, by reason.
    pub skipped: Vec<Skipped>,
    /// Things worth knowing about the file, one sentence each.
    pub notes: Vec<String>,
}

/// A named channel logged beside the attitude, resampled to the attitude's times.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Its name in the file.
    pub name: String,
    /// One value per attitude sample.
    pub values: Vec<f64>,
}

/// A flight log: attitude samples at strictly increasing times, and what was logged beside
/// them, every channel one value per attitude sample.
///
/// A JSBSim CSV (its header names the columns) pitching up to 85° and back, read from memory
/// and analysed at Θ = 60°:
///
/// ```
/// use stereoflight::log::{AnalysisConfig, FlightLog, LogAnalysis, ReadOptions};
///
/// let mut csv = String::from("Time,Phi (deg),Theta (deg),Psi (deg)\n");
/// for i in 0..=200 {
///     let t = i as f64 * 0.05;
///     let theta = 85.0 * (std::f64::consts::PI * t / 10.0).sin();
///     csv.push_str(&format!("{t},0,{theta},30\n"));
/// }
/// let log = FlightLog::read_bytes("pull-up.csv", csv.as_bytes(), &ReadOptions::default()).unwrap();
/// assert_eq!(log.len(), 201);
/// let analysis = LogAnalysis::of(&log, AnalysisConfig::default());
/// let summary = &analysis.summary;
/// assert_eq!(summary.vertical_excursions, 1);
/// assert_eq!(summary.switches, 2); // into the zenith chart and out again
/// assert!(summary.time_beyond_threshold_s > 3.0);
/// ```
#[derive(Clone, PartialEq)]
pub struct FlightLog {
    /// Where it came from.
    pub source: LogSource,
    t: Vec<f64>,
    attitude: Vec<Quaternion>,
    rates: Option<Vec<Vector3<f64>>>,
    position: Option<Vec<Vector3<f64>>>,
    altitude: Option<Vec<f64>>,
    airspeed: Option<Vec<f64>>,
    channels: Vec<Channel>,
}

/// The optional channels of a log, each one value per attitude sample.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SideChannels {
    /// Body rates p q r, rad/s.
    pub rates: Option<Vec<Vector3<f64>>>,
    /// Position north, east, down from the log's origin, m.
    pub position: Option<Vec<Vector3<f64>>>,
    /// Altitude, m.
    pub altitude: Option<Vec<f64>>,
    /// Airspeed, m/s.
    pub airspeed: Option<Vec<f64>>,
    /// Anything else.
    pub channels: Vec<Channel>,
}

/// One sample's values beside its attitude, for [`FlightLog::push`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SampleSide {
    /// p q r, rad/s.
    pub rates: Option<Vector3<f64>>,
    /// North, east, down, m.
    pub position: Option<Vector3<f64>>,
    /// Altitude, m.
    pub altitude: Option<f64>,
    /// Airspeed, m/s.
    pub airspeed: Option<f64>,
}

/// Why a log could not be read at all. Each message names the file's problem (and the row,
/// column or topic); what could be read is never silently dropped: a log with some bad samples
/// is read, and says what it skipped in [`LogSource::skipped`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LogError {
    /// The file could not be opened or read.
    #[error("cannot read '{name}': {message}")]
    Io {
        /// The file.
        name: String,
        /// What the system said.
        message: String,
    },
    /// Nothing in it.
    #[error("'{0}' is empty")]
    Empty(String),
    /// Too large to read.
    #[error("'{name}' is {size} bytes; the largest log read is {max} bytes ({max_mib} MiB)", max = MAX_LOG_BYTES, max_mib = MAX_LOG_BYTES >> 20)]
    TooLarge {
        /// The file.
        name: String,
        /// Its size.
        size: u64,
    },
    /// A stream (a pipe, a FIFO, a growing file) that went on past [`MAX_LOG_BYTES`].
    #[error("'{0}' goes on past {max} bytes; the largest log read is {max_mib} MiB", max = MAX_LOG_BYTES, max_mib = MAX_LOG_BYTES >> 20)]
    TooLong(String),
    /// More samples than [`MAX_LOG_SAMPLES`].
    #[error("'{0}' has more than {MAX_LOG_SAMPLES} attitude samples; cut it shorter")]
    TooManySamples(String),
    /// Neither a ULog nor text.
    #[error("'{0}' is neither a PX4 ULog (it does not start with \"ULog\") nor a CSV text file")]
    UnknownFormat(String),
    /// A ULog the parser refused before its data.
    #[error("'{name}' is not a readable ULog: {message}")]
    Ulog {
        /// The file.
        name: String,
        /// The parser's complaint.
        message: String,
    },
    /// A ULog without the attitude topic.
    #[error("'{name}' has no vehicle_attitude messages (topics logged: {topics}){ending}")]
    NoAttitudeTopic {
        /// The file.
        name: String,
        /// The topics it has.
        topics: String,
        /// How the data ended, if not cleanly ("; a corrupt record at byte …").
        ending: String,
    },
    /// A CSV of no format we know, read without a column mapping.
    #[error(
        "'{name}': not a JSBSim or stereoflight CSV, and no column mapping given. The columns are {columns}. Map them with --time COL and one of --euler-deg PSI,THETA,PHI, --euler-rad PSI,THETA,PHI, --quaternion W,X,Y,Z or --matrix R11,R12,…,R33 (names or numbers from 1)"
    )]
    UnknownColumns {
        /// The file.
        name: String,
        /// Its columns, quoted and listed.
        columns: String,
    },
    /// A CSV that cannot be read as its mapping says (a missing column, a broken record).
    #[error("'{name}': {message}")]
    Csv {
        /// The file.
        name: String,
        /// What is wrong, with the row or column.
        message: String,
    },
    /// A flight recording that is damaged, cut or of another format: refused as the app
    /// refuses it, not read as a plain CSV.
    #[error(transparent)]
    Recording(#[from] crate::recorder::RecordingError),
    /// Every sample was bad.
    #[error("'{name}' has no usable attitude samples ({skipped})")]
    NoSamples {
        /// The file.
        name: String,
        /// Why each was skipped.
        skipped: String,
    },
}

/// How to read a log: a column mapping for a CSV that is not of a known format (or to override
/// the detected one).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// Columns to use instead of the detected ones.
    pub mapping: Option<ColumnMapping>,
}

impl FlightLog {
    /// A log of `t` (strictly increasing seconds from 0) and unit quaternions, with optional
    /// channels of the same length.
    ///
    /// # Panics
    /// If a channel's length differs from the attitude's: a reader's bug, not bad input.
    pub fn new(
        source: LogSource,
        t: Vec<f64>,
        attitude: Vec<Quaternion>,
        side: SideChannels,
    ) -> Self {
        let n = t.len();
        assert_eq!(attitude.len(), n, "one attitude per time");
        let same = |len: Option<usize>| len.is_none_or(|l| l == n);
        assert!(same(side.rates.as_ref().map(Vec::len)));
        assert!(same(side.position.as_ref().map(Vec::len)));
        assert!(same(side.altitude.as_ref().map(Vec::len)));
        assert!(same(side.airspeed.as_ref().map(Vec::len)));
        assert!(side.channels.iter().all(|c| c.values.len() == n));
        Self {
            source,
            t,
            attitude,
            rates: side.rates,
            position: side.position,
            altitude: side.altitude,
            airspeed: side.airspeed,
            channels: side.channels,
        }
    }

    /// Reads a ULog or CSV file, telling `progress` the bytes read so far and the file's size.
    pub fn read_file(
        path: &std::path::Path,
        options: &ReadOptions,
        progress: &mut dyn FnMut(u64, u64),
    ) -> Result<Self, LogError> {
        let name = path.display().to_string();
        let io = |e: std::io::Error| LogError::Io {
            name: name.clone(),
            message: e.to_string(),
        };
        let file = std::fs::File::open(path).map_err(io)?;
        let size = file.metadata().map_err(io)?.len();
        let reader = ProgressReader {
            inner: std::io::BufReader::with_capacity(1 << 16, file),
            read: 0,
            reported: 0,
            size,
            progress,
        };
        Self::read(&name, size, reader, options)
    }

    /// Reads any file `stereoflight log` reads: a ULog, a CSV, or a flight recording, which is
    /// read whole and checked as the app checks it (so a damaged one is refused, not read as a
    /// plain CSV); `progress` as for [`Self::read_file`].
    pub fn read_path(
        path: &std::path::Path,
        options: &ReadOptions,
        progress: &mut dyn FnMut(u64, u64),
    ) -> Result<Self, LogError> {
        if !crate::recorder::file_is_recording(path) {
            return Self::read_file(path, options, progress);
        }
        let name = path.display().to_string();
        let mut text = String::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_LOG_BYTES).read_to_string(&mut text))
            .map_err(|e| LogError::Io {
                name: name.clone(),
                message: e.to_string(),
            })?;
        crate::recorder::FlightRecording::read(&name, &text)?;
        Self::read_bytes(&name, text.as_bytes(), options)
    }

    /// Reads a log held in memory (a file dropped on the page).
    pub fn read_bytes(name: &str, bytes: &[u8], options: &ReadOptions) -> Result<Self, LogError> {
        Self::read(name, bytes.len() as u64, bytes, options)
    }

    /// Reads from any byte stream of `size` bytes, choosing the reader by the first bytes: a
    /// ULog starts with "ULog", anything else must be CSV text.
    pub fn read(
        name: &str,
        size: u64,
        mut reader: impl Read,
        options: &ReadOptions,
    ) -> Result<Self, LogError> {
        // A file's name comes from outside too (a dropped file, a URL): every message and the
        // source carry it with its control characters escaped.
        let escaped_name = crate::quoted::escaped(name);
        let name = escaped_name.as_str();
        if size > MAX_LOG_BYTES {
            return Err(LogError::TooLarge {
                name: name.to_string(),
                size,
            });
        }
        let mut head = Vec::with_capacity(4);
        (&mut reader)
            .take(4)
            .read_to_end(&mut head)
            .map_err(|e| LogError::Io {
                name: name.to_string(),
                message: e.to_string(),
            })?;
        let head = head.as_slice();
        if head.is_empty() {
            return Err(LogError::Empty(name.to_string()));
        }
        let whole = byte_limit::ByteLimit::new(head.chain(reader), MAX_LOG_BYTES);
        let exceeded = whole.exceeded();
        let too_long = |result: Result<Self, LogError>| {
            if exceeded.get() {
                Err(LogError::TooLong(name.to_string()))
            } else {
                result
            }
        };
        if head == b"ULog" {
            too_long(ulog::read(name, whole))
        } else if head.starts_with(&[0xff, 0xfe]) || head.starts_with(&[0xfe, 0xff]) {
            Err(LogError::Csv {
                name: name.to_string(),
                message: "is UTF-16 text (as some spreadsheets save it); save it as a UTF-8 CSV"
                    .to_string(),
            })
        } else if head.contains(&0) {
            Err(LogError::UnknownFormat(name.to_string()))
        } else {
            too_long(csv_file::read(name, whole, options.mapping.as_ref()))
        }
    }

    /// The same log in another body frame: every attitude `q ⊗ Q` and rate `Qᵀ ω` (module
    /// [`body_frame`]), said in its source's notes.
    pub fn in_frame(mut self, frame: body_frame::BodyFrame) -> Self {
        if frame == body_frame::BodyFrame::AsLogged {
            return self;
        }
        for q in &mut self.attitude {
            *q = frame.attitude(q).normalized();
        }
        if let Some(rates) = &mut self.rates {
            for w in rates.iter_mut() {
                *w = frame.rates(w);
            }
        }
        let what = match frame {
            body_frame::BodyFrame::Tailsitter => {
                "shown in a tailsitter's fixed-wing frame: the logged frame turned +90° about its pitch axis".to_string()
            }
            other => format!("shown in the frame {other}: the logged frame turned by ψ, θ, φ"),
        };
        self.source.notes.push(what);
        self
    }

    /// One more sample at the end, as a live stream's log grows: `t` after the last, a unit
    /// quaternion, and a value for each channel the log has (NaN where not known yet; a value
    /// for a channel it lacks is ignored).
    pub fn push(&mut self, t: f64, q: Quaternion, side: SampleSide) {
        self.t.push(t);
        self.attitude.push(q);
        let nan3 = Vector3::repeat(f64::NAN);
        if let Some(r) = &mut self.rates {
            r.push(side.rates.unwrap_or(nan3));
        }
        if let Some(p) = &mut self.position {
            p.push(side.position.unwrap_or(nan3));
        }
        if let Some(a) = &mut self.altitude {
            a.push(side.altitude.unwrap_or(f64::NAN));
        }
        if let Some(a) = &mut self.airspeed {
            a.push(side.airspeed.unwrap_or(f64::NAN));
        }
        for c in &mut self.channels {
            c.values.push(f64::NAN);
        }
    }

    /// Lets the first `count` samples go (a live window), keeping at least one; times stay as
    /// they were.
    pub fn drop_front(&mut self, count: usize) {
        let count = count.min(self.t.len().saturating_sub(1));
        self.t.drain(..count);
        self.attitude.drain(..count);
        if let Some(r) = &mut self.rates {
            r.drain(..count);
        }
        if let Some(p) = &mut self.position {
            p.drain(..count);
        }
        if let Some(a) = &mut self.altitude {
            a.drain(..count);
        }
        if let Some(a) = &mut self.airspeed {
            a.drain(..count);
        }
        for c in &mut self.channels {
            c.values.drain(..count);
        }
    }

    /// The number of attitude samples (at least one).
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Always false: a log has at least one sample.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Seconds from the first sample, strictly increasing.
    pub fn times(&self) -> &[f64] {
        &self.t
    }

    /// The attitudes, unit quaternions of earth_from_body.
    pub fn attitudes(&self) -> &[Quaternion] {
        &self.attitude
    }

    /// Body rates p q r in rad/s at each sample, if logged.
    pub fn rates(&self) -> Option<&[Vector3<f64>]> {
        self.rates.as_deref()
    }

    /// Position north, east, down in m, if logged.
    pub fn positions(&self) -> Option<&[Vector3<f64>]> {
        self.position.as_deref()
    }

    /// Altitude in m, if logged.
    pub fn altitudes(&self) -> Option<&[f64]> {
        self.altitude.as_deref()
    }

    /// Airspeed in m/s, if logged.
    pub fn airspeeds(&self) -> Option<&[f64]> {
        self.airspeed.as_deref()
    }

    /// The extra named channels.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// The duration from the first to the last sample, s.
    pub fn duration(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }

    /// The index of the last sample at or before `t` (the first for `t` before the start).
    pub fn index_at(&self, t: f64) -> usize {
        self.t.partition_point(|&s| s <= t).saturating_sub(1)
    }

    /// The attitude at time `t`, interpolated along the great circle between the samples
    /// around it (held at the ends).
    pub fn attitude_at(&self, t: f64) -> Quaternion {
        let i = self.index_at(t);
        let a = self.attitude[i];
        let Some(&b) = self.attitude.get(i + 1) else {
            return a;
        };
        let span = self.t[i + 1] - self.t[i];
        let u = ((t - self.t[i]) / span).clamp(0.0, 1.0);
        a.slerp(&b, u)
    }
}

/// The source and the sizes: a log's samples would fill a screen.
impl std::fmt::Debug for FlightLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlightLog")
            .field("source", &self.source)
            .field("samples", &self.len())
            .field("duration", &self.duration())
            .field("rates", &self.rates.is_some())
            .field("position", &self.position.is_some())
            .field("altitude", &self.altitude.is_some())
            .field("airspeed", &self.airspeed.is_some())
            .field(
                "channels",
                &self.channels.iter().map(|c| &c.name).collect::<Vec<_>>(),
            )
            .finish()
    }
}

/// A reader that reports how far it got, at most every 1 MiB.
struct ProgressReader<'p, R> {
    inner: R,
    read: u64,
    reported: u64,
    size: u64,
    progress: &'p mut dyn FnMut(u64, u64),
}

impl<R: Read> Read for ProgressReader<'_, R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read += n as u64;
        if self.read - self.reported >= 1 << 20 || (n == 0 && self.read != self.reported) {
            self.reported = self.read;
            (self.progress)(self.read, self.size);
        }
        Ok(n)
    }
}
