//! The paper's question asked of a real flight: integrate the logged body rates from the first
//! logged attitude with each scheme, and measure how far each drifts from the logged attitude.
//! Between samples the rate is the mean of the two logged ones, held constant, so the exact
//! integration has no drift for a constant rate; on real data the drift is the disagreement of
//! the logged rates with the logged attitude (noise, bias, the estimator's corrections) plus each
//! scheme's own error. [`DriftRun`] does it in slices, for the app's frames.

use crate::attitude::{Attitude, AttitudeIntegrator, Quaternion, Scheme, SwitchingConfig};
use crate::named_enum::named_enum;

/// How the logged rates are integrated for the drift study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DriftScheme {
    /// The exact rotation of each interval at its mean rate: zero drift for a constant rate.
    Exact,
    /// RK4 with three-regime switching.
    ThreeRegime,
    /// RK4 with two-regime switching.
    TwoRegime,
    /// RK4 in plain Euler angles.
    EulerOnly,
    /// RK4 on the renormalised quaternion.
    Quaternion,
}

named_enum!(DriftScheme, "drift scheme", {
    Exact => "exact",
    ThreeRegime => "three-regime",
    TwoRegime => "two-regime",
    EulerOnly => "euler",
    Quaternion => "quaternion",
});

impl DriftScheme {
    /// The RK4 scheme, or `None` for the exact rotation.
    pub fn scheme(self) -> Option<Scheme> {
        match self {
            DriftScheme::Exact => None,
            DriftScheme::ThreeRegime => Some(Scheme::ThreeRegime),
            DriftScheme::TwoRegime => Some(Scheme::TwoRegime),
            DriftScheme::EulerOnly => Some(Scheme::EulerOnly),
            DriftScheme::Quaternion => Some(Scheme::Quaternion),
        }
    }
}

/// One scheme's drift from the logged attitude.
#[derive(Debug, Clone, PartialEq)]
pub struct SchemeDrift {
    /// The scheme.
    pub scheme: DriftScheme,
    /// The angle between its attitude and the logged one at each sample, rad; NaN after it
    /// diverged.
    pub values: Vec<f64>,
    /// When its state stopped being finite, s.
    pub diverged_at: Option<f64>,
}

impl SchemeDrift {
    /// The largest drift before any divergence, rad.
    pub fn max(&self) -> f64 {
        largest(&self.values)
    }

    /// The drift at the last sample, rad (NaN if it diverged).
    pub fn last(&self) -> f64 {
        latest(&self.values)
    }
}

/// The largest finite drift of `values` (0 for none).
fn largest(values: &[f64]) -> f64 {
    values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

/// The last drift of `values` (0 for none).
fn latest(values: &[f64]) -> f64 {
    values.last().copied().unwrap_or(0.0)
}

/// How the schemes of a log's drift share the machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Threads {
    /// Each scheme on a thread of its own: one log as fast as the cores allow.
    PerScheme,
    /// All on the caller's thread: many logs each on a thread of its own (a fleet).
    One,
}

/// Each scheme's drift, the schemes on their own threads where there are several cores (and
/// `threads` asks for them).
pub(super) fn drift_of_every_scheme(
    t: &[f64],
    q: &[Quaternion],
    rates: &[nalgebra::Vector3<f64>],
    config: SwitchingConfig,
    threads: Threads,
) -> Vec<SchemeDrift> {
    let run = |scheme: DriftScheme| drift_of(scheme, t, q, rates, config);
    if threads == Threads::One {
        return DriftScheme::ALL.into_iter().map(run).collect();
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        std::thread::scope(|s| {
            let handles: Vec<_> = DriftScheme::ALL
                .map(|scheme| s.spawn(move || run(scheme)))
                .into_iter()
                .collect();
            handles
                .into_iter()
                .zip(DriftScheme::ALL)
                .map(|(h, scheme)| h.join().unwrap_or_else(|_| diverged(scheme, t.len())))
                .collect()
        })
    }
    #[cfg(target_arch = "wasm32")]
    {
        DriftScheme::ALL.into_iter().map(run).collect()
    }
}

