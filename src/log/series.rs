//! The checks every reader's samples pass on their way into a [`FlightLog`](super::FlightLog):
//! finite values, a quaternion of non-zero length, strictly increasing times. A sample that
//! fails is skipped and counted under its reason, with the first place it happened, so that a
//! log with a few bad rows is still read and says what it left out.

use nalgebra::Vector3;

use crate::attitude::Quaternion;
use crate::named_enum::named_enum;

use super::{LogError, MAX_LOG_SAMPLES};

/// Why a sample was left out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SkipReason {
    /// A cell that is not a number.
    NotNumeric,
    /// NaN or infinity in a value used.
    NotFinite,
    /// A quaternion of zero length (no attitude).
    ZeroQuaternion,
    /// A matrix that is not a rotation (not orthogonal to 1e-3, or a reflection).
    NotRotation,
    /// The same time as the sample before.
    RepeatedTime,
    /// A time before the sample before.
    TimeBackwards,
    /// A time so far from the first sample's that the seconds between them overflow an f64.
    TimeOutOfRange,
}

named_enum!(SkipReason, "skip reason", {
    NotNumeric => "not-numeric",
    NotFinite => "not-finite",
    ZeroQuaternion => "zero-quaternion",
    NotRotation => "not-rotation",
    RepeatedTime => "repeated-time",
    TimeBackwards => "time-backwards",
    TimeOutOfRange => "time-out-of-range",
});

impl SkipReason {
    /// In words, for messages.
    pub fn describe(self) -> &'static str {
        match self {
            SkipReason::NotNumeric => "a cell that is not a number",
            SkipReason::NotFinite => "NaN or infinite values",
            SkipReason::ZeroQuaternion => "a quaternion of zero length",
            SkipReason::NotRotation => "a matrix that is not a rotation",
            SkipReason::RepeatedTime => "a repeated timestamp",
            SkipReason::TimeBackwards => "a timestamp before the previous one",
            SkipReason::TimeOutOfRange => {
                "a timestamp so far from the first that the time between overflows"
            }
        }
    }
}

/// Samples skipped for one reason.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Skipped {
    /// Why.
    pub reason: SkipReason,
    /// How many.
    pub count: usize,
    /// Where the first one was ("row 17, column q1" or "t = 12.5 s").
    pub first: String,
}

impl std::fmt::Display for Skipped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} skipped for {} (first at {})",
            self.count,
            self.reason.describe(),
            self.first
        )
    }
}

/// The skips of one reader, in the order their reasons first appeared.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SkipCounts(Vec<Skipped>);

impl SkipCounts {
    /// Counts one skip; `at` says where, and is asked only for the first of its reason.
    pub fn count(&mut self, reason: SkipReason, at: impl FnOnce() -> String) {
        match self.0.iter_mut().find(|s| s.reason == reason) {
            Some(s) => s.count += 1,
            None => self.0.push(Skipped {
                reason,
                count: 1,
                first: at(),
            }),
        }
    }

    /// The total skipped.
    pub fn total(&self) -> usize {
        self.0.iter().map(|s| s.count).sum()
    }

    /// All of them, for the log's source.
    pub fn into_vec(self) -> Vec<Skipped> {
        self.0
    }

