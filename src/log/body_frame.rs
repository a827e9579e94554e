//! Which body axes the attitude is shown in: as the log (or the vehicle) gives it, a
//! tailsitter's fixed-wing frame, or any stated rotation.
//!
//! A VTOL tailsitter takes off standing on its tail. PX4 estimates and reports its attitude in
//! the multicopter frame: hovering, that frame is level (θ ≈ 0) while the wing's nose points at
//! the sky. The aircraft's own, fixed-wing frame is that frame turned +90° about its pitch
//! axis (y): PX4's fixed-wing attitude controller does exactly this to the estimate,
//! `R_fw = R_mc · R_y(+90°)` (`FixedwingAttitudeControl.cpp`, `R_offset{Eulerf{0, π/2, 0}}`;
//! its rates become `p_fw = −r_mc`, `q_fw = q_mc`, `r_fw = p_mc`), and MAVLink's
//! `ATTITUDE_QUATERNION.repr_offset_q` is that same rotation, `[0.7071, 0, 0.7071, 0]`, in
//! fixed-wing flight. In the fixed-wing frame a hover is a long stay at θ ≈ 90°: where Euler
//! angles lose every digit and the zenith chart holds the attitude without loss.
//!
//! In general: for a frame turned by the rotation `Q` from the reported body axes,
//! `q_shown = q ⊗ Q` (earth_from_body quaternions) and `ω_shown = Qᵀ ω` (body rates).

use std::str::FromStr;

use nalgebra::Vector3;

use crate::attitude::{Euler, Quaternion};
use crate::named_enum::UnknownName;

/// The body frame an attitude is shown in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyFrame {
    /// As the log or the vehicle gives it.
    AsLogged,
    /// A tailsitter's fixed-wing frame: the reported (multicopter) frame turned +90° about
    /// its pitch axis.
    Tailsitter,
    /// The reported frame turned by ψ, θ, φ (degrees, the zyx order of Euler angles).
    Rotated {
        /// ψ, θ, φ of the rotation, degrees, as given.
        degrees: [f64; 3],
    },
}

/// The frame names a user types; `rotate:PSI,THETA,PHI` is the third form.
pub const FRAME_NAMES: [&str; 3] = ["as-logged", "tailsitter", "rotate:PSI,THETA,PHI"];

/// A frame that cannot be used: an unknown name, or a rotation that is not three finite
/// angles.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    /// Neither a frame's name nor `rotate:`.
    #[error(transparent)]
    Unknown(#[from] UnknownName),
    /// `rotate:` without three finite numbers.
    #[error(
        "frame '{}': a rotation is three angles in degrees, ψ,θ,φ (e.g. rotate:0,90,0)",
        crate::quoted::quoted(.0)
    )]
    Rotation(String),
}

impl BodyFrame {
    /// The rotation `Q` from the reported body axes to the shown ones.
    pub fn rotation(&self) -> Quaternion {
        match self {
            BodyFrame::AsLogged => Quaternion::IDENTITY,
            BodyFrame::Tailsitter => {
                let half = std::f64::consts::FRAC_1_SQRT_2;
                Quaternion::new(half, 0.0, half, 0.0)
            }
            BodyFrame::Rotated { degrees } => Quaternion::from_euler(&Euler::new(
                degrees[0].to_radians(),
                degrees[1].to_radians(),
                degrees[2].to_radians(),
            )),
        }
    }

    /// `q ⊗ Q`: the attitude in this frame.
    pub fn attitude(&self, q: &Quaternion) -> Quaternion {
        match self {
            BodyFrame::AsLogged => *q,
            _ => q.mul(&self.rotation()),
        }
    }

    /// `Qᵀ ω`: body rates in this frame. A tailsitter's are the reported ones swapped, exactly.
    pub fn rates(&self, omega: &Vector3<f64>) -> Vector3<f64> {
        match self {
            BodyFrame::AsLogged => *omega,
            BodyFrame::Tailsitter => Vector3::new(-omega.z, omega.y, omega.x),
            BodyFrame::Rotated { .. } => self.rotation().earth_from_body().transpose() * omega,
        }
    }

