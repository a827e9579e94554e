//! Switching among the charts so that no singularity is ever met (the paper's last section,
//! docs/spec/formulas.md §5).
//!
//! Three regimes (the paper's preferred form): Euler angles for −Θ ≤ θ ≤ Θ, zenith coordinates
//! above Θ, nadir coordinates below −Θ. Each step is one whole RK4 step in the current chart; after
//! it, one comparison decides whether the regime changed, and only then is the state converted
//! exactly (chart → R → new chart) and the switch logged. The two-regime variant keeps the state
//! in zenith or nadir coordinates only, switching at ±Θ.

use std::f64::consts::FRAC_PI_4;

use nalgebra::Vector3;

use crate::named_enum::named_enum;

use super::chart::{Attitude, Chart, ChartCoordinates};
use super::euler::Euler;
use super::nadir::Nadir;

use super::switch_log::SwitchLog;
use super::zenith::Zenith;

/// How the attitude is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scheme {
    /// Euler / zenith / nadir with switching at ±Θ (the paper's preferred scheme).
    ThreeRegime,
    /// Zenith / nadir only, switching at ±Θ (the paper's alternative).
    TwoRegime,
    /// Plain Euler angles throughout: fails near the vertical, kept to show why.
    EulerOnly,
    /// Renormalised quaternion: the reference.
    Quaternion,
}

named_enum!(Scheme, "scheme", {
    ThreeRegime => "three-regime",
    TwoRegime => "two-regime",
    EulerOnly => "euler",
    Quaternion => "quaternion",
});

/// Θ and the hysteresis, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SwitchingConfig {
    threshold: f64,
    hysteresis: f64,
}

/// A switching parameter outside its allowed range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    #[error(
        "threshold Θ = {}° is out of range (allowed {min}°–{max}°; above ~80° the Euler chart's errors grow 10×–10⁵×)",
        crate::number_text::Shown(*.0),
        min = SwitchingConfig::THRESHOLD_MIN_DEG,
        max = SwitchingConfig::THRESHOLD_MAX_DEG
    )]
    /// Θ outside 30°–75°.
    Threshold(f64),
    #[error(
        "hysteresis {}° is out of range (allowed 0°–{max}°; 0.5° already removes chattering)",
        crate::number_text::Shown(*.0),
        max = SwitchingConfig::HYSTERESIS_MAX_DEG
    )]
    /// The hysteresis outside 0°–10°.
    Hysteresis(f64),
}

impl SwitchingConfig {
    /// Θ unless set, degrees.
    pub const THRESHOLD_DEFAULT_DEG: f64 = 60.0;
    /// The smallest Θ allowed, degrees.
    pub const THRESHOLD_MIN_DEG: f64 = 30.0;
    /// The largest Θ allowed, degrees.
    pub const THRESHOLD_MAX_DEG: f64 = 75.0;
    /// The largest hysteresis allowed, degrees.
    pub const HYSTERESIS_MAX_DEG: f64 = 10.0;

    /// Θ and h in degrees (the units users give them in).
    pub fn from_degrees(threshold_deg: f64, hysteresis_deg: f64) -> Result<Self, ConfigError> {
        if !(Self::THRESHOLD_MIN_DEG..=Self::THRESHOLD_MAX_DEG).contains(&threshold_deg) {
            return Err(ConfigError::Threshold(threshold_deg));
        }
        if !(0.0..=Self::HYSTERESIS_MAX_DEG).contains(&hysteresis_deg) {
            return Err(ConfigError::Hysteresis(hysteresis_deg));
        }
        Ok(Self {
            threshold: threshold_deg.to_radians(),
            hysteresis: hysteresis_deg.to_radians(),
        })
    }

