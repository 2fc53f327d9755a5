"""The answer the report opens with: how far each hand method can be trusted, in one table.

For each hand method, its error band (smallest and largest error over the cases flown) in distance and
in time to v_LOF against JSBSim's v_LOF crossing, with the run's own thrust (b) and with the
document's m-file propeller (a), and its band against the flight manual's ground roll where the
aircraft has one; then one plain sentence per method. The same table opens each what-if page, over
the what-if's own cases.

The frames read are long, one row per case x method (``cases.csv``, a what-if's ``cases.csv``):
``method``, ``thrust_model``, ``s_m``, ``t_s``, and columns naming the case.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from analytic import LABELS
from analytic.registry import registry_ids
from harness.reconcile.manual import hand_column
from harness.report.bands import NOT_FLOWN, band

CROSSING = "jsbsim_v_lof_crossing"
TITLE = "The answer: how far each hand method can be trusted (error bands against JSBSim and the flight manual)"
def columns_read(case_columns: Iterable[str]) -> list[str]:
    """The columns ``errors`` reads: a what-if of 100 000 cases copies these, not every column."""
    return list(dict.fromkeys([*case_columns, "method", "thrust_model", "s_m", "t_s"]))


def errors(frame: pd.DataFrame, case_columns: Sequence[str]) -> pd.DataFrame:
    """Per case and hand method: ``ds_pct`` and ``dt_pct`` against the JSBSim v_LOF crossing of that case.

    Failed cases and methods that did not lift off are left out (they have no number to band).
    """
    ok = frame.loc[frame["method"].isin((*registry_ids(), CROSSING)), columns_read(case_columns)]
    crossing = ok[ok["method"] == CROSSING][[*case_columns, "s_m", "t_s"]]
    hand = ok[ok["method"].isin(registry_ids())].merge(crossing, on=list(case_columns), suffixes=("", "_jsbsim"))
    hand = hand.assign(ds_pct=100.0 * (hand["s_m"] / hand["s_m_jsbsim"] - 1.0),
                       dt_pct=100.0 * (hand["t_s"] / hand["t_s_jsbsim"] - 1.0))
    return hand[np.isfinite(hand["ds_pct"]) & np.isfinite(hand["dt_pct"])][
        [*case_columns, "method", "thrust_model", "ds_pct", "dt_pct"]]


#: the answer's bands, one row per method x thrust model x basis x quantity: ``basis`` "jsbsim" (against
#: JSBSim's v_LOF crossing) or "manual" (against the flight manual's ground roll), ``quantity`` "distance" or
#: "time", ``err_min_pct`` and ``err_max_pct`` the smallest and largest error over the cases [%] (NaN where
#: none lifted off), ``n`` how many cases the band spans
BAND_COLUMNS = ["method", "thrust_model", "basis", "quantity", "err_min_pct", "err_max_pct", "n"]
#: the thrust models as the answer shows them: (b) the run's own, (a) the document's m-file propeller
TAGS = {"jsbsim": "(b)", "document": "(a)"}


@dataclass(frozen=True, eq=False)      # eq=False: == on a DataFrame has no single truth value
class Answer:
    """The answer table's numbers, keyed by machine names; ``shown`` gives the table as printed.

    Parameters
    ----------
    bands : DataFrame
        ``BAND_COLUMNS``: a row per method (``METHODS``) x thrust model x basis x quantity; the "manual"
        basis (distance only) where the manual's errors were given.
    manual_name : str
        How the headers and sentences name the manual of the "manual" basis.
    """

    bands: pd.DataFrame
    manual_name: str = "the flight manual"

    def band(self, method: str, thrust_model: str, basis: str = "jsbsim", quantity: str = "distance") -> pd.Series:
        """The band's row (a Series of ``BAND_COLUMNS``); ValueError where the answer has none (the "manual"
        basis of an answer given no manual: ``has_manual``)."""
        b = self.bands
        mine = b[(b["method"] == method) & (b["thrust_model"] == thrust_model) & (b["basis"] == basis)
                 & (b["quantity"] == quantity)]
        if not len(mine):
            raise ValueError(f"band: the answer has no {basis} band of {method} ({thrust_model} thrust, {quantity})")
        return mine.iloc[0]

    def text(self, method: str, thrust_model: str, basis: str = "jsbsim", quantity: str = "distance") -> str:
        """The band as printed, "-1.0 to +2.0" (``NOT_FLOWN`` where no case lifted off); ValueError where absent
        (``band``).

        Against JSBSim the reference ODE's band has two decimals: it lies within a tenth of a per cent.
        """
        row = self.band(method, thrust_model, basis, quantity)
        digits = 2 if method == "ode" and basis == "jsbsim" else 1
        return band(row["err_min_pct"], row["err_max_pct"], digits)

    @property
    def has_manual(self) -> bool:
        return bool((self.bands["basis"] == "manual").any())


def _band(method: str, thrust_model: str, basis: str, quantity: str, values: ArrayLike) -> dict[str, Any]:
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    lo, hi = (values.min(), values.max()) if len(values) else (np.nan, np.nan)
    return dict(method=method, thrust_model=thrust_model, basis=basis, quantity=quantity, err_min_pct=float(lo),
                err_max_pct=float(hi), n=len(values))


def table(jsbsim_errors: pd.DataFrame, manual_errors: pd.DataFrame | None = None,
          manual_name: str = "the flight manual") -> Answer:
    """The answer's bands (an ``Answer``): per method and thrust model, distance and time against JSBSim.

    ``jsbsim_errors``: ``errors()``'s rows (any number of sources concatenated). ``manual_errors``:
    rows of ``method``, ``thrust_model``, ``ds_pct`` against the manual's ground roll, or None.
    """
    rows = []
    for m in registry_ids():
        for thrust in TAGS:
            mine = jsbsim_errors[(jsbsim_errors["method"] == m) & (jsbsim_errors["thrust_model"] == thrust)]
            rows.append(_band(m, thrust, "jsbsim", "distance", mine["ds_pct"]))
            rows.append(_band(m, thrust, "jsbsim", "time", mine["dt_pct"]))
        if manual_errors is not None:
            for thrust in TAGS:
                mine = manual_errors[(manual_errors["method"] == m) & (manual_errors["thrust_model"] == thrust)]
                rows.append(_band(m, thrust, "manual", "distance", mine["ds_pct"]))
    return Answer(pd.DataFrame(rows, columns=BAND_COLUMNS), manual_name)


def sentences(answer: Answer, n_cases: int) -> list[str]:
    """One plain sentence per method, from the answer's own bands as the table prints them."""
    out = []
    manual_name = answer.manual_name
    for m in registry_ids():
        text = f"{LABELS[m]}: "
        b_d, b_t = answer.text(m, "jsbsim"), answer.text(m, "jsbsim", quantity="time")
        if b_d == NOT_FLOWN:
            text += "no case lifted off with the run's own thrust"
        else:
            text += (f"with the run's own thrust, aerodynamics and friction (b) its distance is {b_d} % and its time "
                     f"{b_t} % from JSBSim's v_LOF crossing")
        a_d = answer.text(m, "document")
        if a_d != NOT_FLOWN:
            text += (f"; with the document's propeller model (a) {a_d} % in distance and "
                     f"{answer.text(m, 'document', quantity='time')} % in time")
        manual = answer.text(m, "jsbsim", "manual") if answer.has_manual else NOT_FLOWN
        if manual != NOT_FLOWN:
            text += (f"; against {manual_name}'s ground roll {manual} % (b), "
                     f"{answer.text(m, 'document', 'manual')} % (a)")
        out.append(text + f" (over {answer.band(m, 'jsbsim')['n']} of the {n_cases} cases).")
    return out


