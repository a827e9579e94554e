//! Flight logs read, analysed and summed up: the command line's `stereoflight log` on the same
//! core code, so that every number it gives is the one the command line prints.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde::Serialize;
use stereoflight::attitude::Attitude;
use stereoflight::log::analysis::Threads;
use stereoflight::log::body_frame::BodyFrame;
use stereoflight::log::column_mapping::MappingFlags;
use stereoflight::log::export::SampleRecord;
use stereoflight::log::report::AnalysisReport;
use stereoflight::log::{AnalysisConfig, FlightLog, LogAnalysis, ReadOptions};

use crate::arrays::{column, or_nan, rows};
use crate::attitudes::{AttitudeArray, chart_code, switching_config};

/// The keys of a column mapping, the command line's flags without their dashes.
const MAPPING_KEYS: [&str; 10] = [
    "time",
    "time_unit",
    "euler_deg",
    "euler_rad",
    "quaternion",
    "matrix",
    "rates_deg",
    "rates_rad",
    "altitude",
    "airspeed",
];

fn mapping_flags(mapping: Option<Vec<(String, String)>>) -> PyResult<MappingFlags> {
    let mut flags = MappingFlags::default();
    for (key, value) in mapping.unwrap_or_default() {
        let slot = match key.as_str() {
            "time" => &mut flags.time,
            "time_unit" => &mut flags.time_unit,
            "euler_deg" => &mut flags.euler_deg,
            "euler_rad" => &mut flags.euler_rad,
            "quaternion" => &mut flags.quaternion,
            "matrix" => &mut flags.matrix,
            "rates_deg" => &mut flags.rates_deg,
            "rates_rad" => &mut flags.rates_rad,
            "altitude" => &mut flags.altitude,
            "airspeed" => &mut flags.airspeed,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown mapping key {other:?} (valid: {})",
                    MAPPING_KEYS.join(", ")
                )));
            }
        };
        *slot = Some(value);
    }
    Ok(flags)
}

/// Reads and turns one log, as `stereoflight log FILE --frame F` does.
fn read(
    path: &std::path::Path,
    frame: BodyFrame,
    flags: &MappingFlags,
) -> Result<FlightLog, String> {
    let mapping = flags.mapping().map_err(|e| format!("mapping: {e}"))?;
    let log = FlightLog::read_path(path, &ReadOptions { mapping }, &mut |_, _| {})
        .map_err(|e| e.to_string())?;
    Ok(log.in_frame(frame))
}

fn parse_frame(frame: &str) -> PyResult<BodyFrame> {
    frame
        .parse()
        .map_err(|e: stereoflight::log::body_frame::FrameError| {
            PyValueError::new_err(e.to_string())
        })
}

fn analysis_config(
    threshold_deg: f64,
    hysteresis_deg: f64,
    digits: f64,
) -> PyResult<AnalysisConfig> {
    let switching = switching_config(threshold_deg, hysteresis_deg)?;
    if !(0.0..=15.0).contains(&digits) {
        return Err(PyValueError::new_err(format!(
            "digits = {digits} is out of range (allowed 0–15: a float64 has 15.95 digits)"
        )));
    }
    Ok(AnalysisConfig {
        switching,
        lossy_digits: digits,
    })
}

/// A flight log held by the package (`stereoflight.FlightLog` wraps it).
#[pyclass(module = "stereoflight._core", frozen)]
pub struct Log {
    log: Arc<FlightLog>,
}

#[pymethods]
impl Log {
    fn __len__(&self) -> usize {
        self.log.len()
    }

