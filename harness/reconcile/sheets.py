"""Each aircraft against its own flight manual's whole take-off sheet, and the 172M sheet in energy terms.

Each aircraft flies its own charts (``CHARTS``, read by ``harness.io.manual_chart``) cell by cell, as
``harness validate`` does (``harness.reconcile.validate``): c172m every cell of the 172M chart at 2300 lb
(``reference/poh_c172m_takeoff_2300lb.csv``), c172_roll its sea-level row only (``SEA_LEVEL_ONLY``), c172p
every cell of the 172P chart at 2400 lb, flaps 10 deg (``reference/poh_c172p_takeoff_2400lb.csv``), each with
its manual's technique (``harness.sim.model.technique``). Evidence only: c172m's three constants were fitted on
the sea-level row of its sheet and nothing else; c172p is the jsbsim package's model as it is.

The energy analysis (``analytic.energy``) asks, per cell of the 172M sheet, whether the chart's
air distance (total over 50 ft minus ground roll) is consistent with the same manual's climb
table (``reference/poh_c172m_climb.csv``). The chart's air distance needs a mean specific
excess power from lift-off (52 KIAS) to 50 ft (59 KIAS). The climb table gives the excess
power at the climb speed Vy (its rate of climb, flown at constant CAS, times 1 + (v/g) dv/dh);
c172m's own polar and propeller carry it from Vy to the chart's speeds and from standard to the
cell's temperature: P_s,table(cell) = P_s,table(Vy; PA, ISA) x P_s,c172m(chart speeds; cell) /
P_s,c172m(Vy; PA, ISA). The air distance at that excess power, added to the chart's ground roll,
is the total the climb table allows: where the chart asks for more, this is the total an
aeroplane whose climb matches the table can fly.
"""
from __future__ import annotations

from collections.abc import Collection, Iterable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic.atmosphere import density_kgm3, isa_temperature_c, tas_from_cas_mps
from analytic.energy import constant_cas_climb_factor, energy_height_gain_m, mean_specific_excess_power_mps
from harness.io.reference import FOLDER, kias_to_kcas, poh_c172m_climb
from harness.reconcile import matrix, validate
from harness.reconcile.matrix import Case, CaseResult, run_matrix
from harness.runner.batch import executor_for
from harness.runner.executor import CASE_TIMEOUT_S
from harness.runner.worker import Flight, Spec
from harness.sim import units
from harness.sim.model.technique import TECHNIQUES
from harness.sim.record.air_segment import air_budget, share_of_air
from harness.sim.record.climb import excess_power_between, measure_climb_from_air

if TYPE_CHECKING:
    from harness.sim.flight.session import Session

#: aircraft -> (its manual, its own take-off chart files in reference/, ``harness.io.manual_chart``'s format):
#: an aircraft flown against its own chart is one line here
CHARTS: dict[str, tuple[str, tuple[str, ...]]] = {
    "c172m": ("172M", ("poh_c172m_takeoff_2300lb.csv",)),
    "c172_roll": ("172M", ("poh_c172m_takeoff_2300lb.csv",)),
    "c172p": ("172P", ("poh_c172p_takeoff_2400lb.csv",)),
    # calibrated on this row by harness calibrate: the rest of its sheets are withheld evidence
    "c172s": ("172S", ("poh_c172s_takeoff_sea_level.csv",)),
}
AIRCRAFT = tuple(CHARTS)
#: c172_roll, the document's aeroplane, is +42 % long against the chart at sea level, and above it its
#: C_D0 = 0.10 cannot climb to 50 ft: each of those cells flew 90 s past lift-off to show that, a quarter
#: of the report's JSBSim steps (bench/bench_report.py). The report flies its sea-level row and says how to fly
#: the rest.
SEA_LEVEL_ONLY = ("c172_roll",)
#: the climb table's rows the energy analysis uses: the chart's altitudes
CLIMB_TOP_FT = 8000.0
FPM = 60.0 / units.FT_M
TABLE_TOTAL_ERROR = "c172m_vs_table_total_pct"
TABLE_TOTAL_GE_ERROR = "c172m_vs_table_total_ge_pct"


REGULATORY_WIND = validate.REGULATORY_WIND


@lru_cache(maxsize=None)
def _charts(aircraft: str) -> pd.DataFrame:
    return validate.read_charts([FOLDER / name for name in CHARTS[aircraft][1]])


