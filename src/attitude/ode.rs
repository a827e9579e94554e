//! Fixed-step classical Runge–Kutta (RK4) over any state that can be scaled and added.
//!
//! The attitude charts, the quaternion and (later) the whole rigid-body state implement
//! [`OdeState`]; a time derivative is represented by a value of the same type (a rate of each
//! coordinate), so one generic, allocation-free RK4 serves every chart.

/// A state of an ordinary differential equation, and equally a rate of that state.
pub trait OdeState: Copy {
    /// `self + h · rate`, coordinate by coordinate.
    fn add_scaled(&self, rate: &Self, h: f64) -> Self;
}

/// One classical RK4 step of size `h` from `y` for `ẏ = f(y)`.
///
/// The increment `(k1 + 2k2 + 2k3 + k4)·h/6` is summed before it is added to `y`, which keeps
/// one rounding instead of four on the state. Angles are not wrapped inside the step
/// (docs/spec/formulas.md §5): the caller wraps after it.
#[inline]
pub fn rk4_step<S: OdeState>(y: &S, h: f64, mut f: impl FnMut(&S) -> S) -> S {
    let k1 = f(y);
    let k2 = f(&y.add_scaled(&k1, 0.5 * h));
    let k3 = f(&y.add_scaled(&k2, 0.5 * h));
    let k4 = f(&y.add_scaled(&k3, h));
    let sum = k1
        .add_scaled(&k2, 2.0)
        .add_scaled(&k3, 2.0)
        .add_scaled(&k4, 1.0);
    y.add_scaled(&sum, h / 6.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Clone, Copy)]
    struct Scalar(f64);
    impl OdeState for Scalar {
        fn add_scaled(&self, rate: &Self, h: f64) -> Self {
            Scalar(self.0 + h * rate.0)
        }
    }

    #[test]
    fn rk4_is_fourth_order_on_exponential_growth() {
        let run = |n: usize| {
            let h = 1.0 / n as f64;
            let mut y = Scalar(1.0);
            for _ in 0..n {
                y = rk4_step(&y, h, |s| Scalar(s.0));
            }
            (y.0 - 1f64.exp()).abs()
        };
        let ratio = run(10) / run(20);
        // A fourth-order method divides the global error by 2⁴ = 16 when h halves.
        assert!((14.0..18.0).contains(&ratio), "error ratio {ratio}");
    }
}
