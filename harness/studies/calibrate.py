"""The fit behind ``harness calibrate``: three constants of a base JSBSim aircraft on one row of a manual's chart.

The recipe of c172m, for any aircraft with a propeller: its base model flies the row's cells (one
weight, one pressure altitude, the chart's temperatures) with the manual's technique, and three constants
are fitted on the row alone (``harness.sim.model.calibration``):

1. k_T (``ct_factor``), the installed thrust over the isolated propeller's: a blade-element or table
   propeller neglects the blockage and scrubbing of the cowling and fuselage behind it;
2. v_R, the rotation speed: the manual gives the lift-off speed, not the speed at which the pilot starts
   to raise the nose;
3. q_R, the pilot's pitch rate in the rotation: the manual gives no figure for it.

The fit minimises the largest of the row's errors, each in units of its tolerance (ground roll 3 %, total
over 50 ft 5 %, and, where the chart prints it, the lift-off speed 1 kt): a minimax (Chebyshev) fit, because
the targets hold in every cell, by Nelder-Mead (``scipy.optimize.minimize``) from the neutral constants
(k_T 1, v_R the manual's lift-off speed, q_R 5 deg/s, about the generic pilot's ramp to 8 deg in 1.5 s)
within ``bounds``. These tolerances and the method are c172m's, so that the command run on c172m's
base reproduces c172m's constants: one recipe. A fit that does not converge within its evaluations raises
``FitFailed`` and nothing is written; a converged fit whose best point misses a tolerance is written, and
its record says so (``fit.within_tolerances``): it is what the base can do with three constants.

What the command writes (``write_folder``): a project aircraft folder ``NAME/`` with ``takeoff.toml`` (the base's
profile with ``[aircraft] base``, the manual's technique by weight and ``[calibration] record``),
``calibration.json`` (the record: the constants, the row's residuals, the row and its sources, the base
model, its file's hash and JSBSim's version, the fit's settings) and a ``README.md`` generated from the
record. The base's files are never copied: the session applies the constants on top of them.
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import tempfile
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from datetime import date
from pathlib import Path
from typing import Any

import jsbsim
import numpy as np
import pandas as pd
from scipy.optimize import minimize

from analytic.aero import stall_speed_mps
from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
from harness.io.manual_chart import ManualChart
from harness.reconcile.validate import chart_kcas, model_stall
from harness.sim import units
from harness.sim.flight.session import Session
from harness.sim.model.aircraft import find_aircraft, get_profile, profile_file
from harness.sim.model.calibration import Calibration
from harness.sim.model.profiles import PROFILE_NAME
from harness.sim.model.technique import Technique

#: the fit's tolerances: c172m's (its targets on the 172M chart's row, docs/accuracy.md), the weights of the minimax
TOLERANCE_GROUND, TOLERANCE_TOTAL, TOLERANCE_LIFTOFF_KT = 0.03, 0.05, 1.0
#: the neutral pitch rate [deg/s]: the generic pilot's ramp of 8 deg in 1.5 s, rounded
NEUTRAL_RATE_DEGPS = 5.0
#: the first simplex's steps from the start: k_T, v_R as a fraction of the lift-off speed, and the third
#: constant: q_R [deg/s] (the project's pilot) or theta_R [deg] (the generic pilot), by pilot kind
STEPS = (0.05, 0.05, 4.0)
STEPS_BY_PILOT = {"own": STEPS, "generic": (0.05, 0.05, 1.5)}
#: bounds: k_T; v_R as fractions of the manual's lift-off speed; q_R [deg/s] or theta_R [deg]
BOUNDS = ((0.5, 1.5), (0.7, 1.05), (1.0, 30.0))
BOUNDS_BY_PILOT = {"own": BOUNDS, "generic": (BOUNDS[0], BOUNDS[1], (2.0, 20.0))}
MAX_EVALUATIONS = 300
#: Nelder-Mead restarted from its best point at most this many times (``fit``)
MAX_RESTARTS = 3
#: Nelder-Mead's stop: the simplex within this of its best point, in the constants and in the worst error
XATOL, FATOL = 1e-3, 1e-3
RECORD_NAME = "calibration.json"
NAMES = ("k_T", "v_R [kt CAS]", "q_R [deg/s]")
NAMES_BY_PILOT = {"own": NAMES, "generic": ("k_T", "v_R [kt CAS]", "theta_R [deg]")}


class FitFailed(RuntimeError):
    """The fit did not converge within its evaluations: one line saying so (exit 1, nothing written)."""


@dataclass(frozen=True)
class Row:
    """The chart row a calibration fits, SI, with the manual's lift-off speed in CAS where it prints one."""

    chart: ManualChart
    mass_kg: float
    pressure_altitude_m: float
    oat_c: np.ndarray
    ground_roll_m: np.ndarray
    total_50ft_m: np.ndarray
    liftoff_cas_mps: float | None
    how_liftoff: str


