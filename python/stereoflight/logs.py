"""Real flight logs: read (every format ``stereoflight log`` reads), analysed with the same core
code as the command line, so every number equals its JSON's to the bit, and many logs summed up
in parallel for a fleet."""

from __future__ import annotations

import json
import os
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _arguments, _core
from .attitude import THRESHOLD_DEFAULT_DEG, Attitude, chart_names, switching

PathLike = Union[str, "os.PathLike[str]"]

#: The keys of a CSV's column mapping: the command line's flags without their dashes. Each
#: value is a column (name, or number from 1) or a list of them: ``time``, ``time_unit`` ("s",
#: "ms" or "us"), one of ``euler_deg``/``euler_rad`` (ψ, θ, φ), ``quaternion`` (w, x, y, z),
#: ``matrix`` (R11 … R33), and optionally ``rates_deg``/``rates_rad`` (p, q, r),
#: ``altitude``, ``airspeed``.
MAPPING_KEYS = (
    "time", "time_unit", "euler_deg", "euler_rad", "quaternion", "matrix",
    "rates_deg", "rates_rad", "altitude", "airspeed",
)

#: The digits lost beyond which an interval is reported lossy, unless given.
LOSSY_DIGITS_DEFAULT = 2.0


def _mapping(mapping: Optional[Mapping[str, Any]]) -> Optional[List[tuple]]:
    if mapping is None:
        return None
    if not isinstance(mapping, Mapping):
        raise TypeError(f"mapping must be a dict of {', '.join(MAPPING_KEYS)}; got {type(mapping).__name__}")
    pairs = []
    for key, value in mapping.items():
        if key not in MAPPING_KEYS:
            raise ValueError(f"unknown mapping key {key!r} (valid: {', '.join(MAPPING_KEYS)})")
        if isinstance(value, (str, int)) and not isinstance(value, bool):
            text = str(value)
        elif isinstance(value, Sequence) and all(isinstance(v, (str, int)) and not isinstance(v, bool) for v in value):
            text = ",".join(str(v) for v in value)
        else:
            raise TypeError(f"mapping[{key!r}] must be a column (name or number from 1) or a list of them; got {value!r}")
        pairs.append((key, text))
    return pairs


def _frame(frame: Any) -> str:
    if not isinstance(frame, str):
        raise TypeError(f"frame must be a string: as-logged, tailsitter or rotate:PSI,THETA,PHI; got {frame!r}")
    return frame


class FlightLog:
    """A flight log read by :func:`read_log`: attitudes (unit quaternions, earth_from_body)
    at times in seconds from the first sample, with body rates, position, altitude and
    airspeed where logged."""

    __slots__ = ("_core", "_source")

    def __init__(self, core: "_core.Log") -> None:
        self._core = core
        self._source: Optional[Dict[str, Any]] = None

    def __len__(self) -> int:
        return len(self._core)

    def __repr__(self) -> str:
        s = self.source
        return f"<FlightLog {s['name']!r}: {s['format']}, {len(self)} samples>"

    @property
    def source(self) -> Dict[str, Any]:
        """Where it came from: name, format, where the attitude and rates were read from, the
        first sample's time on the file's clock, the samples skipped (by reason) and notes."""
        if self._source is None:
            self._source = json.loads(self._core.source_json())
        return self._source

    @property
    def t(self) -> np.ndarray:
        """Seconds from the first attitude sample."""
        return self._core.t()

    @property
    def quaternion(self) -> np.ndarray:
        """(N, 4) unit quaternions, earth_from_body, scalar first."""
        return self._core.quaternion()

    @property
    def attitude(self) -> Attitude:
        """The attitudes, as an :class:`Attitude` of N."""
        return Attitude(self._core.attitude())

    @property
    def rates(self) -> Optional[np.ndarray]:
        """(N, 3) body rates p, q, r in rad/s, or None if not logged."""
        return self._core.rates()

    @property
    def position(self) -> Optional[np.ndarray]:
        """(N, 3) position north, east, down from the log's origin, m, or None."""
        return self._core.position()

    @property
    def altitude(self) -> Optional[np.ndarray]:
        """Altitude, m, or None."""
        return self._core.altitude()

    @property
    def airspeed(self) -> Optional[np.ndarray]:
        """Airspeed, m/s, or None."""
        return self._core.airspeed()


