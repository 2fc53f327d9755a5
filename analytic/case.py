"""One take-off (or a broadcast sweep of them) in SI units, and the forces of Eqs. (1)-(3), (8).

``Takeoff`` holds the inputs every method shares; the methods in ``analytic.methods``
only differ in how they integrate Eq. (4). Every numeric field may be an array; the
fields broadcast together.
"""
from collections.abc import Callable, Iterator
from dataclasses import dataclass, replace
from functools import cached_property
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from analytic import aero
from analytic._types import FloatArray, FloatOrArray
from analytic.atmosphere import tas_from_cas_mps
from analytic.thrust import ThrustModel
from analytic.validation import (
    require_finite,
    require_in_range,
    require_non_negative,
    require_positive,
)

#: g of the document's m-file [m/s^2]
G_DOCUMENT_MPS2 = 9.81

_POSITIVE = ("mass_kg", "wing_area_m2", "span_m", "wing_height_m", "oswald_e",
             "v_lof_mps", "cl_max", "rho_kgm3", "g_mps2")
_NON_NEGATIVE = ("cd0", "mu")
_FINITE = ("alpha_rad", "cl0", "headwind_mps")
_NUMERIC = _POSITIVE + _NON_NEGATIVE + _FINITE + ("slope_rad",)


class Forces(NamedTuple):
    """Forces along the runway at one ground speed [N] (Eqs. 1-3, 8)."""

    thrust_n: FloatOrArray
    drag_n: FloatOrArray
    lift_n: FloatOrArray
    friction_n: FloatOrArray
    slope_n: FloatOrArray       # m g sin(gamma), > 0 uphill
    excess_n: FloatOrArray      # T - D - F_f - m g sin(gamma), Eq. (1) left-hand side


