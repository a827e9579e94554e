//! Gamepads and joysticks: what the platform reports (the browser's Gamepad API, `gilrs`
//! natively), read each frame into the same [`DeviceReading`] and flown through the core's
//! [`input_mapping`](crate::input_mapping).
//!
//! In the browser the Gamepad API is read directly rather than through gilrs's web backend:
//! that backend turns every axis into an `i32` (a broken driver's NaN becomes a quiet 0, and
//! the axis problems could not be named) and panics on an axis that is not a number. Natively,
//! gilrs reads evdev (Linux), XInput / WGI (Windows) and IOKit (macOS), with SDL's database of
//! pad layouts: a pad it knows is given in the standard layout, anything else as its raw axes in
//! the order of their codes, as the browsers do.

use std::collections::HashSet;

use crate::input_mapping::{
    AxisProblem, ButtonAction, ButtonMapping, InputSettings, MappedControls,
};
use crate::notice::Notice;

/// How long the top bar still says a device was unplugged, s.
const UNPLUGGED_SHOWN_S: f64 = 6.0;

/// One device as the platform reports it this frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DeviceReading {
    /// What tells this device from another while it is plugged in (the Gamepad API's index).
    pub key: String,
    /// Its name ("Xbox 360 Controller (XInput STANDARD GAMEPAD)").
    pub name: String,
    /// "standard" for a pad in the standard layout, "" for anything else.
    pub mapping: String,
    /// −1…1 each (NaN where the platform gave something else).
    pub axes: Vec<f64>,
    pub buttons: Vec<bool>,
}

/// Where the readings come from: the platform's, or a test's.
pub type DeviceSource = Box<dyn FnMut() -> Result<Vec<DeviceReading>, DeviceError>>;

/// Why the platform's gamepads and joysticks cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DeviceError {
    #[error("this browser has no Gamepad API")]
    NoGamepadApi,
    #[error("gamepads cannot be read here: {0}")]
    Platform(String),
}

/// The device flying the aircraft.
#[derive(Debug, Clone)]
pub struct ActiveDevice {
    pub reading: DeviceReading,
    pub controls: MappedControls,
    /// Axes left out: bound to a stick control, they rested at an end when the device
    /// appeared (triggers reported as axes).
    pub suspended: Vec<usize>,
}

/// What the pilot's device asks for this frame.
#[derive(Debug, Default)]
pub struct PadFrame {
    /// `None` with no device.
    pub controls: Option<MappedControls>,
    pub actions: Vec<ButtonAction>,
    /// Axis problems (each said once per device) and lost devices.
    pub notices: Vec<Notice>,
}

/// The gamepads and joysticks, and the user's settings for them.
#[derive(Default)]
pub struct Gamepads {
    /// Made at the first read (natively it opens the input devices).
    source: Option<DeviceSource>,
    /// Why devices cannot be read here, when they cannot.
    pub unavailable: Option<String>,
    pub settings: InputSettings,
    /// The settings changed this frame (the app saves them).
    pub settings_changed: bool,
    /// The settings changed since the last read (the left-out axes are the user's to choose).
    pub settings_seen: bool,
    active: Option<ActiveDevice>,
    /// (device, problem) pairs already said.
    said: HashSet<(String, String)>,
    /// The device last unplugged and how long ago, s.
    unplugged: Option<(String, f64)>,
}

impl Gamepads {
    /// Reads devices from `source` instead of the platform (tests, and the page's own).
    pub fn set_source(&mut self, source: DeviceSource) {
        self.source = Some(source);
        self.unavailable = None;
    }

    /// The device flying, if any.
    pub fn active(&self) -> Option<&ActiveDevice> {
        self.active.as_ref()
    }

    /// The device unplugged in the last few seconds.
    pub fn unplugged(&self) -> Option<&str> {
        self.unplugged.as_ref().map(|(name, _)| name.as_str())
    }

