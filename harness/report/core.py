"""What every section shares: the report being built, the built-in case, how a case's numbers are read."""
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

import analytic

HAND = analytic.HAND          # the hand methods proper (the ODEs are references)
BUILTIN = ("c172_roll", "concrete", 0.0)


@dataclass
class Report:
    results: list
    cases: pd.DataFrame
    tables: dict = field(default_factory=dict)      # title -> DataFrame
    headers: dict = field(default_factory=dict)     # title -> {column: header as printed}, where not its name
    notes: dict = field(default_factory=dict)       # title -> text under the table
    figures: dict = field(default_factory=dict)     # name -> (caption, PNG bytes)
    explanation: list = field(default_factory=list)
    provenance: dict = field(default_factory=dict)
    failed: list = field(default_factory=list)
    regression: str = ""
    manual: list = field(default_factory=list)      # the flight-manual section in sentences
    frames: dict = field(default_factory=dict)      # a section's long frame of cases, for the answer
    answer: object = None                           # harness.report.answer.Answer: the table the report opens with
    answer_sentences: list = field(default_factory=list)
    flown: dict = field(default_factory=dict)       # flights flown for this report, by aircraft
    read: int = 0                                   # flights read from the cache (harness.runner.flightcache)
    from_cache: bool = False                        # the whole report was read from the cache


def find_case(results, aircraft, surface, headwind_kt):
    for r in results:
        if (r.case.aircraft, r.case.surface, r.case.headwind_kt) == (aircraft, surface, headwind_kt) and r.ok:
            return r
    return None


def _method_value(r, method, thrust_model, column):
    if r is None:
        return np.nan
    row = r.table[(r.table.method == method) & (r.table.thrust_model == thrust_model)]
    return float(row[column].iloc[0]) if len(row) else np.nan


def _jsbsim_value(r, event, key):
    return np.nan if r is None or r.run.events.get(event) is None else r.run.events[event][key]


def method_s(r, method, thrust_model):
    """A hand method's s_G [m] in one case (NaN where it does not lift off or the case failed)."""
    return _method_value(r, method, thrust_model, "s_m")


def method_t(r, method, thrust_model):
    """A hand method's time to v_LOF [s] in one case (NaN where it does not lift off or the case failed)."""
    return _method_value(r, method, thrust_model, "t_s")


def jsbsim_s(r, event="v_lof_crossing"):
    """JSBSim's distance to an event [m] from brake release."""
    return _jsbsim_value(r, event, "s_m")


def jsbsim_t(r, event="v_lof_crossing"):
    """JSBSim's time to an event [s] from brake release."""
    return _jsbsim_value(r, event, "t_s")