    /// Θ and h in radians, as [`Self::threshold`] and [`Self::hysteresis`] give them (a saved
    /// configuration read back to the bit), within the ranges of [`Self::from_degrees`].
    pub fn from_radians(threshold: f64, hysteresis: f64) -> Result<Self, ConfigError> {
        let thresholds =
            Self::THRESHOLD_MIN_DEG.to_radians()..=Self::THRESHOLD_MAX_DEG.to_radians();
        if !thresholds.contains(&threshold) {
            return Err(ConfigError::Threshold(threshold.to_degrees()));
        }
        if !(0.0..=Self::HYSTERESIS_MAX_DEG.to_radians()).contains(&hysteresis) {
            return Err(ConfigError::Hysteresis(hysteresis.to_degrees()));
        }
        Ok(Self {
            threshold,
            hysteresis,
        })
    }

    /// Θ in radians.
    pub fn threshold(&self) -> f64 {
        self.threshold
    }

    /// h in radians.
    pub fn hysteresis(&self) -> f64 {
        self.hysteresis
    }
}

impl Default for SwitchingConfig {
    fn default() -> Self {
        Self {
            threshold: Self::THRESHOLD_DEFAULT_DEG.to_radians(),
            hysteresis: 0.0,
        }
    }
}

/// One entry of the switch log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartSwitch {
    /// Simulation time of the switch, s.
    pub t: f64,
    /// The chart left.
    pub from: Chart,
    /// The chart entered.
    pub to: Chart,
    /// θ at the switch, radians.
    pub theta: f64,
}

/// The regime rule of a scheme, reduced to one precomputed comparison per chart, and the log of
/// every switch it made.
///
/// The three-regime rule at Θ = 60°: Euler angles until |θ| passes Θ, then the zenith chart
/// nose-up (or the nadir chart nose-down), back to Euler angles below Θ:
///
/// ```
/// use stereoflight::attitude::{Chart, ChartSwitching, Scheme, SwitchingConfig};
///
/// let mut rule = ChartSwitching::new(Scheme::ThreeRegime, SwitchingConfig::default());
/// let deg = f64::to_radians;
/// assert_eq!(rule.follow(Chart::Euler, deg(59.0), 0.0), Chart::Euler);
/// assert_eq!(rule.follow(Chart::Euler, deg(61.0), 1.0), Chart::Zenith);
/// assert_eq!(rule.follow(Chart::Zenith, deg(59.0), 2.0), Chart::Euler);
/// assert_eq!(rule.follow(Chart::Euler, deg(-61.0), 3.0), Chart::Nadir);
/// ```
#[derive(Debug, Clone)]
pub struct ChartSwitching {
    scheme: Scheme,
    config: SwitchingConfig,
    /// An Euler state leaves its regime when |θ| exceeds this.
    euler_leave_theta: f64,
    /// A zenith or nadir state leaves its regime when f² = λ² + μ² exceeds this.
    vertical_leave_f_squared: f64,
    log: SwitchLog,
}

impl ChartSwitching {
    /// The rule of `scheme` with threshold and hysteresis `config`, with an empty log.
    pub fn new(scheme: Scheme, config: SwitchingConfig) -> Self {
        let threshold = config.threshold();
        // θ falls below Θ − h in zenith coordinates exactly when f_z > tan(π/4 − (Θ − h)/2), and
        // rises above −(Θ − h) in nadir coordinates when f_n exceeds the same value.
        let three_regime_exit = (FRAC_PI_4 - 0.5 * (threshold - config.hysteresis())).tan();
        // Two regimes: zenith is left below −Θ, where f_z > tan(π/4 + Θ/2); nadir above +Θ.
        let two_regime_exit = (FRAC_PI_4 + 0.5 * threshold).tan();
        let (euler_leave_theta, vertical_leave_f_squared) = match scheme {
            Scheme::ThreeRegime => (threshold, three_regime_exit.powi(2)),
            Scheme::TwoRegime => (-1.0, two_regime_exit.powi(2)),
            Scheme::EulerOnly => (f64::INFINITY, -1.0),
            Scheme::Quaternion => (-1.0, -1.0),
        };
        Self {
            scheme,
            config,
            euler_leave_theta,
            vertical_leave_f_squared,
            log: SwitchLog::default(),
        }
    }

    /// The scheme.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Θ and the hysteresis.
    pub fn config(&self) -> SwitchingConfig {
        self.config
    }