    /// Seconds from the first attitude sample.
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        column(py, self.log.times().to_vec())
    }

    /// (N, 4) quaternions, earth_from_body, scalar first.
    fn quaternion<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let q: Vec<[f64; 4]> = self
            .log
            .attitudes()
            .iter()
            .map(|q| [q.w, q.x, q.y, q.z])
            .collect();
        rows(py, &q)
    }

    /// The attitudes, as an `AttitudeArray`.
    fn attitude(&self) -> AttitudeArray {
        AttitudeArray {
            items: self
                .log
                .attitudes()
                .iter()
                .map(|&q| Attitude::Quaternion(q))
                .collect(),
        }
    }

    /// (N, 3) body rates p, q, r in rad/s, if logged.
    fn rates<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.log.rates().map(|r| {
            let r: Vec<[f64; 3]> = r.iter().map(|v| [v.x, v.y, v.z]).collect();
            rows(py, &r)
        })
    }

    /// (N, 3) position north, east, down, m, if logged.
    fn position<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        self.log.positions().map(|p| {
            let p: Vec<[f64; 3]> = p.iter().map(|v| [v.x, v.y, v.z]).collect();
            rows(py, &p)
        })
    }

    /// Altitude, m, if logged.
    fn altitude<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.log.altitudes().map(|a| column(py, a.to_vec()))
    }

    /// Airspeed, m/s, if logged.
    fn airspeed<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.log.airspeeds().map(|a| column(py, a.to_vec()))
    }

    /// Where it came from, what was skipped and noted, as the command line's JSON.
    fn source_json(&self) -> String {
        serde_json::to_string(&self.log.source).expect("a log's source is plain data")
    }
}

/// Reads a flight log: a PX4 ULog, a JSBSim, stereoflight or mapped CSV, a flight recording.
#[pyfunction]
#[pyo3(signature = (path, frame, mapping=None))]
pub fn read_log(
    py: Python<'_>,
    path: PathBuf,
    frame: &str,
    mapping: Option<Vec<(String, String)>>,
) -> PyResult<Log> {
    let frame = parse_frame(frame)?;
    let flags = mapping_flags(mapping)?;
    let log = py
        .detach(|| read(&path, frame, &flags))
        .map_err(PyValueError::new_err)?;
    Ok(Log { log: Arc::new(log) })
}

/// Reads a log held in memory as the app's page reads the bytes a widget sends it (a ULog or a
/// CSV, no column mapping), so that bytes the page could not show are refused in the kernel with
/// the reader's reason.
#[pyfunction]
pub fn check_log_bytes(py: Python<'_>, name: &str, data: &[u8]) -> PyResult<()> {
    py.detach(|| FlightLog::read_bytes(name, data, &ReadOptions::default()))
        .map(|_| ())
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// A log's analysis (`stereoflight.Analysis` wraps it).
#[pyclass(module = "stereoflight._core", frozen)]
pub struct Analysis {
    log: Arc<FlightLog>,
    analysis: LogAnalysis,
}

#[pymethods]
impl Analysis {
    /// The command line's summary document (source, summary, switches, lossy intervals), as
    /// JSON with every number in its shortest round-trip form.
    fn report_json(&self) -> String {
        serde_json::to_string(&AnalysisReport::of(&self.log, &self.analysis))
            .expect("a report is plain data")
    }

    /// The per-sample records of `stereoflight log --out`, as columns: a dict of arrays (NaN
    /// where the command line writes null).
    fn samples<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let records: Vec<SampleRecord> = py.detach(|| {
            (0..self.log.len())
                .map(|i| SampleRecord::of(&self.log, &self.analysis, i))
                .collect()
        });
        let out = PyDict::new(py);
        let col = |f: &dyn Fn(&SampleRecord) -> f64| records.iter().map(f).collect::<Vec<f64>>();
        out.set_item("t", column(py, col(&|r| r.t)))?;
        let q: Vec<[f64; 4]> = records.iter().map(|r| r.quaternion).collect();
        out.set_item("quaternion", rows(py, &q))?;
        let e: Vec<[f64; 3]> = records.iter().map(|r| r.euler_deg).collect();
        out.set_item("euler_deg", rows(py, &e))?;
        let n: Vec<[f64; 3]> = records.iter().map(|r| or_nan(r.nadir)).collect();
        out.set_item("nadir", rows(py, &n))?;
        let z: Vec<[f64; 3]> = records.iter().map(|r| or_nan(r.zenith)).collect();
        out.set_item("zenith", rows(py, &z))?;
        let charts: Vec<u8> = self
            .analysis
            .charts()
            .iter()
            .map(|&c| chart_code(c))
            .collect();
        out.set_item("chart", column(py, charts))?;
        out.set_item("digits_lost", column(py, col(&|r| r.digits_lost)))?;
        out.set_item(
            "nadir_digits_lost",
            column(py, col(&|r| r.nadir_digits_lost.unwrap_or(f64::NAN))),
        )?;
        out.set_item(
            "zenith_digits_lost",
            column(py, col(&|r| r.zenith_digits_lost.unwrap_or(f64::NAN))),
        )?;
        if self.log.rates().is_some() {
            let r: Vec<[f64; 3]> = records.iter().map(|r| or_nan(r.rates)).collect();
            out.set_item("rates", rows(py, &r))?;
        }
        if self.log.altitudes().is_some() {
            out.set_item(
                "altitude_m",
                column(py, col(&|r| r.altitude_m.unwrap_or(f64::NAN))),
            )?;
        }
        if self.log.airspeeds().is_some() {
            out.set_item(
                "airspeed",
                column(py, col(&|r| r.airspeed.unwrap_or(f64::NAN))),
            )?;
        }
        if !self.analysis.drift.is_empty() {
            let drift = PyDict::new(py);
            for d in &self.analysis.drift {
                drift.set_item(d.scheme.name(), column(py, d.values.clone()))?;
            }
            out.set_item("drift", drift)?;
        }
        Ok(out)
    }
}

