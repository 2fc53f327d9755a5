"""The ground-roll methods of the reference document, each returning s_G [m] and t_LOF [s].

All integrate Eq. (4), s_G = m * int_0^{v_LOF - v_W} v_G / T_excess(v_G) dv_G, from
brake release (v_G = 0) to the ground speed at which the true airspeed reaches the
lift-off speed, with different simplifications:

=============  ======================================================================
eq15           estimate, Eq. (15): v_LOF = 1.2 v_S, no drag, no friction, no wind
eq5            Eq. (5): T, D, L constant at the mean airspeed of Eq. (7)
eq23           Eq. (23): D, L ~ v^2, T constant at v_av; extended to wind (see below)
euler          Table 3: explicit Euler, Eqs. (24)-(28), fixed step, interpolated end
ode            adaptive Runge-Kutta (scipy ``solve_ivp``), RK23 like the m-file's ode23
ode_reference  DOP853 at tight tolerance: the reference the others are compared with
eq4_quadrature Eq. (4) by adaptive quadrature (scipy ``quad``): an independent check
=============  ======================================================================

Every method checks first that the case can lift off: if the excess thrust of its
own force model reaches zero before v_LOF - v_W, it raises a ValueError that names
the speed, instead of returning a NaN or an endless integration.
"""
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any, NamedTuple, NoReturn, SupportsFloat, SupportsInt

import numpy as np
from numpy.typing import ArrayLike

from analytic import aero
from analytic._types import FloatArray, FloatOrArray
from analytic.case import Forces, Takeoff

if TYPE_CHECKING:
    import pandas as pd

#: Euler step of Table 3 when none is given [s]; the error it leaves against the
#: reference ODE is shown by ``tests/analytic/test_methods_numerical.py`` and the report.
EULER_DT_S = 0.05
#: Integration horizon [s]; the excess-thrust check makes hitting it a bug, not a case.
T_MAX_S = 3600.0
#: the size guard of the Euler integration: more steps than this to lift-off are refused unless the caller
#: gives ``max_steps=None`` (``harness hand --large``); Table 3 takes about 300 at its 0.05 s, and 10^6 steps
#: are the 0.05 s step cut by 3000 (seconds of numpy per case)
MAX_EULER_STEPS = 1_000_000
_CHECK_POINTS = 513
_CHECK_CHUNK = 64


class GroundRoll(NamedTuple):
    """Ground roll s_G [m] and time from brake release to lift-off t_LOF [s]."""

    s_m: FloatOrArray
    t_s: FloatOrArray


def _case_text(case: Takeoff, index: Iterable[SupportsInt]) -> str:
    return "" if case.shape == () else f" (case index {tuple(int(i) for i in index)})"


def _raise_no_lift_off(case: Takeoff, v_ground: FloatArray, excess: FloatArray, where: str) -> NoReturn:
    """Raise for the first case whose excess thrust is <= 0 somewhere below lift-off."""
    bad = excess <= 0.0
    first_case = np.argwhere(np.any(bad, axis=0))[0] if bad.ndim > 1 else ()
    column = (slice(None), *tuple(first_case))
    k = int(np.argmax(bad[column]))
    v_zero = float(np.broadcast_to(v_ground, excess.shape)[column][k])
    v_needed = float(np.broadcast_to(case.v_ground_lof_mps, case.shape)[tuple(first_case)])
    raise ValueError(
        f"{where}: the excess thrust reaches zero at v_G = {v_zero:.2f} m/s, before the lift-off "
        f"ground speed v_LOF - v_W = {v_needed:.2f} m/s{_case_text(case, first_case)}; "
        "this case never lifts off"
    )


def check_reaches_lift_off(case: Takeoff, where: str = "case") -> None:
    """Raise a ValueError unless T - D - F_f - m g sin(gamma) > 0 for all 0 <= v_G <= v_LOF - v_W.

    Sampled on a fine grid that includes both ends.
    """
    frac = np.linspace(0.0, 1.0, _CHECK_POINTS).reshape((-1,) + (1,) * len(case.shape))
    # a few speeds at a time: 513 speeds x a grid of 10 000 cases would hold 40 MB per force
    for first in range(0, _CHECK_POINTS, _CHECK_CHUNK):
        v_ground = frac[first:first + _CHECK_CHUNK] * case.v_ground_lof_mps
        excess = np.broadcast_to(case.forces(v_ground).excess_n,
                                 np.broadcast_shapes(v_ground.shape, (1, *case.shape)))
        if not np.all(np.isfinite(excess)):
            raise ValueError(f"{where}: the excess thrust is not a number somewhere below lift-off "
                             "(a NaN or infinite input)")
        if np.any(excess <= 0.0):
            v_all = frac * case.v_ground_lof_mps
            _raise_no_lift_off(case, v_all, np.broadcast_to(case.forces(v_all).excess_n,
                                                            np.broadcast_shapes(v_all.shape, (1, *case.shape))),
                               where)


