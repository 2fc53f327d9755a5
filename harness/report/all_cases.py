"""Every case of the matrix: the distances, each method's error spread, the closest method, the gap budget
of the matched ODE against JSBSim, the waterfall from the document's 306 m, and the explanation in words."""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from analytic import LABELS, ode_reference
from analytic.registry import hand_ids
from harness.reconcile.matrix import DOCUMENT_NUMERICAL_M, POH_M
from harness.report.core import (
    BUILTIN,
    document_of,
    find_case,
    jsbsim_s,
    matched_of,
    method_s,
    run_of,
    series_column,
    series_header,
)
from harness.report.document_example import BILD7_RATIOS, wind_paragraph

if TYPE_CHECKING:
    from harness.reconcile.matrix import CaseResult
    from harness.report.core import Report


#: the columns that name a case of the matrix tables
MATRIX_INDEX = ["aircraft", "surface", "headwind_kt"]
#: the matrix tables' series: JSBSim's events, then each hand method and the ODE, (b) and (a)
MATRIX_SERIES = ([("jsbsim_v_lof_crossing", None), ("jsbsim_liftoff", None)]
                 + [(m, tag) for tag in ("b", "a") for m in (*hand_ids(), "ode")])


def matrix_headers(quantity: str) -> dict[str, str]:
    """``matrix_table``'s columns as printed: the case's keys, then the series' names (the quantity is in the title)."""
    return {**{c: c for c in MATRIX_INDEX},
            **{series_column(m, tag, quantity): series_header(m, tag) for m, tag in MATRIX_SERIES}}


def matrix_table(cases: pd.DataFrame, quantity: str = "s_m") -> pd.DataFrame:
    """Every case, JSBSim's crossing and lift-off beside each hand method (b) and (a): ``quantity`` s_m or t_s.

    Columns: ``MATRIX_INDEX``, then a column per series (``series_column``: ``jsbsim_liftoff_s_m``,
    ``ode_b_s_m``, ...; ``matrix_headers``).
    """
    ok = cases[cases.method != "failed"]
    keep = ok[ok.method.isin(("jsbsim_v_lof_crossing", "jsbsim_liftoff", *hand_ids(), "ode"))].copy()
    keep["column"] = np.where(keep.thrust_model == "jsbsim", keep.method + f"_{quantity}",
                              keep.method + f"_a_{quantity}")
    keep.loc[keep.method.isin((*hand_ids(), "ode")) & (keep.thrust_model == "jsbsim"), "column"] = (
        keep.method + f"_b_{quantity}")
    wide = keep.pivot_table(index=MATRIX_INDEX, columns="column", values=quantity, sort=False).reset_index()
    return wide[[c for c in matrix_headers(quantity) if c in wide.columns]]


#: ``gap_waterfall``'s columns as printed
WATERFALL_HEADERS = {"step": "step", "s_m": "s [m]", "change_m": "change [m]"}
#: the explanation's steps as printed: the waterfall with why, one line a step
EXPLANATION_HEADERS = {**WATERFALL_HEADERS, "why": "why"}


def gap_waterfall(r: CaseResult) -> pd.DataFrame:
    """306 m of the document down to JSBSim's lift-off, step by step, for one case.

    Columns (``WATERFALL_HEADERS``): ``step`` (as printed), ``s_m`` the distance after it, ``change_m`` what it
    changed.
    """
    doc_case, matched = document_of(r), matched_of(r)
    s_doc = DOCUMENT_NUMERICAL_M.get((r.case.surface, r.case.headwind_kt), np.nan)
    s_a = method_s(r, "ode", "document")                      # computed once, by compare()
    s_thrust = float(ode_reference(replace(doc_case, thrust=matched.thrust)).s_m)
    s_b = r.budget["ode_matched_m"]
    s_cross, s_lof = jsbsim_s(r), jsbsim_s(r, "liftoff")
    steps = [
        ("document, numerical integration (printed)", s_doc, np.nan),
        ("this project's ODE, m-file model (a)", s_a, s_a - s_doc),
        ("... with the thrust JSBSim's propeller produced", s_thrust, s_thrust - s_a),
        ("... and attitude, wing height, g, rho as in JSBSim: ODE (b)", s_b, s_b - s_thrust),
        ("JSBSim, to the v_LOF crossing", s_cross, s_cross - s_b),
        ("JSBSim, to lift-off (rotation at v_R, lift-off dynamics)", s_lof, s_lof - s_cross),
    ]
    return pd.DataFrame(steps, columns=list(WATERFALL_HEADERS))


