//! A lesson: goals chained, each opening when the one before it is done, and how far the
//! student has come; read from JSON, where a goal that cannot be used is named and the others
//! still work.

use serde_json::Value;

use super::check::holds;
use super::goal::{Goal, GoalError, MAX_GOALS, shown};
use crate::app_model::Readout;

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
