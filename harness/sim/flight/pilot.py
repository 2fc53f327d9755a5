"""The take-off script's pilot for one loaded model, as a ``Session`` sets it up at the first load.

What the profile does not type is measured on the model or scaled from c172p's: the technique of a
profile's stall ratios (its C_L,max measured in the air), the generic pilot's rudder and steering senses
(a probe on the runway) and pitch gains (c172p's, scaled by pitch capacity at the rotation), the
proportional gain over a profile's integral time, and a tail-dragger's technique (the gear as the model
files place it). A calibration's rotation rate and attitude go on top. Each value measured is kept in
the session's ``measured``, ``{key: (value, how)}``.
"""
from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING, Any

import jsbsim
import numpy as np

from harness.sim import units
from harness.sim.conditions import V_ROTATE_DOCUMENT_MPS
from harness.sim.flight.probe import (
    GENERIC_PILOT,
    NO_EFFECT_DEGPS,
    PITCH_GAIN_KEYS,
    PROBE_INPUT,
    PROBE_KT,
    ModelPaths,
    measure_cl_max,
    pitch_capacity,
    probe_senses,
    scaled_pitch_gains,
)
from harness.sim.flight.quiet import quiet_stdout
from harness.sim.model.aircraft import PACKAGE_ROOT, get_profile
from harness.sim.model.calibration import RATE_PROPERTY, THETA_PROPERTY
from harness.sim.model.gear import THETA_TAIL_UP_DEG, tail_dragger
from harness.sim.model.technique import TECHNIQUES

if TYPE_CHECKING:
    from collections.abc import Sequence

    from harness.sim.model.aircraft import AircraftProfile
    from harness.sim.model.aircraft_xml import Contact
    from harness.sim.model.calibration import Calibration
    from harness.sim.model.technique import StallRatios, Technique

#: what a session measured on its model: ``{key: (value, how)}`` (``Session.measured``)
Measured = dict[str, tuple[Any, str]]

#: the tail-dragger technique (scripts/takeoff.xml, "Tail up"): the stick on the brakes and early in the
#: roll (fully back: elevator -1 is nose up), and the speed from which the pilot raises the tail, as a
#: fraction of v_R (the script computes it at brake release from the case's v_R)
TAIL_DOWN_ELEVATOR = -1.0
TAIL_UP_OF_VR = 0.5

#: the generic pilot's integral time (a profile's [pilot] pitch_integral_time_s) and the gain it sets in the script
PITCH_INTEGRAL_TIME = "takeoff/pitch-integral-time-s"
PITCH_KI = "takeoff/pitch-ki-per-deg-s"


@lru_cache(maxsize=1)
def c172p_pitch_reference() -> tuple[float, dict[str, float]]:
    """c172p's pitch capacity at its rotation and the gains its profile gives (the generic gains' origin)."""
    profile = get_profile("c172p")
    if not isinstance(profile.technique, str):
        raise ValueError(f"{profile.profile_file}: [technique] manual: c172p's profile must name its manual's "
                         f"technique (the generic pitch gains' origin), got {profile.technique!r}")
    with quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(PACKAGE_ROOT))
        fdm.set_debug_level(0)
        fdm.load_model("c172p")
        fdm.disable_output()
        fdm["ic/h-agl-ft"] = 20.0
        fdm.run_ic()
    mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
    v_r_kcas = TECHNIQUES[profile.technique]().liftoff_at(mass_kg) / units.KT_MPS
    return pitch_capacity(fdm, v_r_kcas), {k: profile.script_parameters[k] for k in PITCH_GAIN_KEYS}


