"""Reconcile a JSBSim take-off with the hand methods, case by case.

The hand methods run twice on the conditions of the run (``harness.reconcile.cases``):

(a) ``document``: the document's aircraft and m-file propeller (``harness hand`` with
    the run's mass, surface, wind, atmosphere, slope and v_LOF);
(b) ``jsbsim``: matched to the run: the thrust curve JSBSim's propeller produced in
    this very run (a ``TabulatedThrust`` over airspeed), the model's own aerodynamics,
    mu, mass, gravity and density. What remains between (b) and JSBSim is the
    approximation of the method (and, for the ODE, of the quasi-steady force model).

``gap_budget`` splits the remaining difference between the reference ODE of (b) and
JSBSim by replacing the modelled forces with the ones JSBSim recorded, one at a time.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic import Takeoff, registry
from analytic.methods import integrate_table_to_speed
from analytic.sweep import ode_reference_many, run_many, stack_cases
from harness.reconcile.cases import (
    document_case,
    effective_thrust,
    matched_case,
    matched_inputs,
    roll_window,
    strictly_increasing,
    v_lof_crossing,
)

if TYPE_CHECKING:
    from harness.sim.record.timehistory import Event, RunResult


def gap_budget(result: RunResult, matched: Takeoff, s_model_m: float | None = None) -> dict[str, float]:
    """Where the reference ODE of (b) and JSBSim part, in metres to the v_LOF crossing.

    Successive integrations replace one modelled force at a time by what JSBSim recorded
    (tabulated over ground speed): lift and drag, then the gear's friction. The last
    integrates JSBSim's own net force, so what it leaves is what is not a function
    of speed at all (transients of attitude, gear and propeller). ``s_model_m``: the
    reference ODE's distance of (b), if ``compare`` has it already.
    """
    w = roll_window(result)
    mu = float(matched.mu)        # (b)'s: the case's, or the roll's own where the wheels' friction differs
    vg, t_eff, t_along, drag, lift, gear = strictly_increasing(
        w["vg_mps"].to_numpy(), effective_thrust(w, mu), w["thrust_along_n"].to_numpy(),
        w["drag_n"].to_numpy(), w["lift_n"].to_numpy(), w["gear_fx_n"].to_numpy())
    m, g = matched.mass_kg, matched.g_mps2
    v1 = float(matched.v_ground_lof_mps)
    slope = m * g * np.sin(matched.slope_rad)
    normal_w = m * g * np.cos(matched.slope_rad)
    s_model = (float(np.asarray(ode_reference_many(stack_cases([matched])).s_m)[0]) if s_model_m is None
               else float(s_model_m))     # DOP853's, to 1e-9
    # every force is linear in v_G between the recorded samples, so each net acceleration is too
    s_aero, _ = integrate_table_to_speed(vg, (t_eff - drag - mu * (normal_w - lift) - slope) / m, v1)
    s_gear, _ = integrate_table_to_speed(vg, (t_along - drag + gear - slope) / m, v1)
    s_jsbsim = v_lof_crossing(result)["s_m"]
    return {
        "ode_matched_m": s_model,
        "aero_recorded_m": s_aero,
        "all_forces_recorded_m": s_gear,
        "jsbsim_m": s_jsbsim,
        "from_aero_coefficients_m": s_aero - s_model,
        "from_gear_friction_m": s_gear - s_aero,
        "from_non_quasi_steady_m": s_jsbsim - s_gear,
    }


#: why a jet gets the run's thrust (b) only
NO_PROPELLER_REASON = ("the document's thrust model is a propeller's (T = eta P / (v_G + v_Jet/2)); "
                       "this aircraft's engines drive none")
NO_PROPELLER = f"(a) does not apply: {NO_PROPELLER_REASON}"


def hand_methods_many(cases: Sequence[Takeoff]) -> list[dict[str, tuple[float, float, str]]]:
    """Every registered method on each of ``cases`` (single ``Takeoff``s) at once.

    The cases are stacked into sweeps (``analytic.sweep``: the ODEs' vectorised twins give the
    answers of the scalar ones to 1e-9), one per ground-effect law and kind of thrust model; a
    group whose thrust models do not stack runs case by case. Returns, in order, one
    ``{method: (s [m], t [s], error or "")}`` per case.
    """
    out: dict[int, dict[str, tuple[float, float, str]]] = {}
    groups: dict[tuple[str, type], list[int]] = {}
    for i, case in enumerate(cases):
        groups.setdefault((case.ground_effect, type(case.thrust)), []).append(i)
    for members in groups.values():
        try:
            batches = [(members, stack_cases([cases[i] for i in members]))]
        except ValueError:      # e.g. m-file propellers of different diameters: one by one
            batches = [([i], stack_cases([cases[i]])) for i in members]
        for index, sweep in batches:
            got = run_many(sweep)
            for k, i in enumerate(index):
                out[i] = {m: (float(s[k]), float(t[k]), str(err[k])) for m, (s, t, err) in got.items()}
    return [out[i] for i in range(len(cases))]


#: a row's ``status``: the method's answer; it could not lift off under its own model; it does not apply; an
#: added method raised or answered what is not a distance and a time (``analytic.registry.MethodFailed``)
STATUSES = ("ok", "no_liftoff", "not_applicable", "failed")


def _row(method: str, thrust_model: str, s: float, t: float, note: str, crossing: Event,
         liftoff: Event | None, status: str = "ok") -> dict[str, Any]:
    return dict(method=method, thrust_model=thrust_model, status=status, s_m=s, t_s=t, note=note,
                ds_vs_crossing_pct=100.0 * (s / crossing["s_m"] - 1.0),
                dt_vs_crossing_pct=100.0 * (t / crossing["t_s"] - 1.0),
                ds_vs_liftoff_pct=100.0 * (s / liftoff["s_m"] - 1.0) if liftoff else np.nan,
                dt_vs_liftoff_pct=100.0 * (t / liftoff["t_s"] - 1.0) if liftoff else np.nan)


@dataclass(frozen=True, eq=False)      # eq=False: == on a DataFrame has no single truth value
class Comparison:
    """One run against the hand methods (``compare_many``), or why its hand-method cases could not be built.

    Parameters
    ----------
    table : DataFrame or None
        One row per method x thrust model: ``method``, ``thrust_model`` ("document" (a) or "jsbsim" (b)),
        ``status`` (``STATUSES``: "ok", "no_liftoff" where the method cannot reach v_LOF under its own model,
        "not_applicable" where the case cannot be built for this run), ``s_m`` [m], ``t_s`` [s], ``note`` (the
        reason, where the status is not "ok"), and ``ds_vs_crossing_pct``, ``dt_vs_crossing_pct``,
        ``ds_vs_liftoff_pct``, ``dt_vs_liftoff_pct`` [%] against JSBSim's events; None with ``error``.
    document : Takeoff or None
        Case (a), the document's aircraft under the run's conditions (built for a jet too, which gets no
        (a) rows); None where it cannot be built (its rows say why).
    matched : Takeoff or None
        Case (b), matched to the run; None where it cannot be built (its rows say why).
    error : str or None
        Why neither case could be built, or None.
    notes : tuple of str
        How (b) was read from the run where it is not plain (``MatchedInputs.notes``).
    reasons : dict of str to str
        Why a case could not be built, by thrust model ("document", "jsbsim").
    """

    table: pd.DataFrame | None = None
    document: Takeoff | None = None
    matched: Takeoff | None = None
    error: str | None = None
    notes: tuple[str, ...] = ()
    reasons: dict[str, str] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """Case (b) built (the table may still hold methods that cannot lift off, and (a) rows that do not apply)."""
        return self.error is None and self.matched is not None

    @property
    def cases(self) -> dict[str, Takeoff]:
        """The cases that could be built, by the table's ``thrust_model``: {"document": (a), "jsbsim": (b)}."""
        return {k: v for k, v in (("document", self.document), ("jsbsim", self.matched)) if v is not None}


