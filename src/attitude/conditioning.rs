//! How badly each chart amplifies errors at a given attitude: for the Euler chart the paper's
//! argument for switching ("one decimal place of significance loss at |θ| ≈ 72° and two at
//! ≈ 84°"), and the same measure for the nadir and zenith charts near their own poles.

use super::chart::Representations;
use super::nadir::Nadir;
use super::zenith::Zenith;

/// Error amplification of Eqs. (3) and (5) at pitch θ.
///
/// The paper's argument for switching: about one decimal digit lost at |θ| ≈ 72°, two at 84°:
///
/// ```
/// use stereoflight::attitude::EulerConditioning;
///
/// let at = |deg: f64| EulerConditioning::at(deg.to_radians()).digits_lost;
/// assert!((at(72.0) - 1.02).abs() < 0.01);
/// assert!((at(84.26) - 2.0).abs() < 0.01);
/// assert_eq!(at(0.0), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EulerConditioning {
    /// d(tan θ)/dθ = sec²θ: amplification of errors in θ through tan θ in Eq. (5).
    pub sec_squared: f64,
    /// d(sec θ)/dθ = tan θ sec θ: amplification through sec θ in Eq. (3).
    pub tan_sec: f64,
    /// Decimal digits lost, log₁₀ of the larger factor (sec²θ ≥ |tan θ sec θ|), between 0 and
    /// the 15.95 digits a float64 has.
    pub digits_lost: f64,
}

/// Decimal digits a float64 carries, log₁₀(2⁵³).
pub const F64_DIGITS: f64 = 15.954_589_770_191_003;

impl EulerConditioning {
    /// At canonical pitch θ (radians). At θ = ±90° the factors are infinite and every digit is
    /// lost.
    pub fn at(theta: f64) -> Self {
        let sec = 1.0 / theta.cos();
        let sec_squared = sec * sec;
        Self {
            sec_squared,
            tan_sec: theta.sin() * sec * sec,
            digits_lost: digits_of_sec_squared(sec_squared),
        }
    }

    /// [`EulerConditioning::at`]'s `digits_lost` alone (no sine): what a caller converting
    /// millions of attitudes asks for.
    pub fn digits_lost_at(theta: f64) -> f64 {
        let sec = 1.0 / theta.cos();
        digits_of_sec_squared(sec * sec)
    }

    /// The larger amplification factor.
    pub fn amplification(&self) -> f64 {
        self.sec_squared.max(self.tan_sec.abs())
    }
}

/// The decimal digits each chart has lost at one attitude, so that no coordinate is handed out
/// without saying how good it is; `None` where the chart is singular (and has no value).
///
/// One measure for all three: log₁₀ of the factor by which the chart's kinematic equations
/// amplify an error of the attitude, between 0 and the 15.95 digits of a float64. The Euler
/// chart's is max(sec²θ, |tan θ sec θ|) of Eqs. (3)–(5) ([`EulerConditioning`]); the nadir
/// chart's D_n/2 = 1/(1 − sin θ) of Eqs. (12)–(13), and the zenith chart's
/// D_z/2 = 1/(1 + sin θ) of Eqs. (16)–(17). Each is 1 or less far from its chart's pole and
/// grows as 2/d² at an angle d from it, as sec²θ does near the vertical; so equal distances from
/// a chart's pole lose equal digits. A conversion from a float64 matrix loses about half as
/// many (its error grows as ε/d, docs/spec/formulas.md §4): the figure is an upper bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartDigitsLost {
    /// Euler angles: always defined; 15.95 at an exact vertical.
    pub euler: f64,
    /// Nadir coordinates; `None` nose-up.
    pub nadir: Option<f64>,
    /// Zenith coordinates; `None` nose-down.
    pub zenith: Option<f64>,
}

impl ChartDigitsLost {
    /// For one attitude in every chart.
    pub fn of(r: &Representations) -> Self {
        Self::of_charts(r.euler.theta, r.nadir.as_ref(), r.zenith.as_ref())
    }

