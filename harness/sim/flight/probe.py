"""What a profile does not type, measured on the loaded model: the wheels' start height, the senses
of rudder and nose-wheel steering, and the generic pilot's pitch gains.

- Start height: the CG's height above the ground at which the lowest wheel just touches, at a
  level attitude, from the gear's contact points as JSBSim placed them
  (``gear/unit[i]/z-position``) and the loaded CG (``inertia/cg-z-in``). The script's ground
  trim then settles the aircraft on its gear.
- Senses: a short probe on the runway, engine idle, each control at +0.3 for 1 s, the rudder at
  60 kt and the nose-wheel steering at 20 kt (``PROBE_KT``): the sign of the yaw rate it gives is
  the sense the script's heading pilot needs (it
  commands "nose right"); a control that moves the yaw rate by less than ``NO_EFFECT_DEGPS``
  has no effect and keeps +1.
- C_L,max at the take-off flaps (``measure_cl_max``): where a profile gives its speeds as multiples
  of the stall speed, the model's own lift, swept over the angle of attack in the air.
- Pitch gains: the generic pilot's gains were tuned on c172p (``profiles/c172p.toml``); for
  another aircraft they scale with its pitch inertia over its pitching-moment capacity at the
  rotation, Iyy / (q_R S c): the same attitude error then asks for the same pitch acceleration.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

import jsbsim
import numpy as np

from harness.sim import units
from harness.sim.flight import hostprops
from harness.sim.flight.hostprops import HostProperty
from harness.sim.flight.quiet import quiet_stdout

#: the folders JSBSim loads a model from: its root, the aircraft folder's parent, engines, systems
ModelPaths = tuple[Path, Path, Path, Path]

FT_PER_IN = 1.0 / 12.0
#: the rudder is probed where it acts through the air, the nose-wheel steering where the nose
#: wheel is loaded (at 80 kt c172p's steering gives -0.4 deg/s, at 20 kt +9.4) [kt]
PROBE_KT = {"takeoff/rudder-sense": 60.0, "takeoff/steer-sense": 20.0}
PROBE_INPUT = 0.3
NO_EFFECT_DEGPS = 0.05
#: the generic pitch gains were tuned on c172p (profiles/c172p.toml), at its rotation speed [kt CAS]
#: (its manual's lift-off speed, flaps 10: reference/poh_c172p_figures.csv through the calibration)
PITCH_GAIN_KEYS = ("takeoff/pitch-kp-per-deg", "takeoff/pitch-kd-per-degps")
GENERIC_PILOT = {"takeoff/theta-rotate-deg": 8.0, "takeoff/theta-climb-deg": 8.0,
                 "takeoff/roll-kp-per-deg": 0.05, "takeoff/roll-kd-per-degps": 0.02,
                 "takeoff/yaw-kp-per-deg": 0.1, "takeoff/yaw-kd-per-degps": 0.05, "takeoff/yaw-ky-per-ft": 0.02,
                 # no JSBSim ground trim: it threw "Trim Failed" for c182 at 1220 kg; the 10 s run-up on
                 # the brakes settles the aircraft on its gear (c172p, c172x: the same distances to 1e-3 m)
                 "takeoff/ground-trim": 0.0}


def start_height_ft(fdm: jsbsim.FGFDMExec, units_index: Iterable[int]) -> float:
    """CG height above the ground at which the lowest of the wheels ``units_index`` touches [ft]."""
    zs = [fdm[f"gear/unit[{i}]/z-position"] for i in units_index]
    return (fdm["inertia/cg-z-in"] - min(zs)) * FT_PER_IN


def _model_alone(paths: ModelPaths, name: str, purpose: str,
                 controls: Iterable[str] = ()) -> tuple[jsbsim.FGFDMExec, dict[str, HostProperty]]:
    """A fresh FDM of the model alone, no script, no output (``paths``: root, aircraft, engine, systems folders),
    and the host properties it reads, defined (``harness.sim.flight.hostprops``; ``controls``: what the probe sets)."""
    root, aircraft_path, engine_path, systems_path = paths
    with quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(root))
        fdm.set_debug_level(0)
        fdm.set_aircraft_path(str(aircraft_path))
        fdm.set_engine_path(str(engine_path))
        fdm.set_systems_path(str(systems_path))
        if not fdm.load_model(name):
            raise ValueError(f"aircraft {name}: JSBSim could not load it for {purpose}")
        fdm.disable_output()
    # the files as JSBSim found them: the aircraft folder's, the engines and systems of the root they belong to
    host = hostprops.find(fdm, hostprops.model_reads(Path(aircraft_path) / name / f"{name}.xml",
                                                     Path(systems_path).parent), controls)
    hostprops.define(fdm, host)
    return fdm, host


def _set(fdm: jsbsim.FGFDMExec, host: Mapping[str, HostProperty], name: str, value: float) -> None:
    """Set the control ``name``, and the host properties that carry it (``HostProperty.carries``)."""
    fdm[name] = value
    for prop in host.values():
        if prop.carries == name:
            fdm[prop.name] = value


def _on_runway(paths: ModelPaths, name: str, units_index: Iterable[int], speed_kt: float,
               controls: Iterable[str] = ()) -> tuple[jsbsim.FGFDMExec, dict[str, HostProperty]]:
    """A fresh FDM of the model standing (or rolling at ``speed_kt``) on the runway, its lowest wheel touching,
    and its host properties (``_model_alone``)."""
    fdm, host = _model_alone(paths, name, "the probe on the runway", controls)
    with quiet_stdout():
        fdm["ic/h-agl-ft"] = 20.0
        hostprops.run_ic(fdm, host)
        fdm["ic/h-agl-ft"] = start_height_ft(fdm, units_index)
        fdm["ic/u-fps"] = speed_kt * units.KT_MPS / units.FPS_MPS
        fdm.run_ic()
    return fdm, host


#: how long the model stands on the runway before its wheels are read [s]
SETTLE_S = 3.0


def wheels_at_rest(paths: ModelPaths, name: str, units_index: Sequence[int]) -> list[int]:
    """The BOGEY contacts that carry weight with the aircraft at rest: its wheels, not its skids and tips."""
    fdm, _ = _on_runway(paths, name, units_index, 0.0)
    with quiet_stdout():
        for _ in range(round(SETTLE_S / fdm.get_delta_t())):
            fdm.run()
    return [i for i in units_index if fdm[f"gear/unit[{i}]/WOW"] > 0.5]


def probe_senses(paths: ModelPaths, name: str, units_index: Sequence[int]) -> dict[str, tuple[float, float]]:
    """``{"takeoff/rudder-sense": (sense, yaw rate deg/s), "takeoff/steer-sense": (...)}`` by a probe.

    ``paths``: (JSBSim root, aircraft folder, engine folder, systems folder).
    """
    out: dict[str, tuple[float, float]] = {}
    for key, control in (("takeoff/rudder-sense", "fcs/rudder-cmd-norm"),
                         ("takeoff/steer-sense", "fcs/steer-cmd-norm")):
        fdm, host = _on_runway(paths, name, units_index, PROBE_KT[key], (control,))
        with quiet_stdout():
            steps = round(1.0 / fdm.get_delta_t())
            for _ in range(steps):
                fdm.run()
            r0 = fdm["velocities/r-rad_sec"]
            try:
                _set(fdm, host, control, PROBE_INPUT)
            except KeyError:
                out[key] = (1.0, 0.0)
                continue
            for _ in range(steps):
                fdm.run()
        rate = float(np.degrees(fdm["velocities/r-rad_sec"] - r0))
        out[key] = (1.0 if abs(rate) < NO_EFFECT_DEGPS else float(np.sign(rate)), rate)
    return out


def pitch_capacity(fdm: jsbsim.FGFDMExec, v_r_kcas: float) -> float:
    """Iyy / (v_R^2 S c) of a loaded model [slug ft^2 / (kt^2 ft^3)]: inertia over pitching-moment capacity."""
    return fdm["inertia/iyy-slugs_ft2"] / (v_r_kcas ** 2 * fdm["metrics/Sw-sqft"] * fdm["metrics/cbarw-ft"])


def scaled_pitch_gains(capacity: float, reference_capacity: float,
                       reference_gains: Mapping[str, float]) -> tuple[dict[str, float], float]:
    """The reference aircraft's pitch gains times this model's ``pitch_capacity`` over its; and the ratio."""
    ratio = capacity / reference_capacity
    return {k: reference_gains[k] * ratio for k in PITCH_GAIN_KEYS}, ratio


#: the C_L,max sweep: out of ground effect, at a speed where any model's tables are defined [ft, kt]
CL_SWEEP_ALTITUDE_FT = 5000.0
CL_SWEEP_KCAS = 80.0
CL_SWEEP_ALPHA_DEG = np.arange(0.0, 30.0 + 1e-9, 0.25)
#: run_ic calls allowed for the flaps to reach their command (each advances the FCS by one step)
FLAP_SETTLE_CALLS = 20_000


def lift_curve(paths: ModelPaths, name: str, flap_cmd_norm: float,
               settings: Mapping[str, float] | tuple[()] = ()) -> tuple[np.ndarray, np.ndarray, float]:
    """``(alpha [deg], C_L, flap position [deg])``: the model's lift curve at the take-off flaps, up to its stall.

    The aircraft is placed in the air (``CL_SWEEP_ALTITUDE_FT``: no ground effect, no gear force)
    at each angle of attack of ``CL_SWEEP_ALPHA_DEG`` in turn, wings level, elevator neutral, and
    C_L = L / (q S) is read from JSBSim's aerodynamic lift (``forces/fwz-aero-lbs``, positive up:
    measured on the package's c172p); thrust is not in it. The flaps are first run to their command.
    The largest C_L of the sweep is the stall's (the tables are piecewise linear, so it lies at
    one of their breakpoints; the sweep's 0.25 deg grid meets the usual ones). Elevator neutral,
    not trimmed: the tail's share of lift at the stall is not modelled by that, a small
    difference for a conventional aircraft, said where it is used.

    ``paths``: (JSBSim root, aircraft folder, engine folder, systems folder); ``settings``: the
    profile's ``[set]`` properties. Raises ValueError if the flaps never reach their command or
    the lift never rises (a model without lift tables) or still rises at the sweep's end.
    """
    fdm, host = _model_alone(paths, name, "the C_L,max sweep", ["fcs/flap-cmd-norm", *dict(settings)])
    with quiet_stdout():
        for key, value in dict(settings).items():
            _set(fdm, host, key, value)
        fdm["ic/h-agl-ft"] = CL_SWEEP_ALTITUDE_FT
        fdm["ic/vc-kts"] = CL_SWEEP_KCAS
        _set(fdm, host, "fcs/flap-cmd-norm", flap_cmd_norm)
        hostprops.run_ic(fdm, host)
        previous = None
        for _ in range(FLAP_SETTLE_CALLS):
            fdm.run_ic()
            position = fdm["fcs/flap-pos-deg"]
            if previous is not None and position == previous:
                break
            previous = position
        else:
            raise ValueError(f"aircraft {name}: its flaps (fcs/flap-pos-deg) did not settle at "
                             f"fcs/flap-cmd-norm = {flap_cmd_norm:g}")
        cl_sweep: list[float] = []
        for alpha in CL_SWEEP_ALPHA_DEG:
            fdm["ic/h-agl-ft"] = CL_SWEEP_ALTITUDE_FT
            fdm["ic/vc-kts"] = CL_SWEEP_KCAS
            fdm["ic/alpha-deg"] = float(alpha)
            fdm["ic/gamma-deg"] = 0.0
            fdm.run_ic()
            cl_sweep.append(fdm["forces/fwz-aero-lbs"] / (fdm["aero/qbar-psf"] * fdm["metrics/Sw-sqft"]))
    cl = np.asarray(cl_sweep)
    i = int(np.argmax(cl))
    if not cl[i] > cl[0] or not np.isfinite(cl[i]):
        raise ValueError(f"aircraft {name}: its lift does not rise with the angle of attack (C_L {cl[0]:.3f} at "
                         f"0 deg, at most {cl[i]:.3f}): no stall speed can be measured")
    if i == len(CL_SWEEP_ALPHA_DEG) - 1:
        raise ValueError(f"aircraft {name}: its lift still rises at {CL_SWEEP_ALPHA_DEG[-1]:g} deg angle of attack "
                         f"(C_L {cl[i]:.3f}): no stall within the sweep, no stall speed can be measured")
    return CL_SWEEP_ALPHA_DEG[:i + 1].copy(), cl[:i + 1], float(position)


def measure_cl_max(paths: ModelPaths, name: str, flap_cmd_norm: float,
                   settings: Mapping[str, float] | tuple[()] = ()) -> tuple[float, float, float]:
    """``(C_L,max, alpha there [deg], flap position [deg])`` of the model at the take-off flaps: the top of
    ``lift_curve`` (whose sweep and errors it shares)."""
    alpha, cl, position = lift_curve(paths, name, flap_cmd_norm, settings)
    return float(cl[-1]), float(alpha[-1]), position


def alpha_for_cl(alpha_deg: np.ndarray, cl: np.ndarray, cl_target: float) -> float:
    """The first angle of attack [deg] of a lift curve (``lift_curve``) at which C_L reaches ``cl_target``.

    ValueError where the curve never reaches it (the target at or above C_L,max).
    """
    above = np.nonzero(cl >= cl_target)[0]
    if above.size == 0:
        raise ValueError(f"C_L {cl_target:.3f} lies above the model's C_L,max {cl.max():.3f}")
    j = int(above[0])
    if j == 0:
        return float(alpha_deg[0])
    return float(np.interp(cl_target, cl[j - 1:j + 1], alpha_deg[j - 1:j + 1]))


def engine_bsfc(paths: ModelPaths, name: str, prop: str = "propulsion/engine/bsfc-lbs_hphr") -> float:
    """The brake-specific fuel consumption of the model's engine 0 as JSBSim loads it [lb/(hp h)] (its file's
    ``<bsfc>``, or FGPiston's own where the file gives none); ``prop``: where the model declares it (a model
    with the project's temperature correction declares its standard-day value apart)."""
    fdm, _ = _model_alone(paths, name, "its engine's BSFC")
    value = float(fdm[prop])
    if not value > 0.0:
        raise ValueError(f"aircraft {name}: its engine 0 has no piston BSFC ({prop} "
                         f"{value:g}): Lycoming's temperature correction applies to a piston engine")
    return value
