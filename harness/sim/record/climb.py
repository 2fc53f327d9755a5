"""Can the aircraft of a run climb at its climb-out speed? The figure that decides it.

A take-off that lifts off and does not reach the screen height, or touches the runway again,
is judged by the physics, not by its trajectory: the climb gradient (T - D) / W and the
specific excess power (T - D) v / W at the climb-out speed, out of ground effect. The thrust
is the run's own (its propeller at that airspeed, interpolated in the record; the highest
airspeed the run reached where it never got there, which overstates the thrust, since it
falls with speed). The drag is the model's polar at lift = weight where the model is in the
document's form (``ModelParameters.polar``); for a stock model, the drag the run recorded in
the air at that speed.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import pandas as pd

from analytic.aero import aspect_ratio
from analytic.atmosphere import ZERO_CELSIUS_K, isa_temperature_c, tas_from_cas_mps
from analytic.energy import polar_drag_n, specific_excess_power_mps
from harness.sim import units

if TYPE_CHECKING:
    from harness.sim.model.aircraft import AircraftProfile
    from harness.sim.model.aircraft_xml import ModelParameters

G0 = units.G0_MPS2
#: a run counts as having reached a speed within this of it [kt]: a speed hold settles onto its
#: speed from below and a run ends 2 s past 50 ft
REACHED_KT = 0.5


def _along_path(df: pd.DataFrame) -> np.ndarray:
    """The propeller's thrust along the flight path [N]: T cos(alpha), the thrust line on the body axis.

    Not ``thrust_along_n``, the component along the runway, which in a climb is T cos(theta).
    """
    return df["thrust_n"].to_numpy() * np.cos(np.radians(df["alpha_deg"].to_numpy()))


def _polar_drag(model: ModelParameters, mass_kg: float, tas_mps: float, rho_kgm3: float) -> float:
    """A document-form model's drag out of ground effect at lift = weight [N] (``analytic.energy.polar_drag_n``)."""
    if model.polar is None:
        raise ValueError("the polar's drag: the model is not in the document's form (no aero/polar/cd0, oswald-e)")
    return float(polar_drag_n(mass_kg, tas_mps, rho_kgm3, model.wing_area_m2, model.polar.cd0, model.polar.oswald_e,
                              aspect_ratio(model.span_m, model.wing_area_m2)))


def climb_figure(df: pd.DataFrame, model: ModelParameters, mass_kg: float,
                 v_climb_cas_mps: float | None) -> dict[str, Any] | None:
    """``{"v_cas_mps", "thrust_n", "drag_n", "gradient", "excess_power_mps", "drag_from"}`` at the climb speed, or None.

    Parameters
    ----------
    df : the run's time history (``harness.sim.record.timehistory``), SI
    model : its ``ModelParameters``
    mass_kg : the mass flown [kg]
    v_climb_cas_mps : the climb-out speed [m/s CAS]; None: the highest airspeed of the run
    """
    if df.empty:
        return None
    v = df["vcas_mps"].to_numpy()
    v_target = float(v_climb_cas_mps) if v_climb_cas_mps else float(np.max(v))
    reached = float(np.max(v)) >= v_target - REACHED_KT * units.KT_MPS
    # thrust against airspeed on the way up to the highest speed (the record before it is monotone enough)
    upto = int(np.argmax(v)) + 1
    order = np.argsort(v[:upto], kind="stable")
    v_at = min(v_target, float(np.max(v)))
    thrust = float(np.interp(v_at, v[:upto][order], _along_path(df)[:upto][order]))
    finite = df["rho_kgm3"].to_numpy()
    finite = finite[np.isfinite(finite)]
    if not len(finite):
        return None
    rho = float(finite[-1])      # a run that ends in a crash may end in NaN
    tas = float(tas_from_cas_mps(v_target, rho))
    if model.polar is not None:
        drag = _polar_drag(model, mass_kg, tas, rho)
        drag_from = "the model's polar, lift = weight, out of ground effect"
    else:
        air = df["wow"].to_numpy() < 0.5
        if not air.any():
            return None
        k = np.nonzero(air)[0][int(np.argmin(np.abs(v[air] - v_target)))]
        drag = float(df["drag_n"].iloc[k])
        drag_from = f"the run's drag in the air at {v[k] / units.KT_MPS:.1f} kt CAS"
    return {"v_cas_mps": v_target, "reached": reached, "thrust_n": thrust, "drag_n": drag,
            "gradient": (thrust - drag) / (mass_kg * G0),
            "excess_power_mps": float(specific_excess_power_mps(thrust, drag, tas, mass_kg)),
            "drag_from": drag_from}


def describe(figure: dict[str, Any] | None) -> str:
    """The climb figure in one clause, for a run check's message."""
    if figure is None:
        return "no climb figure (the run has no airborne record)"
    fpm = figure["excess_power_mps"] / units.FT_M * 60.0
    return (f"at the climb speed {figure['v_cas_mps'] / units.KT_MPS:.1f} kt CAS the thrust "
            f"{figure['thrust_n']:.0f} N against a drag of {figure['drag_n']:.0f} N ({figure['drag_from']}) "
            f"gives a climb gradient of {100.0 * figure['gradient']:+.1f} % and an excess power of {fpm:+.0f} ft/min")


