"""The record of a calibration (``calibration.json``) and the README generated from it.

The record says what was fitted on what and what it gives: the constants, the row's residuals, the row and
its sources, the base model, its file's hash and JSBSim's version, and the fit's settings
(``harness.studies.calibrate``). The folder's README is generated from the record alone, no number typed
by hand.
"""
from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Mapping
from datetime import date
from pathlib import Path
from typing import Any

import jsbsim
import numpy as np
import pandas as pd

from harness.sim import units
from harness.studies.calibrate import (
    FATOL,
    STEPS_BY_PILOT,
    TOLERANCE_GROUND,
    TOLERANCE_LIFTOFF_KT,
    TOLERANCE_TOTAL,
    XATOL,
    Fit,
)

RECORD_NAME = "calibration.json"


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
