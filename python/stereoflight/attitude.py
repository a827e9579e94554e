"""``Attitude``: one attitude or N of them in the extended Euler angles.

Each attitude is kept in the representation it was given in (a quaternion, Euler angles,
nadir or zenith coordinates; a matrix is kept as its quaternion), and every conversion goes
by the most exact path from there: zenith coordinates given 1e-12 rad from nose-up come back
to the last digit, where a trip through a matrix or Euler angles would lose most of them.

Conventions: ``R = earth_from_body`` maps body (FRD: forward, right, down) components to Earth
(NED: north, east, down) ones, ``R = Rz(ψ)·Ry(θ)·Rx(φ)``; Hamilton quaternions, scalar first
unless ``scalar_first=False``; radians unless ``degrees=True``.

- Euler angles ψ, θ, φ: singular at both verticals (θ = ±90°), where only ψ − φ (nose-up) or
  ψ + φ (nose-down) is defined.
- Nadir coordinates λ_n, μ_n, σ (Eqs. (8)–(9) of the paper): the stereographic projection of
  the nose onto the plane p_n, with σ = ψ + φ; singular only nose-up.
- Zenith coordinates λ_z, μ_z, δ (Eqs. (14)–(15)): the projection onto p_z, δ = ψ − φ;
  singular only nose-down.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Iterator, List, NamedTuple, Optional

import numpy as np

from . import _arguments
from . import _core

#: The chart names, in the order of the codes the native module returns.
CHART_NAMES = ("euler", "nadir", "zenith", "quaternion")
_CHART_ARRAY = np.array(CHART_NAMES)

#: The threshold Θ of the switching rule unless given, degrees.
THRESHOLD_DEFAULT_DEG = 60.0


def chart_names(codes: np.ndarray) -> np.ndarray:
    """The native module's chart codes as an array of names."""
    return _CHART_ARRAY[codes]


def switching(threshold_deg: Any, hysteresis_deg: Any) -> tuple:
    """Θ and the hysteresis, checked: Θ within 30°–75°, the hysteresis within 0°–10°."""
    return (
        _arguments.number("threshold_deg", threshold_deg, 30.0, 75.0),
        _arguments.number("hysteresis_deg", hysteresis_deg, 0.0, 10.0),
    )


class EveryChart(NamedTuple):
    """One attitude (or N) in every chart at once."""

    #: ψ, θ, φ; ψ and φ NaN where their split at an exact vertical is not defined.
    euler: np.ndarray
    #: λ_n, μ_n, σ; NaN nose-up.
    nadir: np.ndarray
    #: λ_z, μ_z, δ; NaN nose-down.
    zenith: np.ndarray
    #: Digits each chart loses, columns Euler, nadir, zenith; NaN where a chart is singular.
    digits_lost: np.ndarray


class ChartHistory(NamedTuple):
    """The chart the three-regime rule holds each attitude in, and its switches."""

    #: One name a sample: "euler", "nadir" or "zenith".
    charts: np.ndarray
    #: Each switch: {"t", "from", "to", "theta_deg"}, as ``stereoflight log`` writes them.
    switches: List[Dict[str, Any]]


