//! The inside loop: from level flight, pull through 360° in the vertical plane and exit level on
//! the entry heading at the entry altitude. Full power up to the top; over the top the power comes
//! off (as pilots fly it, to keep the speed from running away on the way down) and the back half
//! flies the arc that ends level at the entry altitude, as a pilot judges the pull-out; the exit
//! line corrects what the pull-out could not (the wing's lift runs out at the bottom).

use super::figure::{FigureFlight, Phase, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.loop_);
    FigureFlight::new(
        "loop",
        vec![
            Phase::ENTRY,
            Phase::pull("pull-up", 180.0, load, 1.0),
            Phase::pull_to_entry_altitude("pull-down", 180.0, load, 0.1),
            Phase::level("exit", Until::Seconds(6.0), 0.6),
        ],
    )
}