    /// Reads the devices once: the first one plugged in flies; its buttons' presses since the
    /// last frame become actions. A device unplugged mid-flight leaves the controls to the
    /// keyboard (the flight goes on); another one plugged in takes over.
    pub fn poll(&mut self, dt: f64) -> PadFrame {
        let mut frame = PadFrame::default();
        if let Some((_, age)) = &mut self.unplugged {
            *age += dt.max(0.0);
            if *age > UNPLUGGED_SHOWN_S {
                self.unplugged = None;
            }
        }
        let source = self.source.get_or_insert_with(platform_source);
        let readings = match source() {
            Ok(r) => r,
            Err(why) => {
                self.unavailable = Some(why.to_string());
                Vec::new()
            }
        };
        let previous = self.active.take();
        let reading = previous
            .as_ref()
            .and_then(|p| readings.iter().find(|r| r.key == p.reading.key))
            .or_else(|| readings.first())
            .cloned();
        let Some(reading) = reading else {
            if let Some(p) = previous {
                self.unplugged = Some((p.reading.name.clone(), 0.0));
                frame.notices.push(Notice {
                    key: "gamepad".into(),
                    message: format!("'{}' was unplugged; the keyboard flies on", p.reading.name),
                });
            }
            return frame;
        };
        let same = previous
            .as_ref()
            .filter(|p| p.reading.key == reading.key && p.reading.name == reading.name);
        if same.is_none() {
            self.unplugged = None;
        }
        let before: &[bool] = same.map_or(&[], |p| p.reading.buttons.as_slice());
        let mut mapping = self
            .settings
            .for_device(&reading.mapping, reading.axes.len());
        // Outside the standard layout, stick axes resting at an end when the device appears
        // (triggers) are left out until the user chooses in the Controls panel (a change of
        // settings clears this).
        let mut problems = Vec::new();
        let settings_changed = std::mem::take(&mut self.settings_seen);
        let suspended = match same {
            Some(p) if !settings_changed => p.suspended.clone(),
            Some(_) => Vec::new(),
            // The standard layout has its triggers as buttons; elsewhere they may be axes.
            None if reading.mapping == "standard" => Vec::new(),
            None => {
                let found = mapping.off_centre(&reading.axes);
                let axes = found
                    .iter()
                    .filter_map(|p| match p {
                        AxisProblem::OffCentre { axis, .. } => Some(*axis),
                        _ => None,
                    })
                    .collect();
                problems.extend(found);
                axes
            }
        };
        for (_, binding) in mapping.bindings_mut() {
            if binding.is_some_and(|b| suspended.contains(&b.axis)) {
                *binding = None;
            }
        }
        let (controls, read_problems) = mapping.read(&reading.axes);
        problems.extend(read_problems);
        for problem in problems {
            let text = problem.to_string();
            if self.said.insert((reading.name.clone(), text.clone())) {
                frame.notices.push(Notice {
                    key: format!("gamepad '{}'", reading.name),
                    message: text,
                });
            }
        }
        // A device plugged in with a button already down does not fire it.
        if same.is_some() {
            frame.actions =
                ButtonMapping::for_device(&reading.mapping).pressed(before, &reading.buttons);
        }
        frame.controls = Some(controls);
        self.active = Some(ActiveDevice {
            reading,
            controls,
            suspended,
        });
        frame
    }
}

/// The platform's devices.
fn platform_source() -> DeviceSource {
    #[cfg(target_arch = "wasm32")]
    {
        Box::new(browser::read)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        native::source()
    }
}

#[cfg(target_arch = "wasm32")]
mod browser {
    //! `navigator.getGamepads()`, read property by property so an odd object (a test's fake, a
    //! broken driver's) is read as far as it goes and never panics.
    use super::{DeviceError, DeviceReading};
    use wasm_bindgen::{JsCast, JsValue};

