"""Wind: the regulatory factors and the wind correction of Eq. (12).

Convention of the document (section 5): v_W > 0 is a headwind, v_W < 0 a tailwind,
airspeed v = v_G + v_W.
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatArray, FloatOrArray

#: Fractions of the reported wind that may be counted (JAR-OPS 1.530(c)(6),
#: FAR 121.177(b); the document applies them in Bild 7).
HEADWIND_FACTOR = 0.5
TAILWIND_FACTOR = 1.5


def regulatory_wind_mps(headwind_mps: ArrayLike) -> FloatArray:
    """Wind to use in the calculation [m/s]: 50 % of a headwind, 150 % of a tailwind.

    An explicit step: the methods take the wind as given, so a caller that wants the
    operational factors applies this first (``harness hand --regulatory-wind``).
    """
    v = np.asarray(headwind_mps, dtype=float)
    return np.where(v >= 0.0, HEADWIND_FACTOR * v, TAILWIND_FACTOR * v)


def eq12_wind_ratio(headwind_mps: ArrayLike, v_lof_mps: ArrayLike) -> FloatOrArray:
    """s_G,wind / s_G,no wind ~ (1 - v_W / v_LOF)^2 [-], Eq. (12).

    Assumes the excess thrust is the same with and without wind (document section 8, item 2).
    """
    return (1.0 - np.asarray(headwind_mps) / np.asarray(v_lof_mps)) ** 2


def eq12_ground_roll_m(s_no_wind_m: ArrayLike, headwind_mps: ArrayLike, v_lof_mps: ArrayLike) -> FloatOrArray:
    """Ground roll with wind [m] estimated from the no-wind roll, Eq. (12)."""
    return np.asarray(s_no_wind_m) * eq12_wind_ratio(headwind_mps, v_lof_mps)
