//! What a log says about the method, the same for the CLI, the app and embeds:
//!
//! - which chart the three-regime scheme, with the user's Θ and hysteresis, would hold each
//!   sample in, and the switch log that makes ([`ChartSwitching::follow`]);
//! - the digits plain Euler angles lose at each sample (log₁₀ max(sec²θ, |tan θ sec θ|), the
//!   amplification of Eqs. (3)–(5)), and the intervals where they lose more than k;
//! - where body rates are logged, the logged rates integrated from the first attitude by each
//!   scheme (exactly, three-regime, two-regime, Euler, quaternion) and each one's drift from the
//!   logged attitude: the paper's question asked of real data ([`super::drift`]);
//! - a summary: duration, sample rate and gaps, time beyond ±Θ, vertical excursions and
//!   passages, the worst conditioning, the switch count.

use serde::Serialize;

use crate::attitude::{
    Attitude, Chart, ChartDigitsLost, ChartSwitching, EulerConditioning, Representations, Scheme,
    SwitchLog, SwitchingConfig,
};

use super::FlightLog;
use super::drift::drift_of_every_scheme;
pub use super::drift::{DriftRun, DriftScheme, SchemeDrift, Threads};

/// The analysis's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalysisConfig {
    /// Θ and the hysteresis of the three-regime scheme.
    pub switching: SwitchingConfig,
    /// k: an interval where Euler angles lose more than this many digits is reported.
    pub lossy_digits: f64,
}

impl AnalysisConfig {
    /// k unless set: two digits, |θ| beyond 84.3°.
    pub const LOSSY_DIGITS_DEFAULT: f64 = 2.0;
}

impl Default for AnalysisConfig {
    fn default() -> Self {
        Self {
            switching: SwitchingConfig::default(),
            lossy_digits: Self::LOSSY_DIGITS_DEFAULT,
        }
    }
}

/// An interval in which Euler angles lose more than k digits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LossyInterval {
    /// Its first sample's time, s.
    pub start: f64,
    /// Its last sample's time, s.
    pub end: f64,
    /// The most digits lost in it.
    pub max_digits_lost: f64,
    /// When, s.
    pub max_at: f64,
}

/// The gaps of a log's timing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gaps {
    /// Intervals longer than twice the median one.
    pub count: usize,
    /// The longest interval, s.
    pub longest_s: f64,
    /// When it starts, s.
    pub longest_at_s: f64,
}

/// The worst conditioning of the Euler chart in the log.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WorstConditioning {
    /// Digits lost.
    pub digits_lost: f64,
    /// When, s.
    pub t: f64,
    /// θ there, degrees.
    pub theta_deg: f64,
}

/// One scheme's drift, summed up.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DriftSummary {
    /// The scheme's name.
    pub scheme: DriftScheme,
    /// Drift at the last sample, rad (null if it diverged).
    pub final_rad: Option<f64>,
    /// The largest drift before any divergence, rad.
    pub max_rad: f64,
    /// When it diverged, s.
    pub diverged_at_s: Option<f64>,
}

/// The log in numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Attitude samples.
    pub samples: usize,
    /// From the first to the last, s.
    pub duration_s: f64,
    /// 1 / the median interval, Hz (null for one sample).
    pub sample_rate_hz: Option<f64>,
    /// Gaps in the timing.
    pub gaps: Gaps,
    /// Samples skipped as bad.
    pub skipped: usize,
    /// Θ, degrees.
    pub threshold_deg: f64,
    /// The hysteresis, degrees.
    pub hysteresis_deg: f64,
    /// Time with |θ| > Θ, s.
    pub time_beyond_threshold_s: f64,
    /// Excursions beyond ±Θ.
    pub vertical_excursions: usize,
    /// Excursions that leave on a heading more than 90° from the one they entered on: the nose
    /// went over or around the vertical (a loop, a hammerhead).
    pub vertical_passages: usize,
    /// Where Euler angles lose the most.
    pub worst_euler: WorstConditioning,
    /// Chart switches of the three-regime scheme.
    pub switches: u64,
    /// k.
    pub lossy_digits: f64,
    /// Intervals where Euler angles lose more than k digits.
    pub lossy_intervals: usize,
    /// Their total time, s.
    pub lossy_time_s: f64,
    /// Each scheme's drift, where rates are logged.
    pub drift: Vec<DriftSummary>,
}

/// The analysis of one log.
#[derive(Debug, Clone)]
pub struct LogAnalysis {
    /// Its parameters.
    pub config: AnalysisConfig,
    charts: Vec<Chart>,
    euler_digits_lost: Vec<f64>,
    switches: SwitchLog,
    /// Where Euler angles lose more than k digits.
    pub lossy: Vec<LossyInterval>,
    /// Each scheme's drift (empty without logged rates).
    pub drift: Vec<SchemeDrift>,
    /// The numbers.
    pub summary: Summary,
    follower: Follower,
}

