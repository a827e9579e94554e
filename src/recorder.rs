//! The flight recorder's core: a flight kept as its start and the controls of every step, from
//! which the same build flies the same flight again, state for state, to the last bit. A figure
//! flown by the autopilot and a flight flown by hand are recorded alike: what is kept is the
//! controls the step used (the autopilot's output, or the pilot's), and a replay flies them as a
//! manual pilot would. Saving, loading and the app's replay of recordings build on this (issue
//! 18).

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::dynamics::FlightState;
use crate::sim::{SimConfig, Simulation};

/// A recorded flight.
#[derive(Debug, Clone, PartialEq)]
pub struct FlightRecording {
    /// The aircraft's name (a built-in or a file the user gave).
    pub aircraft: String,
    /// The step, scheme and switching of the flight.
    pub config: SimConfig,
    /// Where it started.
    pub start: FlightState,
    /// The surfaces at the start.
    pub start_surfaces: Surfaces,
    /// The simulation clock at the start, s (a replay's clock counts from 0).
    pub start_t: f64,
    /// The controls of each step, in order.
    pub inputs: Vec<ControlInputs>,
}

impl FlightRecording {
    /// Starts recording `sim` from where it is now.
    pub fn start(sim: &Simulation) -> Self {
        Self {
            aircraft: sim.aircraft().name.clone(),
            config: *sim.config(),
            start: *sim.state(),
            start_surfaces: *sim.surfaces(),
            start_t: sim.t(),
            inputs: Vec::new(),
        }
    }

    /// Records the step `sim` has just taken (call after each [`Simulation::step`]).
    pub fn record_step(&mut self, sim: &Simulation) {
        self.inputs.push(*sim.inputs());
    }

    /// Flies the recording again on `aircraft` (the one it was flown with), calling `each` after
    /// every step with the replaying simulation.
    pub fn replay(
        &self,
        aircraft: Aircraft,
        mut each: impl FnMut(&Simulation),
    ) -> Result<Simulation, crate::aircraft::TrimError> {
        let speed = aircraft.speeds.trim;
        let mut sim = Simulation::trimmed(aircraft, speed, self.config)?;
        sim.restart_from(self.start, self.start_surfaces);
        for inputs in &self.inputs {
            sim.set_manual_inputs(*inputs);
            sim.step();
            each(&sim);
        }
        Ok(sim)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::autopilot::Figure;

    /// A hammerhead flown by the autopilot, then its recording flown as a manual pilot: every
    /// state of every step is the same, to the last bit.
    #[test]
    fn a_replay_reproduces_every_state_to_the_last_bit() {
        let extra = Aircraft::builtin("extra300").unwrap();
        let speed = Figure::Hammerhead.entry_speed(&extra);
        let mut sim = Simulation::trimmed(extra.clone(), speed, SimConfig::default()).unwrap();
        sim.start_figure(Figure::Hammerhead);
        let mut recording = FlightRecording::start(&sim);
        let mut flown = Vec::new();
        for _ in 0..(20 * 240) {
            sim.step();
            recording.record_step(&sim);
            flown.push(*sim.state());
        }
        assert!(
            sim.switches().len() >= 2,
            "the recording passes the vertical"
        );
        let mut replayed = Vec::new();
        let again = recording
            .replay(extra, |s| replayed.push(*s.state()))
            .unwrap();
        assert_eq!(replayed.len(), flown.len());
        let first_difference = flown.iter().zip(&replayed).position(|(a, b)| a != b);
        assert_eq!(first_difference, None);
        let charts = |s: &Simulation| {
            s.switches()
                .iter()
                .map(|w| (w.from, w.to))
                .collect::<Vec<_>>()
        };
        assert_eq!(charts(&again), charts(&sim));
    }
}
