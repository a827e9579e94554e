//! Evenly spaced picks of the flight history, and a memo of what each frame derives from them.
//!
//! Every frame the views draw the trails of A on both planes (up to 30 s of 240 Hz samples) and
//! the plots draw the whole history. Computing a point means an attitude matrix (sines and
//! cosines) or a change of chart per sample, and the same samples come up frame after frame
//! (natively the memo took the whole frame, GPU aside, from 1.30 to 1.17 ms). So the picks are
//! made stable — every
//! `stride`-th sample of the flight, counted from its start (not from the window's edge, which
//! moves each frame), with a power-of-two stride, so that when the stride doubles every
//! second old pick stays — and a [`Memo`] keeps the derived value of each pick for the next
//! frame, which computes only the samples new to it.

use std::cell::RefCell;
use std::collections::VecDeque;

use crate::attitude::Attitude;
use crate::sim::Sample;

/// The samples of `history[start..end]` to draw, at most about `max_points` of them, oldest
/// first, each with its number in the flight (`first` is the number of `history[0]`): every
/// `stride`-th sample by flight number, `stride` the smallest power of two that keeps the count
/// within `max_points`, and always the last sample, so that a trail ends where the aircraft is.
pub fn picks(
    history: &VecDeque<Sample>,
    first: u64,
    start: usize,
    end: usize,
    max_points: usize,
) -> impl Iterator<Item = (u64, &Sample)> {
    let end = end.min(history.len());
    pick_indices(first, start, end, max_points).map(move |i| (first + i as u64, &history[i]))
}

/// The indices [`picks`] takes of `start..end`, where index `i` is sample number `first + i`:
/// every `stride`-th by number, the stride the smallest power of two that keeps them within
/// `max_points`, and always `end − 1`. (A log replayed numbers its samples from 0.)
pub fn pick_indices(
    first: u64,
    start: usize,
    end: usize,
    max_points: usize,
) -> impl Iterator<Item = usize> {
    let start = start.min(end);
    let stride = (end - start)
        .div_ceil(max_points.max(1))
        .max(1)
        .next_power_of_two();
    // The first index at or after `start` whose flight number is a multiple of the stride.
    let behind = ((first + start as u64) % stride as u64) as usize;
    let aligned = if behind == 0 {
        start
    } else {
        start + (stride - behind)
    };
    let last = end.checked_sub(1).filter(|&l| l >= start);
    let regular = (aligned..end).step_by(stride);
    let extra = last.filter(|&l| l < aligned || (l - aligned) % stride != 0);
    regular.chain(extra)
}

/// Values derived from history samples, kept from one call to the next. An entry is reused
/// only for the same flight number, time and attitude, so a reset, a rewind or a new flight
/// (which number their samples afresh) never reads a stale value; it just computes again.
#[derive(Debug, Default)]
pub struct Memo<V> {
    entries: RefCell<Vec<Entry<V>>>,
}

#[derive(Debug)]
struct Entry<V> {
    number: u64,
    t: f64,
    attitude: Attitude,
    value: V,
}

impl<V: Clone> Memo<V> {
    pub fn new() -> Self {
        Self {
            entries: RefCell::new(Vec::new()),
        }
    }

    /// The value of each pick (in flight-number order, as [`picks`] gives them), from the memo
    /// where it holds the same sample, else from `derive`; the memo then holds these picks.
    pub fn values<'a>(
        &self,
        picks: impl Iterator<Item = (u64, &'a Sample)>,
        derive: impl Fn(&Sample) -> V,
    ) -> Vec<V> {
        let mut entries = self.entries.borrow_mut();
        let old = std::mem::take(&mut *entries);
        let mut old = old.into_iter().peekable();
        for (number, sample) in picks {
            while old.next_if(|e| e.number < number).is_some() {}
            let kept = old.next_if(|e| {
                e.number == number && e.t == sample.t && e.attitude == sample.state.attitude
            });
            entries.push(Entry {
                number,
                t: sample.t,
                attitude: sample.state.attitude,
                value: match kept {
                    Some(e) => e.value,
                    None => derive(sample),
                },
            });
        }
        entries.iter().map(|e| e.value.clone()).collect()
    }

    /// How many values the memo holds.
    #[cfg(test)]
    fn len(&self) -> usize {
        self.entries.borrow().len()
    }
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use super::*;
    use crate::aircraft::Aircraft;
    use crate::autopilot::Figure;
    use crate::sim::{SimConfig, Simulation};

    /// A loop's first seconds in a ring of `capacity` samples.
    fn flight(capacity: usize, steps: usize) -> Simulation {
        let config = SimConfig {
            history_capacity: capacity,
            ..SimConfig::default()
        };
        let aircraft = Aircraft::builtin("extra300").expect("a built-in aircraft");
        let mut sim = Simulation::trimmed(aircraft, 60.0, config).expect("it trims");
        sim.start_figure(Figure::Loop);
        for _ in 0..steps {
            sim.step();
        }
        sim
    }

