//! 6-DOF benchmarks: one RK4 step of the whole rigid-body state under the Extra's full-envelope
//! forces (four force evaluations), with the attitude in the three-regime charts and in a
//! quaternion, and one whole simulation step (autopilot, actuators, step, history).
//!
//! cargo bench --bench flight        (or: cargo xtask bench)
//!
//! After criterion's report it prints steps per second and the ratio
//! "three-regime 6-DOF step / quaternion 6-DOF step", both measured in this run; and the flight
//! recorder's cost: writing a minute of a recorded hammerhead to its file (the flight flown
//! again from its controls) and reading and checking it, per step and per minute of flight.

mod support;

use std::hint::black_box;

use criterion::Criterion;
use stereoflight::aircraft::Aircraft;
use stereoflight::attitude::{Scheme, SwitchingConfig};
use stereoflight::autopilot::Figure;
use stereoflight::dynamics::RigidBodyIntegrator;
use stereoflight::recorder::FlightRecording;
use stereoflight::sim::{DEFAULT_DT, SimConfig, Simulation};
use support::{mean_seconds, names, timed};

/// Steps of one benchmark iteration: 15 s of a steady pull, a whole loop of the Extra.
const LOOP_STEPS: u32 = 3600;

/// A looping Extra: each iteration flies the same whole loop from the same trimmed start, so both
/// schemes see the same mixture of attitudes (and the three-regime one its four switches); the
/// time is reported per step.
fn bench_rigid_body(c: &mut Criterion) {
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let trim = aircraft.trim(80.0, 1500.0, 0.0).unwrap();
    let mut surfaces = trim.surfaces;
    surfaces.elevator -= 0.12; // a steady pull: the aircraft loops
    surfaces.throttle = 1.0;
    let mut group = c.benchmark_group("six_dof_rk4_loop");
    group.sample_size(30);
    for (name, scheme) in [
        ("three-regime", Scheme::ThreeRegime),
        ("quaternion", Scheme::Quaternion),
    ] {
        group.bench_function(name, |b| {
            timed(b, name, || {
                let mut integrator =
                    RigidBodyIntegrator::new(trim.state, scheme, SwitchingConfig::default());
                for _ in 0..LOOP_STEPS {
                    integrator.step(&aircraft.mass, DEFAULT_DT, |motion| {
                        aircraft.wrench(black_box(motion), &surfaces)
                    });
                }
                black_box(integrator.state());
            })
        });
    }
    group.finish();
}

fn bench_simulation(c: &mut Criterion) {
    let mut group = c.benchmark_group("simulation_step");
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let speed = Figure::Hammerhead.entry_speed(&aircraft);
    let fresh = || {
        let mut sim = Simulation::trimmed(aircraft.clone(), speed, SimConfig::default()).unwrap();
        sim.start_figure(Figure::Hammerhead);
        sim
    };
    let mut sim = fresh();
    group.bench_function("hammerhead_with_autopilot", |b| {
        timed(b, "simulation step, hammerhead autopilot", || {
            if sim.maneuver().is_some_and(|(_, done)| done) {
                sim = fresh();
            }
            sim.step();
        })
    });
    group.finish();
}

/// Steps in a minute of flight at the default step.
const MINUTE_STEPS: usize = 240 * 60;

fn bench_recorder(c: &mut Criterion) {
    let aircraft = Aircraft::builtin("extra300").unwrap();
    let speed = Figure::Hammerhead.entry_speed(&aircraft);
    let mut sim = Simulation::trimmed(aircraft, speed, SimConfig::default()).unwrap();
    sim.start_figure(Figure::Hammerhead);
    let mut recording = FlightRecording::start(&sim);
    for _ in 0..MINUTE_STEPS {
        sim.step();
        recording.record_step(&sim);
    }
    let mut file = Vec::new();
    recording.write(&mut file, |_, _| {}).unwrap();
    let text = String::from_utf8(file).unwrap();
    println!("a minute's recording: {:.1} MB", text.len() as f64 / 1e6);
    let mut group = c.benchmark_group("recorder_minute");
    group.sample_size(10);
    group.bench_function("write", |b| {
        timed(b, "recorder: write a minute", || {
            let mut out = Vec::with_capacity(text.len());
            recording.write(&mut out, |_, _| {}).unwrap();
            black_box(out);
        })
    });
    group.bench_function("read_and_verify", |b| {
        timed(b, "recorder: read and verify a minute", || {
            let (read, rows) = FlightRecording::read("minute.csv", &text).unwrap();
            black_box(read.verify(&rows).unwrap());
        })
    });
    group.finish();
}

fn print_summary() {
    let names = names();
    if names.is_empty() {
        return;
    }
    println!("\nsummary (mean over every iteration criterion ran, this run):");
    for name in names {
        let per_iteration = if name.starts_with("simulation") {
            1.0
        } else if name.starts_with("recorder") {
            MINUTE_STEPS as f64
        } else {
            f64::from(LOOP_STEPS)
        };
        let s = mean_seconds(name).unwrap_or(f64::NAN) / per_iteration;
        println!(
            "  {name:<40} {:>9.1} ns   {:>12.0} steps/s",
            s * 1e9,
            1.0 / s
        );
    }
    if let (Some(three), Some(quat)) = (mean_seconds("three-regime"), mean_seconds("quaternion")) {
        println!(
            "  ratio three-regime 6-DOF step / quaternion 6-DOF step: {:.2}",
            three / quat
        );
    }
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    bench_rigid_body(&mut criterion);
    bench_simulation(&mut criterion);
    bench_recorder(&mut criterion);
    criterion.final_summary();
    print_summary();
}
