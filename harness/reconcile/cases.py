"""The hand-method cases of a JSBSim take-off, built on the conditions of the run.

(a) ``document``: the document's aircraft and m-file propeller (``harness hand`` with
    the run's mass, surface, wind, atmosphere, slope and v_LOF);
(b) ``jsbsim``: matched to the run: the thrust curve JSBSim's propeller produced in
    this very run (a ``TabulatedThrust`` over airspeed), the model's own aerodynamics,
    mu, mass, gravity and density, read from the roll as JSBSim recorded it.

``harness.reconcile.compare`` runs the hand methods on both and sets them against the run.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from analytic import Takeoff, build_case
from analytic.aero import aspect_ratio, ground_effect_factor
from analytic.atmosphere import tas_from_cas_mps
from analytic.case import G_DOCUMENT_MPS2
from analytic.inputs import Inputs
from analytic.thrust import TabulatedThrust

if TYPE_CHECKING:
    from harness.sim.conditions import RunConditions
    from harness.sim.model.aircraft_xml import ModelParameters, Polar
    from harness.sim.record.timehistory import Event, RunResult

#: samples (1/30 s each) the thrust table reaches past the lift-off speed
THRUST_TABLE_MARGIN = 30


def v_lof_crossing(result: RunResult) -> Event:
    """The run's v_LOF crossing (``{"t_s", "s_m"}``); ValueError where the run never reached v_LOF."""
    crossing = result.events["v_lof_crossing"]
    if crossing is None:
        raise ValueError("the run never reached v_LOF: nothing to compare")
    return crossing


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
        t_end = v_lof_crossing(result)["t_s"]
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