/// Analyses a log, as `stereoflight log` does.
#[pyfunction]
#[pyo3(signature = (log, threshold_deg, hysteresis_deg, digits))]
pub fn analyse(
    py: Python<'_>,
    log: &Log,
    threshold_deg: f64,
    hysteresis_deg: f64,
    digits: f64,
) -> PyResult<Analysis> {
    let config = analysis_config(threshold_deg, hysteresis_deg, digits)?;
    let log = Arc::clone(&log.log);
    let analysis = py.detach(|| LogAnalysis::of(&log, config));
    Ok(Analysis { log, analysis })
}

/// One log of a fleet, summed up in a row.
#[derive(Debug, Default, Serialize)]
struct FleetRow {
    path: String,
    format: Option<String>,
    samples: Option<usize>,
    duration_s: Option<f64>,
    sample_rate_hz: Option<f64>,
    time_beyond_threshold_s: Option<f64>,
    vertical_excursions: Option<usize>,
    vertical_passages: Option<usize>,
    switches: Option<u64>,
    worst_digits_lost: Option<f64>,
    worst_digits_lost_at_s: Option<f64>,
    drift_exact_final_rad: Option<f64>,
    drift_three_regime_final_rad: Option<f64>,
    drift_two_regime_final_rad: Option<f64>,
    drift_euler_final_rad: Option<f64>,
    drift_quaternion_final_rad: Option<f64>,
    drift_exact_max_rad: Option<f64>,
    drift_three_regime_max_rad: Option<f64>,
    drift_two_regime_max_rad: Option<f64>,
    drift_euler_max_rad: Option<f64>,
    drift_quaternion_max_rad: Option<f64>,
    /// What kept the log from being read (`error`), and what was skipped or noted in it.
    error: Option<String>,
    problems: Vec<String>,
}

