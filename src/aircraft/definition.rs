//! An aircraft as data: loaded from `assets/aircraft/*.toml`, each number with its source in the
//! file, validated on load.

use std::path::Path;

use serde::Deserialize;

use crate::dynamics::MassProperties;

/// The aircraft shipped with the program, embedded so the web build needs no files: the files
/// of `assets/aircraft/` (where each number has its source), converted to JSON by `build.rs`.
/// The program reads them with serde_json, which it has anyway, so the web build carries no
/// TOML parser; and in the page, parsing TOML was slow enough on the first frame that V8 spent
/// 137–256 ms optimising the parser for a parse that runs once.
pub const BUILTIN: [(&str, &str); 2] = [
    (
        "extra300",
        include_str!(concat!(env!("OUT_DIR"), "/aircraft/extra300.json")),
    ),
    (
        "aerosonde",
        include_str!(concat!(env!("OUT_DIR"), "/aircraft/aerosonde.json")),
    ),
];

/// An aircraft definition that could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AircraftError {
    #[error("unknown aircraft '{0}' (valid: {valid})", valid = builtin_names().join(", "))]
    Unknown(String),
    #[error("cannot read aircraft file '{path}': {message}")]
    Read { path: String, message: String },
    #[error("aircraft '{name}': {message}")]
    Invalid { name: String, message: String },
}

pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(name, _)| *name).collect()
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    pub wing_area_m2: f64,
    pub span_m: f64,
    pub chord_m: f64,
}

