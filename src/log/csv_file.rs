//! CSV logs, read record by record: JSBSim's CSV output and this program's own `simulate` CSV
//! are recognised by their headers; any other CSV is read through a [`ColumnMapping`]. The
//! delimiter (comma, semicolon or tab) is the one the header line uses most.
//!
//! JSBSim (its `FGOutputTextFile`, checked against files JSBSim 1.3.3 wrote) names the columns
//! `Time`, `Q(1)_{LOCAL}`…`Q(4)_{LOCAL}` (the body-to-local-NED quaternion, scalar first: our
//! earth_from_body) and `Phi (deg)`, `Theta (deg)`, `Psi (deg)` in its `<position>` group,
//! `P (deg/s)`, `Q (deg/s)`, `R (deg/s)` in `<rates>` (body rates relative to the Earth-fixed
//! frame), `Altitude ASL (ft)` and `V_{Total} (ft/s)`; a `<property>` column is named by its
//! property path (`/fdm/jsbsim/attitude/phi-rad`). The quaternion is preferred (no rounding
//! through angles), then the Euler columns, then the attitude properties.

use std::io::{BufRead, BufReader, Read, Write};

use crate::attitude::{Euler, Quaternion};

use super::column_mapping::{AngleUnit, AttitudeColumns, ColumnMapping};
use super::series::{AttitudeSeries, SkipReason};
use super::{Channel, FlightLog, LogError, LogFormat, LogSource, SideChannels};

const FEET: f64 = 0.3048;

/// Where each quantity is, as column indices, with the factor to our units.
#[derive(Debug, Clone)]
struct Columns {
    format: LogFormat,
    time: (usize, f64),
    attitude: Attitude,
    rates: Option<([usize; 3], f64)>,
    altitude: Option<(usize, f64)>,
    airspeed: Option<(usize, f64)>,
    position: Option<[usize; 3]>,
    channels: Vec<usize>,
}

#[derive(Debug, Clone)]
enum Attitude {
    Euler([usize; 3], f64),
    Quaternion([usize; 4]),
    Matrix([usize; 9]),
}

/// The most comment lines passed over above a header.
const MAX_COMMENT_LINES: usize = 64;

/// The longest record (row) read: a log's row is a few kB even with hundreds of columns. The
/// bound keeps the memory of one record (its bytes and the index of its fields) in proportion,
/// whatever a file holds: without it, one 200 MB row of commas became 200 million fields.
pub const MAX_RECORD_BYTES: usize = 1 << 20;

/// Writes `log` as this program's own CSV (`t,qw,qx,qy,qz`, then `p,q,r`, `north_m,east_m,down_m`,
/// `altitude_m` and `airspeed` where it has them), every number in the shortest text that reads
/// back as the same f64, so that [`read`] gives the same samples to the bit. `comments` go
/// above the header as `#` lines (a recording's description).
pub fn write(log: &FlightLog, comments: &[String], out: &mut dyn Write) -> std::io::Result<()> {
    for c in comments {
        for line in c.lines() {
            writeln!(out, "# {line}")?;
        }
    }
    let mut header = vec!["t", "qw", "qx", "qy", "qz"];
    if log.rates().is_some() {
        header.extend(["p", "q", "r"]);
    }
    if log.positions().is_some() {
        header.extend(["north_m", "east_m", "down_m"]);
    }
    if log.altitudes().is_some() {
        header.push("altitude_m");
    }
    if log.airspeeds().is_some() {
        header.push("airspeed");
    }
    writeln!(out, "{}", header.join(","))?;
    let mut number = ryu::Buffer::new();
    let mut row = String::new();
    for i in 0..log.len() {
        row.clear();
        let q = log.attitudes()[i];
        let mut cells = vec![log.times()[i], q.w, q.x, q.y, q.z];
        if let Some(r) = log.rates() {
            cells.extend(r[i].iter());
        }
        if let Some(p) = log.positions() {
            cells.extend(p[i].iter());
        }
        if let Some(a) = log.altitudes() {
            cells.push(a[i]);
        }
        if let Some(a) = log.airspeeds() {
            cells.push(a[i]);
        }
        for (k, v) in cells.iter().enumerate() {
            if k > 0 {
                row.push(',');
            }
            row.push_str(number.format(*v));
        }
        writeln!(out, "{row}")?;
    }
    Ok(())
}

