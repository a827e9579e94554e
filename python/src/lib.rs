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

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<attitudes::AttitudeArray>()?;
    m.add_class::<logs::Log>()?;
    m.add_class::<logs::Analysis>()?;
    m.add_function(wrap_pyfunction!(flight::integrate, m)?)?;
    m.add_function(wrap_pyfunction!(flight::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(logs::read_log, m)?)?;
    m.add_function(wrap_pyfunction!(logs::analyse, m)?)?;
    m.add_function(wrap_pyfunction!(logs::analyse_logs, m)?)?;
    Ok(())
}