    /// From the pitch θ and the attitude's nadir and zenith coordinates (`None` where singular),
    /// for a caller that has these without the rest of the [`Representations`].
    pub fn of_charts(theta: f64, nadir: Option<&Nadir>, zenith: Option<&Zenith>) -> Self {
        Self {
            euler: EulerConditioning::digits_lost_at(theta),
            nadir: nadir.map(|n| digits_lost(0.5 * n.d())),
            zenith: zenith.map(|z| digits_lost(0.5 * z.d())),
        }
    }
}

/// The Euler chart's digits lost from sec²θ: every digit at the vertical.
fn digits_of_sec_squared(sec_squared: f64) -> f64 {
    if sec_squared.is_finite() {
        sec_squared.log10().clamp(0.0, F64_DIGITS)
    } else {
        F64_DIGITS
    }
}

/// log₁₀ of an amplification factor, as digits lost: 0 for a factor of 1 or less, every digit
/// for an infinite one.
fn digits_lost(amplification: f64) -> f64 {
    if amplification <= 1.0 {
        // No logarithm to take: log₁₀ 1 = 0 (and half of every attitude's charts are here).
        0.0
    } else if amplification.is_finite() {
        amplification.log10().min(F64_DIGITS)
    } else {
        F64_DIGITS
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::{Attitude, Euler};

    fn lost(theta_deg: f64) -> ChartDigitsLost {
        ChartDigitsLost::of(
            &Attitude::Euler(Euler::from_degrees(10.0, theta_deg, 20.0)).representations(),
        )
    }

    #[test]
    fn each_chart_loses_digits_only_near_its_own_pole() {
        let level = lost(0.0);
        assert_eq!(
            (level.euler, level.nadir, level.zenith),
            (0.0, Some(0.0), Some(0.0))
        );
        // Nose-down: the nadir chart is at its best, the zenith chart at its pole.
        let down = lost(-90.0);
        assert_eq!(down.nadir, Some(0.0));
        assert_eq!(down.zenith, None);
        assert_eq!(down.euler, F64_DIGITS);
        // 1e-6° from nose-up: 2/d² = 6.6e15, all but a few hundredths of the digits.
        let up = lost(90.0 - 1e-6);
        assert!(up.nadir.unwrap() > 15.8, "{up:?}");
        assert_eq!(up.zenith, Some(0.0));
        // At equal distances from their poles the charts lose nearly equal digits
        // (sec²θ ≈ 1/d², D/2 ≈ 2/d²: log₁₀ 2 apart).
        let near = lost(89.0);
        let gap = near.nadir.unwrap() - near.euler;
        assert!((gap - 2f64.log10()).abs() < 0.01, "{near:?}");
        let far = lost(-89.0);
        assert!((far.zenith.unwrap() - near.nadir.unwrap()).abs() < 1e-9);
    }

    /// The figures docs/spec/formulas.md §1 confirms: tan θ sec θ = 10 at 72.04°, 100 at 84.27°;
    /// sec²θ = 10 at 71.57°, 100 at 84.26°.
    #[test]
    fn matches_the_papers_significance_loss_figures() {
        let at = |deg: f64| EulerConditioning::at(deg.to_radians());
        assert!((at(72.04).tan_sec - 10.0).abs() < 0.01);
        assert!((at(84.27).tan_sec - 100.0).abs() < 0.2);
        assert!((at(71.57).sec_squared - 10.0).abs() < 0.01);
        assert!((at(84.26).sec_squared - 100.0).abs() < 0.2);
        assert!((at(71.57).digits_lost - 1.0).abs() < 1e-3);
        assert_eq!(at(0.0).digits_lost, 0.0);
        assert_eq!(at(90.0).digits_lost, F64_DIGITS);
        assert!(at(-84.27).tan_sec < -99.0);
    }
}
