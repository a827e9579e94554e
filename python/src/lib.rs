//! `stereoflight._core`: the native half of the Python package. It holds the core's own types
//! (attitudes, flight logs, analyses) and hands NumPy arrays in and out; the package around it
//! (`python/stereoflight/`) checks the arguments, names them in its errors and gives the
//! documented API.
//!
//! Every long computation runs with the interpreter's lock released (`Python::detach`), so other
//! Python threads run meanwhile, and the large ones use every core.

mod arrays;
mod attitudes;
mod flight;
mod logs;
mod parallel;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use stereoflight::app_model::lessons::Lessons;
use stereoflight::attitude::Scheme;
use stereoflight::autopilot::Figure;
use stereoflight::options::{AppView, UiMode};

/// The names the program takes for each of its choices (the same lists as the page's options
/// and the command line), for the widget's checks and messages.
#[pyfunction]
fn names(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("maneuver", Figure::ALL.map(Figure::name).to_vec())?;
    out.set_item("view", AppView::ALL.map(AppView::name).to_vec())?;
    out.set_item("ui", UiMode::ALL.map(UiMode::name).to_vec())?;
    out.set_item("scheme", Scheme::ALL.map(Scheme::name).to_vec())?;
    Ok(out)
}

/// What is wrong with each goal of `text` (a goal list's JSON), as the app says it: empty when
/// every goal can be used.
#[pyfunction]
fn check_goals(text: &str) -> Vec<String> {
    Lessons::default()
        .set_goals(text)
        .into_iter()
        .map(|n| n.message)
        .collect()
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(names, m)?)?;
    m.add_function(wrap_pyfunction!(check_goals, m)?)?;
    m.add_class::<attitudes::AttitudeArray>()?;
    m.add_class::<logs::Log>()?;
    m.add_class::<logs::Analysis>()?;
    m.add_function(wrap_pyfunction!(flight::integrate, m)?)?;
    m.add_function(wrap_pyfunction!(flight::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_log, m)?)?;
    m.add_function(wrap_pyfunction!(logs::check_log_bytes, m)?)?;
    m.add_function(wrap_pyfunction!(logs::analyse, m)?)?;
    m.add_function(wrap_pyfunction!(logs::analyse_logs, m)?)?;
    Ok(())
}