def chart_row(chart: ManualChart, technique: Technique) -> Row:
    """The chart as the one row a calibration fits: one weight, one pressure altitude (ValueError otherwise)."""
    cells = chart.cells
    for column, what in (("mass_kg", "weight"), ("pressure_altitude_m", "pressure altitude")):
        values = np.unique(cells[column].to_numpy(float))
        if values.size != 1:
            raise ValueError(f"{chart.path}: calibrate fits one row of a chart (one weight and one pressure "
                             f"altitude); it has {values.size} values of {what}")
    mass = float(cells["mass_kg"].iloc[0])
    liftoff, how = None, "the chart prints no lift-off speed: the fit has only the distances"
    if "liftoff_mps" in cells:
        v_kt = float(cells["liftoff_mps"].iloc[0]) / units.KT_MPS
        unit = "kias" if chart.speeds_kias else "kcas"
        # the technique's manual's airspeed calibration, as harness validate converts a chart's speeds
        kcas, taken = chart_kcas(v_kt, unit, technique, technique.flaps_deg)
        liftoff = kcas * units.KT_MPS
        how = taken or (f"{v_kt:g} KIAS = {kcas:.1f} KCAS through the {technique.manual} manual's airspeed "
                        f"calibration, flaps {technique.flaps_deg:g} deg" if unit == "kias" else f"{v_kt:g} KCAS")
    return Row(chart, mass, float(cells["pressure_altitude_m"].iloc[0]), cells["oat_c"].to_numpy(float),
               cells["ground_roll_m"].to_numpy(float), cells["total_50ft_m"].to_numpy(float), liftoff, how)


# -- the folder's profile ---------------------------------------------------------------------------------------
def _raw_profile(base: str, aircraft_root: str | Path | None) -> dict[str, Any]:
    path = profile_file(base, find_aircraft(base, aircraft_root))
    return tomllib.loads(path.read_text()) if path else {"aircraft": {"pilot": "generic"}}


