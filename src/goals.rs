//! Exercises that check themselves: a small declarative goal format,
//! the same for the app and for embeds, evaluated against the live readout. A goal is a
//! condition on the state ("the state is in the zenith chart", "|θ| > 80°", "A_n inside the
//! unit circle", "σ within 5° of 120°"), with a prompt, an optional hint and how long it must
//! hold; conditions combine with `all`, `any` and `then` (one after the other), and goals chain
//! into a lesson, each opening when the one before is done. The format is in
//! docs/spec/interfaces.md, "Goals".
//!
//! Parsing never fails as a whole: a goal that cannot be used is a [`GoalError`] naming what is
//! wrong and the valid choices, and the other goals still work.

use serde_json::Value;

use crate::app_model::Readout;
use crate::attitude::Chart;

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

    fn named(name: &str) -> Option<Self> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|(_, q)| *q)
    }

    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, q)| *q == self)
            .map_or("?", |(n, _)| n)
    }

    /// Whether it is a name rather than a number.
    fn is_text(self) -> bool {
        matches!(self, Quantity::Chart | Quantity::Maneuver | Quantity::Phase)
    }

    /// Whether it is an angle in degrees (compared around the circle by `within`).
    fn is_angle(self) -> bool {
        matches!(
            self,
            Quantity::PsiDeg | Quantity::PhiDeg | Quantity::SigmaDeg | Quantity::DeltaDeg
        )
    }

    /// Its value in `r`, where it has one (`nadir` and `zenith` have none at their pole).
    fn number(self, r: &Readout) -> Option<f64> {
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

    fn text(self, r: &Readout) -> String {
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
fn shown(v: &Value) -> String {
    let text = v.to_string();
    crate::options::quoted(&text)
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
    let quantity = name.as_str().and_then(Quantity::named).ok_or_else(|| {
        err(format!(
            "unknown quantity {} (valid: {})",
            shown(name),
            valid_quantities()
        ))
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
            if quantity == Quantity::Chart && !Chart::ALL.iter().any(|c| c.name() == text) {
                return Err(err(format!(
                    "unknown chart '{}' (valid: euler, nadir, zenith, quaternion)",
                    crate::options::quoted(text)
                )));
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
            return Err(err(format!(
                "unknown op '{}' for {} (valid: {ops})",
                crate::options::quoted(op),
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

/// A lesson: goals, each opening when the one before it is done (unless `chained` is false),
/// and how far the student has come.
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    /// Its name in the Lessons panel ("Exercises" for a page's own).
    pub title: String,
    pub goals: Vec<Goal>,
    pub chained: bool,
    progress: Vec<Progress>,
}

/// The app's own lessons (assets/lessons/), in the order the Lessons panel offers them: each
/// one's id (its file's name, what the `lesson=` option names) and its JSON.
pub const BUILTIN_LESSONS: [(&str, &str); 3] = [
    (
        "sphere-and-symbol",
        include_str!("../assets/lessons/sphere-and-symbol.json"),
    ),
    (
        "vertical-breaks-euler",
        include_str!("../assets/lessons/vertical-breaks-euler.json"),
    ),
    (
        "hammerhead-switching",
        include_str!("../assets/lessons/hammerhead-switching.json"),
    ),
];

/// [`BUILTIN_LESSONS`], read.
pub fn builtin_lessons() -> Vec<Lesson> {
    BUILTIN_LESSONS
        .iter()
        .map(|(_, text)| Lesson::parse(text).0)
        .collect()
}

/// Where the built-in lesson `id` is in [`BUILTIN_LESSONS`].
pub fn builtin_lesson_index(id: &str) -> Option<usize> {
    BUILTIN_LESSONS.iter().position(|(name, _)| *name == id)
}

/// One goal's progress.
#[derive(Debug, Clone, Default, PartialEq)]
struct Progress {
    held_s: f64,
    /// The condition held at the last check (the hold is running).
    holding: bool,
    done: bool,
    /// Each `then`'s step reached, in the order they are met walking the condition.
    stages: Vec<usize>,
}

/// How deep serde_json reads nested JSON before it refuses (its recursion limit), which bounds
/// the stack a page's goals can take.
pub const MAX_JSON_DEPTH: usize = 128;

impl Lesson {
    /// A lesson from JSON text: a list of goals, or `{"title", "goals": [...], "chained": bool}`. The
    /// goals that can be used are kept; each one that cannot is an error in the list (the
    /// others still work). Text that is no JSON at all is one error and no goals.
    pub fn parse(text: &str) -> (Self, Vec<GoalError>) {
        let mut errors = Vec::new();
        let empty = |errors| (Self::new(Vec::new(), true), errors);
        let value: Value = match serde_json::from_str(text) {
            Ok(v) => v,
            Err(e) if e.to_string().starts_with("recursion limit exceeded") => {
                return empty(vec![GoalError {
                    place: "goals".into(),
                    message: format!(
                        "JSON nested more than {MAX_JSON_DEPTH} deep ({e}); goals nest a few levels"
                    ),
                }]);
            }
            Err(e) => {
                return empty(vec![GoalError {
                    place: "goals".into(),
                    message: format!(
                        "not JSON ({e}): a list of goals, e.g. [{{\"prompt\": \"…\", \"when\": {{\"quantity\": \"chart\", \"op\": \"is\", \"value\": \"zenith\"}}}}]"
                    ),
                }]);
            }
        };
        let mut title = "Exercises".to_string();
        let (list, chained) = match &value {
            Value::Array(list) => (list.clone(), true),
            Value::Object(o) if o.contains_key("goals") => {
                if let Some(t) = o.get("title").and_then(Value::as_str) {
                    title = t.to_string();
                }
                (
                    o.get("goals")
                        .and_then(Value::as_array)
                        .cloned()
                        .unwrap_or_default(),
                    o.get("chained").and_then(Value::as_bool).unwrap_or(true),
                )
            }
            other => {
                return empty(vec![GoalError {
                    place: "goals".into(),
                    message: format!("{} is not a list of goals", shown(other)),
                }]);
            }
        };
        if list.len() > MAX_GOALS {
            errors.push(GoalError {
                place: "goals".into(),
                message: format!("{} goals; the first {MAX_GOALS} are used", list.len()),
            });
        }
        let goals = list
            .iter()
            .take(MAX_GOALS)
            .enumerate()
            .filter_map(|(i, g)| Goal::from_json(g, i).map_err(|e| errors.push(e)).ok())
            .collect();
        let mut lesson = Self::new(goals, chained);
        lesson.title = title;
        (lesson, errors)
    }

    pub fn new(goals: Vec<Goal>, chained: bool) -> Self {
        let progress = vec![Progress::default(); goals.len()];
        Self {
            title: "Exercises".into(),
            goals,
            chained,
            progress,
        }
    }

    /// Whether goal `i` is done.
    pub fn is_done(&self, i: usize) -> bool {
        self.progress.get(i).is_some_and(|p| p.done)
    }

    /// Whether goal `i` is open (chained: every goal before it is done).
    pub fn is_open(&self, i: usize) -> bool {
        i < self.goals.len() && (!self.chained || (0..i).all(|k| self.is_done(k)))
    }

    /// Seconds goal `i`'s condition has held so far.
    pub fn held_s(&self, i: usize) -> f64 {
        self.progress.get(i).map_or(0.0, |p| p.held_s)
    }

    /// Whether a goal's condition holds and its hold is still running: the app must keep
    /// drawing frames (even paused) to finish it.
    pub fn holding(&self) -> bool {
        self.progress.iter().any(|p| p.holding && !p.done)
    }

    /// How many goals are done.
    pub fn done_count(&self) -> usize {
        self.progress.iter().filter(|p| p.done).count()
    }

    /// The first open goal not yet done: the one the student works on.
    pub fn current(&self) -> Option<usize> {
        (0..self.goals.len()).find(|&i| self.is_open(i) && !self.is_done(i))
    }

    /// Starts every goal again.
    pub fn restart(&mut self) {
        self.progress = vec![Progress::default(); self.goals.len()];
    }

    /// One frame of `dt` s at state `r`: the open goals not yet done are checked; returns the
    /// indices of the goals done now.
    pub fn update(&mut self, r: &Readout, dt: f64) -> Vec<usize> {
        let dt = if dt.is_finite() { dt.max(0.0) } else { 0.0 };
        let mut done = Vec::new();
        for i in 0..self.goals.len() {
            if !self.is_open(i) || self.is_done(i) {
                continue;
            }
            let goal = &self.goals[i];
            let progress = &mut self.progress[i];
            let mut slot = 0;
            progress.holding = holds(&goal.when, r, &mut progress.stages, &mut slot);
            if progress.holding {
                progress.held_s += dt;
                if progress.held_s >= goal.hold_s {
                    progress.done = true;
                    done.push(i);
                }
            } else {
                progress.held_s = 0.0;
            }
        }
        done
    }
}

/// Whether `c` holds at `r`; `stages` keeps each `then`'s step, `slot` walks them.
fn holds(c: &Condition, r: &Readout, stages: &mut Vec<usize>, slot: &mut usize) -> bool {
    match c {
        Condition::Compare { quantity, test } => compare(*quantity, test, r),
        // Every part is walked, not just up to the first that decides: a `then` inside keeps
        // its stage (and its slot) only if it is checked every frame.
        Condition::All(parts) => {
            let results: Vec<bool> = parts.iter().map(|p| holds(p, r, stages, slot)).collect();
            results.iter().all(|b| *b)
        }
        Condition::Any(parts) => {
            let results: Vec<bool> = parts.iter().map(|p| holds(p, r, stages, slot)).collect();
            results.iter().any(|b| *b)
        }
        Condition::Then(parts) => {
            let me = *slot;
            *slot += 1;
            if stages.len() <= me {
                stages.resize(me + 1, 0);
            }
            // Every step is walked (its nested thens keep their slots); the stage moves on
            // while the current step holds.
            let results: Vec<bool> = parts.iter().map(|p| holds(p, r, stages, slot)).collect();
            let last = parts.len() - 1;
            while stages[me] < last && results[stages[me]] {
                stages[me] += 1;
            }
            stages[me] == last && results[last]
        }
    }
}

fn compare(quantity: Quantity, test: &Test, r: &Readout) -> bool {
    match test {
        Test::Is(name) => quantity.text(r) == *name,
        Test::IsNot(name) => quantity.text(r) != *name,
        _ => {
            let Some(v) = quantity.number(r) else {
                return false;
            };
            match *test {
                Test::Less(x) => v < x,
                Test::AtMost(x) => v <= x,
                Test::Greater(x) => v > x,
                Test::AtLeast(x) => v >= x,
                Test::Within { value, tolerance } => {
                    let d = if quantity.is_angle() {
                        angle_between(v, value)
                    } else {
                        (v - value).abs()
                    };
                    d <= tolerance
                }
                Test::Is(_) | Test::IsNot(_) => false,
            }
        }
    }
}

/// The angle between two angles in degrees, 0…180.
fn angle_between(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app_model::AppModel;
    use crate::attitude::Euler;
    use crate::options::AppOptions;
    use proptest::prelude::*;

    fn readout_at(psi: f64, theta: f64, phi: f64) -> Readout {
        let (mut model, _) = AppModel::new(&AppOptions::default());
        model.set_attitude(Euler::from_degrees(psi, theta, phi));
        model.readout()
    }

    fn lesson(text: &str) -> Lesson {
        let (lesson, errors) = Lesson::parse(text);
        assert!(errors.is_empty(), "{errors:?}");
        lesson
    }

    #[test]
    fn the_issues_examples_read_and_hold_where_they_should() {
        let l = lesson(
            r#"[
            {"prompt": "Fly into the zenith chart", "when": {"quantity": "chart", "op": "is", "value": "zenith"}},
            {"prompt": "Nose more than 80° up or down", "when": {"quantity": "abs_theta_deg", "op": ">", "value": 80}},
            {"prompt": "Put A_n inside the unit circle", "when": {"quantity": "an_radius", "op": "<", "value": 1}},
            {"prompt": "σ within 5° of 120°", "when": {"quantity": "sigma_deg", "op": "within", "value": 120, "tolerance": 5}},
            {"prompt": "Through the vertical, losing under 2 digits", "when": {"all": [
                {"quantity": "abs_theta_deg", "op": ">", "value": 89.5},
                {"quantity": "chart_digits_lost", "op": "<", "value": 2}]}}
        ]"#,
        );
        let up = readout_at(10.0, 89.9, 0.0);
        let [zenith, steep, an, sigma, through] = [0, 1, 2, 3, 4].map(|i| {
            let mut slot = 0;
            holds(&l.goals[i].when, &up, &mut Vec::new(), &mut slot)
        });
        assert!(zenith && steep && through, "{up:?}");
        assert!(!an, "nose up: A_n is outside the unit circle");
        assert!(!sigma, "σ = ψ + φ = 10°");
        // Nose down 30°, ψ + φ = 120°: A_n inside, σ = 120°.
        let down = readout_at(100.0, -30.0, 20.0);
        let mut slot = 0;
        assert!(holds(&l.goals[2].when, &down, &mut Vec::new(), &mut slot));
        let mut slot = 0;
        assert!(
            holds(&l.goals[3].when, &down, &mut Vec::new(), &mut slot),
            "{down:?}"
        );
    }

    #[test]
    fn a_chained_lesson_opens_each_goal_after_the_last_and_holds_for_its_time() {
        let mut l = lesson(
            r#"[
            {"id": "up", "prompt": "Nose 60° up", "when": {"quantity": "theta_deg", "op": ">=", "value": 60}, "hold_s": 1},
            {"id": "level", "prompt": "Level again", "when": {"quantity": "abs_theta_deg", "op": "<", "value": 5}}
        ]"#,
        );
        let level = readout_at(0.0, 0.0, 0.0);
        let up = readout_at(0.0, 70.0, 0.0);
        assert!(
            l.update(&level, 0.1).is_empty(),
            "the second is not open yet"
        );
        assert!(!l.is_done(1));
        assert!(l.update(&up, 0.6).is_empty(), "held 0.6 s of 1");
        assert!(l.update(&level, 0.1).is_empty());
        assert_eq!(l.held_s(0), 0.0, "let go: the hold starts again");
        l.update(&up, 0.6);
        assert_eq!(l.update(&up, 0.6), vec![0]);
        assert!(l.is_open(1));
        assert_eq!(l.update(&level, 0.0), vec![1]);
        l.restart();
        assert!(!l.is_done(0) && !l.is_open(1));
    }

    #[test]
    fn then_waits_for_its_steps_in_order() {
        let mut l = lesson(
            r#"[{"prompt": "Reach θ = 89.9°, then come back below 45°", "when": {"then": [
                {"quantity": "theta_deg", "op": ">=", "value": 89.9},
                {"quantity": "theta_deg", "op": "<", "value": 45}]}}]"#,
        );
        let level = readout_at(0.0, 0.0, 0.0);
        assert!(l.update(&level, 0.1).is_empty(), "below 45° but not yet up");
        l.update(&readout_at(0.0, 89.95, 0.0), 0.1);
        assert_eq!(l.update(&level, 0.1), vec![0]);
    }

    #[test]
    fn bad_goals_are_named_and_the_others_still_work() {
        let (l, errors) = Lesson::parse(
            r#"[
            {"prompt": "ok", "when": {"quantity": "chart", "op": "is", "value": "nadir"}},
            {"prompt": "x", "when": {"quantity": "gamma", "op": ">", "value": 1}},
            {"prompt": "x", "when": {"quantity": "theta_deg", "op": "~", "value": 1}},
            {"prompt": "x", "when": {"quantity": "sigma_deg", "op": "within", "value": 1, "tolerance": 400}},
            {"prompt": "x", "when": {"quantity": "chart", "op": "is", "value": "polar"}},
            {"prompt": "x", "when": {"quantity": "theta_deg", "op": ">", "value": 1}, "hold_s": 99},
            {"when": {"quantity": "t", "op": ">", "value": 1}}
        ]"#,
        );
        assert_eq!(l.goals.len(), 1);
        let text: Vec<String> = errors.iter().map(ToString::to_string).collect();
        assert_eq!(text.len(), 6, "{text:#?}");
        assert!(
            text[0].starts_with("goal 2, when: unknown quantity \"gamma\" (valid: chart, maneuver"),
            "{}",
            text[0]
        );
        assert_eq!(
            text[1],
            "goal 3, when: unknown op '~' for theta_deg (valid: <, <=, >, >=, within)"
        );
        assert_eq!(
            text[2],
            "goal 4, when: within needs a tolerance above 0 and at most 180°, got 400"
        );
        assert_eq!(
            text[3],
            "goal 5, when: unknown chart 'polar' (valid: euler, nadir, zenith, quaternion)"
        );
        assert_eq!(
            text[4],
            "goal 6: hold_s 99 is out of range (valid: 0 to 60 s)"
        );
        assert_eq!(
            text[5],
            "goal 7: needs a prompt: the text the student reads"
        );
        let (none, errors) = Lesson::parse("[{prompt: 1");
        assert!(none.goals.is_empty());
        assert!(
            errors[0].to_string().starts_with("goals: not JSON ("),
            "{}",
            errors[0]
        );
    }

    #[test]
    fn the_builtin_lessons_read_whole() {
        for (id, text) in BUILTIN_LESSONS {
            assert_eq!(
                builtin_lesson_index(id).map(|i| BUILTIN_LESSONS[i].0),
                Some(id)
            );
            let (l, errors) = Lesson::parse(text);
            assert!(errors.is_empty(), "{errors:?}");
            assert!((3..=6).contains(&l.goals.len()) && l.title != "Exercises");
        }
        assert_eq!(builtin_lessons().len(), 3);
    }

    proptest! {
        #[test]
        fn within_an_angle_is_the_same_a_turn_away(v in -720.0f64..720.0, c in -180.0f64..180.0, tol in 0.1f64..180.0, k in -3i32..3) {
            let a = angle_between(v, c);
            let b = angle_between(v + 360.0 * f64::from(k), c);
            prop_assert!((a - b).abs() < 1e-9);
            prop_assert!((0.0..=180.0).contains(&a));
            prop_assert_eq!(angle_between(v, c) <= tol, angle_between(c, v) <= tol);
        }

        #[test]
        fn less_and_at_least_are_complements(theta in -89.0f64..89.0, x in -90.0f64..90.0) {
            let r = readout_at(0.0, theta, 0.0);
            let q = Quantity::ThetaDeg;
            prop_assert_ne!(compare(q, &Test::Less(x), &r), compare(q, &Test::AtLeast(x), &r));
            prop_assert_ne!(compare(q, &Test::Greater(x), &r), compare(q, &Test::AtMost(x), &r));
        }

        #[test]
        fn a_goal_is_never_done_before_its_hold(hold in 0.05f64..5.0, frames in 1usize..50) {
            let mut l = Lesson::new(vec![Goal {
                id: "g".into(), prompt: "p".into(), hint: None,
                when: Condition::Compare { quantity: Quantity::T, test: Test::AtLeast(0.0) },
                hold_s: hold,
            }], true);
            let r = readout_at(0.0, 0.0, 0.0);
            let dt = 0.02;
            let mut done_at = None;
            for f in 0..frames {
                if !l.update(&r, dt).is_empty() {
                    done_at = Some(f);
                }
            }
            if let Some(f) = done_at {
                prop_assert!((f + 1) as f64 * dt >= hold - 1e-9);
            } else {
                prop_assert!((frames as f64) * dt < hold + 1e-9);
            }
        }
    }
}
