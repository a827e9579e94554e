//! The vertical roll: pull to a vertical up line, roll 360° on it, then pull over the top to an
//! inverted 45° down line, half-roll upright on it and pull out level on the reverse heading
//! (the back half of a Cuban eight, which gives back the speed the climb took).
//! In zenith coordinates the roll is δ̇ = −p alone.

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.vertical_roll);
    FigureFlight::new(
        "vertical-roll",
        vec![
            Phase {
                name: "entry",
                step: Step::Line {
                    until: Until::Seconds(1.0),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "pull-up",
                step: Step::Pull {
                    turn_deg: 90.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "up-line",
                step: Step::Line {
                    until: Until::Seconds(0.5),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "roll",
                step: Step::Roll {
                    angle_deg: 360.0,
                    rate_deg_s: 220.0,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "up-line",
                step: Step::Line {
                    until: Until::Seconds(0.3),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "pull-over",
                step: Step::Pull {
                    turn_deg: 135.0,
                    load_g: 2.5,
                    to_entry_altitude: false,
                    throttle: 0.5,
                },
            },
            Phase {
                name: "down-line",
                step: Step::Line {
                    until: Until::Seconds(0.6),
                    throttle: 0.4,
                },
            },
            Phase {
                name: "half-roll",
                step: Step::Roll {
                    angle_deg: 180.0,
                    rate_deg_s: 180.0,
                    throttle: 0.4,
                },
            },
            Phase {
                name: "down-line",
                step: Step::Line {
                    until: Until::Seconds(0.6),
                    throttle: 0.4,
                },
            },
            Phase {
                name: "pull-out",
                step: Step::Pull {
                    turn_deg: 45.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 0.6,
                },
            },
            Phase {
                name: "exit",
                step: Step::Line {
                    until: Until::Seconds(3.0),
                    throttle: 0.6,
                },
            },
        ],
    )
}