def _not_applicable(reason: str, model: str) -> str:
    return f"({'a' if model == 'document' else 'b'}) does not apply: {reason}"


def _cases_of(result: RunResult) -> tuple[dict[str, Takeoff | str], Takeoff | None, tuple[str, ...]]:
    """A run's hand-method cases by thrust model, each a ``Takeoff`` or why it does not apply; case (a) as built
    (a jet's too, where it can be built: figures draw it); and how (b) was read (``MatchedInputs.notes``)."""
    cases: dict[str, Takeoff | str] = {}
    document: Takeoff | None = None
    try:
        document = document_case(result).case
        cases["document"] = document
    except ValueError as exc:
        cases["document"] = _not_applicable(str(exc), "document")
    if not result.model.propeller_driven:
        cases["document"] = NO_PROPELLER
    notes: tuple[str, ...] = ()
    try:
        inputs = matched_inputs(result)
        notes = inputs.notes
        cases["jsbsim"] = matched_case(inputs)
    except ValueError as exc:
        cases["jsbsim"] = _not_applicable(str(exc), "jsbsim")
    return cases, document, notes


def _table(cases: dict[str, Takeoff | str], answers: dict[str, dict[str, tuple[float, float, str]]],
           crossing: Event, liftoff: Event | None) -> pd.DataFrame:
    """One row per method x thrust model (``Comparison.table``) from the methods' ``answers`` by thrust model,
    against the run's v_LOF crossing and lift-off."""
    rows = []
    for model, case in cases.items():
        for method in registry.registry_ids():
            if isinstance(case, str):
                rows.append(_row(method, model, np.nan, np.nan, case, crossing, liftoff, "not_applicable"))
                continue
            s, t, error = answers[model][method]
            # a hand method that cannot lift off under its own model is a result, not a crash
            status = "failed" if error.startswith(registry.FAILED) else "no_liftoff"
            rows.append(_row(method, model, np.nan, np.nan, error, crossing, liftoff, status) if error
                        else _row(method, model, s, t, "", crossing, liftoff))
    return pd.DataFrame(rows)