def folder_profile(base: str, chart: ManualChart, speeds: pd.DataFrame | None, airspeed_calibration: str | None,
                   aircraft_root: str | Path | None = None, flaps_cmd_norm: float | None = None,
                   mtow_lb: float | None = None,
                   temperature_correction: str | None = None) -> dict[str, dict[str, Any]]:
    """The new folder's profile: the base's own (its mass stations, pilot, wing), on top of it the chart's technique.

    ``speeds``: the manual's technique by weight (``weight_lb``, ``liftoff_kias``, ``speed_50ft_kias``); None:
    the base's technique if it names a manual's, else the chart row's own speeds at its weight. The take-off
    flaps are the chart's; the base profile's ``flaps_cmd_norm`` is kept where its ``flaps_deg`` is the chart's,
    else ``flaps_cmd_norm`` must be given (ValueError). ``temperature_correction``: the profile key of that name
    (physics added to the base, not a constant of the fit).
    """
    raw = _raw_profile(base, aircraft_root)
    prof = {k: dict(v) for k, v in raw.items() if isinstance(v, dict)}
    a = prof.setdefault("aircraft", {})
    a["base"] = base
    if temperature_correction:
        a["temperature_correction"] = temperature_correction
    weight_lb = float(chart.cells["mass_kg"].max() / units.LB_KG)
    if mtow_lb is not None:
        a.pop("mtow_kg", None)
        a["mtow_lb"] = float(mtow_lb)
    elif "mtow_lb" not in a and "mtow_kg" not in a:
        a["mtow_lb"] = weight_lb
    t = prof.setdefault("technique", {})
    flaps = (float(chart.cells["flaps_deg"].iloc[0]) if "flaps_deg" in chart.cells
             else float(t.get("flaps_deg", 0.0)))
    if flaps_cmd_norm is not None:
        t["flaps_cmd_norm"] = float(flaps_cmd_norm)
    elif float(t.get("flaps_deg", 0.0)) != flaps:
        raise ValueError(f"--flaps-cmd-norm: the chart's flaps are {flaps:g} deg and the base {base}'s profile "
                         f"flies {float(t.get('flaps_deg', 0.0)):g} deg: give the model's fcs/flap-cmd-norm for "
                         f"{flaps:g} deg")
    if speeds is not None:
        for key in ("manual", "liftoff_kias", "liftoff_kcas", "at_50ft_kias", "at_50ft_kcas", "at_mass_lb",
                    "at_mass_kg", "liftoff_of_50ft", "stall_ratios"):
            t.pop(key, None)
        order = speeds.sort_values("weight_lb", ascending=False)
        t["liftoff_kias"] = [float(v) for v in order["liftoff_kias"]]
        t["at_50ft_kias"] = [float(v) for v in order["speed_50ft_kias"]]
        t["at_mass_lb"] = [float(v) for v in order["weight_lb"]]
        t["source"] = str(order["source"].iloc[0])
    elif "manual" not in t:
        if "liftoff_mps" not in chart.cells:
            raise ValueError(f"{chart.path}: liftoff_kias: the chart gives no speeds and the base {base} names no "
                             "manual's technique: give --speeds or the chart's liftoff and at_50ft columns")
        unit = "kias" if chart.speeds_kias else "kcas"
        for key in ("liftoff_kias", "liftoff_kcas", "at_50ft_kias", "at_50ft_kcas", "at_mass_lb", "at_mass_kg",
                    "stall_ratios", "liftoff_of_50ft"):
            t.pop(key, None)
        t[f"liftoff_{unit}"] = float(chart.cells["liftoff_mps"].iloc[0] / units.KT_MPS)
        t[f"at_50ft_{unit}"] = float(chart.cells["at_50ft_mps"].iloc[0] / units.KT_MPS)
        t["at_mass_lb"] = weight_lb
        t["source"] = str(chart.cells["source"].iloc[0])
    t["flaps_deg"] = flaps
    if airspeed_calibration and "manual" not in t:
        # a named manual's technique carries its own airspeed calibration (harness.sim.model.technique)
        t["airspeed_calibration"] = airspeed_calibration
    prof["calibration"] = {"record": RECORD_NAME}
    return prof


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)       # a TOML basic string is a JSON string
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise ValueError(f"profile: cannot write {value!r} as TOML")


