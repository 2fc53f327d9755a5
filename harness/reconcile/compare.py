"""Reconcile a JSBSim take-off with the hand methods, case by case.

The hand methods run twice on the conditions of the run:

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
from dataclasses import asdict, dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from analytic import METHODS, Takeoff, build_case
from analytic.aero import aspect_ratio, ground_effect_factor
from analytic.inputs import Inputs
from analytic.methods import integrate_table_to_speed
from analytic.sweep import ode_reference_many, run_many, stack_cases
from analytic.thrust import TabulatedThrust

if TYPE_CHECKING:
    from harness.sim.timehistory import RunResult

#: samples (1/30 s each) the thrust table reaches past the lift-off speed
THRUST_TABLE_MARGIN = 30


def roll_window(result: RunResult, with_rest: bool = False, v_lof_cas_mps: float | None = None,
                extra_samples: int = 0) -> pd.DataFrame:
    """Rows after brake release up to the second sample past the v_LOF crossing.

    ``with_rest`` adds the last row before brake release: the aircraft at rest at full
    throttle, i.e. the thrust at t = 0 (its gear force is the brakes', not rolling friction).
    ``v_lof_cas_mps`` ends the window at another calibrated airspeed than the run's v_LOF
    (e.g. a flight manual's lift-off speed, beyond the rotation). ``extra_samples`` reaches
    further (for a thrust table, which must cover the lift-off airspeed with margin even where
    the aircraft hardly accelerates any more).
    """
    df = result.timehistory
    t = df["t_s"].to_numpy()
    if v_lof_cas_mps is None:
        crossing = result.events["v_lof_crossing"]
        if crossing is None:
            raise ValueError("the run never reached v_LOF: nothing to compare")
        t_end = crossing["t_s"]
    else:
        reached = np.nonzero((t > 0.0) & (df["vcas_mps"].to_numpy() >= v_lof_cas_mps))[0]
        if len(reached) == 0:
            raise ValueError(f"the run never reached {v_lof_cas_mps:.2f} m/s CAS: nothing to compare")
        t_end = t[reached[0]]
    start = int(np.searchsorted(t, 0.0, side="right"))
    # two samples past the crossing: the tables must reach v_LOF with margin, as the TAS the
    # methods lift off at comes from the roll's mean density and an incompressible CAS
    end = int(np.searchsorted(t, t_end, side="left")) + 1 + extra_samples
    return df.iloc[max(start - (1 if with_rest else 0), 0):end + 1]


def _increasing(x: NDArray[np.float64], *ys: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """Keep the samples where x rises strictly (tables need a monotonic abscissa)."""
    keep = np.concatenate([[True], np.diff(np.maximum.accumulate(x)) > 0])
    return (x[keep],) + tuple(y[keep] for y in ys)


def effective_thrust(window: pd.DataFrame, mu: float) -> NDArray[np.float64]:
    """Propulsive force along the runway plus the friction its upward component saves [N]."""
    return window["thrust_along_n"].to_numpy() + mu * window["thrust_up_n"].to_numpy()


def effective_gravity_mps2(window: pd.DataFrame, mass_kg: float) -> float:
    """g as JSBSim's roll felt it: (L + T_up + N) / m, the vertical balance while rolling.

    On a rotating Earth this is gravitation less the centrifugal relief (9.812 m/s^2 at
    52 deg N), not JSBSim's gravitation property nor the document's 9.81.
    """
    return float(np.mean(window["lift_n"] + window["thrust_up_n"] + window["gear_fz_n"]) / mass_kg)


@dataclass(frozen=True, eq=False)      # eq=False: == on arrays has no single truth value
class MatchedInputs:
    """What case (b) is made of, as plain numbers (``matched_inputs``); ``matched_case`` turns it into the case.

    A what-if worker sends this back instead of the time history (issue 8): a few kB, most of it the
    thrust table.

    Parameters
    ----------
    keys : dict of str to float
        ``build_case`` keys of the run, SI (``slope_deg`` and ``alpha_deg`` in degrees, as ``build_case``
        takes them): mass_kg, wing_area_m2, span_m, mu, slope_deg, headwind_mps, rho_kgm3, v_lof_mps,
        thrust_n (a placeholder: the thrust table replaces it) and the polar, cl0, cd0, alpha_deg and, for a
        document-form model, oswald_e, cl_max, wing_height_m.
    ground_effect : str
        The law of phi(h/b) (``analytic.aero.GROUND_EFFECT_LAWS``): the model's own, or "eq10" for a stock
        polar.
    airspeed_mps : ndarray of float
        Signed airspeed along the runway of the thrust table, v_G + v_W, strictly increasing [m/s].
    thrust_n : ndarray of float
        The run's effective thrust at those airspeeds: along the runway plus the friction its upward
        component saves [N].
    g_mps2 : float
        Gravity as the roll felt it, (L + T_up + N) / m [m/s^2].
    """

    keys: dict[str, float]
    ground_effect: str
    airspeed_mps: NDArray[np.float64]
    thrust_n: NDArray[np.float64]
    g_mps2: float

    def as_json(self) -> dict[str, Any]:
        """The fields as a dict that ``json`` writes once its arrays are lists (the what-if cache)."""
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> MatchedInputs:
        """``as_json``'s dict as read back: the thrust table as arrays again (JSON gives lists)."""
        return cls(keys=dict(data["keys"]), ground_effect=data["ground_effect"],
                   airspeed_mps=np.asarray(data["airspeed_mps"], dtype=float),
                   thrust_n=np.asarray(data["thrust_n"], dtype=float), g_mps2=float(data["g_mps2"]))


def matched_inputs(result: RunResult, v_lof_cas_mps: float | None = None) -> MatchedInputs:
    """What case (b) is made of, as plain numbers: ``build_case`` keys, the thrust table, g (``MatchedInputs``)."""
    c, model = result.conditions, result.model
    v_lof = c.v_lof_cas_mps if v_lof_cas_mps is None else v_lof_cas_mps
    w = roll_window(result)
    gravity_mps2 = effective_gravity_mps2(w, c.mass_kg)
    q = w["qbar_pa"].to_numpy()
    weight = q / q.sum()
    w0 = roll_window(result, with_rest=True, v_lof_cas_mps=v_lof_cas_mps, extra_samples=THRUST_TABLE_MARGIN)
    # signed airspeed along the runway, v = v_G + v_W (document section 5): negative while a
    # tailwind overtakes the aircraft, where JSBSim's true airspeed is a magnitude
    airspeed_signed = w0["vg_mps"].to_numpy() + c.headwind_mps
    mismatch = np.max(np.abs(np.abs(airspeed_signed) - w0["vtas_mps"].to_numpy()))
    if mismatch > 0.1:
        raise ValueError(f"the run's airspeed departs from v_G + v_W by {mismatch:.2f} m/s: "
                         "the aircraft did not roll straight along the wind")
    airspeed, thrust = _increasing(airspeed_signed, effective_thrust(w0, c.mu))
    airspeed[0] = min(airspeed[0], c.headwind_mps)   # the row at rest: v_G = 0, v = v_W
    keys = dict(mass_kg=c.mass_kg, wing_area_m2=model.wing_area_m2, span_m=model.span_m, mu=c.mu,
                slope_deg=float(np.degrees(c.slope_rad)), headwind_mps=c.headwind_mps,
                rho_kgm3=float(np.mean(w["rho_kgm3"])), v_lof_mps=v_lof,
                thrust_n=1.0)   # a placeholder: the tabulated thrust of this run replaces it
    if model.cl0 is not None:
        # the model's own polar at the attitude and wing height it rolled at (dynamic-pressure mean)
        alpha_wing_deg = float(np.sum(weight * w["alpha_wing_deg"]))
        keys.update(cl0=model.cl0, cd0=model.cd0, oswald_e=model.oswald_e, cl_max=model.cl_max,
                    alpha_deg=alpha_wing_deg * model.cla_per_rad / (2.0 * np.pi),
                    wing_height_m=float(np.sum(weight * w["h_wing_m"])))
        law = model.ground_effect
    else:
        # a stock polar: the roll's mean C_L and C_D, written as C_L0 (alpha = 0) and the C_D0
        # that gives that C_D with the document's e and h (only the sums matter in Eqs. 8-9)
        qs = q * model.wing_area_m2
        cl = float(np.sum(w["lift_n"]) / np.sum(qs))
        cd = float(np.sum(w["drag_n"]) / np.sum(qs))
        doc = build_case().case
        phi = ground_effect_factor(float(doc.wing_height_m), model.span_m)
        induced = float(phi) * cl ** 2 / (np.pi * float(doc.oswald_e) * aspect_ratio(model.span_m, model.wing_area_m2))
        keys.update(cl0=cl, alpha_deg=0.0, cd0=cd - induced)
        law = "eq10"
    # arrays, not lists: 3 kB per table instead of 20 kB of Python floats, for 10 000 cases at once
    return MatchedInputs(keys={k: float(v) for k, v in keys.items()}, ground_effect=law,
                         airspeed_mps=np.asarray(airspeed, dtype=float), thrust_n=np.asarray(thrust, dtype=float),
                         g_mps2=gravity_mps2)


def matched_case(result_or_inputs: RunResult | MatchedInputs, v_lof_cas_mps: float | None = None) -> Takeoff:
    """The hand-method case (b): thrust, aero, mu, mass, g and rho as JSBSim had them.

    Takes a run, or its ``matched_inputs``. ``v_lof_cas_mps``: the methods' lift-off speed,
    if not the run's v_LOF (= its v_R). The thrust is then tabulated up to that speed; the
    polar stays the one of the ground roll before rotation, as the hand methods assume one
    attitude.
    """
    d = (result_or_inputs if isinstance(result_or_inputs, MatchedInputs)
         else matched_inputs(result_or_inputs, v_lof_cas_mps))
    base = build_case(**d.keys, ground_effect=d.ground_effect).case
    return replace(base, thrust=TabulatedThrust(d.airspeed_mps, d.thrust_n), g_mps2=d.g_mps2)


def document_inputs(result: RunResult, v_lof_cas_mps: float | None = None) -> dict[str, float]:
    """The ``build_case`` keys of case (a): the document's aircraft under this run's conditions."""
    c = result.conditions
    return dict(mass_kg=c.mass_kg, mu=c.mu, headwind_mps=c.headwind_mps,
                pressure_altitude_m=c.pressure_altitude_m, oat_c=c.oat_c,
                slope_deg=float(np.degrees(c.slope_rad)),
                v_lof_mps=c.v_lof_cas_mps if v_lof_cas_mps is None else v_lof_cas_mps)


def document_case(result: RunResult, v_lof_cas_mps: float | None = None) -> Inputs:
    """The hand-method case (a): the document's aircraft under this run's conditions."""
    return build_case(**document_inputs(result, v_lof_cas_mps))


def gap_budget(result: RunResult, matched: Takeoff, s_model_m: float | None = None) -> dict[str, float]:
    """Where the reference ODE of (b) and JSBSim part, in metres to the v_LOF crossing.

    Successive integrations replace one modelled force at a time by what JSBSim recorded
    (tabulated over ground speed): lift and drag, then the gear's friction. The last
    integrates JSBSim's own net force, so what it leaves is what is not a function
    of speed at all (transients of attitude, gear and propeller). ``s_model_m``: the
    reference ODE's distance of (b), if ``compare`` has it already.
    """
    w = roll_window(result)
    c = result.conditions
    vg, t_eff, t_along, drag, lift, gear = _increasing(
        w["vg_mps"].to_numpy(), effective_thrust(w, c.mu), w["thrust_along_n"].to_numpy(),
        w["drag_n"].to_numpy(), w["lift_n"].to_numpy(), w["gear_fx_n"].to_numpy())
    m, g = matched.mass_kg, matched.g_mps2
    v1 = float(matched.v_ground_lof_mps)
    slope = m * g * np.sin(matched.slope_rad)
    normal_w = m * g * np.cos(matched.slope_rad)
    s_model = (float(ode_reference_many(stack_cases([matched])).s_m[0]) if s_model_m is None   # DOP853's, to 1e-9
               else float(s_model_m))
    # every force is linear in v_G between the recorded samples, so each net acceleration is too
    s_aero, _ = integrate_table_to_speed(vg, (t_eff - drag - c.mu * (normal_w - lift) - slope) / m, v1)
    s_gear, _ = integrate_table_to_speed(vg, (t_along - drag + gear - slope) / m, v1)
    s_jsbsim = result.events["v_lof_crossing"]["s_m"]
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
NO_PROPELLER = ("(a) does not apply: the document's thrust model is a propeller's (T = eta P / (v_G + v_Jet/2)); "
                "this aircraft's engines drive none")


def hand_methods_many(cases: Sequence[Takeoff]) -> list[dict[str, tuple[float, float, str]]]:
    """Every method of ``METHODS`` on each of ``cases`` (single ``Takeoff``s) at once.

    The cases are stacked into sweeps (``analytic.sweep``: the ODEs' vectorised twins give the
    answers of the scalar ones to 1e-9), one per ground-effect law and kind of thrust model; a
    group whose thrust models do not stack runs case by case. Returns, in order, one
    ``{method: (s [m], t [s], error or "")}`` per case.
    """
    out = [None] * len(cases)
    groups = {}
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
    return out


def _row(method: str, thrust_model: str, s: float, t: float, note: str, crossing: dict[str, float],
         liftoff: dict[str, float] | None) -> dict[str, Any]:
    return dict(method=method, thrust_model=thrust_model, s_m=s, t_s=t, note=note,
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
        ``s_m`` [m], ``t_s`` [s], ``note``, and ``ds_vs_crossing_pct``, ``dt_vs_crossing_pct``,
        ``ds_vs_liftoff_pct``, ``dt_vs_liftoff_pct`` [%] against JSBSim's events; None with ``error``.
    document : Takeoff or None
        Case (a), the document's aircraft under the run's conditions (built for a jet too, which gets no
        (a) rows); None with ``error``.
    matched : Takeoff or None
        Case (b), matched to the run; None with ``error``.
    error : str or None
        Why the cases could not be built (the ValueError's message), or None.
    """

    table: pd.DataFrame | None = None
    document: Takeoff | None = None
    matched: Takeoff | None = None
    error: str | None = None

    @property
    def ok(self) -> bool:
        return self.error is None

    @property
    def cases(self) -> dict[str, Takeoff]:
        """The cases by the table's ``thrust_model``: {"document": (a), "jsbsim": (b)}; empty with ``error``."""
        if self.document is None or self.matched is None:
            return {}
        return {"document": self.document, "jsbsim": self.matched}


def compare_many(results: Sequence[RunResult]) -> list[Comparison]:
    """``compare`` for many runs, the hand methods vectorised over all of them (``hand_methods_many``).

    Returns, in order, one ``Comparison`` per run: its table and cases, or the message of the
    ValueError that kept that run's hand-method cases from being built (the others go on).
    """
    built = []
    for result in results:
        try:
            built.append({"document": document_case(result).case, "jsbsim": matched_case(result)})
        except ValueError as exc:
            built.append(str(exc))
    todo = [(i, model) for i, cases in enumerate(built) if not isinstance(cases, str)
            for model in cases if model == "jsbsim" or results[i].model.propeller_driven]
    answers = dict(zip(todo, hand_methods_many([built[i][model] for i, model in todo])))
    out = []
    for i, (result, cases) in enumerate(zip(results, built)):
        if isinstance(cases, str):
            out.append(Comparison(error=cases))
            continue
        crossing, liftoff = result.events["v_lof_crossing"], result.events["liftoff"]
        rows = []
        for model in cases:
            got = answers.get((i, model))
            for method in METHODS:
                if got is None:     # (a) of a jet
                    rows.append(_row(method, model, np.nan, np.nan, NO_PROPELLER, crossing, liftoff))
                    continue
                s, t, error = got[method]
                # a hand method that cannot lift off under its own model is a result, not a crash
                rows.append(_row(method, model, np.nan, np.nan, error, crossing, liftoff) if error
                            else _row(method, model, s, t, "", crossing, liftoff))
        out.append(Comparison(pd.DataFrame(rows), cases["document"], cases["jsbsim"]))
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
    return got.table, got.cases