class Attitude:
    """One attitude, or N of them (vectorised like SciPy's ``Rotation``).

    Make one with a ``from_*`` class method; index it like a sequence (``a[3]``, ``a[::10]``,
    ``a[mask]``); read it in any representation with the ``as_*`` methods. A single attitude
    gives arrays without the leading axis and has no ``len``.
    """

    __slots__ = ("_core", "_single")

    def __init__(self, core: "_core.AttitudeArray", single: bool = False) -> None:
        """Use the ``from_*`` class methods; this wraps the native array."""
        if not isinstance(core, _core.AttitudeArray):
            raise TypeError("make an Attitude with Attitude.from_quat, from_matrix, from_euler, from_nadir, from_zenith or from_scipy")
        self._core = core
        self._single = bool(single)

    # ----- making one

    @classmethod
    def from_quat(cls, quat: Any, *, scalar_first: bool = True) -> "Attitude":
        """From unit quaternions, shape (4,) or (N, 4): ``[w, x, y, z]`` (or ``[x, y, z, w]``
        with ``scalar_first=False``, SciPy's default order). Each nonzero quaternion is
        normalised; a zero one raises ``ValueError``."""
        array, single = _arguments.float_rows("quat", quat, (4,))
        return cls(_core.AttitudeArray.from_quat(array, bool(scalar_first)), single)

    @classmethod
    def from_matrix(cls, matrix: Any) -> "Attitude":
        """From rotation matrices ``earth_from_body``, shape (3, 3) or (N, 3, 3), each
        orthonormal within 1e-6 with determinant +1 (else ``ValueError``)."""
        array, single = _arguments.float_rows("matrix", matrix, (3, 3))
        return cls(_core.AttitudeArray.from_matrix(array), single)

    @classmethod
    def from_euler(cls, angles: Any, *, degrees: bool = False) -> "Attitude":
        """From Euler angles ``[ψ, θ, φ]`` (yaw, pitch, roll; SciPy's intrinsic ``"ZYX"``),
        shape (3,) or (N, 3)."""
        array, single = _arguments.float_rows("angles", angles, (3,))
        if degrees:
            array = np.deg2rad(array)
        return cls(_core.AttitudeArray.from_euler(array), single)

    @classmethod
    def from_nadir(cls, coordinates: Any, *, degrees: bool = False) -> "Attitude":
        """From nadir coordinates ``[λ_n, μ_n, σ]``, shape (3,) or (N, 3); σ in degrees with
        ``degrees=True`` (λ and μ have no unit)."""
        array, single = _arguments.float_rows("coordinates", coordinates, (3,))
        if degrees:
            array = array.copy()
            array[:, 2] = np.deg2rad(array[:, 2])
        return cls(_core.AttitudeArray.from_nadir(array), single)

    @classmethod
    def from_zenith(cls, coordinates: Any, *, degrees: bool = False) -> "Attitude":
        """From zenith coordinates ``[λ_z, μ_z, δ]``, shape (3,) or (N, 3); δ in degrees with
        ``degrees=True``."""
        array, single = _arguments.float_rows("coordinates", coordinates, (3,))
        if degrees:
            array = array.copy()
            array[:, 2] = np.deg2rad(array[:, 2])
        return cls(_core.AttitudeArray.from_zenith(array), single)

    @classmethod
    def from_scipy(cls, rotation: Any) -> "Attitude":
        """From a ``scipy.spatial.transform.Rotation`` taken as ``earth_from_body`` (its
        ``apply`` maps body components to Earth ones)."""
        if not (hasattr(rotation, "as_quat") and hasattr(rotation, "single")):
            raise TypeError(f"rotation must be a scipy.spatial.transform.Rotation; got {type(rotation).__name__}")
        return cls.from_quat(rotation.as_quat(), scalar_first=False)

    @classmethod
    def concatenate(cls, attitudes: "List[Attitude]") -> "Attitude":
        """The attitudes of every item of ``attitudes``, in order."""
        items = list(attitudes)
        if not items or not all(isinstance(a, Attitude) for a in items):
            raise TypeError("attitudes must be a non-empty sequence of Attitude")
        core = items[0]._core
        for a in items[1:]:
            core = core.concat(a._core)
        return cls(core, False)

    # ----- the sequence

    @property
    def single(self) -> bool:
        """Whether this is one attitude (made from one row, or one index)."""
        return self._single

    def __len__(self) -> int:
        if self._single:
            raise TypeError("a single attitude has no len()")
        return len(self._core)

    def __getitem__(self, index: Any) -> "Attitude":
        n = len(self._core)
        if self._single:
            raise TypeError("a single attitude cannot be indexed")
        if isinstance(index, (int, np.integer)) and not isinstance(index, bool):
            return Attitude(self._core.take(np.array([int(index)], dtype=np.int64)), True)
        if isinstance(index, slice):
            picked = np.arange(n, dtype=np.int64)[index]
        else:
            picked = np.asarray(index)
            if picked.dtype == bool:
                if picked.shape != (n,):
                    raise IndexError(f"a boolean index must have shape ({n},); got {picked.shape}")
                picked = np.flatnonzero(picked)
            elif picked.dtype.kind not in "iu" or picked.ndim != 1:
                raise IndexError(f"index must be an int, a slice, or a 1-D array of ints or booleans; got {index!r}")
        return Attitude(self._core.take(np.ascontiguousarray(picked, dtype=np.int64)), False)

    def __iter__(self) -> Iterator["Attitude"]:
        for i in range(len(self)):
            yield self[i]

    def __repr__(self) -> str:
        if self._single:
            w, x, y, z = (float(v) for v in self.as_quat())
            return f"Attitude.from_quat([{w!r}, {x!r}, {y!r}, {z!r}])"
        return f"<Attitude: {len(self._core)} attitudes>"

    def _out(self, array: np.ndarray) -> np.ndarray:
        return array[0] if self._single else array

    # ----- reading it

    def as_quat(self, *, scalar_first: bool = True) -> np.ndarray:
        """Unit quaternions, (4,) or (N, 4): ``[w, x, y, z]``, or ``[x, y, z, w]`` with
        ``scalar_first=False``; of q and −q (one attitude) the one whose first nonzero
        component of w, x, y, z is positive."""
        return self._out(self._core.as_quat(bool(scalar_first)))

    def as_matrix(self) -> np.ndarray:
        """``earth_from_body``, (3, 3) or (N, 3, 3)."""
        return self._out(self._core.as_matrix())

    def theta(self, *, degrees: bool = False) -> np.ndarray:
        """The pitch θ ∈ [−90°, 90°], from each attitude's own representation."""
        theta = self._core.theta()
        theta = np.rad2deg(theta) if degrees else theta
        return theta[0] if self._single else theta

    def as_euler(self, *, degrees: bool = False, vertical: str = "nan") -> np.ndarray:
        """Euler angles ``[ψ, θ, φ]``, (3,) or (N, 3).

        At an exact vertical (within 8 ulp) only ψ − φ or ψ + φ is defined. There,
        ``vertical="nan"`` (the default) gives NaN for ψ and φ (θ is ±90°) — never a zero
        that looks like a measurement; ``vertical="canonical"`` gives φ = 0 and ψ the whole
        rotation about the vertical. :meth:`singular` says where. Euler angles given by
        ``from_euler`` come back as given (wrapped to the canonical ranges)."""
        _arguments.choice("vertical", vertical, ("nan", "canonical"))
        angles, chose = self._core.as_euler()
        if vertical == "nan":
            _no_split(angles, chose)
        if degrees:
            angles = np.rad2deg(angles)
        return self._out(angles)

    def as_nadir(self, *, degrees: bool = False) -> np.ndarray:
        """Nadir coordinates ``[λ_n, μ_n, σ]``, (3,) or (N, 3); NaN where the chart is
        singular (nose-up: :meth:`singular` gives the mask). σ in degrees with
        ``degrees=True``."""
        values, _ = self._core.as_nadir()
        if degrees:
            values[:, 2] = np.rad2deg(values[:, 2])
        return self._out(values)

    def as_zenith(self, *, degrees: bool = False) -> np.ndarray:
        """Zenith coordinates ``[λ_z, μ_z, δ]``, (3,) or (N, 3); NaN where the chart is
        singular (nose-down). δ in degrees with ``degrees=True``."""
        values, _ = self._core.as_zenith()
        if degrees:
            values[:, 2] = np.rad2deg(values[:, 2])
        return self._out(values)

    def singular(self, chart: str) -> np.ndarray:
        """Where ``chart`` has no (or, for Euler angles, no unique) coordinates: a bool per
        attitude. ``"nadir"``: nose-up; ``"zenith"``: nose-down; ``"euler"``: an exact
        vertical whose split between ψ and φ was not given; ``"quaternion"``: never."""
        _arguments.choice("chart", chart, CHART_NAMES)
        if chart == "nadir":
            mask = self._core.as_nadir()[1]
        elif chart == "zenith":
            mask = self._core.as_zenith()[1]
        elif chart == "euler":
            mask = self._core.as_euler()[1]
        else:
            mask = np.zeros(len(self._core), dtype=bool)
        return mask[0] if self._single else mask

    def digits_lost(self) -> Dict[str, np.ndarray]:
        """The decimal digits each chart's kinematic equations lose at each attitude (log₁₀ of
        their error amplification, 0 to 15.95): ``{"euler": …, "nadir": …, "zenith": …}``, NaN
        where a chart is singular. Euler angles lose every digit at the verticals; each
        stereographic chart loses them only at its own pole."""
        digits = self._core.every_chart()[4]
        out = {name: digits[:, k] for k, name in enumerate(CHART_NAMES[:3])}
        if self._single:
            return {k: v[0] for k, v in out.items()}
        return out

    def every_chart(self, *, degrees: bool = False) -> EveryChart:
        """Euler angles (NaN ψ, φ at an exact vertical, as :meth:`as_euler`), nadir and zenith
        coordinates and every chart's digits lost, in one pass over the attitudes (on every
        core for large N): the fastest way to all of them."""
        euler, chose, nadir, zenith, digits = self._core.every_chart()
        _no_split(euler, chose)
        if degrees:
            euler = np.rad2deg(euler)
            nadir[:, 2] = np.rad2deg(nadir[:, 2])
            zenith[:, 2] = np.rad2deg(zenith[:, 2])
        return EveryChart(*(self._out(a) for a in (euler, nadir, zenith, digits)))

    def chart(
        self,
        threshold_deg: float = THRESHOLD_DEFAULT_DEG,
        hysteresis_deg: float = 0.0,
        *,
        t: Optional[Any] = None,
    ) -> ChartHistory:
        """The chart the paper's three-regime rule holds each attitude in, taken in order as
        the samples of a flight: Euler angles while |θ| ≤ Θ, then the zenith chart nose-up (the
        nadir chart nose-down) until θ is back below Θ − hysteresis. ``t`` gives each
        sample's time for the switch list (default: its index)."""
        threshold, hysteresis = switching(threshold_deg, hysteresis_deg)
        times = None if t is None else _arguments.times("t", t, len(self._core))
        codes, switches = self._core.follow_charts(threshold, hysteresis, times)
        charts = chart_names(codes)
        return ChartHistory(charts[0] if self._single else charts, json.loads(switches))

    def to_scipy(self) -> Any:
        """As a ``scipy.spatial.transform.Rotation`` (earth_from_body). Needs SciPy."""
        try:
            from scipy.spatial.transform import Rotation
        except ImportError:
            raise ImportError("to_scipy needs SciPy: pip install scipy") from None
        return Rotation.from_quat(self.as_quat(scalar_first=False))


def _no_split(angles: np.ndarray, chose: np.ndarray) -> None:
    """NaN for ψ and φ where the core chose their split at an exact vertical (in place)."""
    if chose.any():
        angles[chose, 0] = np.nan
        angles[chose, 2] = np.nan
