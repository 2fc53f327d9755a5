"""The answer table the report and each what-if page open with, on a small frame
whose errors are worked out by hand here: each band is the smallest and largest of (method /
JSBSim crossing - 1) x 100 over the cases."""
import numpy as np
import pandas as pd
import pytest

import analytic
from analytic import LABELS
from harness.report import answer, bands


def _frame():
    rows = []
    # two cases; JSBSim's crossing at 300 m / 15 s and 200 m / 10 s
    for case, (s_j, t_j) in (("A", (300.0, 15.0)), ("B", (200.0, 10.0))):
        rows.append(dict(case=case, method="jsbsim_v_lof_crossing", thrust_model="jsbsim", s_m=s_j, t_s=t_j))
        rows.append(dict(case=case, method="jsbsim_liftoff", thrust_model="jsbsim", s_m=s_j + 40, t_s=t_j + 2))
    # Eq. (5) (b): 297 m / 15.3 s and 204 m / 9.9 s -> distance -1.0 and +2.0 %, time +2.0 and -1.0 %
    rows.append(dict(case="A", method="eq5", thrust_model="jsbsim", s_m=297.0, t_s=15.3))
    rows.append(dict(case="B", method="eq5", thrust_model="jsbsim", s_m=204.0, t_s=9.9))
    # Eq. (5) (a): only case A lifts off: 330 m / 16.5 s -> +10 %, +10 %
    rows.append(dict(case="A", method="eq5", thrust_model="document", s_m=330.0, t_s=16.5))
    rows.append(dict(case="B", method="eq5", thrust_model="document", s_m=np.nan, t_s=np.nan))
    return pd.DataFrame(rows)


def test_the_band_is_the_smallest_and_largest_error_against_the_crossing():
    err = answer.errors(_frame(), ["case"])
    got = answer.table(err)
    eq5_b = got.band("eq5", "jsbsim")
    assert (eq5_b["err_min_pct"], eq5_b["err_max_pct"], eq5_b["n"]) == pytest.approx((-1.0, 2.0, 2))
    assert got.band("eq5", "document")["n"] == 1                      # the case that did not lift off is left out
    assert np.isnan(got.band("eq23", "jsbsim")["err_min_pct"])
    # as printed: the method by its label, each band as text under its header
    table = answer.shown(got).set_index("method")
    assert table.loc[LABELS["eq5"], "(b) distance vs JSBSim [%]"] == "-1.0 to +2.0"
    assert table.loc[LABELS["eq5"], "(b) time vs JSBSim [%]"] == "-1.0 to +2.0"
    assert table.loc[LABELS["eq5"], "(a) distance vs JSBSim [%]"] == "+10.0 to +10.0"
    assert table.loc[LABELS["eq23"], "(b) distance vs JSBSim [%]"] == bands.NOT_FLOWN
    assert not any(c.startswith("_") for c in table.columns)


def test_one_plain_sentence_per_method_from_the_tables_numbers():
    err = answer.errors(_frame(), ["case"])
    manual = pd.DataFrame([dict(method="eq5", thrust_model="jsbsim", ds_pct=-3.0),
                           dict(method="eq5", thrust_model="document", ds_pct=5.0)])
    table = answer.table(err, manual, "the 172M manual")
    said = answer.sentences(table, 2)
    assert len(said) == len(analytic.registry_ids())
    eq5 = said[analytic.registry_ids().index("eq5")]
    assert eq5.startswith(LABELS["eq5"] + ": ") and "-1.0 to +2.0 %" in eq5 and "+10.0 to +10.0 %" in eq5
    assert "against the 172M manual's ground roll -3.0 to -3.0 % (b), +5.0 to +5.0 % (a)" in eq5
    assert "no case lifted off" in said[analytic.registry_ids().index("eq23")]


def test_the_manual_errors_come_from_the_sea_level_row():
    # the flight-manual section's columns: "<method>_<a|b>_s_m" and the chart's ground roll
    row = pd.DataFrame({"manual_ground_roll_m": [200.0, 250.0], "eq5_b_s_m": [190.0, 260.0],
                        "eq5_a_s_m": [220.0, np.nan]})
    got = answer.manual_errors_from_row(row)
    b = got[(got.method == "eq5") & (got.thrust_model == "jsbsim")]["ds_pct"].to_numpy()
    assert b == pytest.approx([-5.0, 4.0])
    assert bands.band_text(got[(got.method == "eq5") & (got.thrust_model == "document")]["ds_pct"]) == "+10.0 to +10.0"


def test_a_band_reads_signed_with_one_word_for_no_number():
    # one formatter for every section's bands (the copies of _range/_text made one)
    assert bands.band(-1.24, 3.46) == "-1.2 to +3.5" and bands.band(0.5, 0.5, digits=2) == "+0.50 to +0.50"
    assert bands.band(np.nan, 1.0) == bands.NOT_FLOWN and bands.band(np.nan, np.nan, missing="n/a") == "n/a"
    assert bands.span_pct([1.0, np.nan, -2.0]) == "-2.0 to +1.0 %"
    assert bands.band_text([np.nan, np.inf]) == bands.NOT_FLOWN
