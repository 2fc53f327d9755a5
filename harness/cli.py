"""The single entry point: ``harness <subcommand>``.

Exit codes: 0 success, 1 a run that did not reach its goal, 2 bad input (with a
one-line message naming the field, no traceback).
"""
from __future__ import annotations

import argparse
import importlib
import os
import platform
import signal
import sqlite3
import sys
import threading
from collections.abc import Sequence
from typing import Any

from harness.commands.defaults import DEFAULT_AIRCRAFT
from harness.runner.executor import CASE_TIMEOUT_S, INTERRUPTED, Terminated, interrupt


def _processes(text: str) -> int:
    """--processes: a whole number of worker processes, at least 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number of processes, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {n}")
    return n


def _case_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--case", metavar="FILE.toml", help="case file with the keys of harness keys")
    p.add_argument("--set", metavar="KEY=VALUE", action="append", default=[],
                   help="override one case key (repeatable)")


def _method_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--method", action="append", default=[], metavar="MODULE:FUNCTION",
                   help="add your own hand method beside the document's (MODULE:FUNCTION or FILE.py:FUNCTION, "
                        "a function of the case returning (s_m, t_s)); repeatable; installed packages' methods "
                        "(entry points 'takeoff_harness.methods') are always added")


def _script_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--script", default=None, metavar="FILE.xml",
                   help="fly your own JSBSim take-off script as written (its aircraft, initial condition, events "
                        "and pilot) under the harness's recorder, events, run checks and reconciliation")


def _aircraft_options(p: argparse.ArgumentParser, what: str = "fly") -> None:
    from harness.sim.model.aircraft import known_aircraft
    found = known_aircraft()
    p.add_argument("--aircraft", default=None, metavar="NAME",
                   help=f"the aircraft to {what} (default {DEFAULT_AIRCRAFT}): a folder NAME/NAME.xml found in "
                        f"--aircraft-root, then the project's aircraft/, then the jsbsim package's; found here: "
                        + ", ".join(found))
    p.add_argument("--aircraft-root", default=None, metavar="DIR",
                   help="a folder of your own aircraft (DIR/NAME/NAME.xml, its profile DIR/NAME/takeoff.toml), "
                        "searched first: your own aircraft, or your own copy of the project's")


def version_line() -> str:
    """``harness --version``: the harness's version (pyproject.toml's, ``harness._version``) and the jsbsim
    and Python it runs on, as a bug report needs them."""
    from importlib import metadata

    from harness import __version__
    try:
        jsbsim = metadata.version("jsbsim")
    except metadata.PackageNotFoundError:
        jsbsim = "not installed"
    return f"harness {__version__} (jsbsim {jsbsim}, Python {platform.python_version()})"


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="harness", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=version_line(),
                        help="print the version of the harness, and of the jsbsim and Python it runs on, and exit")
    sub = parser.add_subparsers(dest="command", required=True)
    hand = sub.add_parser("hand", help="every hand method of the document on one case")
    _case_options(hand)
    hand.add_argument("--regulatory-wind", action="store_true",
                      help="count 50 %% of a headwind and 150 %% of a tailwind (JAR-OPS 1.530(c)(6))")
    hand.add_argument("--json", action="store_true", help="print JSON instead of a table")
    hand.add_argument("--units", choices=["si", "us"], default="si",
                      help="the table in kg, m, m/s, N (si) or lb, ft, kt, lbf (us); --json stays SI")
    _method_option(hand)
    hand.add_argument("--large", action="store_true", help="an Euler step so small that it takes more steps than the "
                                                           "size guard (analytic.methods.MAX_EULER_STEPS), knowingly")
    for name, text in (("run", "one JSBSim take-off: time history and events"),
                       ("compare", "one JSBSim take-off against every hand method, (a) and (b)")):
        p = sub.add_parser(name, help=text)
        _aircraft_options(p)
        _script_option(p)
        _case_options(p)
        p.add_argument("--regulatory-wind", action="store_true",
                       help="count 50 %% of a headwind and 150 %% of a tailwind (JAR-OPS 1.530(c)(6))")
        p.add_argument("--rate-hz", type=float, default=120.0, help="integration rate [Hz] (default 120)")
        p.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                       help=f"wall-clock limit of the run [s] (default {CASE_TIMEOUT_S:g})")
        p.add_argument("--root", default=None, help=argparse.SUPPRESS)  # another JSBSim root (tests)
        p.add_argument("--out", required=(name == "run"), metavar="DIR", help="directory for the result files")
        p.add_argument("--units", choices=["si", "us"], default="si",
                       help="the CSV files' distances, speeds, masses and forces in SI (si) or ft, kt, lb, lbf (us)")
        if name == "compare":
            _method_option(p)
    rep = sub.add_parser("report", help="the reconciliation report of the default case matrix")
    rep.add_argument("--out", default="results", metavar="DIR", help="output directory (default results/)")
    rep.add_argument("--processes", type=_processes, default=None, help="worker processes (default: all cores)")
    rep.add_argument("--aircraft", default=None, metavar="A,B,C",
                     help="the aircraft of the section per aircraft class, comma-separated (default "
                          "c172_roll,c172m,c172p); the default matrix keeps its cases")
    rep.add_argument("--aircraft-root", default=None, metavar="DIR",
                     help="a folder of your own aircraft, searched first (or your copy of the project's: "
                          "c172_roll/, c172m/)")
    rep.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                     help=f"wall-clock limit of one case [s] (default {CASE_TIMEOUT_S:g})")
    rep.add_argument("--no-cache", action="store_true",
                     help="fly every flight and build every table and figure; neither read nor write the cache")
    rep.add_argument("--units", choices=["si", "us"], default="si",
                     help="the page's tables and figures, cases.csv and the runs' time histories in SI (si) or "
                          "ft, kt, lb, lbf (us)")
    _method_option(rep)
    wi = sub.add_parser("whatif",
                        help="a grid of take-offs (density altitude, mass, wind, surface) against the hand methods")
    _aircraft_options(wi)
    _script_option(wi)
    _case_options(wi)
    wi.add_argument("--grid", metavar="KEY=SPEC", action="append", default=[],
                    help="an axis: v1,v2,... or start:stop:step (stop included on the grid); repeatable")
    wi.add_argument("--sample", metavar="KEY=DIST", action="append", default=[],
                    help="a sampled key: normal(mean,sd), uniform(lo,hi), triangular(lo,mode,hi) or "
                         "choice(a,b,...); repeatable; with --grid, every cell gets the samples")
    wi.add_argument("--samples", type=int, default=None, metavar="N", help="how many samples (with --sample)")
    wi.add_argument("--seed", type=int, default=0, help="seed of the samples (default 0)")
    wi.add_argument("--sampler", choices=["lhs", "random", "saltelli"], default="lhs",
                    help="Latin hypercube (default), plain random, or Saltelli's design (Sobol indices)")
    wi.add_argument("--regulatory-wind", action="store_true",
                    help="count 50 %% of a headwind and 150 %% of a tailwind (JAR-OPS 1.530(c)(6))")
    wi.add_argument("--processes", type=_processes, default=None, help="worker processes (default: all cores)")
    wi.add_argument("--executor", choices=["local", "dask"], default="local",
                    help="where the cases run: local processes (default) or a Dask cluster")
    wi.add_argument("--scheduler", metavar="ADDR", default=None,
                    help="the Dask scheduler (tcp://host:8786); without it, a local Dask cluster")
    wi.add_argument("--no-cache", action="store_true", help="fly every case; neither read nor write the cache")
    wi.add_argument("--large", action="store_true",
                    help="fly more cases (grid cells times samples) than the size guard allows "
                         "(harness.studies.grid.MAX_CASES), knowingly: refused otherwise")
    wi.add_argument("--units", choices=["si", "us"], default="si",
                    help="the flight-manual tables and the figures' distances in m (si) or ft (us), whatif.csv in "
                         "SI or ft, kt, lb, lbf")
    _method_option(wi)
    wi.add_argument("--keep-timehistories", action="store_true", help="also write DIR/runs/caseNNNNN/ per case")
    wi.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                    help=f"wall-clock limit of one case [s] (default {CASE_TIMEOUT_S:g})")
    wi.add_argument("--out", required=True, metavar="DIR", help="directory for whatif.csv, .md, .html")
    va = sub.add_parser("validate", help="an aircraft over every cell of a flight manual's take-off chart(s): "
                                         "JSBSim against the chart, as the manual's page")
    _aircraft_options(va, "validate")
    va.add_argument("--chart", action="append", default=[], metavar="FILE.csv",
                    help="a manual's take-off chart (harness/io/manual_chart.py: units in the column names, a "
                         "source per row); repeatable")
    va.add_argument("--climb", action="append", default=[], metavar="FILE.csv",
                    help="a manual's climb table (rate of climb at the climb speed, the same format with "
                         "climb_speed_kias and rate_of_climb_fpm); repeatable; validate_climb.csv, .json")
    va.add_argument("--processes", type=_processes, default=None, help="worker processes (default: all cores)")
    _method_option(va)
    va.add_argument("--units", choices=["si", "us"], default="si",
                    help="validate.csv's distances in m (si) or ft (us), as the chart prints them")
    va.add_argument("--large", action="store_true", help="fly more chart cells and climb rows than the size guard "
                                                         "allows (harness.reconcile.validate.MAX_CELLS), knowingly")
    va.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                    help=f"wall-clock limit of one cell [s] (default {CASE_TIMEOUT_S:g})")
    va.add_argument("--no-cache", action="store_true", help="fly every cell; neither read nor write the cache")
    va.add_argument("--out", required=True, metavar="DIR", help="directory for validate.csv, .json, .png "
                                                                   "(and validate_climb.csv, .json)")
    li = sub.add_parser("limit", help="the largest mass (or altitude, OAT, tailwind) that fits a runway")
    li.add_argument("--available-m", type=float, required=True, metavar="M", help="runway available [m]")
    li.add_argument("--distance", choices=["liftoff", "50ft"], default="liftoff", help="lift-off or to 50 ft")
    li.add_argument("--solve", required=True, choices=["mass_kg", "pressure_altitude_m", "oat_c", "headwind_mps"],
                    help="the key to solve for (headwind_mps: the largest tailwind, negative)")
    li.add_argument("--factor", type=float, default=1.0, help="factor on the distance (a margin, >= 1)")
    _aircraft_options(li)
    _case_options(li)
    li.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                    help=f"wall-clock limit of one run [s] (default {CASE_TIMEOUT_S:g})")
    li.add_argument("--json", action="store_true", help="print JSON")
    li.add_argument("--units", choices=["si", "us"], default="si",
                    help="the answer in kg, m, m/s (si) or lb, ft, kt (us); --json stays SI")
    _method_option(li)
    ni = sub.add_parser("nightly", help="the regression suite: every figure against the baseline and the invariants")
    ni.add_argument("--suite", metavar="FILE.toml", help="the suite (default: suites/nightly.toml)")
    ni.add_argument("--baseline", metavar="DIR", help="baseline folder with cases.csv and tolerances.toml "
                                                      "(default: results/baseline/)")
    ni.add_argument("--history", metavar="FILE.sqlite", help="history database (default: results/history.sqlite)")
    ni.add_argument("--junit", metavar="FILE.xml", help="also write a JUnit XML file (one testcase per check)")
    ni.add_argument("--out", metavar="DIR", help="directory for nightly.md, .html, figures.csv "
                                                 "(default: results/nightly/)")
    ni.add_argument("--processes", type=_processes, default=None, help="worker processes (default: all cores)")
    _method_option(ni)
    ni.add_argument("--units", choices=["si", "us"], default="si",
                    help="the page's figures in SI (si) or ft and lbf (us); the baseline, the history and JUnit "
                         "stay SI")
    ni.add_argument("--update-baseline", action="store_true", help="accept this run's figures as the new baseline")
    ni.add_argument("--reason", metavar="TEXT", help="why the new numbers are right (needed with --update-baseline)")
    ni.add_argument("--aircraft-root", default=None, metavar="DIR", help="fly your own copy of the aircraft folders")
    ni.add_argument("--case-timeout-s", type=float, default=CASE_TIMEOUT_S,
                    help=f"wall-clock limit of one case [s] (default {CASE_TIMEOUT_S:g})")
    hi = sub.add_parser("history", help="a nightly figure over time, from the history database")
    hi.add_argument("--history", metavar="FILE.sqlite", help="history database (default: results/history.sqlite)")
    hi.add_argument("--figure", default="jsbsim_liftoff.s_m", help="figure name or glob (default jsbsim_liftoff.s_m)")
    hi.add_argument("--case", default="*", help="case name glob (default: every case)")
    hi.add_argument("--plot", metavar="FILE.png", help="also plot it")
    hi.add_argument("--units", choices=["si", "us"], default="si",
                    help="distances in m (si) or ft (us), forces in N or lbf, each figure renamed so")
    sub.add_parser("keys", help="print the case keys with unit, default and meaning (Markdown)")
    pr = sub.add_parser("profile", help="an aircraft's take-off profile as resolved: each value and where it came from")
    pr.add_argument("name", nargs="?", default=DEFAULT_AIRCRAFT, metavar="NAME",
                    help=f"the aircraft (default {DEFAULT_AIRCRAFT}), found as --aircraft is")
    pr.add_argument("--aircraft-root", default=None, metavar="DIR",
                    help="a folder of your own aircraft, searched first")
    pr.add_argument("--json", action="store_true", help="print JSON")
    pr.add_argument("--units", choices=["si", "us"], default="si",
                    help="masses, lengths and areas in kg, m, m^2 (si) or lb, ft, ft^2 (us); speeds are in kt CAS")
    pr.add_argument("--engine", action="store_true",
                    help="also measure the engine's full-throttle lapse against Gagg-Ferrar (a static run-up at "
                         "best-power mixture, sea level to 12 000 ft, standard day: a few seconds)")
    from harness.commands import calibrate as calibrate_command
    calibrate_command.add_parser(sub)
    from harness.commands import charts as charts_command
    charts_command.add_parser(sub)
    return parser


def _unraisable(info: Any) -> None:
    """Python's unraisable hook but for the interrupt our own handler raised (kept in ``INTERRUPTED``)."""
    if isinstance(info.exc_value, KeyboardInterrupt) and INTERRUPTED.is_set():
        return
    sys.__unraisablehook__(info)