def toml_text(profile: Mapping[str, Mapping[str, Any]], header: str) -> str:
    """A profile of flat tables as TOML (tomllib reads it back to the same values)."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    for section in ("aircraft", "technique", "pilot", "set", "calibration"):
        table = profile.get(section)
        if table:
            lines += ["", f"[{section}]"]
            for key, value in table.items():
                name = json.dumps(key) if "/" in key else key
                lines.append(f"{name} = {_toml_value(value)}")
    return "\n".join(lines) + "\n"


# -- flying the row --------------------------------------------------------------------------------------------
@dataclass
class Fit:
    """A calibration's fit: the row, the folder it flies as, and every evaluation."""

    name: str
    row: Row
    aircraft_root: Path
    liftoff_at_row_mps: float
    history: list[tuple[np.ndarray, float]] = field(default_factory=list)
    #: the pilot kind ([aircraft] pilot): which third constant is fitted (``harness.sim.model.calibration``)
    pilot: str = "own"
    #: the base engine's power-lapse correction, measured before the fit and flown by every trial
    power_lapse: tuple[tuple[float, float], ...] = ()
    #: the generic pilot's rotation attitude by weight (derived from the lift curve, not fitted)
    theta_rotate_shift: tuple[tuple[float, float], ...] = ()

    @property
    def names(self) -> tuple[str, str, str]:
        return NAMES_BY_PILOT[self.pilot]

    def constants(self, x: np.ndarray) -> Calibration:
        low, high = np.array(self.bounds()).T
        k_t, v_r_kt, third = (float(v) for v in np.clip(x, low, high))
        if self.pilot == "generic":         # theta_R fitted, q_R at its neutral value
            return Calibration(k_t, v_r_kt * units.KT_MPS, self.row.mass_kg, NEUTRAL_RATE_DEGPS, theta_rotate_deg=third,
                               theta_rotate_shift=self.theta_rotate_shift, power_lapse=self.power_lapse)
        return Calibration(k_t, v_r_kt * units.KT_MPS, self.row.mass_kg, third, power_lapse=self.power_lapse)

    def bounds(self) -> tuple[tuple[float, float], ...]:
        v_kt = self.liftoff_at_row_mps / units.KT_MPS
        b = BOUNDS_BY_PILOT[self.pilot]
        return b[0], (b[1][0] * v_kt, b[1][1] * v_kt), b[2]

    def fly(self, cal: Calibration) -> np.ndarray:
        """Each cell of the row with ``cal``: (ground roll m, total over 50 ft m, lift-off CAS kt) per cell."""
        return fly_row(self.name, self.aircraft_root, cal, self.row)

    def errors(self, flown: np.ndarray) -> np.ndarray:
        """The row's errors in units of their tolerances: ground rolls, totals, lift-off speeds (if printed)."""
        ground = flown[:, 0] / self.row.ground_roll_m - 1.0
        total = flown[:, 1] / self.row.total_50ft_m - 1.0
        out = [ground / TOLERANCE_GROUND, total / TOLERANCE_TOTAL]
        if self.row.liftoff_cas_mps is not None:
            out.append((flown[:, 2] - self.row.liftoff_cas_mps / units.KT_MPS) / TOLERANCE_LIFTOFF_KT)
        return np.concatenate(out)

    def worst(self, x: np.ndarray) -> float:
        value = float(np.max(np.abs(self.errors(self.fly(self.constants(x))))))
        self.history.append((np.asarray(x, dtype=float).copy(), value))
        return value


def fly_row(name: str, aircraft_root: str | Path, cal: Calibration, row: Row) -> np.ndarray:
    """The row's cells flown by aircraft ``name`` with the constants ``cal`` (RuntimeError if one does not fly)."""
    out = []
    with Session(name, aircraft_root=aircraft_root, calibration=cal) as session:
        for oat_c in row.oat_c:
            r = session.run({"oat_c": float(oat_c), "pressure_altitude_m": row.pressure_altitude_m,
                             "mass_kg": row.mass_kg})
            if not r.events.get("liftoff") or not r.events.get("screen_50ft"):
                raise RuntimeError(f"{name}: the cell at {oat_c:g} C did not reach 50 ft with {cal}")
            df = r.timehistory
            k = int(np.searchsorted(df["t_s"].to_numpy(), r.events["liftoff"]["t_s"]))
            out.append((r.events["liftoff"]["s_m"], r.events["screen_50ft"]["s_m"],
                        df["vcas_mps"].iloc[k] / units.KT_MPS))
    return np.array(out)


def check_above_stall(name: str, aircraft_root: Path, row: Row, technique: Technique) -> float:
    """The model's stall speed at the row's mass and take-off flaps [m/s CAS]; ValueError where a speed is below it.

    Eq. (14) of the document with the C_L,max measured on the model (``harness.sim.flight.probe.measure_cl_max``) at
    sea-level density (a calibrated airspeed).
    """
    cl_max, flaps, wing_area_m2 = model_stall(name, aircraft_root)       # harness validate's measure
    v_s = float(stall_speed_mps(row.mass_kg, wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2))
    for what, v in (("lift-off speed", row.liftoff_cas_mps), ("technique's lift-off speed",
                                                              technique.liftoff_at(row.mass_kg))):
        if v is not None and v < v_s:
            raise ValueError(f"{row.chart.path}: liftoff: the {what} {v / units.KT_MPS:.1f} kt CAS at "
                             f"{row.mass_kg / units.LB_KG:.0f} lb is below {name}'s stall speed "
                             f"{v_s / units.KT_MPS:.1f} kt CAS (C_L,max {cl_max:.3f} measured at flaps {flaps:g} deg)")
    return v_s


