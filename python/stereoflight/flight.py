"""Attitudes integrated from body rates in any scheme, and flight scenarios flown through the
6-DOF model: the command line's ``integrate`` and ``simulate`` on arrays."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Mapping, NamedTuple, Union

import numpy as np

from . import _arguments, _core
from .attitude import THRESHOLD_DEFAULT_DEG, Attitude, chart_names, switching

#: The integration schemes: the paper's three-regime switching (Euler / zenith / nadir), its
#: two-regime alternative (zenith / nadir), plain Euler angles (which fail at the vertical,
#: kept to show why) and the renormalised quaternion (the reference).
SCHEMES = ("three-regime", "two-regime", "euler", "quaternion")


class Integration(NamedTuple):
    """What :func:`integrate` gives."""

    #: The N + 1 attitudes: the start, then one after each step, each in the chart the scheme
    #: held it in.
    attitude: Attitude
    #: The time of each, s.
    t: np.ndarray
    #: The chart each was held in.
    charts: np.ndarray
    #: Each switch: {"t", "from", "to", "theta_deg"}.
    switches: List[Dict[str, Any]]


def integrate(
    attitude: Attitude,
    body_rates: Any,
    dt: float,
    *,
    scheme: str = "three-regime",
    threshold_deg: float = THRESHOLD_DEFAULT_DEG,
    hysteresis_deg: float = 0.0,
) -> Integration:
    """Integrates body rates from a start attitude with RK4 in ``scheme``, switching charts at
    ±Θ as the paper's scheme does.

    ``body_rates`` is (N, 3): p, q, r in rad/s (FRD), held for each of the N steps of ``dt``
    seconds (a (3,) row is one step). The start is one attitude. The interpreter's lock is
    released while it runs."""
    if not isinstance(attitude, Attitude):
        raise TypeError(f"attitude must be a stereoflight.Attitude; got {type(attitude).__name__}")
    if not attitude.single and len(attitude) != 1:
        raise ValueError(f"attitude must be one attitude, the start; got {len(attitude)}")
    rates, _ = _arguments.float_rows("body_rates", body_rates, (3,))
    step = _arguments.positive("dt", dt)
    _arguments.choice("scheme", scheme, SCHEMES)
    threshold, hysteresis = switching(threshold_deg, hysteresis_deg)
    core, codes, switches = _core.integrate(attitude._core, rates, step, scheme, threshold, hysteresis)
    t = np.arange(len(rates) + 1, dtype=np.float64) * step
    return Integration(Attitude(core), t, chart_names(codes), json.loads(switches))


class Trajectory:
    """A flown scenario: its columns as arrays (the ``simulate`` CSV's: ``t``, ``north_m`` …
    ``shadow_error``; ``chart`` and ``phase`` as lists of names; ``chart_coordinates`` (N, 4),
    NaN after a three-coordinate chart's third), its switches, and how it ended."""

    def __init__(self, columns: Dict[str, Any]) -> None:
        self.switches: List[Dict[str, Any]] = json.loads(columns.pop("switches"))
        #: "duration", "figure done", or the reason it halted (ground contact, a blow-up).
        self.ended: str = columns.pop("ended")
        self.aircraft: str = columns.pop("aircraft")
        self.scheme: str = columns.pop("scheme")
        self.dt: float = columns.pop("dt")
        self.columns: Dict[str, Any] = columns

    def __getitem__(self, name: str) -> Any:
        try:
            return self.columns[name]
        except KeyError:
            raise KeyError(f"no column {name!r} (valid: {', '.join(self.columns)})") from None

    def __len__(self) -> int:
        return len(self.columns.get("t", ()))

    def __repr__(self) -> str:
        return f"<Trajectory: {self.aircraft}, {len(self)} rows, {len(self.switches)} switches, ended: {self.ended}>"

    @property
    def attitude(self) -> Attitude:
        """The flown attitudes."""
        q = np.column_stack([self.columns[k] for k in ("qw", "qx", "qy", "qz")])
        return Attitude.from_quat(q)

    def to_pandas(self) -> Any:
        """The columns as a ``pandas.DataFrame`` (``chart_coordinates`` as four columns
        ``chart_1`` … ``chart_4``). Needs pandas."""
        pd = _arguments.pandas("Trajectory.to_pandas")
        data: Dict[str, Any] = {}
        for name, values in self.columns.items():
            if name == "chart_coordinates":
                for k in range(4):
                    data[f"chart_{k + 1}"] = values[:, k]
            else:
                data[name] = values
        return pd.DataFrame(data)


def simulate(scenario: Union[str, "os.PathLike[str]", Mapping[str, Any]]) -> Trajectory:
    """Flies a flight scenario through the 6-DOF model, as ``stereoflight simulate`` does: a
    ``.toml`` or ``.json`` file, or a dict with the same fields (docs/scenarios.md). The
    interpreter's lock is released while it flies."""
    if isinstance(scenario, Mapping):
        try:
            text = json.dumps(dict(scenario), allow_nan=False)
        except (TypeError, ValueError) as e:
            raise ValueError(f"scenario: the dict cannot be a scenario file: {e}") from None
        is_json = True
    else:
        path = _arguments.existing_file("scenario", scenario)
        extension = os.path.splitext(path)[1].lower()
        if extension not in (".toml", ".json"):
            raise ValueError(f"scenario {path!r} has extension {extension!r}; valid: .toml, .json")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        is_json = extension == ".json"
    return Trajectory(_core.simulate(text, is_json))
