"""``harness nightly``: the suite flown, every figure held to the baseline and the invariants; the flying and the
checks are ``harness.regression``'s, the baseline folder ``regression.baseline``'s, the page ``report.nightly_page``'s.

Exit 0 when every figure is within its tolerance and every invariant holds, 1 when a figure
moved, an invariant broke or a case did not fly, 2 when it cannot run (a missing or malformed
baseline, suite or tolerance file, named). Writes ``DIR/nightly.md``, ``DIR/nightly.html``,
``DIR/figures.csv`` (this run's figures, the baseline's format), the JUnit file if asked, and
one run in the history database (one transaction).
"""
from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import pandas as pd

from harness.io import history, output
from harness.io.history import UpdateRow
from harness.io.junit import write_junit
from harness.regression.baseline import (
    DEFAULT_BASELINE,
    changed_figures,
    held_baseline,
    run_provenance,
    write_baseline,
)
from harness.regression.nightly import (
    Check,
    baseline_checks,
    figures_and_status,
    fly_suite,
    history_rows,
    invariant_checks,
    what_changed,
)
from harness.regression.suite import (
    DEFAULT_SUITE,
    load_suite,
)
from harness.report import nightly_page
from harness.report.nightly_page import EXIT_MOVED
from harness.sim.paths import CHECKOUT

DEFAULT_HISTORY = Path("results") / "history.sqlite"
DEFAULT_OUT = Path("results") / "nightly"


def _check_update(args: argparse.Namespace) -> None:
    """ValueError where ``--update-baseline`` lacks its reason or, for the default baseline, a checkout."""
    if args.update_baseline and not (args.reason or "").strip():
        raise ValueError("--update-baseline: give --reason TEXT, why these numbers are the new baseline")
    if args.update_baseline and args.baseline is None and CHECKOUT is None:
        raise ValueError("--update-baseline: the default baseline is committed with the project; "
                         "run it in a checkout or give --baseline DIR")


def _updates(baseline_dir: Path, figures: pd.DataFrame) -> list[UpdateRow]:
    updates, why_not = changed_figures(baseline_dir, figures)
    if why_not:
        print(f"harness nightly: the old baseline is not compared ({why_not})", file=sys.stderr)
    return updates


def _write_pages(args: argparse.Namespace, out: Path, figures: pd.DataFrame, md: str, page: str,
                 trend: bytes | None, checks: Sequence[Check], started: float) -> None:
    """The run's files: its figures, the page as markdown and HTML, the trend, the JUnit file if asked."""
    output.write_csv(out / "figures.csv", figures)
    output.atomic_write_text(out / "nightly.md", md + "\n")
    output.atomic_write_text(out / "nightly.html", page)
    if trend:
        output.atomic_write_bytes(out / "nightly_trend.png", trend)
    if args.junit:
        write_junit(args.junit, checks, time.perf_counter() - started)


def _say_failures(checks: Sequence[Check], failed: Sequence[Check], changes: Sequence[str], out: Path) -> None:
    """The summary line, the first failures, and what changed since the baseline."""
    n_moved = sum(1 for c in failed if c.kind == "baseline")
    print(f"nightly: {len(checks)} checks, {n_moved} figures moved, {len(failed) - n_moved} invariants or cases "
          f"failed, {sum(1 for c in checks if c.skipped)} known failures; {out / 'nightly.html'}")
    for c in failed[:20]:
        print(f"  FAILED [{c.group}] {c.case}: {c.name}: {c.message}", file=sys.stderr)
    if len(failed) > 20:
        print(f"  ... and {len(failed) - 20} more (see {out / 'nightly.md'})", file=sys.stderr)
    for line in changes:
        print(f"  changed since the baseline: {line}", file=sys.stderr)


def main(args: argparse.Namespace) -> int:
    suite_path = Path(args.suite) if args.suite else DEFAULT_SUITE
    baseline_dir = Path(args.baseline) if args.baseline else DEFAULT_BASELINE
    history_path = Path(args.history) if args.history else DEFAULT_HISTORY
    out = Path(args.out) if args.out else DEFAULT_OUT
    _check_update(args)
    groups = load_suite(suite_path)
    base = None if args.update_baseline else held_baseline(baseline_dir, groups)
    started = time.perf_counter()
    flown = fly_suite(groups, processes=args.processes, case_timeout_s=args.case_timeout_s,
                      aircraft_root=args.aircraft_root)
    figures, status = figures_and_status(flown)
    prov = run_provenance(suite_path, groups, args.aircraft_root)
    checks = invariant_checks(figures, status, groups)
    if base is not None:
        checks += baseline_checks(figures, base.figures, base.tolerances, baseline_dir / "tolerances.toml")
    failed = [c for c in checks if not c.ok and not c.skipped]
    exit_code = EXIT_MOVED if failed else 0
    changes = (what_changed(base.provenance if base is not None else {}, prov)
               if any(c.kind == "baseline" for c in failed) else [])
    results = history_rows(checks, figures, against_baseline=base is not None)
    updates = _updates(baseline_dir, figures) if args.update_baseline else []
    # the history holds what happened: the run is recorded last, with the exit code the command gives and a
    # baseline update only where the baseline was written (a refused one is kind "baseline-refused")
    this_run = [(group, case, figure, value) for group, case, figure, value, *_ in results] if base is not None else []
    trend = nightly_page.trend(history_path, groups, this_run, prov["time_utc"])
    reason = args.reason if args.update_baseline else None
    md, page = nightly_page.render(checks, changes, trend, prov, exit_code, reason, args.units)
    kind = "baseline-refused" if args.update_baseline else "nightly"

    def record(code: int) -> None:
        history.record_run(history_path, dict(prov, exit_code=code, kind=kind, reason=reason), results,
                           updates if kind == "baseline-update" else [])
    try:
        _write_pages(args, out, figures, md, page, trend, checks, started)
        if args.update_baseline and failed:
            # a baseline is what a good run gives: one with cases that did not fly or broke an invariant is
            # refused
            print(f"harness nightly: --update-baseline refused: {len(failed)} checks failed (cases that did not "
                  f"fly or invariants broken); the baseline {baseline_dir} is unchanged", file=sys.stderr)
        elif args.update_baseline:
            write_baseline(baseline_dir, figures, prov, args.reason, md)
            kind = "baseline-update"
            print(f"baseline rewritten: {baseline_dir} ({len(updates)} figures changed; reason: {args.reason})")
    except OSError:
        record(1)               # the run flew; what it could not write, the command says (exit 1)
        raise
    record(exit_code)
    _say_failures(checks, failed, changes, out)
    return exit_code