/// Reads a CSV log: the format from its header, unless `mapping` says where the columns are.
pub fn read(
    name: &str,
    reader: impl Read,
    mapping: Option<&ColumnMapping>,
) -> Result<FlightLog, LogError> {
    // The header line (at most 1 MiB of it) decides the delimiter, then goes back in front.
    let mut buffered = BufReader::with_capacity(1 << 16, reader);
    let mut first_line = Vec::new();
    // Comment lines above the header ('#': a flight recording's description) are passed over.
    let mut comments = Vec::new();
    loop {
        first_line.clear();
        (&mut buffered)
            .take(MAX_RECORD_BYTES as u64)
            .read_until(b'\n', &mut first_line)
            .map_err(|e| LogError::Io {
                name: name.to_string(),
                message: e.to_string(),
            })?;
        if first_line.first() != Some(&b'#') || comments.len() >= MAX_COMMENT_LINES {
            break;
        }
        if first_line.len() >= MAX_RECORD_BYTES && first_line.last() != Some(&b'\n') {
            return Err(LogError::Csv {
                name: name.to_string(),
                message: format!(
                    "comment line {} is longer than {} bytes",
                    comments.len() + 1,
                    MAX_RECORD_BYTES
                ),
            });
        }
        comments.push(String::from_utf8_lossy(&first_line).trim_end().to_string());
    }
    // Text, unless the bytes are not UTF-8; a header cut at the bound may end inside a
    // character, which is no sign of a binary file.
    if let Err(e) = std::str::from_utf8(&first_line)
        && e.error_len().is_some()
    {
        return Err(LogError::UnknownFormat(name.to_string()));
    }
    let delimiter = [b',', b';', b'\t']
        .into_iter()
        .rev()
        .max_by_key(|d| first_line.iter().filter(|b| *b == d).count())
        .unwrap_or(b',');
    let mut csv = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(RecordLimit::new(
            first_line.as_slice().chain(buffered),
            delimiter,
        ));
    let too_long = csv.get_ref().too_long();
    let csv_error = |e: csv::Error| LogError::Csv {
        name: name.to_string(),
        message: match (too_long.get(), e.position()) {
            (Some(row), _) => format!(
                "row {} is longer than {} bytes, more than any log's row",
                row + comments.len() as u64,
                MAX_RECORD_BYTES
            ),
            (None, Some(p)) => format!(
                "row {}: {}",
                p.line(),
                crate::quoted::cut(&e.to_string(), 160)
            ),
            (None, None) => crate::quoted::cut(&e.to_string(), 160),
        },
    };
    let mut record = csv::ByteRecord::new();
    if !csv.read_byte_record(&mut record).map_err(csv_error)? {
        return Err(LogError::Empty(name.to_string()));
    }
    let mut header: Vec<String> = record
        .iter()
        .map(|f| {
            String::from_utf8_lossy(f)
                .trim_start_matches('\u{feff}')
                .to_string()
        })
        .collect();
    let has_header = header.iter().any(|h| parse_number(h.as_bytes()).is_none());
    let first_data = if has_header {
        None
    } else {
        let row = record.clone();
        header = (1..=header.len()).map(|i| i.to_string()).collect();
        Some(row)
    };
    let columns = match mapping {
        Some(m) => mapped(name, &header, m)?,
        None => detect(&header).ok_or_else(|| unknown_columns(name, &header))?,
    };
    let mut series = AttitudeSeries::default();
    let mut side = Side::new(&columns);
    let mut row = comments.len() as u64 + u64::from(has_header);
    let mut take = |record: &csv::ByteRecord, row: u64| -> Result<(), LogError> {
        let values = match values_of(record, &columns) {
            Ok(v) => v,
            Err((reason, column)) => {
                let at = || {
                    format!(
                        "row {row}, column '{}'",
                        crate::quoted::quoted(&header[column])
                    )
                };
                series.skipped.count(reason, at);
                return Ok(());
            }
        };
        let t = values.time;
        let kept = match values.quaternion {
            Some(q) => series.push(name, t, q, || format!("row {row}"))?,
            None => {
                series
                    .skipped
                    .count(SkipReason::NotRotation, || format!("row {row}"));
                false
            }
        };
        if kept {
            side.push(&values);
        }
        Ok(())
    };
    if let Some(first) = first_data {
        row += 1;
        take(&first, row)?;
    }
    while csv.read_byte_record(&mut record).map_err(csv_error)? {
        row += 1;
        take(&record, row)?;
    }
    let (t, t0, attitude, skipped) = series.finish(name, columns.time.1)?;
    let source = LogSource {
        name: name.to_string(),
        format: columns.format,
        attitude_from: describe_attitude(&columns.attitude, &header),
        rates_from: columns.rates.map(|(c, _)| {
            format!(
                "columns {}",
                c.map(|i| format!("'{}'", crate::quoted::quoted(&header[i])))
                    .join(", ")
            )
        }),
        start_time_s: t0,
        skipped: skipped.into_vec(),
        notes: if comments.first().map(String::as_str) == Some(crate::recorder::MAGIC) {
            vec![
                "a stereoflight flight recording: every step of the flight, with its controls \
                 (the app flies it again from them to check its states)"
                    .to_string(),
            ]
        } else {
            Vec::new()
        },
    };
    let side = side.finish(&columns, &header);
    Ok(FlightLog::new(source, t, attitude, side))
}

