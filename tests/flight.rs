//! Every figure flown by the autopilot through the full 6-DOF model, from trimmed level flight,
//! on every shipped aircraft, with measured outcomes; and the simulation's clock.

use stereoflight::aircraft::{Aircraft, ControlInputs, builtin_names};
use stereoflight::attitude::angle::wrap_pi;
use stereoflight::attitude::{Chart, Scheme};
use stereoflight::autopilot::Figure;
use stereoflight::sim::{SimConfig, Simulation};

/// What a flown figure did.
struct Flight {
    entry_altitude: f64,
    entry_heading: f64,
    entry_speed: f64,
    exit_altitude: f64,
    exit_heading: f64,
    exit_bank: f64,
    exit_path_angle: f64,
    max_theta: f64,
    min_theta: f64,
    /// Highest θ while in the phase named "up-line".
    max_theta_up_line: f64,
    /// Lowest airspeed during the pivot.
    min_pivot_speed: f64,
    /// Angle rolled (∫p dt) while θ > 75° during the phase "roll".
    rolled_vertical: f64,
    charts: Vec<Chart>,
    max_shadow_error: f64,
}

fn fly(figure: Figure, name: &str) -> Flight {
    let aircraft = Aircraft::builtin(name).unwrap();
    let speed = figure.entry_speed(&aircraft);
    let mut sim = Simulation::trimmed(aircraft, speed, SimConfig::default())
        .unwrap_or_else(|e| panic!("{name} {figure}: {e}"));
    let entry = *sim.state();
    let mut flight = Flight {
        entry_altitude: entry.altitude(),
        entry_heading: entry.attitude.to_euler().psi,
        entry_speed: speed,
        exit_altitude: 0.0,
        exit_heading: 0.0,
        exit_bank: 0.0,
        exit_path_angle: 0.0,
        max_theta: f64::MIN,
        min_theta: f64::MAX,
        max_theta_up_line: f64::MIN,
        min_pivot_speed: f64::MAX,
        rolled_vertical: 0.0,
        charts: vec![entry.attitude.chart()],
        max_shadow_error: 0.0,
    };
    sim.start_figure(figure);
    while !sim.maneuver().unwrap().1 {
        assert!(
            sim.t() < 120.0,
            "{name} {figure}: not done after 120 s (phase {})",
            sim.phase()
        );
        sim.step();
        assert!(!sim.blew_up(), "{name} {figure}: non-finite state");
        let s = sim.state();
        let theta = s.attitude.theta().to_degrees();
        flight.max_theta = flight.max_theta.max(theta);
        flight.min_theta = flight.min_theta.min(theta);
        flight.max_shadow_error = flight.max_shadow_error.max(s.shadow_error());
        match sim.phase() {
            "up-line" => flight.max_theta_up_line = flight.max_theta_up_line.max(theta),
            "pivot" => flight.min_pivot_speed = flight.min_pivot_speed.min(sim.airspeed()),
            "roll" if theta > 75.0 => {
                flight.rolled_vertical += s.omega_body.x.to_degrees() * sim.config().dt
            }
            _ => {}
        }
        if *flight.charts.last().unwrap() != s.attitude.chart() {
            flight.charts.push(s.attitude.chart());
        }
    }
    let s = sim.state();
    let e = s.attitude.to_euler();
    flight.exit_altitude = s.altitude();
    flight.exit_heading = e.psi;
    flight.exit_bank = e.phi.to_degrees();
    flight.exit_path_angle = (-sim.velocity_ned().z / sim.airspeed()).asin().to_degrees();
    flight
}

fn heading_change_deg(f: &Flight) -> f64 {
    wrap_pi(f.exit_heading - f.entry_heading).to_degrees()
}

/// Exits level (path within 5°) with the wings level (within 5°).
fn assert_level_exit(name: &str, figure: &str, f: &Flight) {
    assert!(
        f.exit_bank.abs() < 5.0,
        "{name} {figure}: exit bank {}°",
        f.exit_bank
    );
    assert!(
        f.exit_path_angle.abs() < 5.0,
        "{name} {figure}: exit path angle {}°",
        f.exit_path_angle
    );
    assert!(
        f.max_shadow_error < 1e-8,
        "{name} {figure}: charts and shadow quaternion differ by {:e} rad",
        f.max_shadow_error
    );
}