fn fleet_row(
    path: &std::path::Path,
    frame: BodyFrame,
    flags: &MappingFlags,
    config: AnalysisConfig,
) -> FleetRow {
    let mut row = FleetRow {
        path: path.display().to_string(),
        ..FleetRow::default()
    };
    let log = match read(path, frame, flags) {
        Ok(log) => log,
        Err(e) => {
            row.problems.push(e.clone());
            row.error = Some(e);
            return row;
        }
    };
    // A core a log: the log's own schemes on this worker's thread.
    let analysis = LogAnalysis::of_on(&log, config, Threads::One);
    let s = &analysis.summary;
    row.format = Some(log.source.format.name().to_string());
    row.samples = Some(s.samples);
    row.duration_s = Some(s.duration_s);
    row.sample_rate_hz = s.sample_rate_hz;
    row.time_beyond_threshold_s = Some(s.time_beyond_threshold_s);
    row.vertical_excursions = Some(s.vertical_excursions);
    row.vertical_passages = Some(s.vertical_passages);
    row.switches = Some(s.switches);
    row.worst_digits_lost = Some(s.worst_euler.digits_lost);
    row.worst_digits_lost_at_s = Some(s.worst_euler.t);
    for d in &s.drift {
        use stereoflight::log::analysis::DriftScheme::*;
        let (last, max) = match d.scheme {
            Exact => (&mut row.drift_exact_final_rad, &mut row.drift_exact_max_rad),
            ThreeRegime => (
                &mut row.drift_three_regime_final_rad,
                &mut row.drift_three_regime_max_rad,
            ),
            TwoRegime => (
                &mut row.drift_two_regime_final_rad,
                &mut row.drift_two_regime_max_rad,
            ),
            EulerOnly => (&mut row.drift_euler_final_rad, &mut row.drift_euler_max_rad),
            Quaternion => (
                &mut row.drift_quaternion_final_rad,
                &mut row.drift_quaternion_max_rad,
            ),
        };
        *last = d.final_rad;
        *max = Some(d.max_rad);
        if let Some(at) = d.diverged_at_s {
            row.problems
                .push(format!("the {} scheme diverged at {at} s", d.scheme.name()));
        }
    }
    row.problems
        .extend(log.source.skipped.iter().map(ToString::to_string));
    row.problems.extend(log.source.notes.iter().cloned());
    row
}

/// Sums up every log of `paths` in a row each (JSON), on `workers` threads (default: every
/// core), in the order given. A log that cannot be read gives a row with its `error`, not an
/// exception: one bad file does not stop a fleet.
#[pyfunction]
#[pyo3(signature = (paths, frame, threshold_deg, hysteresis_deg, digits, workers=None, mapping=None))]
#[allow(clippy::too_many_arguments)]
pub fn analyse_logs<'py>(
    py: Python<'py>,
    paths: Vec<PathBuf>,
    frame: &str,
    threshold_deg: f64,
    hysteresis_deg: f64,
    digits: f64,
    workers: Option<usize>,
    mapping: Option<Vec<(String, String)>>,
) -> PyResult<Bound<'py, PyList>> {
    let frame = parse_frame(frame)?;
    let flags = mapping_flags(mapping)?;
    let config = analysis_config(threshold_deg, hysteresis_deg, digits)?;
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let workers = match workers {
        Some(0) => {
            return Err(PyValueError::new_err(
                "workers = 0: give at least one, or None for every core",
            ));
        }
        Some(w) => w,
        None => cores,
    }
    .min(paths.len().max(1));
    let rows: Vec<String> = py.detach(|| {
        let next = AtomicUsize::new(0);
        let mut done: Vec<Option<String>> = vec![None; paths.len()];
        let results = std::thread::scope(|s| {
            let handles: Vec<_> = (0..workers)
                .map(|_| {
                    s.spawn(|| {
                        let mut mine = Vec::new();
                        loop {
                            let i = next.fetch_add(1, Ordering::Relaxed);
                            let Some(path) = paths.get(i) else { break };
                            let row = fleet_row(path, frame, &flags, config);
                            mine.push((
                                i,
                                serde_json::to_string(&row).expect("a row is plain data"),
                            ));
                        }
                        mine
                    })
                })
                .collect();
            handles
                .into_iter()
                .flat_map(|h| h.join().expect("a fleet worker panicked"))
                .collect::<Vec<_>>()
        });
        for (i, row) in results {
            done[i] = Some(row);
        }
        done.into_iter()
            .map(|r| r.expect("every path has its row"))
            .collect()
    });
    PyList::new(py, rows)
}