/// A reader that fails a CSV record longer than [`MAX_RECORD_BYTES`]. It follows the csv
/// crate's own reading of records (a quote opens a quoted field only at a field's start, `""`
/// inside one is a quote, CR or LF outside quotes ends a record), so the bound is on records,
/// not lines: a quoted field cannot carry a record past it either.
struct RecordLimit<R> {
    inner: R,
    delimiter: u8,
    state: QuoteState,
    record_bytes: usize,
    /// Records ended so far (rows from 1: the current one is `records + 1`).
    records: u64,
    too_long: std::rc::Rc<std::cell::Cell<Option<u64>>>,
}

#[derive(Clone, Copy, PartialEq)]
enum QuoteState {
    FieldStart,
    Unquoted,
    Quoted,
    /// A quote inside a quoted field: the field's end, or the first of `""`.
    QuoteInQuoted,
}

impl<R: Read> RecordLimit<R> {
    fn new(inner: R, delimiter: u8) -> Self {
        Self {
            inner,
            delimiter,
            state: QuoteState::FieldStart,
            record_bytes: 0,
            records: 0,
            too_long: Default::default(),
        }
    }

    /// Set to the row (from 1) that went past the bound.
    fn too_long(&self) -> std::rc::Rc<std::cell::Cell<Option<u64>>> {
        std::rc::Rc::clone(&self.too_long)
    }
}

impl<R: Read> Read for RecordLimit<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        for &b in &buf[..n] {
            use QuoteState::*;
            let ends_record = (b == b'\n' || b == b'\r') && self.state != Quoted;
            if ends_record {
                if self.record_bytes > 0 {
                    self.records += 1;
                }
                self.record_bytes = 0;
                self.state = FieldStart;
                continue;
            }
            self.record_bytes += 1;
            if self.record_bytes > MAX_RECORD_BYTES {
                self.too_long.set(Some(self.records + 1));
                return Err(std::io::Error::other("a CSV record longer than the bound"));
            }
            self.state = match (self.state, b) {
                (_, d) if d == self.delimiter && self.state != Quoted => FieldStart,
                (FieldStart, b'"') => Quoted,
                (FieldStart | Unquoted, _) => Unquoted,
                (Quoted, b'"') => QuoteInQuoted,
                (Quoted, _) => Quoted,
                (QuoteInQuoted, b'"') => Quoted,
                (QuoteInQuoted, _) => Unquoted,
            };
        }
        Ok(n)
    }
}

