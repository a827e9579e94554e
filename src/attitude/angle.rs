//! Angle bookkeeping shared by the charts: wrapping and the tolerance that says "at a pole".

use std::f64::consts::PI;

/// Wraps an angle to (−π, π] (docs/spec/formulas.md §5: ψ, φ, σ, δ after each step and on output).
///
/// The common case (already in range, or one turn out after a step) costs two comparisons.
#[inline]
pub fn wrap_pi(angle: f64) -> f64 {
    wrap_half_turn(angle, PI)
}

/// Wraps to (−half_turn, half_turn]: π for radians, 180 for degrees.
///
/// Within three half-turns one turn is added or taken. Beyond, degrees are reduced exactly
/// ([`wrap_degrees`]); radians by atan2(sin x, cos x), whose sine and cosine reduce their
/// argument exactly (Payne–Hanek in the platform's libm and in Rust's wasm libm), so that even
/// 1e308 rad comes back within an ulp of its true remainder instead of `rem_euclid`'s, which
/// is off by up to |x|·1e-16 (hundreds of turns at 1e20).
#[inline]
pub fn wrap_half_turn(angle: f64, half_turn: f64) -> f64 {
    let turn = 2.0 * half_turn;
    if angle > -half_turn && angle <= half_turn {
        angle
    } else if angle > half_turn && angle <= 3.0 * half_turn {
        angle - turn
    } else if angle <= -half_turn && angle > -3.0 * half_turn {
        angle + turn
    } else if half_turn == 180.0 {
        wrap_degrees(angle)
    } else if angle.is_finite() {
        let (s, c) = angle.sin_cos();
        let wrapped = s.atan2(c) * (half_turn / PI);
        if wrapped <= -half_turn {
            half_turn
        } else {
            wrapped
        }
    } else {
        f64::NAN
    }
}

/// An angle in degrees reduced to (−180°, 180°] exactly, to the last bit, for any finite value:
/// `%` is exact in floating point, and so is the one turn added or taken after it (both operands
/// are within a factor two of each other, Sterbenz's lemma). 1e20° is 280°, so −80°.
pub fn wrap_degrees(angle: f64) -> f64 {
    let r = angle % 360.0;
    if r > 180.0 {
        r - 360.0
    } else if r <= -180.0 {
        r + 360.0
    } else {
        r
    }
}

/// How close (in radians of nose direction, or the equivalent |cos θ|) an attitude must be to a
/// pole to *be* the pole up to float64 rounding.
///
/// `θ = π/2` itself rounds to a float 6.1e-17 rad short of the vertical, and entries of a rotation
/// matrix carry ~1e-16 of rounding, so anything within a few ulps of the pole cannot be told from
/// it. At that distance a chart that is singular there would return coordinates of order 1e15
/// that mean nothing; we report [`ChartSingular`](super::ChartSingular) instead. An attitude
/// 1e-8 rad from the vertical (f ≈ 1e8) is still represented.
pub const POLE_TOLERANCE: f64 = 8.0 * f64::EPSILON;

