//! The Immelmann turn: a half loop up to inverted level flight on the reverse heading, then a
//! half roll upright. Exit: level, wings level, heading reversed, higher.

use super::figure::{FigureFlight, Phase};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.immelmann);
    FigureFlight::new(
        "immelmann",
        vec![
            Phase::ENTRY,
            Phase::pull("half-loop", 180.0, load, 1.0),
            Phase::roll("half-roll", 180.0, 150.0, 1.0),
            Phase::EXIT,
        ],
    )
}
