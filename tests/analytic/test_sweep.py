"""The hand methods over a whole grid at once (``analytic.sweep``) against the scalar ones.

Sources: the scalar methods themselves (``analytic.methods.ode``, scipy's RK23, and
``ode_reference``, DOP853 at rtol 1e-11), numpy's ``interp`` for each table, and
the scalar methods on ``harness.reconcile.cases``' cases for what a grid row must say about a
flown case. The bounds: docs/accuracy.md (the vectorised RK23 to 1e-9, the reference ODE to 1e-6).
"""
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analytic import build_case, eq5, eq15, eq23, euler, ode, ode_reference
from analytic.sweep import ode23_many, ode_reference_many, run_many, stack_cases
from analytic.thrust import ConstantThrust, TabulatedThrust, TabulatedThrusts

# the document's aircraft over the what-if ranges of its section 8 (mass, wind, surface,
# slope, pressure altitude, temperature), every one able to lift off
GRID = [dict(mass_kg=m, headwind_mps=w, surface=sfc, slope_deg=g, pressure_altitude_m=h, oat_c=t)
        for m in (850.0, 1043.0) for w in (-2.0, 0.0, 6.0) for sfc in ("concrete", "grass")
        for g in (-1.0, 1.0) for h, t in ((0.0, 15.0), (900.0, 35.0))]


def _tabulated(case, scale):
    """A thrust table over airspeed, kinked at every knot, from the m-file propeller scaled."""
    v = np.linspace(case.headwind_mps, case.v_lof_tas_mps + 3.0, 40)
    return TabulatedThrust(v, scale * case.thrust(v - case.headwind_mps, case.headwind_mps, case.rho_kgm3))


@pytest.fixture(scope="module")
def cases():
    return [build_case(**keys).case for keys in GRID]


@pytest.fixture(scope="module")
def tabulated_cases(cases):
    return [replace(c, thrust=_tabulated(c, 0.9 + 0.01 * i)) for i, c in enumerate(cases)]


def test_ode23_many_takes_the_steps_of_scipy_rk23(cases, tabulated_cases):
    # same algorithm, same steps, same event: the scalar RK23 of each case to 1e-9 (not to
    # RK23's 1e-5 tolerance, which two different step sequences would differ by)
    for group in (cases, tabulated_cases):
        many = ode23_many(stack_cases(group))
        one = [ode(c) for c in group]
        np.testing.assert_allclose(many.s_m, [r.s_m for r in one], rtol=1e-9)
        np.testing.assert_allclose(many.t_s, [r.t_s for r in one], rtol=1e-9)


def test_ode_reference_many_is_the_converged_ode(cases, tabulated_cases):
    # the sweep of every case against every fifth flown one by one (DOP853 to its tight tolerance, a tenth of a
    # second each): 5 is prime to the grid's axes, so the cases picked vary every one of them
    picked = list(range(0, len(cases), 5))
    for group in (cases, tabulated_cases):
        many = ode_reference_many(stack_cases(group))
        one = [ode_reference(group[i]) for i in picked]
        np.testing.assert_allclose(many.s_m[picked], [r.s_m for r in one], rtol=1e-6)   # docs/accuracy.md's bound
        np.testing.assert_allclose(many.t_s[picked], [r.t_s for r in one], rtol=1e-6)


def test_a_single_case_gives_the_same_as_in_a_sweep(cases):
    sweep = stack_cases(cases)
    for fn in (ode23_many, ode_reference_many):
        many = fn(sweep)
        for i in (0, len(cases) - 1):
            alone = fn(cases[i])
            assert float(alone.s_m) == pytest.approx(float(many.s_m[i]), rel=1e-12)


def test_closed_forms_and_euler_of_a_stack_equal_each_case(cases):
    sweep = stack_cases(cases)
    for fn in (eq5, eq15, eq23, euler):
        many = fn(sweep)
        np.testing.assert_allclose(many.s_m, [float(fn(c).s_m) for c in cases], rtol=1e-12)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.lists(st.integers(0, 5000), min_size=2, max_size=12, unique=True), min_size=1, max_size=5),
       st.lists(st.floats(-100.0, 6000.0), min_size=1, max_size=30))
