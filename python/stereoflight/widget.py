"""``Widget``: the stereoflight app in a notebook cell (JupyterLab, Notebook 7, VS Code), built
on anywidget. Its front end and its WebAssembly module come from this package (no network, no
CDN); its traits follow the flight both ways, and its events call Python back.

    w = stereoflight.Widget(maneuver="hammerhead", view="sphere")
    w.on_switch(lambda s: print(s["from"], "→", s["to"], "at", s["t"]))
    w                                  # the last expression of a cell shows it
    w.attitude = [0, 89.9, 0]          # ψ, θ, φ in degrees: the drawn attitude follows
    w.state["euler_deg"]               # what it shows now (read only)
"""

from __future__ import annotations

import json
import os
import pathlib
from typing import Any, Callable, Dict, List, Optional, Union

from . import _arguments, _core

try:
    import anywidget
    import traitlets
except ImportError as missing:  # pragma: no cover - said when the widget is asked for
    raise ImportError("stereoflight.Widget needs anywidget: pip install anywidget") from missing

_STATIC = pathlib.Path(__file__).parent / "static"
_NAMES = _core.names()
_MODULE: Optional[bytes] = None


def _module_bytes() -> bytes:
    """The WebAssembly module the wheel carries, read once."""
    global _MODULE
    if _MODULE is None:
        path = _STATIC / "stereoflight_bg.wasm"
        if not path.exists():
            raise RuntimeError(f"this stereoflight was built without its widget ({path} is missing): build the wheel with `cargo xtask wheel`")
        _MODULE = path.read_bytes()
    return _MODULE


def _name_trait(kind: str, default: str, allow_empty: bool = False) -> "traitlets.Unicode":
    valid = tuple(_NAMES[kind])

    class Name(traitlets.Unicode):
        def validate(self, obj: Any, value: Any) -> str:
            value = super().validate(obj, value)
            if allow_empty and value == "":
                return value
            if value not in valid:
                raise traitlets.TraitError(f"unknown {kind} {value!r} (valid: {', '.join(valid)})")
            return value

    return Name(default).tag(sync=True)


