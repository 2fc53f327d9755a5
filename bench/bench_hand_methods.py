"""Time per case of the hand methods (printed, not asserted: this machine is shared and noisy).

Eq. (5), Eq. (23) and Euler run over 100 000 broadcast cases in one call; the scalar ODEs
integrate case by case. Then the ODEs of a what-if grid (``analytic.sweep``): 2000 cases, each
with its own 400-knot thrust table as a JSBSim run gives it, integrated all at once, against
the scalar ODEs on the first 40 of them (goal: at most 0.2 ms per case with the same answers
to 1e-6). Ratios are taken within this one run. ``--record``: the grid ODEs' figures into the
benchmarks' history (``bench/history.py``).
"""
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from history import record

import analytic
from analytic.inputs import build_case
from analytic.sweep import ode23_many, ode_reference_many, stack_cases
from analytic.thrust import TabulatedThrust

N_VECTOR = 100_000
N_ODE = 200
N_GRID = 10_000
N_SCALAR = 40
KNOTS = 400


def per_case(fn, case, n, repeat=3):
    best = min(_timed(fn, case) for _ in range(repeat))
    return best / n


def _timed(fn, case):
    start = time.perf_counter()
    fn(case)
    return time.perf_counter() - start


def main(argv=()):
    rng = np.random.default_rng(1)
    sweep = build_case(mass_kg=rng.uniform(850, 1100, N_VECTOR), headwind_mps=rng.uniform(-3, 6, N_VECTOR),
                       oat_c=rng.uniform(-10, 35, N_VECTOR)).case
    small = build_case(mass_kg=rng.uniform(850, 1100, N_ODE)).case
    rows = [
        ("eq5, 100 000 cases in one call", per_case(analytic.eq5, sweep, N_VECTOR)),
        ("eq23, 100 000 cases in one call", per_case(analytic.eq23, sweep, N_VECTOR)),
        ("euler dt 0.05 s, 100 000 cases", per_case(analytic.euler, sweep, N_VECTOR, repeat=1)),
        (f"ode RK23, {N_ODE} cases one by one", per_case(analytic.ode, small, N_ODE, repeat=1)),
        (f"ode DOP853 reference, {N_ODE} cases", per_case(analytic.ode_reference, small, N_ODE, repeat=1)),
    ]
    base = rows[1][1]
    print(f"{'method':<38}{'time per case':>16}{'x eq23':>10}")
    for name, t in rows:
        print(f"{name:<38}{t * 1e6:>13.3f} us{t / base:>10.0f}")
    figures = [(f"{name}, per case", f"{t * 1e6:.3f}", "us", "") for name, t in rows]
    figures += grid_odes(rng)
    if "--record" in argv:
        record("bench_hand_methods", figures)


def _tabulated(case):
    v = np.linspace(case.headwind_mps, case.v_lof_tas_mps + 3.0, KNOTS)
    return replace(case, thrust=TabulatedThrust(v, case.thrust(v - case.headwind_mps, case.headwind_mps,
                                                                 case.rho_kgm3)))


def grid_odes(rng):
    cases = [_tabulated(build_case(mass_kg=m, headwind_mps=w, oat_c=t).case)
             for m, w, t in zip(rng.uniform(850, 1100, N_GRID), rng.uniform(-3, 6, N_GRID),
                                rng.uniform(-10, 35, N_GRID), strict=True)]
    sweep = stack_cases(cases)
    print(f"\nwhat-if grid: {N_GRID} cases with {KNOTS}-knot thrust tables")
    print(f"{'method':<38}{'all at once':>14}{'one by one':>14}{'ratio':>8}{'max rel diff':>14}")
    figures = []
    for name, many, one in (("ode23 (RK23)", ode23_many, analytic.ode),
                            ("ode reference", ode_reference_many, analytic.ode_reference)):
        start = time.perf_counter()
        got = many(sweep)
        t_many = (time.perf_counter() - start) / N_GRID
        start = time.perf_counter()
        want = [one(c) for c in cases[:N_SCALAR]]
        t_one = (time.perf_counter() - start) / N_SCALAR
        diff = max(np.max(np.abs(got.s_m[:N_SCALAR] / [w.s_m for w in want] - 1.0)),
                   np.max(np.abs(got.t_s[:N_SCALAR] / [w.t_s for w in want] - 1.0)))
        print(f"{name:<38}{t_many * 1e3:>11.3f} ms{t_one * 1e3:>11.3f} ms{t_one / t_many:>8.0f}{diff:>14.1e}")
        figures += [(f"grid {name}, {N_GRID} cases with {KNOTS}-knot tables, per case", f"{t_many * 1e3:.3f}", "ms",
                     "<= 0.2 ms"),
                    (f"grid {name} against the scalar one, largest relative difference", f"{diff:.1e}", "", "1e-6")]
    print("goal: at most 0.2 ms per case all at once, the same answers to 1e-6")
    return figures


if __name__ == "__main__":
    main(sys.argv[1:])
