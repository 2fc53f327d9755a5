"""A JSBSim take-off as a DataFrame in SI, and its events.

The raw JSBSim channels (feet, pounds, knots, radians in body axes) are converted
here, once, through ``harness.sim.units``. Forces along the runway: the runway points
north (the initial heading), so a body-axis force is rotated into the local NED
frame with the Euler angles and its north component is the along-runway force;
the gear's normal force is minus its down component.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic.energy import SCREEN_HEIGHT_M  # CS/FAR 23.53 screen height, 50 ft
from harness.sim import units
from harness.sim.record.climb import climb_figure, describe

if TYPE_CHECKING:
    from harness.sim.conditions import RunConditions
    from harness.sim.model.aircraft_xml import Contact, ModelParameters

#: properties read every step, in this order (raw JSBSim units)
CHANNELS = [
    "simulation/sim-time-sec",
    "takeoff/phase",
    "velocities/v-north-fps",
    "velocities/v-east-fps",
    "velocities/vc-kts",
    "velocities/vtrue-kts",
    "position/from-start-neu-n-ft",
    "position/from-start-neu-e-ft",
    "position/h-agl-ft",
    "fcs/mixture-cmd-norm",
    "forces/fwx-aero-lbs",
    "forces/fwz-aero-lbs",
    "forces/fbx-gear-lbs",
    "forces/fby-gear-lbs",
    "forces/fbz-gear-lbs",
    "forces/fbx-prop-lbs",
    "forces/fby-prop-lbs",
    "forces/fbz-prop-lbs",
    "aero/alpha-deg",
    "aero/qbar-psf",
    "attitude/phi-rad",
    "attitude/theta-rad",
    "attitude/psi-rad",
    "atmosphere/rho-slugs_ft3",
]

#: engine 0's rpm (a turbine's N1 [%]) and shaft power (NaN for a turbine), whichever property it has;
#: the thrust is every engine's, propulsion/engine[i]/thrust-lbs, summed
ENGINE_RPM, ENGINE_POWER = "engine 0: rpm", "engine 0: power-hp"

#: a touch after lift-off within this height [m] is a hop on the gear (its stroke, ground effect), not a
#: climb lost: the lift-off is then the last one; a touch after rising more breaks the take-off
BOUNCE_M = 0.5

#: set by scripts/takeoff.xml at the start of the step in which each event happened
LATCHED = [
    "takeoff/release-time-sec", "takeoff/release-n-ft",
    "takeoff/rotation-time-sec", "takeoff/rotation-n-ft",
    "takeoff/liftoff-time-sec", "takeoff/liftoff-n-ft",
    "takeoff/first-liftoff-time-sec", "takeoff/touch-time-sec",
]
#: the full record's rate [Hz]; events come from the every-step channels
RECORD_HZ = 30.0

EVENT_NAMES = ("brake_release", "v_lof_crossing", "rotation", "nose_off", "liftoff", "screen_50ft")

#: one event: ``{"t_s": time [s], "s_m": distance along the runway [m]}`` from brake release
Event = dict[str, float]
#: a run's events by name (``EVENT_NAMES``, and ``first_liftoff`` after a hop); None: not reached
Events = dict[str, Event | None]


def body_to_ned(fx: np.ndarray, fy: np.ndarray, fz: np.ndarray, phi: np.ndarray, theta: np.ndarray,
                psi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rotate body-axis force components into north, east, down (3-2-1 Euler angles)."""
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    north = ct * cp * fx + (sf * st * cp - cf * sp) * fy + (cf * st * cp + sf * sp) * fz
    east = ct * sp * fx + (sf * st * sp + cf * cp) * fy + (cf * st * sp - sf * cp) * fz
    down = -st * fx + sf * ct * fy + cf * ct * fz
    return north, east, down