def test_tabulated_thrusts_interpolate_each_row_as_numpy(knots, queries):
    tables = [TabulatedThrust(np.sort(k) / 50.0, np.cos(np.sort(k))) for k in knots]
    stacked = TabulatedThrusts(tables)
    q = np.array(queries)[:, None] / 50.0 * np.ones(len(tables))
    got = stacked(q, 0.0, 1.225)
    want = np.column_stack([np.interp(q[:, i], t.airspeed_mps, t.thrust_n) for i, t in enumerate(tables)])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.lists(st.floats(0.0, 200.0), min_size=2, max_size=30, unique=True), min_size=1, max_size=20),
       st.integers(0, 2**31 - 1))
def test_tabulated_thrusts_take_each_rows_panel_as_a_search_of_that_row_alone(rows, seed):
    # the rows are searched laid end to end (a shift that rounds); the panel must still be the row's own:
    # the last knot at or below the query, as numpy.searchsorted on the row finds it, to the bit, for
    # queries on the knots, a rounding step either side of them, and beyond both ends
    tables = [TabulatedThrust(np.sort(r), np.sin(np.arange(len(r)))) for r in rows]
    stacked = TabulatedThrusts(tables)
    rng = np.random.default_rng(seed)
    picks = [t.airspeed_mps[rng.integers(t.airspeed_mps.size)] for t in tables]
    for q in (np.array(picks), np.nextafter(picks, np.inf), np.nextafter(picks, -np.inf),
              rng.uniform(-10.0, 210.0, len(tables))):
        got = stacked(q, 0.0, 1.225)
        for i, t in enumerate(tables):
            lo = int(np.clip(np.searchsorted(t.airspeed_mps, q[i], side="right") - 1, 0, t.airspeed_mps.size - 2))
            x0, x1 = t.airspeed_mps[lo], t.airspeed_mps[lo + 1]
            with np.errstate(over="ignore"):              # knots a subnormal apart (hypothesis finds them)
                w = np.clip((q[i] - x0) / (x1 - x0), 0.0, 1.0)
            assert got[i] == (1.0 - w) * t.thrust_n[lo] + w * t.thrust_n[lo + 1], (i, q[i])


def test_tabulated_thrusts_beyond_a_short_rows_end_give_its_last_thrust_to_the_bit():
    # a short row is padded to the longest's width with its last thrust; a query past its end must take the
    # row's own last panel (w = 1: the last thrust itself), not a padding panel, where (1 - w) a + w a rounds
    # (hypothesis found it: 200.97 m/s on a row ending at 190.22 m/s gave -0.9589242746631386 for ...385)
    short = TabulatedThrust(np.array([0.0, 1.0, 2.0, 3.0, 4.0, 190.21875]), np.sin(np.arange(6.0)))
    long = TabulatedThrust(np.arange(30.0), np.cos(np.arange(30.0)))
    stacked = TabulatedThrusts([short, long])
    for q in (190.21875, 190.5, 200.97469956665392, 1e6):
        assert stacked(np.array([q, 10.5]), 0.0, 1.225)[0] == short.thrust_n[-1]
        assert stacked(np.full((8, 2), q), 0.0, 1.225)[0, 0] == short.thrust_n[-1]    # np.interp's branch


def test_one_case_that_cannot_lift_off_fails_alone(cases):
    # 1043 kg with a thrust far below the friction of grass (Table 2's 0.08 x m g): no lift-off
    weak = replace(cases[1], thrust=ConstantThrust(300.0))
    strong = [replace(c, thrust=ConstantThrust(2100.0)) for c in cases[:3]]
    results = run_many(stack_cases([*strong[:1], weak, *strong[1:]]))
    for name, (s, _t, errors) in results.items():
        if name == "eq15":       # Eq. (15) ignores friction: it always "lifts off"
            continue
        assert np.isnan(s[1]) and "lift" in errors[1], name
        assert errors[0] == errors[2] == errors[3] == "", name
        assert s[2] == pytest.approx(float(run_many(strong[1])[name][0]), rel=1e-12)


