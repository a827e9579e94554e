//! Keyboard flying and shortcuts. Held keys move a virtual stick that ramps toward full
//! deflection (a keyboard has no half-way), and springs back when released.

use eframe::egui::{self, Key};

use crate::aircraft::ControlInputs;

/// How far a held key deflects each control (of −1…1): a full-deflection pull at 80 m/s would
/// take the Extra far past its lift limit.
const PITCH: f64 = 0.55;
const ROLL: f64 = 0.8;
const YAW: f64 = 0.9;
/// Per second, toward the keys' target.
const RAMP: f64 = 3.0;
/// Throttle change per second while + or − is held.
const THROTTLE_RATE: f64 = 0.5;

/// The help overlay's table: keys and what they do.
pub const HELP: [(&str, &str); 12] = [
    ("Up / W", "stick forward (nose down)"),
    ("Down / S", "stick back (nose up)"),
    ("Left Right / A D", "roll left / right"),
    ("Q / E", "rudder left / right"),
    ("+ / -", "throttle up / down"),
    ("Space", "pause / play"),
    ("N", "single step (paused)"),
    ("R", "reset to trimmed level flight"),
    (
        "1 … 6",
        "loop, hammerhead, vertical roll, Immelmann, split-S, Cuban eight",
    ),
    (
        "Shift + arrows",
        "orbit the view under the mouse (move a plane)",
    ),
    ("PgUp / PgDn, wheel", "zoom the view under the mouse"),
    ("H / ?", "this help"),
];

/// One-shot commands from the keyboard.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct Shortcuts {
    pub toggle_pause: bool,
    pub step: bool,
    pub reset: bool,
    pub help: bool,
    /// 1…6 pressed: index into `Figure::ALL`.
    pub figure: Option<usize>,
}

/// The keyboard stick.
#[derive(Debug, Default, Clone, Copy)]
pub struct Stick {
    value: ControlInputs,
    /// Whether a flight key is held this frame (the keyboard pilot takes the controls).
    pub held: bool,
    /// Held, or springing back after a release.
    pub active: bool,
}

impl Stick {
    /// Reads the held keys (ignored while a text field or another widget wants them, or
    /// Shift is held for the camera) and ramps the stick; returns the deflection and the
    /// throttle change.
    pub fn update(&mut self, ctx: &egui::Context, dt: f64) -> (ControlInputs, f64) {
        let free = !ctx.egui_wants_keyboard_input();
        let (target, throttle, any) = ctx.input(|i| {
            let down =
                |keys: &[Key]| free && !i.modifiers.shift && keys.iter().any(|k| i.key_down(*k));
            let axis = |neg: &[Key], pos: &[Key]| down(pos) as i32 as f64 - down(neg) as i32 as f64;
            let pitch = axis(&[Key::ArrowUp, Key::W], &[Key::ArrowDown, Key::S]);
            let roll = axis(&[Key::ArrowLeft, Key::A], &[Key::ArrowRight, Key::D]);
            let yaw = axis(&[Key::Q], &[Key::E]);
            let throttle = axis(&[Key::Minus], &[Key::Plus, Key::Equals]);
            let any = pitch != 0.0 || roll != 0.0 || yaw != 0.0 || throttle != 0.0;
            (
                ControlInputs {
                    pitch: pitch * PITCH,
                    roll: roll * ROLL,
                    yaw: yaw * YAW,
                    throttle: 0.0,
                },
                throttle,
                any,
            )
        });
        let ramp = |v: f64, t: f64| crate::input_mapping::ramp_toward(v, t, RAMP, dt);
        self.value.pitch = ramp(self.value.pitch, target.pitch);
        self.value.roll = ramp(self.value.roll, target.roll);
        self.value.yaw = ramp(self.value.yaw, target.yaw);
        let settling = self.value.pitch != 0.0 || self.value.roll != 0.0 || self.value.yaw != 0.0;
        self.held = any;
        self.active = any || (self.active && settling);
        (self.value, throttle * THROTTLE_RATE * dt)
    }
}

/// Reads the one-shot shortcuts.
pub fn shortcuts(ctx: &egui::Context) -> Shortcuts {
    if ctx.egui_wants_keyboard_input() {
        return Shortcuts::default();
    }
    ctx.input(|i| {
        let figure_keys = [
            Key::Num1,
            Key::Num2,
            Key::Num3,
            Key::Num4,
            Key::Num5,
            Key::Num6,
        ];
        Shortcuts {
            toggle_pause: i.key_pressed(Key::Space),
            step: i.key_pressed(Key::N),
            reset: i.key_pressed(Key::R),
            help: i.key_pressed(Key::H) || i.key_pressed(Key::Questionmark),
            figure: figure_keys.iter().position(|k| i.key_pressed(*k)),
        }
    })
}
