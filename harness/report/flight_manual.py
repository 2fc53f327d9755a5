"""Against the flight manuals: the 172M chart's sea-level row, its wind and grass rules, and every cell of
each aircraft's own take-off sheet (with the 172M sheet's climb, energy and air-segment tables).

The reconcile layer's frames are keyed by machine names (``harness.reconcile.manual``, ``.sheets``); the
headers below are how the report prints them, applied only when a table is rendered (``Report.headers``).
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from analytic import LABELS, registry
from harness.io.reference import poh_c172m_figures
from harness.presentation import figures
from harness.reconcile import manual, sheets, validate
from harness.reconcile.chart_cells import QUANTITIES
from harness.reconcile.manual import (
    STANDARD_OAT_C,
    TAGS,
    ManualSection,
    chart_excess_power_fpm,
    hand_column,
    hand_factor_column,
)
from harness.reconcile.sheets import (
    AIR_VS_CHART,
    CLIMB_TOP_FT,
    EQ10_SHARE,
    GROUND_EFFECT_SHARE,
    GROUND_WITH_THRUST,
    LIFT_SHARE,
    SEA_LEVEL_ONLY,
    TABLE_TOTAL_ERROR,
    TABLE_TOTAL_GE_ERROR,
    THRUST_TO_CHART,
    SheetSection,
)
from harness.report.bands import span_pct

if TYPE_CHECKING:
    from harness.report.core import Report


def _row_headers() -> dict[str, str]:
    headers = {"oat_c": "OAT [C]", "manual_ground_roll_m": "manual: ground roll [m]"}
    for a in manual.AIRCRAFT:
        headers[f"jsbsim_{a}_liftoff_m"] = f"JSBSim {a}: lift-off [m]"
        headers[f"jsbsim_{a}_liftoff_t_s"] = f"JSBSim {a}: lift-off t [s]"
    for tag in TAGS:
        for m in registry.judged_ids():
            headers[hand_column(m, tag, "s_m")] = f"{LABELS[m]} ({tag}) [m]"
            headers[hand_column(m, tag, "t_s")] = f"{LABELS[m]} ({tag}) t [s]"
    headers["manual_total_50ft_m"] = "manual: total over 50 ft [m]"
    for a in manual.AIRCRAFT:
        headers[f"jsbsim_{a}_screen_50ft_m"] = f"JSBSim {a}: over 50 ft [m]"
    headers["manual_air_m"] = "manual: air distance [m]"
    headers["manual_air_excess_power_fpm"] = "manual: air distance needs (T-D)v/W [ft/min]"
    headers["jsbsim_c172m_air_vs_manual_pct"] = "JSBSim c172m: air distance vs manual [%]"
    for a in manual.AIRCRAFT:
        headers[f"jsbsim_{a}_liftoff_vs_manual_pct"] = f"JSBSim {a}: lift-off vs manual [%]"
        headers[f"jsbsim_{a}_screen_50ft_vs_manual_pct"] = f"JSBSim {a}: over 50 ft vs manual [%]"
    return headers


def _rules_headers() -> dict[str, str]:
    """``ManualSection.rules``'s columns as printed (built per report: a registered method has its own)."""
    return {"case": "case (15 C, sea level)", "manual_ground_roll_factor": "manual: ground roll factor",
            "jsbsim_c172m_liftoff_factor": "JSBSim c172m: lift-off factor",
            "manual_total_50ft_factor": "manual: over 50 ft factor",
            "jsbsim_c172m_screen_50ft_factor": "JSBSim c172m: over 50 ft factor",
            **{hand_factor_column(m, tag): f"{LABELS[m]} ({tag}) factor"
               for tag in TAGS for m in registry.judged_ids()}}
#: ``SheetSection.cells``'s columns as printed
CELLS_HEADERS = {"aircraft": "aircraft", "manual": "manual", "weight_lb": "weight [lb]",
                 "pressure_altitude_ft": "pressure altitude [ft]",
                 "oat_c": "OAT [C]", "density_altitude_m": "density altitude [m]",
                 "manual_ground_roll_m": "manual: ground roll [m]", "jsbsim_liftoff_m": "JSBSim: lift-off [m]",
                 "liftoff_vs_manual_pct": "lift-off vs manual [%]",
                 "manual_total_50ft_m": "manual: total over 50 ft [m]",
                 "jsbsim_screen_50ft_m": "JSBSim: over 50 ft [m]",
                 "screen_50ft_vs_manual_pct": "over 50 ft vs manual [%]",
                 "jsbsim_liftoff_t_s": "JSBSim: lift-off t [s]", "jsbsim_screen_50ft_t_s": "JSBSim: 50 ft t [s]"}