class Widget(anywidget.AnyWidget):
    """The app in a notebook cell.

    Traits (set them, or read them back; both ways unless read-only):

    - ``maneuver``: the figure flown from the start (``loop``, ``hammerhead``, ``vertical-roll``,
      ``immelmann``, ``split-s``, ``cuban-eight``, or ``""``); :meth:`run_maneuver` flies one now;
    - ``view``: ``overview``, ``sphere``, ``nadir``, ``zenith``, ``flight``, ``compare``,
      ``threshold``, ``adi`` or ``full``; ``ui``: ``minimal``, ``full`` or ``none``;
    - ``attitude``: ψ, θ, φ in degrees — setting it places the aircraft there; it follows the
      flight as it flies (ten times a second);
    - ``threshold_deg``: Θ of the switching rule, 30–75;
    - ``height``: the cell's height in pixels; ``autoplay``;
    - ``state`` (read-only): what the app shows now — the attitude in every chart, the chart that
      holds it, the phase, t (the page API's ``state()``); ``backend`` (read-only): ``WebGPU`` or
      ``WebGL2``.

    Events: :meth:`on_switch` (each chart switch: ``t``, ``from``, ``to``, ``theta_deg``),
    :meth:`on_goal` (an exercise done), :meth:`on_loaded` (a log opened), :meth:`on_error`.
    """

    _esm = _STATIC / "widget.js"
    _module = traitlets.Bytes().tag(sync=True)
    maneuver = _name_trait("maneuver", "", allow_empty=True)
    view = _name_trait("view", "overview")
    ui = _name_trait("ui", "minimal")
    attitude = traitlets.List(traitlets.Float(), default_value=[0.0, 0.0, 0.0], minlen=3, maxlen=3).tag(sync=True)
    threshold_deg = traitlets.Float(60.0).tag(sync=True)
    goals = traitlets.Unicode("").tag(sync=True)
    height = traitlets.Int(420).tag(sync=True)
    autoplay = traitlets.Bool(True).tag(sync=True)
    # What a call asks of the page, kept as traits so that a call made before the cell is shown
    # (or while it is redrawn) is not lost: the log to show (its name and bytes) and a count of
    # `run_maneuver` calls, each of which flies `maneuver` again.
    _log = traitlets.Bytes(b"").tag(sync=True)
    _log_name = traitlets.Unicode("").tag(sync=True)
    _runs = traitlets.Int(0).tag(sync=True)
    state = traitlets.Dict(read_only=True).tag(sync=True)
    backend = traitlets.Unicode("", read_only=True).tag(sync=True)

    def __init__(self, *, log: Union[None, str, "os.PathLike[str]", bytes] = None, goals: Any = None, **traits: Any) -> None:
        """``Widget(maneuver=..., view=..., ui=..., attitude=[ψ, θ, φ], threshold_deg=..., height=...,
        log=path_or_bytes, goals=list_or_json)``."""
        if goals is not None:
            traits["goals"] = self._goals_text(goals)
        super().__init__(_module=_module_bytes(), **traits)
        self._callbacks: Dict[str, List[Callable[[Any], Any]]] = {"switch": [], "goal": [], "loaded": [], "error": []}
        self.on_msg(self._on_message)
        if log is not None:
            self.load_log(log)

    @traitlets.validate("threshold_deg")
    def _check_threshold(self, proposal: Any) -> float:
        return _arguments.number("threshold_deg", proposal["value"], 30.0, 75.0)

    @traitlets.validate("attitude")
    def _check_attitude(self, proposal: Any) -> List[float]:
        values = [float(v) for v in proposal["value"]]
        if not all(abs(v) < float("inf") for v in values):
            raise traitlets.TraitError(f"attitude {values} must be three finite angles ψ, θ, φ in degrees")
        return values

    @traitlets.validate("height")
    def _check_height(self, proposal: Any) -> int:
        value = proposal["value"]
        if not 120 <= value <= 4000:
            raise traitlets.TraitError(f"height {value} is out of range (allowed 120–4000 pixels)")
        return value

    # ----- calls

    def run_maneuver(self, name: str) -> None:
        """Flies a figure now, from where the aircraft is."""
        _arguments.choice("maneuver", name, tuple(_NAMES["maneuver"]))
        with self.hold_sync():
            self.maneuver = name
            self._runs += 1

    def play(self) -> None:
        """Runs the simulation."""
        self.send({"call": "play"})

    def pause(self) -> None:
        """Pauses it."""
        self.send({"call": "pause"})

    def load_log(self, log: Union[str, "os.PathLike[str]", bytes]) -> None:
        """Replays a flight log in place of the flight: a path (read here, in the kernel) or its
        bytes (a ULog or a CSV). The bytes are read first as the page will read them, so a log
        it cannot show raises ``ValueError`` here, with the reader's reason, not in the page."""
        if isinstance(log, (bytes, bytearray, memoryview)):
            data, name = bytes(log), "log"
        else:
            path = _arguments.existing_file("log", log)
            with open(path, "rb") as f:
                data = f.read()
            name = os.path.basename(path)
        _core.check_log_bytes(name, data)
        with self.hold_sync():
            self._log_name = name
            self._log = data

    def close_log(self) -> None:
        """Back to the flight."""
        with self.hold_sync():
            self._log_name = ""
            self._log = b""

    def set_goals(self, goals: Any) -> None:
        """Replaces the exercises with ``goals`` (a list of goal dicts, ``{title, goals,
        chained}``, or their JSON text). Every goal is checked here first: ``ValueError`` names
        each one that cannot be used (the docs' goal format)."""
        self.goals = self._goals_text(goals)

    @staticmethod
    def _goals_text(goals: Any) -> str:
        text = goals if isinstance(goals, str) else json.dumps(goals)
        problems = _core.check_goals(text)
        if problems:
            raise ValueError("goals: " + "; ".join(problems))
        return text

    # ----- events

    def on_switch(self, callback: Callable[[Dict[str, Any]], Any]) -> None:
        """Calls ``callback(switch)`` at each chart switch: ``{"t", "from", "to", "theta_deg"}``."""
        self._callbacks["switch"].append(callback)

    def on_goal(self, callback: Callable[[Dict[str, Any]], Any]) -> None:
        """Calls ``callback(goal)`` when an exercise is done: lesson, index, id, prompt."""
        self._callbacks["goal"].append(callback)

    def on_loaded(self, callback: Callable[[Dict[str, Any]], Any]) -> None:
        """Calls ``callback(report)`` when a log is shown: its source and summary."""
        self._callbacks["loaded"].append(callback)

    def on_error(self, callback: Callable[[str], Any]) -> None:
        """Calls ``callback(message)`` when the page reports a problem."""
        self._callbacks["error"].append(callback)

    def _on_message(self, widget: Any, content: Any, buffers: Any) -> None:
        if not isinstance(content, dict):
            return
        event = content.get("event")
        payload = {"switch": "switch", "goal": "goal", "loaded": "loaded", "error": "message"}.get(event)
        if payload is None:
            return
        for callback in self._callbacks[event]:
            callback(content.get(payload))
