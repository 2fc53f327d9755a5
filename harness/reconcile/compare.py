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
from dataclasses import asdict, dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from analytic import Takeoff, build_case, registry
from analytic.aero import aspect_ratio, ground_effect_factor
from analytic.atmosphere import tas_from_cas_mps
from analytic.case import G_DOCUMENT_MPS2
from analytic.inputs import Inputs
from analytic.methods import integrate_table_to_speed
from analytic.sweep import ode_reference_many, run_many, stack_cases
from analytic.thrust import TabulatedThrust

if TYPE_CHECKING:
    from harness.sim.record.timehistory import RunResult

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


#: the share of the roll's dynamic pressure a segment must hold to stand for the roll (``roll_segment``)
SEGMENT_Q_SHARE = 0.5
#: how far the recorded airspeed may depart from v_G + v_W, as a fraction of the lift-off dynamic
#: pressure (``airspeed_departure``)
DEPARTURE_Q_TOLERANCE = 1e-3


def roll_segment(window: pd.DataFrame) -> tuple[pd.DataFrame, str]:
    """The rows of a roll window on the wheels that carry the roll, and a note ("" where all wheels do).

    The polar, g and the friction of case (b) are the roll's: the rows with every wheel on the runway
    (``wow_*`` columns), which also leaves out a script's first instants in which the aircraft settles
    onto its gear. Where those rows hold less than ``SEGMENT_Q_SHARE`` of the window's dynamic pressure (a
    tail-dragger that raises its tail, a nose wheel that unloads early, a nose-high roll), the wheel that is
    off longest is left out and the rows on the others (the main wheels) are taken, said in the note; where
    even those are too few, the whole window, said too.
    """
    q = window["qbar_pa"].to_numpy()
    wheels = [c for c in window.columns if c.startswith("wow_")]
    total = q.sum()
    if not wheels or total <= 0.0:
        return window, ""

    def share(columns: list[str]) -> tuple[NDArray[np.bool_], float]:
        on = np.all(window[columns].to_numpy() > 0.5, axis=1)
        return on, float(q[on].sum() / total)

    on, got = share(wheels)
    if got >= SEGMENT_Q_SHARE:
        return window[on], ""
    shares = {c: float(q[window[c].to_numpy() > 0.5].sum() / total) for c in wheels}
    off = min(shares, key=lambda c: shares[c])
    rest = [c for c in wheels if c != off]
    on, got_rest = share(rest) if rest else (on, 0.0)
    what = off.removeprefix("wow_")
    if got_rest >= SEGMENT_Q_SHARE:
        return window[on], (f"the roll's polar, g and friction are read on the wheels other than {what}, off for "
                            f"{100 * (1 - shares[off]):.0f} % of the roll's dynamic pressure")
    return window, (f"no wheels carry the whole roll ({what} off for {100 * (1 - shares[off]):.0f} % of its dynamic "
                    "pressure): the polar, g and friction are the whole roll's")


def airspeed_departure(window: pd.DataFrame, headwind_mps: float, v_lof_tas_mps: float) -> tuple[float, float]:
    """How JSBSim's airspeed departs from v_G + v_W in a roll window: ``(offset [m/s], residual [-])``.

    ``offset`` is the dynamic-pressure weighted mean of (recorded airspeed along the runway) - (v_G + v_W):
    the wind the aircraft felt beyond the case's (a wind gradient, a gust model, a field's own wind), which
    case (b) adds to its headwind. ``residual`` is what is left after it, as the largest error it makes in the
    dynamic pressure relative to the lift-off's: q = rho v^2 / 2, so an airspeed error dv at v is an error
    2 v dv in v^2, against v_LOF^2. It includes the vertical and sideways speeds JSBSim's true airspeed
    holds (the gear settling at brake release, a slight yaw): these are not along the runway, but their
    share of the dynamic pressure is what the residual measures.
    """
    along = window["vg_mps"].to_numpy() + headwind_mps
    recorded = np.where(along < 0.0, -1.0, 1.0) * window["vtas_mps"].to_numpy()
    q = window["qbar_pa"].to_numpy()
    delta = recorded - along
    offset = float(np.sum(q * delta) / q.sum()) if q.sum() > 0 else 0.0
    residual = float(np.max(2.0 * np.abs(recorded) * np.abs(delta - offset)) / v_lof_tas_mps ** 2)
    return offset, residual