def _mean_forces(case: Takeoff) -> Forces:
    """Forces at the mean airspeed of Eq. (7) (ground speed v_av - v_W)."""
    return case.forces(case.v_mean_air_mps - case.headwind_mps)


def _sweep(case: Takeoff, *arrays: ArrayLike) -> GroundRoll:
    """Results shaped like the sweep, also where a method ignores some of its inputs."""
    return GroundRoll(*(np.broadcast_to(a, case.shape)[()] * 1.0 for a in arrays))


def eq15(case: Takeoff) -> GroundRoll:
    """Estimate of Eq. (15): s_G = 1.44 (m/S) / (rho C_L,max (T / (m g))).

    Assumptions of its derivation (section 8): v_LOF = 1.2 v_S (Eq. 14), a level
    runway, no wind, thrust much larger than drag and friction. It therefore does not
    depend on mu, slope or wind; T is the mean thrust at the no-wind mean airspeed
    v_av = 0.707 v_LOF of Eq. (7), as in the document's example (T = 2100 N at
    v_av = 20.2 m/s). The document warns that it is too short and meant for trends
    only. Time: constant acceleration T/m to 1.2 v_S, t = 2 s_G / (1.2 v_S).
    """
    v_av = np.sqrt(0.5) * case.v_lof_tas_mps
    thrust = case.thrust(v_av, 0.0, case.rho_kgm3)
    if np.any(thrust <= 0.0):
        raise ValueError("eq15: the mean thrust at v_av is not positive")
    s = 1.44 * (case.mass_kg / case.wing_area_m2) / (case.rho_kgm3 * case.cl_max * thrust / case.weight_n)
    v_lof_est = 1.2 * aero.stall_speed_mps(case.mass_kg, case.wing_area_m2, case.rho_kgm3, case.cl_max, case.g_mps2)
    return _sweep(case, s, 2.0 * s / v_lof_est)


def eq5(case: Takeoff) -> GroundRoll:
    """First equation, Eq. (5): s_G = m (v_LOF - v_W)^2 / (2 T_excess), T, D, L at v_av (Eq. 7).

    With the excess thrust constant the acceleration is constant, so
    t_LOF = m (v_LOF - v_W) / T_excess. Wind enters as in the document: through the
    required ground speed and through v_av of Eq. (7).
    """
    excess = _mean_forces(case).excess_n
    if np.any(excess <= 0.0):
        raise ValueError(f"eq5: the excess thrust at the mean airspeed v_av is {np.min(excess):.1f} N <= 0; "
                         "this case never lifts off")
    v1 = case.v_ground_lof_mps
    return _sweep(case, 0.5 * case.mass_kg * v1 ** 2 / excess, case.mass_kg * v1 / excess)


def _log1p_ratio(y: ArrayLike) -> FloatArray:
    """-ln(1 - y) / y, continuous through y = 0 (value 1)."""
    y = np.asarray(y, dtype=float)
    small = np.abs(y) < 1e-8
    safe = np.where(small, 0.5, y)
    return np.where(small, 1.0 + 0.5 * y, -np.log1p(-safe) / safe)


def _atanh_ratio(y: ArrayLike) -> FloatArray:
    """artanh(sqrt(y)) / sqrt(y) for y > 0, arctan(sqrt(-y)) / sqrt(-y) for y < 0, 1 at y = 0."""
    y = np.asarray(y, dtype=float)
    small = np.abs(y) < 1e-8
    root = np.sqrt(np.abs(np.where(small, 1.0, y)))
    pos = np.arctanh(np.minimum(root, 1.0 - 1e-16)) / root
    neg = np.arctan(root) / root
    return np.where(small, 1.0 + y / 3.0, np.where(y > 0.0, pos, neg))