/// Aerodynamic coefficients, per radian, in the conventions of Beard & McLain (positive δe
/// trailing edge down, positive δa rolls right, positive δr trailing edge left).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroCoefficients {
    pub lift_0: f64,
    pub lift_alpha: f64,
    pub alpha_stall_deg: f64,
    pub stall_sharpness: f64,
    pub drag_0: f64,
    pub drag_induced: f64,
    pub flat_plate_normal: f64,
    pub pitch_0: f64,
    pub pitch_alpha: f64,
    pub pitch_q: f64,
    pub lift_elevator: f64,
    pub pitch_elevator: f64,
    pub side_beta: f64,
    pub side_drag: f64,
    pub side_rudder: f64,
    pub roll_beta: f64,
    pub roll_p: f64,
    pub roll_r: f64,
    pub roll_aileron: f64,
    pub roll_rudder: f64,
    pub yaw_beta: f64,
    pub yaw_p: f64,
    pub yaw_r: f64,
    pub yaw_aileron: f64,
    pub yaw_rudder: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PropulsionData {
    pub max_power_w: f64,
    pub static_thrust_n: f64,
    pub efficiency: f64,
    pub prop_diameter_m: f64,
    pub prop_inertia_kgm2: f64,
    pub prop_rpm: f64,
    pub prop_spin: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlLimits {
    pub elevator_max_deg: f64,
    pub aileron_max_deg: f64,
    pub rudder_max_deg: f64,
    pub surface_rate_deg_s: f64,
    pub throttle_rate_per_s: f64,
}

/// Entry speeds of the figures, m/s.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureSpeeds {
    pub trim: f64,
    pub loop_: f64,
    pub hammerhead: f64,
    pub vertical_roll: f64,
    pub immelmann: f64,
    pub split_s: f64,
    pub cuban_eight: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct MassData {
    mass_kg: f64,
    ixx_kgm2: f64,
    iyy_kgm2: f64,
    izz_kgm2: f64,
    ixz_kgm2: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct AircraftFile {
    name: String,
    title: String,
    mass: MassData,
    geometry: Geometry,
    aero: AeroCoefficients,
    propulsion: PropulsionData,
    controls: ControlLimits,
    speeds: SpeedsFile,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeedsFile {
    trim: f64,
    #[serde(rename = "loop")]
    loop_: f64,
    hammerhead: f64,
    vertical_roll: f64,
    immelmann: f64,
    split_s: f64,
    cuban_eight: f64,
}

/// A validated aircraft.
#[derive(Debug, Clone, PartialEq)]
pub struct Aircraft {
    pub name: String,
    pub title: String,
    pub mass: MassProperties,
    pub geometry: Geometry,
    pub aero: AeroCoefficients,
    pub propulsion: PropulsionData,
    pub controls: ControlLimits,
    pub speeds: FigureSpeeds,
}

impl Aircraft {
    /// One of the aircraft shipped with the program, by name.
    pub fn builtin(name: &str) -> Result<Self, AircraftError> {
        let (_, json) = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| AircraftError::Unknown(name.to_string()))?;
        let file = serde_json::from_str(json).map_err(|e| AircraftError::Invalid {
            name: name.to_string(),
            message: e.to_string(),
        })?;
        Self::validated(file, name)
    }

    /// A built-in name, or else a path to a TOML file.
    pub fn load(name_or_path: &str) -> Result<Self, AircraftError> {
        if builtin_names().contains(&name_or_path) {
            return Self::builtin(name_or_path);
        }
        if !name_or_path.ends_with(".toml") {
            return Err(AircraftError::Unknown(name_or_path.to_string()));
        }
        let path = Path::new(name_or_path);
        let text = std::fs::read_to_string(path).map_err(|e| AircraftError::Read {
            path: name_or_path.to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml(&text, name_or_path)
    }

    /// Parses and validates TOML text; `origin` names it in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, AircraftError> {
        let file = toml::from_str(text).map_err(|e| AircraftError::Invalid {
            name: origin.to_string(),
            message: one_line(&e.to_string()),
        })?;
        Self::validated(file, origin)
    }

    /// Checks what the file says; `origin` names it in errors.
    fn validated(file: AircraftFile, origin: &str) -> Result<Self, AircraftError> {
        let invalid = |message: String| AircraftError::Invalid {
            name: origin.to_string(),
            message,
        };
        let m = file.mass;
        let mass =
            MassProperties::symmetric(m.mass_kg, m.ixx_kgm2, m.iyy_kgm2, m.izz_kgm2, m.ixz_kgm2)
                .map_err(|e| invalid(e.to_string()))?;
        let positive = [
            ("geometry.wing_area_m2", file.geometry.wing_area_m2),
            ("geometry.span_m", file.geometry.span_m),
            ("geometry.chord_m", file.geometry.chord_m),
            ("aero.alpha_stall_deg", file.aero.alpha_stall_deg),
            ("aero.stall_sharpness", file.aero.stall_sharpness),
            ("aero.flat_plate_normal", file.aero.flat_plate_normal),
            ("propulsion.max_power_w", file.propulsion.max_power_w),
            (
                "propulsion.static_thrust_n",
                file.propulsion.static_thrust_n,
            ),
            ("propulsion.efficiency", file.propulsion.efficiency),
            (
                "propulsion.prop_diameter_m",
                file.propulsion.prop_diameter_m,
            ),
            ("propulsion.prop_rpm", file.propulsion.prop_rpm),
            ("controls.elevator_max_deg", file.controls.elevator_max_deg),
            ("controls.aileron_max_deg", file.controls.aileron_max_deg),
            ("controls.rudder_max_deg", file.controls.rudder_max_deg),
            (
                "controls.surface_rate_deg_s",
                file.controls.surface_rate_deg_s,
            ),
            (
                "controls.throttle_rate_per_s",
                file.controls.throttle_rate_per_s,
            ),
            ("speeds.trim", file.speeds.trim),
            ("speeds.loop", file.speeds.loop_),
            ("speeds.hammerhead", file.speeds.hammerhead),
            ("speeds.vertical_roll", file.speeds.vertical_roll),
            ("speeds.immelmann", file.speeds.immelmann),
            ("speeds.split_s", file.speeds.split_s),
            ("speeds.cuban_eight", file.speeds.cuban_eight),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(invalid(format!(
                    "{key} = {value} must be a positive number"
                )));
            }
        }
        let a = &file.aero;
        let coefficients = [
            a.lift_0,
            a.lift_alpha,
            a.drag_0,
            a.drag_induced,
            a.pitch_0,
            a.pitch_alpha,
            a.pitch_q,
            a.lift_elevator,
            a.pitch_elevator,
            a.side_beta,
            a.side_drag,
            a.side_rudder,
            a.roll_beta,
            a.roll_p,
            a.roll_r,
            a.roll_aileron,
            a.roll_rudder,
            a.yaw_beta,
            a.yaw_p,
            a.yaw_r,
            a.yaw_aileron,
            a.yaw_rudder,
            file.propulsion.prop_inertia_kgm2,
        ];
        if coefficients.iter().any(|c| !c.is_finite()) {
            return Err(invalid(
                "an aerodynamic coefficient is not a finite number".into(),
            ));
        }
        if file.propulsion.efficiency > 1.0 {
            return Err(invalid(format!(
                "propulsion.efficiency = {} must be at most 1",
                file.propulsion.efficiency
            )));
        }
        if file.propulsion.prop_spin.abs() != 1.0 {
            return Err(invalid(format!(
                "propulsion.prop_spin = {} must be 1 (clockwise from the cockpit) or -1",
                file.propulsion.prop_spin
            )));
        }
        let s = file.speeds;
        Ok(Self {
            name: file.name,
            title: file.title,
            mass,
            geometry: file.geometry,
            aero: file.aero,
            propulsion: file.propulsion,
            controls: file.controls,
            speeds: FigureSpeeds {
                trim: s.trim,
                loop_: s.loop_,
                hammerhead: s.hammerhead,
                vertical_roll: s.vertical_roll,
                immelmann: s.immelmann,
                split_s: s.split_s,
                cuban_eight: s.cuban_eight,
            },
        })
    }
}

fn one_line(message: &str) -> String {
    message
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && *l != "|")
        .collect::<Vec<_>>()
        .join(" ")
}