def fit(name: str, aircraft_root: Path, row: Row, start: tuple[float, float, float] | None = None,
        max_evaluations: int = MAX_EVALUATIONS, progress: Callable[[str], None] | None = None,
        theta_start_deg: float | None = None,
        power_lapse: tuple[tuple[float, float], ...] = (),
        theta_rotate_shift: tuple[tuple[float, float], ...] = ()) -> tuple[Fit, Any]:
    """The minimax fit of the three constants on ``row`` (``FitFailed`` if it fails); ``(fit, scipy result)``.

    The neutral start: k_T 1, v_R the manual's lift-off speed, and q_R 5 deg/s (the project's pilot) or
    theta_R ``theta_start_deg`` (the generic pilot: the attitude of the model's lift curve at the lift-off
    speed, ``harness.studies.recipe.rotation_attitude_deg``). ``power_lapse``: the base engine's correction
    (``harness.studies.engine_audit``), flown by every trial, not fitted. ``theta_rotate_shift``: theta_R by
    weight, derived.
    """
    technique, profile = resolved(name, aircraft_root)
    pilot = "generic" if profile.pilot == "generic" else "own"
    f = Fit(name, row, aircraft_root, technique.liftoff_at(row.mass_kg), pilot=pilot, power_lapse=power_lapse,
            theta_rotate_shift=theta_rotate_shift)
    if pilot == "generic" and start is None and theta_start_deg is None:
        raise ValueError(f"{name}: the generic pilot's fit starts from a rotation attitude (theta_start_deg)")
    third = NEUTRAL_RATE_DEGPS if pilot == "own" else theta_start_deg
    x0 = np.array(start if start is not None else (1.0, f.liftoff_at_row_mps / units.KT_MPS, third), dtype=float)
    first = STEPS_BY_PILOT[pilot]
    steps = np.array([first[0], first[1] * f.liftoff_at_row_mps / units.KT_MPS, first[2]])

    def objective(x: np.ndarray) -> float:
        value = f.worst(x)
        if progress:
            progress(f"  {len(f.history):3d}: " + ", ".join(f"{n} {v:.4g}" for n, v in zip(f.names, x))
                     + f" -> worst {value:.3f}")
        return value

    # Nelder-Mead shrinks its simplex onto a kink of a minimax objective and stops short of the minimum:
    # from neutral constants c172m's row stopped at 0.940 of its tolerance where c172m's own constants give
    # 0.689. Restarted with a fresh simplex of the first steps from its best point, it goes on (0.684), so it
    # is restarted until a restart improves the worst error by less than FATOL (at most MAX_RESTARTS times)
    best, restarts = None, 0
    while True:
        simplex = np.array([x0, x0 + [steps[0], 0, 0], x0 - [0, steps[1], 0], x0 + [0, 0, steps[2]]])
        result = minimize(objective, x0, method="Nelder-Mead", bounds=f.bounds(),
                          options={"initial_simplex": simplex, "xatol": XATOL, "fatol": FATOL,
                                   "maxfev": max_evaluations})
        if not result.success:
            raise FitFailed(f"the fit did not converge within {max_evaluations} evaluations (best worst error "
                            f"{result.fun:.3f} of its tolerance at " + ", ".join(
                                f"{n} {v:.4g}" for n, v in zip(f.names, result.x)) + ")")
        improved = best is None or best.fun - result.fun > FATOL
        if best is None or result.fun < best.fun:
            best = result
        if not improved or restarts == MAX_RESTARTS:
            break
        restarts += 1
        x0 = np.asarray(result.x, dtype=float)
    best["restarts"] = restarts
    # a converged fit whose best point misses a tolerance is a result (what the base can do with three
    # constants), written and said: the record's fit.within_tolerances
    return f, best


