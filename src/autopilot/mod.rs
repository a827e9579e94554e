//! The autopilot: one controller per aerobatic figure, each a small state machine of named
//! phases over the common [`Maneuver`] trait, commanding the control surfaces only (through the
//! same normalised inputs as manual flight).

pub mod cuban_eight;
pub mod figure;
pub mod hammerhead;
pub mod immelmann;
pub mod loop_figure;
pub mod rate_control;
pub mod split_s;
pub mod vertical_roll;

use std::fmt;

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::dynamics::FlightState;
use crate::named_enum::named_enum;

/// What a controller sees each step.
#[derive(Debug, Clone, Copy)]
pub struct FlightContext<'a> {
    /// s
    pub t: f64,
    /// s
    pub dt: f64,
    pub state: &'a FlightState,
    pub aircraft: &'a Aircraft,
    /// The surfaces as they are now (after the actuators' lag).
    pub surfaces: &'a Surfaces,
}

/// A controller that flies one figure.
pub trait Maneuver: fmt::Debug + Send {
    fn name(&self) -> &'static str;
    /// The current phase, for readouts and the history.
    fn phase(&self) -> &'static str;
    fn is_done(&self) -> bool;
    /// The inputs for this step.
    fn update(&mut self, ctx: &FlightContext) -> ControlInputs;
}

/// The figures the autopilot flies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Figure {
    Loop,
    Hammerhead,
    VerticalRoll,
    Immelmann,
    SplitS,
    CubanEight,
}

impl Figure {
    /// The entry speed the aircraft's data gives for this figure, m/s.
    pub fn entry_speed(self, aircraft: &Aircraft) -> f64 {
        let s = &aircraft.speeds;
        match self {
            Figure::Loop => s.loop_,
            Figure::Hammerhead => s.hammerhead,
            Figure::VerticalRoll => s.vertical_roll,
            Figure::Immelmann => s.immelmann,
            Figure::SplitS => s.split_s,
            Figure::CubanEight => s.cuban_eight,
        }
    }

    /// A fresh controller for this figure, tuned for `aircraft`.
    pub fn controller(self, aircraft: &Aircraft) -> Box<dyn Maneuver> {
        Box::new(match self {
            Figure::Loop => loop_figure::controller(aircraft),
            Figure::Hammerhead => hammerhead::controller(aircraft),
            Figure::VerticalRoll => vertical_roll::controller(aircraft),
            Figure::Immelmann => immelmann::controller(aircraft),
            Figure::SplitS => split_s::controller(aircraft),
            Figure::CubanEight => cuban_eight::controller(aircraft),
        })
    }
}

named_enum!(Figure, "maneuver", {
    Loop => "loop",
    Hammerhead => "hammerhead",
    VerticalRoll => "vertical-roll",
    Immelmann => "immelmann",
    SplitS => "split-s",
    CubanEight => "cuban-eight",
});

/// A load factor for the pulls of a figure: what the aircraft can pull at the figure's entry
/// speed without stalling, at most 4.5 g (the Extra is flown at ~4 g, docs/spec/aircraft.md §3).
pub fn pull_load(aircraft: &Aircraft, speed: f64) -> f64 {
    let qs = 0.5 * 1.112 * speed * speed * aircraft.geometry.wing_area_m2;
    let c_l = 0.75 * aircraft.aero.alpha_stall_deg.to_radians() * aircraft.aero.lift_alpha
        + aircraft.aero.lift_0;
    (qs * c_l / (aircraft.mass.mass * crate::dynamics::atmosphere::G0)).clamp(2.0, 4.5)
}