def eq23_coefficients(case: Takeoff) -> tuple[FloatOrArray, FloatOrArray]:
    """A [N] and B [kg/m] of T_excess = A - B v^2 under Eq. (23)'s assumptions.

    A = T(v_av) - mu m g cos(gamma) - m g sin(gamma),  B = rho/2 S (C_D - mu C_L);
    v is the airspeed. (Eqs. 16-20; T constant at v_av of Eq. 7.)
    """
    thrust = _mean_forces(case).thrust_n
    a = thrust - case.mu * case.weight_n * np.cos(case.slope_rad) - case.weight_n * np.sin(case.slope_rad)
    b = 0.5 * case.rho_kgm3 * case.wing_area_m2 * (case.drag_coefficient - case.mu * case.lift_coefficient)
    return a, b


def eq23(case: Takeoff) -> GroundRoll:
    """Second equation, Eq. (23), its closed-form time, and its extension to wind.

    With T_excess = A - B v^2 (``eq23_coefficients``), v = v_G + v_W:

    s_G = m int_{v_W}^{v_LOF} (u - v_W) / (A - B u^2) du
        = (m / A) [ (v_LOF^2 L(y_1) - v_W^2 L(y_0)) / 2 - v_W (v_LOF G(y_1) - v_W G(y_0)) ]
    t_LOF = m int_{v_W}^{v_LOF} du / (A - B u^2) = (m / A) (v_LOF G(y_1) - v_W G(y_0))

    with y = B u^2 / A, L(y) = -ln(1 - y) / y and G(y) = artanh(sqrt y) / sqrt y
    (arctan for B < 0). At v_W = 0 the distance is exactly Eq. (23),
    s_G = (m/S) / (rho (C_D - mu C_L)) ln(1 / (1 - B v_LOF^2 / A)), and the time is
    t_LOF = m / sqrt(A B) artanh(v_LOF sqrt(B / A)). The wind term is this project's
    extension; the document's Eq. (23) assumes v_W = 0. (The document also writes
    T/(m g) - mu - sin(gamma); the cos(gamma) on mu is kept here, see ``Takeoff``.)
    """
    a, b = eq23_coefficients(case)
    if np.any(a <= 0.0):
        raise ValueError(f"eq23: thrust at v_av does not overcome friction and slope (A = {np.min(a):.1f} N); "
                         "this case never lifts off")
    v_lof, v_w = case.v_lof_tas_mps, case.headwind_mps
    y1, y0 = b * v_lof ** 2 / a, b * v_w ** 2 / a
    if np.any(y1 >= 1.0):
        v_zero = np.sqrt(np.min(np.where(b > 0, a / np.where(b > 0, b, 1.0), np.inf)))
        raise ValueError(
            f"eq23: the log argument of Eq. (23) is not positive: under its assumptions the excess thrust "
            f"reaches zero at an airspeed of {v_zero:.2f} m/s, below v_LOF = {np.min(v_lof):.2f} m/s; "
            "this case never lifts off"
        )
    m = case.mass_kg
    s = m / a * (0.5 * (v_lof ** 2 * _log1p_ratio(y1) - v_w ** 2 * _log1p_ratio(y0))
                 - v_w * (v_lof * _atanh_ratio(y1) - v_w * _atanh_ratio(y0)))
    t = m / a * (v_lof * _atanh_ratio(y1) - v_w * _atanh_ratio(y0))
    return _sweep(case, s, t)


