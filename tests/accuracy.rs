//! Integration against the exact solution R0·exp(t[ω]×) on piecewise-constant body-rate
//! profiles through and near the vertical (docs/spec/formulas.md §6). Scenario files live in
//! `assets/scenarios/kinematic/`; `cargo run --release --example accuracy` prints the full table.

mod support;

use stereoflight::attitude::{Chart, Scheme, SwitchingConfig};
use support::*;

const NEAR_VERTICAL_FIGURES: [&str; 6] = [
    "loop.json",
    "tilted-loop.json",
    "hammerhead.json",
    "pivot.json",
    "vertical-roll.json",
    "tilted-vertical-roll.json",
];

#[test]
fn plain_euler_fails_where_formulas_says_it_does() {
    // A loop tilted 0.1° passes near, not through, the vertical: Euler loses ~1e-2 rad.
    let tilted = scenario("tilted-loop.json");
    let euler = final_error(&tilted, Scheme::EulerOnly, 0.01);
    let three = final_error(&tilted, Scheme::ThreeRegime, 0.01);
    assert!(euler > 1e-3, "Euler on the tilted loop: {euler:e}");
    assert!(three < 1e-11, "three-regime on the tilted loop: {three:e}");

    // A yaw pivot at the vertical: Euler's error is large and does not fall at fourth order.
    let hammerhead = scenario("hammerhead.json");
    let coarse = final_error(&hammerhead, Scheme::EulerOnly, 0.01);
    let fine = final_error(&hammerhead, Scheme::EulerOnly, 0.005);
    assert!(
        coarse > 1e-3 && fine > 1e-3,
        "Euler pivot: {coarse:e}, {fine:e}"
    );
    assert!(
        coarse / fine < 4.0,
        "Euler pivot converges: {coarse:e} → {fine:e}"
    );

    // A pure loop through exactly ±90° does not show the failure (q alone never meets sec θ).
    let pure = final_error(&scenario("loop.json"), Scheme::EulerOnly, 0.01);
    assert!(pure < 1e-10, "Euler on the pure loop: {pure:e}");
}

/// err(dt)/err(dt/2) for a fourth-order method is 2⁴ = 16. The band allows for the switch
/// instants moving with dt and for rounding at the fine step.
fn assert_fourth_order(name: &str, scheme: Scheme, dt: f64) {
    let s = scenario(name);
    let coarse = final_error(&s, scheme, dt);
    let fine = final_error(&s, scheme, dt / 2.0);
    let ratio = coarse / fine;
    assert!(
        (12.0..21.0).contains(&ratio),
        "{scheme} on {name}: error {coarse:e} at dt = {dt}, {fine:e} at dt/2, ratio {ratio}"
    );
}

#[test]
fn every_scheme_converges_at_fourth_order() {
    for scheme in [Scheme::ThreeRegime, Scheme::TwoRegime, Scheme::Quaternion] {
        for name in ["tumble-1.json", "tumble-2.json", "tumble-3.json"] {
            assert_fourth_order(name, scheme, 0.02);
        }
        // Through the vertical, with steps large enough that truncation beats rounding.
        assert_fourth_order("hammerhead.json", scheme, 0.04);
        assert_fourth_order("tilted-loop.json", scheme, 0.04);
    }
    // Plain Euler converges too, where its path stays away from the vertical.
    assert_fourth_order("tumble-2.json", Scheme::EulerOnly, 0.02);
    assert_fourth_order("tumble-3.json", Scheme::EulerOnly, 0.02);
}

#[test]
fn three_regime_matches_or_beats_quaternion_on_near_vertical_figures() {
    for name in NEAR_VERTICAL_FIGURES {
        let s = scenario(name);
        for dt in [0.01, 0.005] {
            let three = final_error(&s, Scheme::ThreeRegime, dt);
            let quat = final_error(&s, Scheme::Quaternion, dt);
            assert!(
                three <= quat,
                "{name} at dt = {dt}: three-regime {three:e} vs quaternion {quat:e}"
            );
        }
    }
}

