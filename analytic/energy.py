"""The air distance, lift-off to the screen height, in energy terms.

Not one of the reference document's methods: the document ends at lift-off. A flight
manual's chart gives the total distance over the screen height (50 ft, CS/FAR 23), so its
air distance (total minus ground roll) can be checked against the aircraft's climb figure
through the energy height h_E = h + v^2 / (2 g), the total mechanical energy per weight.
In a climb, dh_E/dt = (T - D) v / W, the specific excess power, whose maximum over the
airspeed is the maximum rate of climb; an air distance that needs more than that, out of
ground effect, is more than the aircraft can fly.

References
----------
Anderson, J. D., *Aircraft Performance and Design*, McGraw-Hill 1999, section 5.12
(energy height and specific excess power).
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatOrArray
from analytic.atmosphere import G0_MPS2

SCREEN_HEIGHT_M = 50.0 * 0.3048     # CS/FAR 23.53 take-off screen height, 50 ft [m] (1 ft = 0.3048 m exactly)


def energy_height_gain_m(v_liftoff_mps: ArrayLike, v_screen_mps: ArrayLike,
                         screen_height_m: FloatOrArray = SCREEN_HEIGHT_M,
                         g_mps2: FloatOrArray = G0_MPS2) -> FloatOrArray:
    """Gain of energy height from lift-off (on the runway) to the screen height [m].

    Parameters
    ----------
    v_liftoff_mps, v_screen_mps : array_like
        True airspeeds at lift-off and at the screen height [m/s].
    screen_height_m : array_like
        Screen height [m].
    """
    v1, v2 = np.asarray(v_liftoff_mps, dtype=float), np.asarray(v_screen_mps, dtype=float)
    return screen_height_m + (v2 ** 2 - v1 ** 2) / (2.0 * g_mps2)


def mean_specific_excess_power_mps(air_distance_m: ArrayLike, v_liftoff_mps: ArrayLike, v_screen_mps: ArrayLike,
                                   screen_height_m: FloatOrArray = SCREEN_HEIGHT_M,
                                   g_mps2: FloatOrArray = G0_MPS2) -> FloatOrArray:
    """Mean specific excess power (T - D) v / W that an air distance needs [m/s].

    The energy height to gain (``energy_height_gain_m``) over the time of the air distance.
    The time assumes the speed changes at a constant rate, t = 2 d / (v_LOF + v_screen), and
    takes d, a chart's horizontal distance, for the length of the path: at climb angles below
    8 deg the path is at most 1/cos(8 deg) - 1 = 1 % longer, so the power comes out at most
    1 % high.

    Parameters
    ----------
    air_distance_m : array_like
        Distance from lift-off to the screen height [m], > 0.
    v_liftoff_mps, v_screen_mps : array_like
        True airspeeds at lift-off and at the screen height [m/s], > 0.
    screen_height_m : array_like
        Screen height [m].
    """
    d = np.asarray(air_distance_m, dtype=float)
    v1, v2 = np.asarray(v_liftoff_mps, dtype=float), np.asarray(v_screen_mps, dtype=float)
    if np.any(~(d > 0.0)):
        raise ValueError("air_distance_m: must be > 0 (the screen height after lift-off)")
    if np.any(~(v1 > 0.0)) or np.any(~(v2 > 0.0)):
        raise ValueError("v_liftoff_mps, v_screen_mps: must be > 0")
    time_s = 2.0 * d / (v1 + v2)
    return energy_height_gain_m(v1, v2, screen_height_m, g_mps2) / time_s


def polar_drag_n(mass_kg: ArrayLike, tas_mps: ArrayLike, rho_kgm3: ArrayLike, wing_area_m2: FloatOrArray,
                 cd0: FloatOrArray, oswald_e: FloatOrArray, aspect_ratio: FloatOrArray,
                 g_mps2: FloatOrArray = G0_MPS2) -> FloatOrArray:
    """Drag in level flight out of ground effect, lift = weight, of a parabolic polar [N].

    D = q S (C_D0 + C_L^2 / (pi e Lambda)), C_L = m g / (q S): Eq. (9) with phi = 1 (no ground
    effect, Eq. (10) far from the ground). In a climb at angle gamma the lift is m g cos gamma; at
    the 3-6 deg of a light aircraft's climb that lowers the induced drag by 0.3-1 %, neglected.

    Parameters
    ----------
    mass_kg : array_like
        Mass [kg].
    tas_mps : array_like
        True airspeed [m/s].
    rho_kgm3 : array_like
        Air density [kg/m^3].
    wing_area_m2, cd0, oswald_e, aspect_ratio : array_like
        Wing area S [m^2], zero-lift drag coefficient, Oswald efficiency e, aspect ratio Lambda [-].
    """
    q = 0.5 * np.asarray(rho_kgm3, dtype=float) * np.asarray(tas_mps, dtype=float) ** 2
    cl = np.asarray(mass_kg, dtype=float) * g_mps2 / (q * wing_area_m2)
    return q * wing_area_m2 * (cd0 + cl ** 2 / (np.pi * oswald_e * aspect_ratio))


def specific_excess_power_mps(thrust_n: ArrayLike, drag_n: FloatOrArray, tas_mps: ArrayLike, mass_kg: ArrayLike,
                              g_mps2: FloatOrArray = G0_MPS2) -> FloatOrArray:
    """Specific excess power P_s = (T - D) v / (m g) [m/s]: the rate of climb at constant speed.

    Parameters
    ----------
    thrust_n, drag_n : array_like
        Thrust along the flight path and drag [N].
    tas_mps : array_like
        True airspeed [m/s].
    mass_kg : array_like
        Mass [kg].
    """
    return (np.asarray(thrust_n, dtype=float) - drag_n) * np.asarray(tas_mps, dtype=float) / (
        np.asarray(mass_kg, dtype=float) * g_mps2)


def constant_cas_climb_factor(tas_mps: ArrayLike, dtas_dh_per_s: FloatOrArray,
                              g_mps2: FloatOrArray = G0_MPS2) -> FloatOrArray:
    """P_s / (dh/dt) in a climb at constant calibrated airspeed [-]: 1 + (v / g) dv/dh.

    At constant CAS the true airspeed grows with height, so part of the excess power goes into
    speed: dh_E/dt = dh/dt (1 + (v / g) dv/dh) (Anderson 1999, section 5.12). A climb table's
    rate of climb, flown at constant indicated airspeed, is dh/dt.

    Parameters
    ----------
    tas_mps : array_like
        True airspeed [m/s].
    dtas_dh_per_s : array_like
        Growth of the true airspeed with height at constant CAS [1/s].
    """
    return 1.0 + np.asarray(tas_mps, dtype=float) * dtas_dh_per_s / g_mps2