    /// One line: "3 skipped for …; 1 skipped for …".
    pub fn describe(&self) -> String {
        if self.0.is_empty() {
            return "it holds none".to_string();
        }
        self.0
            .iter()
            .map(Skipped::to_string)
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// Attitude samples as they arrive, checked.
#[derive(Debug, Default)]
pub struct AttitudeSeries {
    t: Vec<f64>,
    q: Vec<Quaternion>,
    /// What was left out.
    pub skipped: SkipCounts,
}

impl AttitudeSeries {
    /// Accepts a sample at file time `t` (in the file's unit) if it passes the checks; `at` names its
    /// place for the first skip of each reason. Returns whether it was kept.
    pub fn push(
        &mut self,
        name: &str,
        t: f64,
        q: [f64; 4],
        at: impl FnOnce() -> String,
    ) -> Result<bool, LogError> {
        let mut quaternion = Quaternion::new(q[0], q[1], q[2], q[3]);
        if !quaternion.norm().is_finite() {
            // Components past 1.3e154 overflow when squared: scaled first, the direction is
            // kept exactly as far as f64 allows.
            let largest = q.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            if largest.is_finite() {
                quaternion = Quaternion::new(
                    q[0] / largest,
                    q[1] / largest,
                    q[2] / largest,
                    q[3] / largest,
                );
            }
        }
        let first = self.t.first().copied().unwrap_or(t);
        let reason = if !t.is_finite() || q.iter().any(|c| !c.is_finite()) {
            Some(SkipReason::NotFinite)
        } else if !(t - first).is_finite() {
            Some(SkipReason::TimeOutOfRange)
        } else if quaternion.norm() <= 1e-9 {
            Some(SkipReason::ZeroQuaternion)
        } else {
            match self.t.last() {
                Some(&last) if t == last => Some(SkipReason::RepeatedTime),
                Some(&last) if t < last => Some(SkipReason::TimeBackwards),
                _ => None,
            }
        };
        if let Some(reason) = reason {
            self.skipped.count(reason, at);
            return Ok(false);
        }
        if self.t.len() >= MAX_LOG_SAMPLES {
            return Err(LogError::TooManySamples(name.to_string()));
        }
        self.t.push(t);
        self.q.push(quaternion.normalized());
        Ok(true)
    }

    /// The number kept.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True before the first sample is kept.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The file times kept, in the file's unit.
    pub fn file_times(&self) -> &[f64] {
        &self.t
    }

    /// Times from the first sample in seconds (`per_second` file units a second: the
    /// difference is taken in the file's unit, exact for a ULog's integer microseconds, then
    /// divided, so 5 320 000 µs is 5.32 s, not the 5.319999999999999 a product by 1e-6 gives),
    /// the first sample's file time in seconds, and the attitudes; or [`LogError::NoSamples`]
    /// if none was kept.
    pub fn finish(
        self,
        name: &str,
        per_second: f64,
    ) -> Result<(Vec<f64>, f64, Vec<Quaternion>, SkipCounts), LogError> {
        let Some(&t0) = self.t.first() else {
            return Err(LogError::NoSamples {
                name: name.to_string(),
                skipped: self.skipped.describe(),
            });
        };
        let t = self.t.into_iter().map(|t| (t - t0) / per_second).collect();
        Ok((t, t0 / per_second, self.q, self.skipped))
    }
}

/// A channel logged at its own times (a ULog topic other than the attitude), kept in time order
/// so that it can be resampled to the attitude's times.
#[derive(Debug, Clone)]
pub struct Track<const N: usize> {
    t: Vec<f64>,
    values: Vec<[f64; N]>,
    /// Samples left out (not finite, or not after the one before).
    pub dropped: usize,
}

impl<const N: usize> Default for Track<N> {
    fn default() -> Self {
        Self {
            t: Vec::new(),
            values: Vec::new(),
            dropped: 0,
        }
    }
}

impl<const N: usize> Track<N> {
    /// Adds a value at file time `t` if finite and after the last.
    pub fn push(&mut self, t: f64, v: [f64; N]) {
        let in_order = self.t.last().is_none_or(|&last| t > last);
        if t.is_finite() && v.iter().all(|c| c.is_finite()) && in_order {
            self.t.push(t);
            self.values.push(v);
        } else {
            self.dropped += 1;
        }
    }

    /// True if nothing was kept.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Linear interpolation at each of the increasing times `at`, held at the first and last
    /// values outside the track's span; `None` for an empty track.
    pub fn resample(&self, at: &[f64]) -> Option<Vec<[f64; N]>> {
        if self.t.is_empty() {
            return None;
        }
        let mut j = 0;
        let out = at
            .iter()
            .map(|&t| {
                while j + 1 < self.t.len() && self.t[j + 1] <= t {
                    j += 1;
                }
                let (t0, v0) = (self.t[j], self.values[j]);
                match (self.t.get(j + 1), self.values.get(j + 1)) {
                    (Some(&t1), Some(v1)) if t > t0 => {
                        let u = (t - t0) / (t1 - t0);
                        std::array::from_fn(|k| v0[k] + u * (v1[k] - v0[k]))
                    }
                    _ => v0,
                }
            })
            .collect();
        Some(out)
    }
}

/// Three-component values as vectors.
pub fn vectors(values: Vec<[f64; 3]>) -> Vec<Vector3<f64>> {
    values.into_iter().map(Vector3::from).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_samples_are_counted_under_their_first_reason() {
        let mut s = AttitudeSeries::default();
        let q = [1.0, 0.0, 0.0, 0.0];
        assert!(s.push("f", 0.0, q, || "row 1".into()).unwrap());
        assert!(!s.push("f", 0.0, q, || "row 2".into()).unwrap());
        assert!(!s.push("f", -1.0, q, || "row 3".into()).unwrap());
        assert!(!s.push("f", 1.0, [0.0; 4], || "row 4".into()).unwrap());
        assert!(!s.push("f", f64::NAN, q, || "row 5".into()).unwrap());
        assert!(s.push("f", 0.5, q, || "row 6".into()).unwrap());
        assert!(
            s.push("f", 1.0, [2.0, 0.0, 0.0, 0.0], || "row 7".into())
                .unwrap()
        );
        let reasons: Vec<_> = s
            .skipped
            .0
            .iter()
            .map(|k| (k.reason, k.count, k.first.as_str()))
            .collect();
        assert_eq!(
            reasons,
            [
                (SkipReason::RepeatedTime, 1, "row 2"),
                (SkipReason::TimeBackwards, 1, "row 3"),
                (SkipReason::ZeroQuaternion, 1, "row 4"),
                (SkipReason::NotFinite, 1, "row 5"),
            ]
        );
        let (t, t0, q, _) = s.finish("f", 1.0).unwrap();
        assert_eq!((t, t0), (vec![0.0, 0.5, 1.0], 0.0));
        assert_eq!(q[2], Quaternion::IDENTITY, "normalised");
    }

    #[test]
    fn a_series_with_nothing_kept_is_an_error_that_says_why() {
        let mut s = AttitudeSeries::default();
        s.push("f.csv", 0.0, [0.0; 4], || "row 2".into()).unwrap();
        let e = s.finish("f.csv", 1.0).unwrap_err().to_string();
        assert_eq!(
            e,
            "'f.csv' has no usable attitude samples (1 skipped for a quaternion of zero length (first at row 2))"
        );
    }

    #[test]
    fn tracks_interpolate_between_and_hold_beyond_their_span() {
        let mut track = Track::<1>::default();
        track.push(1.0, [10.0]);
        track.push(1.0, [99.0]);
        track.push(3.0, [30.0]);
        assert_eq!(track.dropped, 1);
        let v = track.resample(&[0.0, 1.0, 2.0, 2.5, 3.0, 9.0]).unwrap();
        assert_eq!(v, [[10.0], [10.0], [20.0], [25.0], [30.0], [30.0]]);
        assert!(Track::<1>::default().resample(&[0.0]).is_none());
    }
}
