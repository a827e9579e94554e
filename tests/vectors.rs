//! Every case of `tests/vectors/conversions.json` and `kinematics.json`, with the tolerances the
//! files state (read from the files, never copied here).

mod support;

use nalgebra::Vector3;
use serde_json::Value;
use stereoflight::attitude::{
    ChartCoordinates, Euler, Nadir, Quaternion, Zenith, angle::wrap_pi, exact::skew,
};
use support::*;

#[test]
fn vectors_match_the_shared_originals() {
    let shared = shared_vectors_dir();
    if !shared.exists() {
        eprintln!(
            "{} not present: testing the committed copy only",
            shared.display()
        );
        return;
    }
    for name in ["conversions.json", "kinematics.json"] {
        let ours = std::fs::read(vectors_dir().join(name)).unwrap();
        let theirs = std::fs::read(shared.join(name)).unwrap();
        assert!(
            ours == theirs,
            "tests/vectors/{name} differs from ../shared/vectors/{name}: copy it again"
        );
    }
}

fn cases(name: &str) -> Vec<Value> {
    let v = load(name);
    let cases = v["cases"].as_array().expect("cases").clone();
    assert!(!cases.is_empty());
    cases
}

/// The singular chart must be reported as undefined: a ChartSingular error, or coordinates of
/// order 1e15 and more (the file's "huge |lam|" alternative). We return the error.
fn assert_singular<T: std::fmt::Debug>(id: &str, what: &str, r: Result<T, impl std::fmt::Debug>) {
    assert!(
        r.is_err(),
        "{id}: {what} should be ChartSingular, got {r:?}"
    );
}

