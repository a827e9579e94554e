//! From a pilot's device to the controls: a gamepad's or a joystick's raw axes to pitch, roll,
//! yaw and throttle, through a dead zone and an expo curve, with axes swapped or inverted as the
//! user chose; and the ramp that makes a keyboard proportional. Pure functions over numbers, so
//! the UI (egui's keys, the browser's Gamepad API, a native gamepad crate) only hands in what
//! the device reports.
//!
//! Conventions (those of [`ControlInputs`]): pitch +1 is the stick fully back (nose up), roll +1
//! right, yaw +1 right rudder, throttle 0…1. A device's axis reads −1…1; the standard gamepad
//! mapping (W3C Gamepad, and SDL's for Xbox and PlayStation pads) has the left stick on axes 0
//! (right +1) and 1 (forward −1, back +1), the right stick on axes 2 and 3; a plain joystick
//! has roll, pitch, twist and throttle on axes 0–3.

use serde::{Deserialize, Serialize};

use crate::aircraft::ControlInputs;
use crate::autopilot::Figure;

/// Beyond this a stick control's axis does not rest at its centre (it is a trigger).
const REST_LIMIT: f64 = 0.9;

/// The largest dead zone: half the travel.
pub const MAX_DEAD_ZONE: f64 = 0.5;

/// How an axis's travel becomes a control's deflection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AxisShape {
    /// The travel around the centre that reads as 0 (0…0.5): worn sticks do not rest at 0.
    pub dead_zone: f64,
    /// 0 linear … 1 cubic: (1 − e)·x + e·x³, fine control near the centre, full travel at the end.
    pub expo: f64,
}

/// A gamepad's stick: a worn centre, fine control about it.
const PAD_SHAPE: AxisShape = AxisShape {
    dead_zone: 0.08,
    expo: 0.3,
};

impl Default for AxisShape {
    fn default() -> Self {
        PAD_SHAPE
    }
}

impl AxisShape {
    /// `raw` (−1…1; beyond is clamped, NaN reads as centred) through the dead zone, rescaled
    /// so the deflection still reaches ±1, then the expo curve. Odd, monotonic, and 0 inside
    /// the dead zone.
    pub fn apply(&self, raw: f64) -> f64 {
        if !raw.is_finite() {
            return 0.0;
        }
        let dead = self.dead_zone.clamp(0.0, MAX_DEAD_ZONE);
        let expo = self.expo.clamp(0.0, 1.0);
        let x = raw.clamp(-1.0, 1.0);
        let beyond = (x.abs() - dead).max(0.0) / (1.0 - dead);
        let shaped = (1.0 - expo) * beyond + expo * beyond.powi(3);
        shaped.copysign(x) * f64::from(u8::from(beyond > 0.0))
    }
}

/// Which axis drives a control, and which way.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct AxisBinding {
    /// The device's axis number, from 0.
    pub axis: usize,
    /// Read it the other way round.
    pub invert: bool,
}

impl AxisBinding {
    /// Axis `axis`, as it reads.
    pub const fn new(axis: usize) -> Self {
        Self {
            axis,
            invert: false,
        }
    }

    /// Axis `axis`, inverted.
    pub const fn inverted(axis: usize) -> Self {
        Self { axis, invert: true }
    }
}

/// What each source of control gives in one frame: the keyboard, a gamepad or joystick, and a
/// phone's touch controls.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlSources {
    /// The keyboard's stick, ramped (−1…1 each), and its throttle change this frame.
    pub keys: ControlInputs,
    pub keys_throttle: f64,
    /// A flight key is held now.
    pub keys_held: bool,
    /// The keyboard's stick was moving this frame or the last (springing back after a release).
    pub keys_moving: bool,
    /// The gamepad's or joystick's controls, while one is plugged in.
    pub pad: Option<MappedControls>,
    /// The touch stick (−1…1 each) while the touch controls are shown, and the throttle a finger
    /// on its slider sets (0…1).
    pub touch_stick: Option<ControlInputs>,
    pub touch_throttle: Option<f64>,
}

