"""The package against SciPy's ``Rotation``: where SciPy can answer (away from the poles) the two
agree to the bounds the Rust tests use; near the poles the committed SciPy-made vectors hold the
charts' exact values, which every route of the package reaches and SciPy's Euler angles do not."""

import math
import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import stereoflight as sf
from conftest import vectors

N = 100_000
#: 8 ulp of 1: the bound of docs/spec/formulas.md §4 (8ε/d + 1e-13 near a pole at distance d).
EPS8 = 8 * np.finfo(float).eps


@pytest.fixture(scope="module")
def random_rotations():
    return Rotation.random(N, random_state=20261221)


def angle_error(a, b):
    return np.abs(np.angle(np.exp(1j * (np.asarray(a) - np.asarray(b)))))


def test_matrices_and_quaternions_agree_on_random_attitudes(random_rotations):
    r = random_rotations
    a = sf.Attitude.from_scipy(r)
    assert len(a) == N
    assert np.max(np.abs(a.as_matrix() - r.as_matrix())) < EPS8
    # The same rotation up to the quaternion's sign.
    q = a.as_quat(scalar_first=False)
    dots = np.abs(np.sum(q * r.as_quat(), axis=1))
    assert np.max(np.abs(dots - 1.0)) < 1e-15
    # SciPy's own scalar-first order, and the package's default, are one array.
    assert np.array_equal(a.as_quat(), np.roll(q, 1, axis=1))
    back = sf.Attitude.from_quat(r.as_quat(scalar_first=True))
    assert np.max(np.abs(back.as_matrix() - r.as_matrix())) < EPS8


def test_euler_angles_agree_with_scipy_as_far_as_scipy_is_conditioned(random_rotations):
    r = random_rotations
    ours = sf.Attitude.from_quat(r.as_quat(), scalar_first=False).as_euler()
    theirs = r.as_euler("ZYX")
    theta = theirs[:, 1]
    # θ is well conditioned everywhere; ψ and φ lose digits as sec θ, in both programs.
    assert np.max(np.abs(ours[:, 1] - theta)) < EPS8
    bound = EPS8 / np.cos(theta) ** 2
    assert np.all(angle_error(ours[:, 0], theirs[:, 0]) <= bound)
    assert np.all(angle_error(ours[:, 2], theirs[:, 2]) <= bound)
    # Euler angles in, the same attitude out.
    again = sf.Attitude.from_euler(theirs)
    assert np.max(np.abs(again.as_matrix() - r.as_matrix())) < EPS8


def test_nadir_and_zenith_follow_eqs_8_and_14_from_scipys_euler_angles(random_rotations):
    r = random_rotations
    e = r.as_euler("ZYX")
    psi, theta, phi = e.T
    keep = np.abs(theta) < np.deg2rad(80.0)
    a = sf.Attitude.from_scipy(r)
    nadir, zenith = a.as_nadir()[keep], a.as_zenith()[keep]
    psi, theta, phi = psi[keep], theta[keep], phi[keep]
    f_n = np.tan(theta / 2 + np.pi / 4)
    f_z = 1 / f_n
    assert np.allclose(nadir[:, 0], f_n * np.cos(psi), rtol=1e-12, atol=1e-13)
    assert np.allclose(nadir[:, 1], f_n * np.sin(psi), rtol=1e-12, atol=1e-13)
    assert np.all(angle_error(nadir[:, 2], psi + phi) < 1e-12)
    assert np.allclose(zenith[:, 0], f_z * np.cos(psi), rtol=1e-12, atol=1e-13)
    assert np.allclose(zenith[:, 1], f_z * np.sin(psi), rtol=1e-12, atol=1e-13)
    assert np.all(angle_error(zenith[:, 2], psi - phi) < 1e-12)
    # The charts' inverse maps give the attitude back.
    for chart in (sf.Attitude.from_nadir(a.as_nadir()), sf.Attitude.from_zenith(a.as_zenith())):
        assert np.max(np.abs(chart.as_matrix() - r.as_matrix())) < 1e-12


def test_every_chart_in_one_pass_is_each_chart_alone(random_rotations):
    a = sf.Attitude.from_scipy(random_rotations[:5000])
    every = a.every_chart()
    assert np.array_equal(every.euler, a.as_euler())
    assert np.array_equal(every.nadir, a.as_nadir())
    assert np.array_equal(every.zenith, a.as_zenith())
    digits = a.digits_lost()
    for k, chart in enumerate(("euler", "nadir", "zenith")):
        assert np.array_equal(every.digits_lost[:, k], digits[chart])
    # Each chart loses at most 15.95 digits, and never where it is far from its pole.
    assert np.nanmax(every.digits_lost) <= 15.96
    theta = a.theta()
    assert np.all(digits["nadir"][theta < 0] <= 0.31)
    assert np.all(digits["zenith"][theta > 0] <= 0.31)


