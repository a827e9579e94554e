//! Trim of each shipped aircraft across its speed range, and its stall and top speeds.
//!
//! cargo run --release --example trim_table

use stereoflight::aircraft::{Aircraft, builtin_names};

fn main() {
    for name in builtin_names() {
        let aircraft = Aircraft::builtin(name).expect("built-in aircraft load");
        let c_l_max = (0..900)
            .map(|i| aircraft.lift_drag((i as f64 * 0.05).to_radians(), 0.0).0)
            .fold(f64::MIN, f64::max);
        println!("{} — C_Lmax {:.3}", aircraft.title, c_l_max);
        println!(
            "  {:>6} {:>7} {:>7} {:>8} {:>8} {:>8} {:>7}",
            "V m/s", "α °", "β °", "δe °", "δa °", "δr °", "δt"
        );
        let top = aircraft.speeds.trim * 1.8;
        let mut v = 5.0;
        while v <= top {
            match aircraft.trim(v, 1000.0, 0.0) {
                Ok(t) => println!(
                    "  {:>6.1} {:>7.2} {:>7.3} {:>8.2} {:>8.3} {:>8.3} {:>7.3}",
                    v,
                    t.alpha.to_degrees(),
                    t.beta.to_degrees(),
                    t.surfaces.elevator.to_degrees(),
                    t.surfaces.aileron.to_degrees(),
                    t.surfaces.rudder.to_degrees(),
                    t.surfaces.throttle
                ),
                Err(e) => println!("  {v:>6.1} {e}"),
            }
            v += aircraft.speeds.trim / 10.0;
        }
    }
}
