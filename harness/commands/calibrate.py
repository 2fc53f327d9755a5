"""``harness calibrate``: a project aircraft folder calibrated on one row of a manual's take-off chart.

The recipe is ``harness.studies.recipe.calibrate`` (``harness.calibrate`` from Python); this prints it. The
command runs the recipe in a worker process, as every other command flies JSBSim: a crash of JSBSim during the
calibration ends it with one line naming the signal, and nothing written (the folder is written all or nothing,
at the end).
"""
from __future__ import annotations

import argparse
import sys
from typing import Any

from harness.runner.executor import LocalExecutor

#: how long a calibration may take in its worker [s]: a fit of a few hundred row flights takes minutes
CALIBRATION_TIMEOUT_S = 24 * 3600.0


def _nothing() -> None:
    return None


def _calibrate(_state: None, kwargs: dict[str, Any]) -> tuple[dict[str, Any], Any]:
    """The recipe in the worker, printing as it goes; its record and folder back to the command."""
    from harness.api import calibrate
    verbose = kwargs.pop("verbose")
    got = calibrate(**kwargs, say=lambda line: print(line, flush=True),
                    progress=(lambda line: print(line, flush=True)) if verbose else None)
    return got.record, got.folder


def main(args: argparse.Namespace) -> int:
    start = tuple(float(v) for v in args.start.split(",")) if args.start else None
    if start is not None and len(start) != 3:
        raise ValueError(f"--start: give three numbers K_T,V_R_KCAS,THIRD, got {args.start!r}")
    kwargs = dict(base=args.base, chart=args.chart, name=args.name, out=args.out, speeds=args.speeds,
                  airspeed_calibration=args.airspeed_calibration, flaps_cmd_norm=args.flaps_cmd_norm,
                  mtow_lb=args.mtow_lb, temperature_correction=args.temperature_correction, start=start,
                  max_evaluations=args.max_evaluations, aircraft_root=args.aircraft_root, replace=args.replace,
                  climb=tuple(args.climb or ()), verbose=args.verbose)
    executor = LocalExecutor(_nothing, (), _calibrate, f"harness calibrate --base {args.base}", 1,
                             CALIBRATION_TIMEOUT_S)
    try:
        outcomes = executor.map([kwargs])
    finally:
        executor.close()
    [outcome] = outcomes or []
    if not outcome.ok:
        if outcome.kind == "input":
            raise ValueError(outcome.error)
        # the fit did not converge (FitFailed), JSBSim refused a flight, or the worker died (a crash)
        print(f"harness calibrate: failed: {outcome.error}; nothing written", file=sys.stderr)
        return 1
    rec, target = outcome.value
    c = rec["constants"]
    third = (f"theta_R {c['theta_rotate_deg']:.2f} deg (q_R {c['rotate_rate_degps']:g} deg/s, not fitted)"
             if c.get("theta_rotate_deg") is not None else f"q_R {c['rotate_rate_degps']:.2f} deg/s")
    gain = f", y {c['leaned_gain']:+.4f} (the climb table)" if c.get("leaned_gain") is not None else ""
    print(f"  k_T {c['ct_factor']:.4f}, v_R {c['v_rotate_kcas']:.2f} kt CAS, {third}{gain}; "
          f"worst error {rec['fit']['worst']:.3f} of its tolerance ({rec['fit']['evaluations']} evaluations)")
    for r in rec["residuals"]:
        print(f"  {r['oat_c']:4.0f} C: ground roll {r['ground_roll_error_pct']:+5.1f} %, over 50 ft "
              f"{r['total_error_pct']:+5.1f} %, lift-off {r['liftoff_kcas']:5.1f} kt CAS")
    if not rec["fit"]["within_tolerances"]:
        print(f"  the fit misses a tolerance (worst {rec['fit']['worst']:.3f} > 1): written as measured, the record "
              "says so (fit.within_tolerances)")
    # here: its module is the recipe's (scipy, pandas), which the parser of every command would import
    from harness.studies.calibration_record import RECORD_NAME
    print(f"written: {target}/ (takeoff.toml, {RECORD_NAME}, README.md)")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("calibrate", help="fit k_T, v_R and q_R (theta_R for the generic pilot) of a base aircraft "
                                         "on one row of a manual's chart and write a project aircraft folder")
    p.add_argument("--base", required=True, metavar="NAME", help="the JSBSim aircraft to calibrate (a package or "
                                                                 "project model; its files are never copied)")
    p.add_argument("--chart", required=True, metavar="FILE.csv",
                   help="one row of the manual's take-off chart (harness/io/manual_chart.py: one weight, one "
                        "pressure altitude, its temperatures, a source per row)")
    p.add_argument("--name", required=True, metavar="NAME", help="the new aircraft's name (its folder)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="where NAME/ is written (default the project's aircraft/)")
    p.add_argument("--speeds", default=None, metavar="FILE.csv",
                   help="the manual's technique by weight: weight_lb, liftoff_kias, speed_50ft_kias, source")
    p.add_argument("--airspeed-calibration", default=None, metavar="MANUAL",
                   help="the manual whose airspeed calibration (reference/airspeed_calibration.csv) turns KIAS into "
                        "KCAS (default: KIAS taken as KCAS, said in the record)")
    p.add_argument("--flaps-cmd-norm", type=float, default=None, metavar="X",
                   help="the model's fcs/flap-cmd-norm for the chart's flaps (default the base profile's)")
    p.add_argument("--mtow-lb", type=float, default=None, metavar="LB",
                   help="the aircraft's maximum take-off weight [lb] (default the base profile's, or the chart's)")
    p.add_argument("--temperature-correction", choices=("lycoming",), default=None,
                   help="add Lycoming's correction of the engine's power for temperature to the base (the profile "
                        "key [aircraft] temperature_correction; c172m's engine carries it)")
    p.add_argument("--climb", action="append", default=None, metavar="FILE.csv",
                   help="the manual's climb table (as harness validate --climb reads it), repeatable: y, the power "
                        "leaning for maximum rpm gains over full rich, is fitted on its rows flown leaned")
    p.add_argument("--start", default=None, metavar="K_T,V_R_KCAS,THIRD",
                   help="the fit's start (default neutral: 1, the manual's lift-off speed, and q_R 5 deg/s for "
                        "the project's pilot or, for the generic pilot, theta_R from the model's lift curve)")
    p.add_argument("--max-evaluations", type=int, default=None, metavar="N",
                   help="the limit of row flights of each Nelder-Mead run of the fit (the first and each restart) "
                        "(default harness.studies.calibrate.MAX_EVALUATIONS)")
    p.add_argument("--aircraft-root", default=None, metavar="DIR", help="a folder of your own aircraft, searched first")
    p.add_argument("--replace", action="store_true", help="write over an existing folder NAME/")
    p.add_argument("--verbose", action="store_true", help="print every evaluation of the fit")
