"""The built-in case's figures: time histories, forces, thrust curves, ground roll bars, Euler convergence."""
from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from analytic import LABELS, METHODS, euler, euler_table, ode_reference
from analytic.methods import ode_time_history
from harness.presentation import figures
from harness.reconcile.matrix import POH_M
from harness.report.core import document_of, jsbsim_s, matched_of, method_s, run_of
from harness.report.document_example import EULER_DT_S, EULER_STEPS_S

if TYPE_CHECKING:
    from harness.reconcile.matrix import CaseResult


def figures_of(builtin: CaseResult, results: Iterable[CaseResult], units: str = "si") -> dict[str, tuple[str, bytes]]:
    """The built-in case's figures: {name: (caption, PNG bytes)}, their axes in ``units``' ("si" or "us")."""
    run, matched, document = run_of(builtin), matched_of(builtin), document_of(builtin)
    out = {}
    out["time_histories"] = (
        "Ground speed and distance over time: JSBSim c172_roll against Euler (Table 3) and the ODE, "
        "with (b) matched and (a) m-file thrust; events marked.",
        figures.time_histories(
            run, figures.HandHistory(ode_time_history(matched), euler_table(matched, dt_s=EULER_DT_S)),
            figures.HandHistory(ode_time_history(document), euler_table(document, dt_s=EULER_DT_S)), EULER_DT_S, units))
    out["forces"] = (
        "Forces along the runway against ground speed, with the constant excess thrust Eq. (5) assumes.",
        figures.forces_against_speed(run, document, matched, units))
    runs = [run_of(r) for r in results if r.ok and r.case.surface == "concrete" and r.case.headwind_kt == 0.0]
    out["thrust"] = ("Thrust curves: the m-file model against the JSBSim propellers.",
                             figures.thrust_curves(runs, document, units))
    labels, values, colors = [], [], []
    for m in METHODS:
        for tm, color in (("document", "tab:gray"), ("jsbsim", "tab:blue")):
            labels.append(f"{LABELS[m]} ({'a' if tm == 'document' else 'b'})")
            values.append(method_s(builtin, m, tm))
            colors.append(color)
    for event, color in (("v_lof_crossing", "black"), ("liftoff", "tab:green")):
        labels.append(f"JSBSim {event.replace('_', ' ')}")
        values.append(jsbsim_s(builtin, event))
        colors.append(color)
    out["ground_roll"] = (
        "Ground roll per method, built-in case: (a) m-file thrust in grey, (b) matched thrust in blue; the POH line.",
        figures.ground_roll_bars(labels, values, colors, POH_M[("concrete", 0.0)],
                                 "Cessna 172 at MTOW, concrete, no wind", units))
    png, _ = figures.euler_convergence(EULER_STEPS_S, [euler(document, dt_s=dt) for dt in EULER_STEPS_S],
                                       ode_reference(document), units)
    out["euler_convergence"] = ("Euler error against the time step, log axes: first order.", png)
    return out

