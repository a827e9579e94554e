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
    /// No built-in aircraft has this name.
    #[error(transparent)]
    Unknown(crate::named_enum::UnknownName),
    /// An aircraft file could not be read.
    #[error("cannot read aircraft file '{path}': {message}")]
    Read {
        /// The file.
        path: String,
        /// Why it could not be read.
        message: String,
    },
    /// An aircraft file was read, but a number in it is missing, not a number or out of range.
    #[error("aircraft '{name}': {message}")]
    Invalid {
        /// The aircraft's name.
        name: String,
        /// What is wrong, and where.
        message: String,
    },
}

/// The names of the built-in aircraft (`assets/aircraft/*.toml`), in the order menus list them.
pub fn builtin_names() -> Vec<&'static str> {
    BUILTIN.iter().map(|(name, _)| *name).collect()
}

/// `name` is no built-in aircraft.
fn unknown(name: &str) -> AircraftError {
    AircraftError::Unknown(crate::named_enum::UnknownName::new(
        "aircraft",
        name,
        builtin_names(),
    ))
}

/// The wing, as the coefficients are referred to.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Reference wing area S, m².
    pub wing_area_m2: f64,
    /// Span b, m.
    pub span_m: f64,
    /// Mean aerodynamic chord c, m.
    pub chord_m: f64,
}

/// Aerodynamic coefficients, per radian, in the conventions of Beard & McLain (positive δe
/// trailing edge down, positive δa rolls right, positive δr trailing edge left).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroCoefficients {
    /// C_L0: lift at zero angle of attack.
    pub lift_0: f64,
    /// C_Lα: lift slope of the linear region.
    pub lift_alpha: f64,
    /// α0 of the stall blend (B&M eq. 4.10): where the linear model gives way to the flat plate, degrees.
    pub alpha_stall_deg: f64,
    /// M of the stall blend: how quickly it gives way.
    pub stall_sharpness: f64,
    /// C_D0: parasite drag.
    pub drag_0: f64,
    /// Induced-drag factor, 1/(π e AR): C_D grows by it times C_L².
    pub drag_induced: f64,
    /// Normal-force coefficient of the flat plate at α = 90°.
    pub flat_plate_normal: f64,
    /// C_m0: pitching moment at zero angle of attack.
    pub pitch_0: f64,
    /// C_mα: pitch stiffness.
    pub pitch_alpha: f64,
    /// C_mq: pitch damping.
    pub pitch_q: f64,
    /// C_Lδe: lift from the elevator.
    pub lift_elevator: f64,
    /// C_mδe: pitching moment from the elevator (in the slipstream).
    pub pitch_elevator: f64,
    /// C_Yβ: side force from sideslip.
    pub side_beta: f64,
    /// Drag at β = 90° on the wing area: C_D grows by it times sin²β.
    pub side_drag: f64,
    /// C_Yδr: side force from the rudder.
    pub side_rudder: f64,
    /// C_lβ: dihedral effect.
    pub roll_beta: f64,
    /// C_lp: roll damping.
    pub roll_p: f64,
    /// C_lr: roll from yaw rate.
    pub roll_r: f64,
    /// C_lδa: roll from the ailerons.
    pub roll_aileron: f64,
    /// C_lδr: roll from the rudder.
    pub roll_rudder: f64,
    /// C_nβ: weathercock stability.
    pub yaw_beta: f64,
    /// C_np: yaw from roll rate.
    pub yaw_p: f64,
    /// C_nr: yaw damping.
    pub yaw_r: f64,
    /// C_nδa: adverse yaw of the ailerons.
    pub yaw_aileron: f64,
    /// C_nδr: yaw from the rudder (in the slipstream).
    pub yaw_rudder: f64,
}

/// The engine and propeller: thrust T = δt·ηP/√(u² + V0²) with V0 = ηP/T_static, and the propeller's torque and angular momentum.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PropulsionData {
    /// Shaft power at full throttle P, W.
    pub max_power_w: f64,
    /// Thrust at full throttle and zero airspeed, N.
    pub static_thrust_n: f64,
    /// Propulsive efficiency η in fast flight.
    pub efficiency: f64,
    /// Propeller diameter, m (the slipstream's disc).
    pub prop_diameter_m: f64,
    /// Propeller moment of inertia about its shaft, kg·m².
    pub prop_inertia_kgm2: f64,
    /// Propeller speed, revolutions a minute (constant).
    pub prop_rpm: f64,
    /// +1 clockwise seen from the cockpit, −1 the other way: the sign of its torque and gyroscopic moments.
    pub prop_spin: f64,
}

/// How far and how fast the surfaces and the throttle move.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlLimits {
    /// Elevator travel each way, degrees.
    pub elevator_max_deg: f64,
    /// Aileron travel each way, degrees.
    pub aileron_max_deg: f64,
    /// Rudder travel each way, degrees.
    pub rudder_max_deg: f64,
    /// Fastest surface motion, degrees a second.
    pub surface_rate_deg_s: f64,
    /// Fastest throttle motion, full range a second.
    pub throttle_rate_per_s: f64,
}

/// Entry speeds of the figures, m/s.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureSpeeds {
    /// The speed of trimmed level flight at the start.
    pub trim: f64,
    /// Loop.
    pub loop_: f64,
    /// Hammerhead.
    pub hammerhead: f64,
    /// Vertical roll.
    pub vertical_roll: f64,
    /// Immelmann turn.
    pub immelmann: f64,
    /// Split-S.
    pub split_s: f64,
    /// Cuban eight.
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
    /// The name users type (`extra300`).
    pub name: String,
    /// The name shown (`Extra 300L (aerobatic monoplane)`).
    pub title: String,
    /// Mass and inertia.
    pub mass: MassProperties,
    /// The wing.
    pub geometry: Geometry,
    /// The aerodynamic coefficients.
    pub aero: AeroCoefficients,
    /// Engine and propeller.
    pub propulsion: PropulsionData,
    /// Surface and throttle limits.
    pub controls: ControlLimits,
    /// Entry speeds of the figures.
    pub speeds: FigureSpeeds,
}

impl Aircraft {
    /// One of the aircraft shipped with the program, by name.
    pub fn builtin(name: &str) -> Result<Self, AircraftError> {
        let (_, json) = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| unknown(name))?;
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
            return Err(unknown(name_or_path));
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
        // A byte-order mark (as some Windows editors write) is not part of the text.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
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
                    "{key} = {} must be a positive number",
                    crate::number_text::Shown(value)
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
                crate::number_text::Shown(file.propulsion.efficiency)
            )));
        }
        if file.propulsion.prop_spin.abs() != 1.0 {
            return Err(invalid(format!(
                "propulsion.prop_spin = {} must be 1 (clockwise from the cockpit) or -1",
                crate::number_text::Shown(file.propulsion.prop_spin)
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