def _euler_loop(case: Takeoff, dt_s: float, record: bool,
                max_steps: int | None = MAX_EULER_STEPS) -> tuple[FloatArray, FloatArray, list[tuple[float, ...]]]:
    """Table 3 for all cases of a sweep at once; returns (s, t, rows of the first case if record).

    ``max_steps``: refused before the loop where Eq. (5)'s time to lift-off takes more steps of ``dt_s``, and in
    it once the loop has taken that many (Eq. (5) does not hold where its mean excess thrust is not positive);
    None: no limit."""
    check_reaches_lift_off(case, "euler")
    if max_steps is not None:
        try:
            t_est = float(np.max(eq5(case).t_s))
        except ValueError:
            t_est = 0.0
        if t_est / dt_s > max_steps:
            raise ValueError(f"euler_dt_s: {dt_s:g} s takes about {t_est / dt_s:.3g} steps to lift-off (Eq. (5): "
                             f"{t_est:.1f} s), more than {max_steps:d}; give a larger step (or --large)")
    shape = case.shape
    v1 = np.broadcast_to(case.v_ground_lof_mps, shape)
    t = np.zeros(shape)
    v = np.zeros(shape)
    s = np.zeros(shape)
    s_out = np.full(shape, np.nan)
    t_out = np.full(shape, np.nan)
    active = np.ones(shape, dtype=bool)
    rows: list[tuple[float, ...]] = []
    n = 0
    while np.any(active):
        if n * dt_s > T_MAX_S:
            raise ValueError(f"euler: no lift-off within {T_MAX_S:.0f} s")
        if max_steps is not None and n > max_steps:
            raise ValueError(f"euler_dt_s: {dt_s:g} s has taken {max_steps:d} steps without lift-off; give a larger "
                             "step (or --large)")
        f = case.forces(v)
        accel = np.broadcast_to(f.excess_n / case.mass_kg, shape)       # Eq. (26)
        if record:
            rows.append((n, float(t), float(v), float(f.thrust_n), float(f.drag_n),
                         float(f.friction_n), float(accel), float(s)))
        v_next = v + dt_s * accel                                        # Eq. (25)
        s_next = s + dt_s * v                                            # Eq. (28)
        crossed = active & (v_next >= v1)
        # linear interpolation between the last two rows (Table 3, "evtl. interpolieren")
        frac = np.where(crossed, (v1 - v) / np.where(crossed, v_next - v, 1.0), 0.0)
        s_out = np.where(crossed, s + frac * (s_next - s), s_out)
        t_out = np.where(crossed, t + frac * dt_s, t_out)
        active &= ~crossed
        t, v, s = t + dt_s, v_next, s_next
        n += 1
    if record:
        rows.append((n, float(t), float(v), np.nan, np.nan, np.nan, np.nan, float(s)))
    return s_out, t_out, rows


def euler(case: Takeoff, dt_s: float = EULER_DT_S, max_steps: int | None = MAX_EULER_STEPS) -> GroundRoll:
    """Explicit Euler of Table 3, Eqs. (24)-(28), with fixed step ``dt_s`` [s].

    v_{n+1} = v_n + dt f_n, s_{n+1} = s_n + dt v_n, f_n from Eq. (26); the run ends
    at the first row with v_G,n >= v_LOF - v_W and s_G, t_LOF are interpolated
    linearly between that row and the one before. First-order accurate in dt. ``max_steps``: the size guard
    (``MAX_EULER_STEPS``; None for none).
    """
    dt = float(np.asarray(dt_s))
    if not np.isfinite(dt) or dt <= 0.0:
        raise ValueError(f"euler_dt_s: must be > 0, got {dt_s!r}")
    s, t, _ = _euler_loop(case, dt, record=False, max_steps=max_steps)
    return GroundRoll(s[()], t[()])


def euler_table(case: Takeoff, dt_s: float = EULER_DT_S) -> "pd.DataFrame":
    """Table 3 as a DataFrame: columns n, t_n, v_G,n, T_n, D_n, F_f,n, f_n, s_n (SI).

    The last row is the document's "Ende" row: the first v_G,n >= v_LOF - v_W, its
    force columns empty (NaN) as in Table 3. ``df.attrs`` carries units and the
    interpolated s_G and t_LOF. One case only.
    """
    import pandas as pd  # a table constructor, not I/O; kept local so the numerics import fast

    if case.shape != ():
        raise ValueError("euler_table: give a single case, not a sweep")
    dt = float(dt_s)
    if not np.isfinite(dt) or dt <= 0.0:
        raise ValueError(f"euler_dt_s: must be > 0, got {dt_s!r}")
    s, t, rows = _euler_loop(case, dt, record=True)
    df = pd.DataFrame(rows, columns=["n", "t_n", "v_G,n", "T_n", "D_n", "F_f,n", "f_n", "s_n"])
    df.attrs.update(units={"t_n": "s", "v_G,n": "m/s", "T_n": "N", "D_n": "N", "F_f,n": "N",
                           "f_n": "m/s^2", "s_n": "m"},
                    dt_s=dt, s_G_m=float(s), t_LOF_s=float(t))
    return df