def chart_cells(aircraft: str) -> pd.DataFrame:
    """Every cell of ``aircraft``'s own charts (``validate.read_charts``'s columns, ``manual`` naming the sheet)."""
    cells = _charts(aircraft).copy()
    flaps = cells["flaps_deg"].to_numpy(dtype=float)
    cells["manual"] = [f"{CHARTS[aircraft][0]}, {w:g} lb, " + ("flaps up" if f == 0.0 else f"flaps {f:g} deg")
                       for w, f in zip(cells["weight_lb"], np.nan_to_num(flaps), strict=True)]
    return cells


def chart_weight_lb(aircraft: str) -> float:
    """The weight [lb] of ``aircraft``'s chart, where it has a single one (ValueError otherwise)."""
    weights = sorted(set(_charts(aircraft)["weight_lb"]))
    if len(weights) != 1:
        raise ValueError(f"{aircraft}: its charts are at {len(weights)} weights, not one")
    return float(weights[0])


def cell_case(aircraft: str, pressure_altitude_m: float, oat_c: float, weight_lb: float) -> Case:
    """One cell of a sheet: concrete, no wind, at the chart's weight (``validate.chart_case``). The flight
    manual's sea-level row (``manual``) asks for the same cases, so a flight plan flies each once."""
    return validate.chart_case(aircraft, pressure_altitude_m, oat_c, weight_lb * units.LB_KG)


def sheet_of(aircraft: str) -> pd.DataFrame:
    """The chart cells ``aircraft`` flies: its manual's whole sheet, or its sea-level row (``SEA_LEVEL_ONLY``)."""
    sheet = chart_cells(aircraft)
    return sheet[sheet["pressure_altitude_m"] == 0.0] if aircraft in SEA_LEVEL_ONLY else sheet


def sheet_cases(aircraft: Iterable[str] = AIRCRAFT) -> list[Case]:
    """Every cell of each aircraft's sheet as a case, an aircraft named twice flown once."""
    return [case for a in dict.fromkeys(aircraft) for case in validate.cell_cases(a, sheet_of(a))]


def rest_of_sheet_command(aircraft: str) -> str:
    """The ``harness whatif`` that flies the cells of ``aircraft``'s sheet the report leaves out (one per weight)."""
    sheet = chart_cells(aircraft)
    commands = []
    for weight_lb, part in sheet.groupby("weight_lb", sort=True):
        above = part[part["pressure_altitude_m"] > 0.0]
        ft = sorted(above["pressure_altitude_ft"].unique())
        step_ft = float(np.diff(ft).min()) if len(ft) > 1 else ft[0]
        oat = sorted(above["oat_c"].unique())
        oat_step = float(np.diff(oat).min()) if len(oat) > 1 else 1.0
        commands.append(f"harness whatif --aircraft {aircraft} --set mass_kg={weight_lb * units.LB_KG:.2f} "
                        f"--grid pressure_altitude_m={ft[0] * units.FT_M:g}:{ft[-1] * units.FT_M:g}:"
                        f"{step_ft * units.FT_M:g} --grid oat_c={oat[0]:g}:{oat[-1]:g}:{oat_step:g} --out DIR")
    return "; ".join(commands)


def _climb_case(session: Session, payload: tuple[float, float, float]) -> dict[str, Any]:
    pressure_altitude_m, oat_c, v_cas_mps = payload
    return measure_climb_from_air(session, pressure_altitude_m, oat_c, v_cas_mps)


def _climb_table() -> pd.DataFrame:
    table = poh_c172m_climb()
    return table[table["pressure_altitude_ft"] <= CLIMB_TOP_FT]


def _climb_payloads(table: pd.DataFrame) -> list[tuple[float, float, float]]:
    return [(r.pressure_altitude_m, r.oat_c, kias_to_kcas(r.climb_kias) * units.KT_MPS) for r in table.itertuples()]


def flights(aircraft: Collection[str] = AIRCRAFT, aircraft_root: str | Path | None = None) -> list[Flight]:
    """What ``build`` flies (every cell of each sheet, c172m's climbs), for a flight plan."""
    out = matrix.flights(sheet_cases(aircraft), REGULATORY_WIND, aircraft_root)
    if "c172m" in aircraft:
        spec = Spec("c172m", aircraft_root=aircraft_root)
        out += [Flight(spec, _climb_case, p) for p in _climb_payloads(_climb_table())]
    return out