    fn numbers(sim: &Simulation, start: usize, end: usize, max: usize) -> Vec<u64> {
        picks(sim.history(), sim.dropped(), start, end, max)
            .map(|(n, _)| n)
            .collect()
    }

    #[test]
    fn picks_stay_within_the_count_end_at_the_last_sample_and_keep_to_flight_numbers() {
        let sim = flight(10_000, 3000);
        let len = sim.history().len();
        for (start, max) in [(0, 400), (17, 400), (1234, 1200), (0, 7), (len - 1, 50)] {
            let picked = numbers(&sim, start, len, max);
            assert!(picked.len() <= max + 1, "{} picks for {max}", picked.len());
            assert!(
                picked.len() * 2 >= (len - start).min(max),
                "too few: {}",
                picked.len()
            );
            assert_eq!(*picked.last().unwrap(), (len - 1) as u64);
            assert!(picked.windows(2).all(|w| w[0] < w[1]));
            let stride = picked[1.min(picked.len() - 1)]
                .saturating_sub(picked[0])
                .max(1);
            assert!(stride.is_power_of_two());
            for &n in &picked[..picked.len() - 1] {
                assert_eq!(n % stride, 0, "pick {n} is off the stride {stride}");
                assert!(n >= start as u64);
            }
        }
        assert_eq!(numbers(&sim, 5, 5, 100), Vec::<u64>::new());
    }

    #[test]
    fn picks_keep_their_flight_numbers_as_the_ring_moves_on() {
        // The ring holds 1000 samples: after 3000 steps it has dropped about 2000.
        let mut sim = flight(1000, 3000);
        let t_of = |sim: &Simulation, n: u64| sim.history()[(n - sim.dropped()) as usize].t;
        let before: Vec<(u64, f64)> = numbers(&sim, 0, 1000, 100)
            .into_iter()
            .map(|n| (n, t_of(&sim, n)))
            .collect();
        for _ in 0..5 {
            sim.step();
        }
        assert!(sim.dropped() > 2000);
        let after: Vec<(u64, f64)> = numbers(&sim, 0, 1000, 100)
            .into_iter()
            .map(|n| (n, t_of(&sim, n)))
            .collect();
        // Both lists pick the same samples (numbers and times) where they overlap, but for
        // the last sample each list adds.
        let (start, end) = (after[0].0, before[before.len() - 1].0);
        let overlap = |v: &[(u64, f64)]| {
            v.iter()
                .copied()
                .filter(|(n, _)| (start..end).contains(n))
                .collect::<Vec<_>>()
        };
        assert!(overlap(&before).len() > 50);
        assert_eq!(overlap(&before), overlap(&after));
    }

    #[test]
    fn the_memo_derives_only_new_samples_and_gives_what_deriving_all_gives() {
        let mut sim = flight(100_000, 2000);
        let memo = Memo::new();
        let calls = Cell::new(0);
        let derive = |s: &Sample| {
            calls.set(calls.get() + 1);
            s.state.attitude.to_euler().to_degrees()
        };
        let all = |sim: &Simulation| {
            picks(sim.history(), sim.dropped(), 0, sim.history().len(), 400)
                .map(|(_, s)| s.state.attitude.to_euler().to_degrees())
                .collect::<Vec<_>>()
        };
        let len = sim.history().len();
        let first = memo.values(picks(sim.history(), 0, 0, len, 400), derive);
        assert_eq!(first, all(&sim));
        assert_eq!(calls.get(), first.len());
        // The same history again: nothing is derived.
        calls.set(0);
        let again = memo.values(picks(sim.history(), 0, 0, len, 400), derive);
        assert_eq!(again, first);
        assert_eq!(calls.get(), 0);
        // Ten steps on: the new picks (and the last sample) only.
        for _ in 0..10 {
            sim.step();
        }
        calls.set(0);
        let len = sim.history().len();
        let later = memo.values(picks(sim.history(), 0, 0, len, 400), derive);
        assert_eq!(later, all(&sim));
        assert!(calls.get() <= 3, "{} derived", calls.get());
        assert_eq!(memo.len(), later.len());
    }

    #[test]
    fn the_memo_derives_again_where_a_number_now_holds_another_sample() {
        let mut sim = flight(100_000, 1500);
        let memo = Memo::new();
        let derive = |s: &Sample| s.state.attitude.theta();
        let len = sim.history().len();
        memo.values(picks(sim.history(), 0, 0, len, 200), derive);
        // Rewind to the middle and fly on differently: the same numbers, other attitudes.
        sim.rewind(700);
        sim.set_manual_inputs(crate::aircraft::ControlInputs {
            pitch: -0.3,
            ..*sim.inputs()
        });
        for _ in 0..800 {
            sim.step();
        }
        let len = sim.history().len();
        let got = memo.values(picks(sim.history(), 0, 0, len, 200), derive);
        let want: Vec<f64> = picks(sim.history(), 0, 0, len, 200)
            .map(|(_, s)| derive(s))
            .collect();
        assert_eq!(got, want);
    }
}