#: the steady part of a climb that the climb measures use, above the runway [ft]: from 100 ft,
#: where the speed hold has settled after the climb-out at the 50 ft speed, to 650 ft
CLIMB_WINDOW_FT = (100.0, 650.0)
#: the speed counts as held within this of the climb speed [kt]
SPEED_HELD_KT = 0.3


class _ClimbRun(Protocol):
    """What ``measure_climb`` reads of a run: a ``harness.sim.record.timehistory.RunResult``."""

    timehistory: pd.DataFrame
    flown_mass_kg: float

    @property
    def status(self) -> str: ...


class ClimbSession(Protocol):
    """What ``measure_climb`` uses of a ``harness.sim.flight.session.Session`` (which imports this module)."""

    properties: dict[str, float]
    climb_limit_s: float
    profile: AircraftProfile
    model: ModelParameters
    air_start: tuple[float, float] | None

    def run(self, keys: dict[str, Any]) -> _ClimbRun: ...


def measure_climb(session: ClimbSession, pressure_altitude_m: float, oat_c: float, v_climb_cas_mps: float,
                  mass_kg: float | None = None, window_ft: tuple[float, float] = CLIMB_WINDOW_FT,
                  flap_cmd_norm: float | None = None) -> dict[str, Any]:
    """Fly a take-off and a climb at ``v_climb_cas_mps`` to above ``window_ft``; its steady rate of climb.

    The take-off is the aircraft's own (at ``flap_cmd_norm``, the flap command of the climb, where given:
    a manual's climb table is flown flaps up, the whole flight, since the take-off before the window does not
    enter the rate); after 50 ft the pilot holds the climb speed. Within the
    window, where the speed is held, the rate of climb dh/dt is the slope of a straight line fit
    of height against time.

    Returns
    -------
    dict
        ``roc_mps`` the rate of climb [m/s]; ``h_mean_m`` the mean height above the runway of the
        samples fitted [m]; ``tas_mps``, ``thrust_n``, ``rho_kgm3`` their means; ``excess_power_mps``
        (T - D) v / W from the model's polar (document-form models) at those means, else None;
        ``theta_deg`` the mean pitch attitude of the steady climb [deg]; ``status`` of the run.
    """
    keys: dict[str, float] = {"pressure_altitude_m": pressure_altitude_m, "oat_c": oat_c}
    if mass_kg is not None:
        keys["mass_kg"] = mass_kg
    result = _fly_climb(session, keys, v_climb_cas_mps, window_ft[1] + 50.0, flap_cmd_norm, CLIMB_RUN_LIMIT_S, None)
    df = result.timehistory
    h = df["h_agl_m"].to_numpy() - float(np.interp(0.0, df["t_s"].to_numpy(), df["h_agl_m"].to_numpy()))
    return _steady_climb(session, result, h, window_ft[0] * units.FT_M, window_ft[1] * units.FT_M, v_climb_cas_mps,
                         f"from {pressure_altitude_m:g} m, {oat_c:g} C between {window_ft[0]:g} and {window_ft[1]:g} "
                         "ft above the runway")


#: a climb-table row flown from the air (``measure_climb_from_air``): the runway (never touched) lies this far
#: below the row's pressure altitude, the climb starts this far below it, and its rate is measured over this band
#: of pressure altitude around it [ft]: the speed hold has settled, and the band's mean is the row's altitude
AIR_RUNWAY_BELOW_FT = 1500.0
AIR_START_BELOW_FT = 600.0
AIR_WINDOW_FT = (-250.0, 250.0)
#: how long a climb from the air may take: 850 ft at 150 ft/min, and more [s]
AIR_CLIMB_LIMIT_S = 600.0


