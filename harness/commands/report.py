"""``harness report``: the reconciliation report (results/report.html, report.md, cases.csv).

Every number in the report comes from the analytic and harness APIs (``run_matrix``,
``compare``, the methods); the sections (``harness.report``, one module each) arrange them into
tables, figures and sentences. The explanation is written from the numbers of the run, not canned.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.api import write_report


def main(args: argparse.Namespace) -> int:
    aircraft = tuple(a.strip() for a in args.aircraft.split(",") if a.strip()) if args.aircraft else None
    if args.aircraft is not None and not aircraft:
        raise ValueError("--aircraft: give one or more aircraft names, comma-separated")
    rep = write_report(args.out, aircraft=aircraft, processes=args.processes, case_timeout_s=args.case_timeout_s,
                 aircraft_root=args.aircraft_root, use_cache=not args.no_cache, units=args.units)
    print(f"report: {Path(args.out) / 'report.html'} ({rep.provenance['cases']} cases, "
          f"{len(rep.failed)} failed, {rep.provenance['run time [s]']} s; flights: {rep.provenance['flights']})")
    for label, err in rep.failed:
        print(f"  FAILED {label}: {err}", file=sys.stderr)
    print(f"regression: {rep.regression}")
    for p in rep.explanation:
        print(f"- {p}")
    return 0
