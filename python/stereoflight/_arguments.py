"""Arguments from the caller checked once, each error naming the argument and what it got."""

from __future__ import annotations

import os
from typing import Any, Tuple

import numpy as np

_REAL_KINDS = "iuf"


def _shape_text(shape: Tuple[Any, ...]) -> str:
    return "(" + ", ".join(str(n) for n in shape) + ("," if len(shape) == 1 else "") + ")"


def _real_array(name: str, value: Any) -> np.ndarray:
    """``value`` as a NumPy array of integers or floats, else ``TypeError``."""
    if isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be an array of real numbers; got {type(value).__name__}")
    try:
        array = np.asarray(value)
    except (TypeError, ValueError) as e:
        raise TypeError(f"{name} must be an array of real numbers: {e}") from None
    if array.dtype.kind not in _REAL_KINDS:
        raise TypeError(f"{name} must hold real numbers; got dtype {array.dtype}")
    return array


def float_rows(name: str, value: Any, row_shape: Tuple[int, ...]) -> Tuple[np.ndarray, bool]:
    """``value`` as a C-contiguous float64 array of shape (N, *row_shape), N ≥ 1, every value
    finite, and whether it was one row (given with shape ``row_shape``).

    Any real dtype and any memory layout is accepted and copied; anything else raises
    ``TypeError`` (not numbers) or ``ValueError`` (wrong shape, empty). A NaN or an infinity is
    refused by the native module, which names its row."""
    array = _real_array(name, value)
    if array.shape == row_shape:
        single = True
        array = array[np.newaxis]
    elif array.ndim == len(row_shape) + 1 and array.shape[1:] == row_shape:
        single = False
    else:
        raise ValueError(
            f"{name} must have shape {_shape_text(row_shape)} or "
            f"{_shape_text(('N',) + row_shape)}; got {_shape_text(array.shape)}"
        )
    if array.shape[0] == 0:
        raise ValueError(f"{name} is empty: give at least one row of shape {_shape_text(row_shape)}")
    # NaN and infinities are refused by the native module, which names the row.
    return np.ascontiguousarray(array, dtype=np.float64), single


def times(name: str, value: Any, count: int) -> np.ndarray:
    """``value`` as ``count`` finite float64 times (shape (count,))."""
    array = _real_array(name, value)
    if array.shape != (count,):
        raise ValueError(f"{name} must have shape ({count},), a time for each attitude; got {_shape_text(array.shape)}")
    array = np.ascontiguousarray(array, dtype=np.float64)
    finite = np.isfinite(array)
    if not finite.all():
        i = int(np.argmin(finite))
        raise ValueError(f"{name}[{i}] = {array[i]!r} is not finite (NaN or infinite)")
    return array


def number(name: str, value: Any, low: float, high: float) -> float:
    """A real number within [low, high]; ``TypeError`` for a non-number, ``ValueError`` outside."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number; got {type(value).__name__} {value!r}")
    v = float(value)
    if not (low <= v <= high):
        raise ValueError(f"{name} = {v!r} is out of range (allowed {low:g}–{high:g})")
    return v


def positive(name: str, value: Any) -> float:
    """A finite number above zero."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{name} must be a number; got {type(value).__name__} {value!r}")
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} = {v!r} must be a positive, finite number")
    return v


def choice(name: str, value: Any, valid: Tuple[str, ...]) -> str:
    """One of ``valid``."""
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, one of {', '.join(valid)}; got {value!r}")
    if value not in valid:
        raise ValueError(f"unknown {name} {value!r} (valid: {', '.join(valid)})")
    return value


def existing_file(name: str, value: Any) -> str:
    """A path that names a readable file: ``FileNotFoundError`` if there is none,
    ``TypeError`` for something that is not a path."""
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name} must be a path (str or os.PathLike); got {type(value).__name__}")
    path = os.fspath(value)
    if isinstance(path, bytes):
        path = os.fsdecode(path)
    if not os.path.exists(path):
        raise FileNotFoundError(2, f"{name}: no such file", path)
    if os.path.isdir(path):
        raise IsADirectoryError(21, f"{name} is a folder, not a log", path)
    return path


def pandas(what: str) -> Any:
    """The pandas module, or ``ImportError`` saying that ``what`` needs it."""
    try:
        import pandas
    except ImportError:
        raise ImportError(f"{what} needs pandas: pip install pandas") from None
    return pandas