def measure_climb_from_air(session: ClimbSession, pressure_altitude_m: float, oat_c: float, v_climb_cas_mps: float,
                           mass_kg: float | None = None, flap_cmd_norm: float | None = None) -> dict[str, Any]:
    """A climb-table row flown as the table means it: a steady climb at ``v_climb_cas_mps`` through its altitude.

    The climb starts in the air, ``AIR_START_BELOW_FT`` below the row's pressure altitude at the climb speed
    (JSBSim's trim for level flight there, then full throttle; the manual's mixture, leaned above 3000 ft as on
    the runway), and its rate is the slope of a straight line fit of height against time where the speed is
    held within ``AIR_WINDOW_FT`` of the row's altitude. No take-off at the row's altitude comes first: an
    aircraft that could not take off there (or only with a run-up at that field) still climbs through it. The
    air is the row's: its OAT at its altitude, the same ISA offset below and above.

    Returns the same dict as ``measure_climb``; ``h_mean_m`` is the mean pressure altitude of the samples fitted
    over the row's [m] (about 0).
    """
    isa_row_c = float(isa_temperature_c(pressure_altitude_m))
    runway_m = pressure_altitude_m - AIR_RUNWAY_BELOW_FT * units.FT_M
    keys: dict[str, float] = {"pressure_altitude_m": runway_m,
                              "oat_c": float(isa_temperature_c(runway_m)) + oat_c - isa_row_c}
    if mass_kg is not None:
        keys["mass_kg"] = mass_kg
    # a geometric height in this column is (T / T_std) of its pressure height (the hydrostatic equation)
    stretch = (oat_c + ZERO_CELSIUS_K) / (isa_row_c + ZERO_CELSIUS_K)
    start_m = (AIR_RUNWAY_BELOW_FT - AIR_START_BELOW_FT) * units.FT_M * stretch
    low_m, high_m = ((AIR_RUNWAY_BELOW_FT + w) * units.FT_M * stretch for w in AIR_WINDOW_FT)
    result = _fly_climb(session, keys, v_climb_cas_mps, (high_m - start_m) / units.FT_M + 50.0, flap_cmd_norm,
                        AIR_CLIMB_LIMIT_S, (start_m, v_climb_cas_mps))
    h = result.timehistory["h_agl_m"].to_numpy()
    m = _steady_climb(session, result, h, low_m, high_m, v_climb_cas_mps,
                      f"from the air through {pressure_altitude_m:g} m, {oat_c:g} C")
    m["h_mean_m"] = m["h_mean_m"] / stretch - AIR_RUNWAY_BELOW_FT * units.FT_M
    return m


def _fly_climb(session: ClimbSession, keys: dict[str, float], v_climb_cas_mps: float, screen_ft: float,
               flap_cmd_norm: float | None, limit_s: float, air_start: tuple[float, float] | None) -> _ClimbRun:
    """One run of ``keys`` holding ``v_climb_cas_mps`` after lift-off (or from the start in the air) up to
    ``screen_ft`` above the start; the session's settings as they were afterwards, however the run ends."""
    saved = dict(session.properties), session.climb_limit_s, session.air_start
    session.properties.update({"ap/pilot/vcas-cmd-kts": v_climb_cas_mps / units.KT_MPS,
                               "takeoff/vclimb-kcas": v_climb_cas_mps / units.KT_MPS,
                               "takeoff/screen-height-ft": screen_ft})
    if flap_cmd_norm is not None:
        session.properties["takeoff/flap-cmd-norm"] = float(flap_cmd_norm)
    session.climb_limit_s = max(session.climb_limit_s, limit_s)
    session.air_start = air_start
    try:
        return session.run(keys)
    finally:
        session.properties, session.climb_limit_s, session.air_start = saved


def _steady_climb(session: ClimbSession, result: _ClimbRun, h: np.ndarray, low_m: float, high_m: float,
                  v_climb_cas_mps: float, where: str) -> dict[str, Any]:
    """The steady climb of ``result`` where ``h`` lies in (``low_m``, ``high_m``) and the speed is held."""
    df = result.timehistory
    held = np.abs(df["vcas_mps"].to_numpy() - v_climb_cas_mps) < SPEED_HELD_KT * units.KT_MPS
    sel = (h > low_m) & (h < high_m) & held & (df["wow"].to_numpy() < 0.5)
    if sel.sum() < 30:
        raise RuntimeError(f"{session.profile.name}: the climb at {v_climb_cas_mps / units.KT_MPS:.1f} kt CAS "
                           f"{where} never held its speed ({result.status})")
    t = df["t_s"].to_numpy()[sel]
    roc = float(np.polyfit(t, h[sel], 1)[0])
    tas = float(df["vtas_mps"].to_numpy()[sel].mean())
    thrust = float(_along_path(df)[sel].mean())
    rho = float(df["rho_kgm3"].to_numpy()[sel].mean())
    model, mass = session.model, result.flown_mass_kg
    ps = None
    if model.polar is not None:
        ps = float(specific_excess_power_mps(thrust, _polar_drag(model, mass, tas, rho), tas, mass))
    return {"roc_mps": roc, "h_mean_m": float(h[sel].mean()), "tas_mps": tas, "thrust_n": thrust, "rho_kgm3": rho,
            "excess_power_mps": ps, "theta_deg": float(df["theta_deg"].to_numpy()[sel].mean()),
            "status": result.status}


#: how long after lift-off a climb measure may take (a climb to 700 ft at 300 ft/min, and more)
CLIMB_RUN_LIMIT_S = 240.0


def excess_power_between(df: pd.DataFrame, model: ModelParameters, mass_kg: float, v1_cas_mps: float,
                         v2_cas_mps: float, n: int = 9) -> float:
    """The mean specific excess power out of ground effect from ``v1`` to ``v2`` [m/s], of a document-form model.

    At n speeds evenly between the two, (T - D) v / W with the thrust the run's propeller gave at
    that airspeed (``climb_figure``) and the polar's drag at lift = weight, averaged: the mean a
    climb-out that gains speed at a steady rate sees.
    """
    values = []
    for v in np.linspace(v1_cas_mps, v2_cas_mps, n):
        figure = climb_figure(df, model, mass_kg, v)
        if figure is None or not figure["reached"]:
            return float("nan")
        values.append(figure["excess_power_mps"])
    return float(np.mean(values))