@dataclass(frozen=True, eq=False)      # eq=False: == on arrays has no single truth value
class MatchedInputs:
    """What case (b) is made of, as plain numbers (``matched_inputs``); ``matched_case`` turns it into the case.

    A what-if worker sends this back instead of the time history: a few kB, most of it the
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
    notes : tuple of str
        Where (b) is read otherwise than from the whole roll on all wheels at the case's wind and mu: the
        segment (``roll_segment``), the airspeed's departure (``airspeed_departure``), a mixed friction, a
        fly-off. Empty for a plain run.
    """

    keys: dict[str, float]
    ground_effect: str
    airspeed_mps: NDArray[np.float64]
    thrust_n: NDArray[np.float64]
    g_mps2: float
    notes: tuple[str, ...] = ()

    def as_json(self) -> dict[str, Any]:
        """The fields as a dict that ``json`` writes once its arrays are lists (the what-if cache)."""
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> MatchedInputs:
        """``as_json``'s dict as read back: the thrust table as arrays again (JSON gives lists)."""
        return cls(keys=dict(data["keys"]), ground_effect=data["ground_effect"],
                   airspeed_mps=np.asarray(data["airspeed_mps"], dtype=float),
                   thrust_n=np.asarray(data["thrust_n"], dtype=float), g_mps2=float(data["g_mps2"]),
                   notes=tuple(data.get("notes", ())))


