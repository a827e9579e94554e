//! The Immelmann turn: a half loop up to inverted level flight on the reverse heading, then a
//! half roll upright. Exit: level, wings level, heading reversed, higher.

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.immelmann);
    FigureFlight::new(
        "immelmann",
        vec![
            Phase {
                name: "entry",
                step: Step::Line {
                    until: Until::Seconds(1.0),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "half-loop",
                step: Step::Pull {
                    turn_deg: 180.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "half-roll",
                step: Step::Roll {
                    angle_deg: 180.0,
                    rate_deg_s: 150.0,
                    throttle: 1.0,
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
