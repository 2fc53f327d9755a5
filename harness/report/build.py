"""The report's sections in order: every number from the reconcile layer, arranged by the section modules."""
from __future__ import annotations

import copy
import datetime as dt
import platform
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from harness.io import cache, provenance
from harness.reconcile import added_methods, classes, manual, matrix, sheets
from harness.reconcile.matrix import cases_frame, default_matrix, run_matrix
from harness.report import (
    aircraft_classes,
    all_cases,
    answer,
    builtin_figures,
    density_altitude,
    document_example,
    flight_manual,
    regression,
)
from harness.report.core import BUILTIN, Report, find_case
from harness.runner.executor import CASE_TIMEOUT_S
from harness.runner.flightcache import FlightCache
from harness.runner.flightplan import FlightPlan

if TYPE_CHECKING:
    from harness.reconcile.matrix import Case
    from harness.runner.worker import Flight


def build_report(cases: Sequence[Case] | None = None, processes: int | None = None,
                 baseline: str | Path = regression.BASELINE, with_manual: bool = True,
                 case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
                 class_aircraft: Sequence[str] | None = aircraft_classes.CLASS_AIRCRAFT, use_cache: bool = False,
                 cache_folder: str | Path | None = None, units: str = "si") -> Report:
    """Fly the matrix and the sections' own cases; a ``Report`` with every table, note and figure.

    All the flights go into one ``FlightPlan`` first: each section below reads its own from it as
    they land, while the workers fly the next section's.

    ``use_cache``: keep each flight (``harness.runner.flightcache``) and the report built from them
    in ``cache_folder`` (default ``harness.io.cache.cache_dir()``). A flight kept with the same files
    of its aircraft, case and code is read, not flown; a report whose every flight, the baseline and
    the code are unchanged is read whole, its provenance (date, commit, run time) its own.

    ``units``: the figures' axes in SI ("si") or ft, kt and lbf ("us"); ``write_report`` writes the tables in
    the same units unless told otherwise.
    """
    from harness.io.output_units import check_units
    check_units(units)
    started = dt.datetime.now(dt.timezone.utc)
    t0 = time.perf_counter()
    cases = cases or default_matrix()
    planned = flights(cases, with_manual, class_aircraft, aircraft_root)
    folder = Path(cache_folder) if cache_folder is not None else cache.cache_dir()
    flight_cache = FlightCache(folder / "flights") if use_cache else None
    key = (report_key(planned, flight_cache, baseline, cases, with_manual, class_aircraft, units)
           if flight_cache is not None else None)
    kept = cache.load_pickle(key, folder / "reports") if key is not None else None
    if kept is not None:
        kept.provenance.update(_when(started, t0), flights=f"0 flown; the report and its {kept.read} flights read "
                               f"from the cache ({folder})")
        kept.flown, kept.from_cache, kept.cache_slot = {}, True, (key, str(folder))
        return kept
    plan = FlightPlan(planned, processes, case_timeout_s, flight_cache=flight_cache)
    with plan:
        rep = _build(cases, started, t0, processes, baseline, with_manual, case_timeout_s, aircraft_root,
                     class_aircraft, units)
    rep.flown = dict(plan.flown)
    flown = sum(rep.flown.values())
    which = f" ({', '.join(f'{a} {n}' for a, n in rep.flown.items())})" if rep.flown else ""
    if flight_cache is None:
        rep.provenance["flights"] = f"{flown} flown{which} (no cache)"
    else:
        rep.read = flight_cache.read
        rep.provenance["flights"] = f"{flown} flown{which}, {rep.read} read from the cache ({folder})"
        # a worker's death or time-out is not kept, nor a report with a flight that cannot be (no key)
        if key is not None and not plan.unsettled and plan.broken is None:
            kept = copy.copy(rep)
            kept.read = flown + rep.read      # what a report read from the cache read in all
            cache.store_pickle(key, kept, folder / "reports")
            rep.cache_slot = (key, str(folder))
    return rep


def _when(started: dt.datetime, t0: float) -> dict[str, Any]:
    """The provenance of this build, not of the one it was read from."""
    return {"date (UTC)": started.isoformat(timespec="seconds"), "git commit": provenance.git_commit(),
            "run time [s]": round(time.perf_counter() - t0, 1)}


