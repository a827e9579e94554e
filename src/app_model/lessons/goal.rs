//! The goal format: a condition on the readout ("the state is in the zenith chart", "|θ| > 80°",
//! "A_n inside the unit circle", "σ within 5° of 120°"), with a prompt, an optional hint and how
//! long it must hold; conditions combine with `all`, `any` and `then` (one after the other). It
//! is read from JSON with a [`GoalError`] naming what is wrong in each goal that cannot be
//! used. The format is in docs/spec/interfaces.md, "Goals".

use serde_json::Value;

use crate::app_model::Readout;
use crate::attitude::Chart;
use crate::named_enum::UnknownName;

/// The longest a goal may ask to be held, s.
pub const MAX_HOLD_S: f64 = 60.0;
/// The most goals one lesson takes.
pub const MAX_GOALS: usize = 50;
/// The deepest `all`/`any`/`then` nesting.
const MAX_DEPTH: usize = 8;

/// What a condition reads off the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The chart the state is held in (a name).
    Chart,
    /// The figure flown ("none" when flying by hand).
    Maneuver,
    /// The autopilot's phase, or "manual".
    Phase,
    PsiDeg,
    ThetaDeg,
    /// |θ|.
    AbsThetaDeg,
    PhiDeg,
    LambdaN,
    MuN,
    SigmaDeg,
    /// |A_n| on p_n: below 1 the nose is below the horizon.
    AnRadius,
    LambdaZ,
    MuZ,
    DeltaDeg,
    /// |A_z| on p_z: below 1 the nose is above the horizon.
    AzRadius,
    /// The Euler chart's digits lost here.
    DigitsLost,
    NadirDigitsLost,
    ZenithDigitsLost,
    /// The digits lost by the chart that holds the state.
    ChartDigitsLost,
    AltitudeM,
    Airspeed,
    T,
}

impl Quantity {
    /// Every quantity, by its name, in the order the messages list them.
    pub const ALL: [(&'static str, Quantity); 22] = [
        ("chart", Quantity::Chart),
        ("maneuver", Quantity::Maneuver),
        ("phase", Quantity::Phase),
        ("psi_deg", Quantity::PsiDeg),
        ("theta_deg", Quantity::ThetaDeg),
        ("abs_theta_deg", Quantity::AbsThetaDeg),
        ("phi_deg", Quantity::PhiDeg),
        ("lambda_n", Quantity::LambdaN),
        ("mu_n", Quantity::MuN),
        ("sigma_deg", Quantity::SigmaDeg),
        ("an_radius", Quantity::AnRadius),
        ("lambda_z", Quantity::LambdaZ),
        ("mu_z", Quantity::MuZ),
        ("delta_deg", Quantity::DeltaDeg),
        ("az_radius", Quantity::AzRadius),
        ("digits_lost", Quantity::DigitsLost),
        ("nadir_digits_lost", Quantity::NadirDigitsLost),
        ("zenith_digits_lost", Quantity::ZenithDigitsLost),
        ("chart_digits_lost", Quantity::ChartDigitsLost),
        ("altitude_m", Quantity::AltitudeM),
        ("airspeed", Quantity::Airspeed),
        ("t", Quantity::T),
    ];

    pub(super) fn named(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|(_, q)| *q)
    }

    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, q)| *q == self)
            .map_or("?", |(n, _)| n)
    }

    /// Whether it is a name rather than a number.
    pub(super) fn is_text(self) -> bool {
        matches!(self, Quantity::Chart | Quantity::Maneuver | Quantity::Phase)
    }

    /// Whether it is an angle in degrees (compared around the circle by `within`).
    pub(super) fn is_angle(self) -> bool {
        matches!(
            self,
            Quantity::PsiDeg | Quantity::PhiDeg | Quantity::SigmaDeg | Quantity::DeltaDeg
        )
    }

    /// Its value in `r`, where it has one (`nadir` and `zenith` have none at their pole).
    pub(super) fn number(self, r: &Readout) -> Option<f64> {
        let nadir = |i: usize| r.nadir.map(|n| n[i]);
        let zenith = |i: usize| r.zenith.map(|z| z[i]);
        match self {
            Quantity::PsiDeg => Some(r.euler_deg[0]),
            Quantity::ThetaDeg => Some(r.euler_deg[1]),
            Quantity::AbsThetaDeg => Some(r.euler_deg[1].abs()),
            Quantity::PhiDeg => Some(r.euler_deg[2]),
            Quantity::LambdaN => nadir(0),
            Quantity::MuN => nadir(1),
            Quantity::SigmaDeg => nadir(2),
            Quantity::AnRadius => r.nadir.map(|n| n[0].hypot(n[1])),
            Quantity::LambdaZ => zenith(0),
            Quantity::MuZ => zenith(1),
            Quantity::DeltaDeg => zenith(2),
            Quantity::AzRadius => r.zenith.map(|z| z[0].hypot(z[1])),
            Quantity::DigitsLost => Some(r.digits_lost),
            Quantity::NadirDigitsLost => r.nadir_digits_lost,
            Quantity::ZenithDigitsLost => r.zenith_digits_lost,
            Quantity::ChartDigitsLost => match r.chart {
                Chart::Euler => Some(r.digits_lost),
                Chart::Nadir => r.nadir_digits_lost,
                Chart::Zenith => r.zenith_digits_lost,
                Chart::Quaternion => Some(0.0),
            },
            Quantity::AltitudeM => Some(r.altitude),
            Quantity::Airspeed => Some(r.airspeed),
            Quantity::T => Some(r.t),
            Quantity::Chart | Quantity::Maneuver | Quantity::Phase => None,
        }
        .filter(|v| v.is_finite())
    }

    pub(super) fn text(self, r: &Readout) -> String {
        match self {
            Quantity::Chart => r.chart.name().to_string(),
            Quantity::Maneuver => r.maneuver.map_or("none", |f| f.name()).to_string(),
            Quantity::Phase => r.phase.to_string(),
            _ => String::new(),
        }
    }
}

