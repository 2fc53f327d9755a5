"""The answer the report opens with: how far each hand method can be trusted, in one table.

For each hand method, its error band (smallest and largest error over the cases flown) in distance and
in time to v_LOF against JSBSim's v_LOF crossing, with the run's own thrust (b) and with the
document's m-file propeller (a), and its band against the flight manual's ground roll where the
aircraft has one; then one plain sentence per method. The same table opens each what-if page, over
the what-if's own cases.

The frames read are long, one row per case x method (``cases.csv``, a what-if's ``cases.csv``):
``method``, ``thrust_model``, ``s_m``, ``t_s``, and columns naming the case.
"""
import numpy as np
import pandas as pd

import analytic
from analytic import LABELS

#: the hand methods in the document's order, then the references (compare()'s names)
METHODS = tuple(analytic.METHODS)
CROSSING = "jsbsim_v_lof_crossing"
TITLE = "The answer: how far each hand method can be trusted (error bands against JSBSim and the flight manual)"
NOT_FLOWN = "-"


def columns_read(case_columns):
    """The columns ``errors`` reads: a what-if of 100 000 cases copies these, not every column."""
    return list(dict.fromkeys(list(case_columns) + ["method", "thrust_model", "s_m", "t_s"]))


def errors(frame, case_columns):
    """Per case and hand method: ``ds_pct`` and ``dt_pct`` against the JSBSim v_LOF crossing of that case.

    Failed cases and methods that did not lift off are left out (they have no number to band).
    """
    ok = frame.loc[frame["method"].isin(METHODS + (CROSSING,)), columns_read(case_columns)]
    crossing = ok[ok["method"] == CROSSING][list(case_columns) + ["s_m", "t_s"]]
    hand = ok[ok["method"].isin(METHODS)].merge(crossing, on=list(case_columns), suffixes=("", "_jsbsim"))
    hand = hand.assign(ds_pct=100.0 * (hand["s_m"] / hand["s_m_jsbsim"] - 1.0),
                       dt_pct=100.0 * (hand["t_s"] / hand["t_s_jsbsim"] - 1.0))
    return hand[np.isfinite(hand["ds_pct"]) & np.isfinite(hand["dt_pct"])][
        list(case_columns) + ["method", "thrust_model", "ds_pct", "dt_pct"]]


def band_text(values, digits=1):
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if not len(values):
        return NOT_FLOWN
    lo, hi = values.min(), values.max()
    return f"{lo:+.{digits}f} to {hi:+.{digits}f}"


def table(jsbsim_errors, manual_errors=None, manual_name="the flight manual"):
    """The answer table: one row per method.

    ``jsbsim_errors``: ``errors()``'s rows (any number of sources concatenated). ``manual_errors``:
    rows of ``method``, ``thrust_model``, ``ds_pct`` against the manual's ground roll, or None.
    """
    rows = []
    for m in METHODS:
        row = {"method": LABELS[m]}
        for thrust, tag in (("jsbsim", "(b)"), ("document", "(a)")):
            mine = jsbsim_errors[(jsbsim_errors["method"] == m) & (jsbsim_errors["thrust_model"] == thrust)]
            row[f"{tag} distance vs JSBSim [%]"] = band_text(mine["ds_pct"], 2 if m == "ode" else 1)
            row[f"{tag} time vs JSBSim [%]"] = band_text(mine["dt_pct"], 2 if m == "ode" else 1)
            row[f"_{tag} n"] = len(mine)
        if manual_errors is not None:
            for thrust, tag in (("jsbsim", "(b)"), ("document", "(a)")):
                mine = manual_errors[(manual_errors["method"] == m) & (manual_errors["thrust_model"] == thrust)]
                row[f"{tag} vs {manual_name} [%]"] = band_text(mine["ds_pct"])
        rows.append(row)
    return pd.DataFrame(rows)


def sentences(answer, n_cases, manual_name="the flight manual"):
    """One plain sentence per method, from the answer table's own bands."""
    out = []
    for r in answer.to_dict("records"):
        text = f"{r['method']}: "
        b_d, b_t = r["(b) distance vs JSBSim [%]"], r["(b) time vs JSBSim [%]"]
        if b_d == NOT_FLOWN:
            text += "no case lifted off with the run's own thrust"
        else:
            text += (f"with the run's own thrust, aerodynamics and friction (b) its distance is {b_d} % and its time "
                     f"{b_t} % from JSBSim's v_LOF crossing")
        a_d = r["(a) distance vs JSBSim [%]"]
        if a_d != NOT_FLOWN:
            text += (f"; with the document's propeller model (a) {a_d} % in distance and "
                     f"{r['(a) time vs JSBSim [%]']} % in time")
        manual = r.get(f"(b) vs {manual_name} [%]")
        if manual and manual != NOT_FLOWN:
            text += f"; against {manual_name}'s ground roll {manual} % (b), {r[f'(a) vs {manual_name} [%]']} % (a)"
        out.append(text + f" (over {r['_(b) n']} of the {n_cases} cases).")
    return out


def manual_errors_from_row(row_table):
    """The hand methods against the manual's ground roll, from the flight-manual section's sea-level row."""
    rows = []
    for m in METHODS:
        for thrust, tag in (("jsbsim", "b"), ("document", "a")):
            column = f"{LABELS[m]} ({tag}) [m]"
            if column in row_table:
                pct = 100.0 * (row_table[column] / row_table["manual: ground roll [m]"] - 1.0)
                rows += [{"method": m, "thrust_model": thrust, "ds_pct": float(v)} for v in pct]
    return pd.DataFrame(rows, columns=["method", "thrust_model", "ds_pct"])


def add(rep, sources, manual_row=None, manual_name="the 172M manual"):
    """The answer table and its sentences, from ``sources``: ``[(long frame, case columns), ...]``."""
    found = [errors(frame, columns) for frame, columns in sources if len(frame)]
    jsbsim = pd.concat(found, ignore_index=True) if found else errors(pd.DataFrame(
        columns=["method", "thrust_model", "s_m", "t_s", "case"]), ["case"])
    n_cases = sum(int((frame["method"] == CROSSING).sum()) for frame, _ in sources if len(frame))
    manual = manual_errors_from_row(manual_row) if manual_row is not None and len(manual_row) else None
    rep.answer = table(jsbsim, manual, manual_name)
    rep.answer_sentences = sentences(rep.answer, n_cases, manual_name)
    rep.notes[TITLE] = (
        f"Over {n_cases} JSBSim take-offs (the matrix of the document's example and c172m over density altitude). "
        "The band is the smallest and largest error: distance and time to v_LOF against JSBSim's v_LOF crossing "
        "(the hand methods' s_G ends at v_LOF). (b): each method fed the run's own thrust, aerodynamics and "
        "friction, so the band is the method's own approximation; (a): the document's m-file propeller, what a hand "
        "calculation without the aircraft's thrust data gives. Against the manual: c172m's methods, ending at the "
        "manual's lift-off speed, against the chart's ground roll (sea-level row, 2300 lb). The details follow.")


def shown(answer):
    """The table as printed: without the bookkeeping columns."""
    return answer[[c for c in answer.columns if not c.startswith("_")]]
