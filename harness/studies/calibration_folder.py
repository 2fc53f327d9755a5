"""The project aircraft folder ``harness calibrate`` writes, and the trial folder its fit flies.

What the command writes (``write_folder``): a project aircraft folder ``NAME/`` with ``takeoff.toml`` (the base's
profile with ``[aircraft] base``, the manual's technique by weight and ``[calibration] record``),
``calibration.json`` (the record, ``harness.studies.calibration_record``) and a ``README.md`` generated from the
record. The base's files are never copied: the session applies the constants on top of them.
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
import tomllib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from harness.io.manual_chart import ManualChart
from harness.sim import units
from harness.sim.model.aircraft import find_aircraft, profile_file
from harness.sim.model.profiles import PROFILE_NAME
from harness.studies.calibration_record import RECORD_NAME, readme_text


def _raw_profile(base: str, aircraft_root: str | Path | None) -> dict[str, Any]:
    path = profile_file(base, find_aircraft(base, aircraft_root))
    return tomllib.loads(path.read_text()) if path else {"aircraft": {"pilot": "generic"}}


#: the [technique] keys of the manual's speeds, which a folder's own speeds replace
_SPEED_KEYS = ("liftoff_kias", "liftoff_kcas", "at_50ft_kias", "at_50ft_kcas", "at_mass_lb", "at_mass_kg",
               "liftoff_of_50ft", "stall_ratios")


def _set_aircraft(a: dict[str, Any], base: str, weight_lb: float, mtow_lb: float | None,
                  temperature_correction: str | None) -> None:
    """The folder's [aircraft]: the base it is laid on, its temperature correction, its MTOW (the chart's
    heaviest weight [lb] where neither ``mtow_lb`` nor the base gives one)."""
    a["base"] = base
    if temperature_correction:
        a["temperature_correction"] = temperature_correction
    if mtow_lb is not None:
        a.pop("mtow_kg", None)
        a["mtow_lb"] = float(mtow_lb)
    elif "mtow_lb" not in a and "mtow_kg" not in a:
        a["mtow_lb"] = weight_lb


def _take_off_flaps(t: dict[str, Any], chart: ManualChart, base: str, flaps_cmd_norm: float | None) -> float:
    """The chart's take-off flaps [deg] (the base's where the chart gives none), with ``flaps_cmd_norm`` set in
    [technique]; ValueError where the base flies other flaps and no ``flaps_cmd_norm`` is given."""
    flaps = (float(chart.cells["flaps_deg"].iloc[0]) if "flaps_deg" in chart.cells
             else float(t.get("flaps_deg", 0.0)))
    if flaps_cmd_norm is not None:
        t["flaps_cmd_norm"] = float(flaps_cmd_norm)
    elif float(t.get("flaps_deg", 0.0)) != flaps:
        raise ValueError(f"--flaps-cmd-norm: the chart's flaps are {flaps:g} deg and the base {base}'s profile "
                         f"flies {float(t.get('flaps_deg', 0.0)):g} deg: give the model's fcs/flap-cmd-norm for "
                         f"{flaps:g} deg")
    return flaps


def _set_speeds_by_weight(t: dict[str, Any], speeds: pd.DataFrame) -> None:
    """[technique] flies the manual's speeds by weight (``--speeds``), heaviest first, in place of the base's."""
    for key in ("manual", *_SPEED_KEYS):
        t.pop(key, None)
    order = speeds.sort_values("weight_lb", ascending=False)
    t["liftoff_kias"] = [float(v) for v in order["liftoff_kias"]]
    t["at_50ft_kias"] = [float(v) for v in order["speed_50ft_kias"]]
    t["at_mass_lb"] = [float(v) for v in order["weight_lb"]]
    t["source"] = str(order["source"].iloc[0])


def _set_chart_speeds(t: dict[str, Any], chart: ManualChart, base: str, weight_lb: float) -> None:
    """[technique] flies the chart row's own speeds at its weight [lb]; ValueError where the chart prints none."""
    if "liftoff_mps" not in chart.cells:
        raise ValueError(f"{chart.path}: liftoff_kias: the chart gives no speeds and the base {base} names no "
                         "manual's technique: give --speeds or the chart's liftoff and at_50ft columns")
    unit = "kias" if chart.speeds_kias else "kcas"
    for key in _SPEED_KEYS:
        t.pop(key, None)
    t[f"liftoff_{unit}"] = float(chart.cells["liftoff_mps"].iloc[0] / units.KT_MPS)
    t[f"at_50ft_{unit}"] = float(chart.cells["at_50ft_mps"].iloc[0] / units.KT_MPS)
    t["at_mass_lb"] = weight_lb
    t["source"] = str(chart.cells["source"].iloc[0])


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
    weight_lb = float(chart.cells["mass_kg"].max() / units.LB_KG)
    _set_aircraft(prof.setdefault("aircraft", {}), base, weight_lb, mtow_lb, temperature_correction)
    t = prof.setdefault("technique", {})
    flaps = _take_off_flaps(t, chart, base, flaps_cmd_norm)
    if speeds is not None:
        _set_speeds_by_weight(t, speeds)
    elif "manual" not in t:
        _set_chart_speeds(t, chart, base, weight_lb)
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
