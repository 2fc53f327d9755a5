"""The report's "Against the flight manual" section.

The JSBSim aircraft and every hand method against the 172M flight manual's sea-level row
(``reference/poh_c172m_takeoff_sea_level.csv``), and the manual's wind and grass rules (its
chart notes 2 and 3) against what c172m and the methods give for the same wind and grass.
All at the chart's weight, 2300 lb (1043.26 kg), concrete unless grass, the wind as it blows (not
the 50 %/150 % of the operating rules: the chart's notes are for actual wind). The sea-level row's
cases are the sheet's own sea-level cells (``sheets.cell_case``), so that c172m and c172_roll fly
each once for this section and the sheets.

The chart's air distance (total minus ground roll) is set against the manual's maximum rate
of climb in energy terms (``analytic.energy``): the mean specific excess power it needs from
52 KIAS at lift-off to 59 KIAS at 50 ft.

The hand methods end their roll at the manual's lift-off speed (52 KIAS = 56.4 KCAS by its
airspeed calibration), so that their s_G means what the chart's ground roll means: (a) with
the document's aeroplane and m-file thrust under the cell's conditions, (b) with the thrust
the c172m run's propeller produced up to that speed and c172m's own polar at its roll
attitude.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from analytic import registry
from analytic.atmosphere import density_kgm3, tas_from_cas_mps
from analytic.energy import mean_specific_excess_power_mps
from harness.io.reference import kias_to_kcas, poh_c172m_figures, poh_c172m_sea_level
from harness.reconcile import matrix, sheets
from harness.reconcile.cases import document_case, matched_case
from harness.reconcile.compare import hand_methods_many
from harness.reconcile.matrix import Case, CaseResult, run_matrix
from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim import units

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.runner.worker import Flight
    from harness.sim.record.timehistory import RunResult

AIRCRAFT = ("c172m", "c172_roll", "c172p")
HEADWINDS_KT = (9.0, 18.0)
TAILWINDS_KT = (2.0, 6.0, 10.0)
STANDARD_OAT_C = 15.0


#: the 172M chart's weight [lb], the sheets' fact
CHART_WEIGHT_LB = sheets.chart_weight_lb("c172m")
#: the rules' cases: the chart's weight, standard temperature at sea level
RULES_KEYS = (("mass_kg", CHART_WEIGHT_LB * units.LB_KG), ("oat_c", STANDARD_OAT_C))


def _row_case(aircraft: str, oat_c: float) -> Case:
    """The sea-level row's case: the 172M sheet's cell at sea level and ``oat_c``, for any aircraft."""
    return sheets.cell_case(aircraft, 0.0, oat_c, CHART_WEIGHT_LB)


def _cases() -> tuple[list[Case], list[Case]]:
    row = [_row_case(a, oat) for a in AIRCRAFT for oat in poh_c172m_sea_level()["oat_c"]]
    rules = [Case("c172m", "concrete", w, extra=RULES_KEYS) for w in (0.0, *HEADWINDS_KT)]
    rules += [Case("c172m", "concrete", -w, extra=RULES_KEYS) for w in TAILWINDS_KT]
    rules += [Case("c172m", "grass", 0.0, extra=RULES_KEYS)]
    return row, rules


#: the thrust models as the columns name them: (a) the document's m-file propeller, (b) the run's own
TAGS = ("a", "b")


def hand_column(method: str, tag: str, quantity: str) -> str:
    """The sea-level row's column of a hand method: ``quantity`` "s_m" (s_G [m]) or "t_s" (its time [s]) of
    ``method`` (an ``analytic.METHODS`` id) with thrust ``tag`` "a" or "b", e.g. ``eq5_b_s_m``."""
    return f"{method}_{tag}_{quantity}"


def hand_factor_column(method: str, tag: str) -> str:
    """The rules table's column of a hand method: its s_G with the wind or grass over the one without."""
    return f"{method}_{tag}_factor"