@dataclass
class RunResult:
    """One JSBSim take-off: the time history (SI), its events, what was flown."""

    aircraft: str
    conditions: RunConditions
    model: ModelParameters
    timehistory: pd.DataFrame
    events: Events
    rate_hz: float
    flown_mass_kg: float
    n_steps: int                 # JSBSim steps the case took (both flights where the run-up was retried at idle)
    gear_names: tuple[str, ...] = field(default=())
    engine: dict[str, Any] = field(default_factory=dict)   # the run-up: mixture, leaned, rpm

    checks: dict[str, Any] = field(default_factory=dict)   # run_checks(): the measures and what broke
    script_outputs: dict[str, bytes] = field(default_factory=dict)   # a user's script: the files its outputs wrote
    #: properties the model reads and nothing defines, defined by the harness (``harness.sim.flight.hostprops``):
    #: name -> {"value", "why", "carries"}
    host_properties: dict[str, dict[str, Any]] = field(default_factory=dict)
    jsbsim_log: str = ""         # what JSBSim printed on its console while loading (first run) and flying

    @property
    def status(self) -> str:
        """"ok", "no lift-off: <why>", or "not a take-off: <why>" (a run that broke a check of ``run_checks``)."""
        if self.checks.get("broken"):
            return "not a take-off: " + "; ".join(self.checks["broken"])
        if self.events.get("liftoff"):
            return "ok"
        top, v_r = self.checks.get("max_vcas_mps", np.nan), self.conditions.v_lof_cas_mps
        thrust = self.timehistory.get("thrust_n", None)
        if thrust is not None and len(thrust) and float(thrust.max()) <= 0.0:
            moved = (f" (it reached {top / units.KT_MPS:.1f} kt CAS by forces other than its engines')"
                     if top > HELD_SPEED_MPS else "")
            return "no lift-off: its engines gave no thrust in the whole run" + moved
        if top < v_r:
            return (f"no lift-off: the airspeed levels off at {top / units.KT_MPS:.1f} kt CAS, below "
                    f"v_R = {v_r / units.KT_MPS:.1f} kt CAS (the excess thrust reaches zero before)")
        df = self.timehistory
        end = (f" when the run stopped after {df['t_s'].iloc[-1]:.0f} s and {df['s_m'].iloc[-1]:.0f} m"
               if len(df) else "")
        return (f"no lift-off: the aircraft reached v_R = {v_r / units.KT_MPS:.1f} kt CAS (at most "
                f"{top / units.KT_MPS:.1f} kt) and rotated, but its wheels were still on the runway{end}: at the "
                "rotated attitude the excess thrust is gone before the lift-off speed")

    def summary(self) -> str:
        ev = self.events
        lines = [f"{self.aircraft}: {self.conditions.mass_kg:.1f} kg, mu {self.conditions.mu:g} "
                 f"({self.conditions.surface}), wind {self.conditions.headwind_mps:+.2f} m/s, "
                 f"PA {self.conditions.pressure_altitude_m:g} m, OAT {self.conditions.oat_c:g} C, "
                 f"slope {np.degrees(self.conditions.slope_rad):g} deg, {self.rate_hz:g} Hz"]
        for name in EVENT_NAMES:
            e = ev.get(name)
            lines.append(f"  {name:<15}" + (f"t = {e['t_s']:7.2f} s   s = {e['s_m']:7.1f} m" if e else "not reached"))
        runup = (self.engine or {}).get("runup", "")
        if runup and runup != "full throttle on the brakes":
            lines.append(f"  run-up: {runup}")
        if self.checks.get("broken"):
            lines.append("  NOT A TAKE-OFF: " + "; ".join(self.checks["broken"]))
        elif self.status != "ok":
            lines.append("  NO LIFT-OFF within the time and distance limits")
        if self.host_properties:
            defined = [f"{name} = {p['value']:g}" + (f" (carries {p['carries']})" if p.get("carries") else "")
                       for name, p in self.host_properties.items()]
            lines.append("  host properties defined by the harness: " + ", ".join(defined))
        return "\n".join(lines)


def _crossing(t: np.ndarray, s: np.ndarray, x: np.ndarray, level: float, start: int) -> Event | None:
    """First upward crossing of ``level`` by x at or after index ``start``, interpolated linearly."""
    above = np.nonzero(x[start:] >= level)[0]
    if len(above) == 0:
        return None
    k = start + int(above[0])
    if k == start:
        return {"t_s": float(t[k]), "s_m": float(s[k])}
    f = (level - x[k - 1]) / (x[k] - x[k - 1])
    return {"t_s": float(t[k - 1] + f * (t[k] - t[k - 1])), "s_m": float(s[k - 1] + f * (s[k] - s[k - 1]))}


def _at(latched: dict[str, float], name: str, t_release: float, n_release: float) -> Event | None:
    if latched[f"takeoff/{name}-time-sec"] < 0:
        return None
    return {"t_s": latched[f"takeoff/{name}-time-sec"] - t_release,
            "s_m": (latched[f"takeoff/{name}-n-ft"] - n_release) * units.FT_M}