/// The pilot's controls this frame from every source together: the stick's deflection (each
/// axis the sum of the sources', within ±1) and the throttle's change, given the throttle
/// `now`, over `dt` seconds; `None` when none of them flies.
///
/// A held key, a stick out of its dead zone, a finger on the touch stick or on the throttle
/// takes the controls, from a figure too (`figure_flying`); a centred pad or touch stick and the
/// keys' stick springing back only move the controls of a flight already flown by hand, so that
/// a figure just started is not taken over by a device at rest.
///
/// ```
/// use stereoflight::aircraft::ControlInputs;
/// use stereoflight::input_mapping::{ControlSources, MappedControls, fuse};
///
/// let pad = MappedControls { pitch: Some(0.0), roll: Some(0.0), ..Default::default() };
/// let at_rest = ControlSources { pad: Some(pad), ..Default::default() };
/// assert_eq!(fuse(&at_rest, true, 0.6, 0.02), None, "a pad at rest leaves the figure flying");
/// let pulled = ControlSources {
///     pad: Some(MappedControls { pitch: Some(0.8), ..pad }),
///     keys: ControlInputs { pitch: 0.5, ..Default::default() },
///     keys_held: true,
///     ..Default::default()
/// };
/// let (stick, _) = fuse(&pulled, true, 0.6, 0.02).unwrap();
/// assert_eq!(stick.pitch, 1.0, "the sum, within the stick's travel");
/// ```
pub fn fuse(
    sources: &ControlSources,
    figure_flying: bool,
    now: f64,
    dt: f64,
) -> Option<(ControlInputs, f64)> {
    let zero = ControlInputs::default();
    let deflected = |c: &ControlInputs| c.pitch != 0.0 || c.roll != 0.0 || c.yaw != 0.0;
    let device_flies = sources.pad.is_some_and(|c| c.deflected())
        || sources.touch_stick.as_ref().is_some_and(deflected)
        || sources.touch_throttle.is_some();
    let device_present = sources.pad.is_some() || sources.touch_stick.is_some();
    let manual = !figure_flying;
    if !(sources.keys_held || device_flies || ((sources.keys_moving || device_present) && manual)) {
        return None;
    }
    let both = |a: f64, b: f64, c: f64| (a + b + c).clamp(-1.0, 1.0);
    let pad = sources.pad.map_or(zero, |c| c.over(zero));
    let touch = sources.touch_stick.unwrap_or(zero);
    let keys = sources.keys;
    let stick = ControlInputs {
        pitch: both(keys.pitch, pad.pitch, touch.pitch),
        roll: both(keys.roll, pad.roll, touch.roll),
        yaw: both(keys.yaw, pad.yaw, touch.yaw),
        throttle: 0.0,
    };
    let mut throttle = sources.keys_throttle;
    if let Some(c) = sources.pad {
        throttle +=
            c.throttle.map_or(0.0, |lever| lever - now) + c.throttle_push * THROTTLE_RATE * dt;
    }
    if let Some(slider) = sources.touch_throttle {
        throttle = slider - now;
    }
    Some((stick, throttle))
}

/// Which axes fly the aircraft: the user's settings for one kind of device.
///
/// A standard gamepad, its left stick pulled back two thirds of the way: nose up, shaped by
/// the dead zone and the expo curve; the stick at rest is no deflection.
///
/// ```
/// use stereoflight::input_mapping::StickMapping;
///
/// let pad = StickMapping::for_device("standard", 4);
/// let (pulled, problems) = pad.read(&[0.0, 0.66, 0.0, 0.0]);
/// assert!(problems.is_empty());
/// let pitch = pulled.pitch.unwrap();
/// assert!(pitch > 0.4 && pitch < 0.66, "{pitch}");
/// let (rest, _) = pad.read(&[0.02, -0.03, 0.0, 0.0]);
/// assert_eq!((rest.pitch, rest.roll), (Some(0.0), Some(0.0)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StickMapping {
    /// Stick back (+1) is nose up.
    pub pitch: Option<AxisBinding>,
    /// Right is +1.
    pub roll: Option<AxisBinding>,
    /// Right rudder is +1.
    pub yaw: Option<AxisBinding>,
    /// −1…1 read as idle…full (after inversion).
    pub throttle: Option<AxisBinding>,
    /// The shape of the stick axes (the throttle is taken linearly, without a dead zone).
    pub shape: AxisShape,
    /// How the throttle axis is read: a lever's position, or a sprung stick's push.
    #[serde(default)]
    pub throttle_mode: ThrottleMode,
}