@dataclass
class ManualSection:
    """The section's frames, keyed by machine names (the report gives them their display headers).

    ``row``, one row per cell of the sea-level row: ``oat_c``, ``manual_ground_roll_m``,
    ``manual_total_50ft_m``, ``manual_air_m`` (the chart's total less its ground roll),
    ``manual_air_excess_power_fpm`` (the excess power that air distance needs [ft/min]); per aircraft
    ``jsbsim_<aircraft>_liftoff_m``, ``_liftoff_t_s``, ``_screen_50ft_m``, ``_liftoff_vs_manual_pct``,
    ``_screen_50ft_vs_manual_pct``, and ``jsbsim_c172m_air_vs_manual_pct``; per hand method ``hand_column``'s.
    ``rules``, one row per wind or grass case: ``case``, ``manual_ground_roll_factor``,
    ``manual_total_50ft_factor``, ``jsbsim_c172m_liftoff_factor``, ``jsbsim_c172m_screen_50ft_factor`` and
    ``hand_factor_column``'s.
    """

    row: pd.DataFrame       # the sea-level row: manual, JSBSim aircraft, hand methods (a), (b)
    rules: pd.DataFrame     # the chart's wind and grass rules against c172m and the methods
    failed: list[tuple[str, str]]       # (label, reason)


def _hands(runs: Sequence[RunResult], v_lof_cas_mps: float) -> list[dict[str, float]]:
    """Per run: s_G [m] and time [s] of every hand method, (a) and (b), to the manual's lift-off speed; NaN
    where one cannot lift off. The methods run on all the runs at once (``hand_methods_many``)."""
    blank = {hand_column(m, tag, q): np.nan for tag in TAGS for m in registry.judged_ids() for q in ("s_m", "t_s")}
    todo: list[tuple[int, str, Takeoff]] = []
    for i, run in enumerate(runs):
        try:
            todo += [(i, "a", document_case(run, v_lof_cas_mps).case), (i, "b", matched_case(run, v_lof_cas_mps))]
        except ValueError:
            continue     # the run's inputs do not make a hand-method case: every method NaN, the row stays
    out = [dict(blank) for _ in runs]
    for (i, tag, _), got in zip(todo, hand_methods_many([case for _, _, case in todo]), strict=True):
        for m in registry.judged_ids():
            s, t, error = got[m]
            if not error:                # one that cannot lift off stays NaN
                out[i][hand_column(m, tag, "s_m")], out[i][hand_column(m, tag, "t_s")] = s, t
    return out


def flights(aircraft_root: str | Path | None = None) -> list[Flight]:
    """What ``build`` flies, for a flight plan."""
    row_cases, rule_cases = _cases()
    return matrix.flights(row_cases + rule_cases, REGULATORY_WIND, aircraft_root)


#: the chart's notes are for the wind as it blows
REGULATORY_WIND = False


def build(processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
          aircraft_root: str | Path | None = None) -> ManualSection:
    """Fly the section's cases (a batch per aircraft) and tabulate them."""
    row_cases, rule_cases = _cases()
    results = run_matrix(row_cases + rule_cases, processes=processes, regulatory_wind=REGULATORY_WIND,
                         case_timeout_s=case_timeout_s, aircraft_root=aircraft_root,
                         reconcile=None)     # the hand methods end at the manual's speed here (_hands)
    by_case = {r.case: r for r in results}
    failed = [(r.case.label, r.error) for r in results if r.error is not None]
    v_lof = kias_to_kcas(poh_c172m_figures()["liftoff_kias"]) * units.KT_MPS

    def s(case: Case, event: str, quantity: str = "s_m") -> float:
        ev = by_case[case].flown.events.get(event) if by_case[case].ok else None
        return ev[quantity] if ev else np.nan

    sea_level = poh_c172m_sea_level()
    c172m_cells = [by_case[_row_case("c172m", oat)] for oat in sea_level["oat_c"]]
    hands = iter(_hands([r.flown for r in c172m_cells if r.ok], v_lof))
    rows = []
    for cell, c172m in zip(sea_level.itertuples(), c172m_cells, strict=True):
        line = {"oat_c": cell.oat_c, "manual_ground_roll_m": cell.ground_roll_m}
        for a in AIRCRAFT:
            case = _row_case(a, cell.oat_c)
            line[f"jsbsim_{a}_liftoff_m"] = s(case, "liftoff")
            line[f"jsbsim_{a}_liftoff_t_s"] = s(case, "liftoff", "t_s")      # the manual prints no times
        if c172m.ok:
            line.update(next(hands))
        line["manual_total_50ft_m"] = cell.total_50ft_m
        for a in AIRCRAFT:
            line[f"jsbsim_{a}_screen_50ft_m"] = s(_row_case(a, cell.oat_c), "screen_50ft")
        rows.append(line)
    row = pd.DataFrame(rows)
    row["manual_air_m"] = row["manual_total_50ft_m"] - row["manual_ground_roll_m"]
    row["manual_air_excess_power_fpm"] = chart_excess_power_fpm(row["oat_c"], row["manual_air_m"])
    row["jsbsim_c172m_air_vs_manual_pct"] = 100.0 * ((row["jsbsim_c172m_screen_50ft_m"]
                                                      - row["jsbsim_c172m_liftoff_m"]) / row["manual_air_m"] - 1.0)
    for a in AIRCRAFT:
        row[f"jsbsim_{a}_liftoff_vs_manual_pct"] = 100.0 * (row[f"jsbsim_{a}_liftoff_m"]
                                                            / row["manual_ground_roll_m"] - 1.0)
        row[f"jsbsim_{a}_screen_50ft_vs_manual_pct"] = 100.0 * (row[f"jsbsim_{a}_screen_50ft_m"]
                                                                / row["manual_total_50ft_m"] - 1.0)
    return ManualSection(row, _rules(by_case, v_lof), failed)