# -- the record ------------------------------------------------------------------------------------------------
def _portable(path: Path, from_package: bool) -> str:
    """The base model's file as the record names it on any machine: within the jsbsim package's data, or within
    the project's JSBSim root; the path as it is where it lies in neither (a user's own folder)."""
    from harness.sim.paths import JSBSIM_ROOT
    root = Path(jsbsim.get_default_root_dir()) if from_package else JSBSIM_ROOT
    try:
        inside = Path(path).resolve().relative_to(root.resolve()).as_posix()
    except ValueError:
        return str(path)
    return f"jsbsim package: {inside}" if from_package else inside


def _sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def residuals_table(f: Fit, flown: np.ndarray) -> pd.DataFrame:
    """Per cell of the row: the chart's and the flown distances [m], their errors [%], the lift-off speed [kt]."""
    row = f.row
    table = pd.DataFrame({
        "pressure_altitude_ft": row.pressure_altitude_m / units.FT_M, "oat_c": row.oat_c,
        "weight_lb": row.mass_kg / units.LB_KG,
        "chart_ground_roll_m": row.ground_roll_m, "ground_roll_m": flown[:, 0],
        "ground_roll_error_pct": 100.0 * (flown[:, 0] / row.ground_roll_m - 1.0),
        "chart_total_50ft_m": row.total_50ft_m, "total_50ft_m": flown[:, 1],
        "total_error_pct": 100.0 * (flown[:, 1] / row.total_50ft_m - 1.0),
        "liftoff_kcas": flown[:, 2]})
    if row.liftoff_cas_mps is not None:
        table["chart_liftoff_kcas"] = row.liftoff_cas_mps / units.KT_MPS
        table["liftoff_error_kt"] = flown[:, 2] - row.liftoff_cas_mps / units.KT_MPS
    return table


def record(f: Fit, result: Any, flown: np.ndarray, base: str, base_file: Path, from_package: bool,
           command: str, v_stall_mps: float) -> dict[str, Any]:
    """The calibration record: what was fitted on what, and what it gives on the row."""
    cal = f.constants(result.x)
    chart = f.row.chart
    return {
        "aircraft": f.name,
        "created": date.today().isoformat(),
        "command": command,
        "base": {"name": base, "file": _portable(base_file, from_package), "sha256": _sha256(base_file),
                 "from": "the jsbsim package" if from_package else "the project", "jsbsim_version": jsbsim.__version__},
        "constants": {"ct_factor": cal.ct_factor, "v_rotate_cas_mps": cal.v_rotate_cas_mps,
                      "v_rotate_kcas": cal.v_rotate_cas_mps / units.KT_MPS, "v_rotate_mass_kg": cal.v_rotate_mass_kg,
                      "rotate_rate_degps": cal.rotate_rate_degps, "theta_rotate_deg": cal.theta_rotate_deg},
        "fitted": ["ct_factor", "v_rotate_cas_mps",
                   "theta_rotate_deg" if f.pilot == "generic" else "rotate_rate_degps"],
        "what_they_are": {
            "ct_factor": "k_T: the propellers' installed over isolated thrust, their `<ct_factor>`",
            "v_rotate_cas_mps": "v_R at v_rotate_mass_kg: where the pilot starts raising the nose; at another mass "
                                "it keeps its fraction of the manual's lift-off speed",
            "rotate_rate_degps": "q_R: the pilot's commanded pitch rate in the rotation"
                                 + (" (not fitted: its neutral value; theta_R is the generic pilot's third constant)"
                                    if f.pilot == "generic" else ""),
            "theta_rotate_deg": ("theta_R: the generic pilot's commanded rotation attitude, which sets its lift-off "
                                 "speed; at another mass it moves with the lift curve's attitude at the manual's "
                                 "lift-off speed there (technique_by_weight)")
                                if f.pilot == "generic" else "not a constant of the project's pilot"},
        "row": {"file": str(chart.path), "sha256": _sha256(chart.path),
                "sources": sorted(set(chart.cells["source"])), "liftoff_speed": f.row.how_liftoff,
                "cells": json.loads(chart.cells.drop(columns=["source"]).to_json(orient="records"))},
        "fit": {"method": "minimax (Chebyshev) of the row's errors in units of their tolerances, Nelder-Mead "
                          "restarted from its best point until a restart gains less than fatol",
                "tolerances": {"ground_roll": TOLERANCE_GROUND, "total_50ft": TOLERANCE_TOTAL,
                               "liftoff_kt": TOLERANCE_LIFTOFF_KT if f.row.liftoff_cas_mps is not None else None},
                "start": [float(v) for v in f.history[0][0]], "bounds": [list(b) for b in f.bounds()],
                "first_steps": list(STEPS_BY_PILOT[f.pilot]), "xatol": XATOL, "fatol": FATOL,
                "evaluations": len(f.history), "restarts": int(result.get("restarts", 0)),
                "worst": float(result.fun), "converged": bool(result.success),
                "within_tolerances": bool(result.fun <= 1.0)},
        "model_stall_kcas": v_stall_mps / units.KT_MPS,
        "residuals": json.loads(residuals_table(f, flown).to_json(orient="records")),
    }


