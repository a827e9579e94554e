//! A vehicle followed live in place of the simulation: its stream ([`LiveStream`]) fed with the
//! bytes the platform reads (natively a link's thread, in the browser a WebSocket), its
//! samples shown through the same [`Replay`] a log is, growing, the playhead at the latest
//! sample, so every view, readout, plot and the switch log follow the vehicle.

use crate::live::{LinkHealth, LinkState, LiveConfig, LiveStatus, LiveStream};
use crate::log::body_frame::BodyFrame;

use super::replay::Replay;

/// The views keep the last two minutes of a live stream (30 000 samples at 250 Hz): the plots'
/// span; the stream itself keeps [`LiveConfig::window_s`] for a recording.
pub const VIEW_WINDOW_S: f64 = 120.0;

/// A live source being followed.
pub struct LiveSession {
    address: String,
    stream: LiveStream,
    health: LinkHealth,
    /// The stream's samples taken into the replay: its generation and how many.
    synced: (u64, u64),
}

impl LiveSession {
    /// Where it comes from, as the user gave it.
    pub fn address(&self) -> &str {
        &self.address
    }

    /// The stream: systems, counts, frame, notes.
    pub fn stream(&self) -> &LiveStream {
        &self.stream
    }

    /// The link's dropouts so far.
    pub fn dropouts(&self) -> u64 {
        self.health.dropouts()
    }

    /// Seconds since the last message at `now`.
    pub fn last_message_age(&self, now: f64) -> Option<f64> {
        self.health.last_message_age(now)
    }
}

/// The address and the counts: a stream's samples would fill a screen.
impl std::fmt::Debug for LiveSession {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveSession")
            .field("address", &self.address)
            .field("counts", &self.stream.counts())
            .finish()
    }
}

impl super::AppModel {
    /// Follows a live source from now on, in place of the simulation (which waits, paused, as a
    /// log's replay makes it wait); a log or another source shown before is closed.
    pub fn connect_live(&mut self, address: &str, config: LiveConfig) {
        self.close_log();
        if self.replay.is_none() {
            self.live_was_running = !self.paused();
        }
        self.pause();
        let config = LiveConfig {
            analysis: crate::log::AnalysisConfig {
                switching: self.sim.config().switching,
                ..config.analysis
            },
            ..config
        };
        self.live = Some(LiveSession {
            address: address.to_string(),
            stream: LiveStream::new(config),
            health: LinkHealth::default(),
            synced: (0, 0),
        });
    }

    /// Stops following the live source: back to the simulation as it was.
    pub fn disconnect_live(&mut self) {
        self.close_log();
    }

    /// The live source followed, if any.
    pub fn live(&self) -> Option<&LiveSession> {
        self.live.as_ref()
    }

    /// The link's news at `now` (seconds on the caller's clock).
    pub fn live_link_state(&mut self, state: LinkState, now: f64) {
        if let Some(live) = &mut self.live {
            live.health.set_state(state, now);
        }
    }

    /// Bytes from the live source at `now`: decoded, and the new samples shown at once.
    pub fn feed_live(&mut self, bytes: &[u8], now: f64) {
        let Some(live) = &mut self.live else {
            return;
        };
        let frames = live.stream.counts().link.frames;
        live.stream.feed(bytes);
        let new_frames = live.stream.counts().link.frames - frames;
        live.health.arrived(new_frames as usize, now);
        self.sync_live();
    }

    /// Shows the live stream in `frame` from now on (`None`: the frame the vehicle's type
    /// chooses): the samples kept so far are turned into it, and the views, the charts and
    /// the switch log go on from them; the link stays as it is.
    pub fn set_live_frame(&mut self, frame: Option<BodyFrame>) {
        if let Some(live) = &mut self.live {
            live.stream.set_frame(frame);
            self.sync_live();
        }
    }

    /// Follows another of the systems heard on the link.
    pub fn follow_live_system(&mut self, system: u32) {
        if let Some(live) = &mut self.live {
            live.stream.follow_system(system);
            self.sync_live();
        }
    }

    /// The link's status at `now`.
    pub fn live_status(&self, now: f64) -> Option<LiveStatus> {
        self.live.as_ref().map(|l| l.health.status(now))
    }

    /// The stream received so far as this program's CSV (what `stereoflight log` and the app
    /// read), or `None` before the first sample.
    pub fn live_recording(&self) -> Option<String> {
        let live = self.live.as_ref()?;
        let log = live.stream.to_log(&live.address)?;
        let mut text = Vec::new();
        let comments = vec![format!(
            "stereoflight live recording of {}, {} samples",
            live.address,
            log.len()
        )];
        crate::log::csv_file::write(&log, &comments, &mut text).ok()?;
        String::from_utf8(text).ok()
    }

    /// The stream's new samples into the replay the views read (made again when the stream's
    /// kept samples changed rather than grew).
    fn sync_live(&mut self) {
        let Some(live) = &mut self.live else {
            return;
        };
        let generation = live.stream.generation();
        let seen = live.stream.counts().samples;
        let rebuild =
            live.synced.0 != generation || self.replay.as_ref().is_none_or(|r| !r.is_live());
        if rebuild {
            self.replay = live
                .stream
                .growing_log(&live.address)
                .map(|log| Replay::live(log, self.sim.config().switching));
        } else if let Some(replay) = &mut self.replay {
            replay.append(live.stream.samples_after(live.synced.1), VIEW_WINDOW_S);
        }
        live.synced = (generation, seen);
    }
}