    /// The switches made so far, in order: all of them, or in a very long run the first and the
    /// latest ones ([`SwitchLog`]).
    pub fn log(&self) -> &[ChartSwitch] {
        self.log.kept()
    }

    /// The bounded log itself, with the count of switches it let go.
    pub fn switch_log(&self) -> &SwitchLog {
        &self.log
    }

    /// Forgets the switches logged so far.
    pub fn clear_log(&mut self) {
        self.log.clear();
    }

    /// The chart a scheme holds an attitude of pitch θ in, when it has no history
    /// (docs/spec/formulas.md §5: |θ| = Θ belongs to the normal regime; two regimes start in zenith for
    /// θ ≥ 0).
    pub fn regime_chart(&self, theta: f64) -> Chart {
        let threshold = self.config.threshold();
        match self.scheme {
            Scheme::ThreeRegime if theta > threshold => Chart::Zenith,
            Scheme::ThreeRegime if theta < -threshold => Chart::Nadir,
            Scheme::ThreeRegime | Scheme::EulerOnly => Chart::Euler,
            Scheme::TwoRegime if theta >= 0.0 => Chart::Zenith,
            Scheme::TwoRegime => Chart::Nadir,
            Scheme::Quaternion => Chart::Quaternion,
        }
    }

    /// The chart the scheme holds an attitude of pitch θ in at time `t`, given the chart it
    /// held the one before in: the same rule as [`settle`](Self::settle), stated in θ for
    /// attitudes that were logged rather than integrated (a flight log has no chart state). A
    /// change is logged as a switch.
    pub fn follow(&mut self, held: Chart, theta: f64, t: f64) -> Chart {
        let threshold = self.config.threshold();
        let back = threshold - self.config.hysteresis();
        let leaves = match (self.scheme, held) {
            (Scheme::ThreeRegime, Chart::Euler) => theta.abs() > threshold,
            (Scheme::ThreeRegime, Chart::Zenith) => theta < back,
            (Scheme::ThreeRegime, Chart::Nadir) => theta > -back,
            (Scheme::TwoRegime, Chart::Zenith) => theta < -threshold,
            (Scheme::TwoRegime, Chart::Nadir) => theta > threshold,
            (Scheme::EulerOnly, Chart::Euler) | (Scheme::Quaternion, Chart::Quaternion) => false,
            // A chart the scheme never holds: start afresh.
            _ => true,
        };
        if !leaves {
            return held;
        }
        let to = match (self.scheme, held) {
            (Scheme::TwoRegime, Chart::Zenith) => Chart::Nadir,
            (Scheme::TwoRegime, Chart::Nadir) => Chart::Zenith,
            _ => self.regime_chart(theta),
        };
        if to != held {
            self.log.push(ChartSwitch {
                t,
                from: held,
                to,
                theta,
            });
        }
        to
    }

    /// The attitude in the chart this scheme starts from.
    pub fn initial(&self, attitude: &Attitude) -> Attitude {
        let chart = self.regime_chart(attitude.theta());
        convert_away_from_pole(attitude, chart)
    }

    /// After a step: wraps the angles, makes the one regime comparison, and converts and logs
    /// when the regime changed (docs/spec/formulas.md §5, steps 3–5).
    #[inline(always)]
    pub fn settle(&mut self, next: Attitude, t: f64) -> Attitude {
        let (wrapped, leaves) = match next {
            Attitude::Euler(e) => {
                let e = e.wrapped();
                (Attitude::Euler(e), e.theta.abs() > self.euler_leave_theta)
            }
            Attitude::Zenith(z) => {
                let z = z.wrapped();
                (
                    Attitude::Zenith(z),
                    z.f_squared() > self.vertical_leave_f_squared,
                )
            }
            Attitude::Nadir(n) => {
                let n = n.wrapped();
                (
                    Attitude::Nadir(n),
                    n.f_squared() > self.vertical_leave_f_squared,
                )
            }
            Attitude::Quaternion(q) => (
                Attitude::Quaternion(q.wrapped()),
                self.scheme != Scheme::Quaternion,
            ),
        };
        if leaves {
            self.switch(wrapped, t)
        } else {
            wrapped
        }
    }