#: ``sheets.fly_climbs``'s columns as printed
CLIMB_HEADERS = {"pressure_altitude_ft": "pressure altitude [ft]", "oat_c": "OAT [C]",
                 "climb_kias": "climb speed [KIAS]", "measured_at_ft": "measured at [ft]",
                 "table_roc_fpm": "table: rate of climb [ft/min]", "c172m_roc_fpm": "c172m: rate of climb [ft/min]",
                 "c172m_vs_table_pct": "c172m vs table [%]",
                 "table_vy_excess_power_fpm": "table: excess power at Vy [ft/min]",
                 "c172m_vy_excess_power_fpm": "c172m: excess power at Vy [ft/min]"}
#: ``sheets.energy_table``'s columns as printed
ENERGY_HEADERS = {"pressure_altitude_ft": "pressure altitude [ft]", "oat_c": "OAT [C]",
                  "chart_air_m": "chart's air distance [m]",
                  "chart_air_excess_power_fpm": "chart's air asks (T-D)v/W [ft/min]",
                  "table_vy_fpm": "climb table at Vy [ft/min]", "c172m_vy_fpm": "c172m at Vy [ft/min]",
                  "c172m_chart_speeds_fpm": "c172m at the chart's speeds [ft/min]",
                  "table_chart_speeds_fpm": "climb table at the chart's speeds [ft/min]",
                  "chart_over_table": "chart asks / climb table", "table_total_m": "total the climb table gives [m]",
                  "manual_total_50ft_m": "manual: total over 50 ft [m]",
                  "jsbsim_c172m_screen_50ft_m": "JSBSim c172m: over 50 ft [m]",
                  TABLE_TOTAL_ERROR: "c172m vs the climb table's total [%]",
                  "c172m_air_segment_fpm": "c172m along its air segment [ft/min]",
                  "table_air_segment_fpm": "climb table along c172m's air segment [ft/min]",
                  "table_total_ge_m": "total the climb table gives in ground effect [m]",
                  TABLE_TOTAL_GE_ERROR: "c172m vs the climb table's total in ground effect [%]",
                  "c172m_vs_manual_total_pct": "c172m vs manual total [%]"}
#: ``sheets.air_table``'s columns as printed
AIR_HEADERS = {"pressure_altitude_ft": "pressure altitude [ft]", "oat_c": "OAT [C]",
               "chart_air_m": "chart's air distance [m]", "c172m_air_m": "c172m air distance [m]",
               AIR_VS_CHART: "c172m air vs chart [%]", "energy_gain_m": "energy height gained [m]",
               "energy_closure_pct": "energy closure [%]",
               GROUND_EFFECT_SHARE: "its ground effect shortens it by [%]",
               EQ10_SHARE: "Eq. (10) instead would lengthen it by [%]",
               LIFT_SHARE: "lift not weight: lengthens it by [%]",
               "best_technique_air_m": "best technique out of ground effect [m]",
               THRUST_TO_CHART: "thrust to fly the chart's air [%]",
               GROUND_WITH_THRUST: "that thrust's ground roll change [%]",
               "power_change_pct": "engine power, lift-off to 50 ft [%]"}

MANUAL_ROW = "Against the flight manual: the 172M chart's sea-level row, 2300 lb, short field"
MANUAL_RULES = "Against the flight manual: its wind and grass rules, as factors on the no-wind paved distance"