#: ``method_spread``'s columns as printed
SPREAD_HEADERS = {"method": "method", "thrust_model": "thrust_model",
                  **{f"{what}_{stat}_pct": f"{what} {words} [%]" for what in ("distance", "time")
                     for stat, words in (("min", "min"), ("max", "max"), ("mean_abs", "mean |error|"))}}


def method_spread(cases: pd.DataFrame) -> pd.DataFrame:
    """Per hand method and thrust model: the range of its distance and time errors against JSBSim's v_LOF crossing.

    Columns (``SPREAD_HEADERS``): ``method``, ``thrust_model``, then per quantity (``distance``, ``time``)
    ``{quantity}_min_pct``, ``{quantity}_max_pct`` and ``{quantity}_mean_abs_pct`` (the mean |error|).
    """
    ok = cases[cases.method.isin((*hand_ids(), "ode23", "ode"))]
    out = {}
    for column, what in (("ds_vs_jsbsim_pct", "distance"), ("dt_vs_jsbsim_pct", "time")):
        g = ok.groupby(["method", "thrust_model"], sort=False)[column]
        out[f"{what}_min_pct"] = g.min()
        out[f"{what}_max_pct"] = g.max()
        out[f"{what}_mean_abs_pct"] = g.apply(lambda x: x.abs().mean())
    return pd.DataFrame(out).reset_index()


#: the gap budget's parts (``compare.gap_budget``'s keys), as the budget table and its note name them
BUDGET_COMPONENTS = {"from_aero_coefficients_m": "lift/drag as recorded",
                     "from_gear_friction_m": "gear force as recorded",
                     "from_non_quasi_steady_m": "not a function of speed"}
#: ``budget_table``'s columns as printed
BUDGET_HEADERS = {"aircraft": "aircraft", "case": "case", "ode_b_m": "ODE (b) [m]",
                  **{c: f"{words} [m]" for c, words in BUDGET_COMPONENTS.items()},
                  "jsbsim_v_lof_crossing_m": "JSBSim v_LOF crossing [m]",
                  "ode_b_minus_jsbsim_pct": "ODE (b) - JSBSim [%]"}


def budget_table(results: Iterable[CaseResult]) -> pd.DataFrame:
    """The gap budget of every case: where the (b) reference ODE and JSBSim part.

    Columns (``BUDGET_HEADERS``): ``aircraft``, ``case``, ``ode_b_m``, the parts (``BUDGET_COMPONENTS``),
    ``jsbsim_v_lof_crossing_m`` and ``ode_b_minus_jsbsim_pct``.
    """
    rows = []
    for r in results:
        if r.ok:
            b = r.budget
            rows.append({"aircraft": r.case.aircraft, "case": r.case.label, "ode_b_m": b["ode_matched_m"],
                         **{c: b[c] for c in BUDGET_COMPONENTS}, "jsbsim_v_lof_crossing_m": b["jsbsim_m"],
                         "ode_b_minus_jsbsim_pct": 100.0 * (b["ode_matched_m"] / b["jsbsim_m"] - 1.0)})
    return pd.DataFrame(rows)


def budget_note(budget: pd.DataFrame) -> str:
    """How close the (b) ODE comes to JSBSim per aircraft, and which force explains the rest."""
    parts = ["Each column replaces one modelled force of the (b) ODE by the force JSBSim recorded (over "
             "ground speed); the last is what is not a function of speed (attitude, gear, propeller transients)."]
    for aircraft, grp in budget.groupby("aircraft", sort=False):
        worst = grp.loc[grp["ode_b_minus_jsbsim_pct"].abs().idxmax()]
        biggest = max(BUDGET_COMPONENTS, key=lambda c: abs(worst[c]))
        parts.append(f"{aircraft}: the (b) ODE within {abs(worst['ode_b_minus_jsbsim_pct']):.2f} % of JSBSim in all "
                     f"its cases; in the worst ({worst['case']}) the largest part is '{BUDGET_COMPONENTS[biggest]}' "
                     f"({worst[biggest]:+.2f} m).")
    return " ".join(parts)