/// A throttle lever stays where it is put, so its position is the throttle; a gamepad's stick
/// springs back to the centre, so its push moves the throttle (as + and − do on the keys) and
/// letting go keeps it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum ThrottleMode {
    /// −1…1 (after inversion) is idle…full.
    #[default]
    Position,
    /// Full push (+1, after inversion and the dead zone) moves the throttle at
    /// [`THROTTLE_RATE`] per second.
    Rate,
}

/// Throttle change per second at a full push of a sprung throttle stick (that of the + key).
pub const THROTTLE_RATE: f64 = 0.5;

/// What was wrong with a device's axes this time (each said once by the UI, not every frame).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AxisProblem {
    /// A control bound to an axis the device does not have.
    #[error("{control} is set to axis {axis}, but the device has {}; it reads as centred", axes_text(*.axes))]
    Missing {
        /// The control.
        control: &'static str,
        /// Its axis.
        axis: usize,
        /// How many the device has.
        axes: usize,
    },
    /// A stick control's axis that rests at an end when the device appears: a trigger (or a
    /// lever) reported as an axis, which would hold the control fully over.
    #[error(
        "{control} is set to axis {axis}, which rests at {value:+.2} (a trigger reported as an axis?); it is left out until you choose its axis in the Controls panel"
    )]
    OffCentre {
        /// The control.
        control: &'static str,
        /// Its axis.
        axis: usize,
        /// What it read.
        value: f64,
    },
    /// An axis that reported NaN or infinity (a broken driver).
    #[error("axis {axis} reads {value}, not a number in −1…1; it reads as centred")]
    NotFinite {
        /// The axis.
        axis: usize,
        /// What it read, as text.
        value: String,
    },
}

/// "no axes", "one axis (0)", "4 axes (0–3)".
fn axes_text(axes: usize) -> String {
    match axes {
        0 => "no axes".to_string(),
        1 => "one axis (0)".to_string(),
        n => format!("{n} axes (0–{})", n - 1),
    }
}

impl StickMapping {
    /// The standard gamepad layout: left stick pitch (back, +1, is nose up) and roll, right
    /// stick yaw (across) and throttle (pushed up is more: the axis reads −1 up, so it is
    /// inverted; the stick springs back, so it moves the throttle rather than setting it).
    pub const fn standard_gamepad() -> Self {
        Self {
            pitch: Some(AxisBinding::new(1)),
            roll: Some(AxisBinding::new(0)),
            yaw: Some(AxisBinding::new(2)),
            throttle: Some(AxisBinding::inverted(3)),
            shape: PAD_SHAPE,
            throttle_mode: ThrottleMode::Rate,
        }
    }

    /// A plain joystick: roll, pitch (pulled back, +1, is nose up), twist for the rudder, and
    /// the throttle lever (forward, −1, is full), on axes 0–3.
    pub const fn joystick() -> Self {
        // The same axes as the standard pad; a joystick's longer travel wants less of both,
        // and its lever stays where it is put.
        Self {
            shape: AxisShape {
                dead_zone: 0.03,
                expo: 0.2,
            },
            throttle_mode: ThrottleMode::Position,
            ..Self::standard_gamepad()
        }
    }