def fly_climbs(processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
               aircraft_root: str | Path | None = None) -> tuple[pd.DataFrame, list[tuple[str, str]]]:
    """c172m's steady climbs at the climb table's speeds and standard temperatures, sea level to 8000 ft.

    One row per table row: the table's rate of climb and c172m's, measured in a climb started in the air
    through the row's altitude (``harness.sim.record.climb.measure_climb_from_air``), the table taken at the mean
    height flown (within a few feet of the row's), and both as excess power. Columns:
    ``pressure_altitude_ft``, ``oat_c``, ``climb_kias``, ``measured_at_ft``, ``table_roc_fpm``,
    ``c172m_roc_fpm``, ``c172m_vs_table_pct``, ``table_vy_excess_power_fpm``, ``c172m_vy_excess_power_fpm``
    (ft/min: the table's unit).
    """
    table = _climb_table()
    payloads = _climb_payloads(table)
    executor = executor_for("c172m", len(payloads), _climb_case, processes, aircraft_root=aircraft_root,
                            case_timeout_s=case_timeout_s)
    try:
        outcomes = executor.map(payloads)
    finally:
        executor.close()
    full = poh_c172m_climb()
    rows: list[dict[str, float]] = []
    failed: list[tuple[str, str]] = []
    for r, (pa_m, oat_c, v_cas), out in zip(table.itertuples(), payloads, outcomes, strict=True):
        if out.error is not None:
            failed.append((f"c172m climb at {r.pressure_altitude_ft:g} ft", out.error))
            continue
        m = out.value
        at_ft = r.pressure_altitude_ft + m["h_mean_m"] / units.FT_M
        table_roc = float(np.interp(at_ft, full["pressure_altitude_ft"], full["rate_of_climb_mps"]))
        rows.append({"pressure_altitude_ft": r.pressure_altitude_ft, "oat_c": r.oat_c,
                     "climb_kias": r.climb_kias, "measured_at_ft": at_ft,
                     "table_roc_fpm": table_roc * FPM,
                     "c172m_roc_fpm": m["roc_mps"] * FPM,
                     "c172m_vs_table_pct": 100.0 * (m["roc_mps"] / table_roc - 1.0),
                     "table_vy_excess_power_fpm": table_roc * _cas_factor(v_cas, pa_m, oat_c) * FPM,
                     "c172m_vy_excess_power_fpm": m["excess_power_mps"] * FPM})
    return pd.DataFrame(rows), failed


def _cas_factor(v_cas_mps: float, pressure_altitude_m: float, oat_c: float, dh_m: float = 50.0) -> float:
    """1 + (v/g) dv/dh of a climb at constant CAS in an atmosphere of constant ISA offset."""
    offset = oat_c - float(isa_temperature_c(pressure_altitude_m))
    lo, hi = pressure_altitude_m - dh_m, pressure_altitude_m + dh_m
    v_lo = tas_from_cas_mps(v_cas_mps, density_kgm3(lo, float(isa_temperature_c(lo)) + offset))
    v_hi = tas_from_cas_mps(v_cas_mps, density_kgm3(hi, float(isa_temperature_c(hi)) + offset))
    v = tas_from_cas_mps(v_cas_mps, density_kgm3(pressure_altitude_m, oat_c))
    return float(constant_cas_climb_factor(v, (v_hi - v_lo) / (2.0 * dh_m)))


@dataclass
class SheetSection:
    """The section's frames, keyed by machine names (the report gives them their display headers).

    ``cells``, one row per aircraft and cell: ``aircraft``, ``manual`` (which sheet), ``weight_lb``,
    ``pressure_altitude_ft``, ``oat_c``, ``density_altitude_m``, ``manual_ground_roll_m``, ``manual_total_50ft_m``,
    JSBSim's ``jsbsim_liftoff_m``, ``jsbsim_screen_50ft_m``, ``jsbsim_liftoff_t_s``, ``jsbsim_screen_50ft_t_s``, and
    ``liftoff_vs_manual_pct``, ``screen_50ft_vs_manual_pct``. ``pages``: per aircraft, the same cells as
    ``harness validate`` writes them (``validate.cell_rows``), which the manual's page tables and figures read.
    ``climbs``: ``fly_climbs``'s; ``energy``: ``energy_table``'s; ``air``: ``air_table``'s.
    """

    cells: pd.DataFrame      # every cell of every aircraft's sheet: the manual and JSBSim
    energy: pd.DataFrame     # the 172M sheet per cell: the excess power asked, the climb table's, c172m's
    climbs: pd.DataFrame     # c172m's climbs against the climb table
    failed: list[tuple[str, str]]       # (label, reason)
    air: pd.DataFrame | None = None     # c172m's air segment per cell as an energy budget: the candidates measured
    pages: dict[str, pd.DataFrame] = field(default_factory=dict)     # aircraft -> validate.cell_rows