def read_log(path: PathLike, *, frame: str = "as-logged", mapping: Optional[Mapping[str, Any]] = None) -> FlightLog:
    """Reads a flight log: a PX4 ULog (``.ulg``), a JSBSim or stereoflight CSV, a flight
    recording, or any CSV with a column ``mapping`` (see :data:`MAPPING_KEYS`).

    ``frame`` is the body frame the attitudes are shown in: ``"as-logged"``, ``"tailsitter"``
    (a VTOL tailsitter's fixed-wing frame from PX4's multicopter one) or
    ``"rotate:PSI,THETA,PHI"`` (degrees). A file that is not there raises
    ``FileNotFoundError``; one that cannot be read (damaged, of no known format, without
    attitudes) raises ``ValueError`` with the reader's reason. Files are bounded as the
    command line bounds them (768 MiB, 5 million samples). The interpreter's lock is released
    while it reads."""
    file = _arguments.existing_file("path", path)
    return FlightLog(_core.read_log(file, _frame(frame), _mapping(mapping)))


class Analysis:
    """A log's analysis (:func:`analyse`): ``stereoflight log``'s summary document as dicts,
    and its per-sample records as arrays."""

    __slots__ = ("_core", "_report", "_samples", "log")

    def __init__(self, core: "_core.Analysis", log: FlightLog) -> None:
        self._core = core
        self._report: Dict[str, Any] = json.loads(core.report_json())
        self._samples: Optional[Dict[str, Any]] = None
        #: The log analysed.
        self.log = log

    def __repr__(self) -> str:
        s = self.summary
        return f"<Analysis of {self.source['name']!r}: {s['samples']} samples, {s['switches']} switches, {s['vertical_passages']} vertical passages>"

    @property
    def report(self) -> Dict[str, Any]:
        """The whole summary document, as ``stereoflight log FILE`` prints it."""
        return self._report

    @property
    def source(self) -> Dict[str, Any]:
        """The log's source (see :attr:`FlightLog.source`)."""
        return self._report["source"]

    @property
    def summary(self) -> Dict[str, Any]:
        """The numbers: samples, duration, sample rate, gaps, time beyond ±Θ, vertical
        excursions and passages, the Euler chart's worst conditioning, switches, lossy
        intervals, and each scheme's drift on the logged rates."""
        return self._report["summary"]

    @property
    def switches(self) -> List[Dict[str, Any]]:
        """The three-regime rule's switches: {"t", "from", "to", "theta_deg"} (the first and
        latest ones of a very long log; :attr:`switch_count` counts all)."""
        return self._report["switches"]

    @property
    def switch_count(self) -> int:
        """Every switch, kept or not."""
        return self._report["switch_count"]

    @property
    def lossy_intervals(self) -> List[Dict[str, Any]]:
        """Where Euler angles lose more than ``digits`` digits: start, end, the most lost and
        when."""
        return self._report["lossy_intervals"]

    @property
    def samples(self) -> Dict[str, Any]:
        """The per-sample records of ``stereoflight log --out``, as columns: ``t``,
        ``quaternion`` (N, 4), ``euler_deg``, ``nadir``, ``zenith`` (N, 3; NaN where singular),
        ``chart`` (names), ``digits_lost``, ``nadir_digits_lost``, ``zenith_digits_lost``
        (NaN where singular), and where logged ``rates``, ``altitude_m``, ``airspeed`` and
        ``drift`` (a dict of arrays by scheme, rad, NaN after a divergence). Made on first use."""
        if self._samples is None:
            samples = self._core.samples()
            samples["chart"] = chart_names(samples["chart"])
            self._samples = samples
        return self._samples

    @property
    def digits_lost(self) -> Dict[str, np.ndarray]:
        """Each chart's digits lost at each sample: {"euler", "nadir", "zenith"}."""
        s = self.samples
        return {"euler": s["digits_lost"], "nadir": s["nadir_digits_lost"], "zenith": s["zenith_digits_lost"]}

    @property
    def drift(self) -> Dict[str, np.ndarray]:
        """Each scheme's drift from the logged attitude, rad (empty without logged rates)."""
        return self.samples.get("drift", {})

    def to_pandas(self) -> Any:
        """The per-sample records as a ``pandas.DataFrame``, with the command line's CSV
        columns (``qw`` … ``drift_quaternion``). Needs pandas."""
        pd = _arguments.pandas("Analysis.to_pandas")
        s = self.samples
        data: Dict[str, Any] = {"t": s["t"]}
        for k, name in enumerate(("qw", "qx", "qy", "qz")):
            data[name] = s["quaternion"][:, k]
        for k, name in enumerate(("psi_deg", "theta_deg", "phi_deg")):
            data[name] = s["euler_deg"][:, k]
        for k, name in enumerate(("lambda_n", "mu_n", "sigma")):
            data[name] = s["nadir"][:, k]
        for k, name in enumerate(("lambda_z", "mu_z", "delta")):
            data[name] = s["zenith"][:, k]
        for name in ("chart", "digits_lost", "nadir_digits_lost", "zenith_digits_lost"):
            data[name] = s[name]
        if "rates" in s:
            for k, name in enumerate(("p", "q", "r")):
                data[name] = s["rates"][:, k]
        for name in ("altitude_m", "airspeed"):
            if name in s:
                data[name] = s[name]
        for scheme, values in s.get("drift", {}).items():
            data["drift_" + scheme.replace("-", "_")] = values
        return pd.DataFrame(data)


