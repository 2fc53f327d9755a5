"""The report's regression: a DataFrame of what moved against the nightly baseline's matrix group.

Sources: the baseline format of ``harness nightly`` (one row per case x figure) and the
tolerances file beside it; the expected rows are the ones this test moves.
"""
import json

import pandas as pd

from harness.report.regression import regression_table

TOLERANCES = """
[[tolerance]]
figures = "*"
rel = 0.0
abs = 0.01
reason = "1 cm, for this test"
"""


def _baseline(rows):
    out = []
    for aircraft, surface, kt, method, thrust_model, s, t in rows:
        given = json.dumps({"surface": surface, "headwind_kt": kt}, sort_keys=True)
        tag = method if method.startswith("jsbsim") else f"{method}({thrust_model})"
        case = f"{aircraft}, surface {surface}, headwind_kt {kt:g}"
        out += [("matrix", case, aircraft, given, f"{tag}.s_m", s), ("matrix", case, aircraft, given, f"{tag}.t_s", t)]
    return pd.DataFrame(out, columns=["group", "case", "aircraft", "given", "figure", "value"])


def _frame(rows):
    return pd.DataFrame(rows, columns=["aircraft", "surface", "headwind_kt", "method", "thrust_model", "s_m", "t_s"])


def test_regression_lists_moved_new_and_gone_rows(tmp_path):
    rows = [("c172_roll", "concrete", 0.0, "ode", "jsbsim", 239.80, 14.59),
            ("c172_roll", "concrete", 0.0, "eq5", "jsbsim", 229.10, 16.02),
            ("c172_roll", "concrete", 0.0, "euler", "jsbsim", 238.10, 14.50),   # this report lacks it: gone
            ("c172p", "grass", 0.0, "jsbsim_liftoff", "jsbsim", 297.4, 17.0),
            ("c172_roll", "grass", 0.0, "ode", "jsbsim", 269.70, 16.00)]          # a case not flown: not listed
    path = tmp_path / "cases.csv"
    _baseline(rows[:3] + rows[4:]).to_csv(path, index=False)
    (tmp_path / "tolerances.toml").write_text(TOLERANCES)
    now = _frame([("c172_roll", "concrete", 0.0, "ode", "jsbsim", 239.80 + 0.005, 14.59),  # within 1 cm
                  ("c172_roll", "concrete", 0.0, "eq5", "jsbsim", 230.10, 16.02),          # moved 1 m
                  rows[3]])                                                              # new
    table, sentence = regression_table(now, path)
    assert sorted(zip(table["method"], table["change"], strict=True)) == [("eq5", "moved"), ("euler", "gone"),
                                                             ("jsbsim_liftoff", "new")]
    moved = table[table.change == "moved"].iloc[0]
    assert moved.ds_m == 230.10 - 229.10
    assert "3 of 4 rows differ" in sentence


def test_no_baseline_says_so(tmp_path):
    table, sentence = regression_table(_frame([]), tmp_path / "missing.csv")
    assert table is None and "No baseline" in sentence and "harness nightly" in sentence