def stall_technique(fdm: jsbsim.FGFDMExec, paths: ModelPaths, profile: AircraftProfile, ratios: StallRatios,
                    measured: Measured) -> Technique | None:
    """The profile's stall ratios as a technique, with the model's C_L,max measured at its take-off flaps.

    The harness's default ratios (``StallRatios.default``) on a model whose C_L,max cannot be measured give
    None, the document's v_R, said in ``measured``; ratios a profile asks for raise ValueError instead.
    """
    try:
        cl_max, alpha_deg, flaps_deg = measure_cl_max(paths, profile.name, profile.flap_cmd_norm,
                                                      profile.model_settings)
    except ValueError as exc:
        if not ratios.default:
            raise
        measured["cl_max"] = (float("nan"), f"not measured ({exc}): v_R is the document's "
                                            f"{V_ROTATE_DOCUMENT_MPS / units.KT_MPS:.1f} kt CAS")
        return None
    wing_area_m2 = fdm["metrics/Sw-sqft"] * units.SQFT_M2
    mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
    how = (f"C_L,max {cl_max:.3f} at alpha {alpha_deg:g} deg, flaps {flaps_deg:g} deg, measured in the air "
           "(harness.sim.flight.probe.measure_cl_max)")
    measured["cl_max"] = (cl_max, "measured: " + how)
    return ratios.technique(cl_max, wing_area_m2, flaps_deg, mass_kg, how)


def generic_pilot(fdm: jsbsim.FGFDMExec, paths: ModelPaths, wheels: list[int], profile: AircraftProfile,
                  technique: Technique | None, contacts: Sequence[Contact], measured: Measured) -> dict[str, float]:
    """The script's generic pilot for this model: the file's gains, the rest measured or scaled."""
    params = dict(profile.script_parameters)
    _measure_senses(params, paths, profile.name, wheels, measured)
    if not all(k in params for k in PITCH_GAIN_KEYS):
        _scale_pitch_gains(params, fdm, technique, measured)
    integral_s = params.pop(PITCH_INTEGRAL_TIME, None)
    if integral_s is not None:
        if not (np.isfinite(integral_s) and integral_s > 0.0):
            raise ValueError(f"{profile.profile_file}: [pilot] pitch_integral_time_s: must be > 0 s, "
                             f"got {integral_s}")
        params[PITCH_KI] = params["takeoff/pitch-kp-per-deg"] / integral_s
        measured[PITCH_KI] = (params[PITCH_KI], f"the proportional gain over the profile's integral time "
                                                f"T_i {integral_s:g} s")
    for k, v in GENERIC_PILOT.items():
        if k not in params:
            params[k] = v
            measured[k] = (v, "default: the generic pilot's (c172p's gains)")
    params.update(tail_dragger_technique(fdm, contacts, params, measured))
    return params


def _measure_senses(params: dict[str, float], paths: ModelPaths, name: str, wheels: list[int],
                    measured: Measured) -> None:
    """The rudder's and the nose wheel's senses the profile does not type, probed on the runway, into ``params``."""
    missing = [k for k in ("takeoff/rudder-sense", "takeoff/steer-sense") if k not in params]
    if not missing:
        return
    senses = probe_senses(paths, name, wheels)
    for k in missing:
        sense, rate = senses[k]
        params[k] = sense
        effect = ("no effect, so +1" if abs(rate) < NO_EFFECT_DEGPS else
                  f"so {sense:+.0f}")
        measured[k] = (sense, f"measured: {PROBE_INPUT:+g} of its control at {PROBE_KT[k]:g} kt on the "
                              f"runway gives {rate:+.2f} deg/s of yaw rate, {effect}")


def _scale_pitch_gains(params: dict[str, float], fdm: jsbsim.FGFDMExec, technique: Technique | None,
                       measured: Measured) -> None:
    """The pitch gains the profile does not type: c172p's, scaled by the pitch capacity at the rotation."""
    mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
    v_r_kcas = (technique.liftoff_at(mass_kg) if technique else V_ROTATE_DOCUMENT_MPS) / units.KT_MPS
    reference, reference_gains = c172p_pitch_reference()
    gains, ratio = scaled_pitch_gains(pitch_capacity(fdm, v_r_kcas), reference, reference_gains)
    for k in PITCH_GAIN_KEYS:
        if k not in params:
            params[k] = gains[k]
            measured[k] = (gains[k], f"scaled: c172p's x {ratio:.3f}, Iyy / (v_R^2 S c) over c172p's "
                                     f"(v_R {v_r_kcas:.1f} kt CAS)")


