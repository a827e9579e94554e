//! The inside loop: from level flight, pull through 360° in the vertical plane and exit level on
//! the entry heading at the entry altitude. Full power up to the top; over the top the power comes
//! off (as pilots fly it, to keep the speed from running away on the way down) and the back half
//! flies the arc that ends level at the entry altitude, as a pilot judges the pull-out; the exit
//! line corrects what the pull-out could not (the wing's lift runs out at the bottom).

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.loop_);
    FigureFlight::new(
        "loop",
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
                    turn_deg: 180.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 1.0,
                },
            },
            Phase {
                name: "pull-down",
                step: Step::Pull {
                    turn_deg: 180.0,
                    load_g: load,
                    to_entry_altitude: true,
                    throttle: 0.1,
                },
            },
            Phase {
                name: "exit",
                step: Step::Level {
                    until: Until::Seconds(6.0),
                    throttle: 0.6,
                },
            },
        ],
    )
}