def integrate_to_speed(acceleration: Callable[[float], FloatOrArray], v_ground_end_mps: SupportsFloat,
                       method: str = "DOP853", rtol: float = 1e-11, atol: float = 1e-9,
                       dense: bool = False) -> tuple[float, float, Any]:
    """Integrate dv_G/dt = a(v_G), ds/dt = v_G from rest until v_G reaches ``v_ground_end_mps``.

    Eqs. (24) and (27) with a terminal event. ``acceleration`` is any callable of the
    ground speed [m/s^2]; the methods pass the case's force model, the harness passes
    forces recorded in JSBSim. Returns (s [m], t [s], scipy solution).
    """
    v1 = float(v_ground_end_mps)

    def rhs(_t: float, y: FloatArray) -> list[FloatOrArray]:
        v = float(y[0])
        return [acceleration(v), v]

    def lift_off(_t: float, y: FloatArray) -> float:
        return y[0] - v1
    lift_off.terminal = True      # type: ignore[attr-defined]  # the event attributes solve_ivp reads
    lift_off.direction = 1.0      # type: ignore[attr-defined]

    # imported here: scipy.integrate costs 0.45 s a process, and most processes that import the hand methods
    # (every JSBSim worker, a command that only flies) never integrate one
    from scipy.integrate import solve_ivp
    sol = solve_ivp(rhs, (0.0, T_MAX_S), [0.0, 0.0], method=method, rtol=rtol, atol=atol,
                    events=lift_off, dense_output=dense)
    if sol.status != 1 or len(sol.t_events[0]) == 0:
        raise ValueError(f"ode: no lift-off within {T_MAX_S:.0f} s ({sol.message})")
    return float(sol.y_events[0][0][1]), float(sol.t_events[0][0]), sol


def _log1p_over_x(x: FloatArray) -> FloatArray:
    """log(1 + x) / x, and its series where x is too small for the quotient."""
    small = np.abs(x) < 1e-4
    safe = np.where(small, 1.0, x)
    return np.where(small, 1.0 - x / 2.0 + x * x / 3.0 - x ** 3 / 4.0, np.log1p(safe) / safe)


def _one_minus_log1p_over_x_over_x(x: FloatArray) -> FloatArray:
    """(1 - log(1 + x) / x) / x, and its series where x is small (the quotient cancels)."""
    small = np.abs(x) < 1e-3
    safe = np.where(small, 1.0, x)
    return np.where(small, 0.5 - x / 3.0 + x * x / 4.0 - x ** 3 / 5.0 + x ** 4 / 6.0,
                    (1.0 - np.log1p(safe) / safe) / safe)


def integrate_table_to_speed(v_ground_mps: ArrayLike, acceleration_mps2: ArrayLike,
                             v_ground_end_mps: SupportsFloat) -> tuple[float, float]:
    """Eq. (4) for an acceleration tabulated over the ground speed: (s [m], t [s]) from rest to ``v_ground_end_mps``.

    The table is linear between its knots and held beyond its ends (``np.interp``), as the
    harness tabulates forces JSBSim recorded. Written in the ground speed, t = int dv_G / a and
    s = int v_G dv_G / a (Eq. 4 divided by m). On a panel [v0, v0 + dv] where a runs linearly
    from a0 to a1 = a0 (1 + x), both have closed forms: t = (dv / a0) log(1 + x) / x and
    s = v0 t + (dv^2 / a0) (1 - log(1 + x) / x) / x (series for small x). The same integral as
    ``integrate_to_speed`` gives for ``lambda v: np.interp(v, v_ground_mps, acceleration_mps2)``
    by another route (the tests hold the two together), in one numpy pass instead of
    thousands of scalar steps.
    """
    v = np.asarray(v_ground_mps, dtype=float)
    a = np.asarray(acceleration_mps2, dtype=float)
    v1 = float(v_ground_end_mps)
    if v.ndim != 1 or v.shape != a.shape or len(v) < 1:
        raise ValueError("integrate_table_to_speed: give the speeds and accelerations as two 1-D arrays of one length")
    if np.any(np.diff(v) <= 0.0):
        raise ValueError("integrate_table_to_speed: the table's speeds must rise strictly")
    if not (np.isfinite(v1) and v1 > 0.0):
        raise ValueError(f"integrate_table_to_speed: the end speed must be > 0 m/s, got {v_ground_end_mps!r}")
    inside = (v > 0.0) & (v < v1)
    edges = np.concatenate([[0.0], v[inside], [v1]])
    at_edges = np.interp(edges, v, a)
    if not np.all(np.isfinite(at_edges)):
        raise ValueError("integrate_table_to_speed: the tabulated acceleration is not a number below the end speed")
    if np.any(at_edges <= 0.0):
        k = int(np.argmax(at_edges <= 0.0))
        raise ValueError(f"the tabulated acceleration reaches zero at v_G = {edges[k]:.2f} m/s, before "
                         f"v_G = {v1:.2f} m/s: the roll never gets there")
    v0, dv, a0 = edges[:-1], np.diff(edges), at_edges[:-1]
    x = at_edges[1:] / a0 - 1.0
    t = dv / a0 * _log1p_over_x(x)
    s = v0 * t + dv * dv / a0 * _one_minus_log1p_over_x_over_x(x)
    return float(np.sum(s)), float(np.sum(t))


