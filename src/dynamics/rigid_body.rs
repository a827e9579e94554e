//! Newton's and Euler's equations for a rigid aircraft, with the attitude in any chart.
//!
//! State: NED position, body velocity (u, v, w), attitude coordinates of the active chart, body
//! rates (p, q, r), and a shadow quaternion driven by the same stage body rates (the live measure
//! of what the charts cost). Gravity in body axes and the position rate both come from the
//! chart's own a_ij (docs/spec/formulas.md §2): nothing near the vertical goes through sec θ or tan θ.

use nalgebra::{Matrix3, Vector3};

use crate::attitude::{ChartCoordinates, OdeState, Quaternion};

/// Mass and inertia. The inertia tensor is full: the products of inertia (Ixz for a
/// symmetric aircraft) enter Euler's equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// kg
    pub mass: f64,
    /// Body-axes inertia tensor about the c.g., kg·m²: [[Ixx, −Ixy, −Ixz], …].
    pub inertia: Matrix3<f64>,
    inertia_inverse: Matrix3<f64>,
}

/// Mass properties that cannot describe a body.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct BadMassProperties(pub String);

impl MassProperties {
    /// From the moments and the product Ixz of a body symmetric about its x–z plane
    /// (Ixz = −∫xz dm, the aeronautical sign convention: the tensor holds −Ixz off-diagonal).
    pub fn symmetric(
        mass: f64,
        ixx: f64,
        iyy: f64,
        izz: f64,
        ixz: f64,
    ) -> Result<Self, BadMassProperties> {
        let inertia = Matrix3::new(ixx, 0.0, -ixz, 0.0, iyy, 0.0, -ixz, 0.0, izz);
        Self::new(mass, inertia)
    }

    /// Mass (kg) and inertia tensor about the c.g. in body axes (kg·m²); refused unless the mass is positive and the tensor symmetric, positive definite and physical (each principal moment at most the sum of the others).
    pub fn new(mass: f64, inertia: Matrix3<f64>) -> Result<Self, BadMassProperties> {
        if !(mass.is_finite() && mass > 0.0) {
            return Err(BadMassProperties(format!(
                "mass {mass} kg must be a positive number"
            )));
        }
        let symmetric = (inertia - inertia.transpose()).abs().max() <= 1e-9 * inertia.abs().max();
        let eigen = inertia.symmetric_eigenvalues();
        let (a, b, c) = (eigen[0], eigen[1], eigen[2]);
        // Principal moments of a real body are positive and obey the triangle inequality.
        let physical = a > 0.0 && b > 0.0 && c > 0.0 && a + b >= c && b + c >= a && a + c >= b;
        if !symmetric || !physical || inertia.iter().any(|v| !v.is_finite()) {
            return Err(BadMassProperties(format!(
                "inertia {:?} kg·m² is not a physical inertia tensor (principal moments {a:.4}, {b:.4}, {c:.4})",
                inertia.transpose().as_slice()
            )));
        }
        let inertia_inverse = inertia
            .try_inverse()
            .ok_or_else(|| BadMassProperties("inertia tensor is singular".into()))?;
        Ok(Self {
            mass,
            inertia,
            inertia_inverse,
        })
    }

    /// I⁻¹, computed once.
    pub fn inertia_inverse(&self) -> &Matrix3<f64> {
        &self.inertia_inverse
    }
}

/// Forces and moments on the body at one instant, in body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Wrench {
    /// N, body axes, gravity excluded (the dynamics adds it).
    pub force_body: Vector3<f64>,
    /// N·m about the c.g., body axes.
    pub moment_body: Vector3<f64>,
    /// Angular momentum of spinning parts fixed in the body (the propeller), N·m·s, body axes:
    /// it adds ω × h to Euler's equations (gyroscopic moments).
    pub rotor_momentum_body: Vector3<f64>,
}

/// What the force model sees of the state at an RK4 stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Position, m, NED.
    pub position_ned: Vector3<f64>,
    /// Velocity, m/s, body axes.
    pub velocity_body: Vector3<f64>,
    /// Body rates (p, q, r), rad/s.
    pub omega_body: Vector3<f64>,
}

/// The full state with the attitude in chart `A`: the vector RK4 integrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyState<A> {
    /// Position, m, NED.
    pub position_ned: Vector3<f64>,
    /// Velocity, m/s, body axes.
    pub velocity_body: Vector3<f64>,
    /// The attitude in chart `A`.
    pub attitude: A,
    /// Body rates (p, q, r), rad/s.
    pub omega_body: Vector3<f64>,
    /// Shadow quaternion: the same rotation integrated as a quaternion in the same RK4 stages.
    pub shadow: Quaternion,
}

impl<A: OdeState> OdeState for BodyState<A> {
    #[inline]
    fn add_scaled(&self, rate: &Self, h: f64) -> Self {
        Self {
            position_ned: self.position_ned + rate.position_ned * h,
            velocity_body: self.velocity_body + rate.velocity_body * h,
            attitude: self.attitude.add_scaled(&rate.attitude, h),
            omega_body: self.omega_body + rate.omega_body * h,
            shadow: self.shadow.add_scaled(&rate.shadow, h),
        }
    }
}

impl<A: ChartCoordinates> BodyState<A> {
    /// What the force model sees of this state.
    pub fn motion(&self) -> Motion {
        Motion {
            position_ned: self.position_ned,
            velocity_body: self.velocity_body,
            omega_body: self.omega_body,
        }
    }

    /// The time derivative of the state under `wrench` and gravity `g` (m/s², down).
    ///
    /// ṗ_ned = R v_body;  v̇ = F/m + g (a31, a32, a33) − ω × v;
    /// ω̇ = I⁻¹ (M − ω × (I ω + h_rotor));  chart rate from the kinematic equations of its chart;
    /// shadow q̇ = ½ q ⊗ (0, ω) when `with_shadow`.
    #[inline]
    pub fn derivative(
        &self,
        body: &MassProperties,
        wrench: &Wrench,
        g: f64,
        with_shadow: bool,
    ) -> Self {
        self.derivative_with(body, wrench, g, with_shadow, &self.attitude.trig())
    }

    /// [`BodyState::derivative`] with the chart's trigonometry given (from the step's start by
    /// angle addition, in the RK4 stages).
    #[inline]
    pub fn derivative_with(
        &self,
        body: &MassProperties,
        wrench: &Wrench,
        g: f64,
        with_shadow: bool,
        trig: &A::Trig,
    ) -> Self {
        let omega = &self.omega_body;
        let (attitude_rate, earth_from_body) =
            self.attitude.rate_and_earth_from_body_with(omega, trig);
        // The third row of R is the Earth's down axis in body components (the chart's a3j).
        let down_body = Vector3::new(
            earth_from_body[(2, 0)],
            earth_from_body[(2, 1)],
            earth_from_body[(2, 2)],
        );
        let angular_momentum = body.inertia * omega + wrench.rotor_momentum_body;
        Self {
            position_ned: earth_from_body * self.velocity_body,
            velocity_body: wrench.force_body / body.mass + down_body * g
                - omega.cross(&self.velocity_body),
            attitude: attitude_rate,
            omega_body: body.inertia_inverse
                * (wrench.moment_body - omega.cross(&angular_momentum)),
            shadow: if with_shadow {
                self.shadow.rate(omega)
            } else {
                Quaternion::new(0.0, 0.0, 0.0, 0.0)
            },
        }
    }
}
