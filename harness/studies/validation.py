"""An aircraft against its flight manual: every take-off chart cell and climb-table row read, checked and flown.

The pipeline of ``harness validate``: the files are read and every speed and flap setting checked before
anything flies, then the charts' cells and the climb rows are flown (a worker each, through the cache), and
each is set against the manual. The numbers only: the heatmap page is drawn above this floor
(``harness.validate`` adds it).
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from harness.reconcile import climb_check
from harness.reconcile import validate as val
from harness.runner.executor import CASE_TIMEOUT_S
from harness.runner.flightcache import FlightCache
from harness.runner.flightplan import FlightPlan
from harness.sim.model.aircraft import get_profile
from harness.studies.grid import check_size


@dataclass(frozen=True)
class Validation:
    """An aircraft against its flight manual's take-off charts and climb tables (``validate``).

    Attributes
    ----------
    cells
        one row per chart cell (``harness.reconcile.validate.csv_columns()``): the chart's and JSBSim's
        ground roll and total over 50 ft [m], their errors [%], the times, the lift-off CAS, the energy check's
        excess powers [ft/min], and each registered hand method's (b) ground roll [m] and its error against the
        chart [%] (``hand_columns()``); None without a chart
    summary
        worst and mean absolute error per quantity and weight, the cells failed; None without a chart
    stall_check
        how the charts' lift-off speeds compared with the model's stall speed
    figure
        the manual-page heatmaps (PNG bytes), or None
    climbs
        one row per climb-table row (``harness.reconcile.climb_check.CSV_COLUMNS``), or None
    climb_summary
        worst and mean absolute error of the rate of climb [%], or None
    flights
        what was flown and what was read from the cache, in one line
    """

    aircraft: str
    cells: pd.DataFrame | None = None
    summary: dict[str, Any] | None = None
    stall_check: Any = None
    figure: bytes | None = field(default=None, repr=False)
    panels: list[dict[str, Any]] = field(default_factory=list)
    climbs: pd.DataFrame | None = None
    climb_summary: dict[str, Any] | None = None
    flights: str = ""


def validate_aircraft(aircraft: str, charts: Sequence[str | Path] = (), climbs: Sequence[str | Path] = (), *,
                      processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
                      aircraft_root: str | Path | None = None, use_cache: bool = True,
                      large: bool = False) -> Validation:
    """``aircraft`` flown over every cell of ``charts`` and every row of ``climbs``: ``harness.validate``'s
    numbers, without the heatmap page (``Validation.figure`` None). ValueError for bad input, before anything
    flies."""
    if not charts and not climbs:
        raise ValueError("give a take-off chart (--chart FILE.csv) or a climb table (--climb FILE.csv), or both")
    get_profile(aircraft, aircraft_root)
    cells = val.read_charts(charts) if charts else None
    table = climb_check.read_tables(climbs) if climbs else None
    check_size((0 if cells is None else len(cells)) + (0 if table is None else len(table)), "--chart/--climb",
               large, val.MAX_CELLS)
    technique = val.profile_technique(aircraft, aircraft_root)
    if table is not None:      # flaps the profile cannot set: refused before anything flies
        climb_flights, climb_notes = climb_check.payloads(aircraft, table, technique, aircraft_root)
    out: dict[str, Any] = {"aircraft": aircraft}
    if cells is not None:
        out["stall_check"] = val.check_speeds(aircraft, cells, technique, aircraft_root)
        cache = FlightCache() if use_cache else None
        plan = FlightPlan(val.flights(aircraft, cells, aircraft_root), processes, case_timeout_s, flight_cache=cache)
        with plan:
            results = val.fly(aircraft, cells, processes, case_timeout_s, aircraft_root)
        flown = sum(plan.flown.values())
        read = f", {cache.read} read from the cache ({cache.folder})" if cache is not None else " (no cache)"
        rows = val.cell_rows(cells, results, technique, hand=True)
        out.update(cells=rows, summary=val.summary(rows), panels=val.panels(rows),
                   flights=f"flights: {flown} flown{read}")
    if table is not None:
        rows = climb_check.fly(aircraft, table, climb_flights, climb_notes, processes, case_timeout_s,
                               aircraft_root)
        out.update(climbs=rows, climb_summary=climb_check.summary(rows))
    return Validation(**out)