def report_key(planned: Sequence[Flight], flight_cache: FlightCache, baseline: str | Path, cases: Sequence[Case],
               with_manual: bool, class_aircraft: Sequence[str] | None, units: str = "si") -> str | None:
    """A whole report's cache key: every planned flight's key (its aircraft's files, its case, the code),
    the baseline it is compared with, and the options that choose its sections; None where a flight
    cannot be kept. The flights that depend on another's outcome (a class aircraft's take-offs) follow
    from their parent's key."""
    keys = [flight_cache.key(f.spec, f.case_fn, f.payload) for f in planned]
    methods = added_methods.fingerprint()       # a method of one's own changes every table it is in
    if any(k is None for k in keys) or methods is None:
        return None
    baseline = Path(baseline)
    options = {"cases": [repr(c) for c in cases], "with_manual": bool(with_manual),
               "class_aircraft": list(class_aircraft or ()), "added_methods": methods, "units": units,
               "baseline": cache.files_hash([baseline, baseline.parent / "tolerances.toml"])}
    return cache.case_key({"code": cache.code_hash(), "versions": cache.versions(), "report": options}, keys)


def flights(cases: Sequence[Case], with_manual: bool, class_aircraft: Sequence[str] | None,
            aircraft_root: str | Path | None) -> list[Flight]:
    """Every flight of the report, in the order its sections read them: the class aircraft's descriptions
    first (their take-offs queue as they land, at the end), then the matrix, the flight manual's row and
    rules, the sheets and climbs, density altitude."""
    out = classes.flights(class_aircraft, aircraft_root) if class_aircraft else []
    out += matrix.flights(cases, MATRIX_REGULATORY_WIND, aircraft_root)
    if with_manual:
        out += manual.flights(aircraft_root) + sheets.flights(aircraft_root=aircraft_root)
        out += density_altitude.flights(aircraft_root)
    return out


#: the matrix counts the wind as the document's Bild 7 does: 50 % of a headwind
MATRIX_REGULATORY_WIND = True


def _build(cases: Sequence[Case], started: dt.datetime, t0: float, processes: int | None, baseline: str | Path,
           with_manual: bool, case_timeout_s: float, aircraft_root: str | Path | None,
           class_aircraft: Sequence[str] | None, units: str = "si") -> Report:
    results = run_matrix(cases, processes=processes, regulatory_wind=MATRIX_REGULATORY_WIND,
                         case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
    frame = cases_frame(results)
    rep = Report(results, frame, units=units)
    rep.failed = [(r.case.label, r.error) for r in results if r.error is not None]     # not ok
    document_example.add_tables(rep, results)
    all_cases.add_matrix(rep, frame)
    builtin = find_case(results, *BUILTIN)
    # drawn now, while the flight plan's workers fly the other sections' cases; placed after them
    builtin_figs = builtin_figures.figures_of(builtin, results, units) if builtin is not None else {}
    if with_manual:
        flight_manual.add(rep, processes, case_timeout_s, aircraft_root)
        density_altitude.add(rep, processes, case_timeout_s, aircraft_root)
    if class_aircraft:
        aircraft_classes.add(rep, class_aircraft, processes, case_timeout_s, aircraft_root)
    if builtin is not None:
        explained = all_cases.add_analysis(rep, builtin, results, frame)
        document_example.add_builtin_notes(rep, builtin)
        rep.explanation = explained + rep.manual
        rep.figures.update(builtin_figs)
    else:
        rep.explanation = ["The built-in case failed; see the failed cases."]
    rep.provenance = {
        "date (UTC)": started.isoformat(timespec="seconds"),
        "git commit": provenance.git_commit(),
        **{f"version {k}": v for k, v in provenance.versions().items()},
        "machine": f"{platform.system()} {platform.machine()}",
        "cases": len(cases), "failed": len(rep.failed),
        "run time [s]": round(time.perf_counter() - t0, 1),
    }
    regression.add(rep, frame, baseline)
    answer.add(rep, [(frame, ["aircraft", "surface", "headwind_kt"]), *rep.frames.values()],
               rep.tables.get(flight_manual.MANUAL_ROW))
    rep.tables["Inputs of each case"] = pd.DataFrame(
        [dict(case=r.case.label, **(r.run.conditions.as_dict() if r.run else r.case.keys),
              status="ok" if r.ok else f"FAILED: {r.error}") for r in results])
    return rep
