//! The hammerhead (stall turn): pull to a vertical up line, climb until the airspeed has bled to
//! a third of the entry speed, pivot 180° in yaw on the rudder through the horizon to a vertical
//! down line, and pull out level on the reverse heading. The charts pass euler → zenith → euler →
//! nadir → euler.

use super::figure::{FigureFlight, Phase, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.hammerhead);
    FigureFlight::new(
        "hammerhead",
        vec![
            Phase::ENTRY,
            Phase::pull("pull-up", 90.0, load, 1.0),
            Phase::line("up-line", Until::SlowerThan(0.33), 1.0),
            Phase::pivot("pivot", 100.0, 0.7),
            Phase::line("down-line", Until::FasterThan(0.55), 0.3),
            Phase::pull("pull-out", 90.0, load, 0.3),
            Phase::EXIT,
        ],
    )
}