def _code(text: str) -> str:
    """An XML element's name in a README's text as code (`<ct_factor>`), which markdown's HTML would drop."""
    return re.sub(r"(?<!`)<(\w+)>(?!`)", r"`<\1>`", text)


def readme_text(rec: Mapping[str, Any]) -> str:
    """The folder's README, generated from its record (no number typed by hand)."""
    c, fitted = rec["constants"], rec["fit"]
    res = pd.DataFrame(rec["residuals"])
    lines = [f"# {rec['aircraft']}: {rec['base']['name']} calibrated on one row of its manual's take-off chart"
             + (" and its climb table" if rec.get("climb") else ""),
             "",
             f"Written by `{rec['command']}` on {rec['created']} (`harness.studies.calibrate`); regenerate it the same "
             "way rather than editing it. The folder holds no JSBSim file: the session loads "
             f"{rec['base']['from']}'s `{rec['base']['name']}` ({Path(rec['base']['file']).name}, sha256 "
             f"{rec['base']['sha256'][:12]}, JSBSim {rec['base']['jsbsim_version']}) and applies the constants of "
             f"`{RECORD_NAME}` on top of it (`harness.sim.model.calibration`).",
             "",
             "| constant | value | what it stands for |", "|---|---|---|",
             f"| k_T | {c['ct_factor']:.4f} | {_code(rec['what_they_are']['ct_factor'])} |",
             f"| v_R | {c['v_rotate_kcas']:.2f} kt CAS at {c['v_rotate_mass_kg'] / units.LB_KG:.0f} lb | "
             f"{rec['what_they_are']['v_rotate_cas_mps']} |",
             f"| q_R | {c['rotate_rate_degps']:.2f} deg/s | {rec['what_they_are']['rotate_rate_degps']} |",
             *([f"| theta_R | {c['theta_rotate_deg']:.2f} deg | {rec['what_they_are']['theta_rotate_deg']} |"]
               if c.get("theta_rotate_deg") is not None else []),
             *([f"| y | {c['leaned_gain']:+.4f} | {rec['what_they_are']['leaned_gain']} (fitted on the climb table "
                "alone, its section below) |"] if c.get("leaned_gain") is not None else []),
             "",
             f"Fitted on `{rec['row']['file']}` alone ({'; '.join(rec['row']['sources'])}); lift-off speed: "
             f"{rec['row']['liftoff_speed']}. {fitted['method']}, {fitted['evaluations']} evaluations; the worst "
             f"error is {fitted['worst']:.3f} of its tolerance"
             + ("" if fitted["within_tolerances"] else ": the fit misses a tolerance with these three constants")
             + f". The model's stall speed at the row's weight and take-off flaps, measured on it: "
             f"{rec['model_stall_kcas']:.1f} kt CAS."
             + "".join(f" Derived, not fitted: {v}." for v in rec.get("derived", {}).values()),
             "",
             "| OAT [C] | ground roll [m] (chart) | error | total over 50 ft [m] (chart) | error | lift-off [kt CAS] |",
             "|---|---|---|---|---|---|"]
    for _, r in res.iterrows():
        lines.append(f"| {r.oat_c:g} | {r.ground_roll_m:.1f} ({r.chart_ground_roll_m:.1f}) | "
                     f"{r.ground_roll_error_pct:+.2f} % | {r.total_50ft_m:.1f} ({r.chart_total_50ft_m:.1f}) | "
                     f"{r.total_error_pct:+.2f} % | {r.liftoff_kcas:.1f}"
                     + (f" ({r.chart_liftoff_kcas:.1f})" if "chart_liftoff_kcas" in r else "") + " |")
    if rec.get("climb"):
        lines += ["", *climb_lines(rec["climb"])]
    from harness.studies.engine_audit import audit_lines
    lines += ["", *audit_lines(dict(rec)),
              "The chart's other rows and sheets were not used: `harness validate` flies them as evidence."]
    return "\n".join(lines) + "\n"


