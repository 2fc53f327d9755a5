"""What every section shares: the report being built, the built-in case, how a case's numbers are read."""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from harness.reconcile.manual import hand_column

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.reconcile.matrix import CaseResult
    from harness.report.answer import Answer
    from harness.sim.record.timehistory import RunResult

BUILTIN = ("c172_roll", "concrete", 0.0)


@dataclass
class Report:
    results: list[CaseResult]
    cases: pd.DataFrame
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)      # title -> DataFrame
    # title -> {column: header as printed}, where a table's columns are machine names
    headers: dict[str, dict[str, str]] = field(default_factory=dict)
    notes: dict[str, str] = field(default_factory=dict)       # title -> text under the table
    figures: dict[str, tuple[str, bytes]] = field(default_factory=dict)     # name -> (caption, PNG bytes)
    units: str = "si"          # the figures' axes: "si", or "us" (ft, kt, lbf); the tables follow at writing
    explanation: list[str] = field(default_factory=list)
    #: the explanation's steps, from the document's ground roll to JSBSim's lift-off: a row per step, its
    #: distance, its change and why in one line (``all_cases.EXPLANATION_HEADERS``); None where not built
    explanation_steps: pd.DataFrame | None = None
    provenance: dict[str, Any] = field(default_factory=dict)
    failed: list[tuple[str, str]] = field(default_factory=list)        # (case label, reason)
    regression: str = ""
    manual: list[str] = field(default_factory=list)      # the flight-manual section in sentences
    # a section's long frame of cases and the columns that name a case, for the answer
    frames: dict[str, tuple[pd.DataFrame, list[str]]] = field(default_factory=dict)
    answer: Answer | None = None                    # harness.report.answer: the table the report opens with
    answer_sentences: list[str] = field(default_factory=list)
    flown: dict[str, int] = field(default_factory=dict)       # flights flown for this report, by aircraft
    read: int = 0                                   # flights read from the cache (harness.runner.flightcache)
    from_cache: bool = False                        # the whole report was read from the cache
    #: (key, cache folder) of the report's entry in the cache, where it has one: its rendered files are kept
    #: beside it (``harness.report.render.rendered``)
    cache_slot: tuple[str, str] | None = None


def find_case(results: Iterable[CaseResult], aircraft: str, surface: str, headwind_kt: float) -> CaseResult | None:
    for r in results:
        if (r.case.aircraft, r.case.surface, r.case.headwind_kt) == (aircraft, surface, headwind_kt) and r.ok:
            return r
    return None


def run_of(r: CaseResult) -> RunResult:
    """The case's JSBSim run; ValueError naming the case where it has none (it failed)."""
    if r.run is None:
        raise ValueError(f"{r.case.label}: run: the case has no JSBSim run ({r.error or 'not flown'})")
    return r.run


def table_of(r: CaseResult) -> pd.DataFrame:
    """The case's comparison with the hand methods (``compare``); ValueError where it was not compared."""
    if r.table is None:
        raise ValueError(f"{r.case.label}: table: the case was not compared with the hand methods "
                         f"({r.error or 'flown without a comparison'})")
    return r.table


def matched_of(r: CaseResult) -> Takeoff:
    """The case's (b) hand-method case, the run's own thrust and aerodynamics; ValueError where it has none."""
    if r.matched is None:
        raise ValueError(f"{r.case.label}: matched: the case has no (b) case ({r.error or 'not compared'})")
    return r.matched


def document_of(r: CaseResult) -> Takeoff:
    """The case's (a) hand-method case, the document's m-file propeller; ValueError where it has none."""
    if r.document is None:
        raise ValueError(f"{r.case.label}: document: the case has no (a) case ({r.error or 'not compared'})")
    return r.document


def _method_value(r: CaseResult | None, method: str, thrust_model: str, column: str) -> float:
    if r is None:
        return np.nan
    table = table_of(r)
    row = table[(table.method == method) & (table.thrust_model == thrust_model)]
    return float(row[column].iloc[0]) if len(row) else np.nan


def _jsbsim_value(r: CaseResult | None, event: str, key: str) -> float:
    reached = None if r is None else run_of(r).events.get(event)
    return np.nan if reached is None else reached[key]


def series_column(method: str, tag: str | None, quantity: str) -> str:
    """A pivot's column of one series: a JSBSim event (``tag`` None: ``jsbsim_liftoff_s_m``) or a hand method
    with thrust ``tag`` "a" or "b" (``ode_b_s_m``, as ``harness.reconcile.manual.hand_column``); ``quantity``
    "s_m" or "t_s"."""
    return f"{method}_{quantity}" if tag is None else hand_column(method, tag, quantity)


def series_header(method: str, tag: str | None) -> str:
    """How a pivot's table prints that series: the event (``jsbsim_liftoff``) or the method (``ode (b)``)."""
    return method if tag is None else f"{method} ({tag})"


def method_s(r: CaseResult | None, method: str, thrust_model: str) -> float:
    """A hand method's s_G [m] in one case (NaN where it does not lift off or the case failed)."""
    return _method_value(r, method, thrust_model, "s_m")


def method_t(r: CaseResult | None, method: str, thrust_model: str) -> float:
    """A hand method's time to v_LOF [s] in one case (NaN where it does not lift off or the case failed)."""
    return _method_value(r, method, thrust_model, "t_s")


def jsbsim_s(r: CaseResult | None, event: str = "v_lof_crossing") -> float:
    """JSBSim's distance to an event [m] from brake release."""
    return _jsbsim_value(r, event, "s_m")


def jsbsim_t(r: CaseResult | None, event: str = "v_lof_crossing") -> float:
    """JSBSim's time to an event [s] from brake release."""
    return _jsbsim_value(r, event, "t_s")
