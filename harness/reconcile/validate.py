"""An aircraft against a flight manual's take-off chart, cell by cell: ``harness validate`` and the report's
sheet section are built from this module.

Each cell of a chart (``harness.io.manual_chart``: pressure altitude, OAT, weight, ground roll, total over
50 ft, perhaps the technique's speeds and flaps, a source per row) is one take-off: concrete, no wind, at the
cell's pressure altitude, OAT and weight, the aircraft flying its own profile's technique and flaps. A chart's
speeds are compared with the profile's, never flown instead of them, and a lift-off speed below the model's
stall speed is refused (``check_speeds``). ``cell_rows`` puts JSBSim's lift-off and 50 ft distances beside
the chart's ground roll and total; ``harness.presentation.chart_page`` shapes the errors as the manual's page.

Validation measures; it does not judge: there is no tolerance here (the tests and docs/accuracy.md judge).
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic import registry
from analytic.aero import stall_speed_mps
from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3, density_altitude_m, density_kgm3, tas_from_cas_mps
from analytic.energy import energy_height_gain_m, mean_specific_excess_power_mps
from harness.io.manual_chart import ChartError, read_chart
from harness.reconcile import matrix
from harness.reconcile.chart_cells import QUANTITIES, chart_pages
from harness.reconcile.matrix import Case, CaseResult, run_matrix
from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim import units
from harness.sim.model.aircraft import get_profile
from harness.sim.model.technique import TECHNIQUES, Technique, kias_to_kcas

if TYPE_CHECKING:
    from harness.runner.worker import Flight

#: a chart is for no wind: nothing to count
REGULATORY_WIND = False
#: a chart's speed further than this from the profile's is named in the cell's note [kt]
SPEED_NOTE_KT = 1.0
#: a chart's flaps further than this from the profile's are named in the cell's note [deg]
FLAPS_NOTE_DEG = 0.5
#: validate.csv's columns, in order (the rows carry the SI position of each cell besides)
CSV_COLUMNS = ("weight_lb", "pressure_altitude_ft", "oat_c", "chart_ground_roll_m", "chart_total_m",
               "jsbsim_ground_roll_m", "jsbsim_total_m", "ground_roll_error_pct", "total_error_pct",
               "t_liftoff_s", "t_50ft_s", "liftoff_kcas", "chart_air_fpm", "jsbsim_air_fpm", "chart", "source",
               "status", "note")


#: the size guard of harness validate: more chart cells and climb rows than any flight manual prints (the 172S
#: take-off sheets hold 130 cells) are refused unless asked for knowingly (--large)
MAX_CELLS = 5000


def read_charts(paths: Iterable[str | Path]) -> pd.DataFrame:
    """The cells of every chart in ``paths`` in SI (``read_chart``'s columns), one frame.

    Each cell keeps its file (``chart``), its CSV line (``line``), the unit its speeds were given in
    (``speeds_unit``: "kias", "kcas" or "" where the chart gives none) and its weight [lb] and pressure
    altitude [ft] as a manual prints them. Raises ``ChartError`` (one line) for a file ``read_chart``
    refuses and for a cell given twice, in one file or across files.
    """
    frames = []
    for path in paths:
        chart = read_chart(path)
        frames.append(chart.cells.assign(chart=str(path), line=np.arange(len(chart.cells)) + 2,
                                         speeds_unit=chart.given_units.get("liftoff", "")))
    if not frames:
        raise ChartError("--chart: give at least one chart file")
    cells = pd.concat(frames, ignore_index=True)
    for column in ("liftoff_mps", "at_50ft_mps", "flaps_deg"):
        if column not in cells:
            cells[column] = np.nan
    # in the manual's units, rounded: a cell is the same cell however its file gave the unit
    cells["weight_lb"] = np.round(cells["mass_kg"] / units.LB_KG, 3)
    cells["pressure_altitude_ft"] = np.round(cells["pressure_altitude_m"] / units.FT_M, 3)
    _refuse_twice(cells)
    return cells


def _refuse_twice(cells: pd.DataFrame) -> None:
    keys = ["weight_lb", "pressure_altitude_ft", "oat_c"]
    again_at = cells.duplicated(keys, keep="first")
    if again_at.any():
        again = cells[again_at].iloc[0]
        first = cells[(cells[keys] == again[keys]).all(axis=1)].iloc[0]
        raise ChartError(f"{again.chart}: row {again.line}: the cell {again.weight_lb:g} lb, "
                         f"{again.pressure_altitude_ft:g} ft, {again.oat_c:g} C is given twice (also "
                         f"{first.chart} row {first.line}): a chart has one number per cell")


def chart_case(aircraft: str, pressure_altitude_m: float, oat_c: float, mass_kg: float) -> Case:
    """One cell as a take-off: concrete, no wind, the cell's pressure altitude [m], OAT [C] and mass [kg].

    The same cell asked for by the report's sections (the manual's row, the sheets) and by ``harness
    validate`` is the same case, so a flight plan or the flight cache flies it once.
    """
    return Case(aircraft, "concrete", 0.0, extra=(("mass_kg", float(mass_kg)), ("oat_c", float(oat_c)),
                                                  ("pressure_altitude_m", float(pressure_altitude_m))))


def cell_cases(aircraft: str, cells: pd.DataFrame) -> list[Case]:
    """``chart_case`` of every cell, in the cells' order."""
    return [chart_case(aircraft, c.pressure_altitude_m, c.oat_c, c.mass_kg) for c in cells.itertuples()]


