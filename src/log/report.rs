//! What an analysis says of a whole log, as the command line prints it and the Python package
//! returns it: one definition, so that both give the same numbers to the bit.

use serde::Serialize;

use crate::attitude::ChartSwitch;

use super::analysis::LossyInterval;
use super::{FlightLog, LogAnalysis, LogSource, Summary};

/// One chart switch as the JSON contract writes it: the charts by name, θ in degrees.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SwitchRecord {
    /// Time of the switch, s.
    pub t: f64,
    /// The chart left.
    pub from: &'static str,
    /// The chart entered.
    pub to: &'static str,
    /// θ at the switch, degrees.
    pub theta_deg: f64,
}

impl From<&ChartSwitch> for SwitchRecord {
    fn from(s: &ChartSwitch) -> Self {
        Self {
            t: s.t,
            from: s.from.name(),
            to: s.to.name(),
            theta_deg: s.theta.to_degrees(),
        }
    }
}

/// Everything an analysis says of a log but its samples: `stereoflight log`'s summary document.
#[derive(Debug, Serialize)]
pub struct AnalysisReport<'a> {
    /// Where the log came from, what was skipped and noted.
    pub source: &'a LogSource,
    /// The numbers.
    pub summary: &'a Summary,
    /// Every switch the three-regime rule made, kept or not.
    pub switch_count: u64,
    /// Switches left out of `switches` (between the first and the latest ones kept).
    pub switches_omitted: u64,
    /// The switches kept.
    pub switches: Vec<SwitchRecord>,
    /// Where Euler angles lose more digits than the analysis's bound.
    pub lossy_intervals: &'a [LossyInterval],
}

impl<'a> AnalysisReport<'a> {
    /// The report of `analysis`, made of `log`.
    pub fn of(log: &'a FlightLog, analysis: &'a LogAnalysis) -> Self {
        let switches = analysis.switch_log();
        Self {
            source: &log.source,
            summary: &analysis.summary,
            switch_count: switches.total(),
            switches_omitted: switches.omitted(),
            switches: switches.kept().iter().map(SwitchRecord::from).collect(),
            lossy_intervals: &analysis.lossy,
        }
    }
}