/// What a scheme whose thread failed reports: diverged from the start.
#[cfg(not(target_arch = "wasm32"))]
fn diverged(scheme: DriftScheme, n: usize) -> SchemeDrift {
    SchemeDrift {
        scheme,
        values: vec![f64::NAN; n],
        diverged_at: Some(0.0),
    }
}

/// One scheme's integration of the logged rates from the first logged attitude.
pub fn drift_of(
    scheme: DriftScheme,
    t: &[f64],
    q: &[Quaternion],
    rates: &[nalgebra::Vector3<f64>],
    config: SwitchingConfig,
) -> SchemeDrift {
    let mut run = DriftRun::new(scheme, q[0], config, t.len());
    run.advance(t, q, rates, usize::MAX);
    run.finish()
}

/// One scheme's integration of a log's rates, done in slices (the app does a slice a frame, so a
/// long log shows at once and its drift follows).
#[derive(Debug, Clone)]
pub struct DriftRun {
    scheme: DriftScheme,
    values: Vec<f64>,
    diverged_at: Option<f64>,
    exact: Quaternion,
    integrator: Option<AttitudeIntegrator>,
}

impl DriftRun {
    /// At the first logged attitude `q0`, for a log of `n` samples.
    pub fn new(scheme: DriftScheme, q0: Quaternion, config: SwitchingConfig, n: usize) -> Self {
        let mut values = Vec::with_capacity(n);
        values.push(0.0);
        Self {
            scheme,
            values,
            diverged_at: None,
            exact: q0,
            integrator: scheme
                .scheme()
                .map(|s| AttitudeIntegrator::new(&Attitude::Quaternion(q0), s, config)),
        }
    }

    /// Integrates up to `steps` more intervals of the log; true once it reached the end.
    pub fn advance(
        &mut self,
        t: &[f64],
        q: &[Quaternion],
        rates: &[nalgebra::Vector3<f64>],
        steps: usize,
    ) -> bool {
        let start = self.values.len();
        let end = t.len().min(start.saturating_add(steps));
        for i in start..end {
            if self.diverged_at.is_some() {
                self.values.push(f64::NAN);
                continue;
            }
            let dt = t[i] - t[i - 1];
            let omega = (rates[i - 1] + rates[i]) * 0.5;
            let attitude = match &mut self.integrator {
                None => {
                    self.exact = self
                        .exact
                        .mul(&Quaternion::body_rotation(&omega, dt))
                        .normalized();
                    self.exact
                }
                Some(run) => {
                    run.step(&omega, dt);
                    run.attitude().to_quaternion()
                }
            };
            let d = attitude.distance(&q[i]);
            if d.is_finite() {
                self.values.push(d);
            } else {
                self.diverged_at = Some(t[i]);
                self.values.push(f64::NAN);
            }
        }
        self.values.len() >= t.len()
    }

    /// Lets the drift of the first `count` samples go (a live window lets them go from its
    /// log): the integration goes on from where it is, its values indexed as the log's again.
    pub fn drop_front(&mut self, count: usize) {
        self.values.drain(..count.min(self.values.len()));
    }

    /// Its scheme.
    pub fn scheme(&self) -> DriftScheme {
        self.scheme
    }

    /// The samples integrated so far.
    pub fn done(&self) -> usize {
        self.values.len()
    }

    /// The drift of the samples integrated so far.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The largest drift so far before any divergence, rad.
    pub fn max(&self) -> f64 {
        largest(&self.values)
    }

    /// The drift at the last sample integrated, rad (NaN if it diverged).
    pub fn last(&self) -> f64 {
        latest(&self.values)
    }

    /// The result.
    pub fn finish(self) -> SchemeDrift {
        SchemeDrift {
            scheme: self.scheme,
            values: self.values,
            diverged_at: self.diverged_at,
        }
    }
}