def compare_many(results: Sequence[RunResult]) -> list[Comparison]:
    """``compare`` for many runs, the hand methods vectorised over all of them (``hand_methods_many``).

    Returns, in order, one ``Comparison`` per run. A case, (a) or (b), that cannot be built for a run (the
    ValueError of ``build_case`` or of ``matched_inputs``) gives its rows status "not_applicable" with the
    reason; the other case and the other runs go on.
    """
    built = [_cases_of(result) for result in results]
    todo = [(i, model, case) for i, (cases, _, _) in enumerate(built) for model, case in cases.items()
            if not isinstance(case, str)]
    answers: list[dict[str, dict[str, tuple[float, float, str]]]] = [{} for _ in results]
    for (i, model, _), got in zip(todo, hand_methods_many([case for _, _, case in todo]), strict=True):
        answers[i][model] = got
    out = []
    for result, (cases, document, notes), mine in zip(results, built, answers, strict=True):
        crossing = result.events["v_lof_crossing"]
        if crossing is None:
            out.append(Comparison(error="the run never reached v_LOF: nothing to compare"))
            continue
        reasons = {m: c for m, c in cases.items() if isinstance(c, str)}
        matched = cases["jsbsim"]
        out.append(Comparison(_table(cases, mine, crossing, result.events["liftoff"]), document,
                              None if isinstance(matched, str) else matched, notes=notes, reasons=reasons))
    return out


def matched_ode_m(table: pd.DataFrame) -> float | None:
    """The reference ODE's distance of (b) in a ``compare`` table [m], or None where it could not lift off
    (``gap_budget`` then integrates it itself)."""
    ode = table[(table.method == "ode") & (table.thrust_model == "jsbsim")].s_m
    return float(ode.iloc[0]) if len(ode) and ode.notna().all() else None


def compare(result: RunResult) -> tuple[pd.DataFrame, dict[str, Takeoff]]:
    """Hand methods (a) and (b) against one JSBSim run: ``(table, cases)``, a ``Comparison``'s ``table`` (one row
    per method x thrust model) and ``cases``; ValueError where the cases cannot be built."""
    [got] = compare_many([result])
    if got.error is not None:
        raise ValueError(got.error)
    assert got.table is not None
    return got.table, got.cases
