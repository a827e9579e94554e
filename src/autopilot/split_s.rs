//! The split-S: a half roll to inverted, then a half loop down to level flight on the reverse
//! heading. Exit: level, wings level, heading reversed, lower.

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.split_s * 1.4);
    FigureFlight::new(
        "split-s",
        vec![
            Phase {
                name: "entry",
                step: Step::Line {
                    until: Until::Seconds(1.0),
                    throttle: 0.3,
                },
            },
            Phase {
                name: "half-roll",
                step: Step::Roll {
                    angle_deg: 180.0,
                    rate_deg_s: 150.0,
                    throttle: 0.3,
                },
            },
            Phase {
                name: "half-loop",
                step: Step::Pull {
                    turn_deg: 180.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 0.0,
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
