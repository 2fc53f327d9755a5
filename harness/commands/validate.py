"""``harness validate``: an aircraft flown over every cell of one or more flight-manual charts.

Writes ``DIR/validate.csv`` (a row per cell: the chart's and JSBSim's ground roll and total, their errors,
the times, the lift-off CAS, the chart and the row's source, ok or failed with the reason),
``DIR/validate.json`` (the same rows and the summary: worst and mean absolute error per quantity and weight,
the cells failed) and ``DIR/validate.png`` (``harness.io.chart_page``'s heatmaps, a panel per weight and
quantity), all at the end, atomically; prints the errors as the manual's page and one summary line.
With ``--climb``, the manual's climb tables too (``harness.reconcile.climb_check``): ``DIR/validate_climb.csv``
(a row per table row: the table's and JSBSim's rate of climb, the error) and ``DIR/validate_climb.json``.

Exit 0 when every cell flew, whatever the errors (validation measures, it does not judge), 1 when a cell
did not fly (the others written, each failure named), 2 for bad input with nothing written: a malformed
chart, an unknown aircraft, a chart's lift-off speed below the model's stall speed.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

import pandas as pd

from harness.commands.defaults import DEFAULT_AIRCRAFT
from harness.io import figures, output
from harness.reconcile import climb_check, validate
from harness.runner.flightcache import FlightCache
from harness.runner.flightplan import FlightPlan
from harness.sim.aircraft import get_profile

EXIT_SOME_FAILED = 1
FILES = ("validate.csv", "validate.json", "validate.png")
CLIMB_FILES = ("validate_climb.csv", "validate_climb.json")


def _out_dir(text: str) -> Path:
    """--out: a folder, or a path where one can be made (checked before anything flies)."""
    out = Path(text)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out: {out} is a file, not a folder")
    return out


def _fly(aircraft: str, cells: pd.DataFrame, args: argparse.Namespace) -> tuple[list[Any], str]:
    """Every cell through a flight plan with the flight cache (the report's): a cell flown before with the
    same files, case and code is read, not flown. Returns the results and a line saying what was flown."""
    cache = None if args.no_cache else FlightCache()
    plan = FlightPlan(validate.flights(aircraft, cells, args.aircraft_root), args.processes, args.case_timeout_s,
                      flight_cache=cache)
    with plan:
        results = validate.fly(aircraft, cells, args.processes, args.case_timeout_s, args.aircraft_root)
    flown = sum(plan.flown.values())
    read = f", {cache.read} read from the cache ({cache.folder})" if cache is not None else " (no cache)"
    return results, f"flights: {flown} flown{read}"


def main(args: argparse.Namespace) -> int:
    aircraft = args.aircraft or DEFAULT_AIRCRAFT
    out = _out_dir(args.out)
    if not args.chart and not args.climb:
        raise ValueError("give a take-off chart (--chart FILE.csv) or a climb table (--climb FILE.csv), or both")
    get_profile(aircraft, args.aircraft_root)         # an unknown aircraft or a bad profile: exit 2 at once
    # every file read and every speed checked before anything flies: bad input writes nothing
    cells = validate.read_charts(args.chart) if args.chart else None          # malformed: ChartError, exit 2
    climbs = climb_check.read_tables(args.climb) if args.climb else None
    if climbs is not None:
        climb_check.payloads(aircraft, climbs, args.aircraft_root)             # flaps the profile cannot set
    failed: list[str] = []
    written: list[Path] = []
    if cells is not None:
        failed += _take_off(aircraft, cells, args, out)
        written += [out / f for f in FILES]
    if climbs is not None:
        failed += _climb(aircraft, climbs, args, out)
        written += [out / f for f in CLIMB_FILES]
    print(f"written: {', '.join(str(w) for w in written)}")
    for line in failed:
        print(f"harness validate: failed: {line}", file=sys.stderr)
    return EXIT_SOME_FAILED if failed else 0


def _take_off(aircraft: str, cells: pd.DataFrame, args: argparse.Namespace, out: Path) -> list[str]:
    technique = validate.profile_technique(aircraft, args.aircraft_root)
    stall_check = validate.check_speeds(aircraft, cells, technique, args.aircraft_root)   # below stall: exit 2
    results, flights_line = _fly(aircraft, cells, args)
    rows = validate.cell_rows(cells, results, technique)
    stats = validate.summary(rows)
    charts = list(dict.fromkeys(str(c) for c in args.chart))
    png = figures.chart_error_maps(rows, f"{aircraft} against {', '.join(Path(c).name for c in charts)} [%]")
    record = {"aircraft": aircraft, "charts": charts, "stall_check": stall_check, "summary": stats,
              "figure": {"file": "validate.png", "panels": validate.panels(rows)},
              "cells": rows[list(validate.CSV_COLUMNS)].to_dict(orient="records")}
    # everything computed: now the files, each atomically
    output.write_csv(out / "validate.csv", rows[list(validate.CSV_COLUMNS)])
    output.write_json(out / "validate.json", record)
    output.atomic_write_bytes(out / "validate.png", png)
    print(validate.page_text(rows), end="")
    print(validate.summary_line(aircraft, stats))
    print(flights_line)
    return [f"{f['weight_lb']:g} lb, {f['pressure_altitude_ft']:g} ft, {f['oat_c']:g} C ({f['chart']}): {f['reason']}"
            for f in stats["failed"]]


def _climb(aircraft: str, climbs: pd.DataFrame, args: argparse.Namespace, out: Path) -> list[str]:
    rows = climb_check.fly(aircraft, climbs, args.processes, args.case_timeout_s, args.aircraft_root)
    stats = climb_check.summary(rows)
    record = {"aircraft": aircraft, "tables": list(dict.fromkeys(str(c) for c in args.climb)), "summary": stats,
              "rows": rows.to_dict(orient="records")}
    output.write_csv(out / "validate_climb.csv", rows)
    output.write_json(out / "validate_climb.json", record)
    print(climb_check.page_text(rows), end="")
    worst = "no row flew" if stats["worst_pct"] is None else \
        f"rate of climb worst {stats['worst_pct']:+.1f} %, mean |error| {stats['mean_abs_pct']:.1f} %"
    print(f"{aircraft} against its climb table: {stats['flown']} of {stats['rows']} rows flown; {worst}")
    return [f"climb at {f['weight_lb']:g} lb, {f['pressure_altitude_ft']:g} ft, {f['oat_c']:g} C ({f['table']}): "
            f"{f['note']}" for f in stats["failed"]]
