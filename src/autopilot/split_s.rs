//! The split-S: a half roll to inverted, then a half loop down to level flight on the reverse
//! heading. Exit: level, wings level, heading reversed, lower.

use super::figure::{FigureFlight, Phase, Until};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    // The pull-out happens faster than the slow entry: size the pull for the speed it gains.
    let load = pull_load(aircraft, aircraft.speeds.split_s * 1.4);
    FigureFlight::new(
        "split-s",
        vec![
            Phase::line("entry", Until::Seconds(1.0), 0.3),
            Phase::roll("half-roll", 180.0, 150.0, 0.3),
            Phase::pull("half-loop", 180.0, load, 0.0),
            Phase::EXIT,
        ],
    )
}