def detect_events(df: pd.DataFrame, nose_on: np.ndarray, latched: dict[str, float], dt: float, v_lof_cas_mps: float,
                  screen_height_m: float = SCREEN_HEIGHT_M) -> Events:
    """The take-off events (t_s, s_m from brake release).

    brake_release  the script's brake release (t = 0, s = 0 by definition)
    v_lof_crossing calibrated airspeed reaches the hand methods' v_LOF (interpolated in the
                   full record: s is smooth, so a linear interpolation over 1/30 s errs by < 1 mm)
    rotation       the script's rotation at v_R, latched at its step
    nose_off       the first step without weight on the nose wheel for good: after its last
                   step on the runway before lift-off
    liftoff        the first step with no wheel on the ground (gear/wow false), latched
    screen_50ft    the wheels 50 ft above the runway: CG height minus its height at
                   brake release (interpolated)
    """
    events: Events = dict.fromkeys(EVENT_NAMES)
    if latched["takeoff/release-time-sec"] < 0:
        return events
    t_release, n_release = latched["takeoff/release-time-sec"], latched["takeoff/release-n-ft"]
    t, s = df["t_s"].to_numpy(), df["s_m"].to_numpy()
    k0 = int(np.searchsorted(t, 0.0))
    events["brake_release"] = {"t_s": 0.0, "s_m": 0.0}
    events["v_lof_crossing"] = _crossing(t, s, df["vcas_mps"].to_numpy(), v_lof_cas_mps, k0)
    events["rotation"] = _at(latched, "rotation", t_release, n_release)
    events["liftoff"] = _at(latched, "liftoff", t_release, n_release)
    if events["liftoff"] and latched.get("takeoff/first-liftoff-time-sec", -1.0) >= 0.0:
        t_first = latched["takeoff/first-liftoff-time-sec"] - t_release
        if t_first < events["liftoff"]["t_s"]:
            # a hop: left the runway, touched, left for good (the lift-off is the last; run_checks judges it)
            events["first_liftoff"] = {"t_s": float(t_first), "s_m": float(np.interp(t_first, t, s))}
    # nose_on[k] is the nose wheel's WOW after step k; the step starts at t0 + k dt
    on = nose_on.astype(bool)
    t_steps_start = df["t_s"].iloc[0] - dt
    t_end = t_steps_start + (np.arange(len(on)) + 1) * dt
    in_roll = t_end > 0.0
    if events["liftoff"]:
        in_roll &= t_end <= events["liftoff"]["t_s"] + 0.5 * dt
    # the last time it leaves the runway before lift-off: a nose wheel that touches down only after
    # brake release (a script that starts above the runway) or bounces does not unload the nose then
    last_on = np.nonzero(in_roll & on)[0]
    off = np.nonzero(~on & (t_end > 0.0))[0]
    off = off[off > last_on[-1]] if len(last_on) else off
    if len(off):
        t_off = t_steps_start + (off[0] + 1) * dt
        events["nose_off"] = {"t_s": float(t_off), "s_m": float(np.interp(t_off, t, s))}
    if events["liftoff"]:
        h = df["h_agl_m"].to_numpy()
        h_release = float(np.interp(0.0, t, h))
        events["screen_50ft"] = _crossing(t, s, h - h_release, screen_height_m, k0)
    return events


#: a run that leaves these bounds before lift-off has not taken off from the runway
RUNWAY_HALF_WIDTH_M = 9.0      # ICAO Annex 14: 18 m, the narrowest runway (code 1)
MAX_HEADING_CHANGE_DEG = 30.0  # a take-off holds the runway heading; beyond this it has turned away
REVERSE_SPEED_MPS = -0.5       # ground speed along the runway below this after brake release
HELD_SPEED_MPS = 1.0           # the brakes hold the run-up: faster than this at brake release, they did not


def _sank_through(df: pd.DataFrame) -> str | None:
    """Why the record is not of an aircraft on or above the runway: its CG went below it; None: it never did.

    A CG below the ground means the wheels carried nothing (a gear the model retracts, a contact
    that does not hold): every later figure of such a run (heights, speeds, forces) is of a fall
    through the runway.
    """
    if "h_agl_m" not in df:
        return None
    h = df["h_agl_m"].to_numpy()
    below = np.nonzero(h < 0.0)[0]
    if not len(below):
        return None
    t = df["t_s"].to_numpy()
    first = float(t[below[0]])
    when = (f"{-first:.1f} s before brake release" if first < 0.0 else f"{first:.1f} s after brake release")
    return (f"its wheels did not hold it: its centre of gravity went below the runway {when}, and "
            f"{-float(np.nanmin(h)):.0f} m below it by the end of the run (the landing gear carried no weight)")


