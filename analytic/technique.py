"""The pilot's take-off speeds at any weight, from a flight manual's speeds at a few weights.

A flight manual's take-off chart gives its technique's speeds (lift-off, speed at 50 ft) at
the weights it prints (the 172M: 2300, 2100 and 1900 lb). Between and beyond them a speed
follows the law of a speed flown at a fixed lift coefficient: L = W = 1/2 rho_0 v_EAS^2 S C_L
gives v_EAS = sqrt(2 W / (rho_0 S C_L)), so v / sqrt(W) is constant where C_L is (the stall
speed's sqrt(W) law, Eq. (14) of the reference document with C_L,max; FAR 23.51 and 23.53 tie
the take-off speeds to the stall speed by fixed factors).

The manual's speeds are not exactly on one sqrt(W) curve (the 172M's lift-off speed in CAS
falls more slowly than sqrt(W): its chart rounds to whole knots and its technique changes a
little with weight), so the law interpolates the coefficient c = v / sqrt(W) linearly in W
between the printed weights, which gives the printed speed at every printed weight, and holds
c at the nearest printed weight beyond them (sqrt(W) from the nearest printed speed). The
speed then rises with W wherever dc/dW >= -c / (3 W) at both ends of each segment (c is linear
in W there); ``speeds_for_weight`` checks that of its table.

Speeds are calibrated airspeeds (equivalent at these speeds, below 0.05 % apart) in any one
unit; weights in kg.
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatOrArray
from analytic.validation import require_positive


def speeds_for_weight(mass_kg: ArrayLike, table_mass_kg: ArrayLike, table_speed: ArrayLike) -> FloatOrArray:
    """A technique's speed at ``mass_kg`` from the speeds a manual prints at ``table_mass_kg``.

    Parameters
    ----------
    mass_kg : array_like
        Take-off mass [kg], > 0.
    table_mass_kg : sequence of float
        The masses the manual prints the speed at [kg], distinct, > 0.
    table_speed : sequence of float
        The manual's speed at each of them, calibrated [any unit], > 0.

    Returns
    -------
    numpy.ndarray
        The speed at ``mass_kg``, in the unit of ``table_speed``: v = c(W) sqrt(W), c = v / sqrt(W)
        interpolated linearly between the printed masses, constant beyond them.

    Raises
    ------
    ValueError
        If a mass or speed is not > 0, the table's masses repeat, or its speeds would make the
        law fall with rising mass somewhere (then no technique of fixed C_L ratios explains it).
    """
    m = require_positive("mass_kg", mass_kg)
    w = require_positive("table_mass_kg", table_mass_kg)
    v = require_positive("table_speed", table_speed)
    if w.ndim != 1 or w.shape != v.shape or len(w) == 0:
        raise ValueError("table_mass_kg, table_speed: must be 1-d and of one length")
    order = np.argsort(w)
    w, v = w[order], v[order]
    if np.any(np.diff(w) == 0.0):
        raise ValueError("table_mass_kg: a mass is printed twice")
    c = v / np.sqrt(w)
    # within a segment c = a + b W, so v = c sqrt(W) has dv/dW = (a + 3 b W) / (2 sqrt(W)): linear in W
    # on top, so v rises over the whole segment where it rises at both ends (b >= -c / (3 W) there);
    # beyond the table c is constant and v ~ sqrt(W) rises
    if len(w) > 1:
        b = np.diff(c) / np.diff(w)
        a = c[:-1] - b * w[:-1]
        if np.any(a + 3.0 * b * w[:-1] < 0.0) or np.any(a + 3.0 * b * w[1:] < 0.0):
            raise ValueError("table_speed: a heavier aircraft would fly slower somewhere; the law needs speeds "
                             "that rise with mass")
    return np.interp(m, w, c) * np.sqrt(m)


def scaled_speed(mass_kg: ArrayLike, reference_mass_kg: float, reference_speed: float, table_mass_kg: ArrayLike,
                 table_speed: ArrayLike) -> FloatOrArray:
    """A speed that keeps its ratio to the technique's speed at every mass.

    The rotation speed v_R, known at one mass only (a calibration constant), is held at the same
    fraction of the lift-off speed at every mass: v_R(W) = v_R(W_ref) v_LOF(W) / v_LOF(W_ref),
    the same rotation at the same lift coefficients relative to the lift-off.

    Parameters
    ----------
    mass_kg : array_like
        Take-off mass [kg].
    reference_mass_kg : float
        The mass at which ``reference_speed`` holds [kg].
    reference_speed : float
        The speed at ``reference_mass_kg`` [any unit].
    table_mass_kg, table_speed : sequence of float
        The manual's speeds that set the ratio (``speeds_for_weight``).
    """
    ratio = speeds_for_weight(mass_kg, table_mass_kg, table_speed) / speeds_for_weight(
        reference_mass_kg, table_mass_kg, table_speed)
    return require_positive("reference_speed", reference_speed) * ratio