/// How a value is compared.
#[derive(Debug, Clone, PartialEq)]
pub enum Test {
    /// A name equals (`is`) or differs (`is_not`).
    Is(String),
    IsNot(String),
    Less(f64),
    AtMost(f64),
    Greater(f64),
    AtLeast(f64),
    /// Within `tolerance` of `value` (around the circle for angles).
    Within {
        value: f64,
        tolerance: f64,
    },
}

/// A condition on the state.
#[derive(Debug, Clone, PartialEq)]
pub enum Condition {
    Compare {
        quantity: Quantity,
        test: Test,
    },
    All(Vec<Condition>),
    Any(Vec<Condition>),
    /// Each in turn: the condition holds once the last holds after the ones before it have,
    /// in order.
    Then(Vec<Condition>),
}

/// One exercise.
#[derive(Debug, Clone, PartialEq)]
pub struct Goal {
    /// Its name in events ("goal 3" unless given).
    pub id: String,
    pub prompt: String,
    pub hint: Option<String>,
    pub when: Condition,
    /// How long the condition must hold, s.
    pub hold_s: f64,
}

/// A goal that cannot be used, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{place}: {message}")]
pub struct GoalError {
    /// Which goal, and where in it (`goal 2, when.all[1]`).
    pub place: String,
    pub message: String,
}

/// The word for a value in a message.
pub(super) fn shown(v: &Value) -> String {
    let text = v.to_string();
    crate::quoted::quoted(&text)
}

const OPS_TEXT: &str = "is, is_not";
const OPS_NUMBER: &str = "<, <=, >, >=, within";