def manual_errors_from_row(row_table: pd.DataFrame) -> pd.DataFrame:
    """The hand methods against the manual's ground roll, from the flight-manual section's sea-level row
    (``harness.reconcile.manual``'s columns: ``manual_ground_roll_m`` and ``hand_column(method, tag, "s_m")``)."""
    rows = []
    for m in registry_ids():
        for thrust, tag in (("jsbsim", "b"), ("document", "a")):
            column = hand_column(m, tag, "s_m")
            if column in row_table:
                pct = 100.0 * (row_table[column] / row_table["manual_ground_roll_m"] - 1.0)
                rows += [{"method": m, "thrust_model": thrust, "ds_pct": float(v)} for v in pct]
    return pd.DataFrame(rows, columns=["method", "thrust_model", "ds_pct"])


class _Opened(Protocol):
    """What ``add`` writes of a ``core.Report`` (named so, not imported: the report imports ``Answer`` from here)."""

    answer: Answer | None
    answer_sentences: list[str]
    notes: dict[str, str]
    figures: dict[str, tuple[str, bytes]]


#: the answer's bands as a picture, at the top of the report (``figures.answer_bands``)
FIGURE = "answer_bands"


def add(rep: _Opened, sources: Sequence[tuple[pd.DataFrame, Sequence[str]]], manual_row: pd.DataFrame | None = None,
        manual_name: str = "the 172M manual") -> None:
    """The answer table and its sentences, from ``sources``: ``[(long frame, case columns), ...]``."""
    found = [errors(frame, columns) for frame, columns in sources if len(frame)]
    jsbsim = pd.concat(found, ignore_index=True) if found else errors(pd.DataFrame(
        columns=["method", "thrust_model", "s_m", "t_s", "case"]), ["case"])
    n_cases = sum(int((frame["method"] == CROSSING).sum()) for frame, _ in sources if len(frame))
    manual = manual_errors_from_row(manual_row) if manual_row is not None and len(manual_row) else None
    rep.answer = table(jsbsim, manual, manual_name)
    rep.answer_sentences = sentences(rep.answer, n_cases)
    from harness.presentation import figures
    rep.figures[FIGURE] = (
        "The answer at a glance: each method's band of distance error to v_LOF, against JSBSim ((b) thick: the "
        f"run's own thrust and polar; (a) thin: the document's propeller) and against {manual_name} (pale).",
        figures.answer_bands(rep.answer.bands, LABELS, manual_name))
    rep.notes[TITLE] = (
        f"Over {n_cases} JSBSim take-offs (the matrix of the document's example and c172m over density altitude). "
        "The band is the smallest and largest error: distance and time to v_LOF against JSBSim's v_LOF crossing "
        "(the hand methods' s_G ends at v_LOF). (b): each method fed the run's own thrust, aerodynamics and "
        "friction, so the band is the method's own approximation; (a): the document's m-file propeller, what a hand "
        "calculation without the aircraft's thrust data gives. Against the manual: c172m's methods, ending at the "
        "manual's lift-off speed, against the chart's ground roll (sea-level row, 2300 lb). The details follow.")


def shown(answer: Answer) -> pd.DataFrame:
    """The answer as printed: a row per method (its label), the bands as text under their display headers."""
    rows = []
    for m in registry_ids():
        row = {"method": LABELS[m]}
        for thrust, tag in TAGS.items():
            row[f"{tag} distance vs JSBSim [%]"] = answer.text(m, thrust)
            row[f"{tag} time vs JSBSim [%]"] = answer.text(m, thrust, quantity="time")
        if answer.has_manual:
            for thrust, tag in TAGS.items():
                row[f"{tag} vs {answer.manual_name} [%]"] = answer.text(m, thrust, "manual")
        rows.append(row)
    return pd.DataFrame(rows)