    #[cold]
    fn switch(&mut self, attitude: Attitude, t: f64) -> Attitude {
        let theta = attitude.theta();
        let from = attitude.chart();
        let to = match (self.scheme, from) {
            (Scheme::TwoRegime, Chart::Zenith) => Chart::Nadir,
            (Scheme::TwoRegime, Chart::Nadir) => Chart::Zenith,
            _ => self.regime_chart(theta),
        };
        if to == from {
            return attitude;
        }
        let earth_from_body = attitude.earth_from_body();
        let converted = match to {
            Chart::Euler => Some(Attitude::Euler(Euler::from_matrix(&earth_from_body))),
            Chart::Zenith => Zenith::from_matrix(&earth_from_body)
                .ok()
                .map(Attitude::Zenith),
            Chart::Nadir => Nadir::from_matrix(&earth_from_body)
                .ok()
                .map(Attitude::Nadir),
            Chart::Quaternion => Some(Attitude::Quaternion(attitude.to_quaternion())),
        };
        match converted {
            Some(converted) => {
                self.log.push(ChartSwitch { t, from, to, theta });
                converted
            }
            // The target is chosen at least Θ − h ≥ 20° away from its own pole, so this branch
            // is unreachable; keeping the old chart is the safe answer if it ever were not.
            None => attitude,
        }
    }
}

/// Converts into a chart the caller chose away from that chart's pole.
fn convert_away_from_pole(attitude: &Attitude, chart: Chart) -> Attitude {
    attitude.in_chart(chart).unwrap_or(*attitude)
}

/// Advances any chart by one RK4 step at constant body rates.
///
/// The chart's sines and cosines are computed once, at the step's start; the three later stages
/// differ from it by h·rate and get theirs by angle addition
/// ([`sin_cos_near`](super::angle::sin_cos_near), within a few ulps of `sin_cos`), as the 6-DOF
/// step does. Eight `sin_cos` calls of an Euler step become two, which brings the three-regime
/// step near the quaternion's (`cargo bench --bench attitude`).
///
/// Written out rather than through [`rk4_step`](super::ode::rk4_step)'s closure, which the compiler kept out of line
/// (a third of the step's time was the call).
#[inline(always)]
pub fn rk4_chart_step<C: ChartCoordinates>(state: &C, omega_body: &Vector3<f64>, dt: f64) -> C {
    rk4_chart_step_from(state, omega_body, dt, &state.rate_trig()).0
}

/// [`rk4_chart_step`] from the sines and cosines `trig` of the start (computed, or carried from
/// the step before), returning the end state with its own, by angle addition, for the next step
/// to start from ([`AttitudeIntegrator`](super::AttitudeIntegrator) carries them).
#[inline(always)]
pub fn rk4_chart_step_from<C: ChartCoordinates>(
    state: &C,
    omega_body: &Vector3<f64>,
    dt: f64,
    trig: &C::RateTrig,
) -> (C, C::RateTrig) {
    let trig = *trig;
    let half = 0.5 * dt;
    let k1 = state.rate_with_trig(omega_body, &trig);
    let s2 = state.add_scaled(&k1, half);
    let k2 = s2.rate_with_trig(omega_body, &s2.rate_trig_near(state, &trig));
    let s3 = state.add_scaled(&k2, half);
    let k3 = s3.rate_with_trig(omega_body, &s3.rate_trig_near(state, &trig));
    let s4 = state.add_scaled(&k3, dt);
    let k4 = s4.rate_with_trig(omega_body, &s4.rate_trig_near(state, &trig));
    // As in `rk4_step`: the increment is summed before it is added, one rounding on the state.
    let sum = k1
        .add_scaled(&k2, 2.0)
        .add_scaled(&k3, 2.0)
        .add_scaled(&k4, 1.0);
    let end = state.add_scaled(&sum, dt / 6.0);
    let end_trig = end.rate_trig_near(state, &trig);
    (end, end_trig)
}