def climb_lines(climb: Mapping[str, Any]) -> list[str]:
    """The README's climb-table section: y, how it was fitted, and every row as flown with it."""
    files = ", ".join(f"`{t['file']}`" for t in climb["tables"])
    lines = ["## The climb table: the leaned gain y", "",
             f"y {climb['leaned_gain']:+.4f} fitted on the rows of {files} flown leaned (their climb starts above "
             f"{climb['lean_above_ft']:.0f} ft): {climb['method']}, {climb['evaluations']} evaluations; those rows "
             f"within {climb['worst_fitted_pct']:.1f} %."
             + (f" The rows flown full rich are not fitted: {climb['not_fitted']}; within "
                f"{climb['worst_not_fitted_pct']:.1f} %." if climb.get("worst_not_fitted_pct") is not None else ""),
             "",
             "| pressure altitude [ft] | OAT [C] | weight [lb] | table [ft/min] | JSBSim [ft/min] | error | fitted |",
             "|---|---|---|---|---|---|---|"]
    for r in climb["rows"]:
        lines.append(f"| {r['pressure_altitude_ft']:g} | {r['oat_c']:g} | {r['weight_lb']:g} | "
                     f"{r['table_roc_fpm']:.0f} | {r['jsbsim_roc_fpm']:.0f} | {r['roc_error_pct']:+.1f} % | "
                     f"{'yes' if r['fitted'] else 'no'} |")
    return lines


def write_folder(target: Path, profile: Mapping[str, Mapping[str, Any]], rec: Mapping[str, Any],
                 replace: bool = False) -> None:
    """``target/`` with takeoff.toml, calibration.json and README.md, all or nothing (a sibling renamed into place)."""
    target = Path(target)
    if target.exists() and not replace:
        raise ValueError(f"--name: {target} exists (give --replace to write the calibration over it)")
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}-", dir=target.parent))
    from harness.io.output import DIR_MODE
    staging.chmod(DIR_MODE)
    try:
        header = (f"{rec['aircraft']}: {rec['base']['from']}'s {rec['base']['name']} with a calibration on top "
                  f"(written by harness calibrate; {RECORD_NAME}).\nThe base's profile, the manual's technique by "
                  f"weight and the record of the constants; `harness profile {rec['aircraft']}` prints it resolved.")
        (staging / PROFILE_NAME).write_text(toml_text(profile, header))
        (staging / RECORD_NAME).write_text(json.dumps(rec, indent=1, allow_nan=False) + "\n")
        (staging / "README.md").write_text(readme_text(rec))
        old = None
        if target.exists():
            old = target.with_name(f".{target.name}-old")
            shutil.rmtree(old, ignore_errors=True)
            os.replace(target, old)
        os.replace(staging, target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def trial_folder(root: Path, name: str, profile: Mapping[str, Mapping[str, Any]]) -> Path:
    """A folder ``root/name`` with the profile but no record, so that the fit's trial constants are flown."""
    folder = Path(root) / name
    folder.mkdir(parents=True)
    trial = {k: v for k, v in profile.items() if k != "calibration"}
    (folder / PROFILE_NAME).write_text(toml_text(trial, "a calibration's trial folder (harness calibrate)"))
    return folder


def resolved(name: str, aircraft_root: Path) -> tuple[Technique, Any]:
    """The trial folder's technique and profile as a session resolves them."""
    profile = get_profile(name, aircraft_root)
    t = profile.technique
    if not isinstance(t, Technique):
        from harness.sim.model.technique import TECHNIQUES
        if isinstance(t, str):
            return TECHNIQUES[t](), profile
        raise ValueError(f"{name}: calibrate needs the manual's speeds ([technique] of its profile)")
    return t, profile