def _roll_measures(df: pd.DataFrame, events: Events) -> dict[str, Any]:
    """From brake release to the first lift-off (the record's end without one): the largest centre-line
    deviation and heading change, the lowest ground speed and the highest airspeed."""
    t = df["t_s"].to_numpy()
    liftoff = events.get("liftoff")
    # the runway part ends when it first leaves the ground (a hop's last lift-off comes later)
    t_end = (events.get("first_liftoff") or liftoff)["t_s"] if liftoff else t[-1]
    roll = (t >= 0.0) & (t <= t_end)
    heading = np.degrees(np.unwrap(df["psi_rad"].to_numpy()))
    heading0 = heading[int(np.searchsorted(t, 0.0))] if roll.any() else 0.0
    return {
        "max_lateral_m": float(np.max(np.abs(df["lateral_m"].to_numpy()[roll]), initial=0.0)),
        "max_heading_change_deg": float(np.max(np.abs(heading[roll] - heading0), initial=0.0)),
        "min_ground_speed_mps": float(np.min(df["vg_mps"].to_numpy()[roll], initial=0.0)),
        "max_vcas_mps": float(np.max(df["vcas_mps"].to_numpy()[roll], initial=0.0)),
    }


def _roll_broken(df: pd.DataFrame, out: dict[str, Any]) -> list[str]:
    """What broke on the runway: off the runway's width, a heading turned away, the brakes not holding on the
    run-up (its speed at release kept in ``out``), the ground speed reversed."""
    broken = []
    if out["max_lateral_m"] > RUNWAY_HALF_WIDTH_M:
        broken.append(f"{out['max_lateral_m']:.1f} m off the centre line before lift-off "
                      f"(the runway's half width is {RUNWAY_HALF_WIDTH_M:g} m)")
    if out["max_heading_change_deg"] > MAX_HEADING_CHANGE_DEG:
        broken.append(f"the heading changed by {out['max_heading_change_deg']:.0f} deg before lift-off")
    before = df["t_s"].to_numpy() <= 0.0
    if before.any() and "s_m" in df:
        crept = float(df["s_m"].to_numpy()[before][-1] - df["s_m"].to_numpy()[before][0])
        v_release = float(df["vg_mps"].to_numpy()[before][-1])
        out["speed_at_brake_release_mps"] = v_release
        if v_release > HELD_SPEED_MPS:
            # the ground roll would start rolling: its distances would be short by the creep
            # (the run-up's throttle is in run.json's engine.runup: full unless the harness or a profile chose less)
            broken.append(f"the brakes did not hold it on the run-up: {v_release:.1f} m/s and {crept:.0f} m rolled "
                          "before brake release")
    if out["min_ground_speed_mps"] < REVERSE_SPEED_MPS:
        broken.append(f"the ground speed along the runway reversed ({out['min_ground_speed_mps']:.1f} m/s)")
    return broken


def _climb_broken(df: pd.DataFrame, events: Events, climb: dict[str, Any] | None, out: dict[str, Any]) -> list[str]:
    """After lift-off up to the screen: a wheel that touched again (a bounce within the gear's stroke is not
    one, said in ``out``), or no climb to the screen height at all."""
    liftoff = events.get("liftoff")
    if not liftoff:
        return []
    t = df["t_s"].to_numpy()
    screen = events.get("screen_50ft")
    first = events.get("first_liftoff") or liftoff
    after = (t > first["t_s"]) & (t <= (screen["t_s"] if screen else t[-1]))
    wow_after = df["wow"].to_numpy()[after] > 0.5
    out["touched_again"] = bool(np.any(wow_after))
    if not out["touched_again"]:
        if screen:
            return []
        return [f"no climb to the screen height: "
                f"{float(df['h_agl_m'].max() - np.interp(0.0, t, df['h_agl_m'])):.1f} m "
                f"above the runway {t[-1] - liftoff['t_s']:.0f} s after lift-off; {describe(climb)}"]
    # how high it got before it came back for the last time: a hop within the gear's stroke, or a climb lost
    h = df["h_agl_m"].to_numpy()[after]
    last_touch = len(wow_after) - 1 - int(np.argmax(wow_after[::-1]))
    h_release = float(np.interp(0.0, t, df["h_agl_m"].to_numpy()))
    risen = float(np.max(h[:last_touch + 1], initial=h_release)) - h_release
    out["height_before_touching_again_m"] = risen
    out["bounced"] = bool(risen < BOUNCE_M and screen and liftoff["t_s"] > first["t_s"])
    if out["bounced"]:
        out["touched_again"] = False
        return []
    alpha = float(np.max(df["alpha_deg"].to_numpy()[after][:last_touch + 1]))
    return [f"a wheel touched the runway again after lift-off (it rose {risen:.2f} m, "
            f"then settled back, its angle of attack up to {alpha:.1f} deg; {describe(climb)})"]


