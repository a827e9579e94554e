//! The log of chart switches, bounded: a run of a billion steps through a fast tumble switches
//! millions of times, and keeping them all once aborted `integrate` out of memory. The log keeps
//! the first switches and the latest ones, and counts the ones between that it let go.

use super::switching::ChartSwitch;

/// How many of the first switches are always kept.
pub const KEEP_FIRST: usize = 10_000;
/// How many of the latest switches are kept at least (up to twice as many are held).
pub const KEEP_LAST: usize = 10_000;

/// The first [`KEEP_FIRST`] switches, the latest [`KEEP_LAST`] to 2·[`KEEP_LAST`], and the count
/// of those let go between them. At most 30 000 entries (720 kB) are held whatever the run's
/// length; pushing stays O(1) amortised (the oldest half of the latest ones is dropped at once).
#[derive(Debug, Clone)]
pub struct SwitchLog {
    kept: Vec<ChartSwitch>,
    omitted: u64,
    first: usize,
    last: usize,
}

impl Default for SwitchLog {
    fn default() -> Self {
        Self::with_bounds(KEEP_FIRST, KEEP_LAST)
    }
}

impl SwitchLog {
    /// A log that keeps the first `first` and at least the latest `last` switches (`last` ≥ 1).
    pub fn with_bounds(first: usize, last: usize) -> Self {
        Self {
            kept: Vec::new(),
            omitted: 0,
            first,
            last: last.max(1),
        }
    }

    /// Adds a switch, letting the oldest of the latest ones go when the log is full.
    pub fn push(&mut self, switch: ChartSwitch) {
        if self.kept.len() == self.first + 2 * self.last {
            self.kept.drain(self.first..self.first + self.last);
            self.omitted += self.last as u64;
        }
        self.kept.push(switch);
    }

    /// The switches kept, in time order. When [`SwitchLog::omitted`] is not zero, that many
    /// switches happened between entry `KEEP_FIRST − 1` and entry `KEEP_FIRST` of this slice.
    pub fn kept(&self) -> &[ChartSwitch] {
        &self.kept
    }

    /// How many switches were let go (between the first ones and the latest ones).
    pub fn omitted(&self) -> u64 {
        self.omitted
    }

    /// How many switches there were in all.
    pub fn total(&self) -> u64 {
        self.kept.len() as u64 + self.omitted
    }

    /// Where in [`SwitchLog::kept`] the omitted switches would be: the index of the first of the
    /// latest ones, or `None` when nothing was let go.
    pub fn gap_at(&self) -> Option<usize> {
        (self.omitted > 0).then_some(self.first)
    }

    /// Forgets every switch.
    pub fn clear(&mut self) {
        self.kept.clear();
        self.omitted = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::Chart;

    fn switch(i: usize) -> ChartSwitch {
        ChartSwitch {
            t: i as f64,
            from: Chart::Euler,
            to: Chart::Zenith,
            theta: 0.0,
        }
    }

    #[test]
    fn keeps_the_first_and_the_latest_and_counts_the_rest() {
        let mut log = SwitchLog::with_bounds(3, 2);
        for i in 0..100 {
            log.push(switch(i));
            assert!(log.kept().len() <= 3 + 2 * 2);
            assert_eq!(log.total(), i as u64 + 1);
        }
        let t: Vec<f64> = log.kept().iter().map(|s| s.t).collect();
        assert_eq!(&t[..3], [0.0, 1.0, 2.0]);
        assert_eq!(*t.last().unwrap(), 99.0);
        assert!(t.len() >= 3 + 2);
        assert!(t.windows(2).all(|w| w[0] < w[1]), "{t:?}");
        assert_eq!(log.omitted() + log.kept().len() as u64, 100);
        assert_eq!(log.gap_at(), Some(3));
        assert_eq!(log.kept()[3].t as u64, 3 + log.omitted());
        log.clear();
        assert_eq!((log.total(), log.gap_at()), (0, None));
    }

    #[test]
    fn a_short_run_keeps_everything() {
        let mut log = SwitchLog::default();
        for i in 0..KEEP_FIRST + KEEP_LAST {
            log.push(switch(i));
        }
        assert_eq!(log.omitted(), 0);
        assert_eq!(log.kept().len(), KEEP_FIRST + KEEP_LAST);
    }
}
