"""An aircraft against its manual's climb table: the steady rate of climb, row by row.

Evidence beside the take-off chart (``harness validate --climb``): a calibration fitted on the take-off
chart's ground roll and total says nothing of the aeroplane's excess power in the climb, which the climb
table gives at the manual's climb speed (c172s's climb against the 172S table). Each row is flown as a
climb started in the air below the row's altitude at the row's speed (KIAS through the profile's airspeed
calibration at the row's flaps), flaps as the row says, at the row's weight, pressure altitude and OAT; the
rate of climb is ``harness.sim.record.climb.measure_climb_from_air``'s, in a band of 500 ft around the row's
altitude, so that a row at an altitude where the aircraft could not take off (or only after a run-up that a
runway there would need) is flown too. The table's rate is taken at the mean height flown where the table
has other altitudes at the same weight, flaps and offset from ISA (a rate of climb lapses about 40 ft/min
per 1000 ft), else as printed, with a note. The rate is the geometric one, dh/dt of the height above the
runway: whether a manual prints that or the rate of pressure altitude (a vertical speed indicator's, T_std/T
of it) is not stated in the tables here, and the two differ by up to 20 % at the table's coldest and
hottest cells.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic.atmosphere import isa_temperature_c
from harness.io.manual_chart import ChartError, read_climb_table
from harness.runner.batch import executor_for
from harness.runner.executor import CASE_TIMEOUT_S, Outcome
from harness.sim import units
from harness.sim.model.technique import Technique
from harness.sim.record.climb import measure_climb_from_air

if TYPE_CHECKING:
    from harness.sim.flight.session import Session

FPM = 60.0 / units.FT_M
#: the rows of validate_climb.csv, in order
CSV_COLUMNS = ("weight_lb", "pressure_altitude_ft", "oat_c", "flaps_deg", "climb_kias", "climb_kcas",
               "measured_at_ft", "table_roc_fpm", "jsbsim_roc_fpm", "roc_error_pct", "table", "source", "status",
               "note")


def read_tables(paths: Iterable[str | Path]) -> pd.DataFrame:
    """The rows of every climb table in ``paths`` (``read_climb_table``'s SI columns, one frame), each with its
    file (``table``), its speeds' unit (``speed_unit``), its weight [lb] and altitude [ft] as the manual prints
    them; ``ChartError`` (one line) for a file refused or a row given twice."""
    frames = []
    for path in paths:
        table = read_climb_table(path)
        frames.append(table.cells.assign(table=str(path), speed_unit=table.given_units["climb_speed"]))
    if not frames:
        raise ChartError("--climb: give at least one climb table")
    rows = pd.concat(frames, ignore_index=True)
    rows["weight_lb"] = np.round(rows["mass_kg"] / units.LB_KG, 3)
    rows["pressure_altitude_ft"] = np.round(rows["pressure_altitude_m"] / units.FT_M, 3)
    twice = rows.duplicated(["weight_lb", "pressure_altitude_ft", "oat_c", "flaps_deg"], keep=False)
    if twice.any():
        r = rows[twice].iloc[0]
        raise ChartError(f"{r['table']}: the row at {r['weight_lb']:g} lb, {r['pressure_altitude_ft']:g} ft, "
                         f"{r['oat_c']:g} C, flaps {r['flaps_deg']:g} is given twice")
    return rows


def flap_command(flaps_deg: float, technique: Technique | None, take_off_cmd_norm: float, table: str) -> float:
    """The flap command [0..1] of a row's flaps: 0 for flaps up, the profile's take-off command at its
    take-off flaps; ``ChartError`` for any other setting (the profile knows no other)."""
    if flaps_deg == 0.0:
        return 0.0
    if technique is not None and abs(flaps_deg - technique.flaps_deg) < 0.5:
        return float(take_off_cmd_norm)
    known = f"{technique.flaps_deg:g} deg (take-off) and 0" if technique is not None else "0"
    raise ChartError(f"{table}: flaps_deg: {flaps_deg:g} deg: the profile's flap command is known for {known} only")


def climb_speed_kcas(row: Any, technique: Technique | None) -> tuple[float, str]:
    """A row's climb speed [kt CAS] and a note: a KIAS through the profile's manual's calibration at the
    row's flaps (``validate.chart_kcas``)."""
    from harness.reconcile.validate import chart_kcas
    return chart_kcas(row.climb_speed_mps / units.KT_MPS, row.speed_unit, technique, float(row.flaps_deg))


def _climb(session: Session, payload: tuple[float, float, float, float, float]) -> dict[str, Any]:
    pressure_altitude_m, oat_c, v_cas_mps, mass_kg, flap_cmd_norm = payload
    return measure_climb_from_air(session, pressure_altitude_m, oat_c, v_cas_mps, mass_kg=mass_kg,
                                  flap_cmd_norm=flap_cmd_norm)


Payload = tuple[float, float, float, float, float]


def payloads(aircraft: str, rows: pd.DataFrame, technique: Technique | None,
             aircraft_root: str | Path | None = None) -> tuple[list[Payload], list[str]]:
    """What each row flies (altitude [m], OAT [C], speed [m/s CAS], mass [kg], flap command) and its
    speed's note, with the profile's ``technique`` (``validate.profile_technique``); ``ChartError`` for flaps
    the profile cannot set."""
    from harness.sim.model.aircraft import get_profile
    take_off_cmd = get_profile(aircraft, aircraft_root).flap_cmd_norm
    out, notes = [], []
    for r in rows.itertuples():
        flaps = flap_command(float(r.flaps_deg), technique, take_off_cmd, r.table)
        kcas, note = climb_speed_kcas(r, technique)
        out.append((float(r.pressure_altitude_m), float(r.oat_c), kcas * units.KT_MPS, float(r.mass_kg), flaps))
        notes.append(note)
    return out, notes


def fly(aircraft: str, rows: pd.DataFrame, flown: Sequence[Payload],
        notes: Sequence[str], processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
        aircraft_root: str | Path | None = None) -> pd.DataFrame:
    """Every row of ``rows`` (``read_tables``) flown as ``payloads`` gave it; ``CSV_COLUMNS`` per row, a failed
    one with its reason."""
    executor = executor_for(aircraft, len(flown), _climb, processes, aircraft_root=aircraft_root,
                            case_timeout_s=case_timeout_s)
    try:
        outcomes = executor.map(list(flown))
    finally:
        executor.close()
    return table_rows(rows, flown, outcomes, notes)


def table_rate_at(rows: pd.DataFrame, row: Any, at_ft: float) -> tuple[float, str]:
    """The table's rate of climb [m/s] at ``at_ft``: interpolated along the table's altitudes at the row's
    weight, flaps and ISA offset where it has more than one, else the row's own (said)."""
    offset = float(row.oat_c - isa_temperature_c(row.pressure_altitude_m))
    same = rows[(rows["weight_lb"] == row.weight_lb) & (rows["flaps_deg"] == row.flaps_deg)]
    same = same[np.abs(same["oat_c"] - isa_temperature_c(same["pressure_altitude_m"].to_numpy()) - offset) < 0.5]
    same = same.sort_values("pressure_altitude_ft")
    if len(same) > 1:
        rate = float(np.interp(at_ft, same["pressure_altitude_ft"], same["rate_of_climb_mps"]))
        return rate, ""
    return float(row.rate_of_climb_mps), (f"the table's rate at {row.pressure_altitude_ft:g} ft, measured "
                                          f"{at_ft - row.pressure_altitude_ft:.0f} ft above it")


def table_rows(rows: pd.DataFrame, flown: Sequence[tuple[float, ...]], outcomes: Sequence[Outcome],
               notes: Sequence[str]) -> pd.DataFrame:
    """``CSV_COLUMNS`` per row of the table: the table's rate and JSBSim's [ft/min], the error [%]."""
    out = []
    for r, payload, outcome, note in zip(rows.itertuples(), flown, outcomes, notes, strict=True):
        base = {"weight_lb": r.weight_lb, "pressure_altitude_ft": r.pressure_altitude_ft, "oat_c": r.oat_c,
                "flaps_deg": r.flaps_deg, "climb_kias": r.climb_speed_mps / units.KT_MPS if r.speed_unit == "kias"
                else np.nan, "climb_kcas": payload[2] / units.KT_MPS, "table": r.table, "source": r.source}
        if not outcome.ok:
            out.append({**base, "measured_at_ft": np.nan, "table_roc_fpm": r.rate_of_climb_mps * FPM,
                        "jsbsim_roc_fpm": np.nan, "roc_error_pct": np.nan, "status": "failed",
                        "note": str(outcome.error)})
            continue
        m = outcome.value
        at_ft = r.pressure_altitude_ft + m["h_mean_m"] / units.FT_M
        table_rate, at_note = table_rate_at(rows, r, at_ft)
        out.append({**base, "measured_at_ft": at_ft, "table_roc_fpm": table_rate * FPM,
                    "jsbsim_roc_fpm": m["roc_mps"] * FPM, "roc_error_pct": 100.0 * (m["roc_mps"] / table_rate - 1.0),
                    "status": "ok", "note": "; ".join(n for n in (note, at_note) if n)})
    return pd.DataFrame(out, columns=list(CSV_COLUMNS))


def summary(rows: pd.DataFrame) -> dict[str, Any]:
    """Worst and mean absolute error of the rate of climb [%], and the rows that failed."""
    ok = rows[rows["status"] == "ok"]
    errors = ok["roc_error_pct"].to_numpy(dtype=float)
    worst = float(errors[np.argmax(np.abs(errors))]) if len(errors) else None
    return {"rows": len(rows), "flown": len(ok), "worst_pct": worst,
            "mean_abs_pct": float(np.mean(np.abs(errors))) if len(errors) else None,
            "failed": rows[rows["status"] != "ok"][["weight_lb", "pressure_altitude_ft", "oat_c", "table",
                                                     "note"]].to_dict(orient="records")}


def page_text(rows: pd.DataFrame) -> str:
    """The rows as the manual prints its climb table, with JSBSim's rate and the error beside the table's."""
    lines = ["climb: weight [lb], pressure altitude [ft], OAT [C], flaps, speed, table and JSBSim [ft/min], error"]
    for r in rows.itertuples():
        speed = f"{r.climb_kias:g} KIAS" if np.isfinite(r.climb_kias) else f"{r.climb_kcas:.1f} KCAS"
        got = (f"{r.jsbsim_roc_fpm:6.0f} {r.roc_error_pct:+6.1f} %" if r.status == "ok" else "failed")
        lines.append(f"  {r.weight_lb:6g} {r.pressure_altitude_ft:6g} {r.oat_c:4g}  flaps {r.flaps_deg:g}  {speed}: "
                     f"{r.table_roc_fpm:5.0f} {got}")
    return "\n".join(lines) + "\n"