def _on_sigint(signum: int, frame: object) -> None:
    # kept (INTERRUPTED): a KeyboardInterrupt raised in a weakref callback is dropped by Python
    raise interrupt(signum)


#: the signals the command line ends a command on, cleanly, and the handler each replaces where it is Python's
#: default: Ctrl-C, and SIGTERM (``timeout``, ``kill``, a cancelled CI job), which by default ends Python at
#: once and leaves the workers behind
HANDLED = {signal.SIGINT: signal.default_int_handler, signal.SIGTERM: signal.SIG_DFL}


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    # Ctrl-C and SIGTERM end the command, remembered (harness.runner.executor.INTERRUPTED); not where the
    # signal is ignored or handled by someone else, nor outside the main thread (signal handlers live there)
    ours: dict[signal.Signals, Any] = {}
    if threading.current_thread() is threading.main_thread():
        for signum, default in HANDLED.items():
            previous = signal.getsignal(signum)
            if previous is default:
                ours[signum] = previous
                signal.signal(signum, _on_sigint)
        INTERRUPTED.clear()
    # a signal's KeyboardInterrupt raised inside a weakref callback or __del__ is dropped by Python, which prints
    # it as "Exception ignored ... Traceback": INTERRUPTED keeps it, so it is not printed
    previous_hook = sys.unraisablehook
    if ours:
        sys.unraisablehook = _unraisable
    try:
        return _command(args)
    finally:
        sys.unraisablehook = previous_hook
        for signum, previous in ours.items():
            signal.signal(signum, previous)


