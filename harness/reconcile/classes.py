"""How far each hand method can be trusted, per aircraft class: the report's answer across aircraft.

Each aircraft asked for (``harness report --aircraft a,b,c``) flies a small matrix of its own at its
take-off mass (its MTOW, or the heaviest its mass stations hold, or its loaded mass where its profile
knows no MTOW): concrete and grass, no wind and a 10 kt headwind (as it blows, not the regulatory
half). Each hand method, with the run's thrust (b) and with the document's propeller model (a)
where the aircraft has propellers, is set against JSBSim's distance and time to the v_LOF crossing;
the band is the smallest and largest error over the aircraft's cases. The class is what the model
files say (engines, propeller or jet, fixed or variable pitch) and the profile's word on the wing.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from analytic.registry import registry_ids
from harness.reconcile import matrix
from harness.reconcile.matrix import Case, cases_frame, run_matrix
from harness.runner.batch import executor_for
from harness.runner.executor import CASE_TIMEOUT_S
from harness.runner.worker import Flight, Spec
from harness.sim.model.airframe import ENGINE_KINDS
from harness.sim.units import KT_MPS

if TYPE_CHECKING:
    from harness.runner.executor import Outcome
    from harness.sim.flight.session import Session

SURFACES = ("concrete", "grass")
HEADWINDS_KT = (0.0, 10.0)


def describe(session: Session, _payload: Any = None) -> dict[str, Any]:
    """A worker's answer: the aircraft's class and the mass it takes off at [kg], and why."""
    m, p = session.model, session.profile
    engines = session.xml.engines
    kinds = {kind for kind, *_ in engines}
    propeller = {pitch for _, thruster, pitch in engines if thruster == "propeller"}
    if not session.model.propeller_driven:
        drive = "jet" if kinds <= {"turbine_engine"} else "no propeller"
    else:
        drive = ("variable-pitch" if "variable" in propeller else "fixed-pitch") + " propeller"
    words = [f"{len(engines)} x {'/'.join(sorted(ENGINE_KINDS.get(k, k) for k in kinds))}", drive]
    if p.wing:
        words.insert(0, f"{p.wing} wing")
    heaviest = session.heaviest_mass_kg
    if m.max_mass_kg is None:
        mass, why = m.mass_kg, "loaded (no MTOW in its profile)"
    elif not p.mass_pointmasses and not p.mass_tanks:
        mass, why = m.mass_kg, "loaded (its profile names no mass stations)"
    elif m.max_mass_kg <= heaviest:
        mass, why = m.max_mass_kg, "MTOW"
    else:
        mass, why = heaviest, f"the heaviest it holds (MTOW {m.max_mass_kg:.0f} kg)"
    t = session.technique
    v_r = session.conditions({"mass_kg": mass}).v_lof_cas_mps      # as flown: a calibrated rotation speed if any
    speeds = (f"v_R {v_r / KT_MPS:.1f} KCAS, speeds from {t.source}" if t is not None
              else f"the document's v_R {v_r / KT_MPS:.1f} KCAS (its profile gives no speeds)")
    return {"class": ", ".join(words), "mass_kg": float(mass), "mass_is": why, "speeds": speeds}


#: the wind as it blows, not the regulatory half
REGULATORY_WIND = False


def _cases(aircraft: str, described: Mapping[str, Any]) -> list[Case]:
    """An aircraft's small matrix at the take-off mass its description gives."""
    return [Case(aircraft, s, w, extra=(("mass_kg", round(described["mass_kg"], 3)),))
            for s in SURFACES for w in HEADWINDS_KT]


def flights(aircraft: Iterable[str], aircraft_root: str | Path | None = None) -> list[Flight]:
    """What ``build`` flies, for a flight plan: each description, and on it the aircraft's matrix."""
    def then(aircraft: str) -> Callable[[Outcome], list[Flight]]:
        return lambda outcome: (matrix.flights(_cases(aircraft, outcome.value), REGULATORY_WIND, aircraft_root)
                                if outcome.ok else [])
    return [Flight(Spec(a, aircraft_root=aircraft_root), describe, None, then=then(a)) for a in aircraft]