/// The state of the analysis between one sample and the next.
#[derive(Debug, Clone)]
struct Follower {
    switching: ChartSwitching,
    held: Chart,
    /// Samples analysed in all, and those let go from the front.
    seen: usize,
    dropped: usize,
    in_lossy: bool,
    worst: WorstConditioning,
    time_beyond: f64,
    beyond_since: Option<f64>,
    excursion_heading: Option<f64>,
    excursions: usize,
    passages: usize,
    /// The sample count when the timing was last measured.
    timed: usize,
}

impl Follower {
    fn new(config: AnalysisConfig) -> Self {
        Self {
            switching: ChartSwitching::new(Scheme::ThreeRegime, config.switching),
            held: Chart::Quaternion,
            seen: 0,
            dropped: 0,
            in_lossy: false,
            worst: WorstConditioning {
                digits_lost: -1.0,
                t: 0.0,
                theta_deg: 0.0,
            },
            time_beyond: 0.0,
            beyond_since: None,
            excursion_heading: None,
            excursions: 0,
            passages: 0,
            timed: 0,
        }
    }
}

impl Summary {
    /// The summary of nothing yet, for `config`.
    fn empty(config: AnalysisConfig) -> Self {
        Self {
            samples: 0,
            duration_s: 0.0,
            sample_rate_hz: None,
            gaps: Gaps {
                count: 0,
                longest_s: 0.0,
                longest_at_s: 0.0,
            },
            skipped: 0,
            threshold_deg: as_given_degrees(config.switching.threshold()),
            hysteresis_deg: as_given_degrees(config.switching.hysteresis()),
            time_beyond_threshold_s: 0.0,
            vertical_excursions: 0,
            vertical_passages: 0,
            worst_euler: WorstConditioning {
                digits_lost: -1.0,
                t: 0.0,
                theta_deg: 0.0,
            },
            switches: 0,
            lossy_digits: config.lossy_digits,
            lossy_intervals: 0,
            lossy_time_s: 0.0,
            drift: Vec::new(),
        }
    }
}

/// One sample in every chart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleView {
    /// Time, s.
    pub t: f64,
    /// Every representation.
    pub representations: Representations,
    /// The chart the three-regime scheme holds it in.
    pub chart: Chart,
    /// Digits lost in each chart.
    pub digits_lost: ChartDigitsLost,
}

impl LogAnalysis {
    /// Analyses `log` (all of it: about 0.7 µs a sample with rates, `cargo bench --bench log`).
    pub fn of(log: &FlightLog, config: AnalysisConfig) -> Self {
        Self::of_on(log, config, Threads::PerScheme)
    }

    /// [`Self::of`], its drift schemes on `threads`: [`Threads::One`] where many logs are
    /// analysed side by side, each on a core of its own. The same result either way.
    pub fn of_on(log: &FlightLog, config: AnalysisConfig, threads: Threads) -> Self {
        let mut analysis = Self::without_drift(log, config);
        if let Some(rates) = log.rates() {
            analysis.set_drift(drift_of_every_scheme(
                log.times(),
                log.attitudes(),
                rates,
                config.switching,
                threads,
            ));
        }
        analysis
    }

    /// Everything but the drift (a quarter of the work on a log with rates): the app shows a log
    /// at once and integrates its rates a slice a frame ([`DriftRun`]), then [`Self::set_drift`].
    pub fn without_drift(log: &FlightLog, config: AnalysisConfig) -> Self {
        let mut analysis = Self {
            config,
            charts: Vec::with_capacity(log.len()),
            euler_digits_lost: Vec::with_capacity(log.len()),
            switches: SwitchLog::default(),
            lossy: Vec::new(),
            drift: Vec::new(),
            summary: Summary::empty(config),
            follower: Follower::new(config),
        };
        analysis.extend(log);
        analysis
    }

