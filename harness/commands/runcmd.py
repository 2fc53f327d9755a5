"""``harness run`` and ``harness compare``: one JSBSim take-off, alone or against the hand methods."""
from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from analytic import LABELS
from harness.api import Run, compare, fly
from harness.commands.defaults import DEFAULT_AIRCRAFT
from harness.io import output
from harness.io.caseio import gather
from harness.io.output_units import axis_unit, in_units
from harness.sim.conditions import RUN_KEYS

if TYPE_CHECKING:
    from harness.sim.record.timehistory import RunResult

EXIT_NO_LIFT_OFF = 1


def _fly(args: argparse.Namespace) -> RunResult:
    """One take-off, flown in a worker process (``harness.fly``): a crash of JSBSim comes back as one line."""
    aircraft = args.aircraft if (args.aircraft or args.script) else DEFAULT_AIRCRAFT
    return fly(aircraft, **gather(args.case, args.set, RUN_KEYS), regulatory_wind=args.regulatory_wind,
               rate_hz=args.rate_hz, aircraft_root=args.aircraft_root, case_timeout_s=args.case_timeout_s,
               script=args.script, root=args.root).result


def _verdict(args: argparse.Namespace, result: RunResult) -> int:
    """Exit code of a run; a run that is not a valid take-off says why in one line on stderr."""
    if result.status == "ok":
        return 0
    print(f"harness {args.command}: {result.status}", file=sys.stderr)
    return EXIT_NO_LIFT_OFF


def run_main(args: argparse.Namespace) -> int:
    result = _fly(args)
    output.write_run(result, args.out, args.units)
    print(result.summary())
    print(output.written_line(result, args.out))
    return _verdict(args, result)


def comparison_table(result: RunResult, table: pd.DataFrame, budget: Mapping[str, float] | None,
                     notes: Sequence[str] = (), budget_why: str = "", system: str = "si") -> str:
    """What ``harness compare`` prints; ``system`` "us": distances in ft (the international foot)."""
    crossing, liftoff = result.events["v_lof_crossing"], result.events["liftoff"]
    if crossing is None:
        raise ValueError(f"{result.aircraft}: the run did not reach v_LOF ({result.status}): nothing to compare")
    k, u = axis_unit("_m", system)
    lines = [result.summary(), "",
             f"JSBSim: v_LOF crossing s = {crossing['s_m'] * k:.1f} {u}, t = {crossing['t_s']:.2f} s"
             + (f"; lift-off s = {liftoff['s_m'] * k:.1f} {u}, t = {liftoff['t_s']:.2f} s" if liftoff else ""),
             "", f"{'method':<24}{'thrust':<10}{f's_G [{u}]':>9}{'t [s]':>8}{'ds cross':>10}{'dt cross':>10}"
             f"{'ds LOF':>9}{'dt LOF':>9}"]
    for _, r in table.iterrows():
        if r["status"] != "ok":
            why = r["note"] if r["status"] in ("not_applicable", "failed") else f"no lift-off: {r['note']}"
            lines.append(f"{LABELS[r['method']]:<24}{r['thrust_model']:<10}  {why}")
            continue
        lof = (f"{r['ds_vs_liftoff_pct']:>8.1f}%{r['dt_vs_liftoff_pct']:>8.1f}%"
               if "ds_vs_liftoff_pct" in r and np.isfinite(r["ds_vs_liftoff_pct"]) else "")
        lines.append(f"{LABELS[r['method']]:<24}{r['thrust_model']:<10}{r['s_m'] * k:>9.1f}{r['t_s']:>8.2f}"
                     f"{r['ds_vs_crossing_pct']:>9.2f}%{r['dt_vs_crossing_pct']:>9.2f}%" + lof)
    lines += ["", "thrust: document = the m-file propeller (a); jsbsim = this run's propeller, model aero and mu (b)"]
    lines += [f"(b) as read from the run: {n}" for n in notes]
    if budget is None:
        lines.append(f"gap between the (b) reference ODE and JSBSim: not worked out ({budget_why})")
        return "\n".join(lines)
    b = {name: value * k for name, value in budget.items()}
    lines += ["gap between the (b) reference ODE and JSBSim at the v_LOF crossing:",
              f"  lift/drag as recorded instead of the model polar   {b['from_aero_coefficients_m']:+8.3f} {u}",
              f"  gear force as recorded instead of mu (m g - L)     {b['from_gear_friction_m']:+8.3f} {u}",
              f"  not a function of speed (transients)               {b['from_non_quasi_steady_m']:+8.3f} {u}",
              f"  total: ODE {budget['ode_matched_m'] * k:.2f} {u}, JSBSim {budget['jsbsim_m'] * k:.2f} {u} "
              f"({100 * (budget['ode_matched_m'] / budget['jsbsim_m'] - 1):+.3f} %)"]
    return "\n".join(lines)


def compare_main(args: argparse.Namespace) -> int:
    result = _fly(args)
    if result.events["v_lof_crossing"] is None or result.checks.get("broken"):
        print(result.summary())
        return _verdict(args, result)
    got = compare(Run(result))
    table, budget, budget_why = got.table, got.gap_budget, got.gap_budget_why
    if args.out:
        output.write_run(result, args.out, args.units)
        output.write_csv(Path(args.out) / "compare.csv", in_units(table, args.units))
        output.write_json(Path(args.out) / "compare.json", {"methods": table.to_dict("records"),
                                                           "gap_budget": budget, "gap_budget_why": budget_why or None,
                                                           "matched_notes": list(got.notes),
                                                           "not_applicable": got.reasons})
    print(comparison_table(result, table, budget, got.notes, budget_why, args.units))
    if args.out:
        print(output.written_line(result, args.out, ("compare.csv", "compare.json")))
    return _verdict(args, result)