def _describe_all(aircraft: Iterable[str], aircraft_root: str | Path | None,
                  case_timeout_s: float) -> tuple[dict[str, dict[str, Any]], list[tuple[str, str]]]:
    out: dict[str, dict[str, Any]] = {}
    failed: list[tuple[str, str]] = []
    for a in aircraft:
        outcome = executor_for(a, 1, describe, 1, aircraft_root=aircraft_root,
                               case_timeout_s=case_timeout_s).map([None])[0]
        if outcome.error is None:
            out[a] = outcome.value
        else:
            failed.append((a, outcome.error))
    return out, failed


def _band(x: ArrayLike) -> tuple[float, float]:
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return (float(np.min(x)), float(np.max(x))) if len(x) else (np.nan, np.nan)


def bands(frame: pd.DataFrame, info: Mapping[str, Mapping[str, Any]]) -> pd.DataFrame:
    """One row per aircraft x method: its distance and time error bands against JSBSim, (b) and (a) [%].

    Columns: ``aircraft``, ``class``, ``mass_kg``, ``method`` (an ``analytic.METHODS`` id) and, per thrust
    tag ``b`` (the run's own) and ``a`` (the document's propeller), ``<tag>_ds_min_pct``, ``<tag>_ds_max_pct``,
    ``<tag>_dt_min_pct``, ``<tag>_dt_max_pct``: NaN where the method has no case (a jet's (a)).
    """
    rows = []
    ok = frame[frame.method != "failed"]
    for aircraft in info:
        mine = ok[ok.aircraft == aircraft]
        if mine.empty:
            continue
        crossing = mine[mine.method == "jsbsim_v_lof_crossing"].set_index(["surface", "headwind_kt"])
        for method in registry_ids():
            row = {"aircraft": aircraft, "class": info[aircraft]["class"], "mass_kg": info[aircraft]["mass_kg"],
                   "method": method}
            for thrust, tag in (("jsbsim", "b"), ("document", "a")):
                m = mine[(mine.method == method) & (mine.thrust_model == thrust)].set_index(["surface", "headwind_kt"])
                ds = m["s_m"] / crossing.loc[m.index, "s_m"] * 100.0 - 100.0 if len(m) else pd.Series(dtype=float)
                dt = m["t_s"] / crossing.loc[m.index, "t_s"] * 100.0 - 100.0 if len(m) else pd.Series(dtype=float)
                row[f"{tag}_ds_min_pct"], row[f"{tag}_ds_max_pct"] = _band(ds)
                row[f"{tag}_dt_min_pct"], row[f"{tag}_dt_max_pct"] = _band(dt)
            rows.append(row)
    return pd.DataFrame(rows)


def build(aircraft: Sequence[str], processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
          aircraft_root: str | Path | None = None
          ) -> tuple[pd.DataFrame, dict[str, dict[str, Any]], list[tuple[str, str]]]:
    """Fly each aircraft's matrix; ``(table, info, failed)``: ``bands``' table, each aircraft's ``describe``, and
    the (label, reason) of each case that failed."""
    info, failed = _describe_all(aircraft, aircraft_root, case_timeout_s)
    cases = [c for a in info for c in _cases(a, info[a])]
    results = run_matrix(cases, processes=processes, regulatory_wind=REGULATORY_WIND, case_timeout_s=case_timeout_s,
                         aircraft_root=aircraft_root, reconcile="table") if cases else []
    # a run that is no valid take-off comes back with its status as its error (run_matrix)
    failed += [(r.case.label, r.error) for r in results if r.error is not None]
    frame = cases_frame(results)
    table = bands(frame, info) if len(frame) else pd.DataFrame()
    return table, info, failed