def _check_targets(args: argparse.Namespace) -> None:
    """Where the command writes, checked before anything flies (ValueError naming the option)."""
    from harness.io import history, output
    if getattr(args, "out", None):
        output.check_target(args.out, "--out")
    if getattr(args, "history", None):
        history.check(args.history, writes=args.command == "nightly")


def _command(args: argparse.Namespace) -> int:
    from analytic import registry
    if hasattr(args, "method"):       # a command that lists the hand methods: those installed packages publish
        from harness.reconcile import added_methods
        for line in added_methods.load_entry_points():
            print(f"harness {args.command}: {line}", file=sys.stderr)
    before = set(registry.registry_ids())
    try:
        return _dispatch(args)
    finally:
        # an added method that failed: one line each (its rows say "failed" with the reason)
        for line in registry.take_failures():
            print(f"harness {args.command}: {line}", file=sys.stderr)
        # --method's are this command's: a caller that runs main() again (a notebook, the tests) starts clean
        for method_id in set(registry.registry_ids()) - before:
            registry.unregister(method_id)


#: each subcommand: its module under ``harness.commands`` and the function that runs it
COMMANDS = {"hand": ("hand", "main"), "run": ("runcmd", "run_main"), "compare": ("runcmd", "compare_main"),
            "report": ("report", "main"), "whatif": ("whatif", "main"), "validate": ("validate", "main"),
            "limit": ("limit", "main"), "nightly": ("nightly", "main"), "history": ("history", "main"),
            "profile": ("profile", "main"), "calibrate": ("calibrate", "main"), "charts": ("charts", "main"),
            "keys": ("keys", "main")}