def _ode_one(case: Takeoff, method: str, rtol: float, atol: float, dense: bool) -> tuple[float, float, Any]:
    return integrate_to_speed(lambda v: case.forces(v).excess_n / case.mass_kg,   # Eq. (24)
                              case.v_ground_lof_mps, method, rtol, atol, dense)


def ode(case: Takeoff, method: str = "RK23", rtol: float = 1e-5, atol: float = 1e-6) -> GroundRoll:
    """Adaptive integration of Eqs. (24), (27) with a terminal event at v_G = v_LOF - v_W.

    The default is ``RK23`` (Bogacki-Shampine 3(2), the method of MATLAB's ode23)
    with rtol 1e-5: at ode23's default rtol 1e-3 the distance of the built-in case is
    0.25 % short of the converged value (304.9 m against 305.7 m); 1e-5 keeps RK23
    within 0.1 % of it across the property-test ranges, long rolls included. Returns arrays
    shaped like the sweep; cases are integrated one by one.
    """
    check_reaches_lift_off(case, "ode")
    s = np.empty(case.shape)
    t = np.empty(case.shape)
    for index, one in case.cases():
        s[index], t[index], _ = _ode_one(one, method, rtol, atol, dense=False)
    return GroundRoll(s[()], t[()])


def ode_reference(case: Takeoff) -> GroundRoll:
    """The converged solution: DOP853 (8th order) at rtol 1e-11, atol 1e-9."""
    return ode(case, method="DOP853", rtol=1e-11, atol=1e-9)


def ode_time_history(case: Takeoff, n_points: int = 200, method: str = "DOP853", rtol: float = 1e-11,
                     atol: float = 1e-9) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Time history (t [s], v_G [m/s], s [m]) of a single case to lift-off, for plots."""
    if case.shape != ():
        raise ValueError("ode_time_history: give a single case, not a sweep")
    check_reaches_lift_off(case, "ode")
    _, t_lof, sol = _ode_one(case, method, rtol, atol, dense=True)
    t = np.linspace(0.0, t_lof, n_points)
    v, s = sol.sol(t)
    return t, v, s


def eq4_quadrature(case: Takeoff) -> GroundRoll:
    """Eq. (4) by adaptive quadrature in v_G: s = m int v_G / T_excess dv_G, t = m int dv_G / T_excess.

    Uses the full force model of the case (the same as ``ode``), but a different
    numerical route, so the two check each other.
    """
    from scipy.integrate import quad  # loaded where it is used, as solve_ivp is
    check_reaches_lift_off(case, "eq4_quadrature")
    s = np.empty(case.shape)
    t = np.empty(case.shape)
    for index, one in case.cases():
        v1 = float(one.v_ground_lof_mps)
        def excess(v: float, c: Takeoff = one) -> float:
            return float(c.forces(v).excess_n)
        s[index] = one.mass_kg * quad(lambda v: v / excess(v), 0.0, v1, epsabs=0, epsrel=1e-12, limit=200)[0]
        t[index] = one.mass_kg * quad(lambda v: 1.0 / excess(v), 0.0, v1, epsabs=0, epsrel=1e-12, limit=200)[0]
    return GroundRoll(s[()], t[()])
