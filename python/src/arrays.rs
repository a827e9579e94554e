//! NumPy arrays out of rows of numbers, and rows out of NumPy arrays.

use numpy::ndarray::{Array1, Array2, Array3, ArrayView2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

/// An (N, K) array of the rows.
pub fn rows<'py, const K: usize>(py: Python<'py>, rows: &[[f64; K]]) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Array2::from_shape_vec((rows.len(), K), flat)
        .expect("N rows of K values make an N×K array")
        .into_pyarray(py)
}

/// An (N, 3, 3) array of the matrices.
pub fn matrices<'py>(py: Python<'py>, ms: &[[[f64; 3]; 3]]) -> Bound<'py, PyArray3<f64>> {
    let flat: Vec<f64> = ms.iter().flatten().flatten().copied().collect();
    Array3::from_shape_vec((ms.len(), 3, 3), flat)
        .expect("N matrices of 3×3 make an N×3×3 array")
        .into_pyarray(py)
}

/// A one-dimensional array.
pub fn column<'py, T: numpy::Element>(py: Python<'py>, values: Vec<T>) -> Bound<'py, PyArray1<T>> {
    Array1::from_vec(values).into_pyarray(py)
}

/// The rows of an (N, K) array, refused (naming `what`) if it has another width.
pub fn fixed_rows<const K: usize>(what: &str, a: ArrayView2<'_, f64>) -> PyResult<Vec<[f64; K]>> {
    if a.ncols() != K {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "{what} must have shape (N, {K}); got {:?}",
            a.shape()
        )));
    }
    Ok(a.rows()
        .into_iter()
        .map(|r| std::array::from_fn(|k| r[k]))
        .collect())
}

/// An optional chart's coordinates as a row, NaN where the chart is singular.
pub fn or_nan<const K: usize>(row: Option<[f64; K]>) -> [f64; K] {
    row.unwrap_or([f64::NAN; K])
}