def _order_broken(df: pd.DataFrame, events: Events) -> list[str]:
    """Events out of order in time or distance, beyond what the record's step allows."""
    order = [(n, e) for n in ("brake_release", "v_lof_crossing", "liftoff", "screen_50ft") if (e := events.get(n))]
    # events found in the 30 Hz record may fall a record step from those latched every step
    tol_t = 1.0 / RECORD_HZ
    tol_s = tol_t * float(np.nanmax(np.abs(df["vg_mps"].to_numpy()), initial=0.0))
    return [f"events out of order: {b} (t = {eb['t_s']:.2f} s, s = {eb['s_m']:.1f} m) "
            f"before {a} (t = {ea['t_s']:.2f} s, s = {ea['s_m']:.1f} m)"
            for (a, ea), (b, eb) in itertools.pairwise(order)
            if eb["t_s"] < ea["t_s"] - tol_t or eb["s_m"] < ea["s_m"] - tol_s]


def run_checks(df: pd.DataFrame, events: Events, climb: dict[str, Any] | None = None) -> dict[str, Any]:
    """Does this run describe a take-off? The measures, and a list of what broke (empty: valid).

    From brake release to lift-off: the largest centre-line deviation, the largest heading
    change, the lowest ground speed along the runway; after lift-off up to the 50 ft screen:
    whether a wheel touched again, and whether it got there at all; and the order of the events
    in time and distance. Where it touched again or never reached the screen height, the
    message gives the figure that decides whether it could have climbed (``climb``:
    ``harness.sim.record.climb.climb_figure``).
    """
    out: dict[str, Any] = {**_roll_measures(df, events), "touched_again": False, "broken": []}
    broken = out["broken"]
    sank = _sank_through(df)
    if sank:
        # below the runway nothing of the record is a take-off: no other check's numbers would mean anything
        broken.append(sank)
        return out
    broken += _roll_broken(df, out)
    broken += _climb_broken(df, events, climb, out)
    broken += _order_broken(df, events)
    if climb is not None:
        out["climb_gradient"] = climb["gradient"]
        out["excess_power_at_climb_speed_mps"] = climb["excess_power_mps"]
    return out


@dataclass(frozen=True)
class Flown:
    """What ``to_timehistory`` reads of the ``Session`` that flew a run."""

    aircraft: str               # the profile's name
    model: ModelParameters      # ``harness.sim.model.aircraft_xml``'s measured figures of the aircraft
    contacts: tuple[Contact, ...]   # the model's gear contacts (``name``, ``unit``), as its XML lists them
    document_aero: bool         # the model flies the document's polar (its aero/polar/* channels exist)
    rate_hz: float
    runway_heading_rad: float = 0.0   # scripts/takeoff.xml rolls north; a user's script its own heading