#: ``validate.cell_rows``'s columns -> the section's ``cells`` columns
CELL_COLUMNS = {"weight_lb": "weight_lb", "pressure_altitude_ft": "pressure_altitude_ft", "oat_c": "oat_c",
                "density_altitude_m": "density_altitude_m", "chart_ground_roll_m": "manual_ground_roll_m",
                "jsbsim_ground_roll_m": "jsbsim_liftoff_m", "ground_roll_error_pct": "liftoff_vs_manual_pct",
                "chart_total_m": "manual_total_50ft_m", "jsbsim_total_m": "jsbsim_screen_50ft_m",
                "total_error_pct": "screen_50ft_vs_manual_pct", "t_liftoff_s": "jsbsim_liftoff_t_s",
                "t_50ft_s": "jsbsim_screen_50ft_t_s"}


def _cells_of(aircraft: str, rows: pd.DataFrame, results: list[CaseResult]) -> pd.DataFrame:
    """``validate.cell_rows``'s rows of one aircraft as the section's ``cells`` (the manual prints no times)."""
    cells = rows[list(CELL_COLUMNS)].rename(columns=CELL_COLUMNS)
    cells.insert(0, "manual", sheet_of(aircraft)["manual"].to_numpy())
    cells.insert(0, "aircraft", aircraft)
    cells["_result"] = results
    return cells


def build(processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
          aircraft: Collection[str] = AIRCRAFT) -> SheetSection:
    cases = sheet_cases(aircraft)
    results = run_matrix(cases, processes=processes, regulatory_wind=REGULATORY_WIND, case_timeout_s=case_timeout_s,
                         aircraft_root=aircraft_root, reconcile=None)     # JSBSim's events only
    failed = [(r.case.label, r.error) for r in results if r.error is not None]
    pages, frames = {}, []
    for a in dict.fromkeys(aircraft):
        mine = [r for r in results if r.case.aircraft == a]           # in the sheet's order (run_matrix keeps it)
        pages[a] = validate.cell_rows(sheet_of(a), mine, validate.profile_technique(a, aircraft_root))
        frames.append(_cells_of(a, pages[a], mine))
    cells = pd.concat(frames, ignore_index=True)
    climbs, climb_failed = (fly_climbs(processes, case_timeout_s, aircraft_root) if "c172m" in aircraft
                            else (pd.DataFrame(), []))
    mine = cells[cells["aircraft"] == "c172m"].copy()
    # each run's air segment as an energy budget, once: both tables below read it
    mine["_budget"] = [air_budget(c["_result"].run, c["manual_total_50ft_m"] - c["manual_ground_roll_m"])
                       if c["_result"].ok else None for _, c in mine.iterrows()]
    energy = energy_table(mine, climbs) if not climbs.empty else pd.DataFrame()
    return SheetSection(cells.drop(columns="_result"), energy, climbs, failed + climb_failed, air_table(mine), pages)


#: the air-budget table's columns that the report quotes
AIR_VS_CHART = "c172m_air_vs_chart_pct"
GROUND_EFFECT_SHARE = "ground_effect_share_pct"
EQ10_SHARE = "eq10_share_pct"
LIFT_SHARE = "lift_not_weight_share_pct"
THRUST_TO_CHART = "thrust_to_chart_pct"
GROUND_WITH_THRUST = "ground_roll_with_that_thrust_pct"


def air_table(cells: pd.DataFrame) -> pd.DataFrame:
    """Per cell of the 172M sheet, c172m's air segment as an energy budget (``harness.sim.record.air_segment``;
    ``cells["_budget"]``, computed once in ``build``).

    Columns: ``pressure_altitude_ft``, ``oat_c``, ``chart_air_m``, ``c172m_air_m``, ``energy_gain_m``,
    ``energy_closure_pct``, ``best_technique_air_m``, ``power_change_pct`` and the shares quoted by name
    (``AIR_VS_CHART`` ... ``GROUND_WITH_THRUST``) [%].
    """
    out = []
    for _, c in cells.iterrows():
        chart_air = c["manual_total_50ft_m"] - c["manual_ground_roll_m"]
        b = c["_budget"]
        if b is None:
            continue
        out.append({"pressure_altitude_ft": c["pressure_altitude_ft"], "oat_c": c["oat_c"],
                    "chart_air_m": chart_air, "c172m_air_m": b["air_m"],
                    AIR_VS_CHART: 100.0 * (b["air_m"] / chart_air - 1.0),
                    "energy_gain_m": b["energy_gain_m"],
                    "energy_closure_pct": 100.0 * b["closure"],
                    GROUND_EFFECT_SHARE: 100.0 * share_of_air(b, b["ground_effect_m"]),
                    EQ10_SHARE: -100.0 * share_of_air(b, b["other_law_m"]),
                    LIFT_SHARE: -100.0 * share_of_air(b, b["lift_not_weight_m"]),
                    "best_technique_air_m": b["best_technique_air_m"],
                    THRUST_TO_CHART: 100.0 * b["thrust_to_chart"],
                    GROUND_WITH_THRUST: 100.0 * b["ground_roll_with_that_thrust"],
                    "power_change_pct": 100.0 * b["power_change"]})
    return pd.DataFrame(out)


