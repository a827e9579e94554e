//! The pilot's three input devices, read once a frame: the keyboard's stick, the gamepads and
//! joysticks, and the touch controls of phones and tablets. Their buttons' actions and notices
//! come out at once; their axes are fused into one set of controls
//! ([`input_mapping::fuse`](crate::input_mapping::fuse), a pure function) once the actions
//! have been applied, since a button may have taken the controls from a figure.

use eframe::egui;

use super::{gamepad, keys, touch_controls};
use crate::aircraft::ControlInputs;
use crate::input_mapping::{ButtonAction, ControlSources, fuse};
use crate::notice::Notice;

/// The input devices, and the user's settings for them.
#[derive(Default)]
pub struct Controls {
    stick: keys::Stick,
    /// Gamepads and joysticks, and the user's axis settings for them.
    pub gamepads: gamepad::Gamepads,
    /// The on-screen stick, rudder and throttle of phones and tablets.
    pub touch: touch_controls::TouchControls,
}

/// One frame's reading of every device.
pub struct FrameInput {
    /// What the gamepad's buttons asked, in order.
    pub actions: Vec<ButtonAction>,
    /// Axis problems and lost devices.
    pub notices: Vec<Notice>,
    sources: ControlSources,
}

impl Controls {
    /// Reads every device for a frame of `dt` s: the keys ramp the stick, the gamepads are
    /// polled, the touch controls take the frame's touches.
    pub fn read(&mut self, ctx: &egui::Context, dt: f64) -> FrameInput {
        let was_active = self.stick.active;
        let (keys, keys_throttle) = self.stick.update(ctx, dt);
        let pad = self.gamepads.poll(dt);
        let touch = self.touch.read(ctx, self.gamepads.active().is_some());
        FrameInput {
            actions: pad.actions,
            notices: pad.notices,
            sources: ControlSources {
                keys,
                keys_throttle,
                keys_held: self.stick.held,
                keys_moving: self.stick.active || was_active,
                pad: pad.controls,
                touch_stick: touch.stick,
                touch_throttle: touch.throttle,
            },
        }
    }
}

impl FrameInput {
    /// The deflections and the throttle the devices fly together, given whether a figure flies
    /// and the throttle now; `None` when none of them flies.
    pub fn fused(
        &self,
        figure_flying: bool,
        throttle_now: f64,
        dt: f64,
    ) -> Option<(ControlInputs, f64)> {
        fuse(&self.sources, figure_flying, throttle_now, dt)
    }
}