fn describe_attitude(attitude: &Attitude, header: &[String]) -> String {
    let names = |c: &[usize]| {
        c.iter()
            .map(|&i| format!("'{}'", crate::quoted::quoted(&header[i])))
            .collect::<Vec<_>>()
            .join(", ")
    };
    match attitude {
        Attitude::Euler(c, scale) => format!(
            "Euler angles ψ θ φ in {} from columns {}",
            if *scale == 1.0 { "radians" } else { "degrees" },
            names(c)
        ),
        Attitude::Quaternion(c) => format!("quaternion w x y z from columns {}", names(c)),
        Attitude::Matrix(c) => format!("earth_from_body matrix from columns {}", names(c)),
    }
}

/// The numbers of one record.
struct Values {
    time: f64,
    /// `None` for a matrix that is not a rotation.
    quaternion: Option<[f64; 4]>,
    rates: [f64; 3],
    altitude: f64,
    airspeed: f64,
    position: [f64; 3],
    channels: Vec<f64>,
}

fn parse_number(field: &[u8]) -> Option<f64> {
    std::str::from_utf8(field).ok()?.trim().parse::<f64>().ok()
}

fn values_of(record: &csv::ByteRecord, c: &Columns) -> Result<Values, (SkipReason, usize)> {
    let get = |i: usize| -> Result<f64, (SkipReason, usize)> {
        let v = record
            .get(i)
            .and_then(parse_number)
            .ok_or((SkipReason::NotNumeric, i))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err((SkipReason::NotFinite, i))
        }
    };
    let time = get(c.time.0)?;
    let quaternion = match &c.attitude {
        Attitude::Quaternion(i) => Some([get(i[0])?, get(i[1])?, get(i[2])?, get(i[3])?]),
        Attitude::Euler(i, scale) => {
            let [psi, theta, phi] = [get(i[0])?, get(i[1])?, get(i[2])?];
            let e = if *scale == 1.0 {
                Euler::new(psi, theta, phi)
            } else {
                Euler::from_degrees(psi, theta, phi)
            };
            let q = Quaternion::from_euler(&e);
            Some([q.w, q.x, q.y, q.z])
        }
        Attitude::Matrix(i) => {
            let mut m = nalgebra::Matrix3::zeros();
            for (k, &col) in i.iter().enumerate() {
                m[(k / 3, k % 3)] = get(col)?;
            }
            let orthogonality = (m.transpose() * m - nalgebra::Matrix3::identity())
                .abs()
                .max();
            (orthogonality < 1e-3 && m.determinant() > 0.0).then(|| {
                let q = Quaternion::from_matrix(&m);
                [q.w, q.x, q.y, q.z]
            })
        }
    };
    let vector = |cols: Option<[usize; 3]>, scale: f64| -> Result<[f64; 3], (SkipReason, usize)> {
        match cols {
            Some(i) => Ok([get(i[0])? * scale, get(i[1])? * scale, get(i[2])? * scale]),
            None => Ok([0.0; 3]),
        }
    };
    let scalar = |col: Option<(usize, f64)>| match col {
        Some((i, scale)) => get(i).map(|v| v * scale),
        None => Ok(0.0),
    };
    Ok(Values {
        time,
        quaternion,
        rates: vector(c.rates.map(|r| r.0), c.rates.map_or(1.0, |r| r.1))?,
        altitude: scalar(c.altitude)?,
        airspeed: scalar(c.airspeed)?,
        position: vector(c.position, 1.0)?,
        // A channel's cell that is not a number is NaN there, not a reason to lose the row.
        channels: c
            .channels
            .iter()
            .map(|&i| record.get(i).and_then(parse_number).unwrap_or(f64::NAN))
            .collect(),
    })
}

/// The side channels of the kept rows.
struct Side {
    rates: Option<Vec<nalgebra::Vector3<f64>>>,
    altitude: Option<Vec<f64>>,
    airspeed: Option<Vec<f64>>,
    position: Option<Vec<nalgebra::Vector3<f64>>>,
    channels: Vec<Vec<f64>>,
}