def test_stacking_refuses_mixed_thrust_models(cases):
    other = replace(cases[1], thrust=ConstantThrust(2100.0))
    with pytest.raises(ValueError, match="same kind of thrust model"):
        stack_cases([cases[0], other])


@pytest.mark.jsbsim
def test_grid_rows_equal_the_scalar_methods_case_by_case():
    """A grid's reconciliation (vectorised, in the parent) says what the scalar methods say per case:
    scipy's RK23 and DOP853 one case at a time on the cases ``compare`` builds, (a) and (b)."""
    from analytic import METHODS
    from harness.reconcile.cases import document_case, matched_case
    from harness.sim.flight.session import Session
    from harness.studies.whatif_rows import flown_case, reconcile

    session = Session("c172m")
    keys_list = [{}, {"surface": "grass", "headwind_mps": -2.0}, {"pressure_altitude_m": 1500.0, "oat_c": 30.0}]
    results = [session.run(k) for k in keys_list]
    session.close()
    rows = reconcile([flown_case({}, k, r) for k, r in zip(keys_list, results, strict=True)])
    tolerance = {"ode23": 1e-9, "ode": 1e-6}
    for r, case_rows in zip(results, rows, strict=True):
        for model, case in (("document", document_case(r).case), ("jsbsim", matched_case(r))):
            for method, fn in METHODS.items():
                want = fn(case)
                got = [x for x in case_rows if x["method"] == method and x["thrust_model"] == model]
                assert len(got) == 1
                assert got[0]["s_m"] == pytest.approx(float(want.s_m), rel=tolerance.get(method, 1e-12))
                assert got[0]["t_s"] == pytest.approx(float(want.t_s), rel=tolerance.get(method, 1e-12))


@pytest.mark.jsbsim
def test_a_case_whose_inputs_do_not_build_fails_alone_in_a_grid():
    """reconcile builds all cases' (a) and (b) in one go; one whose inputs do not build (a mass below
    zero, refused by build_case) gets the 'compare' row with the reason, and the others the rows they
    have without it."""
    from harness.sim.flight.session import Session
    from harness.studies.whatif_rows import flown_case, reconcile

    session = Session("c172m")
    keys_list = [{}, {"surface": "grass"}, {"headwind_mps": 3.0}]
    payloads = [flown_case({}, k, session.run(k)) for k in keys_list]
    session.close()
    alone = reconcile([payloads[0], payloads[2]])
    bad_inputs = replace(payloads[1].inputs, document={**payloads[1].inputs.document, "mass_kg": -5.0})
    payloads[1] = replace(payloads[1], inputs=bad_inputs)
    rows = reconcile(payloads)
    [bad] = [r for r in rows[1] if r["method"] == "compare"]
    assert bad["status"].startswith("comparison failed: mass_kg")
    assert not [r for r in rows[1]
                if r["thrust_model"] in ("document", "jsbsim") and not r["method"].startswith("jsbsim")]
    for got, want in zip((rows[0], rows[2]), alone, strict=True):
        assert [(r["method"], r["thrust_model"], r["s_m"], r["t_s"]) for r in got] == \
               [(r["method"], r["thrust_model"], r["s_m"], r["t_s"]) for r in want]


def test_knots_a_subnormal_apart_give_the_panels_end_without_a_warning():
    # hypothesis found it: a query past a row's one panel, 5e-324 wide, overflows the fraction; the clip takes the
    # panel's end, the last thrust, as numpy.interp does beyond a table's end
    import warnings
    table = TabulatedThrust(np.array([0.0, 5e-324]), np.array([10.0, 20.0]))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = TabulatedThrusts([table])(np.array([1.0]), 0.0, 1.225)
    assert got.tolist() == [20.0] == np.interp([1.0], table.airspeed_mps, table.thrust_n).tolist()