#[test]
fn loop_closes_at_entry_altitude_heading_and_wings_level() {
    for name in builtin_names() {
        let f = fly(Figure::Loop, name);
        assert!(
            (f.exit_altitude - f.entry_altitude).abs() < 30.0,
            "{name}: altitude {:.1} m off",
            f.exit_altitude - f.entry_altitude
        );
        assert!(
            heading_change_deg(&f).abs() < 5.0,
            "{name}: heading {:.1}° off",
            heading_change_deg(&f)
        );
        assert!(
            f.max_theta > 80.0 && f.min_theta < -80.0,
            "{name}: θ {} … {}",
            f.min_theta,
            f.max_theta
        );
        assert_level_exit(name, "loop", &f);
        assert_eq!(
            f.charts,
            [
                Chart::Euler,
                Chart::Zenith,
                Chart::Euler,
                Chart::Nadir,
                Chart::Euler
            ],
            "{name}"
        );
    }
}

#[test]
fn hammerhead_pivots_slowly_and_exits_on_the_reverse_heading() {
    for name in builtin_names() {
        let f = fly(Figure::Hammerhead, name);
        assert!(
            f.max_theta_up_line > 85.0,
            "{name}: up line reached θ = {}°",
            f.max_theta_up_line
        );
        assert!(
            f.min_pivot_speed < 0.4 * f.entry_speed,
            "{name}: pivot at {} m/s",
            f.min_pivot_speed
        );
        assert!(
            (heading_change_deg(&f).abs() - 180.0).abs() < 10.0,
            "{name}: heading changed {:.1}°",
            heading_change_deg(&f)
        );
        assert_level_exit(name, "hammerhead", &f);
        assert_eq!(
            f.charts,
            [
                Chart::Euler,
                Chart::Zenith,
                Chart::Euler,
                Chart::Nadir,
                Chart::Euler
            ],
            "{name}"
        );
    }
}

#[test]
fn vertical_roll_rolls_a_full_turn_on_the_vertical() {
    for name in builtin_names() {
        let f = fly(Figure::VerticalRoll, name);
        assert!(
            (f.rolled_vertical - 360.0).abs() < 15.0,
            "{name}: rolled {:.1}° above θ = 75°",
            f.rolled_vertical
        );
        assert!(
            (heading_change_deg(&f).abs() - 180.0).abs() < 10.0,
            "{name}: heading changed {:.1}°",
            heading_change_deg(&f)
        );
        assert_level_exit(name, "vertical-roll", &f);
    }
}

#[test]
fn immelmann_and_split_s_reverse_the_heading_level() {
    for name in builtin_names() {
        let up = fly(Figure::Immelmann, name);
        assert!(
            (heading_change_deg(&up).abs() - 180.0).abs() < 10.0,
            "{name}: Immelmann heading {:.1}°",
            heading_change_deg(&up)
        );
        assert!(
            up.exit_altitude > up.entry_altitude + 20.0,
            "{name}: the Immelmann climbs"
        );
        assert!(up.max_theta > 80.0);
        assert_level_exit(name, "immelmann", &up);
        let down = fly(Figure::SplitS, name);
        assert!(
            (heading_change_deg(&down).abs() - 180.0).abs() < 10.0,
            "{name}: split-S heading {:.1}°",
            heading_change_deg(&down)
        );
        assert!(
            down.exit_altitude < down.entry_altitude - 20.0,
            "{name}: the split-S descends"
        );
        assert!(down.min_theta < -80.0);
        assert_level_exit(name, "split-s", &down);
    }
}

#[test]
fn cuban_eight_exits_on_the_entry_heading() {
    for name in builtin_names() {
        let f = fly(Figure::CubanEight, name);
        assert!(
            heading_change_deg(&f).abs() < 10.0,
            "{name}: heading changed {:.1}°",
            heading_change_deg(&f)
        );
        assert!(f.max_theta > 80.0, "{name}: both loops pass the vertical");
        assert_level_exit(name, "cuban-eight", &f);
    }
}