    fn get(object: &JsValue, key: &str) -> JsValue {
        js_sys::Reflect::get(object, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    }

    fn list(value: &JsValue) -> Vec<JsValue> {
        value
            .dyn_ref::<js_sys::Array>()
            .map_or_else(Vec::new, |a| a.iter().collect())
    }

    pub fn read() -> Result<Vec<DeviceReading>, DeviceError> {
        let navigator = web_sys::window()
            .ok_or_else(|| DeviceError::Platform("no window".into()))?
            .navigator();
        let navigator = JsValue::from(navigator);
        let get_gamepads = get(&navigator, "getGamepads");
        let Some(get_gamepads) = get_gamepads.dyn_ref::<js_sys::Function>() else {
            return Err(DeviceError::NoGamepadApi);
        };
        let pads = get_gamepads
            .call0(&navigator)
            .map_err(|e| DeviceError::Platform(format!("getGamepads() failed: {e:?}")))?;
        // Chromium gives an array, Firefox a GamepadList: both are array-like.
        let pads = js_sys::Array::from(&pads);
        Ok(pads
            .iter()
            .filter(|p| p.is_object())
            .filter(|p| get(p, "connected").as_bool() != Some(false))
            .map(|p| DeviceReading {
                key: get(&p, "index")
                    .as_f64()
                    .map_or_else(|| "0".into(), |i| i.to_string()),
                name: get(&p, "id")
                    .as_string()
                    .unwrap_or_else(|| "unnamed device".into()),
                mapping: get(&p, "mapping").as_string().unwrap_or_default(),
                axes: list(&get(&p, "axes"))
                    .iter()
                    .map(|a| a.as_f64().unwrap_or(f64::NAN))
                    .collect(),
                buttons: list(&get(&p, "buttons"))
                    .iter()
                    .map(|b| {
                        b.as_bool()
                            .or_else(|| get(b, "pressed").as_bool())
                            .unwrap_or(false)
                    })
                    .collect(),
            })
            .collect())
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    //! gilrs, without its filters (the dead zone is ours).
    use super::{DeviceReading, DeviceSource};
    use gilrs::{Axis, Button, GilrsBuilder, MappingSource};

    /// The standard layout's buttons, in the Gamepad API's order.
    const STANDARD_BUTTONS: [Button; 17] = [
        Button::South,
        Button::East,
        Button::West,
        Button::North,
        Button::LeftTrigger,
        Button::RightTrigger,
        Button::LeftTrigger2,
        Button::RightTrigger2,
        Button::Select,
        Button::Start,
        Button::LeftThumb,
        Button::RightThumb,
        Button::DPadUp,
        Button::DPadDown,
        Button::DPadLeft,
        Button::DPadRight,
        Button::Mode,
    ];

    pub fn source() -> DeviceSource {
        match GilrsBuilder::new().with_default_filters(false).build() {
            Ok(mut gilrs) => Box::new(move || {
                while gilrs.next_event().is_some() {}
                Ok(gilrs
                    .gamepads()
                    .filter(|(_, pad)| pad.is_connected())
                    .map(|(id, pad)| {
                        let standard = pad.mapping_source() == MappingSource::SdlMappings;
                        let (axes, buttons) = if standard {
                            // gilrs reads a stick's up as +1, the Gamepad API as −1.
                            let axes = [
                                (Axis::LeftStickX, 1.0),
                                (Axis::LeftStickY, -1.0),
                                (Axis::RightStickX, 1.0),
                                (Axis::RightStickY, -1.0),
                            ]
                            .iter()
                            .map(|(a, sign)| sign * f64::from(pad.value(*a)))
                            .collect();
                            let buttons = STANDARD_BUTTONS
                                .iter()
                                .map(|b| pad.is_pressed(*b))
                                .collect();
                            (axes, buttons)
                        } else {
                            let state = pad.state();
                            let mut axes: Vec<_> = state
                                .axes()
                                .map(|(code, data)| (code.into_u32(), f64::from(data.value())))
                                .collect();
                            axes.sort_by_key(|(code, _)| *code);
                            let mut buttons: Vec<_> = state
                                .buttons()
                                .map(|(code, data)| (code.into_u32(), data.is_pressed()))
                                .collect();
                            buttons.sort_by_key(|(code, _)| *code);
                            (
                                axes.into_iter().map(|(_, v)| v).collect(),
                                buttons.into_iter().map(|(_, p)| p).collect(),
                            )
                        };
                        DeviceReading {
                            key: usize::from(id).to_string(),
                            name: pad.name().to_string(),
                            mapping: if standard {
                                "standard".into()
                            } else {
                                String::new()
                            },
                            axes,
                            buttons,
                        }
                    })
                    .collect())
            }),
            Err(e) => {
                let why = super::DeviceError::Platform(e.to_string());
                Box::new(move || Err(why.clone()))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    fn pad(axes: &[f64], buttons: &[usize]) -> DeviceReading {
        let mut pressed = vec![false; 17];
        for b in buttons {
            pressed[*b] = true;
        }
        DeviceReading {
            key: "0".into(),
            name: "Test Pad (STANDARD GAMEPAD)".into(),
            mapping: "standard".into(),
            axes: axes.to_vec(),
            buttons: pressed,
        }
    }

    fn gamepads(devices: Rc<RefCell<Vec<DeviceReading>>>) -> Gamepads {
        let mut g = Gamepads::default();
        g.set_source(Box::new(move || Ok(devices.borrow().clone())));
        g
    }

    #[test]
    fn a_pad_flies_presses_once_and_unplugging_leaves_the_keyboard() {
        let devices = Rc::new(RefCell::new(vec![pad(&[0.0, 1.0, 0.0, 0.0], &[2])]));
        let mut g = gamepads(devices.clone());
        let first = g.poll(0.016);
        assert_eq!(first.controls.unwrap().pitch, Some(1.0));
        assert!(first.actions.is_empty(), "held when plugged in: not fired");
        devices.borrow_mut()[0] = pad(&[0.0, 1.0, 0.0, 0.0], &[]);
        g.poll(0.016);
        devices.borrow_mut()[0] = pad(&[0.0, 1.0, 0.0, 0.0], &[2]);
        let pressed = g.poll(0.016);
        assert_eq!(
            pressed.actions,
            vec![ButtonAction::Figure(crate::autopilot::Figure::Hammerhead)]
        );
        assert!(g.poll(0.016).actions.is_empty(), "held");
        devices.borrow_mut().clear();
        let gone = g.poll(0.016);
        assert!(gone.controls.is_none());
        assert_eq!(gone.notices.len(), 1);
        assert!(gone.notices[0].message.contains("unplugged"));
        assert_eq!(g.unplugged(), Some("Test Pad (STANDARD GAMEPAD)"));
        assert!(g.poll(10.0).notices.is_empty());
        assert_eq!(g.unplugged(), None, "said for a few seconds");
    }

    #[test]
    fn odd_axes_are_said_once_per_device() {
        let devices = Rc::new(RefCell::new(vec![DeviceReading {
            mapping: String::new(),
            name: "One-axis wheel".into(),
            axes: vec![f64::NAN],
            ..pad(&[], &[])
        }]));
        let mut g = gamepads(devices);
        let first = g.poll(0.016);
        // The joystick layout on one axis: pitch, yaw and throttle are past it (left to the
        // keyboard), and roll's axis reads NaN.
        assert_eq!(first.notices.len(), 1, "{:?}", first.notices);
        assert!(first.notices[0].message.contains("NaN"));
        assert_eq!(first.controls.unwrap(), MappedControls::default());
        assert!(g.poll(0.016).notices.is_empty(), "said once");
    }

    #[test]
    fn a_trigger_on_a_stick_axis_is_left_out_until_the_user_chooses() {
        // An Xbox pad without the standard mapping: LT (axis 2, yaw in the joystick layout)
        // rests at −1.
        let devices = Rc::new(RefCell::new(vec![DeviceReading {
            mapping: String::new(),
            name: "Microsoft X-Box 360 pad".into(),
            axes: vec![0.0, 0.0, -1.0, 0.0, 0.0, -1.0],
            ..pad(&[], &[])
        }]));
        let mut g = gamepads(devices);
        let first = g.poll(0.016);
        assert_eq!(first.controls.unwrap().yaw, None, "no full left rudder");
        assert!(
            first.notices[0]
                .message
                .contains("trigger reported as an axis")
        );
        assert_eq!(g.active().unwrap().suspended, vec![2]);
        assert_eq!(g.poll(0.016).controls.unwrap().yaw, None, "still left out");
        // The user chooses (here: keeps axis 2 on purpose).
        g.settings_seen = true;
        assert_eq!(g.poll(0.016).controls.unwrap().yaw, Some(-1.0));
        assert!(g.active().unwrap().suspended.is_empty());
    }

    #[test]
    fn a_source_that_fails_is_said_and_reads_no_device() {
        let mut g = Gamepads::default();
        g.set_source(Box::new(|| Err(DeviceError::NoGamepadApi)));
        assert!(g.poll(0.016).controls.is_none());
        assert_eq!(
            g.unavailable.as_deref(),
            Some("this browser has no Gamepad API")
        );
    }
}
