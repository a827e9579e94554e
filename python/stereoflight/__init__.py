"""stereoflight: attitudes through the vertical without a singularity.

The *extended Euler angles* of "Mathematical Simulation of Near-Vertical Flight of Fixed-Wing
Aircraft": classic Euler angles (ψ, θ, φ) in normal flight, zenith coordinates (λ_z, μ_z, δ)
nose-up and nadir coordinates (λ_n, μ_n, σ) nose-down — stereographic projections of the
sphere around the aircraft — switched at ±Θ so that no chart is used at its own pole. From the
same Rust core as the ``stereoflight`` program.

Conventions, once for the whole package: ``R = earth_from_body`` (body FRD components to Earth
NED ones), ``R = Rz(ψ)·Ry(θ)·Rx(φ)``, Hamilton quaternions scalar first (``scalar_first=False``
for SciPy's order), radians unless ``degrees=True``.

- :class:`Attitude`: N attitudes in every chart, digits lost, the chart the switching rule
  holds, SciPy round trips.
- :func:`integrate`, :func:`simulate`: body rates integrated in any scheme; flight scenarios
  flown through the 6-DOF model.
- :func:`read_log`, :func:`analyse`, :func:`analyse_logs`: flight logs, their analysis (the
  command line's numbers to the bit), fleets of them in parallel or on Dask.
- :class:`Widget`: the app in a notebook cell (needs anywidget).
"""

from ._core import __version__
from .attitude import CHART_NAMES, Attitude, ChartHistory, EveryChart
from .flight import SCHEMES, Integration, Trajectory, integrate, simulate
from .logs import (
    FLEET_COLUMNS,
    MAPPING_KEYS,
    Analysis,
    FlightLog,
    analyse,
    analyse_logs,
    read_log,
)




def __getattr__(name):
    # The widget needs anywidget, which a plain install of the package does not.
    if name == "Widget":
        from .widget import Widget

        return Widget
    raise AttributeError(f"module 'stereoflight' has no attribute {name!r}")


__all__ = [
    "Widget",
    "__version__",
    "Attitude",
    "EveryChart",
    "ChartHistory",
    "CHART_NAMES",
    "integrate",
    "Integration",
    "simulate",
    "Trajectory",
    "SCHEMES",
    "read_log",
    "FlightLog",
    "analyse",
    "Analysis",
    "analyse_logs",
    "FLEET_COLUMNS",
    "MAPPING_KEYS",
]
