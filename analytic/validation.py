"""Input checks that raise a ValueError naming the field and the reason.

Each returns its input as a float array so callers can write ``x = require_positive("x", x)``.
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatArray


def _where(bad: ArrayLike) -> str:
    """Text that locates the offending element of an array input."""
    if np.ndim(bad) == 0:
        return ""
    idx = tuple(int(i) for i in np.argwhere(bad)[0])
    return f" (first at index {idx})"


def as_float_array(name: str, value: ArrayLike) -> FloatArray:
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected a number, got {value!r}") from None


def require_finite(name: str, value: ArrayLike) -> FloatArray:
    x = as_float_array(name, value)
    bad = ~np.isfinite(x)
    if np.any(bad):
        raise ValueError(f"{name}: must be a finite number, got {x[bad].flat[0]}{_where(bad)}")
    return x


def require_positive(name: str, value: ArrayLike) -> FloatArray:
    x = require_finite(name, value)
    bad = x <= 0.0
    if np.any(bad):
        raise ValueError(f"{name}: must be > 0, got {x[bad].flat[0]:g}{_where(bad)}")
    return x


def require_non_negative(name: str, value: ArrayLike) -> FloatArray:
    x = require_finite(name, value)
    bad = x < 0.0
    if np.any(bad):
        raise ValueError(f"{name}: must be >= 0, got {x[bad].flat[0]:g}{_where(bad)}")
    return x


def require_in_range(name: str, value: ArrayLike, low: float, high: float) -> FloatArray:
    x = require_finite(name, value)
    bad = (x < low) | (x > high)
    if np.any(bad):
        raise ValueError(f"{name}: must lie in [{low:g}, {high:g}], got {x[bad].flat[0]:g}{_where(bad)}")
    return x
