//! `AttitudeArray`: N attitudes, each held in the chart it was given in, so that every
//! conversion goes by the core's most exact path from what the user gave (a zenith attitude
//! 1e-12 rad from nose-up comes back in zenith coordinates to the last digit).

use std::f64::consts::FRAC_PI_2;

use numpy::{
    PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyReadonlyArray3,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use stereoflight::attitude::angle::wrap_pi;
use stereoflight::attitude::{
    Attitude, Chart, ChartDigitsLost, ChartSwitching, Euler, Nadir, Quaternion, Scheme,
    SwitchingConfig, Zenith,
};
use stereoflight::log::report::SwitchRecord;
use stereoflight::scenario::kinematic::check_rotation;

use crate::arrays::{column, matrices, or_nan, rows};
use crate::parallel;

/// A chart's code in the arrays the package returns (the package names them).
pub fn chart_code(chart: Chart) -> u8 {
    match chart {
        Chart::Euler => 0,
        Chart::Nadir => 1,
        Chart::Zenith => 2,
        Chart::Quaternion => 3,
    }
}

/// The switching parameters, checked, with the core's message.
pub fn switching_config(threshold_deg: f64, hysteresis_deg: f64) -> PyResult<SwitchingConfig> {
    SwitchingConfig::from_degrees(threshold_deg, hysteresis_deg)
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The switches as the JSON contract writes them.
pub fn switches_json(switches: &[stereoflight::attitude::ChartSwitch]) -> String {
    let records: Vec<SwitchRecord> = switches.iter().map(SwitchRecord::from).collect();
    serde_json::to_string(&records).expect("switch records are plain numbers and names")
}

/// Euler angles of an attitude, and whether the core had to choose how the rotation about the
/// vertical splits between ψ and φ: at an exact vertical (within 8 ulp) it reports φ = 0. Euler
/// angles given at an exact vertical keep the split they were given.
fn euler_of(a: &Attitude) -> ([f64; 3], bool) {
    if let Attitude::Euler(given) = a
        && given.theta.abs() == FRAC_PI_2
    {
        return ([wrap_pi(given.psi), given.theta, wrap_pi(given.phi)], false);
    }
    chosen(a.to_euler())
}

/// Canonical Euler angles as a row, and whether they are the core's choice at an exact vertical.
fn chosen(e: Euler) -> ([f64; 3], bool) {
    let chose = e.theta.abs() == FRAC_PI_2 && e.phi == 0.0;
    ([e.psi, e.theta, e.phi], chose)
}

fn nadir_row(n: Nadir) -> [f64; 3] {
    [n.lambda, n.mu, n.sigma]
}

fn zenith_row(z: Zenith) -> [f64; 3] {
    [z.lambda, z.mu, z.delta]
}

/// Everything one attitude is in every chart.
struct EveryChart {
    euler: [f64; 3],
    euler_chose: bool,
    nadir: Option<[f64; 3]>,
    zenith: Option<[f64; 3]>,
    digits: ChartDigitsLost,
}

fn every_chart(a: &Attitude) -> EveryChart {
    // A quaternion's three charts share one stereographic pair and its two arguments.
    let ((euler, euler_chose), nadir, zenith) = match a {
        Attitude::Quaternion(q) => {
            let (e, n, z) = q.to_every_chart();
            (chosen(e), n.ok(), z.ok())
        }
        _ => (euler_of(a), a.to_nadir().ok(), a.to_zenith().ok()),
    };
    let digits = ChartDigitsLost::of_charts(euler[1], nadir.as_ref(), zenith.as_ref());
    EveryChart {
        euler,
        euler_chose,
        nadir: nadir.map(nadir_row),
        zenith: zenith.map(zenith_row),
        digits,
    }
}

fn bad(message: String) -> PyErr {
    PyValueError::new_err(message)
}

/// N attitudes (the package's `Attitude` wraps it).
#[pyclass(module = "stereoflight._core", frozen)]
pub struct AttitudeArray {
    pub items: Vec<Attitude>,
}

impl AttitudeArray {
    /// From an (N, K) array: each row made an attitude by `make`, or refused with what is
    /// wrong with it (a NaN or an infinity before `make` sees it), on every core; the error
    /// names the first bad row.
    fn from_rows<const K: usize>(
        what: &str,
        a: PyReadonlyArray2<'_, f64>,
        make: impl Fn(&[f64; K]) -> Result<Attitude, String> + Sync,
    ) -> PyResult<Self> {
        let view = a.as_array();
        if view.ncols() != K {
            return Err(bad(format!(
                "{what} must have shape (N, {K}); got {:?}",
                view.shape()
            )));
        }
        let owned;
        let flat = match a.as_slice() {
            Ok(flat) => flat,
            Err(_) => {
                owned = view.iter().copied().collect::<Vec<f64>>();
                &owned
            }
        };
        let (rows, _) = flat.as_chunks::<K>();
        let mut items: Vec<Attitude> = Vec::with_capacity(rows.len());
        let chunk = parallel::chunk_len(rows.len());
        let slots = items.spare_capacity_mut()[..rows.len()]
            .chunks_mut(chunk)
            .collect();
        // Each chunk on its own thread, which stops at its first bad row.
        let problems = parallel::fill(rows, slots, |part, out| {
            for (k, (r, slot)) in part.iter().zip(out).enumerate() {
                let made = if r.iter().all(|v| v.is_finite()) {
                    make(r)
                } else {
                    Err("is not finite".to_string())
                };
                match made {
                    Ok(attitude) => {
                        slot.write(attitude);
                    }
                    Err(problem) => return Some((k, problem)),
                }
            }
            None
        });
        if let Some((c, (k, problem))) = problems
            .into_iter()
            .enumerate()
            .find_map(|(c, p)| p.map(|p| (c, p)))
        {
            let i = c * chunk + k;
            return Err(bad(format!("{what}[{i}] = {:?} {problem}", rows[i])));
        }
        // SAFETY: no chunk stopped, so every slot of the first `rows.len()` was written.
        unsafe { items.set_len(rows.len()) };
        Ok(Self { items })
    }
}

#[pymethods]
impl AttitudeArray {
    /// From (N, 4) quaternions; each nonzero one is normalised.
    #[staticmethod]
    #[pyo3(signature = (quat, scalar_first))]
    fn from_quat(quat: PyReadonlyArray2<'_, f64>, scalar_first: bool) -> PyResult<Self> {
        let order = |r: &[f64; 4]| {
            if scalar_first {
                Quaternion::new(r[0], r[1], r[2], r[3])
            } else {
                Quaternion::new(r[3], r[0], r[1], r[2])
            }
        };
        Self::from_rows::<4>("quat", quat, |r| {
            let q = order(r);
            let norm = q.norm();
            if norm > 0.0 && norm.is_finite() {
                Ok(Attitude::Quaternion(q.normalized()))
            } else {
                Err(format!("has norm {norm}: a zero quaternion is no rotation"))
            }
        })
    }

    /// From (N, 3, 3) rotation matrices, earth_from_body, each checked to be a rotation.
    #[staticmethod]
    fn from_matrix(matrix: PyReadonlyArray3<'_, f64>) -> PyResult<Self> {
        let a = matrix.as_array();
        if a.shape()[1..] != [3, 3] {
            return Err(bad(format!(
                "matrix must have shape (N, 3, 3); got {:?}",
                a.shape()
            )));
        }
        let items = a
            .outer_iter()
            .enumerate()
            .map(|(i, m)| {
                let m = nalgebra::Matrix3::from_fn(|r, c| m[(r, c)]);
                check_rotation(&m).map_err(|e| bad(format!("matrix[{i}]: {e}")))?;
                Ok(Attitude::Quaternion(Quaternion::from_matrix(&m)))
            })
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Self { items })
    }

    /// From (N, 3) Euler angles ψ, θ, φ in radians.
    #[staticmethod]
    fn from_euler(angles: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        Self::from_rows::<3>("angles", angles, |&[psi, theta, phi]| {
            Ok(Attitude::Euler(Euler::new(psi, theta, phi)))
        })
    }

    /// From (N, 3) nadir coordinates λ_n, μ_n, σ (σ in radians).
    #[staticmethod]
    fn from_nadir(coordinates: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        Self::from_rows::<3>("coordinates", coordinates, |&[l, m, s]| {
            Ok(Attitude::Nadir(Nadir::new(l, m, s)))
        })
    }

    /// From (N, 3) zenith coordinates λ_z, μ_z, δ (δ in radians).
    #[staticmethod]
    fn from_zenith(coordinates: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        Self::from_rows::<3>("coordinates", coordinates, |&[l, m, d]| {
            Ok(Attitude::Zenith(Zenith::new(l, m, d)))
        })
    }

    fn __len__(&self) -> usize {
        self.items.len()
    }

    /// The attitudes at `indices` (checked by the package), in that order.
    fn take(&self, indices: PyReadonlyArray1<'_, i64>) -> PyResult<Self> {
        let n = self.items.len() as i64;
        let items = indices
            .as_array()
            .iter()
            .map(|&i| {
                let at = if i < 0 { i + n } else { i };
                if (0..n).contains(&at) {
                    Ok(self.items[at as usize])
                } else {
                    Err(pyo3::exceptions::PyIndexError::new_err(format!(
                        "index {i} is out of range for {n} attitudes"
                    )))
                }
            })
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Self { items })
    }

    /// The attitudes joined, this one's first.
    fn concat(&self, other: &AttitudeArray) -> Self {
        Self {
            items: self.items.iter().chain(&other.items).copied().collect(),
        }
    }

    /// (N, 4) quaternions.
    fn as_quat<'py>(&self, py: Python<'py>, scalar_first: bool) -> Bound<'py, PyArray2<f64>> {
        let q = py.detach(|| {
            parallel::map(&self.items, |a| {
                let q = a.to_quaternion();
                if scalar_first {
                    [q.w, q.x, q.y, q.z]
                } else {
                    [q.x, q.y, q.z, q.w]
                }
            })
        });
        rows(py, &q)
    }

    /// (N, 3, 3) matrices earth_from_body.
    fn as_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        let ms = py.detach(|| {
            parallel::map(&self.items, |a| {
                let m = a.earth_from_body();
                [0, 1, 2].map(|r| [m[(r, 0)], m[(r, 1)], m[(r, 2)]])
            })
        });
        matrices(py, &ms)
    }

    /// (N,) pitch θ in radians, from each attitude's own chart.
    fn theta<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t = py.detach(|| parallel::map(&self.items, Attitude::theta));
        column(py, t)
    }

    /// (N, 3) Euler angles in radians, and where the core chose the split about an exact
    /// vertical (φ = 0).
    fn as_euler<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>) {
        let all = py.detach(|| parallel::map(&self.items, euler_of));
        let (angles, chose): (Vec<_>, Vec<_>) = all.into_iter().unzip();
        (rows(py, &angles), column(py, chose))
    }

    /// (N, 3) nadir coordinates, NaN where singular (nose-up), and that mask.
    fn as_nadir<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>) {
        let all = py.detach(|| parallel::map(&self.items, |a| a.to_nadir().ok().map(nadir_row)));
        let singular = all.iter().map(Option::is_none).collect();
        let values: Vec<_> = all.into_iter().map(or_nan).collect();
        (rows(py, &values), column(py, singular))
    }

    /// (N, 3) zenith coordinates, NaN where singular (nose-down), and that mask.
    fn as_zenith<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<bool>>) {
        let all = py.detach(|| parallel::map(&self.items, |a| a.to_zenith().ok().map(zenith_row)));
        let singular = all.iter().map(Option::is_none).collect();
        let values: Vec<_> = all.into_iter().map(or_nan).collect();
        (rows(py, &values), column(py, singular))
    }

    /// Every chart at once, in one pass over the attitudes: Euler angles and the mask of
    /// their chosen splits, nadir and zenith coordinates (NaN where singular), and the digits
    /// each chart loses (N, 3: Euler, nadir, zenith; NaN where singular). Written straight
    /// into the arrays returned, on every core.
    #[allow(clippy::type_complexity)]
    fn every_chart<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray2<f64>>,
    ) {
        let n = self.items.len();
        // SAFETY: every element of each new array is written below before it is returned.
        let (euler, chose, nadir, zenith, digits) = unsafe {
            (
                PyArray2::<f64>::new(py, [n, 3], false),
                PyArray1::<bool>::new(py, [n], false),
                PyArray2::<f64>::new(py, [n, 3], false),
                PyArray2::<f64>::new(py, [n, 3], false),
                PyArray2::<f64>::new(py, [n, 3], false),
            )
        };
        {
            // SAFETY: the arrays are new, contiguous and not yet seen by Python.
            let (e, c, na, ze, d) = unsafe {
                (
                    euler.as_slice_mut().expect("a new array is contiguous"),
                    chose.as_slice_mut().expect("a new array is contiguous"),
                    nadir.as_slice_mut().expect("a new array is contiguous"),
                    zenith.as_slice_mut().expect("a new array is contiguous"),
                    digits.as_slice_mut().expect("a new array is contiguous"),
                )
            };
            let chunk = parallel::chunk_len(n);
            let outputs: Vec<_> = e
                .chunks_mut(3 * chunk)
                .zip(c.chunks_mut(chunk))
                .zip(na.chunks_mut(3 * chunk))
                .zip(ze.chunks_mut(3 * chunk))
                .zip(d.chunks_mut(3 * chunk))
                .map(|((((e, c), n), z), d)| (e, c, n, z, d))
                .collect();
            py.detach(|| {
                parallel::fill(&self.items, outputs, |part, (e, c, n, z, d)| {
                    for (i, a) in part.iter().enumerate() {
                        let x = every_chart(a);
                        let row = 3 * i..3 * i + 3;
                        e[row.clone()].copy_from_slice(&x.euler);
                        c[i] = x.euler_chose;
                        n[row.clone()].copy_from_slice(&or_nan(x.nadir));
                        z[row.clone()].copy_from_slice(&or_nan(x.zenith));
                        d[row].copy_from_slice(&[
                            x.digits.euler,
                            x.digits.nadir.unwrap_or(f64::NAN),
                            x.digits.zenith.unwrap_or(f64::NAN),
                        ]);
                    }
                });
            });
        }
        (euler, chose, nadir, zenith, digits)
    }

    /// The chart the three-regime rule holds each attitude in, followed from the first (held
    /// in its regime's chart) to the last as a flight log's are, and the switches as JSON. `t`
    /// gives each attitude's time (default: its index).
    #[pyo3(signature = (threshold_deg, hysteresis_deg, t=None))]
    fn follow_charts<'py>(
        &self,
        py: Python<'py>,
        threshold_deg: f64,
        hysteresis_deg: f64,
        t: Option<PyReadonlyArray1<'_, f64>>,
    ) -> PyResult<(Bound<'py, PyArray1<u8>>, String)> {
        let config = switching_config(threshold_deg, hysteresis_deg)?;
        let times: Vec<f64> = match t {
            Some(t) => t.as_array().to_vec(),
            None => (0..self.items.len()).map(|i| i as f64).collect(),
        };
        if times.len() != self.items.len() {
            return Err(bad(format!(
                "t has {} values for {} attitudes",
                times.len(),
                self.items.len()
            )));
        }
        let (codes, switches) = py.detach(|| {
            let mut rule = ChartSwitching::new(Scheme::ThreeRegime, config);
            let mut held = Chart::Quaternion;
            let codes: Vec<u8> = self
                .items
                .iter()
                .zip(&times)
                .enumerate()
                .map(|(i, (a, &t))| {
                    let theta = a.theta();
                    held = if i == 0 {
                        rule.regime_chart(theta)
                    } else {
                        rule.follow(held, theta, t)
                    };
                    chart_code(held)
                })
                .collect();
            (codes, switches_json(rule.log()))
        });
        Ok((column(py, codes), switches))
    }
}
