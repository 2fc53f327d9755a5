"""Aerodynamics of the rolling aircraft in ground effect, Eqs. (8)-(10), (13), (14).

The lift curve is the document's thin-aerofoil line C_L = C_L0 + 2 pi alpha
(section 8, item 4; alpha in radians). Ground effect enters the induced drag only,
through McCormick's factor phi (Eq. 10); lift is not corrected, as in the document.
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatArray, FloatOrArray

TWO_PI = 2.0 * np.pi


def aspect_ratio(span_m: ArrayLike, wing_area_m2: ArrayLike) -> FloatOrArray:
    """Aspect ratio Lambda = b^2 / S [-] (document, after Eq. 10)."""
    return np.asarray(span_m) ** 2 / np.asarray(wing_area_m2)


def lift_coefficient(alpha_rad: ArrayLike, cl0: FloatOrArray) -> FloatOrArray:
    """C_L = C_L0 + 2 pi alpha [-], alpha [rad] (document section 8, item 4)."""
    return cl0 + TWO_PI * np.asarray(alpha_rad)


def ground_effect_factor(wing_height_m: ArrayLike, span_m: ArrayLike) -> FloatOrArray:
    """phi = (16 h/b)^2 / (1 + (16 h/b)^2) [-], Eq. (10) after McCormick (1979).

    Parameters
    ----------
    wing_height_m : height of the wing above the ground, h [m]
    span_m : wing span, b [m]
    """
    x = (16.0 * np.asarray(wing_height_m) / np.asarray(span_m)) ** 2
    return x / (1.0 + x)


#: the ground-effect laws a case may name (``Takeoff.ground_effect``): phi(h, b)
GROUND_EFFECT_LAWS = ("eq10", "lifting-line")


def ground_effect_factor_lifting_line(wing_height_m: ArrayLike, span_m: ArrayLike, nodes: int = 100) -> FloatArray:
    """phi(h/b) of an elliptically loaded wing above a flat ground, by lifting-line theory [-].

    Not the document's law: the replacement of Eq. (10) that c172m uses (its README says why).
    The ground is the wing's mirror image a gap 2h below, carrying the opposite circulation
    (Prandtl's image method). phi is the induced drag of the wing with its image over that of
    the wing alone at the same lift, in the Trefftz plane: phi = 1 - D_mutual / D_self.
    With the span b = 1, y = -cos(t)/2 and the elliptic circulation Gamma = sin(t),

        D_mutual = int int Gamma(s) Gamma'(t) (y_s - y_t) / ((y_s - y_t)^2 + (2 h/b)^2) dt dy_s,

    and D_self = pi^2 / 2 (its uniform downwash). The integrand is smooth for h > 0;
    Gauss-Legendre in t and s with ``nodes`` points converges to 5 digits at 100 for
    h/b >= 0.02 (``tests/analytic/test_ground_effect.py``). Prandtl's biplane interference factor is
    this D_mutual / D_self; Wieselsberger's fit of it, (1 - 1.32 h/b) / (1.05 + 7.4 h/b), agrees
    to 0.0013 over 0.033 <= h/b <= 0.25 (same test).

    Parameters
    ----------
    wing_height_m : height of the wing above the ground, h [m], > 0
    span_m : wing span, b [m], > 0
    nodes : Gauss-Legendre points per integral

    References
    ----------
    Prandtl, L., "Induced drag of multiplanes", NACA TN 182 (1924); Wieselsberger, C., "Wing
    resistance near the ground", NACA TM 77 (1922); Phillips, W. F. and Hunsaker, D. F.,
    "Lifting-line predictions for induced drag and lift in ground effect", AIAA 2013-2917
    (how planform, aspect ratio and C_L move phi away from the elliptic wing's).
    """
    hb = np.asarray(wing_height_m, dtype=float) / np.asarray(span_m, dtype=float)
    if np.any(~(hb > 0.0)):
        raise ValueError("wing_height_m: must be > 0 for the lifting-line ground effect")
    x, w = np.polynomial.legendre.leggauss(nodes)
    t, wt = 0.5 * np.pi * (x + 1.0), 0.5 * np.pi * w
    y = -0.5 * np.cos(t)
    d = y[:, None] - y[None, :]
    unique, inverse = np.unique(hb, return_inverse=True)
    mutual = np.array([np.sum(wt * 0.5 * np.sin(t) ** 2 *
                              np.sum((np.cos(t) * wt)[None, :] * d / (d ** 2 + (2.0 * g) ** 2), axis=1))
                       for g in unique])
    return (1.0 - mutual / (0.5 * np.pi ** 2))[inverse].reshape(hb.shape)


def ground_effect(law: str, wing_height_m: ArrayLike, span_m: ArrayLike) -> FloatOrArray:
    """phi by the law named (``GROUND_EFFECT_LAWS``): ``eq10`` Eq. (10), ``lifting-line``."""
    if law == "eq10":
        return ground_effect_factor(wing_height_m, span_m)
    if law == "lifting-line":
        return ground_effect_factor_lifting_line(wing_height_m, span_m)
    raise ValueError(f"ground_effect: unknown law {law!r}; known: {', '.join(GROUND_EFFECT_LAWS)}")


def drag_coefficient(cl: ArrayLike, cd0: FloatOrArray, oswald_e: FloatOrArray, aspect_ratio: FloatOrArray,
                     phi: FloatOrArray) -> FloatOrArray:
    """C_D,G = C_D0 + phi C_L^2 / (pi e Lambda) [-], Eq. (9)."""
    return cd0 + phi * np.asarray(cl) ** 2 / (np.pi * oswald_e * aspect_ratio)


def dynamic_pressure_pa(rho_kgm3: FloatOrArray, airspeed_mps: FloatOrArray) -> FloatOrArray:
    """q = rho/2 v^2 [Pa], v the (true) airspeed v_G + v_W."""
    return 0.5 * rho_kgm3 * airspeed_mps * airspeed_mps


def lift_and_drag_n(airspeed_mps: FloatOrArray, rho_kgm3: FloatOrArray, wing_area_m2: FloatOrArray, cl: FloatOrArray,
                    cd: FloatOrArray) -> tuple[FloatOrArray, FloatOrArray]:
    """Lift and drag [N], Eq. (8): L = q C_L,G S, D = q C_D,G S with q at airspeed v = v_G + v_W."""
    qs = dynamic_pressure_pa(rho_kgm3, airspeed_mps) * wing_area_m2
    return qs * cl, qs * cd


def alpha_opt_rad(mu: ArrayLike, oswald_e: FloatOrArray, aspect_ratio: FloatOrArray, phi: FloatOrArray,
                  cl0: FloatOrArray) -> FloatOrArray:
    """Attitude that minimises D + mu (m g - L) during the roll [rad], Eq. (13).

    alpha_opt = mu e Lambda / (4 phi) - C_L0 / (2 pi). The document warns that it
    must not exceed alpha(C_L,max); that limit is the caller's to apply.
    """
    return np.asarray(mu) * oswald_e * aspect_ratio / (4.0 * phi) - cl0 / TWO_PI


def stall_speed_mps(mass_kg: ArrayLike, wing_area_m2: FloatOrArray, rho_kgm3: ArrayLike, cl_max: FloatOrArray,
                    g_mps2: FloatOrArray) -> FloatOrArray:
    """v_S = sqrt(2 g (m/S) / (rho C_L,max)) [m/s], Eq. (14) (true airspeed at rho)."""
    return np.sqrt(2.0 * g_mps2 * np.asarray(mass_kg) / wing_area_m2 / (np.asarray(rho_kgm3) * cl_max))


def cl_max_from_stall_speed(v_stall_mps: ArrayLike, mass_kg: ArrayLike, wing_area_m2: FloatOrArray, rho_kgm3: ArrayLike,
                            g_mps2: FloatOrArray) -> FloatOrArray:
    """C_L,max [-] that gives the stall speed ``v_stall_mps``: Eq. (14) solved for C_L,max."""
    return 2.0 * g_mps2 * np.asarray(mass_kg) / wing_area_m2 / (np.asarray(rho_kgm3) * np.asarray(v_stall_mps) ** 2)