impl Side {
    fn new(c: &Columns) -> Self {
        Self {
            rates: c.rates.map(|_| Vec::new()),
            altitude: c.altitude.map(|_| Vec::new()),
            airspeed: c.airspeed.map(|_| Vec::new()),
            position: c.position.map(|_| Vec::new()),
            channels: vec![Vec::new(); c.channels.len()],
        }
    }

    fn push(&mut self, v: &Values) {
        if let Some(r) = &mut self.rates {
            r.push(v.rates.into());
        }
        if let Some(a) = &mut self.altitude {
            a.push(v.altitude);
        }
        if let Some(a) = &mut self.airspeed {
            a.push(v.airspeed);
        }
        if let Some(p) = &mut self.position {
            p.push(v.position.into());
        }
        for (channel, value) in self.channels.iter_mut().zip(&v.channels) {
            channel.push(*value);
        }
    }

    fn finish(self, c: &Columns, header: &[String]) -> SideChannels {
        SideChannels {
            rates: self.rates,
            position: self.position,
            altitude: self.altitude,
            airspeed: self.airspeed,
            channels: c
                .channels
                .iter()
                .zip(self.channels)
                .map(|(&i, values)| Channel {
                    name: header[i].clone(),
                    values,
                })
                .collect(),
        }
    }
}

/// The columns of a known format, from the header.
fn detect(header: &[String]) -> Option<Columns> {
    let find = |name: &str| header.iter().position(|h| h == name);
    let all = |names: &[&str]| names.iter().map(|n| find(n)).collect::<Option<Vec<_>>>();
    let three = |names: [&str; 3]| all(&names).map(|v| [v[0], v[1], v[2]]);
    let four = |names: [&str; 4]| all(&names).map(|v| [v[0], v[1], v[2], v[3]]);
    // This program's own `simulate` CSV.
    if let (Some(t), Some(q)) = (find("t"), four(["qw", "qx", "qy", "qz"])) {
        return Some(Columns {
            format: LogFormat::StereoflightCsv,
            time: (t, 1.0),
            attitude: Attitude::Quaternion(q),
            rates: three(["p", "q", "r"]).map(|r| (r, 1.0)),
            altitude: find("altitude_m").map(|a| (a, 1.0)),
            airspeed: find("airspeed").map(|a| (a, 1.0)),
            position: three(["north_m", "east_m", "down_m"]),
            channels: [
                "alpha_deg",
                "beta_deg",
                "elevator_deg",
                "aileron_deg",
                "rudder_deg",
                "throttle",
            ]
            .into_iter()
            .filter_map(find)
            .collect(),
        });
    }
    // JSBSim.
    let time = find("Time")?;
    let property = |suffix: &str| {
        header
            .iter()
            .position(|h| h.trim_start_matches("/fdm/jsbsim/") == suffix)
    };
    let property_euler = |unit: &str, scale: f64| {
        let c = [
            property(&format!("attitude/psi-{unit}"))?,
            property(&format!("attitude/theta-{unit}"))?,
            property(&format!("attitude/phi-{unit}"))?,
        ];
        Some(Attitude::Euler(c, scale))
    };
    let attitude = four([
        "Q(1)_{LOCAL}",
        "Q(2)_{LOCAL}",
        "Q(3)_{LOCAL}",
        "Q(4)_{LOCAL}",
    ])
    .map(Attitude::Quaternion)
    .or_else(|| {
        three(["Psi (deg)", "Theta (deg)", "Phi (deg)"])
            .map(|c| Attitude::Euler(c, 1f64.to_radians()))
    })
    .or_else(|| property_euler("rad", 1.0))
    .or_else(|| property_euler("deg", 1f64.to_radians()))?;
    let rates = three(["P (deg/s)", "Q (deg/s)", "R (deg/s)"])
        .map(|c| (c, 1f64.to_radians()))
        .or_else(|| {
            let c = [
                property("velocities/p-rad_sec")?,
                property("velocities/q-rad_sec")?,
                property("velocities/r-rad_sec")?,
            ];
            Some((c, 1.0))
        });
    let altitude = find("Altitude ASL (ft)")
        .or_else(|| property("position/h-sl-ft"))
        .map(|a| (a, FEET))
        .or_else(|| property("position/h-sl-meters").map(|a| (a, 1.0)));
    let airspeed = find("V_{Total} (ft/s)")
        .or_else(|| property("velocities/vt-fps"))
        .map(|a| (a, FEET));
    Some(Columns {
        format: LogFormat::JsbsimCsv,
        time: (time, 1.0),
        attitude,
        rates,
        altitude,
        airspeed,
        position: None,
        channels: ["Alpha (deg)", "Beta (deg)"]
            .into_iter()
            .filter_map(find)
            .collect(),
    })
}

