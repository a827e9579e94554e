//! Attitudes integrated from body rates, and flight scenarios flown through the 6-DOF model.

use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use stereoflight::attitude::{AttitudeIntegrator, Scheme};
use stereoflight::scenario::{FlightEnd, FlightScenario};

use crate::arrays::{column, fixed_rows, rows};
use crate::attitudes::{AttitudeArray, chart_code, switches_json, switching_config};

/// The most steps one `integrate` call takes: ten million, 1.5 GB of attitudes in and out.
const MAX_STEPS: usize = 10_000_000;

/// Integrates `rates` (N, 3; p, q, r in rad/s, one row a step of `dt` s) from `start` (one
/// attitude) in `scheme`: the N + 1 attitudes, the chart each was held in, the switches as
/// JSON.
#[pyfunction]
#[pyo3(signature = (start, rates, dt, scheme, threshold_deg, hysteresis_deg))]
pub fn integrate<'py>(
    py: Python<'py>,
    start: &AttitudeArray,
    rates: PyReadonlyArray2<'_, f64>,
    dt: f64,
    scheme: &str,
    threshold_deg: f64,
    hysteresis_deg: f64,
) -> PyResult<(AttitudeArray, Bound<'py, PyArray1<u8>>, String)> {
    let scheme: Scheme = scheme
        .parse()
        .map_err(|e: stereoflight::named_enum::UnknownName| PyValueError::new_err(e.to_string()))?;
    let config = switching_config(threshold_deg, hysteresis_deg)?;
    let [initial] = start.items[..] else {
        return Err(PyValueError::new_err(format!(
            "the start must be one attitude; got {}",
            start.items.len()
        )));
    };
    if !(dt.is_finite() && dt > 0.0) {
        return Err(PyValueError::new_err(format!(
            "dt = {dt} must be a positive number of seconds"
        )));
    }
    let rates = fixed_rows::<3>("rates", rates.as_array())?;
    if rates.len() > MAX_STEPS {
        return Err(PyValueError::new_err(format!(
            "rates has {} rows; one call integrates at most {MAX_STEPS} steps",
            rates.len()
        )));
    }
    if let Some(i) = rates.iter().position(|r| r.iter().any(|v| !v.is_finite())) {
        return Err(PyValueError::new_err(format!(
            "body_rates[{i}] = {:?} is not finite",
            rates[i]
        )));
    }
    let (items, codes, switches) = py.detach(|| {
        let mut run = AttitudeIntegrator::new(&initial, scheme, config);
        let mut items = Vec::with_capacity(rates.len() + 1);
        let mut codes = Vec::with_capacity(rates.len() + 1);
        items.push(*run.attitude());
        codes.push(chart_code(run.attitude().chart()));
        for r in &rates {
            run.step(&nalgebra::Vector3::new(r[0], r[1], r[2]), dt);
            items.push(*run.attitude());
            codes.push(chart_code(run.attitude().chart()));
        }
        (items, codes, switches_json(run.switches()))
    });
    Ok((AttitudeArray { items }, column(py, codes), switches))
}

/// How a flight ended, in words.
fn ending(end: &FlightEnd) -> String {
    match end {
        FlightEnd::Duration => "duration".into(),
        FlightEnd::FigureDone => "figure done".into(),
        FlightEnd::Stop => "stop".into(),
        FlightEnd::Halted(halt) => halt.to_string(),
    }
}

/// Flies a flight scenario (its text, TOML or JSON): a dict of its trajectory's columns (the
/// `simulate` CSV's, as arrays; `chart_coordinates` (N, 4) with NaN after a chart's third),
/// and its switches as JSON.
#[pyfunction]
pub fn simulate<'py>(py: Python<'py>, text: &str, is_json: bool) -> PyResult<Bound<'py, PyDict>> {
    let scenario = FlightScenario::parse(text, is_json)
        .map_err(|e| PyValueError::new_err(format!("scenario: {e}")))?;
    let run = py
        .detach(|| scenario.run())
        .map_err(|e| PyValueError::new_err(format!("scenario: {e}")))?;
    let out = PyDict::new(py);
    let values: Vec<serde_json::Map<String, serde_json::Value>> = run
        .rows
        .iter()
        .map(|row| match serde_json::to_value(row) {
            Ok(serde_json::Value::Object(map)) => map,
            _ => unreachable!("a trajectory row serialises as an object"),
        })
        .collect();
    if let Some(first) = values.first() {
        for key in first.keys() {
            match &first[key] {
                serde_json::Value::Number(_) => {
                    let col: Vec<f64> = values
                        .iter()
                        .map(|v| v[key].as_f64().unwrap_or(f64::NAN))
                        .collect();
                    out.set_item(key, column(py, col))?;
                }
                serde_json::Value::String(_) => {
                    let col: Vec<&str> = values
                        .iter()
                        .map(|v| v[key].as_str().unwrap_or(""))
                        .collect();
                    out.set_item(key, PyList::new(py, col)?)?;
                }
                serde_json::Value::Array(_) => {
                    let col: Vec<[f64; 4]> = values
                        .iter()
                        .map(|v| {
                            let items = v[key].as_array().map(Vec::as_slice).unwrap_or(&[]);
                            std::array::from_fn(|k| {
                                items
                                    .get(k)
                                    .and_then(serde_json::Value::as_f64)
                                    .unwrap_or(f64::NAN)
                            })
                        })
                        .collect();
                    out.set_item(key, rows(py, &col))?;
                }
                _ => {}
            }
        }
    }
    out.set_item("switches", switches_json(&run.switches))?;
    out.set_item("ended", ending(&run.ended))?;
    out.set_item("aircraft", &scenario.aircraft.name)?;
    out.set_item("scheme", scenario.config.scheme.name())?;
    out.set_item("dt", scenario.config.dt)?;
    Ok(out)
}
