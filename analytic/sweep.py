"""The hand methods for a whole grid of take-offs at once.

A what-if grid gives hundreds or thousands of independent cases. Eqs. (5), (15), (23) and
the Euler loop of Table 3 broadcast over a sweep already; the two ODE integrations of
``analytic.methods`` go case by case through scipy's ``solve_ivp``, which integrates one
system with one step size. Here both are integrated for every case at once:

``ode23_many``
    Bogacki-Shampine 3(2) with a step size, an error control and a lift-off event per case:
    the algorithm of scipy's ``RK23`` (Hairer, Norsett & Wanner, *Solving ODEs I*, II.4 for
    the first step; Bogacki & Shampine 1989 for the pair and its cubic dense output) in
    numpy, so each case takes the steps that ``ode`` takes for it alone; the tests hold the
    two to 1e-9.
``ode_reference_many``
    The converged solution of Eqs. (24), (27). Written in the ground speed instead of time,
    the autonomous Eq. (24) is Eq. (4): t = m int dv_G / T_exc, s = m int v_G dv_G / T_exc.
    Integrated by 5-point Gauss-Legendre between the speeds where the forces are not smooth
    (each thrust table's knots, the m-file propeller's efficiency clamp) and on a uniform
    subdivision, it is the answer of ``ode_reference`` (DOP853 at rtol 1e-11) to 1e-9 in the
    tests, at a fraction of its cost.

``stack_cases`` turns a list of single cases into one sweep; ``run_many`` runs every method
of ``METHODS`` on it and keeps each case's own failure, as ``compare`` does one by one.
"""
from collections.abc import Callable, Iterable, Sequence
from dataclasses import fields, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from analytic import registry
from analytic._types import FloatArray, FloatOrArray
from analytic.case import Takeoff
from analytic.methods import EULER_DT_S, T_MAX_S, GroundRoll, check_reaches_lift_off
from analytic.thrust import TabulatedThrust, TabulatedThrusts, ThrustModel

_NUMERIC_FIELDS = tuple(f.name for f in fields(Takeoff) if f.name not in ("thrust", "ground_effect"))
_GAUSS_3 = np.polynomial.legendre.leggauss(3)
_GAUSS_5 = np.polynomial.legendre.leggauss(5)
_UNIFORM_PANELS = 48
_PIECES_PER_PASS = 16


def _stack_thrust(models: list[ThrustModel]) -> ThrustModel:
    first = models[0]
    if all(isinstance(m, TabulatedThrust) for m in models):
        return TabulatedThrusts(models)   # type: ignore[arg-type]  # all TabulatedThrust: checked just above
    if any(type(m) is not type(first) for m in models):
        raise ValueError("stack_cases: every case needs the same kind of thrust model")
    values: dict[str, Any] = {}
    for f in fields(first):
        column = [getattr(m, f.name) for m in models]
        if f.name in first._per_case:
            values[f.name] = column[0] if all(c == column[0] for c in column) else np.array(column)
        elif any(c != column[0] for c in column):
            raise ValueError(f"stack_cases: the thrust models differ in {f.name}")
    return replace(first, **values)


def stack_cases(cases: Iterable[Takeoff]) -> Takeoff:
    """One ``Takeoff`` of shape (N,) from N single cases (a field equal in all stays a scalar)."""
    cases = list(cases)
    if not cases or any(c.shape != () for c in cases):
        raise ValueError("stack_cases: give one or more single cases")
    values: dict[str, Any] = {}
    for name in _NUMERIC_FIELDS:
        column = np.array([getattr(c, name) for c in cases])
        values[name] = float(column[0]) if np.all(column == column[0]) else column
    if len(cases) == 1:
        values = {k: np.atleast_1d(v) for k, v in values.items()}
    laws = {c.ground_effect for c in cases}
    if len(laws) != 1:
        raise ValueError(f"stack_cases: the cases have different ground-effect laws ({', '.join(sorted(laws))}); "
                         "stack each law apart")
    return Takeoff(thrust=_stack_thrust([c.thrust for c in cases]), ground_effect=laws.pop(), **values)


def _acceleration(case: Takeoff, shape: tuple[int, ...]) -> Callable[[FloatOrArray], FloatArray]:
    m = np.broadcast_to(case.mass_kg, shape)
    return lambda v: np.broadcast_to(case.forces(v).excess_n, np.shape(v)) / m   # Eq. (24)


def _rms(a: FloatOrArray, b: FloatOrArray) -> FloatOrArray:
    return np.sqrt(0.5 * (a * a + b * b))


# Bogacki-Shampine 3(2): nodes, stages, weights, error weights and the cubic dense output
_A21, _A32 = 0.5, 0.75
_B = (2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0)
_E = (5.0 / 72.0, -1.0 / 12.0, -1.0 / 9.0, 1.0 / 8.0)
_P = ((1.0, -4.0 / 3.0, 5.0 / 9.0), (0.0, 1.0, -2.0 / 3.0), (0.0, 4.0 / 3.0, -8.0 / 9.0), (0.0, -1.0, 1.0))
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0