#: ``closest_methods``'s columns as printed
CLOSEST_HEADERS = {"aircraft": "aircraft", "surface": "surface", "headwind_kt": "headwind_kt",
                   "closest_a": "closest (a)", "closest_b": "closest (b)"}


def closest_methods(cases: pd.DataFrame) -> pd.DataFrame:
    """Per case, the hand method closest to JSBSim's v_LOF crossing with each thrust model: ``closest_a`` and
    ``closest_b`` as printed (the method's label and its error, or "none lifts off"; ``CLOSEST_HEADERS``)."""
    rows = []
    ok = cases[cases.method.isin(hand_ids())]
    for (aircraft, surface, wind), grp in ok.groupby(["aircraft", "surface", "headwind_kt"], sort=False):
        row = {"aircraft": aircraft, "surface": surface, "headwind_kt": wind}
        for tm, tag in (("document", "a"), ("jsbsim", "b")):
            sub = grp[(grp.thrust_model == tm) & grp.ds_vs_jsbsim_pct.notna()]
            if sub.empty:
                row[f"closest_{tag}"] = "none lifts off"
                continue
            best = sub.loc[sub.ds_vs_jsbsim_pct.abs().idxmin()]
            row[f"closest_{tag}"] = f"{LABELS[best.method]} ({best.ds_vs_jsbsim_pct:+.1f} %)"
        rows.append(row)
    return pd.DataFrame(rows)



def explanation(report: Report, waterfall: pd.DataFrame, spread: pd.DataFrame, closest: pd.DataFrame) -> list[str]:
    r = find_case(report.results, *BUILTIN)
    if r is None:
        return ["The built-in case (c172_roll, concrete, no wind) failed, so no explanation can be written."]
    w = dict(zip(waterfall["step"], waterfall["s_m"], strict=True))
    ch = dict(zip(waterfall["step"], waterfall["change_m"], strict=True))
    keys = list(w)
    s_doc, s_a, s_t, s_b, s_x, s_l = (w[k] for k in keys)
    run, document = run_of(r), document_of(r)
    liftoff = run.events["liftoff"]
    if liftoff is None:
        raise ValueError(f"{r.case.label}: events: the run has no lift-off to explain")
    static = run.timehistory[(run.timehistory.phase == 1) & (run.timehistory.t_s > -1.0)].thrust_n.mean()
    v_lof_cas = run.timehistory.loc[run.timehistory.t_s.sub(liftoff["t_s"]).abs().idxmin(), "vcas_mps"]
    doc_static = float(document.thrust(0.0, 0.0, document.rho_kgm3))
    why = [
        "the document's own numerical integration of its m-file model (section 11)",
        "the same model integrated here: the document reproduced",
        f"the thrust JSBSim's propeller gave in the run: {static / 1000:.2f} kN static against the m-file's "
        f"{doc_static / 1000:.1f} kN, "
        + ("which falls faster with speed (T = eta P / (v_G + v_Jet/2)) and delivers less over the roll"
           if ch[keys[2]] < 0 else "which delivers more over the roll"),
        "the attitude, wing height, gravity and density JSBSim had: ODE (b), the hand methods' best input",
        f"the quasi-steady force model against JSBSim's 6-DOF roll, {100 * ch[keys[4]] / s_x:+.3f} %: what the "
        "harness measures of the methods",
        f"rotation at v_R = v_LOF and lift-off at {v_lof_cas:.1f} m/s CAS, past where the document's s_G ends (the "
        f"POH prints {POH_M[('concrete', 0.0)]:.0f} m)",
    ]
    report.explanation_steps = waterfall.assign(why=why)
    out = [f"JSBSim's c172_roll, the document's aeroplane with the same polar, mass and friction, reaches v_LOF = "
           f"{run.conditions.v_lof_cas_mps:.1f} m/s after {s_x:.1f} m and lifts off after {s_l:.1f} m; the table "
           f"above goes there from the document's {s_doc:.0f} m (its ODE (a) {s_a:.1f} m, with JSBSim's thrust "
           f"{s_t:.1f} m, ODE (b) {s_b:.1f} m), one step a row."]
    b = spread[spread.thrust_model == "jsbsim"].set_index("method")
    a = spread[spread.thrust_model == "document"].set_index("method")
    n_cases = len(report.cases[report.cases.method == "jsbsim_v_lof_crossing"])
    out.append(
        "Method approximation, isolated by the matched thrust (b) over the "
        f"{n_cases} cases: " + "; ".join(
            f"{LABELS[m]} {b.loc[m, 'distance_min_pct']:+.1f} to {b.loc[m, 'distance_max_pct']:+.1f} %"
            for m in hand_ids() if m in b.index)
        + f"; the ODE {b.loc['ode', 'distance_min_pct']:+.2f} to {b.loc['ode', 'distance_max_pct']:+.2f} %. "
        "With the m-file thrust (a) "
        "the same methods are off by " + "; ".join(
            f"{LABELS[m]} {a.loc[m, 'distance_min_pct']:+.0f} to {a.loc[m, 'distance_max_pct']:+.0f} %"
            for m in hand_ids() if m in a.index)
        + ": there the thrust model, not the method, decides.")
    wind = wind_paragraph(report.tables[BILD7_RATIOS])
    if wind:
        out.append(wind)
    for tag in ("a", "b"):
        counts = closest[f"closest_{tag}"].str.extract(r"^(.*) \(")[0].dropna().value_counts()
        out.append(f"Closest hand method to JSBSim's v_LOF crossing with "
                   f"{'the m-file thrust' if tag == 'a' else 'matched thrust'} "
                   f"({tag}): "
                   + ", ".join(f"{name} in {n} of {len(closest)} cases" for name, n in counts.items()) + ".")
    return out


