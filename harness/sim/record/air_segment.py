"""The air segment of a run, lift-off to 50 ft, as an energy budget: where its energy height came from.

Which physics might c172m be missing between lift-off and the screen height, where its total
over 50 ft runs long of the 172M chart at altitude? Each candidate is measured
on the run itself, by the work-energy theorem along the flight path,

    W dh_E/dt = (T cos(alpha) - D) v,   h_E = h + v^2 / (2 g),

integrated from lift-off to 50 ft. The run's own terms must close that balance (``closure``);
the candidates are then the parts of it that a different physics would change:

- ground effect: the energy the run gained because its drag is the polar's with the model's
  phi(h/b) < 1 instead of out of ground effect (``ground_effect_m``), and what the other law
  would have given instead (``other_law_m``: Eq. (10) for a lifting-line model, the
  lifting-line law for an Eq. (10) model; ``analytic.aero.ground_effect``);
- the pitch transient: the induced drag of the lift the run actually flew against the lift
  = weight of a steady climb (``lift_not_weight_m``; negative when the pull-up costs energy);
- the technique: the shortest air distance that any way of flying from the lift-off speed to
  the 50 ft speed could take with the run's own steady excess power, out of ground effect
  (``best_technique_air_m``: the energy height over the best climb gradient between the two
  speeds);
- the propeller at low advance ratio: the uniform change of thrust that would give the
  chart's air distance (``thrust_to_chart``), and what that thrust change does to the ground
  roll (``ground_roll_with_that_thrust``), which the chart's ground roll checks independently;
- the mixture: the change of engine power from lift-off to 50 ft (``power_change``).

A share in metres of energy height converts to air distance at first order: an energy that
must be gained elsewhere takes the segment's mean excess power, so it lengthens the air
distance by the same fraction of the energy height gained (``share_of_air``).
Only document-form models (``ModelParameters.polar``): the counterfactual drags need the polar.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic.aero import aspect_ratio, ground_effect
from harness.sim import units
from harness.sim.record.climb import _along_path, climb_figure

if TYPE_CHECKING:
    from harness.sim.record.timehistory import Events, RunResult

G0 = units.G0_MPS2


def _trapz(y: np.ndarray, t: np.ndarray) -> float:
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)))


def air_budget(result: RunResult, chart_air_m: float | None = None, n_speeds: int = 9) -> dict[str, Any] | None:
    """The energy budget of ``result``'s air segment (lift-off to 50 ft); None if it has none.

    Parameters
    ----------
    result : a ``RunResult`` of a document-form model that reached 50 ft
    chart_air_m : the manual's air distance for the case [m] (total over 50 ft minus ground
        roll); with it, the thrust change that would fly it
    n_speeds : speeds between lift-off and 50 ft at which the steady climb gradient is taken

    Returns
    -------
    dict
        Energies are energy heights [m] (work per weight), distances [m], the rest fractions:
        ``air_m`` (the run's air distance), ``t_air_s``, ``energy_gain_m`` (dh_E),
        ``thrust_work_m``, ``drag_work_m``, ``closure`` ((thrust - drag work) / dh_E - 1),
        ``ground_effect_eq10_m``, ``ground_effect_wieselsberger_m``, ``lift_not_weight_m``,
        ``best_technique_air_m``, ``best_gradient_v_cas_mps``, ``power_change``,
        ``thrust_to_chart``, ``ground_roll_with_that_thrust``.
    """
    model, ev, df = result.model, result.events, result.timehistory
    liftoff, screen = ev.get("liftoff"), ev.get("screen_50ft")
    polar = model.polar
    if polar is None or not liftoff or not screen:
        return None
    t_all = df["t_s"].to_numpy()
    t1, t2 = liftoff["t_s"], screen["t_s"]
    air = (t_all >= t1) & (t_all <= t2)
    if air.sum() < 3:
        return None
    seg = df[air]
    t, v = seg["t_s"].to_numpy(), seg["vtas_mps"].to_numpy()
    q, mass = seg["qbar_pa"].to_numpy(), result.flown_mass_kg
    weight = mass * G0
    area, k = model.wing_area_m2, 1.0 / (np.pi * polar.oswald_e * aspect_ratio(model.span_m, model.wing_area_m2))
    cl = seg["lift_n"].to_numpy() / (q * area)
    drag_run = seg["drag_n"].to_numpy()
    drag_free = q * area * (polar.cd0 + k * cl ** 2)
    drag_steady = q * area * (polar.cd0 + k * (weight / (q * area)) ** 2)
    h_wing = seg["h_wing_m"].to_numpy()
    other = "eq10" if polar.ground_effect == "lifting-line" else "lifting-line"
    drag_other = q * area * (polar.cd0 + ground_effect(other, h_wing, model.span_m) * k * cl ** 2)
    thrust = _along_path(seg)

    def work(force: np.ndarray) -> float:
        return _trapz(force * v, t) / weight

    h = seg["h_agl_m"].to_numpy()
    gain = (h[-1] - h[0]) + (v[-1] ** 2 - v[0] ** 2) / (2.0 * G0)
    thrust_work, drag_work = work(thrust), work(drag_run)
    air_m = screen["s_m"] - liftoff["s_m"]

    v1_cas, v2_cas = float(seg["vcas_mps"].iloc[0]), float(seg["vcas_mps"].iloc[-1])
    gradients = []
    for vc in np.linspace(v1_cas, v2_cas, n_speeds):
        figure = climb_figure(df, model, mass, vc)
        if figure is None:
            raise ValueError(f"{result.aircraft}: no climb figure at {vc:.2f} m/s CAS (no finite air density recorded)")
        gradients.append((figure["gradient"], vc))
    best_gradient, best_v = max(gradients)

    out = {"air_m": air_m, "t_air_s": t2 - t1, "energy_gain_m": gain,
           "thrust_work_m": thrust_work, "drag_work_m": drag_work,
           "closure": (thrust_work - drag_work) / gain - 1.0,
           "ground_effect_m": work(drag_free - drag_run),
           "other_law": other, "other_law_m": work(drag_run - drag_other),
           "lift_not_weight_m": work(drag_steady - drag_free),
           "best_technique_air_m": gain / best_gradient if best_gradient > 0.0 else np.inf,
           "best_gradient_v_cas_mps": best_v,
           "power_change": float(seg["power_w"].iloc[-1] / seg["power_w"].iloc[0] - 1.0),
           "thrust_to_chart": np.nan, "ground_roll_with_that_thrust": np.nan}
    if chart_air_m is not None and chart_air_m > 0.0:
        # the same energy gain over the chart's distance needs this much more work per metre
        # flown: dW = (T - D) (air / chart_air - 1), all of it from thrust
        extra_power = (thrust_work - drag_work) * weight * (air_m / chart_air_m - 1.0) / (t2 - t1)
        change = extra_power / (_trapz(thrust * v, t) / (t2 - t1))
        out["thrust_to_chart"] = change
        out["ground_roll_with_that_thrust"] = _ground_roll_with_thrust(df, ev, mass, change)
    return out


def share_of_air(budget: dict[str, Any], energy_m: float) -> float:
    """An energy height's part of the air distance, at first order [-]: energy / dh_E."""
    return energy_m / budget["energy_gain_m"]


def _ground_roll_with_thrust(df: pd.DataFrame, ev: Events, mass_kg: float, change: float) -> float:
    """The ground roll's relative change if the thrust were (1 + change) times the run's [-].

    On the runway m dv/dt = F, so ds = v dt = m v dv / F; with the thrust along the runway
    raised by change x T the same speeds are reached over ds' = ds F / (F + change T).
    F is the run's own net force, m dv/dt, brake release to lift-off.
    """
    liftoff = ev["liftoff"]
    if liftoff is None:
        raise ValueError("the ground roll with another thrust: the run has no lift-off")
    t = df["t_s"].to_numpy()
    roll = (t >= 0.0) & (t <= liftoff["t_s"])
    t, s = t[roll], df["s_m"].to_numpy()[roll]
    vg = df["vg_mps"].to_numpy()[roll]
    force = mass_kg * np.gradient(vg, t)
    thrust = df["thrust_along_n"].to_numpy()[roll]
    moving = vg > 1.0
    ds = np.gradient(s)[moving]
    ratio = force[moving] / np.maximum(force[moving] + change * thrust[moving], 1e-6)
    return float(np.sum(ds * ratio) / np.sum(ds) - 1.0)