def tail_dragger_technique(fdm: jsbsim.FGFDMExec, contacts: Sequence[Contact], params: dict[str, float],
                           measured: Measured) -> dict[str, float]:
    """The script's tail-dragger technique where the gear is a tail-dragger's (``sim.model.gear``); else {}."""
    gear = tail_dragger(contacts, fdm["inertia/cg-x-in"])
    measured["gear"] = ("tail-dragger" if gear else "not a tail-dragger",
                        "model files: " + (gear.describe() if gear else
                                           "no pair of main wheels ahead of the CG with one wheel aft"))
    if gear is None:
        return {}
    out = {"takeoff/tail-dragger": 1.0, "takeoff/runup-elevator-norm": TAIL_DOWN_ELEVATOR,
           "takeoff/theta-tail-up-deg": THETA_TAIL_UP_DEG, "takeoff/tail-up-of-vr": TAIL_UP_OF_VR}
    how = {"takeoff/tail-dragger": "model files: " + gear.describe(),
           "takeoff/runup-elevator-norm": "default: stick fully back on the brakes and early in the roll, "
                                          "the tail held down against a nose-over",
           "takeoff/theta-tail-up-deg": "default: the tail raised to the fuselage datum level "
                                        "(harness.sim.model.gear.THETA_TAIL_UP_DEG)",
           "takeoff/tail-up-of-vr": "default: the tail comes up from this fraction of the case's v_R, a "
                                    "quarter of the dynamic pressure at the rotation: where the elevator has "
                                    "the authority to raise it (J3Cub's tail rose within 2 s)"}
    for k, v in out.items():
        measured[k] = (v, how[k])
    return {k: v for k, v in out.items() if k not in params}


def calibrated_pilot(fdm: jsbsim.FGFDMExec, profile: AircraftProfile, calibration: Calibration,
                     pilot_parameters: dict[str, float], measured: Measured) -> None:
    """A calibration's rotation rate, and its rotation attitude for the generic pilot, set on ``fdm`` and kept
    in ``pilot_parameters``, which every run sets again: a reset puts the script's own <property> values back
    (takeoff/rotate-rate-degps to 0), and a second run must fly as the first."""
    of = str(calibration.record) if calibration.record else "a fit's trial"
    rate = RATE_PROPERTY[profile.pilot]
    pilot_parameters[rate] = calibration.rotate_rate_degps
    fdm[rate] = calibration.rotate_rate_degps
    measured[rate] = (calibration.rotate_rate_degps, f"calibrated: q_R of {of}")
    if calibration.theta_rotate_deg is None:
        return
    if profile.pilot != "generic":
        raise ValueError(f"{profile.name}: calibration theta_rotate_deg: only the generic pilot "
                         f"flies a commanded rotation attitude (this one's is {profile.pilot!r})")
    fdm[THETA_PROPERTY] = calibration.theta_rotate_deg
    pilot_parameters[THETA_PROPERTY] = calibration.theta_rotate_deg
    measured[THETA_PROPERTY] = (calibration.theta_rotate_deg, f"calibrated: theta_R of {of}")


def set_model_settings(fdm: jsbsim.FGFDMExec, profile: AircraftProfile) -> None:
    """The profile's [set] properties on the model, each checked to be one the model has."""
    pm = fdm.get_property_manager()
    for name, value in profile.model_settings.items():
        if not pm.hasNode(name):
            raise ValueError(f"{profile.profile_file}: [set] {name}: {profile.name} has no such property")
        fdm[name] = value