def flights(aircraft: str, cells: pd.DataFrame, aircraft_root: str | Path | None = None) -> list[Flight]:
    """What ``fly`` flies, for a flight plan (``harness.runner.flightplan``)."""
    return matrix.flights(cell_cases(aircraft, cells), REGULATORY_WIND, aircraft_root)


def fly(aircraft: str, cells: pd.DataFrame, processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
        aircraft_root: str | Path | None = None) -> list[CaseResult]:
    """Every cell flown (JSBSim's events only, no hand methods), a ``CaseResult`` each, in the cells' order.

    Inside a flight plan (the report's, or ``harness validate``'s with the flight cache) the cells come
    from it; a cell that fails keeps its error and the rest go on.
    """
    return run_matrix(cell_cases(aircraft, cells), processes=processes, regulatory_wind=REGULATORY_WIND,
                      case_timeout_s=case_timeout_s, aircraft_root=aircraft_root, reconcile=None)


# -- the chart's speeds against the model's -----------------------------------------------------------------
def profile_technique(aircraft: str, aircraft_root: str | Path | None = None) -> Technique | None:
    """The technique ``aircraft``'s profile flies (its speeds by weight, its flaps), or None where it gives
    none (a model that carries its own rotation speed, as c172_roll does). Stall ratios are resolved on the
    loaded model (``Session``), a manual's technique by name without loading anything."""
    technique = get_profile(aircraft, aircraft_root).technique
    if isinstance(technique, str):
        return TECHNIQUES[technique]()
    if technique is None or isinstance(technique, Technique):
        return technique
    from harness.sim.flight.session import Session
    with Session(aircraft, aircraft_root=aircraft_root) as session:
        return session.technique if isinstance(session.technique, Technique) else None


def chart_kcas(speed_kt: float, unit: str, technique: Technique | None, flaps_deg: float) -> tuple[float, str]:
    """A chart's speed [kt] as KCAS, and how: a KIAS goes through the profile's manual's airspeed calibration
    (``reference/airspeed_calibration.csv``) where it has one at these flaps, else it is taken as KCAS (said)."""
    if unit != "kias":
        return float(speed_kt), ""
    manual = technique.manual if technique is not None else ""
    try:
        return float(kias_to_kcas(speed_kt, manual, flaps_deg)), ""
    except ValueError:
        return float(speed_kt), f"{speed_kt:g} KIAS taken as KCAS (no {manual or 'manual'} airspeed calibration " \
                                f"at flaps {flaps_deg:g} deg for it in reference/airspeed_calibration.csv)"