/// The columns a mapping names, or a message naming the one not found and those there are.
fn mapped(name: &str, header: &[String], m: &ColumnMapping) -> Result<Columns, LogError> {
    let resolve = |c: &super::ColumnRef, role: &str| {
        c.resolve(header).ok_or_else(|| LogError::Csv {
            name: name.to_string(),
            message: format!(
                "no column '{c}' (for {role}); the columns are {}",
                list_columns(header)
            ),
        })
    };
    let time = match &m.time {
        Some(c) => resolve(c, "the time")?,
        None => header
            .iter()
            .position(|h| is_time_name(h))
            .ok_or_else(|| LogError::Csv {
                name: name.to_string(),
                message: format!(
                    "no time column (t, time or timestamp); name it with --time COL. The columns are {}",
                    list_columns(header)
                ),
            })?,
    };
    let scale = |u: AngleUnit| match u {
        AngleUnit::Degrees => 1f64.to_radians(),
        AngleUnit::Radians => 1.0,
    };
    let attitude = match &m.attitude {
        AttitudeColumns::Euler(c, unit) => Attitude::Euler(
            [
                resolve(&c[0], "ψ")?,
                resolve(&c[1], "θ")?,
                resolve(&c[2], "φ")?,
            ],
            scale(*unit),
        ),
        AttitudeColumns::Quaternion(c) => Attitude::Quaternion([
            resolve(&c[0], "the quaternion's w")?,
            resolve(&c[1], "the quaternion's x")?,
            resolve(&c[2], "the quaternion's y")?,
            resolve(&c[3], "the quaternion's z")?,
        ]),
        AttitudeColumns::Matrix(c) => {
            let mut out = [0; 9];
            for (k, column) in c.iter().enumerate() {
                out[k] = resolve(column, &format!("matrix entry R{}{}", k / 3 + 1, k % 3 + 1))?;
            }
            Attitude::Matrix(out)
        }
    };
    let rates = match &m.rates {
        Some((c, unit)) => Some((
            [
                resolve(&c[0], "p")?,
                resolve(&c[1], "q")?,
                resolve(&c[2], "r")?,
            ],
            scale(*unit),
        )),
        None => None,
    };
    Ok(Columns {
        format: LogFormat::MappedCsv,
        time: (time, m.time_unit.per_second()),
        attitude,
        rates,
        altitude: m
            .altitude
            .as_ref()
            .map(|c| resolve(c, "the altitude"))
            .transpose()?
            .map(|a| (a, 1.0)),
        airspeed: m
            .airspeed
            .as_ref()
            .map(|c| resolve(c, "the airspeed"))
            .transpose()?
            .map(|a| (a, 1.0)),
        position: None,
        channels: Vec::new(),
    })
}

fn is_time_name(h: &str) -> bool {
    let lower = h.trim().to_ascii_lowercase();
    ["t", "time", "timestamp", "time_s", "time (s)", "t_s"].contains(&lower.as_str())
}

fn list_columns(header: &[String]) -> String {
    const SHOWN: usize = 24;
    let mut names: Vec<String> = header
        .iter()
        .take(SHOWN)
        .map(|h| format!("'{}'", crate::quoted::quoted(h)))
        .collect();
    if header.len() > SHOWN {
        names.push(format!("and {} more", header.len() - SHOWN));
    }
    names.join(", ")
}

fn unknown_columns(name: &str, header: &[String]) -> LogError {
    LogError::UnknownColumns {
        name: name.to_string(),
        columns: list_columns(header),
    }
}
