//! What a user asks of the model: one request from a key, a button, a slider or a drag.
//!
//! The UI collects these while it lays out a frame, reading the model but never changing it,
//! and the app applies them all after the layout ([`AppModel::execute`]). So no panel changes
//! what a later panel of the same frame reads, and a key and the button beside it take effect
//! at the same moment: in the next frame's step.

use crate::attitude::Euler;
use crate::autopilot::Figure;

use super::{AppModel, AppSettings, SettingsError};

#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Play,
    Pause,
    /// Play when paused, pause when playing (Space).
    TogglePause,
    /// One step of both runs, then paused (N).
    SingleStep,
    /// Back to trimmed level flight (R).
    Reset,
    /// Fly a figure from trimmed level flight, and play (1–6, the figure buttons).
    StartFigure(Figure),
    /// Put the aircraft at this attitude, paused (teach mode's sliders and drags).
    SetAttitude(Euler),
    /// New settings (aircraft, trim speed, scheme, Θ, hysteresis, compare mode).
    Apply(AppSettings),
    /// Simulated seconds per second of wall time.
    SetTimeScale(f64),
    /// Look back at a history sample (pauses); `None` returns to the present.
    ScrubTo(Option<usize>),
    /// Replay a flight log instead of the live flight.
    OpenLog(Box<crate::log::FlightLog>),
    /// Back to the live flight.
    CloseLog,
    /// Put the log's playhead at this time, s (pauses).
    SeekLog(f64),
    /// Follow this lesson of [`AppModel::lessons`] (`None`: none).
    FollowLesson(Option<usize>),
    /// Start the followed lesson's goals again.
    RestartLesson,
    /// Follow a live vehicle (an address as `stereoflight live` takes it), in this frame
    /// (`None`: chosen by its type), in place of the simulation.
    ConnectLive(
        crate::live::LiveAddress,
        Option<crate::log::body_frame::BodyFrame>,
    ),
    /// Stop following it: back to the simulation.
    DisconnectLive,
    /// Follow this system of those heard on the live link.
    FollowLiveSystem(u32),
    /// Show the live stream in this body frame (`None`: chosen by the vehicle's type), the
    /// samples so far turned into it, the link kept.
    SetLiveFrame(Option<crate::log::body_frame::BodyFrame>),
}

impl AppModel {
    /// Carries out `command`. A refused settings change or time scale leaves the model as it
    /// was and says why.
    pub fn execute(&mut self, command: Command) -> Result<(), SettingsError> {
        match command {
            Command::Play => self.play(),
            Command::Pause => self.pause(),
            Command::TogglePause if self.paused() => self.play(),
            Command::TogglePause => self.pause(),
            Command::SingleStep => self.single_step(),
            Command::Reset => self.reset(),
            Command::StartFigure(figure) => {
                self.start_figure(figure);
                self.play();
            }
            Command::SetAttitude(euler) => {
                self.pause();
                self.set_attitude(euler);
            }
            Command::Apply(settings) => self.apply(settings)?,
            Command::SetTimeScale(scale) => self.set_time_scale(scale)?,
            Command::ScrubTo(index) => self.scrub_to(index),
            Command::OpenLog(log) => self.open_log(*log),
            Command::CloseLog => self.close_log(),
            Command::SeekLog(t) => self.seek_log(t),
            Command::FollowLesson(index) => self.lessons.follow(index),
            Command::RestartLesson => self.lessons.restart(),
            Command::ConnectLive(address, frame) => self.connect_live(
                &address.to_string(),
                crate::live::LiveConfig {
                    frame,
                    ..Default::default()
                },
            ),
            Command::DisconnectLive => self.disconnect_live(),
            Command::FollowLiveSystem(system) => self.follow_live_system(system),
            Command::SetLiveFrame(frame) => self.set_live_frame(frame),
        }
        Ok(())
    }
}
