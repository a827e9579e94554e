//! Attitude benchmarks: one RK4 step in each chart and scheme, and 10⁶ conversions.
//!
//! cargo bench --bench attitude        (or: cargo xtask bench)
//!
//! After criterion's own report it prints a summary with the ratio
//! "three-regime step / quaternion step", both measured in this run.

mod support;

use std::hint::black_box;

use criterion::Criterion;
use nalgebra::Vector3;
use stereoflight::attitude::{
    Attitude, AttitudeIntegrator, Euler, Nadir, Quaternion, Scheme, SwitchingConfig, Zenith,
    switching::rk4_chart_step,
};
use support::{mean_seconds, names, timed};

const DT: f64 = 0.01;

fn bench_steps(c: &mut Criterion) {
    let mut group = c.benchmark_group("rk4_step");
    let omega = Vector3::new(0.3, 0.5, -0.2);
    let mut euler = Euler::new(0.3, 0.4, -0.2);
    group.bench_function("euler", |b| {
        timed(b, "euler chart", || {
            euler = rk4_chart_step(black_box(&euler), black_box(&omega), DT);
        })
    });
    let mut nadir = Euler::new(0.3, -1.2, 0.4).to_nadir().unwrap();
    group.bench_function("nadir", |b| {
        timed(b, "nadir chart", || {
            nadir = rk4_chart_step(black_box(&nadir), black_box(&omega), DT);
        })
    });
    let mut zenith = Euler::new(0.3, 1.2, 0.4).to_zenith().unwrap();
    group.bench_function("zenith", |b| {
        timed(b, "zenith chart", || {
            zenith = rk4_chart_step(black_box(&zenith), black_box(&omega), DT);
        })
    });
    // The schemes as the simulation runs them: step + wrap/renormalise + regime comparison.
    let start = Attitude::Euler(Euler::new(0.1, 0.0, 0.05));
    let mut quaternion =
        AttitudeIntegrator::new(&start, Scheme::Quaternion, SwitchingConfig::default());
    group.bench_function("quaternion", |b| {
        timed(b, "quaternion scheme", || {
            quaternion.step(black_box(&omega), DT)
        })
    });
    // A tilted loop at 2 rad/s: four switches every 314 steps, amortised into the figure.
    let loop_rates = Vector3::new(0.0, 2.0, 0.01);
    let mut three =
        AttitudeIntegrator::new(&start, Scheme::ThreeRegime, SwitchingConfig::default());
    group.bench_function("three_regime", |b| {
        timed(b, "three-regime scheme", || {
            three.step(black_box(&loop_rates), DT)
        })
    });
    let mut quaternion_loop =
        AttitudeIntegrator::new(&start, Scheme::Quaternion, SwitchingConfig::default());
    group.bench_function("quaternion_loop", |b| {
        timed(b, "quaternion scheme, same loop", || {
            quaternion_loop.step(black_box(&loop_rates), DT)
        })
    });
    group.finish();
    black_box((euler, nadir, zenith));
    black_box(three.switches().len());
}

const N: usize = 1_000_000;

fn bench_conversions(c: &mut Criterion) {
    // Attitudes spread over the whole sphere, deterministic.
    let eulers: Vec<Euler> = (0..N)
        .map(|i| {
            let x = i as f64;
            Euler::new(
                (x * 0.618_034).sin() * 3.1,
                (x * 0.414_214).sin() * 1.55,
                (x * 0.732_051).sin() * 3.1,
            )
        })
        .collect();
    let matrices: Vec<_> = eulers.iter().map(Euler::earth_from_body).collect();
    let quaternions: Vec<_> = eulers.iter().map(Quaternion::from_euler).collect();
    let nadirs: Vec<Nadir> = eulers.iter().filter_map(|e| e.to_nadir().ok()).collect();
    let mut group = c.benchmark_group("conversions_1e6");
    group.sample_size(10);
    group.bench_function("euler_to_nadir", |b| {
        timed(b, "10⁶ euler → nadir", || {
            let mut acc = 0.0;
            for e in &eulers {
                if let Ok(n) = black_box(e).to_nadir() {
                    acc += n.lambda;
                }
            }
            black_box(acc);
        })
    });
    group.bench_function("matrix_to_euler", |b| {
        timed(b, "10⁶ matrix → euler", || {
            let acc: f64 = matrices
                .iter()
                .map(|m| Euler::from_matrix(black_box(m)).phi)
                .sum();
            black_box(acc);
        })
    });
    group.bench_function("quaternion_to_zenith", |b| {
        timed(b, "10⁶ quaternion → zenith", || {
            let mut acc = 0.0;
            for q in &quaternions {
                if let Ok(z) = black_box(q).to_zenith() {
                    acc += z.delta;
                }
            }
            black_box(acc);
        })
    });
    group.bench_function("nadir_to_matrix", |b| {
        timed(b, "10⁶ nadir → matrix", || {
            let acc: f64 = nadirs
                .iter()
                .map(|n| black_box(n).earth_from_body()[(0, 1)])
                .sum();
            black_box(acc);
        })
    });
    group.bench_function("zenith_to_euler", |b| {
        let zeniths: Vec<Zenith> = eulers.iter().filter_map(|e| e.to_zenith().ok()).collect();
        timed(b, "10⁶ zenith → euler", || {
            let acc: f64 = zeniths.iter().map(|z| black_box(z).to_euler().psi).sum();
            black_box(acc);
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
        let ns = mean_seconds(name).unwrap_or(f64::NAN) * 1e9;
        if name.starts_with("10⁶") {
            println!("  {name:<32} {:>10.2} ms", ns / 1e6);
        } else {
            println!("  {name:<32} {ns:>10.2} ns/step");
        }
    }
    if let (Some(three), Some(quat)) = (
        mean_seconds("three-regime scheme"),
        mean_seconds("quaternion scheme, same loop"),
    ) {
        println!(
            "  ratio three-regime step / quaternion step: {:.2}",
            three / quat
        );
    }
}

fn main() {
    let mut criterion = Criterion::default().configure_from_args();
    bench_steps(&mut criterion);
    bench_conversions(&mut criterion);
    criterion.final_summary();
    print_summary();
}