def _chart_flaps(cell: Any, technique: Technique | None) -> float:
    if np.isfinite(cell.flaps_deg):
        return float(cell.flaps_deg)
    return technique.flaps_deg if technique is not None else 0.0


def speed_note(cell: Any, technique: Technique | None) -> str:
    """Where the chart's speeds (or flaps) differ from the profile's technique at the cell's mass, by more than
    ``SPEED_NOTE_KT`` (``FLAPS_NOTE_DEG``): what the chart says and what the aircraft flies; else ""."""
    if not np.isfinite(cell.liftoff_mps):
        return ""
    if technique is None:
        return "its profile gives no manual's technique: it flies its model's own speeds, not the chart's"
    flaps = _chart_flaps(cell, technique)
    unit = str(cell.speeds_unit).upper()
    parts = []
    for what, chart_mps, flown_mps in (("lift-off", cell.liftoff_mps, technique.liftoff_at(cell.mass_kg)),
                                       ("50 ft", cell.at_50ft_mps, technique.screen_at(cell.mass_kg))):
        kt = chart_mps / units.KT_MPS
        kcas, how = chart_kcas(kt, cell.speeds_unit, technique, flaps)
        if abs(kcas - flown_mps / units.KT_MPS) > SPEED_NOTE_KT:
            parts.append(f"the chart's {what} speed {kt:.4g} {unit} ({kcas:.1f} KCAS{'; ' + how if how else ''}) "
                         f"against its profile's {flown_mps / units.KT_MPS:.1f} KCAS")
    if np.isfinite(cell.flaps_deg) and abs(cell.flaps_deg - technique.flaps_deg) > FLAPS_NOTE_DEG:
        parts.append(f"the chart's flaps {cell.flaps_deg:g} deg against its profile's {technique.flaps_deg:g} deg")
    return "; ".join(parts) + " (the aircraft flies its profile's technique)" if parts else ""


def model_stall(aircraft: str, aircraft_root: str | Path | None = None) -> tuple[float, float, float]:
    """``(C_L,max, the flaps it was measured at [deg], the wing area [m^2])`` of the model, for Eq. (14)'s stall
    speed: C_L,max measured in the air at its profile's take-off flaps, elevator neutral
    (``harness.sim.flight.probe.measure_cl_max``); ValueError where it cannot be measured."""
    from harness.sim.flight.session import Session
    with Session(aircraft, aircraft_root=aircraft_root) as session:
        cl_max, _, flaps_deg = session.measure_cl_max()
        return float(cl_max), float(flaps_deg), float(session.model.wing_area_m2)


def check_speeds(aircraft: str, cells: pd.DataFrame, technique: Technique | None,
                 aircraft_root: str | Path | None = None) -> str:
    """Refuse a cell whose lift-off speed lies below the model's stall speed at its weight (ValueError, one line).

    The stall speed is Eq. (14)'s, v_S = sqrt(2 m g / (rho_0 S C_L,max)) as a calibrated airspeed, with the
    C_L,max measured on the model at its profile's take-off flaps (``harness.sim.flight.probe.measure_cl_max``: in
    the air, elevator neutral). Returns how the check went, for the record: "" where the chart gives no
    speeds, or why it could not be made (a model whose C_L,max cannot be measured).
    """
    given = cells[np.isfinite(cells["liftoff_mps"].to_numpy(dtype=float))]
    if given.empty:
        return ""
    try:
        cl_max, flaps_deg, wing_area_m2 = model_stall(aircraft, aircraft_root)
    except ValueError as exc:
        return f"the lift-off speeds were not checked against the stall speed: {exc}"
    for cell in given.itertuples():
        flaps = _chart_flaps(cell, technique)
        kcas, _ = chart_kcas(cell.liftoff_mps / units.KT_MPS, cell.speeds_unit, technique, flaps)
        v_s_kcas = float(stall_speed_mps(cell.mass_kg, wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2)) / units.KT_MPS
        if kcas < v_s_kcas:
            column = f"liftoff_{cell.speeds_unit}"
            raise ValueError(f"{cell.chart}: row {cell.line}: {column}: {cell.liftoff_mps / units.KT_MPS:.4g} "
                             f"{str(cell.speeds_unit).upper()} "
                             f"({kcas:.1f} KCAS) is below {aircraft}'s stall speed {v_s_kcas:.1f} KCAS at "
                             f"{cell.weight_lb:g} lb, flaps {flaps_deg:g} deg (C_L,max {cl_max:.3f} measured on "
                             "the model): no take-off lifts off below its stall speed")
    return (f"every lift-off speed at or above the stall speed (C_L,max {cl_max:.3f} at flaps {flaps_deg:g} deg, "
            "measured on the model)")