    /// Each control's binding, by name, in the order the settings panel lists them.
    pub fn bindings_mut(&mut self) -> [(&'static str, &mut Option<AxisBinding>); 4] {
        [
            ("pitch", &mut self.pitch),
            ("roll", &mut self.roll),
            ("yaw", &mut self.yaw),
            ("throttle", &mut self.throttle),
        ]
    }

    /// The layout for a device as the browser's Gamepad API (and gilrs) describe it: its
    /// `mapping` ("standard" for a pad the browser knows, "" for anything else) and its number
    /// of axes. An unknown device is taken as a joystick; controls beyond its axes are left to
    /// the keyboard (a two-axis stick flies pitch and roll only).
    pub fn for_device(mapping: &str, axes: usize) -> Self {
        InputSettings::default().for_device(mapping, axes)
    }

    /// The stick controls (pitch, roll, yaw) whose axis reads beyond ±0.9 now: read when a
    /// device appears, where a stick rests at its centre and a trigger at an end.
    pub fn off_centre(&self, axes: &[f64]) -> Vec<AxisProblem> {
        [
            ("pitch", self.pitch),
            ("roll", self.roll),
            ("yaw", self.yaw),
        ]
        .into_iter()
        .filter_map(|(control, binding)| {
            let b = binding?;
            let value = *axes.get(b.axis)?;
            (value.is_finite() && value.abs() > REST_LIMIT).then_some(AxisProblem::OffCentre {
                control,
                axis: b.axis,
                value,
            })
        })
        .collect()
    }

    /// The controls the device's `axes` ask for, and what was wrong with them. A control with
    /// no usable axis is `None` (the keyboard or the trim keeps it).
    pub fn read(&self, axes: &[f64]) -> (MappedControls, Vec<AxisProblem>) {
        let mut problems = Vec::new();
        let mut take = |control: &'static str, binding: Option<AxisBinding>| -> Option<f64> {
            let b = binding?;
            let Some(&raw) = axes.get(b.axis) else {
                problems.push(AxisProblem::Missing {
                    control,
                    axis: b.axis,
                    axes: axes.len(),
                });
                return None;
            };
            if !raw.is_finite() {
                problems.push(AxisProblem::NotFinite {
                    axis: b.axis,
                    value: raw.to_string(),
                });
                return None;
            }
            Some(if b.invert { -raw } else { raw })
        };
        let pitch = take("pitch", self.pitch).map(|v| self.shape.apply(v));
        let roll = take("roll", self.roll).map(|v| self.shape.apply(v));
        let yaw = take("yaw", self.yaw).map(|v| self.shape.apply(v));
        let throttle_axis = take("throttle", self.throttle);
        let (throttle, throttle_push) = match self.throttle_mode {
            ThrottleMode::Position => {
                (throttle_axis.map(|v| 0.5 * (v.clamp(-1.0, 1.0) + 1.0)), 0.0)
            }
            ThrottleMode::Rate => (None, throttle_axis.map_or(0.0, |v| self.shape.apply(v))),
        };
        (
            MappedControls {
                pitch,
                roll,
                yaw,
                throttle,
                throttle_push,
            },
            problems,
        )
    }
}

/// The controls a device gives, each `None` where it gives none.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MappedControls {
    /// −1…1, back is nose up.
    pub pitch: Option<f64>,
    /// −1…1, right is +.
    pub roll: Option<f64>,
    /// −1…1, right rudder is +.
    pub yaw: Option<f64>,
    /// 0…1, from a lever.
    pub throttle: Option<f64>,
    /// −1…1, from a sprung stick: the throttle moves at `throttle_push ·` [`THROTTLE_RATE`] per
    /// second.
    pub throttle_push: f64,
}

impl MappedControls {
    /// Over `base` (the trim, or the keyboard's): each control the device gives replaces it.
    /// (A sprung throttle stick's push is a rate: the caller applies it over time.)
    pub fn over(&self, base: ControlInputs) -> ControlInputs {
        ControlInputs {
            pitch: self.pitch.unwrap_or(base.pitch),
            roll: self.roll.unwrap_or(base.roll),
            yaw: self.yaw.unwrap_or(base.yaw),
            throttle: self.throttle.unwrap_or(base.throttle),
        }
    }