/// A deterministic generator for the fuzz (splitmix64).
struct Random(u64);
impl Random {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn an_hour_of_random_stick_stays_finite() {
    for (k, name) in builtin_names().into_iter().enumerate() {
        let aircraft = Aircraft::builtin(name).unwrap();
        let speed = aircraft.speeds.trim;
        let config = SimConfig {
            history_capacity: 16,
            ..SimConfig::default()
        };
        let mut sim = Simulation::trimmed(aircraft, speed, config).unwrap();
        let mut rng = Random(0x5eed + k as u64);
        let steps = (3600.0 / config.dt) as usize;
        let mut hold = 0;
        let mut charts = std::collections::HashSet::new();
        for _ in 0..steps {
            if hold == 0 {
                sim.set_manual_inputs(ControlInputs {
                    pitch: 2.0 * rng.next() - 1.0,
                    roll: 2.0 * rng.next() - 1.0,
                    yaw: 2.0 * rng.next() - 1.0,
                    throttle: rng.next(),
                });
                hold = 60 + (rng.next() * 400.0) as usize;
            }
            hold -= 1;
            sim.step();
            charts.insert(sim.state().attitude.chart());
        }
        let s = sim.state();
        assert!(!sim.blew_up() && s.is_finite(), "{name}: {s:?}");
        // An hour of generic tumbling: the charts and the quaternion accumulate different
        // truncation errors (the charts' cost on generic motion, README "Accuracy"), still small.
        assert!(
            s.shadow_error() < 1e-4,
            "{name}: shadow error {:e}",
            s.shadow_error()
        );
        assert!(
            charts.len() >= 2,
            "{name}: an hour of random stick leaves the Euler chart: {charts:?}"
        );
        eprintln!(
            "{name}: after an hour of random stick: altitude {:.0} m, airspeed {:.1} m/s, shadow error {:.1e} rad, charts visited {charts:?}",
            s.altitude(),
            sim.airspeed(),
            s.shadow_error()
        );
    }
}

#[test]
fn the_clock_is_fixed_step_and_bounded() {
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let mut sim = Simulation::trimmed(aircraft, 70.0, SimConfig::default()).unwrap();
    // One real second at ×1 is 240 steps of 1/240 s, in calls of at most 64.
    let mut steps = 0;
    for _ in 0..60 {
        steps += sim.advance(1.0 / 60.0);
    }
    assert_eq!(steps, 240);
    assert!((sim.t() - 1.0).abs() < 1e-9);
    // A hidden tab comes back after 30 s: one call runs at most 64 steps and owes nothing.
    assert_eq!(sim.advance(30.0), 64);
    assert!(sim.advance(1.0 / 240.0) <= 2);
    sim.pause();
    assert_eq!(sim.advance(1.0), 0);
    let t = sim.t();
    sim.step();
    assert!(
        (sim.t() - t - 1.0 / 240.0).abs() < 1e-12,
        "single step while paused"
    );
    sim.resume();
    assert!(sim.set_time_scale(5.0).is_err() && sim.set_time_scale(0.05).is_err());
    sim.set_time_scale(0.5).unwrap();
    let t = sim.t();
    for _ in 0..60 {
        sim.advance(1.0 / 60.0);
    }
    assert!((sim.t() - t - 0.5).abs() < 1e-9);
    assert!(sim.advance(f64::NAN) == 0 && sim.advance(-1.0) == 0);
    sim.start_figure(Figure::Loop);
    for _ in 0..300 {
        sim.step();
    }
    assert_eq!(sim.phase(), "pull-up");
    sim.reset();
    assert_eq!(sim.t(), 0.0);
    assert_eq!(sim.phase(), "manual");
    assert_eq!(sim.history().len(), 1);
    assert!(sim.switches().is_empty());
}

#[test]
fn history_is_a_bounded_ring() {
    let aircraft = Aircraft::builtin("aerosonde").unwrap();
    let config = SimConfig {
        history_capacity: 100,
        ..SimConfig::default()
    };
    let mut sim = Simulation::trimmed(aircraft, 25.0, config).unwrap();
    for _ in 0..500 {
        sim.step();
    }
    let h = sim.history();
    assert_eq!(h.len(), 100);
    assert!((h.back().unwrap().t - sim.t()).abs() < 1e-12);
    assert!((h.back().unwrap().t - h.front().unwrap().t - 99.0 / 240.0).abs() < 1e-9);
}

#[test]
fn plain_euler_angles_lose_digits_in_the_hammerhead_that_the_charts_fly() {
    // The same figure with the attitude integrated in plain Euler angles. Near the vertical the
    // Euler chart's error amplification (sec²θ) shows against the shadow quaternion integrated
    // from the same stage rates; the three-regime charts stay at rounding level.
    let worst = |scheme: Scheme| {
        let aircraft = Aircraft::builtin("extra300").unwrap();
        let speed = aircraft.speeds.hammerhead;
        let config = SimConfig {
            scheme,
            ..SimConfig::default()
        };
        let mut sim = Simulation::trimmed(aircraft, speed, config).unwrap();
        sim.start_figure(Figure::Hammerhead);
        let mut worst = 0.0_f64;
        while sim.t() < 40.0 && !sim.blew_up() && !sim.maneuver().unwrap().1 {
            sim.step();
            worst = worst.max(sim.state().shadow_error());
        }
        if sim.blew_up() { f64::INFINITY } else { worst }
    };
    let euler = worst(Scheme::EulerOnly);
    let charts = worst(Scheme::ThreeRegime);
    eprintln!(
        "hammerhead, worst attitude error against the shadow quaternion: plain Euler {euler:e} rad, three-regime {charts:e} rad"
    );
    assert!(charts < 1e-9, "three-regime: {charts:e}");
    assert!(
        euler > 100.0 * charts,
        "plain Euler {euler:e} vs three-regime {charts:e}"
    );
}

#[test]
fn teach_mode_puts_the_aircraft_at_any_attitude_in_the_right_chart() {
    use stereoflight::attitude::{Attitude, Euler, exact::geodesic_distance};
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let mut sim = Simulation::trimmed(aircraft, 70.0, SimConfig::default()).unwrap();
    sim.pause();
    for (theta, chart) in [
        (89.9, Chart::Zenith),
        (-89.9, Chart::Nadir),
        (10.0, Chart::Euler),
    ] {
        let e = Euler::from_degrees(30.0, theta, -20.0);
        sim.set_attitude(Attitude::Euler(e));
        let s = sim.state();
        assert_eq!(s.attitude.chart(), chart, "θ = {theta}°");
        assert!(geodesic_distance(&s.attitude.earth_from_body(), &e.earth_from_body()) < 1e-14);
        assert!(
            s.shadow_error() < 1e-15,
            "the shadow restarts from the new attitude"
        );
        assert_eq!(sim.advance(1.0), 0, "paused");
    }
    // Single steps from a teach-mode attitude fly on from it.
    let t = sim.t();
    sim.step();
    assert!(sim.t() > t && sim.state().is_finite());
}

/// A state that leaves the finite numbers stops the simulation and says which quantity did,
/// when, and what the state was one step before, without guessing why.
#[test]
fn a_non_finite_state_halts_with_its_quantity_and_the_last_finite_state() {
    use nalgebra::Vector3;
    use stereoflight::aircraft::Surfaces;
    use stereoflight::attitude::{Attitude, Euler};
    use stereoflight::dynamics::FlightState;
    use stereoflight::sim::Halt;
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let state = FlightState::new(
        Vector3::new(0.0, 0.0, -1000.0),
        Vector3::new(1e155, 0.0, 0.0),
        Vector3::zeros(),
        Attitude::Euler(Euler::new(0.0, 0.1, 0.0)),
    );
    let mut sim =
        Simulation::from_state(aircraft, state, Surfaces::default(), SimConfig::default());
    for _ in 0..100 {
        sim.step();
    }
    let Some(halt @ Halt::NonFinite { t, quantity, last }) = sim.halt() else {
        panic!("no halt: {:?}", sim.halt());
    };
    assert!(sim.blew_up());
    assert!(last.is_finite() && t > 0.0, "{halt:?}");
    let text = halt.to_string();
    assert!(
        text.contains(&format!("the {quantity} became non-finite at t = ")),
        "{text}"
    );
    assert!(
        text.contains("one step before") && text.contains("e155 m/s"),
        "{text}"
    );
    let stopped = sim.t();
    sim.step();
    assert_eq!(sim.t(), stopped, "a halted simulation stays stopped");
    sim.reset();
    assert!(sim.halt().is_none());
}

/// The app's clock and a scenario's flight share one loop: it stops at a halt, and the clock
/// then takes no steps and owes no time.
#[test]
fn the_flight_loop_stops_at_a_halt_and_the_clock_owes_nothing_after_it() {
    use std::ops::ControlFlow;
    use stereoflight::attitude::{Attitude, Euler};
    use stereoflight::sim::{FlightStop, Halt};
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let mut sim = Simulation::trimmed(aircraft, 70.0, SimConfig::default()).unwrap();
    sim.set_attitude(Attitude::Euler(Euler::from_degrees(0.0, -80.0, 0.0)));
    let mut asked = 0u64;
    let (steps, stop) = sim.fly(240 * 120, |_| {
        asked += 1;
        ControlFlow::<()>::Continue(())
    });
    assert!(
        matches!(stop, FlightStop::Halted(Halt::GroundContact { .. })),
        "{stop:?} after {steps} steps"
    );
    assert_eq!(
        asked, steps,
        "asked once before each step, not after the halt"
    );
    assert!(sim.state().altitude() <= 0.0);
    let t = sim.t();
    assert_eq!(sim.advance(1.0), 0, "a halted flight takes no steps");
    assert_eq!(sim.t(), t);
    // The step limit is a stop of its own.
    sim.reset();
    let (steps, stop) = sim.fly(10, |_| ControlFlow::<()>::Continue(()));
    assert_eq!((steps, stop), (10, FlightStop::StepLimit));
}
