//! Shared by the benchmarks: criterion's own measurements, kept so a bench can print derived
//! figures (ratios, steps per second) from the same run.

use std::collections::BTreeMap;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use criterion::Bencher;

/// Total iterations and time of each named measurement, as criterion ran it.
pub static TIMINGS: Mutex<BTreeMap<&'static str, (u64, Duration)>> = Mutex::new(BTreeMap::new());

/// Runs `body` the way criterion asks, and records the time under `name`.
pub fn timed(b: &mut Bencher, name: &'static str, mut body: impl FnMut()) {
    b.iter_custom(|iters| {
        let start = Instant::now();
        for _ in 0..iters {
            body();
        }
        let elapsed = start.elapsed();
        let mut timings = TIMINGS.lock().unwrap();
        let entry = timings.entry(name).or_default();
        entry.0 += iters;
        entry.1 += elapsed;
        elapsed
    });
}

/// Mean seconds per iteration of a recorded measurement.
pub fn mean_seconds(name: &str) -> Option<f64> {
    TIMINGS
        .lock()
        .unwrap()
        .get(name)
        .map(|(iters, total)| total.as_secs_f64() / *iters as f64)
}

/// The names recorded so far.
pub fn names() -> Vec<&'static str> {
    TIMINGS.lock().unwrap().keys().copied().collect()
}
