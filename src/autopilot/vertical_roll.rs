//! The vertical roll: pull to a vertical up line, roll 360° on it, then pull over the top to an
//! inverted 45° down line, half-roll upright on it and pull out level on the reverse heading
//! (the back half of a Cuban eight, which gives back the speed the climb took).
//! In zenith coordinates the roll is δ̇ = −p alone.

use super::figure::{FigureFlight, Phase, Until, half_roll_and_pull_out};
use super::pull_load;
use crate::aircraft::Aircraft;

pub fn controller(aircraft: &Aircraft) -> FigureFlight {
    let load = pull_load(aircraft, aircraft.speeds.vertical_roll);
    let mut phases = vec![
        Phase::ENTRY,
        Phase::pull("pull-up", 90.0, load, 1.0),
        Phase::line("up-line", Until::Seconds(0.5), 1.0),
        Phase::roll("roll", 360.0, 220.0, 1.0),
        Phase::line("up-line", Until::Seconds(0.3), 1.0),
        Phase::pull("pull-over", 135.0, 2.5, 0.5),
    ];
    phases.extend(half_roll_and_pull_out(load));
    FigureFlight::new("vertical-roll", phases)
}
