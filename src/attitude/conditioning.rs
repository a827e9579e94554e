//! How badly the Euler chart amplifies errors at a given pitch: the paper's argument for
//! switching ("one decimal place of significance loss at |θ| ≈ 72° and two at ≈ 84°").

/// Error amplification of Eqs. (3) and (5) at pitch θ.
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
        let cos = theta.cos();
        let sec = 1.0 / cos;
        let sec_squared = sec * sec;
        let tan_sec = theta.sin() * sec * sec;
        let digits_lost = if sec_squared.is_finite() {
            sec_squared.log10().clamp(0.0, F64_DIGITS)
        } else {
            F64_DIGITS
        };
        Self {
            sec_squared,
            tan_sec,
            digits_lost,
        }
    }

    /// The larger amplification factor.
    pub fn amplification(&self) -> f64 {
        self.sec_squared.max(self.tan_sec.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