# -- the rows ------------------------------------------------------------------------------------------------
def _event(result: CaseResult, name: str, key: str) -> float:
    ev = result.run.events.get(name) if result.ok and result.run is not None else None
    return float(ev[key]) if ev else np.nan


def _liftoff_kcas(result: CaseResult) -> float:
    """The calibrated airspeed at lift-off [kt], from the run's time history at the lift-off's time."""
    t = _event(result, "liftoff", "t_s")
    if not np.isfinite(t):
        return np.nan
    th = result.flown.timehistory
    return float(np.interp(t, th["t_s"].to_numpy(), th["vcas_mps"].to_numpy())) / units.KT_MPS


#: ft/min per m/s
FPM = 60.0 / units.FT_M


def chart_air_excess_power_mps(cell: Any, technique: Technique | None) -> float:
    """The mean specific excess power [m/s] that the chart's air distance (total minus ground roll) asks from
    lift-off to 50 ft, at the chart's speeds (or, where it prints none, the profile's technique at the cell's
    mass) as true airspeeds in the cell's air (``analytic.energy.mean_specific_excess_power_mps``); NaN
    where neither gives speeds."""
    if np.isfinite(cell.liftoff_mps):
        flaps = _chart_flaps(cell, technique)
        v1_cas, v2_cas = (chart_kcas(v / units.KT_MPS, cell.speeds_unit, technique, flaps)[0] * units.KT_MPS
                          for v in (cell.liftoff_mps, cell.at_50ft_mps))
    elif technique is not None:
        v1_cas, v2_cas = technique.liftoff_at(cell.mass_kg), technique.screen_at(cell.mass_kg)
    else:
        return float("nan")
    rho = density_kgm3(cell.pressure_altitude_m, cell.oat_c)
    return float(mean_specific_excess_power_mps(cell.total_50ft_m - cell.ground_roll_m,
                                                tas_from_cas_mps(v1_cas, rho), tas_from_cas_mps(v2_cas, rho)))


def run_air_excess_power_mps(result: CaseResult) -> float:
    """The mean specific excess power [m/s] of a run's air segment: its energy height gained from lift-off to
    50 ft (``analytic.energy.energy_height_gain_m``, true airspeeds) over the time it took; NaN without one."""
    t1, t2 = _event(result, "liftoff", "t_s"), _event(result, "screen_50ft", "t_s")
    if not (np.isfinite(t1) and np.isfinite(t2)) or t2 <= t1:
        return float("nan")
    th = result.flown.timehistory
    t, v = th["t_s"].to_numpy(), th["vtas_mps"].to_numpy()
    h = th["h_agl_m"].to_numpy()
    gain = float(energy_height_gain_m(np.interp(t1, t, v), np.interp(t2, t, v),
                                      screen_height_m=np.interp(t2, t, h) - np.interp(t1, t, h)))
    return gain / (t2 - t1)


def hand_columns() -> tuple[str, ...]:
    """validate.csv's hand-method columns: each registered method's ground roll with the run's own thrust, aero
    and friction (b) to the run's v_LOF [m], and its error against the chart's ground roll [%]."""
    return tuple(c for m in registry.judged_ids() for c in (f"{m}_b_ground_roll_m", f"{m}_b_ground_roll_error_pct"))


def csv_columns() -> tuple[str, ...]:
    """validate.csv's columns, in order: ``CSV_COLUMNS``, then ``hand_columns``."""
    return CSV_COLUMNS + hand_columns()


