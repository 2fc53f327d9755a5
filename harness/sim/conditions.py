"""A case's keys resolved for a JSBSim run (``RunConditions``), and the limits a run flies within.

The model supplies what the case does not give (its mass, its rotation speed, or the manual's speeds
through the profile's technique); the checks and their messages are the hand methods' own
(``analytic.validation``), plus what only a JSBSim model can refuse (a mass below its empty
aircraft with a pilot, a wind at or beyond its lift-off speed).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from analytic import atmosphere
from analytic.inputs import KEYS, check_keys
from analytic.surfaces import surface_mu
from analytic.validation import require_finite, require_non_negative, require_positive
from analytic.wind import regulatory_wind_mps

if TYPE_CHECKING:
    from harness.sim.model.aircraft_xml import ModelParameters
    from harness.sim.model.technique import Technique

#: the case keys a JSBSim run takes; the rest describe the hand methods' aircraft
RUN_KEYS = ("mass_kg", "mu", "surface", "headwind_mps", "pressure_altitude_m", "oat_c", "slope_deg", "v_lof_mps")
#: the document's v_R = v_LOF (m-file) for aircraft that do not carry one
V_ROTATE_DOCUMENT_MPS = KEYS["v_lof_mps"].default
T_LIMIT_S = 90.0       # from brake release: beyond this, "no lift-off"
#: from lift-off to the screen height, by default; a caller climbing higher sets its own
CLIMB_LIMIT_S = 90.0
#: the longest run-up on the brakes (the leaning for maximum rpm above 3000 ft included)
LEAN_RUNUP_LIMIT_S = 120.0
#: a what-if may go past the maximum take-off mass (the document's section 8 question), not far
MASS_MARGIN = 1.5
S_LIMIT_M = 3000.0


@dataclass(frozen=True)
class RunConditions:
    """A case resolved for JSBSim, SI."""

    mass_kg: float
    mu: float
    surface: str
    headwind_mps: float        # as used (after the regulatory factors, if asked)
    pressure_altitude_m: float
    oat_c: float
    slope_rad: float
    v_lof_cas_mps: float       # rotation speed v_R, = the hand methods' v_LOF (document: v_LOF ~ v_R)
    regulatory_wind: bool
    v_screen_cas_mps: float | None = None   # the manual's climb-out speed at this mass; None: the model's own

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


def default_mass_kg(model: ModelParameters) -> float:
    """The mass a case flies at when it gives none [kg]: the model as loaded, held to the profile's MTOW
    where it loads heavier (the jsbsim package's c172x loads 36 kg above the 2400 lb its profile holds it to)."""
    if model.max_mass_kg is not None:
        return min(model.mass_kg, model.max_mass_kg)
    return model.mass_kg


def _checked_values(keys: dict[str, Any]) -> dict[str, float]:
    """The case's keys checked as a run takes them, as floats (every key but the surface): the keys known
    and a run's, one number each, with the hand methods' checks and messages."""
    from analytic.inputs import KEYS, unknown_keys_message
    unknown = sorted(set(keys) - set(KEYS))
    if unknown:                     # a typo: the keys a run takes, the closest named
        raise ValueError(unknown_keys_message(unknown, RUN_KEYS))
    check_keys(keys)
    foreign = sorted(set(keys) - set(RUN_KEYS))
    if foreign:
        raise ValueError(f"{', '.join(foreign)}: not a condition of a JSBSim run (the model defines it); "
                         f"a run takes {', '.join(RUN_KEYS)}")
    for k, v in keys.items():
        # one flight takes one number per key: not a flag, a text, a missing value or a list of them
        if k != "surface" and (isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating))):
            raise ValueError(f"{k}: must be a number, got {v!r}")
    if "surface" in keys and not isinstance(keys["surface"], str):
        raise ValueError(f"surface: must be a name (string), got {keys['surface']!r}")
    # the same checks, and messages, as the hand methods' inputs
    check = {"mass_kg": require_positive, "v_lof_mps": require_positive, "mu": require_non_negative}
    return {k: float(check.get(k, require_finite)(k, keys[k])) for k in keys if k != "surface"}


def _speeds(model: ModelParameters, technique: Technique | None, mass_kg: float) -> tuple[float, float | None]:
    """(rotation speed v_R, climb-out speed or None: the model's own) [m/s CAS] at ``mass_kg`` [kg]."""
    if technique is None:
        return model.v_rotate_cas_mps or V_ROTATE_DOCUMENT_MPS, None
    v_screen = technique.screen_at(mass_kg)
    v_r = (technique.rotation_at(mass_kg, model.v_rotate_cas_mps, model.mass_kg) if model.v_rotate_cas_mps
           else technique.liftoff_at(mass_kg))
    return v_r, v_screen


def _check_flyable(used_mps: float, v_lof_mps: float, mass_kg: float, model: ModelParameters) -> None:
    """What only a JSBSim model refuses: a wind at or beyond the lift-off speed, a mass below the empty aircraft
    with a pilot or far above its maximum take-off mass."""
    if used_mps >= v_lof_mps:
        raise ValueError(f"headwind_mps: a headwind of {used_mps:.2f} m/s is at or above v_LOF = {v_lof_mps:.2f} m/s")
    if -used_mps >= v_lof_mps:
        raise ValueError(f"headwind_mps: a tailwind of {-used_mps:.2f} m/s is at or beyond v_LOF = "
                         f"{v_lof_mps:.2f} m/s: the aircraft would be airborne standing still")
    if mass_kg < model.min_mass_kg:
        raise ValueError(f"mass_kg: {mass_kg:g} kg is below the empty aircraft with a pilot "
                         f"({model.min_mass_kg:.1f} kg)")
    if model.max_mass_kg is not None and mass_kg > MASS_MARGIN * model.max_mass_kg:
        raise ValueError(f"mass_kg: {mass_kg:g} kg is far above the maximum take-off mass of "
                         f"{model.max_mass_kg:.1f} kg (more than {MASS_MARGIN:g} x)")


def resolve_conditions(keys: dict[str, Any], model: ModelParameters, regulatory_wind: bool = False,
                       technique: Technique | None = None) -> RunConditions:
    """Case keys -> ``RunConditions``; the model's own figures where a key is not given.

    With a ``technique`` (``harness.sim.model.technique.Technique``) the speeds follow the mass: the
    climb-out speed is the manual's speed at 50 ft at this mass; the rotation speed, where the model
    carries one (a calibration, flown at the model's own mass), keeps its fraction of the manual's lift-off speed,
    and where it carries none it is the manual's lift-off speed (the document's v_LOF ~ v_R).
    """
    values = _checked_values(keys)
    surface = keys.get("surface", "concrete" if "mu" not in keys else "custom")
    mu = values["mu"] if "mu" in values else surface_mu(surface)     # values holds every key but the surface
    pa = values.get("pressure_altitude_m", 0.0)
    oat = values.get("oat_c", float(atmosphere.isa_temperature_c(pa)))
    wind = values.get("headwind_mps", 0.0)
    used = float(regulatory_wind_mps(wind)) if regulatory_wind else wind
    mass = values.get("mass_kg", default_mass_kg(model))
    v_r, v_screen = _speeds(model, technique, mass)
    v_lof = values.get("v_lof_mps", v_r)
    _check_flyable(used, v_lof, mass, model)
    return RunConditions(mass, mu, surface, used, pa, oat,
                         float(np.radians(values.get("slope_deg", 0.0))), v_lof, bool(regulatory_wind), v_screen)
