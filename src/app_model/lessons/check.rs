//! A goal's condition checked against the readout of a frame.

use super::goal::{Condition, Quantity, Test};
use crate::app_model::Readout;

/// Whether `c` holds at `r`; `stages` keeps each `then`'s step, `slot` walks them.
pub(super) fn holds(c: &Condition, r: &Readout, stages: &mut Vec<usize>, slot: &mut usize) -> bool {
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

pub(super) fn compare(quantity: Quantity, test: &Test, r: &Readout) -> bool {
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
pub(super) fn angle_between(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}