def chart_excess_power_fpm(oat_c: ArrayLike, air_distance_m: ArrayLike) -> float | NDArray[np.float64]:
    """Mean specific excess power [ft/min] the chart's air distance needs at sea level and ``oat_c``.

    From the chart's speeds, lift-off 52 KIAS and 59 KIAS at 50 ft, through the manual's
    airspeed calibration to CAS and the cell's density to TAS.
    """
    f = poh_c172m_figures()
    rho = density_kgm3(0.0, np.asarray(oat_c, dtype=float))
    v1 = tas_from_cas_mps(kias_to_kcas(f["liftoff_kias"]) * units.KT_MPS, rho)
    v2 = tas_from_cas_mps(kias_to_kcas(f["speed_50ft_kias"]) * units.KT_MPS, rho)
    return mean_specific_excess_power_mps(np.asarray(air_distance_m, dtype=float), v1, v2) / units.FT_M * 60.0


def manual_factor(headwind_kt: float = 0.0, grass: bool = False, ground_roll: bool = True, s_ground_m: float = 1.0,
                  s_total_m: float = 1.0) -> float:
    """The chart's correction of a distance as a factor on the no-wind, paved figure (notes 2, 3)."""
    f = poh_c172m_figures()
    if headwind_kt >= 0.0:
        wind = 1.0 + f["headwind_rule_pct"] / 100.0 * headwind_kt / f["headwind_rule_kt"]
    else:
        wind = (1.0 + f["tailwind_rule_pct"] / 100.0 * min(-headwind_kt, f["tailwind_rule_max_kt"])
                / f["tailwind_rule_kt"])
    grass_add = f["grass_rule_pct_of_ground_roll"] / 100.0 * s_ground_m if grass else 0.0
    base = s_ground_m if ground_roll else s_total_m
    return wind * (base + grass_add) / base


def _rules(by_case: Mapping[Case, CaseResult], v_lof: float) -> pd.DataFrame:
    base = by_case[Case("c172m", "concrete", 0.0, extra=RULES_KEYS)]
    if not base.ok:
        return pd.DataFrame()
    g0, t0 = base.event("liftoff")["s_m"], base.event("screen_50ft")["s_m"]
    variants = [(w, "concrete") for w in HEADWINDS_KT + tuple(-x for x in TAILWINDS_KT)] + [(0.0, "grass")]
    flown = [by_case[Case("c172m", surface, w, extra=RULES_KEYS)] for w, surface in variants]
    hand0, *others = _hands([base.flown, *(r.flown for r in flown if r.ok)], v_lof)
    hands = iter(others)
    rows = []
    for (w, surface), r in zip(variants, flown, strict=True):
        screen = r.flown.events.get("screen_50ft") if r.ok else None
        what = (f"headwind {w:g} kt" if w > 0 else f"tailwind {-w:g} kt" if w < 0 else "dry grass")
        line = {"case": what,
                "manual_ground_roll_factor": manual_factor(w, surface == "grass"),
                "jsbsim_c172m_liftoff_factor": r.event("liftoff")["s_m"] / g0 if r.ok else np.nan,
                "manual_total_50ft_factor": manual_factor(w, surface == "grass", False, g0, t0),
                "jsbsim_c172m_screen_50ft_factor": screen["s_m"] / t0 if screen else np.nan}
        if r.ok:
            hand = next(hands)
            line.update({hand_factor_column(m, tag): hand[c] / hand0[c]
                         for tag in TAGS for m in registry.judged_ids() for c in [hand_column(m, tag, "s_m")]})
        rows.append(line)
    return pd.DataFrame(rows)
