"""Writes tests/vectors/near_pole.json: attitudes 1e-8° … 1° from each pole, made with SciPy.

The matrix → chart conversions must be exact to their conditioning: a float64 matrix holds every
entry to about one ulp, and near a chart's pole the chart's angle about the vertical (σ = ψ + φ
nose-up, δ = ψ − φ nose-down) moves by about 2·ε/d for a change of ε in the matrix, d being the
distance from the pole in radians. This file gives, for each case, the matrix and quaternion that
SciPy's `Rotation` makes from the Euler angles, the exact chart values (from the Euler angles, in
closed form), SciPy's own σ and δ from its quaternion of the same matrix, and the tolerances that
conditioning allows. The generator checks that SciPy itself meets them, so the tolerance is one an
independent library achieves.

Run (not needed for the tests, which read the committed JSON):
    pip install scipy==1.17.1 numpy
    python3 tests/vectors/make_near_pole.py > tests/vectors/near_pole.json
"""

import json
import math
import sys

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

EPS = np.finfo(float).eps


def wrap(a):
    """Into (−π, π]."""
    a = math.remainder(a, 2 * math.pi)
    return math.pi if a == -math.pi else a


def angle_err(a, b):
    return abs(wrap(a - b))


def case(pole, d_deg, psi, phi, index):
    d = math.radians(d_deg)
    theta = (math.pi / 2 - d) if pole == "nose-up" else (-math.pi / 2 + d)
    rot = Rotation.from_euler("ZYX", [psi, theta, phi])
    m = rot.as_matrix()
    q = rot.as_quat(scalar_first=True)
    # SciPy's as_euler gives up within about 1e-7 rad of the pole ("gimbal lock", φ set to 0), so
    # its peer values come from SciPy's own matrix → quaternion, through the half-angle form
    # σ = 2 arg((w − y) + i(z + x)), δ = 2 arg((w + y) + i(z − x)).
    w, x, y, z = Rotation.from_matrix(m).as_quat(scalar_first=True)
    # f_n = tan(θ/2 + π/4): cot(d/2) nose-up, tan(d/2) nose-down, without cancellation.
    f_n = 1.0 / math.tan(d / 2) if pole == "nose-up" else math.tan(d / 2)
    f_z = 1.0 / f_n
    sigma, delta = wrap(psi + phi), wrap(psi - phi)
    # The angle about the vertical is ill-conditioned as 2ε/d at its chart's pole; the stereographic
    # point's relative error is ε/d the same way. A margin of 8 covers the matrix's own rounding.
    tol_angle = 8 * EPS / d + 1e-13
    tol_rel = 8 * EPS / d + 1e-13
    out = {
        "id": f"{pole}-{d_deg:.0e}-{index}",
        "pole": pole,
        "distance_deg": d_deg,
        "euler_rad": [psi, theta, phi],
        "matrix": m.tolist(),
        "quat_wxyz": q.tolist(),
        "nadir": {
            "lam": f_n * math.cos(psi),
            "mu": f_n * math.sin(psi),
            "sigma": sigma,
            "tol_lam_mu": tol_rel * f_n,
        },
        "zenith": {
            "lam": f_z * math.cos(psi),
            "mu": f_z * math.sin(psi),
            "delta": delta,
            "tol_lam_mu": tol_rel * f_z,
        },
        "scipy_sigma": wrap(2 * math.atan2(z + x, w - y)),
        "scipy_delta": wrap(2 * math.atan2(z - x, w + y)),
        "tol_angle": tol_angle,
    }
    # The chart whose pole this is near has no value there only beyond float64's reach; both
    # angles are checked, and SciPy must meet the tolerance it is given.
    for name, ours, exact in (("sigma", out["scipy_sigma"], sigma), ("delta", out["scipy_delta"], delta)):
        err = angle_err(ours, exact)
        if err > tol_angle:
            sys.exit(f"{out['id']}: scipy's {name} is off by {err:e} > {tol_angle:e}")
    return out


def main():
    rng = np.random.default_rng(20261217)
    cases = []
    for pole in ("nose-up", "nose-down"):
        for exponent in np.arange(-8.0, 0.01, 0.5):
            d_deg = float(10.0**exponent)
            for index in range(3):
                psi, phi = rng.uniform(-math.pi, math.pi, 2)
                cases.append(case(pole, d_deg, float(psi), float(phi), index))
    json.dump(
        {
            "description": __doc__.strip().splitlines()[0],
            "made_with": f"scipy {scipy.__version__}, numpy {np.__version__}",
            "conventions": "euler_rad = [psi, theta, phi], aerospace Z-Y-X (scipy 'ZYX' intrinsic); "
            "matrix = earth_from_body (rows north, east, down); quat_wxyz scalar first",
            "cases": cases,
        },
        sys.stdout,
        indent=1,
    )
    sys.stdout.write("\n")


main()