def _dense(y_old: FloatArray, h: FloatArray, k: Sequence[tuple[FloatArray, FloatArray]], x: FloatArray,
           component: int) -> FloatArray:
    """y(t_old + x h) of the cubic interpolant of one step; component 0 is v_G, 1 is s."""
    q = [sum(_P[i][j] * k[i][component] for i in range(4)) for j in range(3)]
    return y_old + h * x * (q[0] + x * (q[1] + x * q[2]))


def ode23_many(case: Takeoff, rtol: float = 1e-5, atol: float = 1e-6) -> GroundRoll:
    """``methods.ode`` (RK23, rtol 1e-5) for every case of a sweep at once: s_G [m], t_LOF [s].

    Each case keeps its own step size, accepts or rejects its own steps, and ends at its own
    lift-off event, located on the step's cubic interpolant to machine precision, as scipy's
    event search does.
    """
    check_reaches_lift_off(case, "ode")
    shape = case.shape
    accel = _acceleration(case, shape)
    v1 = np.broadcast_to(case.v_ground_lof_mps, shape)
    t, v, s = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    a = accel(v)
    # first step (Hairer et al. II.4): y0 = 0, so h0 = 1e-6 and only the derivatives count
    h0 = 1e-6
    d1 = _rms(a / atol, 0.0)
    v_probe = h0 * a
    d2 = _rms((accel(v_probe) - a) / atol, v_probe / atol) / h0
    big = np.maximum(d1, d2)
    h1 = np.where(big <= 1e-15, max(1e-6, h0 * 1e-3), (0.01 / np.where(big > 0, big, 1.0)) ** (1.0 / 3.0))
    h_abs = np.minimum(np.minimum(100.0 * h0, h1), T_MAX_S)
    rejected = np.zeros(shape, dtype=bool)
    active = np.ones(shape, dtype=bool)
    s_out, t_out = np.full(shape, np.nan), np.full(shape, np.nan)
    while np.any(active):
        if np.any(active & (t >= T_MAX_S)):
            raise ValueError(f"ode: no lift-off within {T_MAX_S:.0f} s")
        min_step = 10.0 * np.abs(np.nextafter(t, np.inf) - t)
        h = np.where(active, np.maximum(h_abs, min_step), 0.0)
        h = np.minimum(t + h, T_MAX_S) - t
        # stages: f = (a(v), v); s never feeds back
        k1 = (a, v)
        v2 = v + h * _A21 * k1[0]
        k2 = (accel(v2), v2)
        v3 = v + h * _A32 * k2[0]
        k3 = (accel(v3), v3)
        v_new = v + h * (_B[0] * k1[0] + _B[1] * k2[0] + _B[2] * k3[0])
        s_new = s + h * (_B[0] * k1[1] + _B[1] * k2[1] + _B[2] * k3[1])
        a_new = accel(v_new)
        k = (k1, k2, k3, (a_new, v_new))
        err_v = h * sum(e * ki[0] for e, ki in zip(_E, k, strict=True))
        err_s = h * sum(e * ki[1] for e, ki in zip(_E, k, strict=True))
        scale_v = atol + np.maximum(np.abs(v), np.abs(v_new)) * rtol
        scale_s = atol + np.maximum(np.abs(s), np.abs(s_new)) * rtol
        norm = _rms(err_v / scale_v, err_s / scale_s)
        if np.any(active & ~np.isfinite(norm)):
            raise ValueError("ode: the integration gave a non-finite error estimate (a force is not a number)")
        if np.any(active & (h_abs < min_step) & (norm >= 1.0)):
            raise ValueError("ode: the step size fell below the smallest step; the case is too stiff to integrate")
        accept = active & (norm < 1.0)
        factor = _SAFETY * np.where(norm > 0.0, norm, 1.0) ** (-1.0 / 3.0)
        grow = np.where(norm == 0.0, _MAX_FACTOR, np.minimum(_MAX_FACTOR, factor))
        shrink = np.maximum(_MIN_FACTOR, factor)
        grow = np.where(rejected, np.minimum(1.0, grow), grow)
        h_abs = np.where(accept, h * grow, np.where(active, h * shrink, h_abs))
        rejected = np.where(accept, False, active | rejected)
        # the lift-off event: v_G - v1 changes sign upwards within an accepted step
        cross = accept & (v - v1 <= 0.0) & (v_new - v1 >= 0.0)
        if np.any(cross):
            # bisection on x in [0, 1] of the crossing cases only: 2^-60 of a step
            vc, hc, v1c = v[cross], h[cross], v1[cross]
            kc = tuple((ki[0][cross], ki[1][cross]) for ki in k)
            lo, hi = np.zeros(vc.shape), np.ones(vc.shape)
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                below = _dense(vc, hc, kc, mid, 0) < v1c
                lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
            x = 0.5 * (lo + hi)
            t_out[cross] = t[cross] + x * hc
            s_out[cross] = _dense(s[cross], hc, kc, x, 1)
            active &= ~cross
        t = np.where(accept, t + h, t)
        v = np.where(accept, v_new, v)
        s = np.where(accept, s_new, s)
        a = np.where(accept, a_new, a)
    return GroundRoll(s_out[()], t_out[()])


