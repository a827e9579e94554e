//! The Cuban eight: five eighths of a loop to an inverted 45° down line, a half roll upright on
//! it, five eighths of a loop the other way round to an inverted 45° down line toward the entry
//! direction, a half roll upright, and a pull-out level on the entry heading.

use super::figure::{FigureFlight, Phase, Until, half_roll_and_pull_out};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.cuban_eight);
    let mut phases = vec![
        Phase::ENTRY,
        Phase::pull("first-loop", 225.0, load, 1.0),
        Phase::line("down-line", Until::Seconds(0.6), 0.4),
        Phase::roll("half-roll", 180.0, 180.0, 0.4),
        Phase::line("down-line", Until::Seconds(0.6), 0.4),
        Phase::pull("second-loop", 270.0, load, 1.0),
    ];
    phases.extend(half_roll_and_pull_out(load));
    FigureFlight::new("cuban-eight", phases)
}