    /// Whether the stick is out of its dead zone on pitch, roll or yaw: the pilot is flying
    /// (and takes over from a figure, as a held key does).
    pub fn deflected(&self) -> bool {
        [self.pitch, self.roll, self.yaw]
            .iter()
            .any(|c| c.is_some_and(|v| v != 0.0))
    }
}

/// What a device's button does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ButtonAction {
    /// Start this figure (the autopilot flies it).
    Figure(Figure),
    TogglePause,
    /// Back to trimmed level flight.
    Reset,
    /// The autopilot off: the pilot takes the controls where the figure left them.
    TakeOver,
}

impl ButtonAction {
    /// What the button does, as the settings panel and the help say it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Figure(f) => f.name(),
            Self::TogglePause => "pause / play",
            Self::Reset => "reset",
            Self::TakeOver => "autopilot off (take over)",
        }
    }
}

/// Which button does what, for one kind of device.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ButtonMapping {
    /// (button number, action).
    pub actions: Vec<(usize, ButtonAction)>,
}

impl ButtonMapping {
    /// The standard pad (Xbox names; PlayStation's are ✕ ○ □ △): the figures on A, X, Y and
    /// the D-pad, B takes over, Start pauses, Back resets.
    pub fn standard_gamepad() -> Self {
        use ButtonAction::*;
        Self {
            actions: vec![
                (0, Figure(crate::autopilot::Figure::Loop)),
                (2, Figure(crate::autopilot::Figure::Hammerhead)),
                (3, Figure(crate::autopilot::Figure::VerticalRoll)),
                (12, Figure(crate::autopilot::Figure::Immelmann)),
                (13, Figure(crate::autopilot::Figure::SplitS)),
                (15, Figure(crate::autopilot::Figure::CubanEight)),
                (1, TakeOver),
                (9, TogglePause),
                (8, Reset),
            ],
        }
    }

    /// A plain joystick: the trigger takes over, the thumb button pauses, buttons 2–7 start
    /// the six figures, button 8 resets.
    pub fn joystick() -> Self {
        use ButtonAction::*;
        let mut actions = vec![(0, TakeOver), (1, TogglePause), (8, Reset)];
        actions.extend(
            crate::autopilot::Figure::ALL
                .iter()
                .enumerate()
                .map(|(i, f)| (2 + i, Figure(*f))),
        );
        Self { actions }
    }

    /// The layout for a device whose Gamepad API `mapping` is this.
    pub fn for_device(mapping: &str) -> Self {
        if mapping == "standard" {
            Self::standard_gamepad()
        } else {
            Self::joystick()
        }
    }

    /// The actions of the buttons pressed since `before` (a button held down acts once).
    pub fn pressed(&self, before: &[bool], now: &[bool]) -> Vec<ButtonAction> {
        self.actions
            .iter()
            .filter(|(b, _)| now.get(*b) == Some(&true) && before.get(*b) != Some(&true))
            .map(|(_, a)| *a)
            .collect()
    }
}

/// The user's axis settings, one mapping per kind of device, kept across runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputSettings {
    /// For pads the system knows (the standard mapping).
    pub gamepad: StickMapping,
    /// For anything else (joysticks, pads without a known mapping).
    pub joystick: StickMapping,
}

impl Default for InputSettings {
    fn default() -> Self {
        Self {
            gamepad: StickMapping::standard_gamepad(),
            joystick: StickMapping::joystick(),
        }
    }
}

impl InputSettings {
    /// The mapping for a device of this `mapping`, its controls beyond `axes` left to the
    /// keyboard.
    pub fn for_device(&self, mapping: &str, axes: usize) -> StickMapping {
        let mut layout = if mapping == "standard" {
            self.gamepad
        } else {
            self.joystick
        };
        for (_, binding) in layout.bindings_mut() {
            if binding.is_some_and(|b| b.axis >= axes) {
                *binding = None;
            }
        }
        layout
    }