def _config(threshold_deg: Any, hysteresis_deg: Any, digits: Any) -> tuple:
    threshold, hysteresis = switching(threshold_deg, hysteresis_deg)
    return threshold, hysteresis, _arguments.number("digits", digits, 0.0, 15.0)


def analyse(
    log: Union[FlightLog, PathLike],
    *,
    threshold_deg: float = THRESHOLD_DEFAULT_DEG,
    hysteresis_deg: float = 0.0,
    digits: float = LOSSY_DIGITS_DEFAULT,
) -> Analysis:
    """Analyses a log as ``stereoflight log`` does: the chart the three-regime rule holds each
    sample in (switching at ±Θ, back at Θ − hysteresis), the digits each chart loses, the
    intervals where Euler angles lose more than ``digits``, and, with logged rates, the drift
    of each integration scheme from the logged attitude. A path is read with
    :func:`read_log`'s defaults. The lock is released while it works."""
    if not isinstance(log, FlightLog):
        log = read_log(log)
    threshold, hysteresis, k = _config(threshold_deg, hysteresis_deg, digits)
    return Analysis(_core.analyse(log._core, threshold, hysteresis, k), log)


#: The columns of a fleet row (:func:`analyse_logs`).
FLEET_COLUMNS = (
    "path", "format", "samples", "duration_s", "sample_rate_hz", "time_beyond_threshold_s",
    "vertical_excursions", "vertical_passages", "switches", "worst_digits_lost",
    "worst_digits_lost_at_s",
    "drift_exact_final_rad", "drift_three_regime_final_rad", "drift_two_regime_final_rad",
    "drift_euler_final_rad", "drift_quaternion_final_rad",
    "drift_exact_max_rad", "drift_three_regime_max_rad", "drift_two_regime_max_rad",
    "drift_euler_max_rad", "drift_quaternion_max_rad", "error", "problems",
)


def analyse_logs(
    paths: Union[PathLike, Iterable[PathLike]],
    workers: Optional[int] = None,
    *,
    frame: str = "as-logged",
    mapping: Optional[Mapping[str, Any]] = None,
    threshold_deg: float = THRESHOLD_DEFAULT_DEG,
    hysteresis_deg: float = 0.0,
    digits: float = LOSSY_DIGITS_DEFAULT,
) -> List[Dict[str, Any]]:
    """Sums up many logs, one row (a dict of :data:`FLEET_COLUMNS`) a log, in the order given:
    duration, time beyond ±Θ, vertical passages, switches, the worst digits Euler angles lose,
    each scheme's drift (final and largest), and ``problems`` (samples skipped, notes, a
    scheme's divergence). A log that cannot be read gives a row whose ``error`` says why, not
    an exception, so one bad file does not stop a fleet.

    ``workers`` threads (default: every core) share the logs, the interpreter's lock released.
    This is a plain module-level function, so Dask can ship it to a cluster::

        from dask.distributed import Client
        client = Client()                       # or the address of a cluster's scheduler
        rows = sum(client.gather(client.map(analyse_logs, [paths[i::64] for i in range(64)])), [])
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    items = []
    for i, p in enumerate(paths):
        if not isinstance(p, (str, os.PathLike)):
            raise TypeError(f"paths[{i}] must be a path (str or os.PathLike); got {type(p).__name__}")
        items.append(os.fsdecode(os.fspath(p)))
    if workers is not None:
        if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
            raise ValueError(f"workers = {workers!r} must be a whole number ≥ 1, or None for every core")
        workers = int(workers)
    threshold, hysteresis, k = _config(threshold_deg, hysteresis_deg, digits)
    rows = _core.analyse_logs(items, _frame(frame), threshold, hysteresis, k, workers, _mapping(mapping))
    return [json.loads(r) for r in rows]
