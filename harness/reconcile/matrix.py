"""The report's case matrix: JSBSim runs and every hand method, (a) and (b), per case.

Default: the built-in Cessna 172 at MTOW on c172_roll and on the jsbsim
package's c172p, concrete and grass, headwind 0, 10 and 20 kt counted at 50 % (the
document's Bild 7), sea-level ISA.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from harness.io.reference import document_table, document_value
from harness.reconcile.compare import compare_many, gap_budget, matched_ode_m
from harness.runner import batch
from harness.runner.batch import run_batch
from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim import units

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.runner.worker import Flight
    from harness.sim.record.timehistory import Event, RunResult

AIRCRAFT = ("c172_roll", "c172m", "c172p")
SURFACES = ("concrete", "grass")
HEADWINDS_KT = (0.0, 10.0, 20.0)
BUILTIN = {"mass_kg": 1043.0}


@dataclass(frozen=True)
class Case:
    aircraft: str
    surface: str
    headwind_kt: float
    extra: tuple[tuple[str, float], ...] = ()          # further keys, e.g. (("mass_kg", 950.0),)

    @property
    def keys(self) -> dict[str, Any]:
        keys = dict(BUILTIN, surface=self.surface, headwind_mps=self.headwind_kt * units.KT_MPS)
        keys.update(dict(self.extra))
        return keys

    @property
    def label(self) -> str:
        extra = "".join(f"_{k}{v:g}" for k, v in self.extra)
        return f"{self.aircraft}_{self.surface}_{self.headwind_kt:g}kt{extra}"


def default_matrix() -> list[Case]:
    return [Case(a, s, w) for a in AIRCRAFT for s in SURFACES for w in HEADWINDS_KT]


@dataclass
class CaseResult:
    case: Case
    run: RunResult | None = None
    table: pd.DataFrame | None = None     # compare(): one row per method x thrust model
    matched: Takeoff | None = None        # the (b) case
    document: Takeoff | None = None       # the (a) case
    budget: dict[str, float] = field(default_factory=dict)      # gap_budget's [m]
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def flown(self) -> RunResult:
        """The run; RuntimeError where the case has none (it failed before or in its flight)."""
        if self.run is None:
            raise RuntimeError(f"{self.case.label}: no run ({self.error or 'none recorded'})")
        return self.run

    def event(self, name: str) -> Event:
        """The run's event ``name`` (``{"t_s", "s_m"}``); RuntimeError where it has no run or never reached it."""
        ev = self.flown.events.get(name)
        if ev is None:
            raise RuntimeError(f"{self.case.label}: the run has no {name}")
        return ev


def flights(cases: Sequence[Case], regulatory_wind: bool = True,
            aircraft_root: str | Path | None = None) -> list[Flight]:
    """The flights ``run_matrix`` asks for, for a flight plan (``harness.runner.flightplan``)."""
    return [f for aircraft in dict.fromkeys(c.aircraft for c in cases)
            for f in batch.flights(aircraft, [c.keys for c in cases if c.aircraft == aircraft], regulatory_wind,
                                   aircraft_root=aircraft_root)]


def run_matrix(cases: Sequence[Case], processes: int | None = None, regulatory_wind: bool = True,
               case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
               reconcile: str | None = "budget") -> list[CaseResult]:
    """Fly every case (a batch per aircraft, all cores) and compare each with the hand methods.

    ``reconcile``: "budget" compares each run with the hand methods (``compare``) and works out
    the gap budget of the matched ODE; "table" only compares; None keeps the runs alone, for a
    section that reads only JSBSim's events (the flight-manual sheets). The comparisons run in
    this process after the flights, vectorised over all cases (``compare_many``): a few
    hundredths of a second a case.

    A case that fails, in JSBSim, in its worker or in the comparison, is kept with its error; the
    rest go on. A model that does not load raises ``ModelLoadError`` (exit 2) before any case flies.
    """
    if reconcile not in ("budget", "table", None):
        raise ValueError(f"reconcile: 'budget', 'table' or None, not {reconcile!r}")
    out: list[CaseResult] = []
    flown: list[tuple[Case, RunResult]] = []
    for aircraft in dict.fromkeys(c.aircraft for c in cases):
        mine = [c for c in cases if c.aircraft == aircraft]
        # a model that does not load (ModelLoadError) ends the whole matrix: it is not a case's fault
        own = aircraft_root   # searched first; an aircraft not in it is found in the project or the package
        outcomes = run_batch(aircraft, [c.keys for c in mine], regulatory_wind=regulatory_wind,
                             processes=processes, case_timeout_s=case_timeout_s, aircraft_root=own)
        for case, outcome in zip(mine, outcomes, strict=True):
            if outcome.error is not None:
                out.append(CaseResult(case, error=outcome.error))
                continue
            result = outcome.result
            if result is None:
                raise RuntimeError(f"{case.label}: the batch gave neither a run nor an error")
            if result.status != "ok" or result.events["v_lof_crossing"] is None:
                out.append(CaseResult(case, run=result, error=result.status))
            elif reconcile is None:
                out.append(CaseResult(case, result))
            else:
                flown.append((case, result))
    if reconcile is not None:      # else every flown case is kept as it flew, above
        out += _reconciled(flown, reconcile)
    order = {c: i for i, c in enumerate(cases)}
    return sorted(out, key=lambda r: order[r.case])