def test_near_pole_vectors_are_met_by_every_route_where_scipy_zeroes_roll():
    cases = vectors("near_pole.json")
    assert len(cases) == 102
    zeroed = 0
    for case in cases:
        tol = case["tol_angle"]
        routes = {
            "matrix": sf.Attitude.from_matrix(case["matrix"]),
            "quaternion": sf.Attitude.from_quat(case["quat_wxyz"]),
            "euler": sf.Attitude.from_euler(case["euler_rad"]),
        }
        for chart, angle in (("nadir", "sigma"), ("zenith", "delta")):
            want = case[chart]
            for route, a in routes.items():
                got = getattr(a, f"as_{chart}")()
                where = f"{case['id']}: {route} → {chart}"
                assert angle_error(got[2], want[angle]) <= tol, where
                assert angle_error(got[2], case[f"scipy_{angle}"]) <= 2 * tol, where
                assert abs(got[0] - want["lam"]) <= want["tol_lam_mu"], where
                assert abs(got[1] - want["mu"]) <= want["tol_lam_mu"], where
        # Closest to the pole SciPy declares gimbal lock and sets φ to zero; the package keeps
        # φ to its conditioning (about ε/d) and says nothing is singular.
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            _, _, scipy_phi = Rotation.from_matrix(case["matrix"]).as_euler("ZYX")
        phi = case["euler_rad"][2]
        ours = routes["matrix"].as_euler()
        assert angle_error(ours[2], phi) <= tol, case["id"]
        assert not routes["matrix"].singular("euler"), case["id"]
        if caught and scipy_phi == 0.0:
            assert abs(phi) > 1e3 * tol, case["id"]
            zeroed += 1
    assert zeroed >= 10


def test_exact_verticals_give_nan_not_a_silent_zero():
    up = sf.Attitude.from_matrix([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    e = up.as_euler(degrees=True)
    assert e[1] == 90.0 and math.isnan(e[0]) and math.isnan(e[2])
    assert up.singular("euler") and up.singular("nadir") and not up.singular("zenith")
    assert np.isnan(up.as_nadir()).all()
    assert np.max(np.abs(up.as_zenith())) < 1e-15
    assert np.array_equal(up.as_euler(vertical="canonical", degrees=True), [0.0, 90.0, 0.0])
    # SciPy, for comparison, warns and reports a zero.
    with pytest.warns(UserWarning, match="Gimbal lock"):
        Rotation.from_matrix(up.as_matrix()).as_euler("ZYX")
    down = sf.Attitude.from_euler([30.0, -90.0, 10.0], degrees=True)
    assert np.allclose(down.as_euler(degrees=True), [30.0, -90.0, 10.0])
    assert not down.singular("euler") and down.singular("zenith")
    assert abs(down.as_nadir(degrees=True)[2] - 40.0) < 1e-12


def test_conversion_vectors_at_exact_verticals_and_beyond():
    for case in vectors("conversions.json"):
        a = sf.Attitude.from_matrix(case["matrix"])
        assert np.max(np.abs(a.as_matrix() - np.array(case["matrix"]))) <= case["tol_matrix"], case["id"]
        for chart, angle in (("nadir", "sigma"), ("zenith", "delta")):
            want = case[chart]
            got = getattr(a, f"as_{chart}")()
            if want is None:
                assert np.isnan(got).all() and a.singular(chart), case["id"]
            else:
                assert abs(got[0] - want["lam"]) <= want["tol_lam_mu"], case["id"]
                assert abs(got[1] - want["mu"]) <= want["tol_lam_mu"], case["id"]
                tol = want[f"tol_{angle}_from_matrix"]
                if tol is not None:
                    assert angle_error(got[2], want[angle]) <= tol, case["id"]


def test_scipy_round_trips():
    r = Rotation.random(1000, random_state=7)
    back = sf.Attitude.from_scipy(r).to_scipy()
    assert np.max((r.inv() * back).magnitude()) < 1e-15
    one = Rotation.from_euler("ZYX", [10, 20, 30], degrees=True)
    a = sf.Attitude.from_scipy(one)
    assert a.single and np.allclose(a.as_euler(degrees=True), [10, 20, 30], atol=1e-13)
    assert a.to_scipy().single
    assert (one.inv() * a.to_scipy()).magnitude() < 1e-15
