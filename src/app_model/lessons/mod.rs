//! Exercises that check themselves: a small declarative goal format, the same for the app and
//! for embeds, checked against the readout every frame (`goal.rs`, `check.rs`), goals chained into
//! lessons with their progress (`lesson.rs`), the app's own lessons (`builtin.rs`), and here the
//! lessons an app instance offers, the one followed and the goals done, which [`AppModel`]
//! owns and advances with its flight.
//!
//! Parsing never fails as a whole: a goal that cannot be used is a [`GoalError`] naming what is
//! wrong and the valid choices, and the other goals still work.
//!
//! [`AppModel`]: crate::app_model::AppModel

mod builtin;
mod check;
mod goal;
mod lesson;

pub use builtin::{BUILTIN_LESSONS, builtin_lesson_index, builtin_lessons};
pub use goal::{Condition, Goal, GoalError, MAX_GOALS, MAX_HOLD_S, Quantity, Test};
pub use lesson::{Lesson, MAX_JSON_DEPTH};

use crate::app_model::Readout;
use crate::named_enum::UnknownName;
use crate::notice::Notice;

/// A goal done: what the page's `'goal'` event says.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalDone {
    /// The title of its lesson.
    pub lesson: String,
    /// Its place in the lesson, from 0.
    pub index: usize,
    pub id: String,
    pub prompt: String,
}

/// The lessons an app instance offers (a page's own exercises first, when it gave some, then
/// the built-in ones), the one followed, and the goals done since they were last taken.
#[derive(Debug, Clone, PartialEq)]
pub struct Lessons {
    list: Vec<Lesson>,
    followed: Option<usize>,
    done: Vec<GoalDone>,
}

impl Default for Lessons {
    fn default() -> Self {
        Self {
            list: builtin_lessons(),
            followed: None,
            done: Vec::new(),
        }
    }
}

impl Lessons {
    /// Every lesson offered, in the Lessons panel's order.
    pub fn list(&self) -> &[Lesson] {
        &self.list
    }

    /// The index of the lesson followed, if any.
    pub fn followed(&self) -> Option<usize> {
        self.followed
    }

    /// The lesson followed, if any.
    pub fn followed_lesson(&self) -> Option<&Lesson> {
        self.followed.and_then(|i| self.list.get(i))
    }

    /// Follows lesson `index` of [`Self::list`] (`None`, or one past the list: none).
    pub fn follow(&mut self, index: Option<usize>) {
        self.followed = index.filter(|&i| i < self.list.len());
    }

    /// Follows the built-in lesson `id` (what the `lesson=` option names); an unknown id is a
    /// notice naming the valid ones, and no lesson is followed.
    pub fn follow_builtin(&mut self, id: &str) -> Result<(), Notice> {
        let Some(index) = builtin_lesson_index(id) else {
            let ids: Vec<&str> = BUILTIN_LESSONS.iter().map(|(id, _)| *id).collect();
            let unknown = UnknownName::new("lesson", id, ids);
            return Err(Notice::new(
                "lesson",
                format!("{unknown}; no lesson chosen"),
            ));
        };
        let own = self.list.len() - BUILTIN_LESSONS.len();
        self.followed = Some(own + index);
        Ok(())
    }

    /// Replaces the page's exercises with `text` (the goals' JSON) and follows them; returns a
    /// notice for each goal that could not be used, by name (the others still work).
    pub fn set_goals(&mut self, text: &str) -> Vec<Notice> {
        let (own, errors) = Lesson::parse(text);
        if self.list.len() > BUILTIN_LESSONS.len() {
            self.list.remove(0);
        }
        self.followed = None;
        let usable = own.goals.len();
        if usable > 0 {
            self.list.insert(0, own);
            self.followed = Some(0);
        }
        let rest = match usable {
            0 => "no goal could be used".to_string(),
            1 => "the other goal still works".to_string(),
            _ => format!("the other {usable} goals still work"),
        };
        errors
            .into_iter()
            .map(|e| Notice::new("goals", format!("{e}; {rest}")))
            .collect()
    }

    /// Starts the followed lesson's goals again.
    pub fn restart(&mut self) {
        if let Some(lesson) = self.followed.and_then(|i| self.list.get_mut(i)) {
            lesson.restart();
        }
    }

    /// One frame of `dt` seconds of wall time at the state `r`: the followed lesson's open goals
    /// are checked and held (a paused flight holds too: teach mode pauses it while the student
    /// holds the sliders there).
    pub fn advance(&mut self, r: &Readout, dt: f64) {
        let Some(lesson) = self.followed.and_then(|i| self.list.get_mut(i)) else {
            return;
        };
        for index in lesson.update(r, dt) {
            let goal = &lesson.goals[index];
            self.done.push(GoalDone {
                lesson: lesson.title.clone(),
                index,
                id: goal.id.clone(),
                prompt: goal.prompt.clone(),
            });
        }
    }

    /// Whether a goal's hold is running: the app must keep drawing frames, even paused.
    pub fn holding(&self) -> bool {
        self.followed_lesson().is_some_and(Lesson::holding)
    }

    /// The goals done since the last call, in the order they were done.
    pub fn take_done(&mut self) -> Vec<GoalDone> {
        std::mem::take(&mut self.done)
    }
}

#[cfg(test)]
mod tests {
    use super::check::{angle_between, compare, holds};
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
    fn the_formats_examples_read_and_hold_where_they_should() {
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
            text[0].starts_with("goal 2, when: unknown quantity 'gamma' (valid: chart, maneuver"),
            "{}",
            text[0]
        );
        assert_eq!(
            text[1],
            "goal 3, when: unknown op '~' (valid: <, <=, >, >=, within) for theta_deg"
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