    /// Its name as typed (`rotate:0,90,0` for a rotation).
    pub fn name(&self) -> String {
        match self {
            BodyFrame::AsLogged => "as-logged".to_string(),
            BodyFrame::Tailsitter => "tailsitter".to_string(),
            BodyFrame::Rotated { degrees } => format!(
                "rotate:{},{},{}",
                crate::number_text::Shown(degrees[0]),
                crate::number_text::Shown(degrees[1]),
                crate::number_text::Shown(degrees[2])
            ),
        }
    }
}

impl std::fmt::Display for BodyFrame {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.name())
    }
}

impl serde::Serialize for BodyFrame {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.name())
    }
}

impl FromStr for BodyFrame {
    type Err = FrameError;

    fn from_str(s: &str) -> Result<Self, FrameError> {
        match s {
            "as-logged" => return Ok(BodyFrame::AsLogged),
            "tailsitter" => return Ok(BodyFrame::Tailsitter),
            _ => {}
        }
        let Some(angles) = s.strip_prefix("rotate:") else {
            return Err(UnknownName::new("frame", s, FRAME_NAMES).into());
        };
        let numbers: Vec<f64> = angles
            .split(',')
            .map(|a| a.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| FrameError::Rotation(s.to_string()))?;
        match numbers[..] {
            [psi, theta, phi] if numbers.iter().all(|a| a.is_finite()) => Ok(BodyFrame::Rotated {
                degrees: [psi, theta, phi],
            }),
            _ => Err(FrameError::Rotation(s.to_string())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_level_hover_is_ninety_degrees_nose_up_in_the_fixed_wing_frame() {
        let hover = Quaternion::from_euler(&Euler::new(0.3, 0.0, 0.0));
        let fw = BodyFrame::Tailsitter.attitude(&hover);
        let e = crate::attitude::Attitude::Quaternion(fw).to_euler();
        assert!(
            (e.theta - std::f64::consts::FRAC_PI_2).abs() < 1e-7,
            "{e:?}"
        );
        // The nose (fixed-wing x) is the multicopter's −z: straight up.
        let nose = fw.earth_from_body() * Vector3::x();
        assert!((nose - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
    }

    #[test]
    fn rates_follow_the_same_rotation_as_the_attitude() {
        let omega = Vector3::new(0.1, -0.2, 0.3);
        let exact = BodyFrame::Tailsitter.rates(&omega);
        let general = BodyFrame::Rotated {
            degrees: [0.0, 90.0, 0.0],
        }
        .rates(&omega);
        assert_eq!(exact, Vector3::new(-0.3, -0.2, 0.1));
        assert!((exact - general).norm() < 1e-15, "{general:?}");
    }

    #[test]
    fn frames_are_read_by_name_and_a_bad_one_is_named() {
        assert_eq!("tailsitter".parse(), Ok(BodyFrame::Tailsitter));
        assert_eq!(
            "rotate:0, 90,0".parse(),
            Ok(BodyFrame::Rotated {
                degrees: [0.0, 90.0, 0.0]
            })
        );
        assert_eq!(
            "vertical".parse::<BodyFrame>().unwrap_err().to_string(),
            "unknown frame 'vertical' (valid: as-logged, tailsitter, rotate:PSI,THETA,PHI)"
        );
        for bad in ["rotate:1,2", "rotate:a,b,c", "rotate:1,2,inf", "rotate:"] {
            let e = bad.parse::<BodyFrame>().unwrap_err().to_string();
            assert!(e.contains(bad) && e.contains("three angles"), "{e}");
        }
        assert_eq!(
            BodyFrame::Rotated {
                degrees: [0.0, 90.0, 0.0]
            }
            .name(),
            "rotate:0,90,0"
        );
    }
}