def strictly_increasing(x: NDArray[np.float64], *ys: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """Keep the samples where x rises strictly (tables need a monotonic abscissa)."""
    keep = np.concatenate([[True], np.diff(np.maximum.accumulate(x)) > 0])
    return (x[keep], *(y[keep] for y in ys))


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


def _felt_headwind(rolled: pd.DataFrame, headwind_mps: float, v_lof_tas_mps: float) -> tuple[float, str]:
    """The headwind (b) flies in [m/s], and a note where it is not the case's: the case's plus the departure's
    mean where the recorded airspeed departs from v_G + v_W by more than ``DEPARTURE_Q_TOLERANCE``."""
    offset, residual = airspeed_departure(rolled, headwind_mps, v_lof_tas_mps)
    if not residual + abs(2.0 * offset / v_lof_tas_mps) > DEPARTURE_Q_TOLERANCE:    # a NaN keeps the case's wind
        return headwind_mps, ""
    # signed airspeed along the runway, v = v_G + v_W (document section 5), with the wind the run felt
    headwind = headwind_mps + offset
    _, residual = airspeed_departure(rolled, headwind, v_lof_tas_mps)
    return headwind, (f"JSBSim's airspeed departs from v_G + v_W by {offset:+.3f} m/s (dynamic-pressure mean): (b) "
                      f"flies in a headwind of {headwind:+.3f} m/s"
                      + (f"; what is left varies, up to {100 * residual:.2f} % of the lift-off dynamic pressure "
                         f"(tolerance {100 * DEPARTURE_Q_TOLERANCE:g} %)" if residual > DEPARTURE_Q_TOLERANCE else ""))


def _roll_friction(segment: pd.DataFrame, c: RunConditions, model: ModelParameters) -> tuple[float, str]:
    """The mu (b) takes, and a note where it is not the case's: where the wheels' friction differs
    (``ModelParameters.mixed_friction``), the roll's, the gear's force along the runway over its normal force."""
    if not model.mixed_friction:
        return c.mu, ""
    mu = float(-np.sum(segment["gear_fx_n"]) / np.sum(segment["gear_fz_n"]))
    return mu, (f"the wheels' rolling friction differs ({', '.join(f'{m:g}' for m in model.mixed_friction)} in "
                f"the model; the case's {c.mu:g} on the main wheels): mu = {mu:.4f} is the roll's, the gear's "
                "force along the runway over its normal force")


def _own_polar_keys(polar: Polar, segment: pd.DataFrame, weight: NDArray[np.float64]) -> dict[str, float]:
    """A document-form model's own polar at the attitude and wing height it rolled at (dynamic-pressure mean
    over the segment, ``weight`` summing to 1)."""
    alpha_wing_deg = float(np.sum(weight * segment["alpha_wing_deg"]))
    return dict(cl0=polar.cl0, cd0=polar.cd0, oswald_e=polar.oswald_e, cl_max=polar.cl_max,
                alpha_deg=alpha_wing_deg * polar.cla_per_rad / (2.0 * np.pi),
                wing_height_m=float(np.sum(weight * segment["h_wing_m"])))


def _stock_polar_keys(segment: pd.DataFrame, c: RunConditions, model: ModelParameters, rho_kgm3: float,
                      v_lof_tas_mps: float, gravity_mps2: float) -> tuple[dict[str, float], list[str]]:
    """A stock polar: the roll's mean C_L and C_D, written as C_L0 (alpha = 0) and the C_D0 that gives that C_D
    with the document's e and h (only the sums matter in Eqs. 8-9); and the notes where it is not plain."""
    notes: list[str] = []
    qs = segment["qbar_pa"].to_numpy() * model.wing_area_m2
    cl = float(np.sum(segment["lift_n"]) / np.sum(qs))
    cd = float(np.sum(segment["drag_n"]) / np.sum(qs))
    doc = build_case().case
    phi = float(ground_effect_factor(float(doc.wing_height_m), model.span_m))
    # a fly-off (the wing lifts the aircraft off, unrotated): the roll's mean C_L can carry the weight a
    # little before v_LOF, where the attitude falls as the speed rises; the hand methods need the wheels
    # loaded up to v_LOF, so C_L is then the lift-off's, the weight over q_LOF S
    # (build_case checks it at the document's g before the run's replaces it: below both)
    cl_liftoff = (c.mass_kg * min(gravity_mps2, G_DOCUMENT_MPS2) * np.cos(c.slope_rad)
                  / (0.5 * rho_kgm3 * v_lof_tas_mps ** 2 * model.wing_area_m2) * (1.0 - 1e-6))
    if cl >= cl_liftoff:
        notes.append(f"a fly-off: at the roll's mean C_L = {cl:.4f} the wing carries the weight before v_LOF; "
                     f"(b) takes the lift-off's C_L = {cl_liftoff:.4f}, the weight over q_LOF S")
        cl = float(cl_liftoff)
    ar = float(aspect_ratio(model.span_m, model.wing_area_m2))
    induced = phi * cl ** 2 / (np.pi * float(doc.oswald_e) * ar)
    keys = dict(cl0=cl, alpha_deg=0.0, cd0=cd - induced)
    if cd < induced:
        # more lift for its drag than the document's e gives (a tail-dragger's three-point roll): the same
        # C_D as all induced, C_D0 = 0 with the e that makes it so
        oswald_e = phi * cl ** 2 / (np.pi * cd * ar)
        keys.update(cd0=0.0, oswald_e=oswald_e)
        notes.append(f"the roll's C_D = {cd:.4f} is below the induced drag of its C_L = {cl:.4f} at the document's "
                     f"e = {float(doc.oswald_e):g}: (b) takes C_D0 = 0, e = {oswald_e:.3f} (the same C_D)")
    return keys, notes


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
    gravity_mps2 = effective_gravity_mps2(w, c.mass_kg)
    q = w["qbar_pa"].to_numpy()
    rho = float(np.mean(w["rho_kgm3"]))
    w0 = roll_window(result, with_rest=True, v_lof_cas_mps=v_lof_cas_mps, extra_samples=THRUST_TABLE_MARGIN)
    v_lof_tas = float(tas_from_cas_mps(v_lof, rho))
    # on the roll from rest to the v_LOF crossing (the thrust table's margin beyond it may be climbing)
    rolled = roll_window(result, with_rest=True, v_lof_cas_mps=v_lof_cas_mps)
    headwind, wind_note = _felt_headwind(rolled, c.headwind_mps, v_lof_tas)
    mu, friction_note = _roll_friction(w, c, model)
    notes = [n for n in (segment_note, wind_note, friction_note) if n]
    airspeed, thrust = strictly_increasing(w0["vg_mps"].to_numpy() + headwind, effective_thrust(w0, mu))
    airspeed[0] = min(airspeed[0], headwind)   # the row at rest: v_G = 0, v = v_W
    keys = dict(mass_kg=c.mass_kg, wing_area_m2=model.wing_area_m2, span_m=model.span_m, mu=mu,
                slope_deg=float(np.degrees(c.slope_rad)), headwind_mps=headwind,
                rho_kgm3=rho, v_lof_mps=v_lof,
                thrust_n=1.0)   # a placeholder: the tabulated thrust of this run replaces it
    polar = model.polar
    if polar is not None:
        keys.update(_own_polar_keys(polar, w, q / q.sum()))
        law = polar.ground_effect
    else:
        stock, stock_notes = _stock_polar_keys(w, c, model, rho, v_lof_tas, gravity_mps2)
        keys.update(stock)
        notes += stock_notes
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
    # the keys are all case keys: regulatory_wind is named so that none of them can be taken for it
    base = build_case(regulatory_wind=False, **d.keys, ground_effect=d.ground_effect).case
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
    return build_case(regulatory_wind=False, **document_inputs(result, v_lof_cas_mps))
