//! The hammerhead (stall turn): pull to a vertical up line, climb until the airspeed has bled to
//! a third of the entry speed, pivot 180° in yaw on the rudder through the horizon to a vertical
//! down line, and pull out level on the reverse heading. The charts pass euler → zenith → euler →
//! nadir → euler.

use super::figure::{FigureFlight, Phase, Step, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.hammerhead);
    FigureFlight::new(
        "hammerhead",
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
                    until: Until::SlowerThan(0.33),
                    throttle: 1.0,
                },
            },
            Phase {
                name: "pivot",
                step: Step::Pivot {
                    rate_deg_s: 100.0,
                    throttle: 0.7,
                },
            },
            Phase {
                name: "down-line",
                step: Step::Line {
                    until: Until::FasterThan(0.55),
                    throttle: 0.3,
                },
            },
            Phase {
                name: "pull-out",
                step: Step::Pull {
                    turn_deg: 90.0,
                    load_g: load,
                    to_entry_altitude: false,
                    throttle: 0.3,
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
