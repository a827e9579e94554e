//! The Cuban eight: five eighths of a loop to an inverted 45° down line, a half roll upright on
//! it, five eighths of a loop the other way round to an inverted 45° down line toward the entry
//! direction, a half roll upright, and a pull-out level on the entry heading.

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.cuban_eight);
    let half_roll = Step::Roll {
        angle_deg: 180.0,
        rate_deg_s: 180.0,
        throttle: 0.4,
    };
    let line = Step::Line {
        until: Until::Seconds(0.6),
        throttle: 0.4,
    };
    FigureFlight::new(
        "cuban-eight",
        vec![
            Phase {
                name: "entry",
                step: Step::Line {
                    until: Until::Seconds(1.0),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "first-loop",
                step: Step::Pull {
                    turn_deg: 225.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "down-line",
                step: line,
            },
            Phase {
                name: "half-roll",
                step: half_roll,
            },
            Phase {
                name: "down-line",
                step: line,
            },
            Phase {
                name: "second-loop",
                step: Step::Pull {
                    turn_deg: 270.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "down-line",
                step: line,
            },
            Phase {
                name: "half-roll",
                step: half_roll,
            },
            Phase {
                name: "down-line",
                step: line,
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
