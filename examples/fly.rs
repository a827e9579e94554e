//! Flies every figure on every shipped aircraft from trimmed level flight and prints how it went.
//!
//! cargo run --release --example fly [-- FIGURE [AIRCRAFT]]

use stereoflight::aircraft::{Aircraft, builtin_names};
use stereoflight::attitude::angle::wrap_pi;
use stereoflight::autopilot::Figure;
use stereoflight::sim::{SimConfig, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    for name in builtin_names() {
        if args.len() > 1 && args[1] != name {
            continue;
        }
        for figure in Figure::ALL {
            if !args.is_empty() && args[0] != figure.name() {
                continue;
            }
            let aircraft = Aircraft::builtin(name).unwrap();
            let speed = figure.entry_speed(&aircraft);
            let mut sim = match Simulation::trimmed(aircraft, speed, SimConfig::default()) {
                Ok(s) => s,
                Err(e) => {
                    println!("{name} {figure}: {e}");
                    continue;
                }
            };
            let entry = *sim.state();
            let entry_euler = entry.attitude.to_euler();
            sim.start_figure(figure);
            let (mut max_theta, mut min_theta, mut max_shadow) = (f64::MIN, f64::MAX, 0.0_f64);
            let mut pivot_speed = f64::MAX;
            let mut rolled_vertical = 0.0;
            let mut last_phase = "";
            let mut phases = vec![];
            while sim.t() < 120.0 {
                sim.step();
                let s = sim.state();
                let theta = s.attitude.theta().to_degrees();
                max_theta = max_theta.max(theta);
                min_theta = min_theta.min(theta);
                max_shadow = max_shadow.max(s.shadow_error());
                let phase = sim.phase();
                if phase != last_phase {
                    phases.push(format!("{phase}@{:.1}", sim.t()));
                    last_phase = phase;
                }
                if phase == "pivot" {
                    pivot_speed = pivot_speed.min(sim.airspeed());
                }
                if phase == "roll" && theta > 75.0 {
                    rolled_vertical += s.omega_body.x * sim.config().dt;
                }
                if sim.maneuver().is_some_and(|(_, done)| done) || sim.blew_up() {
                    break;
                }
            }
            let s = sim.state();
            let e = s.attitude.to_euler();
            let charts: Vec<String> = sim
                .switches()
                .iter()
                .map(|w| format!("{}→{}", w.from, w.to))
                .collect();
            println!(
                "{name:<9} {figure:<13} t {:5.1}s dh {:7.1} m dψ {:7.1}° φ {:6.1}° γ {:5.1}° V {:5.1} θmax {:5.1} θmin {:6.1} pivotV {:5.1} rollV {:6.1}° shadow {:.1e}",
                sim.t(),
                s.altitude() - entry.altitude(),
                wrap_pi(e.psi - entry_euler.psi).to_degrees(),
                e.phi.to_degrees(),
                (-sim.velocity_ned().z / sim.airspeed()).asin().to_degrees(),
                sim.airspeed(),
                max_theta,
                min_theta,
                if pivot_speed < f64::MAX {
                    pivot_speed
                } else {
                    f64::NAN
                },
                rolled_vertical.to_degrees(),
                max_shadow
            );
            println!("          charts {}", charts.join(" "));
            println!("          phases {}", phases.join(" "));
        }
    }
}