def to_timehistory(raw: np.ndarray, names: list[str], nose_on: np.ndarray, n_steps: int, latched: dict[str, float],
                   flown: Flown, conditions: RunConditions, flown_mass_kg: float) -> RunResult:
    """Convert the raw records of a run into a ``RunResult``; ``flown``: its ``Flown``."""
    col = {n: raw[:, i] for i, n in enumerate(names)}
    # along and across the runway: scripts/takeoff.xml rolls north; a user's script along its own heading
    heading = flown.runway_heading_rad
    if heading:
        n, e = col["position/from-start-neu-n-ft"], col["position/from-start-neu-e-ft"]
        vn, ve = col["velocities/v-north-fps"], col["velocities/v-east-fps"]
        col["position/from-start-neu-n-ft"] = n * np.cos(heading) + e * np.sin(heading)
        col["position/from-start-neu-e-ft"] = -n * np.sin(heading) + e * np.cos(heading)
        col["velocities/v-north-fps"] = vn * np.cos(heading) + ve * np.sin(heading)
    released = latched["takeoff/release-time-sec"] >= 0
    t_release = latched["takeoff/release-time-sec"] if released else col["simulation/sim-time-sec"][0]
    n_release = latched["takeoff/release-n-ft"] if released else col["position/from-start-neu-n-ft"][0]
    phase = col["takeoff/phase"]
    phi, theta, psi = col["attitude/phi-rad"], col["attitude/theta-rad"], col["attitude/psi-rad"]
    gear_n, gear_e, gear_d = body_to_ned(col["forces/fbx-gear-lbs"], col["forces/fby-gear-lbs"],
                                         col["forces/fbz-gear-lbs"], phi, theta, psi)
    prop_n, prop_e, prop_d = body_to_ned(col["forces/fbx-prop-lbs"], col["forces/fby-prop-lbs"],
                                         col["forces/fbz-prop-lbs"], phi, theta, psi)
    if heading:
        # the forces along the runway too, as the positions and speeds above (not along north)
        gear_n = gear_n * np.cos(heading) + gear_e * np.sin(heading)
        prop_n = prop_n * np.cos(heading) + prop_e * np.sin(heading)
    columns = {
        "t_s": col["simulation/sim-time-sec"] - t_release,
        "phase": phase,
        "vg_mps": col["velocities/v-north-fps"] * units.FPS_MPS,
        "vcas_mps": col["velocities/vc-kts"] * units.KT_MPS,
        "vtas_mps": col["velocities/vtrue-kts"] * units.KT_MPS,
        "s_m": (col["position/from-start-neu-n-ft"] - n_release) * units.FT_M,
        "lateral_m": col["position/from-start-neu-e-ft"] * units.FT_M,
        "h_agl_m": col["position/h-agl-ft"] * units.FT_M,
        "thrust_n": sum(v for k, v in col.items() if k.startswith("propulsion/engine[")) * units.LBF_N,
        "thrust_along_n": prop_n * units.LBF_N,
        "thrust_up_n": -prop_d * units.LBF_N,
        "drag_n": col["forces/fwx-aero-lbs"] * units.LBF_N,
        "lift_n": col["forces/fwz-aero-lbs"] * units.LBF_N,
        "gear_fx_n": gear_n * units.LBF_N,
        "gear_fz_n": -gear_d * units.LBF_N,
        "alpha_deg": col["aero/alpha-deg"],
        "theta_deg": np.degrees(theta),
        "psi_rad": psi,
        "rpm": col[ENGINE_RPM],
        "power_w": col[ENGINE_POWER] * units.HP_W,
        "mixture": col["fcs/mixture-cmd-norm"],
        "qbar_pa": col["aero/qbar-psf"] * units.PSF_PA,
        "rho_kgm3": col["atmosphere/rho-slugs_ft3"] * units.SLUGFT3_KGM3,
    }
    gear_names = tuple(c.name for c in flown.contacts)
    wows = {f"wow_{wheel.name.lower().replace(' ', '_')}": col[f"gear/unit[{wheel.unit}]/WOW"]
            for wheel in flown.contacts}
    columns.update(wows)
    columns["wow"] = (np.column_stack(list(wows.values())) > 0.5).any(axis=1).astype(float)
    if flown.document_aero:
        columns["alpha_wing_deg"] = col["aero/polar/alpha-wing-deg"]
        columns["h_wing_m"] = col["aero/h_b-mac-ft"] * flown.model.span_m
        columns["phi_ground"] = col["aero/polar/phi-ground"]
    df = pd.DataFrame(columns)     # one constructor: a column added at a time costs a copy each
    events = detect_events(df, nose_on, latched, 1.0 / flown.rate_hz, conditions.v_lof_cas_mps)
    climb = climb_figure(df, flown.model, flown_mass_kg, conditions.v_screen_cas_mps)
    checks = run_checks(df, events, climb)
    if checks.get("touched_again") and events.get("first_liftoff"):
        events["liftoff"] = events["first_liftoff"]   # a climb lost: its lift-off is where it first left
    return RunResult(flown.aircraft, conditions, flown.model, df, events, flown.rate_hz,
                     flown_mass_kg, n_steps, gear_names, checks=checks)
