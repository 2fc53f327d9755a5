"""The what-if page's sensitivities: each group's slope of ln s against an axis, averaged over the groups.

The independent calculation is ``np.polyfit`` of degree 1 on each group alone (a least-squares straight line),
which the page's table used before it fitted all groups at once.
"""
import numpy as np
import pandas as pd
import pytest

from harness.report.whatif import _mean_slope, sensitivities


def _frame(seed=3):
    """Rows of a made-up grid, mass x OAT x surface: s with a slope of its own in each group, and noise."""
    rng = np.random.default_rng(seed)
    rows = []
    for oat in (0.0, 15.0, 30.0):
        for surface in ("concrete", "grass"):
            k = 0.002 + 1e-5 * oat + (0.0005 if surface == "grass" else 0.0)
            for mass in (900.0, 950.0, 1000.0, 1043.0):
                rows.append(dict(mass_kg=mass, oat_c=oat, surface=surface,
                                 s_m=300.0 * np.exp(k * (mass - 900.0)) * (1 + 0.01 * rng.standard_normal())))
    return pd.DataFrame(rows)


def _polyfit_mean(rows, axis, others):
    slopes = [np.polyfit(g[axis].astype(float), np.log(g["s_m"].astype(float)), 1)[0]
              for _, g in rows.groupby(others, sort=False, observed=True) if g[axis].nunique() >= 2]
    return np.mean(slopes)


@pytest.mark.parametrize("axis, others", [("mass_kg", ["oat_c", "surface"]), ("oat_c", ["mass_kg", "surface"])])
def test_the_mean_slope_is_each_groups_least_squares_line_averaged(axis, others):
    rows = _frame()
    assert _mean_slope(rows, axis, others) == pytest.approx(_polyfit_mean(rows, axis, others), rel=1e-12)


def test_a_group_where_the_axis_takes_one_value_is_left_out():
    rows = _frame()
    # a group of its own in which mass is held: polyfit cannot fit it, and it must not pull the mean
    lone = pd.DataFrame([dict(mass_kg=1000.0, oat_c=45.0, surface="concrete", s_m=400.0)] * 3)
    both = pd.concat([rows, lone], ignore_index=True)
    others = ["oat_c", "surface"]
    assert _mean_slope(both, "mass_kg", others) == pytest.approx(_polyfit_mean(rows, "mass_kg", others), rel=1e-12)


def test_a_row_whose_held_key_is_missing_is_in_no_group():
    rows = _frame()
    odd = pd.DataFrame([dict(mass_kg=m, oat_c=np.nan, surface="grass", s_m=100.0 + m) for m in (900.0, 1000.0)])
    both = pd.concat([rows, odd], ignore_index=True)
    others = ["oat_c", "surface"]
    assert _mean_slope(both, "mass_kg", others) == pytest.approx(_polyfit_mean(both, "mass_kg", others), rel=1e-12)
    assert _mean_slope(both, "mass_kg", others) == pytest.approx(_mean_slope(rows, "mass_kg", others), rel=1e-12)


def test_one_axis_alone_and_no_rows():
    rows = _frame()
    one = rows[(rows.oat_c == 15.0) & (rows.surface == "grass")]
    assert _mean_slope(one, "mass_kg", []) == pytest.approx(np.polyfit(one.mass_kg, np.log(one.s_m), 1)[0],
                                                            rel=1e-12)
    assert np.isnan(_mean_slope(one.iloc[:0], "mass_kg", []))
    assert np.isnan(_mean_slope(one.iloc[:1], "mass_kg", []))      # one value of the axis: no slope


def test_the_table_gives_the_slope_as_a_change_per_unit():
    # JSBSim's rows only: the per-100 kg change is exp(100 k) - 1 of the mean slope k
    rows = _frame().assign(method="jsbsim_liftoff", thrust_model="jsbsim", status="ok")
    rows.attrs["axes"] = ["mass_kg", "oat_c", "surface"]
    table = sensitivities(rows).set_index("axis")
    k = _polyfit_mean(rows, "mass_kg", ["oat_c", "surface"])
    assert table.loc["per 100 kg", "JSBSim lift-off [%]"] == pytest.approx(100.0 * (np.exp(100.0 * k) - 1.0))
    assert np.isnan(table.loc["per 100 kg", "ODE (b) [%]"])        # no rows of it