def _hand_ground_rolls(results: Sequence[CaseResult]) -> list[dict[str, float]]:
    """Per cell, each method's (b) distance to v_LOF [m] (NaN where the run or the method gave none), all runs'
    methods at once (``compare_many``)."""
    from harness.reconcile.compare import compare_many
    out: list[dict[str, float]] = [{} for _ in results]
    flown = [(i, r.run) for i, r in enumerate(results) if r.ok and r.run is not None]
    for (i, _), got in zip(flown, compare_many([run for _, run in flown]), strict=True):
        if got.table is not None:
            b = got.table[got.table.thrust_model == "jsbsim"].set_index("method")["s_m"]
            out[i] = {m: float(s) for m, s in b.items()}
    return out


def cell_rows(cells: pd.DataFrame, results: Sequence[CaseResult], technique: Technique | None,
              hand: bool = False) -> pd.DataFrame:
    """One row per cell: the chart's distances, JSBSim's and their errors [%], the times, the lift-off CAS.

    Columns: ``CSV_COLUMNS`` and the cell's SI position (``mass_kg``, ``pressure_altitude_m``,
    ``density_altitude_m``), which ``harness.presentation.chart_page`` reads. JSBSim's ground roll is its distance
    to lift-off and its total the distance to 50 ft, both from brake release; an error is JSBSim / chart - 1.
    A cell that did not fly is ``status`` "failed" with its reason in ``note`` and no JSBSim numbers.
    The energy check (``analytic.energy``): ``chart_air_fpm``, the mean specific excess power the chart's air
    distance asks, and ``jsbsim_air_fpm``, the run's over its own air segment [ft/min], beside the manual's climb
    table (``harness validate --climb``) they say whether the air distance is the aeroplane's or the technique's.
    ``hand``: the ``hand_columns`` too, every registered hand method (b) against the chart's ground roll (the
    methods end at the run's v_LOF, the speed its pilot rotates at, which on a calibrated model such as c172m lies
    well before its lift-off: read them against the chart as the hand methods' own answer to the ground roll).
    """
    rows = []
    hands = _hand_ground_rolls(results) if hand else None
    for k, (cell, result) in enumerate(zip(cells.itertuples(), results, strict=True)):
        ground, total = _event(result, "liftoff", "s_m"), _event(result, "screen_50ft", "s_m")
        notes = [result.error or "", speed_note(cell, technique)]
        rows.append({"weight_lb": cell.weight_lb, "pressure_altitude_ft": cell.pressure_altitude_ft,
                     "oat_c": cell.oat_c,
                     "chart_ground_roll_m": cell.ground_roll_m, "chart_total_m": cell.total_50ft_m,
                     "jsbsim_ground_roll_m": ground, "jsbsim_total_m": total,
                     "ground_roll_error_pct": 100.0 * (ground / cell.ground_roll_m - 1.0),
                     "total_error_pct": 100.0 * (total / cell.total_50ft_m - 1.0),
                     "t_liftoff_s": _event(result, "liftoff", "t_s"), "t_50ft_s": _event(result, "screen_50ft", "t_s"),
                     "liftoff_kcas": _liftoff_kcas(result),
                     "chart_air_fpm": chart_air_excess_power_mps(cell, technique) * FPM,
                     "jsbsim_air_fpm": run_air_excess_power_mps(result) * FPM if result.ok else np.nan,
                     "chart": cell.chart, "source": cell.source,
                     "status": "ok" if result.ok else "failed", "note": "; ".join(n for n in notes if n),
                     "mass_kg": cell.mass_kg, "pressure_altitude_m": cell.pressure_altitude_m,
                     "density_altitude_m": float(np.round(density_altitude_m(density_kgm3(cell.pressure_altitude_m,
                                                                                       cell.oat_c)), 1)) + 0.0})
        if hands is not None:
            for m in registry.judged_ids():
                s = hands[k].get(m, np.nan)
                rows[-1][f"{m}_b_ground_roll_m"] = s
                rows[-1][f"{m}_b_ground_roll_error_pct"] = 100.0 * (s / cell.ground_roll_m - 1.0)
    return pd.DataFrame(rows)