def _dispatch(args: argparse.Namespace) -> int:
    try:
        _check_targets(args)
        if hasattr(args, "method"):
            from harness.reconcile import added_methods
            added_methods.load_specs(args.method)
        module, entry = COMMANDS[args.command]
        # imported when it runs: a command loads only what it uses (``harness --version`` no JSBSim at all)
        return int(getattr(importlib.import_module(f"harness.commands.{module}"), entry)(args))
    except ValueError as exc:
        print(f"harness {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        # JSBSim refused the case or failed in the run: no valid take-off, said in one line
        print(f"harness {args.command}: failed: {exc}", file=sys.stderr)
        return 1
    except Terminated:
        print(f"harness {args.command}: terminated (SIGTERM); nothing was written that looks complete",
              file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        # the workers are already gone (the executor kills them); files are written only at the end
        print(f"harness {args.command}: interrupted; nothing was written that looks complete", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader went away (`harness report | head`): not an error of ours, and no traceback
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except OSError as exc:
        # a file that could not be written after the checks (a full disk, a folder removed meanwhile)
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"harness {args.command}: failed: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except sqlite3.Error as exc:
        print(f"harness {args.command}: failed: the history database: {exc}", file=sys.stderr)
        return 1
    return 2


if __name__ == "__main__":
    sys.exit(main())
