"""``harness validate``: an aircraft flown over every cell of one or more flight-manual charts.

Writes ``DIR/validate.csv`` (a row per cell: the chart's and JSBSim's ground roll and total, their errors,
the times, the lift-off CAS, the chart and the row's source, ok or failed with the reason),
``DIR/validate.json`` (the same rows and the summary: worst and mean absolute error per quantity and weight,
the cells failed) and ``DIR/validate.png`` (``harness.presentation.chart_page``'s heatmaps, a panel per weight and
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

from harness.api import Validation, validate
from harness.commands.defaults import DEFAULT_AIRCRAFT
from harness.io import output
from harness.io.output_units import in_units
from harness.reconcile import climb_check
from harness.reconcile import validate as validate_cells

EXIT_SOME_FAILED = 1
FILES = ("validate.csv", "validate.json", "validate.png")
CLIMB_FILES = ("validate_climb.csv", "validate_climb.json")


def _out_dir(text: str) -> Path:
    """--out: a folder, or a path where one can be made (checked before anything flies)."""
    out = Path(text)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out: {out} is a file, not a folder")
    return out


def main(args: argparse.Namespace) -> int:
    aircraft = args.aircraft or DEFAULT_AIRCRAFT
    out = _out_dir(args.out)
    # every file read and every speed checked before anything flies (harness.validate): bad input writes nothing
    got = validate(aircraft, charts=args.chart, climbs=args.climb, processes=args.processes, large=args.large,
                   case_timeout_s=args.case_timeout_s, aircraft_root=args.aircraft_root, use_cache=not args.no_cache)
    failed: list[str] = []
    written: list[Path] = []
    if got.cells is not None:
        failed += _take_off(got, args, out)
        written += [out / f for f in FILES]
    if got.climbs is not None:
        failed += _climb(got, args, out)
        written += [out / f for f in CLIMB_FILES]
    print(f"written: {', '.join(str(w) for w in written)}")
    for line in failed:
        print(f"harness validate: failed: {line}", file=sys.stderr)
    return EXIT_SOME_FAILED if failed else 0


def _take_off(got: Validation, args: argparse.Namespace, out: Path) -> list[str]:
    assert got.cells is not None and got.summary is not None and got.figure is not None
    rows, stats = got.cells, got.summary
    record = {"aircraft": got.aircraft, "charts": list(dict.fromkeys(str(c) for c in args.chart)),
              "stall_check": got.stall_check, "summary": stats,
              "figure": {"file": "validate.png", "panels": got.panels},
              "cells": rows[list(validate_cells.csv_columns())].to_dict(orient="records")}
    # everything computed: now the files, each atomically
    output.write_csv(out / "validate.csv", in_units(rows[list(validate_cells.csv_columns())], args.units))
    output.write_json(out / "validate.json", record)
    output.atomic_write_bytes(out / "validate.png", got.figure)
    print(validate_cells.page_text(rows), end="")
    print(validate_cells.summary_line(got.aircraft, stats))
    print(got.flights)
    return [f"{f['weight_lb']:g} lb, {f['pressure_altitude_ft']:g} ft, {f['oat_c']:g} C ({f['chart']}): {f['reason']}"
            for f in stats["failed"]]


def _climb(got: Validation, args: argparse.Namespace, out: Path) -> list[str]:
    assert got.climbs is not None and got.climb_summary is not None
    rows, stats = got.climbs, got.climb_summary
    record = {"aircraft": got.aircraft, "tables": list(dict.fromkeys(str(c) for c in args.climb)), "summary": stats,
              "rows": rows.to_dict(orient="records")}
    output.write_csv(out / "validate_climb.csv", rows)
    output.write_json(out / "validate_climb.json", record)
    print(climb_check.page_text(rows), end="")
    worst = "no row flew" if stats["worst_pct"] is None else \
        f"rate of climb worst {stats['worst_pct']:+.1f} %, mean |error| {stats['mean_abs_pct']:.1f} %"
    print(f"{got.aircraft} against its climb table: {stats['flown']} of {stats['rows']} rows flown; {worst}")
    return [f"climb at {f['weight_lb']:g} lb, {f['pressure_altitude_ft']:g} ft, {f['oat_c']:g} C ({f['table']}): "
            f"{f['note']}" for f in stats["failed"]]
