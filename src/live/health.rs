//! How a live link is doing, in the words a user reads: connecting, live at N Hz, no data for
//! T s, or closed with the reason. The transport says when it connects and closes; the
//! messages' arrival times say the rest. Times are the caller's clock, in seconds.

use std::collections::VecDeque;

use serde::Serialize;

/// No message for this long is "no data".
pub const SILENCE_S: f64 = 1.0;

/// The rate is counted over this last stretch.
const RATE_WINDOW_S: f64 = 1.0;

/// The most arrival moments held (a flood is counted, not remembered).
const MAX_ARRIVALS: usize = 20_000;

/// What the transport last said.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "state", rename_all = "kebab-case")]
pub enum LinkState {
    /// Opening (or reopening after a loss).
    Connecting,
    /// Open: bytes may come.
    Open,
    /// Closed, and why; a link that reconnects goes back to connecting.
    Closed {
        /// In words.
        reason: String,
    },
}

/// The link's state as a user reads it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "state", rename_all = "kebab-case")]
pub enum LiveStatus {
    /// Opening, or opening again: after a close, why it closed (so that a link refused again
    /// and again says so between its tries, not only "connecting").
    Connecting {
        /// The reason the link last closed, since it was last open.
        #[serde(skip_serializing_if = "Option::is_none")]
        after: Option<String>,
    },
    /// Open, and messages arrive.
    Live {
        /// Messages a second, over the last second.
        hz: f64,
    },
    /// Open, and nothing has come yet.
    Waiting {
        /// Seconds since the link opened.
        for_s: f64,
    },
    /// Open, and nothing has come for a while.
    NoData {
        /// Seconds since the last message.
        for_s: f64,
    },
    /// Closed.
    Closed {
        /// Why.
        reason: String,
    },
}

impl std::fmt::Display for LiveStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LiveStatus::Connecting { after: None } => f.write_str("connecting"),
            LiveStatus::Connecting {
                after: Some(reason),
            } => write!(f, "connecting again (closed: {reason})"),
            LiveStatus::Live { hz } => write!(f, "live at {hz:.0} Hz"),
            LiveStatus::Waiting { .. } => f.write_str("open, waiting for data"),
            LiveStatus::NoData { for_s } => write!(f, "no data for {for_s:.1} s"),
            LiveStatus::Closed { reason } => write!(f, "closed: {reason}"),
        }
    }
}

/// The link's history, enough to say its status.
#[derive(Debug, Clone)]
pub struct LinkHealth {
    state: LinkState,
    /// Why the link last closed, until it is open again.
    closed_because: Option<String>,
    since: f64,
    /// (time, messages) of the last second's arrivals.
    arrivals: VecDeque<(f64, usize)>,
    last_message: Option<f64>,
    dropouts: u64,
    messages: u64,
}

impl Default for LinkHealth {
    fn default() -> Self {
        Self {
            state: LinkState::Connecting,
            closed_because: None,
            since: 0.0,
            arrivals: VecDeque::new(),
            last_message: None,
            dropouts: 0,
            messages: 0,
        }
    }
}

impl LinkHealth {
    /// The transport's news at `now`.
    pub fn set_state(&mut self, state: LinkState, now: f64) {
        match &state {
            LinkState::Closed { reason } => self.closed_because = Some(reason.clone()),
            LinkState::Open => self.closed_because = None,
            LinkState::Connecting => {}
        }
        if state != self.state {
            self.state = state;
            self.since = now;
        }
    }

    /// `count` messages arrived at `now`; the first after a silence of more than
    /// [`SILENCE_S`] counts a dropout.
    pub fn arrived(&mut self, count: usize, now: f64) {
        if count == 0 {
            return;
        }
        if self
            .last_message
            .is_some_and(|last| now - last.max(self.since) > SILENCE_S)
        {
            self.dropouts += 1;
        }
        self.messages += count as u64;
        self.last_message = Some(now);
        while self
            .arrivals
            .front()
            .is_some_and(|&(t, _)| now - t > RATE_WINDOW_S)
        {
            self.arrivals.pop_front();
        }
        match self.arrivals.back_mut() {
            Some((t, n)) if *t == now => *n += count,
            _ => {
                if self.arrivals.len() == MAX_ARRIVALS {
                    self.arrivals.pop_front();
                }
                self.arrivals.push_back((now, count));
            }
        }
    }

    /// The status at `now`.
    pub fn status(&self, now: f64) -> LiveStatus {
        match &self.state {
            LinkState::Connecting => LiveStatus::Connecting {
                after: self.closed_because.clone(),
            },
            LinkState::Closed { reason } => LiveStatus::Closed {
                reason: reason.clone(),
            },
            LinkState::Open => {
                let quiet_since = self.last_message.map_or(self.since, |t| t.max(self.since));
                let quiet = now - quiet_since;
                if self.last_message.is_none() {
                    LiveStatus::Waiting { for_s: quiet }
                } else if quiet > SILENCE_S {
                    LiveStatus::NoData { for_s: quiet }
                } else {
                    let recent: usize = self
                        .arrivals
                        .iter()
                        .filter(|&&(t, _)| now - t <= RATE_WINDOW_S)
                        .map(|&(_, n)| n)
                        .sum();
                    let span = RATE_WINDOW_S.min(now - self.since).max(1e-3);
                    LiveStatus::Live {
                        hz: recent as f64 / span,
                    }
                }
            }
        }
    }

    /// Times the messages stopped for more than [`SILENCE_S`] and came back.
    pub fn dropouts(&self) -> u64 {
        self.dropouts
    }

    /// Messages in all.
    pub fn messages(&self) -> u64 {
        self.messages
    }

    /// Seconds since the last message at `now`, if one came.
    pub fn last_message_age(&self, now: f64) -> Option<f64> {
        self.last_message.map(|t| now - t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_goes_from_connecting_to_live_to_no_data_and_back() {
        let mut h = LinkHealth::default();
        assert_eq!(h.status(0.0), LiveStatus::Connecting { after: None });
        assert_eq!(h.status(0.0).to_string(), "connecting");
        h.set_state(LinkState::Open, 0.0);
        assert_eq!(h.status(0.5).to_string(), "open, waiting for data");
        for i in 0..250 {
            h.arrived(1, 0.5 + f64::from(i) / 250.0);
        }
        assert_eq!(h.status(1.5).to_string(), "live at 250 Hz");
        assert_eq!(h.status(3.0).to_string(), "no data for 1.5 s");
        assert_eq!(h.status(4.0).to_string(), "no data for 2.5 s");
        assert_eq!(h.dropouts(), 0, "a silence counts when the data comes back");
        h.arrived(1, 4.1);
        assert_eq!(h.dropouts(), 1);
        assert!(matches!(h.status(4.1), LiveStatus::Live { .. }));
        h.set_state(
            LinkState::Closed {
                reason: "the vehicle closed the connection".into(),
            },
            5.0,
        );
        assert_eq!(
            h.status(5.0).to_string(),
            "closed: the vehicle closed the connection"
        );
        // Trying again says why the last try ended, until the link is open again.
        h.set_state(LinkState::Connecting, 5.25);
        assert_eq!(
            h.status(5.3).to_string(),
            "connecting again (closed: the vehicle closed the connection)"
        );
        assert_eq!(
            serde_json::to_string(&h.status(5.3)).unwrap(),
            r#"{"state":"connecting","after":"the vehicle closed the connection"}"#
        );
        h.set_state(LinkState::Open, 5.5);
        h.set_state(LinkState::Connecting, 6.0);
        assert_eq!(h.status(6.0).to_string(), "connecting");
    }
}