#[test]
fn vertical_rolls_are_exact_in_zenith_coordinates() {
    // δ̇ = −p with q = r = 0: RK4 is exact, only rounding is left.
    for name in ["vertical-roll.json", "tilted-vertical-roll.json"] {
        let s = scenario(name);
        let three = final_error(&s, Scheme::ThreeRegime, 0.01);
        let quat = final_error(&s, Scheme::Quaternion, 0.01);
        assert!(three < 1e-12, "{name}: {three:e}");
        assert!(
            three * 100.0 < quat,
            "{name}: three-regime {three:e} vs quaternion {quat:e}"
        );
    }
}

#[test]
fn generic_tumbling_costs_the_charts_some_accuracy() {
    // Honest about the other side (README "Accuracy"): on fast random tumbling the charts are
    // several to ~30× less accurate than quaternion RK4, never catastrophically.
    for name in ["tumble-1.json", "tumble-2.json", "tumble-3.json"] {
        let s = scenario(name);
        let three = final_error(&s, Scheme::ThreeRegime, 0.01);
        let quat = final_error(&s, Scheme::Quaternion, 0.01);
        let ratio = three / quat;
        assert!(three < 1e-7, "{name}: three-regime error {three:e}");
        assert!(
            (1.0..50.0).contains(&ratio),
            "{name}: three-regime/quaternion = {ratio}"
        );
    }
}

#[test]
fn two_regime_is_less_accurate_than_three_regime() {
    for name in [
        "tilted-loop.json",
        "hammerhead.json",
        "pivot.json",
        "tumble-1.json",
    ] {
        let s = scenario(name);
        let two = final_error(&s, Scheme::TwoRegime, 0.01);
        let three = final_error(&s, Scheme::ThreeRegime, 0.01);
        assert!(
            two > 2.0 * three,
            "{name}: two-regime {two:e}, three-regime {three:e}"
        );
    }
}

#[test]
fn hammerhead_switches_euler_zenith_euler_nadir_euler() {
    let s = scenario("hammerhead.json");
    let run = s
        .integrate(Scheme::ThreeRegime, SwitchingConfig::default(), 0.01)
        .unwrap();
    let sequence: Vec<(Chart, Chart)> = run.switches().iter().map(|w| (w.from, w.to)).collect();
    assert_eq!(
        sequence,
        [
            (Chart::Euler, Chart::Zenith),
            (Chart::Zenith, Chart::Euler),
            (Chart::Euler, Chart::Nadir),
            (Chart::Nadir, Chart::Euler),
        ]
    );
    let threshold = SwitchingConfig::default().threshold();
    for w in run.switches() {
        // Each switch is logged one step after θ crossed ±Θ: within one step's pitch change.
        assert!((w.theta.abs() - threshold).abs() < 0.01, "{w:?}");
    }
    assert_eq!(run.attitude().chart(), Chart::Euler);

    let two = s
        .integrate(Scheme::TwoRegime, SwitchingConfig::default(), 0.01)
        .unwrap();
    let sequence: Vec<(Chart, Chart)> = two.switches().iter().map(|w| (w.from, w.to)).collect();
    assert_eq!(sequence, [(Chart::Zenith, Chart::Nadir)]);
}

#[test]
fn threshold_trades_accuracy_smoothly() {
    // Any Θ in the allowed range keeps the hammerhead accurate; 75° lets the Euler chart run
    // where it has lost more than one digit, and shows it.
    let s = scenario("tilted-loop.json");
    let at = |deg| {
        let config = SwitchingConfig::from_degrees(deg, 0.0).unwrap();
        final_error_with(&s, Scheme::ThreeRegime, config, 0.01)
    };
    for deg in [30.0, 45.0, 60.0, 75.0] {
        assert!(at(deg) < 1e-10, "Θ = {deg}°: {:e}", at(deg));
    }
    assert!(
        at(75.0) > at(45.0),
        "Θ = 75°: {:e}, 45°: {:e}",
        at(75.0),
        at(45.0)
    );
}