#[test]
fn conversions_match_every_case() {
    let mut checked = 0;
    for case in cases("conversions.json") {
        let id = case["id"].as_str().unwrap();
        let kind = case["attitude_kind"].as_str().unwrap();
        let [psi, theta, phi] = vec3(&case["euler_rad"]);
        let euler = Euler::new(psi, theta, phi);
        let m = matrix(&case["matrix"]);
        let tol_matrix = f(&case["tol_matrix"]);

        // euler_to_matrix
        let err = max_abs_diff(&euler.earth_from_body(), &m);
        assert!(err <= tol_matrix, "{id}: euler→matrix off by {err:e}");

        // euler_to_quat up to sign
        let q = Quaternion::from_euler(&euler);
        let [w, x, y, z] = vec4(&case["quat_wxyz"]);
        let plus = (q.w - w)
            .abs()
            .max((q.x - x).abs())
            .max((q.y - y).abs())
            .max((q.z - z).abs());
        let minus = (q.w + w)
            .abs()
            .max((q.x + x).abs())
            .max((q.y + y).abs())
            .max((q.z + z).abs());
        assert!(
            plus.min(minus) <= 1e-13,
            "{id}: euler→quaternion off by {}",
            plus.min(minus)
        );
        // and back: quaternion → matrix
        let err = max_abs_diff(&q.earth_from_body(), &m);
        assert!(err <= tol_matrix, "{id}: quaternion→matrix off by {err:e}");
        let err = max_abs_diff(&Quaternion::from_matrix(&m).earth_from_body(), &m);
        assert!(
            err <= 1e-13,
            "{id}: matrix→quaternion→matrix off by {err:e}"
        );

        // matrix_to_euler
        let canonical = vec3(&case["euler_canonical_rad"]);
        let e = Euler::from_matrix(&m);
        let theta_tol = if kind == "regular" { 1e-13 } else { 1e-7 };
        assert!(
            (e.theta - canonical[1]).abs() <= theta_tol,
            "{id}: θ {} vs {}",
            e.theta,
            canonical[1]
        );
        if let Some(tol) = case["tol_euler_psi_phi"].as_f64() {
            assert!(
                angle_err(e.psi, canonical[0]) <= tol,
                "{id}: ψ {} vs {}",
                e.psi,
                canonical[0]
            );
            assert!(
                angle_err(e.phi, canonical[2]) <= tol,
                "{id}: φ {} vs {}",
                e.phi,
                canonical[2]
            );
        }
        let err = max_abs_diff(&e.earth_from_body(), &m);
        assert!(err <= 1e-13, "{id}: matrix→euler→matrix off by {err:e}");
        // the canonical form of the given Euler angles is the same attitude
        let err = max_abs_diff(&euler.canonical().earth_from_body(), &m);
        assert!(err <= 1e-13, "{id}: canonical euler off by {err:e}");
        if kind != "regular" {
            assert_eq!(
                euler.canonical().phi,
                0.0,
                "{id}: φ = 0 at an exact vertical"
            );
            assert!(
                angle_err(euler.canonical().psi, canonical[0]) <= 1e-13,
                "{id}"
            );
        }

        // nadir
        match case["nadir"].as_object() {
            None => {
                assert_singular(id, "euler→nadir", euler.to_nadir());
                assert_singular(id, "matrix→nadir", Nadir::from_matrix(&m));
                assert_singular(id, "quaternion→nadir", q.to_nadir());
            }
            Some(n) => {
                let (lam, mu, sigma) = (f(&n["lam"]), f(&n["mu"]), f(&n["sigma"]));
                let tol_lm = f(&n["tol_lam_mu"]);
                let c = euler.to_nadir().unwrap_or_else(|e| panic!("{id}: {e}"));
                assert!(
                    (c.lambda - lam).abs() <= tol_lm,
                    "{id}: λn {} vs {lam}",
                    c.lambda
                );
                assert!((c.mu - mu).abs() <= tol_lm, "{id}: μn {} vs {mu}", c.mu);
                assert!(
                    angle_err(c.sigma, sigma) <= f(&n["tol_sigma_from_euler"]),
                    "{id}: σ"
                );
                let c = Nadir::from_matrix(&m).unwrap_or_else(|e| panic!("{id}: {e}"));
                assert!(
                    (c.lambda - lam).abs() <= tol_lm,
                    "{id}: matrix λn {} vs {lam}",
                    c.lambda
                );
                assert!(
                    (c.mu - mu).abs() <= tol_lm,
                    "{id}: matrix μn {} vs {mu}",
                    c.mu
                );
                if let Some(tol) = n["tol_sigma_from_matrix"].as_f64() {
                    assert!(
                        angle_err(c.sigma, sigma) <= tol,
                        "{id}: matrix σ {} vs {sigma}",
                        c.sigma
                    );
                }
                let exact = Nadir::new(lam, mu, sigma);
                let err = max_abs_diff(&exact.earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: nadir→matrix off by {err:e}");
                let d = 1.0 + lam * lam + mu * mu;
                assert!((exact.d() - d).abs() <= 1e-12 * d, "{id}: D");
                // the other routes to the same chart
                let via_q = q.to_nadir().unwrap_or_else(|e| panic!("{id}: {e}"));
                let err = max_abs_diff(&via_q.earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: quaternion→nadir off by {err:e}");
                let back = Quaternion::from_nadir(&exact).earth_from_body();
                assert!(max_abs_diff(&back, &m) <= 5e-14, "{id}: nadir→quaternion");
                let err = max_abs_diff(&exact.to_euler().earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: nadir→euler off by {err:e}");
            }
        }

        // zenith
        match case["zenith"].as_object() {
            None => {
                assert_singular(id, "euler→zenith", euler.to_zenith());
                assert_singular(id, "matrix→zenith", Zenith::from_matrix(&m));
                assert_singular(id, "quaternion→zenith", q.to_zenith());
            }
            Some(z) => {
                let (lam, mu, delta) = (f(&z["lam"]), f(&z["mu"]), f(&z["delta"]));
                let tol_lm = f(&z["tol_lam_mu"]);
                let c = euler.to_zenith().unwrap_or_else(|e| panic!("{id}: {e}"));
                assert!(
                    (c.lambda - lam).abs() <= tol_lm,
                    "{id}: λz {} vs {lam}",
                    c.lambda
                );
                assert!((c.mu - mu).abs() <= tol_lm, "{id}: μz {} vs {mu}", c.mu);
                assert!(
                    angle_err(c.delta, delta) <= f(&z["tol_delta_from_euler"]),
                    "{id}: δ"
                );
                let c = Zenith::from_matrix(&m).unwrap_or_else(|e| panic!("{id}: {e}"));
                assert!(
                    (c.lambda - lam).abs() <= tol_lm,
                    "{id}: matrix λz {} vs {lam}",
                    c.lambda
                );
                assert!(
                    (c.mu - mu).abs() <= tol_lm,
                    "{id}: matrix μz {} vs {mu}",
                    c.mu
                );
                if let Some(tol) = z["tol_delta_from_matrix"].as_f64() {
                    assert!(
                        angle_err(c.delta, delta) <= tol,
                        "{id}: matrix δ {} vs {delta}",
                        c.delta
                    );
                }
                let exact = Zenith::new(lam, mu, delta);
                let err = max_abs_diff(&exact.earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: zenith→matrix off by {err:e}");
                let via_q = q.to_zenith().unwrap_or_else(|e| panic!("{id}: {e}"));
                let err = max_abs_diff(&via_q.earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: quaternion→zenith off by {err:e}");
                let back = Quaternion::from_zenith(&exact).earth_from_body();
                assert!(max_abs_diff(&back, &m) <= 5e-14, "{id}: zenith→quaternion");
                let err = max_abs_diff(&exact.to_euler().earth_from_body(), &m);
                assert!(err <= 5e-14, "{id}: zenith→euler off by {err:e}");
            }
        }
        checked += 1;
    }
    assert_eq!(checked, 215);
}

fn assert_rhs(id: &str, chart: &str, got: &[f64], want: &[f64]) {
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        let tol = 1e-12 * (1.0 + w.abs());
        assert!(
            (g - w).abs() <= tol,
            "{id} {chart}[{k}]: {g} vs {w} (tol {tol:e})"
        );
    }
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(f).collect()
}

fn check_chart_state(
    id: &str,
    chart: &str,
    entry: &Value,
    omega: &Vector3<f64>,
    m: &nalgebra::Matrix3<f64>,
) {
    let s = nums(&entry["state"]);
    let want = nums(&entry["deriv"]);
    let (got, matrix): (Vec<f64>, _) = match chart {
        "euler" => {
            let e = Euler::new(s[0], s[1], s[2]);
            let r = e.rate(omega);
            (vec![r.psi, r.theta, r.phi], e.earth_from_body())
        }
        "nadir" => {
            let n = Nadir::new(s[0], s[1], s[2]);
            let r = n.rate(omega);
            (vec![r.lambda, r.mu, r.sigma], n.earth_from_body())
        }
        "zenith" => {
            let z = Zenith::new(s[0], s[1], s[2]);
            let r = z.rate(omega);
            (vec![r.lambda, r.mu, r.delta], z.earth_from_body())
        }
        "quat" => {
            let q = Quaternion::new(s[0], s[1], s[2], s[3]);
            let r = q.rate(omega);
            (vec![r.w, r.x, r.y, r.z], q.earth_from_body())
        }
        other => panic!("{id}: unknown chart {other}"),
    };
    assert_rhs(id, chart, &got, &want);
    let err = max_abs_diff(&matrix, m);
    assert!(err <= 5e-14, "{id} {chart}: chart→matrix off by {err:e}");
}

#[test]
fn kinematics_match_every_case() {
    let mut checked = 0;
    for case in cases("kinematics.json") {
        let id = case["id"].as_str().unwrap();
        let omega = Vector3::from(vec3(&case["omega"]));
        let m = matrix(&case["matrix"]);
        let m_dot = matrix(&case["matrix_dot"]);
        let err = max_abs_diff(&(m * skew(&omega)), &m_dot);
        assert!(err <= 1e-13, "{id}: R[ω]× off by {err:e}");
        for (chart, entry) in case["charts"].as_object().unwrap() {
            if entry.is_null() {
                continue;
            }
            check_chart_state(id, chart, entry, &omega, &m);
            checked += 1;
        }
        // Where the file says a chart is undefined, our conversion says so too.
        if case["charts"]["nadir"].is_null() {
            assert!(
                Nadir::from_matrix(&m).is_err(),
                "{id}: nadir should be singular"
            );
        }
        if case["charts"]["zenith"].is_null() {
            assert!(
                Zenith::from_matrix(&m).is_err(),
                "{id}: zenith should be singular"
            );
        }
    }
    assert!(checked > 200, "only {checked} chart states checked");
}

#[test]
fn kinematics_match_every_direct_state() {
    let v = load("kinematics.json");
    let direct = v["direct"].as_array().unwrap();
    assert!(!direct.is_empty());
    for case in direct {
        let id = case["id"].as_str().unwrap();
        let chart = case["chart"].as_str().unwrap();
        let omega = Vector3::from(vec3(&case["omega"]));
        let m = matrix(&case["matrix"]);
        let err = max_abs_diff(&(m * skew(&omega)), &matrix(&case["matrix_dot"]));
        assert!(err <= 1e-13, "{id}: R[ω]× off by {err:e}");
        check_chart_state(id, chart, case, &omega, &m);
    }
}

#[test]
fn wrapping_matches_the_stored_convention() {
    // Angles in the file are stored wrapped to (−π, π]; our wrap agrees on every stored σ, δ.
    for case in cases("conversions.json") {
        for (chart, key) in [("nadir", "sigma"), ("zenith", "delta")] {
            if let Some(v) = case[chart][key].as_f64() {
                assert_eq!(wrap_pi(v), v, "{} {chart}.{key}", case["id"]);
            }
        }
    }
}

/// `near_pole.json` (made with SciPy by `tests/vectors/make_near_pole.py`): 1e-8° … 1° from each
/// pole, every route from a matrix, a quaternion or Euler angles to each chart is exact to its
/// conditioning, and agrees with SciPy's own quaternion of the same matrix.
#[test]
fn near_pole_conversions_are_exact_to_their_conditioning() {
    let mut checked = 0;
    for case in cases("near_pole.json") {
        let id = case["id"].as_str().unwrap();
        let [psi, theta, phi] = vec3(&case["euler_rad"]);
        let euler = Euler::new(psi, theta, phi);
        let m = matrix(&case["matrix"]);
        let [w, x, y, z] = vec4(&case["quat_wxyz"]);
        let q = Quaternion::new(w, x, y, z);
        let tol = f(&case["tol_angle"]);
        let n = &case["nadir"];
        let (lam, mu, sigma) = (f(&n["lam"]), f(&n["mu"]), f(&n["sigma"]));
        let tol_lm = f(&n["tol_lam_mu"]);
        let scipy_sigma = f(&case["scipy_sigma"]);
        for (route, c) in [
            ("matrix", Nadir::from_matrix(&m)),
            ("quaternion", q.to_nadir()),
            ("euler", euler.to_nadir()),
        ] {
            let c = c.unwrap_or_else(|e| panic!("{id}: {route}→nadir: {e}"));
            let err = angle_err(c.sigma, sigma);
            assert!(err <= tol, "{id}: {route}→σ off by {err:e} > {tol:e}");
            let err = angle_err(c.sigma, scipy_sigma);
            assert!(err <= 2.0 * tol, "{id}: {route}→σ vs SciPy {err:e}");
            assert!((c.lambda - lam).abs() <= tol_lm, "{id}: {route}→λn");
            assert!((c.mu - mu).abs() <= tol_lm, "{id}: {route}→μn");
        }
        let z = &case["zenith"];
        let (lam, mu, delta) = (f(&z["lam"]), f(&z["mu"]), f(&z["delta"]));
        let tol_lm = f(&z["tol_lam_mu"]);
        let scipy_delta = f(&case["scipy_delta"]);
        for (route, c) in [
            ("matrix", Zenith::from_matrix(&m)),
            ("quaternion", q.to_zenith()),
            ("euler", euler.to_zenith()),
        ] {
            let c = c.unwrap_or_else(|e| panic!("{id}: {route}→zenith: {e}"));
            let err = angle_err(c.delta, delta);
            assert!(err <= tol, "{id}: {route}→δ off by {err:e} > {tol:e}");
            let err = angle_err(c.delta, scipy_delta);
            assert!(err <= 2.0 * tol, "{id}: {route}→δ vs SciPy {err:e}");
            assert!((c.lambda - lam).abs() <= tol_lm, "{id}: {route}→λz");
            assert!((c.mu - mu).abs() <= tol_lm, "{id}: {route}→μz");
        }
        // Euler angles themselves: ψ and φ alone are as ill-conditioned there as the far chart's
        // angle; the angle about the vertical that the near chart keeps is not.
        let e = Euler::from_matrix(&m);
        let err = if case["pole"] == "nose-up" {
            angle_err(e.psi - e.phi, delta)
        } else {
            angle_err(e.psi + e.phi, sigma)
        };
        assert!(
            err <= tol,
            "{id}: matrix→Euler about the vertical off by {err:e}"
        );
        checked += 1;
    }
    assert_eq!(checked, 102);
}