/// sin and cos of `angle` from those of a nearby `base`, by angle addition with short series
/// for the difference d = angle − base: sin d and cos d to d⁷ and d⁸ (to d⁵ and d⁶ within
/// 0.01 rad), whose first neglected terms are below 1e-17 for |d| ≤ 0.05 rad. Within a few ulps of `angle.sin_cos()`, at a
/// fraction of its cost; farther from `base` it is `angle.sin_cos()`. The RK4 stages of one
/// step differ from the step's start by h·rate, which is how the charts use it.
#[inline(always)]
pub fn sin_cos_near(angle: f64, base: f64, (sin_base, cos_base): (f64, f64)) -> (f64, f64) {
    let d = angle - base;
    if d.abs() > 0.05 {
        return angle.sin_cos();
    }
    // Taylor coefficients as constants, multiplied, never divided (a division by 6 is a
    // division, 15–20 cycles), and grouped by powers d² and d⁴ (Estrin's scheme) rather than
    // nested (Horner's): this function sits in the dependency chain of every RK4 stage, and the
    // grouping halves its length.
    const S3: f64 = -1.0 / 6.0;
    const S5: f64 = 1.0 / 120.0;
    const S7: f64 = -1.0 / 5040.0;
    const C4: f64 = 1.0 / 24.0;
    const C6: f64 = -1.0 / 720.0;
    const C8: f64 = 1.0 / 40320.0;
    let d2 = d * d;
    let d4 = d2 * d2;
    let (sin_d, cos_d) = if d.abs() <= 0.01 {
        // Up to 0.01 rad (the middle stages of most steps) the terms in d⁷ and d⁸ are below
        // 2e-18 and 3e-21: left out, the chain is shorter still.
        (
            d + d * (d2 * S3 + d4 * S5),
            1.0 + (-0.5 * d2 + d4 * (C4 + d2 * C6)),
        )
    } else {
        (
            d + d * (d2 * S3 + d4 * (S5 + d2 * S7)),
            1.0 + (-0.5 * d2 + d4 * ((C4 + d2 * C6) + d4 * C8)),
        )
    };
    (
        sin_base * cos_d + cos_base * sin_d,
        cos_base * cos_d - sin_base * sin_d,
    )
}

/// Difference of two angles reduced to (−π, π]: the way to compare angles "modulo 2π".
#[inline]
pub fn angle_difference(a: f64, b: f64) -> f64 {
    wrap_pi(a - b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_angles_reduce_exactly() {
        // 10^20 = 280 (mod 360): 10^20 ≡ 0 (mod 8) and ≡ 10 (mod 45).
        assert_eq!(wrap_degrees(1e20), -80.0);
        assert_eq!(wrap_degrees(-1e20), 80.0);
        assert_eq!(wrap_degrees(540.0), 180.0);
        assert_eq!(wrap_degrees(-540.0), 180.0);
        assert_eq!(wrap_half_turn(1e20, 180.0), -80.0);
        assert!(wrap_degrees(f64::MAX).abs() <= 180.0);
        // 1e6 rad: mpmath (50 digits) gives 1e6 − 159155·2π = −0.357564167085735044…
        assert!((wrap_pi(1e6) - (-0.357_564_167_085_735)).abs() <= 1e-16);
        // and 1e20 rad: −0.701352157715345382… (mpmath, 60 digits).
        assert!((wrap_pi(1e20) - (-0.701_352_157_715_345_4)).abs() <= 1e-16);
        for x in [1e308, -1e308, 1e20, 3.0e15] {
            let r = wrap_pi(x);
            assert!(r > -PI && r <= PI, "{x}: {r}");
            assert!((r.sin() - x.sin()).abs() < 1e-15 && (r.cos() - x.cos()).abs() < 1e-15);
        }
        assert!(wrap_pi(f64::INFINITY).is_nan());
    }

    #[test]
    fn sin_cos_near_agrees_with_sin_cos() {
        let mut base: f64 = -7.0;
        while base < 7.0 {
            let trig = base.sin_cos();
            for d in [0.0, 1e-9, -3e-5, 0.004, -0.02, 0.049, -0.05, 0.2] {
                let (s, c) = sin_cos_near(base + d, base, trig);
                let (s0, c0) = (base + d).sin_cos();
                assert!(
                    (s - s0).abs() <= 4.0 * f64::EPSILON && (c - c0).abs() <= 4.0 * f64::EPSILON,
                    "{base} {d}"
                );
            }
            base += 0.173;
        }
    }

    #[test]
    fn wraps_into_half_open_interval() {
        assert_eq!(wrap_pi(PI), PI);
        assert_eq!(wrap_pi(-PI), PI);
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_pi(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-15);
        assert!((wrap_pi(21.0 * PI + 0.25) - (-PI + 0.25)).abs() < 1e-13);
        assert!((wrap_pi(-40.0 * PI - 0.5) + 0.5).abs() < 1e-13);
        assert_eq!(wrap_pi(0.3), 0.3);
    }
}
