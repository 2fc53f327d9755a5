"""The built-in case's figures: time histories, forces, thrust curves, ground roll bars, Euler convergence."""
from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from analytic import LABELS, METHODS
from harness.presentation import figures
from harness.reconcile.matrix import POH_M
from harness.report.core import jsbsim_s, method_s
from harness.report.document_example import EULER_DT_S, EULER_STEPS_S

if TYPE_CHECKING:
    from harness.reconcile.matrix import CaseResult


def figures_of(builtin: CaseResult, results: Iterable[CaseResult], units: str = "si") -> dict[str, tuple[str, bytes]]:
    """The built-in case's figures: {name: (caption, PNG bytes)}, their axes in ``units``' ("si" or "us")."""
    out = {}
    out["time_histories"] = (
        "Ground speed and distance over time: JSBSim c172_roll against Euler (Table 3) and the ODE, "
        "with (b) matched and (a) m-file thrust; events marked.",
        figures.time_histories(builtin.run, builtin.matched, builtin.document, EULER_DT_S, units))
    out["forces"] = (
        "Forces along the runway against ground speed, with the constant excess thrust Eq. (5) assumes.",
        figures.forces_against_speed(builtin.run, builtin.document, builtin.matched, units))
    runs = [r.run for r in results if r.ok and r.case.surface == "concrete" and r.case.headwind_kt == 0.0]
    out["thrust"] = ("Thrust curves: the m-file model against the JSBSim propellers.",
                             figures.thrust_curves(runs, builtin.document, units))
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
    png, _ = figures.euler_convergence(builtin.document, EULER_STEPS_S, units)
    out["euler_convergence"] = ("Euler error against the time step, log axes: first order.", png)
    return out

