"""run_matrix's reconcile levels: a section that shows only JSBSim's events does not
pay for the hand methods, nor a section without the gap budget for the budget; the runs are the same."""
import pytest

from harness.reconcile.matrix import Case, run_matrix


@pytest.mark.jsbsim
def test_the_runs_are_the_same_at_every_reconcile_level():
    case = Case("c172m", "concrete", 0.0)
    full, table_only, runs_only = (run_matrix([case], processes=1, regulatory_wind=False, reconcile=level)[0]
                                   for level in ("budget", "table", None))
    for r in (full, table_only, runs_only):
        assert r.ok and r.run.status == "ok"
        assert r.run.events == full.run.events              # one flight, whatever is done with it after
    assert full.budget and full.table is not None
    assert table_only.table is not None and table_only.budget == {}
    assert table_only.table.equals(full.table)
    assert runs_only.table is None and runs_only.budget == {}


def test_an_unknown_reconcile_level_is_refused():
    with pytest.raises(ValueError, match="reconcile: 'budget', 'table' or None"):
        run_matrix([Case("c172m", "concrete", 0.0)], reconcile="all")


@pytest.mark.jsbsim
def test_compare_many_is_the_scalar_methods_on_every_aircraft():
    """The report's comparisons, vectorised over runs of different aircraft (two ground-effect laws,
    m-file and tabulated thrust), against the scalar methods one case at a time (scipy's RK23 and
    DOP853 for the ODEs, the same closed forms and Euler): the sweep's ODEs hold them to 1e-9/1e-6."""
    from analytic import METHODS
    from harness.reconcile.cases import document_case, matched_case
    from harness.reconcile.compare import compare_many
    from harness.reconcile.matrix import Case

    results = run_matrix([Case("c172m", "concrete", 0.0), Case("c172p", "grass", 10.0)], processes=1,
                         regulatory_wind=False, reconcile=None)
    runs = [r.run for r in results]
    assert all(r.ok for r in results)
    assert len({matched_case(r).ground_effect for r in runs}) == 2     # two laws, stacked apart
    tolerance = {"ode23": 1e-9, "ode": 1e-6}
    for run, comparison in zip(runs, compare_many(runs), strict=True):
        assert comparison.ok and comparison.error is None
        table = comparison.table
        for model, case in (("document", document_case(run).case), ("jsbsim", matched_case(run))):
            for method, fn in METHODS.items():
                want = fn(case)
                [got] = table[(table.method == method) & (table.thrust_model == model)].itertuples()
                assert got.s_m == pytest.approx(float(want.s_m), rel=tolerance.get(method, 1e-12))
                assert got.t_s == pytest.approx(float(want.t_s), rel=tolerance.get(method, 1e-12))
                assert got.ds_vs_crossing_pct == pytest.approx(
                    100 * (got.s_m / run.events["v_lof_crossing"]["s_m"] - 1))


@pytest.mark.jsbsim
def test_the_gap_budget_integrates_the_recorded_forces_as_the_dop853_ode_does():
    """gap_budget's quadrature over the recorded force tables against the route it replaced: DOP853
    (rtol 1e-11) in time on the same tables (``integrate_to_speed``). Given the reference ODE's distance
    from ``compare``, the budget is the one it works out itself."""
    import numpy as np

    from analytic.methods import integrate_to_speed
    from harness.reconcile.cases import effective_thrust, roll_window, strictly_increasing
    from harness.reconcile.compare import compare, gap_budget, matched_ode_m

    [r] = run_matrix([Case("c172m", "grass", 10.0)], processes=1, regulatory_wind=False, reconcile=None)
    run = r.run
    table, cases = compare(run)
    matched = cases["jsbsim"]
    budget = gap_budget(run, matched)
    # the sweep ODE: 1e-9 of it
    assert gap_budget(run, matched, s_model_m=matched_ode_m(table)) == pytest.approx(budget, abs=1e-5)
    from analytic import ode_reference
    assert budget["ode_matched_m"] == pytest.approx(float(ode_reference(matched).s_m), rel=1e-6)   # scalar DOP853
    w, c = roll_window(run), run.conditions
    vg, t_eff, t_along, drag, lift, gear = strictly_increasing(
        w["vg_mps"].to_numpy(), effective_thrust(w, c.mu), w["thrust_along_n"].to_numpy(),
        w["drag_n"].to_numpy(), w["lift_n"].to_numpy(), w["gear_fx_n"].to_numpy())
    m, weight = matched.mass_kg, matched.mass_kg * matched.g_mps2
    def aero(v):
        return float(np.interp(v, vg, (t_eff - drag - c.mu * (weight * np.cos(matched.slope_rad) - lift)
                                       - weight * np.sin(matched.slope_rad)) / m))

    def gear_all(v):
        return float(np.interp(v, vg, (t_along - drag + gear - weight * np.sin(matched.slope_rad)) / m))
    v1 = float(matched.v_ground_lof_mps)
    assert budget["aero_recorded_m"] == pytest.approx(integrate_to_speed(aero, v1)[0], abs=1e-4)
    assert budget["all_forces_recorded_m"] == pytest.approx(integrate_to_speed(gear_all, v1)[0], abs=1e-4)
    assert budget["from_non_quasi_steady_m"] == pytest.approx(budget["jsbsim_m"] - budget["all_forces_recorded_m"])