    /// Takes in the samples `log` has beyond those analysed (a live stream's log grows): the
    /// same rule, sample by sample, so the result is the analysis of the whole log. The
    /// timing's median and gaps, a pass over every sample, are brought up to date when a tenth
    /// more samples have come since they were.
    pub fn extend(&mut self, log: &FlightLog) {
        let t = log.times();
        let q = log.attitudes();
        let from = self.follower.seen - self.follower.dropped;
        let f = &mut self.follower;
        let threshold = self.config.switching.threshold();
        for i in from..log.len() {
            let euler = Attitude::Quaternion(q[i]).to_euler();
            f.held = if f.seen == 0 {
                f.switching.regime_chart(euler.theta)
            } else {
                f.switching.follow(f.held, euler.theta, t[i])
            };
            f.seen += 1;
            self.charts.push(f.held);
            let digits = EulerConditioning::digits_lost_at(euler.theta);
            self.euler_digits_lost.push(digits);
            if digits > f.worst.digits_lost {
                f.worst = WorstConditioning {
                    digits_lost: digits,
                    t: t[i],
                    theta_deg: euler.theta.to_degrees(),
                };
            }
            if digits > self.config.lossy_digits {
                match self.lossy.last_mut() {
                    Some(last) if f.in_lossy => {
                        last.end = t[i];
                        if digits > last.max_digits_lost {
                            last.max_digits_lost = digits;
                            last.max_at = t[i];
                        }
                    }
                    _ => self.lossy.push(LossyInterval {
                        start: t[i],
                        end: t[i],
                        max_digits_lost: digits,
                        max_at: t[i],
                    }),
                }
                f.in_lossy = true;
            } else {
                f.in_lossy = false;
            }
            let beyond = euler.theta.abs() > threshold;
            // A sample beyond ±Θ counts until the next one: known once the next has come.
            if let Some(since) = f.beyond_since.take() {
                f.time_beyond += t[i] - since;
            }
            if beyond {
                f.beyond_since = Some(t[i]);
            }
            // The nose's heading is ψ whenever θ is not ±90°, as it is not at ±Θ.
            match (beyond, f.excursion_heading) {
                (true, None) => {
                    f.excursions += 1;
                    f.excursion_heading = Some(euler.psi);
                }
                (false, Some(entry)) => {
                    if crate::attitude::angle::wrap_pi(euler.psi - entry).abs()
                        > std::f64::consts::FRAC_PI_2
                    {
                        f.passages += 1;
                    }
                    f.excursion_heading = None;
                }
                _ => {}
            }
        }
        let n = log.len();
        let summary = &mut self.summary;
        summary.samples = n;
        summary.duration_s = log.duration() - t.first().copied().unwrap_or(0.0);
        summary.skipped = log.source.skipped.iter().map(|s| s.count).sum();
        summary.time_beyond_threshold_s = f.time_beyond;
        summary.vertical_excursions = f.excursions;
        summary.vertical_passages = f.passages;
        summary.worst_euler = f.worst;
        summary.switches = f.switching.switch_log().total();
        summary.lossy_intervals = self.lossy.len();
        summary.lossy_time_s = self
            .lossy
            .iter()
            .fold(0.0, |sum, l| sum + (l.end - l.start));
        if n > f.timed + f.timed / 10 || n < f.timed || f.timed == 0 {
            summary.sample_rate_hz = median_interval(t).map(|dt| 1.0 / dt);
            summary.gaps = gaps(t);
            f.timed = n;
        }
        self.switches = f.switching.switch_log().clone();
    }

    /// Lets the first `count` samples go, as their log did ([`FlightLog::drop_front`]): a live
    /// window. What was counted of them stays counted; their lossy intervals go.
    pub fn drop_front(&mut self, count: usize, log_start: f64) {
        let count = count.min(self.charts.len());
        self.charts.drain(..count);
        self.euler_digits_lost.drain(..count);
        self.follower.dropped += count;
        self.lossy.retain(|l| l.end >= log_start);
    }

    /// Takes each scheme's drift, and sums it up.
    pub fn set_drift(&mut self, drift: Vec<SchemeDrift>) {
        self.summary.drift = drift
            .iter()
            .map(|d| DriftSummary {
                scheme: d.scheme,
                final_rad: Some(d.last()).filter(|v| v.is_finite()),
                max_rad: d.max(),
                diverged_at_s: d.diverged_at,
            })
            .collect();
        self.drift = drift;
    }

    /// The chart the three-regime scheme holds each sample in.
    pub fn charts(&self) -> &[Chart] {
        &self.charts
    }

    /// The Euler chart's digits lost at each sample.
    pub fn euler_digits_lost(&self) -> &[f64] {
        &self.euler_digits_lost
    }

    /// The switches the three-regime scheme makes over the log.
    pub fn switch_log(&self) -> &SwitchLog {
        &self.switches
    }

    /// Sample `i` of `log` in every chart.
    pub fn sample(&self, log: &FlightLog, i: usize) -> SampleView {
        let representations = Attitude::Quaternion(log.attitudes()[i]).representations();
        SampleView {
            t: log.times()[i],
            representations,
            chart: self.charts[i],
            digits_lost: ChartDigitsLost::of(&representations),
        }
    }
}

/// The degrees a user gave (60, not the 59.99999999999999 that 60° → rad → ° gives), where
/// a number of nine decimals converts to exactly these radians.
fn as_given_degrees(radians: f64) -> f64 {
    let degrees = radians.to_degrees();
    let given = (degrees * 1e9).round() / 1e9;
    if given.to_radians() == radians {
        given
    } else {
        degrees
    }
}

fn intervals(t: &[f64]) -> Vec<f64> {
    t.windows(2).map(|w| w[1] - w[0]).collect()
}

/// The median interval between samples.
fn median_interval(t: &[f64]) -> Option<f64> {
    let mut dt = intervals(t);
    if dt.is_empty() {
        return None;
    }
    let middle = dt.len() / 2;
    let (_, median, _) = dt.select_nth_unstable_by(middle, f64::total_cmp);
    Some(*median)
}

fn gaps(t: &[f64]) -> Gaps {
    let median = median_interval(t).unwrap_or(0.0);
    let mut g = Gaps {
        count: 0,
        longest_s: 0.0,
        longest_at_s: 0.0,
    };
    for w in t.windows(2) {
        let dt = w[1] - w[0];
        if dt > 2.0 * median {
            g.count += 1;
        }
        if dt > g.longest_s {
            g.longest_s = dt;
            g.longest_at_s = w[0];
        }
    }
    g
}