MATRIX = "All cases: s_G [m], JSBSim and the hand methods, (b) matched and (a) m-file thrust"
MATRIX_TIME = "All cases: time to v_LOF [s], JSBSim and the hand methods, (b) matched and (a) m-file thrust"
WATERFALL = "From the document's 306 m to JSBSim's lift-off (c172_roll, concrete, no wind)"
SPREAD = "Error of each method against JSBSim's v_LOF crossing, over all cases"
CLOSEST = "Closest hand method per case"
BUDGET = "Gap budget: the (b) ODE against JSBSim, per case"


def add_matrix(rep: Report, frame: pd.DataFrame) -> None:
    rep.tables[MATRIX] = matrix_table(frame)
    rep.headers[MATRIX] = matrix_headers("s_m")
    rep.tables[MATRIX_TIME] = matrix_table(frame, "t_s")
    rep.headers[MATRIX_TIME] = matrix_headers("t_s")
    rep.notes[MATRIX_TIME] = (
        "Seconds from brake release. JSBSim's to its v_LOF crossing and to lift-off; each hand method's to the end "
        "of its s_G at v_LOF: Eq. (5)'s from its constant excess thrust (t = m (v_LOF - v_W) / T_excess), Eq. (15)'s "
        "from a constant acceleration to its 1.2 v_S (t = 2 s_G / 1.2 v_S), Eq. (23)'s in closed form, Euler's "
        "interpolated in its last step, the ODEs' event time. The errors against JSBSim's crossing, per method over "
        "the cases, are in the spread table below.")


def add_analysis(rep: Report, builtin: CaseResult, results: Iterable[CaseResult], frame: pd.DataFrame) -> list[str]:
    """The waterfall, spread, closest methods and gap budget; returns the explanation's sentences."""
    waterfall = gap_waterfall(builtin)
    rep.tables[WATERFALL] = waterfall
    rep.headers[WATERFALL] = WATERFALL_HEADERS
    spread = method_spread(frame)
    rep.tables[SPREAD] = spread
    rep.headers[SPREAD] = SPREAD_HEADERS
    closest = closest_methods(frame)
    rep.tables[CLOSEST] = closest
    rep.headers[CLOSEST] = CLOSEST_HEADERS
    budget = budget_table(results)
    rep.tables[BUDGET] = budget
    rep.headers[BUDGET] = BUDGET_HEADERS
    rep.notes[BUDGET] = budget_note(budget)
    return explanation(rep, waterfall, spread, closest)