fn condition(v: &Value, place: &str, depth: usize) -> Result<Condition, GoalError> {
    let err = |message: String| GoalError {
        place: place.to_string(),
        message,
    };
    let Some(object) = v.as_object() else {
        return Err(err(format!(
            "{} is not a condition (an object with quantity, op and value, or all, any or then)",
            shown(v)
        )));
    };
    for (key, kind) in [("all", 0), ("any", 1), ("then", 2)] {
        if let Some(list) = object.get(key) {
            if depth >= MAX_DEPTH {
                return Err(err(format!("nested deeper than {MAX_DEPTH}")));
            }
            let Some(items) = list.as_array().filter(|a| !a.is_empty()) else {
                return Err(err(format!(
                    "{key} needs a list of conditions, got {}",
                    shown(list)
                )));
            };
            let parts = items
                .iter()
                .enumerate()
                .map(|(i, c)| condition(c, &format!("{place}.{key}[{i}]"), depth + 1))
                .collect::<Result<Vec<_>, _>>()?;
            return Ok(match kind {
                0 => Condition::All(parts),
                1 => Condition::Any(parts),
                _ => Condition::Then(parts),
            });
        }
    }
    let valid_quantities = || {
        Quantity::ALL
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(", ")
    };
    let name = object.get("quantity").ok_or_else(|| {
        err(format!(
            "needs a quantity (valid: {}), or all, any or then",
            valid_quantities()
        ))
    })?;
    let quantity = name
        .as_str()
        .and_then(Quantity::named)
        .ok_or_else(|| match name {
            Value::String(text) => {
                err(
                    UnknownName::new("quantity", text, Quantity::ALL.iter().map(|(n, _)| *n))
                        .to_string(),
                )
            }
            other => err(format!(
                "the quantity is a name, not {} (valid: {})",
                shown(other),
                valid_quantities()
            )),
        })?;
    let op = object.get("op").and_then(Value::as_str).unwrap_or("");
    let value = object.get("value");
    let ops = if quantity.is_text() {
        OPS_TEXT
    } else {
        OPS_NUMBER
    };
    let number = |what: &str| -> Result<f64, GoalError> {
        value
            .and_then(Value::as_f64)
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                err(format!(
                    "{} {what} needs a finite number value, got {}",
                    quantity.name(),
                    value.map_or("none".into(), shown)
                ))
            })
    };
    let test = match (quantity.is_text(), op) {
        (true, "is" | "is_not") => {
            let text = value.and_then(Value::as_str).ok_or_else(|| {
                err(format!(
                    "{} {op} needs a name, got {}",
                    quantity.name(),
                    value.map_or("none".into(), shown)
                ))
            })?;
            if quantity == Quantity::Chart
                && let Err(e) = text.parse::<Chart>()
            {
                return Err(err(e.to_string()));
            }
            if op == "is" {
                Test::Is(text.to_string())
            } else {
                Test::IsNot(text.to_string())
            }
        }
        (false, "<") => Test::Less(number("<")?),
        (false, "<=") => Test::AtMost(number("<=")?),
        (false, ">") => Test::Greater(number(">")?),
        (false, ">=") => Test::AtLeast(number(">=")?),
        (false, "within") => {
            let value = number("within")?;
            let tolerance = object.get("tolerance").and_then(Value::as_f64);
            let limit = if quantity.is_angle() {
                180.0
            } else {
                f64::INFINITY
            };
            match tolerance {
                Some(t) if t > 0.0 && t <= limit => Test::Within {
                    value,
                    tolerance: t,
                },
                _ => {
                    return Err(err(format!(
                        "within needs a tolerance above 0{}, got {}",
                        if quantity.is_angle() {
                            " and at most 180°"
                        } else {
                            ""
                        },
                        object.get("tolerance").map_or("none".into(), shown)
                    )));
                }
            }
        }
        _ => {
            let valid = ops.split(", ");
            return Err(err(format!(
                "{} for {}",
                UnknownName::new("op", op, valid),
                quantity.name()
            )));
        }
    };
    Ok(Condition::Compare { quantity, test })
}

impl Goal {
    /// One goal from its JSON, the `index`-th of its lesson (for "goal 3" in messages).
    pub fn from_json(v: &Value, index: usize) -> Result<Self, GoalError> {
        let place = format!("goal {}", index + 1);
        let err = |message: String| GoalError {
            place: place.clone(),
            message,
        };
        let Some(object) = v.as_object() else {
            return Err(err(format!(
                "{} is not a goal (an object with prompt and when)",
                shown(v)
            )));
        };
        let prompt = object
            .get("prompt")
            .and_then(Value::as_str)
            .filter(|p| !p.trim().is_empty())
            .ok_or_else(|| err("needs a prompt: the text the student reads".into()))?;
        let when = object
            .get("when")
            .ok_or_else(|| err("needs a when: the condition that completes it".into()))?;
        let hold_s = match object.get("hold_s") {
            None => 0.0,
            Some(h) => h
                .as_f64()
                .filter(|h| (0.0..=MAX_HOLD_S).contains(h))
                .ok_or_else(|| {
                    err(format!(
                        "hold_s {} is out of range (valid: 0 to {MAX_HOLD_S} s)",
                        shown(h)
                    ))
                })?,
        };
        Ok(Self {
            id: object
                .get("id")
                .and_then(Value::as_str)
                .map_or_else(|| format!("goal {}", index + 1), str::to_string),
            prompt: prompt.to_string(),
            hint: object
                .get("hint")
                .and_then(Value::as_str)
                .map(str::to_string),
            when: condition(when, &format!("{place}, when"), 0)?,
            hold_s,
        })
    }
}