def ode_reference_many(case: Takeoff) -> GroundRoll:
    """Eq. (4) to convergence for every case of a sweep at once: s_G [m], t_LOF [s].

    The ground-speed interval [0, v_LOF - v_W] of each case is cut at the ground speeds of the
    thrust model's breakpoints and, where those are fewer than ``_UNIFORM_PANELS``, on a uniform
    subdivision too; Gauss-Legendre (3 points between dense breakpoints, 5 otherwise)
    integrates t = m int dv_G / T_exc and s = m int v_G dv_G / T_exc on each piece, where the
    integrands are smooth.
    """
    check_reaches_lift_off(case, "ode")
    shape = case.shape
    v1 = np.broadcast_to(case.v_ground_lof_mps, shape)[..., None]
    kinks = np.asarray(case.thrust.breakpoints_mps())
    kinks = np.clip(np.broadcast_to(kinks, shape + kinks.shape[-1:]) - np.asarray(case.headwind_mps)[..., None],
                    0.0, v1)
    ends = [np.zeros(v1.shape), v1]
    linear = getattr(case.thrust, "linear_between_breakpoints", False)
    if linear and kinks.shape[-1] >= _UNIFORM_PANELS:
        # a JSBSim thrust table: its knots are sorted and dense, and thrust is linear between them
        edges = np.concatenate([ends[0], kinks, ends[1]], axis=-1)
        gauss_x, gauss_w = _GAUSS_3
    else:
        linear = False
        uniform = v1 * np.linspace(0.0, 1.0, _UNIFORM_PANELS + 1)
        edges = np.sort(np.concatenate([uniform, kinks], axis=-1), axis=-1)
        gauss_x, gauss_w = _GAUSS_5
    # pieces on the leading axis, cases last, so the case's fields broadcast
    edges = np.moveaxis(edges, -1, 0)
    thrust_edges = case.thrust(edges, case.headwind_mps, case.rho_kgm3) if linear else None
    frac = (0.5 * (gauss_x + 1.0)).reshape((-1,) + (1,) * len(shape))
    gauss_w = gauss_w.reshape(frac.shape)
    t, s = np.zeros(shape), np.zeros(shape)
    for first in range(0, edges.shape[0] - 1, _PIECES_PER_PASS):   # arrays that stay in the cache
        last = min(first + _PIECES_PER_PASS, edges.shape[0] - 1)
        piece, after = slice(first, last), slice(first + 1, last + 1)
        lo, width = edges[piece][:, None], (edges[after] - edges[piece])[:, None]
        nodes = lo + width * frac
        thrust = None
        if linear:
            # thrust_edges is the array of thrusts at the edges wherever linear (not None, not a float)
            t_lo = thrust_edges[piece][:, None]  # type: ignore[index]
            thrust = t_lo + (thrust_edges[after][:, None] - t_lo) * frac  # type: ignore[index]
        per_accel = 0.5 * width * gauss_w * case.mass_kg / case.forces(nodes, thrust_n=thrust).excess_n
        t += np.sum(per_accel, axis=(0, 1))
        s += np.sum(per_accel * nodes, axis=(0, 1))
    return GroundRoll(s[()], t[()])


#: the document's ODEs, each integrating a whole sweep at once in place of its scalar twin
SWEEP_TWINS: dict[str, Callable[[Takeoff], GroundRoll]] = {"ode23": ode23_many, "ode": ode_reference_many}


def run_many(case: Takeoff,
             euler_dt_s: float = EULER_DT_S) -> dict[str, tuple[FloatArray, FloatArray, NDArray[np.object_]]]:
    """Every registered method on a sweep: {name: (s [m], t [s], error per case or "")}, arrays shaped like it.

    A method that cannot lift off in some case raises for the whole sweep (an added method: that does not
    broadcast, or fails in some case); then it runs case by case, so that one case's failure is that case's,
    as in ``compare``. An added method's failures are counted for the command's one line
    (``registry.take_failures``).
    """
    shape = case.shape
    out: dict[str, tuple[FloatArray, FloatArray, NDArray[np.object_]]] = {}
    for name in registry.registry_ids():
        twin = SWEEP_TWINS.get(name)

        def call(c: Takeoff, name: str = name, twin: Callable[[Takeoff], GroundRoll] | None = twin) -> GroundRoll:
            return twin(c) if twin is not None else registry.call(name, c, euler_dt_s=euler_dt_s)
        s, t = np.full(shape, np.nan), np.full(shape, np.nan)
        errors = np.full(shape, "", dtype=object)
        try:
            r = call(case)
            s[...], t[...] = r.s_m, r.t_s
        except ValueError:
            for index, one in case.cases():
                try:
                    r = call(one)
                    s[index], t[index] = r.s_m, r.t_s
                except ValueError as exc:
                    errors[index] = str(exc)
        failed = [e for e in errors.reshape(-1) if e.startswith(registry.FAILED)]
        if failed:
            registry.note_failures(name, len(failed), errors.size, failed[0])
        out[name] = (s, t, errors)
    return out