def add(rep: Report, processes: int | None, case_timeout_s: float, aircraft_root: str | Path | None) -> None:
    section = manual.build(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
    rep.failed += section.failed
    rep.tables[MANUAL_ROW] = section.row
    rep.headers[MANUAL_ROW] = _row_headers()
    rep.notes[MANUAL_ROW] = (
        "The JSBSim aircraft lift off and pass 50 ft; the hand methods end at the manual's lift-off speed, 52 KIAS "
        "= 56.4 KCAS by its airspeed calibration: (a) the document's aeroplane and m-file thrust, (b) c172m's polar "
        "and the thrust its propeller produced in that cell. c172m is calibrated on this row's ground rolls, its "
        "totals over 50 ft and the chart's lift-off speed (three constants, aircraft/c172m/README.md). "
        "c172_roll flies the document's polar (C_D0 = 0.10) and c172p is the jsbsim package's model, all three at the "
        "chart's 2300 lb (c172m's and c172_roll's cells are their sheets' sea-level cells below, flown once for both).")
    rep.manual = manual_paragraphs(section)
    add_sheets(rep, processes, case_timeout_s, aircraft_root)
    rep.tables[MANUAL_RULES] = section.rules
    rep.headers[MANUAL_RULES] = _rules_headers()
    rep.notes[MANUAL_RULES] = (
        "The chart's notes: -10 % per 9 kt of headwind, +10 % per 2 kt of tailwind up to 10 kt, +15 % of the ground "
        "roll on dry grass (Table 2 grass, mu = 0.05, here). Each factor is the distance with the wind or grass over "
        "the one without, at sea level, 15 C, the wind as it blows. A manual's rule is meant to be conservative: a "
        "factor below the manual's for headwind and grass, and above it never, means the rule is on the safe side.")


SHEET_ENERGY = "The 172M sheet in energy terms: the excess power its air distance asks, against the climb table's"
SHEET_CLIMB = "c172m's rate of climb against the 172M climb table (standard temperature)"
SHEET_AIR = "c172m's air segment (lift-off to 50 ft) per cell of the 172M sheet, as an energy budget"


def sheet_title(aircraft: str, manual_sheet: str, quantity: str) -> str:
    """The title of one of the section's page tables: an aircraft, its manual's sheet, one quantity."""
    return f"{aircraft} against its own manual's sheet ({manual_sheet}): {QUANTITIES[quantity]} vs the chart [%]"


def _sheet_pages(rep: Report, section: SheetSection) -> None:
    """Each aircraft's errors against its own sheet as the manual's page (``harness.reconcile.validate``, as
    ``harness validate`` shows them): a small table per weight and quantity, and a heatmap figure per aircraft
    on its own colour scale."""
    first = True
    for aircraft, rows in section.pages.items():
        sheet_names = dict(zip(section.cells.loc[section.cells["aircraft"] == aircraft, "weight_lb"],
                               section.cells.loc[section.cells["aircraft"] == aircraft, "manual"], strict=True))
        for (weight_lb, quantity), table in validate.page_tables(rows).items():
            title = sheet_title(aircraft, sheet_names[weight_lb], quantity)
            rep.tables[title] = table
            if first:
                rep.notes[title] = _sheet_note()
                first = False
        manuals = ", ".join(dict.fromkeys(sheet_names.values()))
        rep.figures[f"manual_sheet_{aircraft}"] = (
            f"{aircraft} against its own manual's sheet ({manuals}), every cell flown: JSBSim's ground roll and "
            f"total over 50 ft against the chart's [%], pressure altitude down, OAT across, on its own colour "
            f"scale centred on 0 (a cell not flown shows '-').",
            figures.chart_error_maps(rows, f"{aircraft} against its own manual ({manuals}) [%]"))


def _sheet_note() -> str:
    return (
        "Each cell is JSBSim against the chart, in %: the lift-off distance against the chart's ground roll, the "
        "distance to 50 ft against its total, pressure altitude down and OAT across as the manual prints them "
        "(`harness validate` writes the same per cell, with the distances and the times). "
        "c172m and c172_roll at 2300 lb against the 172M chart (flaps up, lift-off 52 KIAS, 59 KIAS at 50 ft), "
        "c172p at 2400 lb against the 172P chart (flaps 10 deg, 51 and 56 KIAS), each flying its manual's "
        "speeds. c172m's three constants were fitted on the sea-level row of its sheet only; the rows above are "
        "evidence. c172p is the jsbsim package's model as it is: nothing is tuned on it. Its generic pilot "
        "rotates at the manual's lift-off speed to a fixed 8 deg attitude and lifts off about 4-5 kt above the "
        "manual's speed, which lengthens its ground roll. '-': a cell the chart does not print, or one that "
        "failed (listed as failed). "
        f"c172_roll, the document's aeroplane, flies the sea-level row only (above it its C_D0 = 0.10 cannot climb "
        f"to 50 ft); the rest of its sheet is one `{sheets.rest_of_sheet_command('c172_roll')}` away.")


def add_sheets(rep: Report, processes: int | None, case_timeout_s: float, aircraft_root: str | Path | None) -> None:
    section = sheets.build(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
    # the manual's sea-level row flies c172m's and c172_roll's sea-level cells: a failed one is listed once
    rep.failed += [f for f in section.failed if f not in rep.failed]
    _sheet_pages(rep, section)
    rep.tables[SHEET_CLIMB] = section.climbs
    rep.headers[SHEET_CLIMB] = CLIMB_HEADERS
    rep.notes[SHEET_CLIMB] = (
        "Steady climbs at the table's speeds (KIAS through the manual's airspeed calibration), started in the air "
        "below each row's altitude and measured in a band of 500 ft around it where the speed is held; the table "
        "is taken at the mean height flown. Not fitted.")
    rep.tables[SHEET_ENERGY] = section.energy
    rep.headers[SHEET_ENERGY] = ENERGY_HEADERS
    rep.notes[SHEET_ENERGY] = (
        "Excess power (T - D) v / W in ft/min. The chart's air distance (total minus ground roll) asks for the "
        "energy height from 52 KIAS on the runway to 59 KIAS at 50 ft over its length (analytic/energy.py). The "
        "climb table gives it at Vy (rate of climb times 1 + (v/g) dv/dh at constant CAS); c172m's own polar "
        "(out of ground effect, lift = weight) and propeller carry it to the chart's speeds and the cell's "
        "temperature. 'Total the climb table gives' is the chart's ground roll plus the air distance at that "
        "excess power. It has no ground effect: c172m's own air segment, which accelerates in ground effect "
        "before it climbs, is shorter than that estimate.")
    rep.tables[SHEET_AIR] = section.air
    rep.headers[SHEET_AIR] = AIR_HEADERS
    rep.notes[SHEET_AIR] = (
        "Each run's work of thrust (T cos alpha) and drag along the path, lift-off to 50 ft, against the energy "
        "height it gained (harness/sim/record/air_segment.py): 'energy closure' checks the books. The candidates for "
        "missing physics, each as the part of the air distance it moves at first order (an energy gained elsewhere "
        "takes the segment's mean excess power): c172m's ground effect (the lifting-line law, not the document's "
        "Eq. (10): c172m's README), the Eq. (10) law instead, the induced drag of a lift other than the weight "
        "(the pull-up and the climb angle), and the engine's power from lift-off to 50 ft (the mixture). 'Best "
        "technique' is the shortest air distance any way of flying from the lift-off to the 50 ft speed could "
        "take with c172m's steady climb gradient out of ground effect. 'Thrust to fly the chart's air' is the "
        "uniform change of thrust that would give the chart's air distance; the ground roll the same change "
        "would give is beside it, against a chart whose ground roll c172m already meets.")
    rep.manual += sheet_paragraphs(section)


def manual_paragraphs(section: ManualSection) -> list[str]:
    """The section in sentences, written from its numbers."""
    row, rules = section.row, section.rules
    if row.empty:
        return []
    manual_g = row["manual_ground_roll_m"]
    out = ["Against the flight manual's sea-level row (2300 lb, short field): "
           + "; ".join(f"JSBSim {a} lifts off {span_pct(row[f'jsbsim_{a}_liftoff_vs_manual_pct'])} from the chart's "
                       f"ground roll and passes 50 ft {span_pct(row[f'jsbsim_{a}_screen_50ft_vs_manual_pct'])} "
                       f"from its total" for a in manual.AIRCRAFT) + "."]
    if "manual_air_excess_power_fpm" in row:
        need = row["manual_air_excess_power_fpm"]
        oat, air = row["oat_c"].to_numpy(dtype=float), row["manual_air_m"].to_numpy(dtype=float)
        at_standard = float(chart_excess_power_fpm(STANDARD_OAT_C, np.interp(STANDARD_OAT_C, oat, air)))
        f = poh_c172m_figures()
        out.append(f"The chart's air distance (total over 50 ft minus ground roll) needs a mean specific excess power "
                   f"(T - D) v / W of {at_standard:.0f} ft/min at {STANDARD_OAT_C:g} C (the row: {need.min():.0f} to "
                   f"{need.max():.0f} ft/min from 0 to 40 C), from {f['liftoff_kias']:g} KIAS at lift-off to "
                   f"{f['speed_50ft_kias']:g} KIAS at 50 ft. The manual's maximum rate of climb at sea level and "
                   f"{STANDARD_OAT_C:g} C, {f['max_climb_sl_fpm']:g} ft/min at {f['max_climb_sl_kias']:g} KIAS, "
                   f"is the most the aircraft has out of ground effect at any speed. c172m's air distance is "
                   f"{span_pct(row['jsbsim_c172m_air_vs_manual_pct'])} from the chart's.")
    methods = [(m, tag) for tag in TAGS for m in registry.judged_ids() if hand_column(m, tag, "s_m") in row]
    if methods:
        out.append("The hand methods, ending at the manual's lift-off speed, against the chart's ground roll: "
                   + "; ".join(f"{LABELS[m]} ({tag}) "
                               f"{span_pct(100.0 * (row[hand_column(m, tag, 's_m')] / manual_g - 1.0))}"
                               for m, tag in methods) + ".")
    if not rules.empty:
        wind = rules[rules["case"] != "dry grass"]
        flown = wind[np.isfinite(wind["jsbsim_c172m_liftoff_factor"].to_numpy(dtype=float))]
        safe = flown["jsbsim_c172m_liftoff_factor"] <= flown["manual_ground_roll_factor"] + 1e-9
        missing = [c for c in wind["case"] if c not in set(flown["case"])]
        out.append("The chart's wind rules against c172m's ground roll: "
                   + ", ".join(f"{c}: manual {m:.2f}, c172m " + (f"{j:.2f}" if np.isfinite(j) else "not a take-off")
                               for c, m, j in zip(rules["case"], rules["manual_ground_roll_factor"],
                                                  rules["jsbsim_c172m_liftoff_factor"], strict=True))
                   + f". The rule is on the safe side (longer than c172m) in {int(safe.sum())} of {len(flown)} wind "
                     f"cases flown"
                   + (f" ({', '.join(missing)}: not a take-off, see the failed cases)" if missing else "")
                   + ".")
    return out


def sheet_paragraphs(section: SheetSection) -> list[str]:
    cells, energy, climbs = section.cells, section.energy, section.climbs
    out = []
    for a in dict.fromkeys(cells["aircraft"]):
        mine = cells[cells["aircraft"] == a]
        which = "sea-level row" if a in SEA_LEVEL_ONLY else "whole sheet"
        out.append(f"Against its own manual's {which} ({mine['manual'].iloc[0]}, {len(mine)} cells): JSBSim {a} "
                   f"lifts off {span_pct(mine['liftoff_vs_manual_pct'])} from the chart's ground roll and passes "
                   f"50 ft {span_pct(mine['screen_50ft_vs_manual_pct'])} from its total.")
    if not climbs.empty:
        out.append(f"c172m's rate of climb at the 172M climb table's speeds, standard temperature, sea level to "
                   f"{CLIMB_TOP_FT:g} ft: {span_pct(climbs['c172m_vs_table_pct'])} from the table.")
    if not energy.empty:
        asks = energy["chart_over_table"]
        out.append(f"The 172M chart's air distance asks for {asks.min():.2f} to {asks.max():.2f} times the excess "
                   f"power the climb table gives at the chart's speeds ({int((asks > 1.0).sum())} of {len(asks)} "
                   f"cells ask for more). c172m's total over 50 ft is {span_pct(energy[TABLE_TOTAL_ERROR])} "
                   f"from the total the climb table gives (the chart's ground roll plus the air distance at the climb "
                   f"table's excess power, out of ground effect), and {span_pct(energy[TABLE_TOTAL_GE_ERROR])} from "
                   f"that total in ground effect (the climb table's excess power carried to the chart's speeds by "
                   f"c172m's air segment as flown).")
    air = section.air
    if air is not None and not air.empty:
        out.append(f"c172m's air distance (lift-off to 50 ft) is {span_pct(air[AIR_VS_CHART])} from the chart's. "
                   f"Its energy budget closes to {span_pct(air['energy_closure_pct'])} (work of thrust and drag "
                   f"against the energy height gained). The candidates for the rest, measured on each run: "
                   f"its lifting-line ground effect shortens the air distance by {span_pct(air[GROUND_EFFECT_SHARE])} "
                   f"(the document's Eq. (10) would have lengthened it by {span_pct(air[EQ10_SHARE])}); flying a lift "
                   f"other than the weight (the pull-up, the climb angle) lengthens it by {span_pct(air[LIFT_SHARE])}; "
                   f"the engine's power changes by {span_pct(air['power_change_pct'])} from "
                   f"lift-off to 50 ft (the mixture set for the field holds); a thrust "
                   f"{span_pct(air[THRUST_TO_CHART])} higher "
                   f"would fly the chart's air distance but would also change the ground roll by "
                   f"{span_pct(air[GROUND_WITH_THRUST])}, where c172m's ground roll now lies within "
                   f"{span_pct(section.cells.loc[section.cells['aircraft'] == 'c172m', 'liftoff_vs_manual_pct'])} "
                   f"of the chart's.")
    return out