def _reconciled(flown: Sequence[tuple[Case, RunResult]], reconcile: str) -> list[CaseResult]:
    """The hand methods on every flown case at once (``compare_many``), and each gap budget if asked."""
    out = []
    for (case, result), got in zip(flown, compare_many([r for _, r in flown]), strict=True):
        if not got.ok:
            why = got.error or "; ".join(got.reasons.values())
            out.append(CaseResult(case, run=result, error=f"comparison failed: {why}"))
            continue
        assert got.matched is not None and got.table is not None
        budget: dict[str, float] = {}
        if reconcile == "budget":
            try:
                budget = gap_budget(result, got.matched, s_model_m=matched_ode_m(got.table))
            except (ValueError, RuntimeError) as exc:
                out.append(CaseResult(case, run=result, error=f"comparison failed: {exc}"))
                continue
        out.append(CaseResult(case, result, got.table, got.matched, got.document, budget))
    return out


#: the document's own figures for each method and case (section 11, Bild 6, Bild 7), [m]:
#: reference/document_figures.csv, a source per number
DOCUMENT_NUMERICAL_M = document_table("ground_roll", "numerical")
DOCUMENT_CLOSED_FORM_M = {m: document_value("ground_roll", m) for m in ("eq15", "eq5", "eq23")}  # concrete, no wind
POH_M = document_table("ground_roll", "poh")   # Bild 7
NUMERICAL = ("euler", "ode23", "ode")


def document_value_m(method: str, surface: str, headwind_kt: float) -> float:
    """The document's printed ground roll for this method and case, or NaN where it prints none."""
    if method in DOCUMENT_CLOSED_FORM_M:
        return DOCUMENT_CLOSED_FORM_M[method] if (surface, headwind_kt) == ("concrete", 0.0) else np.nan
    if method in NUMERICAL or method.startswith("jsbsim"):
        return DOCUMENT_NUMERICAL_M.get((surface, headwind_kt), np.nan)
    return np.nan


def cases_frame(results: Iterable[CaseResult]) -> pd.DataFrame:
    """cases.csv: one row per case x method (hand methods (a) and (b), and JSBSim itself).

    ``ds_vs_jsbsim_pct`` and ``dt_vs_jsbsim_pct``: the distance and the time to v_LOF against
    JSBSim's v_LOF crossing [%]; ``ds_vs_document_pct`` against the document's printed distance.
    """
    rows = []
    for r in results:
        c = r.case
        if not r.ok:
            rows.append(dict(aircraft=c.aircraft, surface=c.surface, headwind_kt=c.headwind_kt, method="failed",
                             thrust_model="", s_m=np.nan, t_s=np.nan, ds_vs_jsbsim_pct=np.nan,
                             dt_vs_jsbsim_pct=np.nan, ds_vs_document_pct=np.nan, error=r.error))
            continue
        if r.table is None:
            raise RuntimeError(f"{c.label}: not compared (run_matrix's reconcile 'table' or 'budget' compares)")
        crossing = r.event("v_lof_crossing")
        s_j, t_j = crossing["s_m"], crossing["t_s"]
        entries: list[tuple[str, str, Mapping[str, Any]]] = [("jsbsim_v_lof_crossing", "jsbsim", crossing),
                                                             ("jsbsim_liftoff", "jsbsim", r.event("liftoff"))]
        entries += [(row.method, row.thrust_model, {"s_m": row.s_m, "t_s": row.t_s, "note": row.note})
                    for row in r.table.itertuples()]
        for method, thrust_model, ev in entries:
            doc = document_value_m(method, c.surface, c.headwind_kt)
            rows.append(dict(aircraft=c.aircraft, surface=c.surface, headwind_kt=c.headwind_kt, method=method,
                             thrust_model=thrust_model, s_m=ev["s_m"], t_s=ev["t_s"],
                             ds_vs_jsbsim_pct=100.0 * (ev["s_m"] / s_j - 1.0),
                             dt_vs_jsbsim_pct=100.0 * (ev["t_s"] / t_j - 1.0),
                             ds_vs_document_pct=100.0 * (ev["s_m"] / doc - 1.0), error=ev.get("note", "")))
    return pd.DataFrame(rows)