@dataclass(frozen=True)
class Takeoff:
    """Inputs of a take-off ground roll, SI.

    Parameters
    ----------
    mass_kg : take-off mass m [kg]
    wing_area_m2 : wing area S [m^2]
    span_m : span b [m]
    wing_height_m : height of the wing above the ground h [m] (Eq. 10)
    alpha_rad : angle of attack of the wing during the roll [rad]
    cd0 : zero-lift drag coefficient C_D0 [-]
    cl0 : lift coefficient at alpha = 0, C_L0 [-]
    oswald_e : Oswald efficiency e [-]
    v_lof_mps : lift-off speed v_LOF, calibrated airspeed [m/s] (JAR 25.107(f))
    cl_max : maximum lift coefficient [-] (Eqs. 14, 15 only)
    mu : rolling-friction coefficient [-] (Table 2)
    slope_rad : runway slope gamma [rad], > 0 uphill
    headwind_mps : wind along the runway as used, v_W [m/s], < 0 tailwind
    rho_kgm3 : air density [kg/m^3]
    thrust : a thrust model T(v_G, v_W, rho) from ``analytic.thrust``
    g_mps2 : gravity [m/s^2]; the m-file's 9.81 by default
    ground_effect : the law of phi(h/b), ``aero.GROUND_EFFECT_LAWS``: "eq10", the document's
        Eq. (10) (default), or "lifting-line" (``aero.ground_effect_factor_lifting_line``)

    Notes
    -----
    Deviation from the document: friction is mu (m g cos(gamma) - L), the exact form
    of Eqs. (2)-(3), in every method; the document drops cos(gamma) in Eqs. (3)-(5)
    and (23). For slopes of a few degrees the two differ by less than 0.1 % of F_f.
    (The m-file also passes gamma in degrees to sin and cos; here it is radians.)
    """

    # each numeric field is stored as a float (a single case) or a float array (__post_init__)
    mass_kg: FloatOrArray
    wing_area_m2: FloatOrArray
    span_m: FloatOrArray
    wing_height_m: FloatOrArray
    alpha_rad: FloatOrArray
    cd0: FloatOrArray
    cl0: FloatOrArray
    oswald_e: FloatOrArray
    v_lof_mps: FloatOrArray
    cl_max: FloatOrArray
    mu: FloatOrArray
    slope_rad: FloatOrArray
    headwind_mps: FloatOrArray
    rho_kgm3: FloatOrArray
    thrust: ThrustModel
    g_mps2: FloatOrArray = G_DOCUMENT_MPS2
    ground_effect: str = "eq10"

    def __post_init__(self) -> None:
        if self.ground_effect not in aero.GROUND_EFFECT_LAWS:
            raise ValueError(f"ground_effect: unknown law {self.ground_effect!r}; "
                             f"known: {', '.join(aero.GROUND_EFFECT_LAWS)}")
        checks: list[tuple[str, Callable[[str, ArrayLike], FloatArray]]] = [(n, require_positive) for n in _POSITIVE]
        checks += [(n, require_non_negative) for n in _NON_NEGATIVE]
        checks += [(n, require_finite) for n in _FINITE]
        checks.append(("slope_rad", lambda n, x: require_in_range(n, x, -0.5, 0.5)))
        for name, check in checks:
            value = check(name, getattr(self, name))
            # a single case keeps Python floats: the ODE evaluates its forces thousands of times
            object.__setattr__(self, name, float(value) if value.ndim == 0 else value)
        if not callable(self.thrust):
            raise ValueError("thrust: must be a thrust model T(v_G, v_W, rho)")
        v_air_lof = tas_from_cas_mps(self.v_lof_mps, self.rho_kgm3)
        bad = self.headwind_mps >= v_air_lof
        if np.any(bad):
            raise ValueError(
                f"headwind_mps: a headwind of {np.max(self.headwind_mps):.2f} m/s is at or above "
                f"the lift-off true airspeed {np.min(v_air_lof):.2f} m/s; there is no ground roll"
            )
        lift_lof = self.lift_coefficient * aero.dynamic_pressure_pa(self.rho_kgm3, v_air_lof) * self.wing_area_m2
        bad = lift_lof >= self.mass_kg * self.g_mps2 * np.cos(self.slope_rad)
        if np.any(bad):
            raise ValueError(
                "v_lof_mps: at the roll attitude the lift reaches the weight before v_LOF "
                f"(C_L = {np.max(self.lift_coefficient):.3f}); the wheels would unload before lift-off. "
                "Lower alpha_deg or cl0, or raise v_lof_mps"
            )
        self.thrust.check_airspeed_range(self.headwind_mps, v_air_lof)

    # derived quantities, one place each
    @cached_property
    def shape(self) -> tuple[int, ...]:
        return np.broadcast_shapes(self.thrust.shape, *(np.shape(getattr(self, n)) for n in _NUMERIC))

    @cached_property
    def aspect_ratio(self) -> FloatOrArray:
        return aero.aspect_ratio(self.span_m, self.wing_area_m2)

    @cached_property
    def phi(self) -> FloatOrArray:
        """Ground-effect factor: Eq. (10), or the lifting-line law (``ground_effect``)."""
        return aero.ground_effect(self.ground_effect, self.wing_height_m, self.span_m)

    @cached_property
    def lift_coefficient(self) -> FloatOrArray:
        return aero.lift_coefficient(self.alpha_rad, self.cl0)

    @cached_property
    def drag_coefficient(self) -> FloatOrArray:
        """C_D,G of Eq. (9) at the roll attitude."""
        return aero.drag_coefficient(self.lift_coefficient, self.cd0, self.oswald_e, self.aspect_ratio, self.phi)

    @cached_property
    def weight_n(self) -> FloatOrArray:
        return self.mass_kg * self.g_mps2

    @cached_property
    def v_lof_tas_mps(self) -> FloatOrArray:
        """Lift-off true airspeed [m/s]: v_LOF is calibrated (see ``tas_from_cas_mps``)."""
        return tas_from_cas_mps(self.v_lof_mps, self.rho_kgm3)

    @cached_property
    def v_ground_lof_mps(self) -> FloatOrArray:
        """Ground speed at lift-off, v_LOF - v_W [m/s] (section 5), true airspeed basis."""
        return self.v_lof_tas_mps - self.headwind_mps

    @cached_property
    def v_mean_air_mps(self) -> FloatOrArray:
        """Mean airspeed of the roll, Eq. (7): v_av = v_LOF sqrt((1 + (v_W/v_LOF)^2) / 2)."""
        v_lof = self.v_lof_tas_mps
        return v_lof * np.sqrt(0.5 * (1.0 + (self.headwind_mps / v_lof) ** 2))

    def forces(self, v_ground_mps: float | ArrayLike, thrust_n: FloatOrArray | None = None) -> Forces:
        """Forces along the runway at ground speed v_G [N]; thrust from the model unless given."""
        v_ground = v_ground_mps if isinstance(v_ground_mps, float) else np.asarray(v_ground_mps, dtype=float)
        thrust = self.thrust(v_ground, self.headwind_mps, self.rho_kgm3) if thrust_n is None else thrust_n
        lift, drag = aero.lift_and_drag_n(v_ground + self.headwind_mps, self.rho_kgm3, self.wing_area_m2,
                                          self.lift_coefficient, self.drag_coefficient)
        friction = self.mu * (self._weight_normal_n - lift)   # Eqs. (2), (3)
        slope = self._weight_along_n
        return Forces(thrust, drag, lift, friction, slope, thrust - drag - friction - slope)

    @cached_property
    def _weight_normal_n(self) -> FloatOrArray:
        return self.weight_n * np.cos(self.slope_rad)

    @cached_property
    def _weight_along_n(self) -> FloatOrArray:
        return self.weight_n * np.sin(self.slope_rad)

    def at(self, index: tuple[int, ...]) -> "Takeoff":
        """The single case at ``index`` of a broadcast sweep (scalars throughout)."""
        shape = self.shape
        picked: dict[str, Any] = {n: float(np.broadcast_to(getattr(self, n), shape)[index]) for n in _NUMERIC}
        return replace(self, thrust=self.thrust.at(index, shape), **picked)

    def cases(self) -> Iterator[tuple[tuple[int, ...], "Takeoff"]]:
        """Iterate over (index, single case) of a sweep, in C order."""
        for index in np.ndindex(*self.shape):
            yield index, self.at(index)