    /// The mapping the user edits for a device of this `mapping`.
    pub fn for_kind_mut(&mut self, mapping: &str) -> &mut StickMapping {
        if mapping == "standard" {
            &mut self.gamepad
        } else {
            &mut self.joystick
        }
    }
}

/// One frame of a ramped control: `current` moves toward `target` by at most `rate · dt`, so a
/// key held down deflects the surface over a moment instead of slamming it. A `dt` that is not
/// a finite non-negative number moves nothing.
pub fn ramp_toward(current: f64, target: f64, rate: f64, dt: f64) -> f64 {
    if !(dt.is_finite() && dt >= 0.0 && rate.is_finite() && rate >= 0.0 && target.is_finite()) {
        return current;
    }
    let step = rate * dt;
    let gap = target - current;
    if gap.abs() <= step {
        // Exactly there (current + gap can miss target by a rounding).
        target
    } else {
        current + step.copysign(gap)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_sources_fly_together_and_a_device_at_rest_leaves_a_figure_alone() {
        let zero = ControlInputs::default();
        let centred = Some(zero);
        // The touch controls shown, nothing held: a figure flies on; a hand-flown flight's
        // controls are set (to the trim).
        let shown = ControlSources {
            touch_stick: centred,
            ..Default::default()
        };
        assert_eq!(fuse(&shown, true, 0.5, 0.02), None);
        assert_eq!(fuse(&shown, false, 0.5, 0.02), Some((zero, 0.0)));
        // A finger on the throttle takes it to the slider, figure or not.
        let throttle = ControlSources {
            touch_stick: centred,
            touch_throttle: Some(0.9),
            ..Default::default()
        };
        let (_, change) = fuse(&throttle, true, 0.5, 0.02).unwrap();
        assert!((change - 0.4).abs() < 1e-12);
        // The keys' stick springing back moves a hand-flown flight only.
        let settling = ControlSources {
            keys: ControlInputs { roll: 0.2, ..zero },
            keys_moving: true,
            ..Default::default()
        };
        assert_eq!(fuse(&settling, true, 0.5, 0.02), None);
        let (stick, _) = fuse(&settling, false, 0.5, 0.02).unwrap();
        assert_eq!(stick.roll, 0.2);
        // A sprung throttle stick pushed: the throttle moves at its rate over dt.
        let pushed = ControlSources {
            pad: Some(MappedControls {
                throttle_push: 1.0,
                ..Default::default()
            }),
            ..Default::default()
        };
        let (_, change) = fuse(&pushed, false, 0.5, 0.1).unwrap();
        assert!((change - THROTTLE_RATE * 0.1).abs() < 1e-12);
    }

    #[test]
    fn the_dead_zone_holds_the_centre_and_the_ends_reach_full_travel() {
        let shape = AxisShape {
            dead_zone: 0.1,
            expo: 0.0,
        };
        assert_eq!(shape.apply(0.05), 0.0);
        assert_eq!(shape.apply(-0.1), 0.0);
        assert!((shape.apply(0.55) - 0.5).abs() < 1e-15);
        assert_eq!(shape.apply(1.0), 1.0);
        assert_eq!(shape.apply(-3.0), -1.0, "clamped");
        assert_eq!(shape.apply(f64::NAN), 0.0);
        let cubic = AxisShape {
            dead_zone: 0.0,
            expo: 1.0,
        };
        assert!((cubic.apply(0.5) - 0.125).abs() < 1e-15);
    }

    #[test]
    fn the_standard_pad_flies_back_for_up_and_up_for_more_throttle() {
        // Left stick pulled back (+1 on axis 1), a little right; right stick pushed up (−1).
        let (c, problems) = StickMapping::standard_gamepad().read(&[0.5, 1.0, 0.0, -1.0]);
        assert!(problems.is_empty());
        assert_eq!(c.pitch, Some(1.0), "stick back: nose up");
        assert!(c.roll.unwrap() > 0.0);
        assert_eq!(c.yaw, Some(0.0));
        assert_eq!(
            c.throttle, None,
            "a sprung stick does not set the throttle…"
        );
        assert_eq!(c.throttle_push, 1.0, "…it pushes it up");
        assert!(c.deflected());
        let (idle, _) = StickMapping::standard_gamepad().read(&[0.0, -1.0, 0.0, 1.0]);
        assert_eq!((idle.pitch, idle.throttle_push), (Some(-1.0), -1.0));
        let (centred, _) = StickMapping::standard_gamepad().read(&[0.02, -0.05, 0.0, 0.9]);
        assert!(!centred.deflected(), "inside the dead zone, throttle aside");
        // A joystick's lever is a position: forward (−1) is full, back idle.
        let (lever, _) = StickMapping::joystick().read(&[0.0, 0.0, 0.0, -1.0]);
        assert_eq!((lever.throttle, lever.throttle_push), (Some(1.0), 0.0));
    }

    #[test]
    fn a_trigger_reported_as_an_axis_is_found_at_rest() {
        // A pad without the standard mapping (Firefox on Linux): LT on axis 2 rests at −1.
        let found = StickMapping::joystick().off_centre(&[0.01, -0.02, -1.0, 0.3, 0.0, -1.0]);
        assert_eq!(
            found,
            vec![AxisProblem::OffCentre {
                control: "yaw",
                axis: 2,
                value: -1.0
            }]
        );
        assert!(found[0].to_string().starts_with(
            "yaw is set to axis 2, which rests at -1.00 (a trigger reported as an axis?)"
        ));
        assert!(
            StickMapping::standard_gamepad()
                .off_centre(&[0.0, 0.0, 0.0, -1.0])
                .is_empty(),
            "the throttle may rest anywhere"
        );
    }

    #[test]
    fn a_button_acts_once_when_pressed_and_not_while_held() {
        let pad = ButtonMapping::standard_gamepad();
        let mut now = vec![false; 17];
        now[2] = true;
        assert_eq!(
            pad.pressed(&[false; 17], &now),
            vec![ButtonAction::Figure(Figure::Hammerhead)]
        );
        assert!(pad.pressed(&now, &now).is_empty(), "held");
        assert!(pad.pressed(&now, &[false; 17]).is_empty(), "released");
        // A device with fewer buttons than the layout, or a new one (no "before").
        assert_eq!(
            pad.pressed(&[], &[true]),
            vec![ButtonAction::Figure(Figure::Loop)]
        );
        let stick = ButtonMapping::for_device("");
        let mut trigger = vec![false; 12];
        trigger[0] = true;
        trigger[7] = true;
        assert_eq!(
            stick.pressed(&[], &trigger),
            vec![
                ButtonAction::TakeOver,
                ButtonAction::Figure(Figure::CubanEight)
            ]
        );
        // Every figure, pause, reset and take-over has a button on both layouts.
        for layout in [ButtonMapping::standard_gamepad(), ButtonMapping::joystick()] {
            assert_eq!(layout.actions.len(), 9);
            for f in Figure::ALL {
                assert!(
                    layout
                        .actions
                        .iter()
                        .any(|(_, a)| *a == ButtonAction::Figure(f))
                );
            }
        }
    }

    #[test]
    fn the_users_settings_survive_a_round_trip_and_fit_the_device() {
        let mut settings = InputSettings::default();
        settings.for_kind_mut("").pitch = Some(AxisBinding::inverted(3));
        settings.gamepad.shape.expo = 0.6;
        let text = serde_json::to_string(&settings).unwrap();
        let back: InputSettings = serde_json::from_str(&text).unwrap();
        assert_eq!(back, settings);
        assert_eq!(back.for_device("", 4).pitch, Some(AxisBinding::inverted(3)));
        assert_eq!(back.for_device("", 3).pitch, None, "axis 3 of three");
        assert_eq!(back.for_device("standard", 4).shape.expo, 0.6);
    }

    #[test]
    fn odd_devices_are_named_and_read_as_centred() {
        // One axis only, and a broken driver's NaN on it.
        let (c, problems) = StickMapping::joystick().read(&[f64::NAN]);
        assert_eq!(c, MappedControls::default());
        assert_eq!(problems.len(), 4);
        assert_eq!(
            problems[0].to_string(),
            "pitch is set to axis 1, but the device has one axis (0); it reads as centred"
        );
        assert_eq!(
            problems[1].to_string(),
            "axis 0 reads NaN, not a number in −1…1; it reads as centred"
        );
        let base = ControlInputs {
            pitch: 0.1,
            roll: 0.0,
            yaw: 0.0,
            throttle: 0.4,
        };
        assert_eq!(c.over(base), base, "the trim keeps every control");
    }

    #[test]
    fn a_device_gets_the_layout_its_mapping_and_axes_allow() {
        assert_eq!(
            StickMapping::for_device("standard", 4),
            StickMapping::standard_gamepad()
        );
        assert_eq!(StickMapping::for_device("", 4), StickMapping::joystick());
        let two = StickMapping::for_device("", 2);
        assert!(two.pitch.is_some() && two.roll.is_some());
        assert!(two.yaw.is_none() && two.throttle.is_none());
        let (c, problems) = two.read(&[0.0, 1.0]);
        assert!(problems.is_empty(), "{problems:?}");
        assert_eq!((c.pitch, c.yaw), (Some(1.0), None));
        assert_eq!(
            StickMapping::for_device("standard", 0).read(&[]).0,
            MappedControls::default()
        );
    }

    #[test]
    fn a_ramp_moves_at_its_rate_and_stops_at_the_target() {
        assert_eq!(ramp_toward(0.0, 1.0, 3.0, 0.1), 0.30000000000000004);
        assert_eq!(ramp_toward(0.9, 1.0, 3.0, 0.1), 1.0);
        assert_eq!(ramp_toward(0.5, 0.0, 3.0, f64::NAN), 0.5);
        assert_eq!(ramp_toward(0.5, f64::NAN, 3.0, 0.1), 0.5);
    }

    proptest! {
        #[test]
        fn shaping_is_odd_monotonic_and_bounded(
            a in -1.5f64..1.5, b in -1.5f64..1.5, dead in 0.0f64..0.5, expo in 0.0f64..1.0
        ) {
            let shape = AxisShape { dead_zone: dead, expo };
            let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
            prop_assert!(shape.apply(lo) <= shape.apply(hi));
            prop_assert_eq!(shape.apply(-a), -shape.apply(a));
            prop_assert!(shape.apply(a).abs() <= 1.0);
            if a.abs() <= dead {
                prop_assert_eq!(shape.apply(a), 0.0);
            }
        }

        #[test]
        fn inverting_an_axis_mirrors_its_control(v in -1.0f64..1.0) {
            let mut mapping = StickMapping::standard_gamepad();
            let (plain, _) = mapping.read(&[v, 0.0, 0.0, 0.0]);
            mapping.roll = Some(AxisBinding::inverted(0));
            let (inverted, _) = mapping.read(&[v, 0.0, 0.0, 0.0]);
            prop_assert_eq!(inverted.roll.unwrap(), -plain.roll.unwrap());
        }

        #[test]
        fn a_ramp_never_overshoots(current in -1.0f64..1.0, target in -1.0f64..1.0, dt in 0.0f64..1.0) {
            let next = ramp_toward(current, target, 3.0, dt);
            let (lo, hi) = if current <= target { (current, target) } else { (target, current) };
            prop_assert!(next >= lo && next <= hi);
            prop_assert!((next - current).abs() <= 3.0 * dt + 1e-15);
        }
    }
}