def _errors(values: pd.Series) -> dict[str, Any]:
    finite = values[np.isfinite(values.to_numpy(dtype=float))]
    if finite.empty:
        return {"worst_pct": None, "mean_abs_pct": None, "cells": 0}
    return {"worst_pct": float(finite.loc[finite.abs().idxmax()]), "mean_abs_pct": float(finite.abs().mean()),
            "cells": len(finite)}


def summary(rows: pd.DataFrame) -> dict[str, Any]:
    """Per quantity (``harness.presentation.chart_page.QUANTITIES``) and weight, and over every weight (``all``): the
    worst error (the largest in size, with its sign) and the mean absolute error [%], over the cells flown;
    the cells failed, each with its reason."""
    out: dict[str, Any] = {"cells": len(rows), "cells_failed": int((rows["status"] != "ok").sum())}
    for quantity in QUANTITIES:
        per = {f"{w:g} lb": _errors(part[quantity]) for w, part in rows.groupby("weight_lb", sort=True)}
        out[quantity] = {"all": _errors(rows[quantity]), **per}
    out["failed"] = [{"weight_lb": r.weight_lb, "pressure_altitude_ft": r.pressure_altitude_ft, "oat_c": r.oat_c,
                      "chart": r.chart, "reason": r.note} for r in rows[rows["status"] != "ok"].itertuples()]
    return out


def summary_line(aircraft: str, stats: Mapping[str, Any]) -> str:
    """``summary`` in one line."""
    parts = []
    for quantity, name in QUANTITIES.items():
        e = stats[quantity]["all"]
        parts.append(f"{name} worst {e['worst_pct']:+.1f} %, mean |error| {e['mean_abs_pct']:.1f} %"
                     if e["cells"] else f"{name}: no cell flew")
    return (f"{aircraft} against the chart, {stats['cells']} cells: " + "; ".join(parts)
            + f"; {stats['cells_failed']} failed")


# -- the manual's page ---------------------------------------------------------------------------------------
PRESSURE_ALTITUDE = "pressure altitude [ft]"


def page_tables(rows: pd.DataFrame) -> dict[tuple[float, str], pd.DataFrame]:
    """The errors as the manual's page, one table per (weight [lb], quantity column): a row per pressure
    altitude [ft], a column per OAT [C], each cell its error in % as text ("+2.1"; "-" where the chart
    prints the cell and it did not fly)."""
    out = {}
    for key, grid in chart_pages(rows).items():
        table = pd.DataFrame({PRESSURE_ALTITUDE: [f"{p:g}" for p in grid.index]})
        for oat in grid.columns:
            table[f"{oat:g} C"] = [f"{v:+.1f}" if np.isfinite(v) else "-" for v in grid[oat].to_numpy(dtype=float)]
        out[key] = table
    return out


def page_text(rows: pd.DataFrame) -> str:
    """``page_tables`` for a terminal: a heading per weight and quantity, the grid in fixed-width columns."""
    lines = []
    for (weight, quantity), table in page_tables(rows).items():
        lines.append(f"{weight:g} lb, {QUANTITIES[quantity]}: JSBSim against the chart [%], pressure altitude [ft] "
                     "down, OAT across")
        widths = [max(len(str(c)), *(len(v) for v in table[c])) for c in table.columns]
        lines.append("  ".join(str(c).rjust(w) for c, w in zip(table.columns, widths, strict=True)))
        lines += ["  ".join(v.rjust(w) for v, w in zip(row, widths, strict=True))
                  for row in table.itertuples(index=False)]
        lines.append("")
    return "\n".join(lines)


def panels(rows: pd.DataFrame) -> list[dict[str, Any]]:
    """The figure's panels, one per weight and quantity, in the figure's order (row per weight)."""
    return [{"weight_lb": w, "quantity": QUANTITIES[q]} for w, q in chart_pages(rows)]