def energy_table(cells: pd.DataFrame, climbs: pd.DataFrame) -> pd.DataFrame:
    """Per cell of the 172M sheet: the excess power its air distance asks, the climb table's and c172m's.

    Columns: ``pressure_altitude_ft``, ``oat_c``, ``chart_air_m``; excess powers (T - D) v / W [ft/min]:
    ``chart_air_excess_power_fpm`` (what the chart's air distance asks), ``table_vy_fpm``, ``c172m_vy_fpm``,
    ``c172m_chart_speeds_fpm``, ``table_chart_speeds_fpm``, ``c172m_air_segment_fpm``,
    ``table_air_segment_fpm``; ``chart_over_table`` (the ratio asked to given); the totals over 50 ft
    ``table_total_m``, ``table_total_ge_m``, ``manual_total_50ft_m``, ``jsbsim_c172m_screen_50ft_m`` and
    c172m's errors against them, ``TABLE_TOTAL_ERROR``, ``TABLE_TOTAL_GE_ERROR``, ``c172m_vs_manual_total_pct``.
    """
    technique = TECHNIQUES["c172m"]()
    mass = 2300.0 * units.LB_KG
    v1_cas, v2_cas = technique.liftoff_at(mass), technique.screen_at(mass)
    vy_ps = climbs.set_index("pressure_altitude_ft")
    out = []
    for _, c in cells.iterrows():
        result = c["_result"]
        pa_ft, oat = c["pressure_altitude_ft"], c["oat_c"]
        rho = density_kgm3(pa_ft * units.FT_M, oat)
        v1, v2 = tas_from_cas_mps(v1_cas, rho), tas_from_cas_mps(v2_cas, rho)
        air = c["manual_total_50ft_m"] - c["manual_ground_roll_m"]
        need = float(mean_specific_excess_power_mps(air, v1, v2))
        table_vy = float(np.interp(pa_ft, vy_ps.index, vy_ps["table_vy_excess_power_fpm"])) / FPM
        own_vy = float(np.interp(pa_ft, vy_ps.index, vy_ps["c172m_vy_excess_power_fpm"])) / FPM
        own = (excess_power_between(result.run.timehistory, result.run.model, result.run.flown_mass_kg, v1_cas, v2_cas)
               if result.ok else np.nan)
        table_here = table_vy * own / own_vy
        air_from_table = float(energy_height_gain_m(v1, v2)) * 0.5 * (v1 + v2) / table_here
        total_table = c["manual_ground_roll_m"] + air_from_table
        # the same, carried to the chart's speeds by c172m's air segment as flown: its polar in ground
        # effect along the path, its propeller, its pull-up (the mean excess power of the segment)
        budget = c["_budget"]
        own_path = budget["energy_gain_m"] / budget["t_air_s"] if budget else np.nan
        table_path = table_vy * own_path / own_vy
        total_table_ge = (c["manual_ground_roll_m"]
                          + float(energy_height_gain_m(v1, v2)) * 0.5 * (v1 + v2) / table_path)
        out.append({"pressure_altitude_ft": pa_ft, "oat_c": oat,
                    "chart_air_m": air,
                    "chart_air_excess_power_fpm": need * FPM,
                    "table_vy_fpm": table_vy * FPM,
                    "c172m_vy_fpm": own_vy * FPM,
                    "c172m_chart_speeds_fpm": own * FPM,
                    "table_chart_speeds_fpm": table_here * FPM,
                    "chart_over_table": need / table_here,
                    "table_total_m": total_table,
                    "manual_total_50ft_m": c["manual_total_50ft_m"],
                    "jsbsim_c172m_screen_50ft_m": c["jsbsim_screen_50ft_m"],
                    TABLE_TOTAL_ERROR: 100.0 * (c["jsbsim_screen_50ft_m"] / total_table - 1.0),
                    "c172m_air_segment_fpm": own_path * FPM,
                    "table_air_segment_fpm": table_path * FPM,
                    "table_total_ge_m": total_table_ge,
                    TABLE_TOTAL_GE_ERROR: 100.0 * (c["jsbsim_screen_50ft_m"] / total_table_ge - 1.0),
                    "c172m_vs_manual_total_pct": c["screen_50ft_vs_manual_pct"]})
    return pd.DataFrame(out)