def matched_inputs(result: RunResult, v_lof_cas_mps: float | None = None) -> MatchedInputs:
    """What case (b) is made of, as plain numbers: ``build_case`` keys, the thrust table, g (``MatchedInputs``).

    The polar, g and friction come from the roll segment (``roll_segment``); the thrust table from the whole
    roll, from rest to past v_LOF. Where the recorded airspeed departs from v_G + v_W by more than
    ``DEPARTURE_Q_TOLERANCE`` of the lift-off dynamic pressure, the departure's mean is carried into (b) as wind
    (``airspeed_departure``); where the wheels' friction differs (``ModelParameters.mixed_friction``), mu is the
    roll's, the gear's force along the runway over its normal force. Each is said in ``notes``.
    """
    c, model = result.conditions, result.model
    v_lof = c.v_lof_cas_mps if v_lof_cas_mps is None else v_lof_cas_mps
    w, segment_note = roll_segment(roll_window(result))
    notes = [segment_note] if segment_note else []
    gravity_mps2 = effective_gravity_mps2(w, c.mass_kg)
    q = w["qbar_pa"].to_numpy()
    weight = q / q.sum()
    rho = float(np.mean(w["rho_kgm3"]))
    w0 = roll_window(result, with_rest=True, v_lof_cas_mps=v_lof_cas_mps, extra_samples=THRUST_TABLE_MARGIN)
    v_lof_tas = float(tas_from_cas_mps(v_lof, rho))
    headwind = c.headwind_mps
    # on the roll from rest to the v_LOF crossing (the thrust table's margin beyond it may be climbing)
    rolled = roll_window(result, with_rest=True, v_lof_cas_mps=v_lof_cas_mps)
    offset, residual = airspeed_departure(rolled, headwind, v_lof_tas)
    if residual + abs(2.0 * offset / v_lof_tas) > DEPARTURE_Q_TOLERANCE:
        # signed airspeed along the runway, v = v_G + v_W (document section 5), with the wind the run felt
        headwind = c.headwind_mps + offset
        _, residual = airspeed_departure(rolled, headwind, v_lof_tas)
        notes.append(f"JSBSim's airspeed departs from v_G + v_W by {offset:+.3f} m/s (dynamic-pressure mean): (b) "
                     f"flies in a headwind of {headwind:+.3f} m/s"
                     + (f"; what is left varies, up to {100 * residual:.2f} % of the lift-off dynamic pressure "
                        f"(tolerance {100 * DEPARTURE_Q_TOLERANCE:g} %)" if residual > DEPARTURE_Q_TOLERANCE else ""))
    airspeed_signed = w0["vg_mps"].to_numpy() + headwind
    mu = c.mu
    if model.mixed_friction:
        mu = float(-np.sum(w["gear_fx_n"]) / np.sum(w["gear_fz_n"]))
        notes.append(f"the wheels' rolling friction differs ({', '.join(f'{m:g}' for m in model.mixed_friction)} in "
                     f"the model; the case's {c.mu:g} on the main wheels): mu = {mu:.4f} is the roll's, the gear's "
                     "force along the runway over its normal force")
    thrust_eff = effective_thrust(w0, mu)
    airspeed, thrust = _increasing(airspeed_signed, thrust_eff)
    airspeed[0] = min(airspeed[0], headwind)   # the row at rest: v_G = 0, v = v_W
    keys = dict(mass_kg=c.mass_kg, wing_area_m2=model.wing_area_m2, span_m=model.span_m, mu=mu,
                slope_deg=float(np.degrees(c.slope_rad)), headwind_mps=headwind,
                rho_kgm3=rho, v_lof_mps=v_lof,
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
        # a fly-off (the wing lifts the aircraft off, unrotated): the roll's mean C_L can carry the weight a
        # little before v_LOF, where the attitude falls as the speed rises; the hand methods need the wheels
        # loaded up to v_LOF, so C_L is then the lift-off's, the weight over q_LOF S
        # (build_case checks it at the document's g before the run's replaces it: below both)
        cl_liftoff = (c.mass_kg * min(gravity_mps2, G_DOCUMENT_MPS2) * np.cos(c.slope_rad)
                      / (0.5 * rho * v_lof_tas ** 2 * model.wing_area_m2) * (1.0 - 1e-6))
        if cl >= cl_liftoff:
            notes.append(f"a fly-off: at the roll's mean C_L = {cl:.4f} the wing carries the weight before v_LOF; "
                         f"(b) takes the lift-off's C_L = {cl_liftoff:.4f}, the weight over q_LOF S")
            cl = float(cl_liftoff)
        ar = aspect_ratio(model.span_m, model.wing_area_m2)
        induced = float(phi) * cl ** 2 / (np.pi * float(doc.oswald_e) * ar)
        keys.update(cl0=cl, alpha_deg=0.0, cd0=cd - induced)
        if cd < induced:
            # more lift for its drag than the document's e gives (a tail-dragger's three-point roll): the same
            # C_D as all induced, C_D0 = 0 with the e that makes it so
            keys.update(cd0=0.0, oswald_e=float(phi) * cl ** 2 / (np.pi * cd * ar))
            notes.append(f"the roll's C_D = {cd:.4f} is below the induced drag of its C_L = {cl:.4f} at the document's "
                         f"e = {float(doc.oswald_e):g}: (b) takes C_D0 = 0, e = {keys['oswald_e']:.3f} (the same C_D)")
        law = "eq10"
    # arrays, not lists: 3 kB per table instead of 20 kB of Python floats, for 10 000 cases at once
    return MatchedInputs(keys={k: float(v) for k, v in keys.items()}, ground_effect=law,
                         airspeed_mps=np.asarray(airspeed, dtype=float), thrust_n=np.asarray(thrust, dtype=float),
                         g_mps2=gravity_mps2, notes=tuple(notes))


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
    mu = matched.mu        # (b)'s: the case's, or the roll's own where the wheels' friction differs
    vg, t_eff, t_along, drag, lift, gear = _increasing(
        w["vg_mps"].to_numpy(), effective_thrust(w, mu), w["thrust_along_n"].to_numpy(),
        w["drag_n"].to_numpy(), w["lift_n"].to_numpy(), w["gear_fx_n"].to_numpy())
    m, g = matched.mass_kg, matched.g_mps2
    v1 = float(matched.v_ground_lof_mps)
    slope = m * g * np.sin(matched.slope_rad)
    normal_w = m * g * np.cos(matched.slope_rad)
    s_model = (float(ode_reference_many(stack_cases([matched])).s_m[0]) if s_model_m is None   # DOP853's, to 1e-9
               else float(s_model_m))
    # every force is linear in v_G between the recorded samples, so each net acceleration is too
    s_aero, _ = integrate_table_to_speed(vg, (t_eff - drag - mu * (normal_w - lift) - slope) / m, v1)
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


#: a row's ``status``: the method's answer; it could not lift off under its own model; it does not apply; an
#: added method raised or answered what is not a distance and a time (``analytic.registry.MethodFailed``)
STATUSES = ("ok", "no_liftoff", "not_applicable", "failed")


def _row(method: str, thrust_model: str, s: float, t: float, note: str, crossing: dict[str, float],
         liftoff: dict[str, float] | None, status: str = "ok") -> dict[str, Any]:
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


def compare_many(results: Sequence[RunResult]) -> list[Comparison]:
    """``compare`` for many runs, the hand methods vectorised over all of them (``hand_methods_many``).

    Returns, in order, one ``Comparison`` per run. A case, (a) or (b), that cannot be built for a run (the
    ValueError of ``build_case`` or of ``matched_inputs``) gives its rows status "not_applicable" with the
    reason; the other case and the other runs go on.
    """
    built: list[dict[str, Takeoff | str]] = []
    notes: list[tuple[str, ...]] = []
    documents: list[Takeoff | None] = []
    for result in results:
        cases: dict[str, Takeoff | str] = {}
        try:
            documents.append(document_case(result).case)    # a jet's too, where it can be built: figures draw it
            cases["document"] = documents[-1]
        except ValueError as exc:
            documents.append(None)
            cases["document"] = _not_applicable(str(exc), "document")
        if not result.model.propeller_driven:
            cases["document"] = NO_PROPELLER
        try:
            inputs = matched_inputs(result)
            notes.append(inputs.notes)
            cases["jsbsim"] = matched_case(inputs)
        except ValueError as exc:
            notes.append(())
            cases["jsbsim"] = _not_applicable(str(exc), "jsbsim")
        built.append(cases)
    todo = [(i, model) for i, cases in enumerate(built) for model, case in cases.items() if not isinstance(case, str)]
    answers = dict(zip(todo, hand_methods_many([built[i][model] for i, model in todo])))  # type: ignore[misc]
    out = []
    for i, (result, cases) in enumerate(zip(results, built)):
        crossing, liftoff = result.events["v_lof_crossing"], result.events["liftoff"]
        if crossing is None:
            out.append(Comparison(error="the run never reached v_LOF: nothing to compare"))
            continue
        rows = []
        for model, case in cases.items():
            for method in registry.registry_ids():
                if isinstance(case, str):
                    rows.append(_row(method, model, np.nan, np.nan, case, crossing, liftoff, "not_applicable"))
                    continue
                s, t, error = answers[(i, model)][method]
                # a hand method that cannot lift off under its own model is a result, not a crash
                status = "failed" if error.startswith(registry.FAILED) else "no_liftoff"
                rows.append(_row(method, model, np.nan, np.nan, error, crossing, liftoff, status) if error
                            else _row(method, model, s, t, "", crossing, liftoff))
        reasons = {m: c for m, c in cases.items() if isinstance(c, str)}
        matched = cases["jsbsim"]
        out.append(Comparison(pd.DataFrame(rows), documents[i], None if isinstance(matched, str) else matched,
                              notes=notes[i], reasons=reasons))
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
