"""Every JSON file a command writes is standard JSON: a number the run does not have
(a hand method that cannot be built for it, NaN) is ``null``, never Python's ``NaN`` token, which a
strict parser (a browser's ``JSON.parse``, ``jq``) refuses.

The parser here is told to refuse ``NaN``, ``Infinity`` and ``-Infinity`` as RFC 8259 does.
"""
import json

import clirun
import numpy as np
import pandas as pd
import pytest

from harness.io import output
from harness.reconcile.compare import NO_PROPELLER


def _strict(text):
    def refuse(token):
        raise ValueError(f"not JSON (RFC 8259 has no {token})")
    return json.loads(text, parse_constant=refuse)


def test_a_number_that_is_not_one_is_null_and_the_rest_stay():
    data = {"nan": float("nan"), "inf": np.float64(np.inf), "neg": -np.inf, "ok": np.float64(1.5),
            "list": [np.nan, 2], "array": np.array([np.nan, 3.0]), "nested": {"x": (np.nan,)}, "word": "NaN"}
    got = _strict(output.to_json(data))
    assert got == {"nan": None, "inf": None, "neg": None, "ok": 1.5, "list": [None, 2], "array": [None, 3.0],
                   "nested": {"x": [None]}, "word": "NaN"}


@pytest.mark.jsbsim
def test_compare_on_a_twin_writes_null_for_the_methods_its_propeller_cannot_build(tmp_path):
    # c310 (the package's twin): the document's single-engine m-file propeller cannot reach v_LOF, so
    # (a)'s Euler, Eq. (23) and the ODEs have no distance: a null in the JSON, not the exit 2 of
    # "Out of range float values are not JSON compliant: nan" after the run had flown
    got = clirun.run(["compare", "--aircraft", "c310", "--out", str(tmp_path)])
    assert got.returncode == 0, got.stderr
    assert "no lift-off:" in got.stdout                       # the terminal says why, per method
    written = sorted(tmp_path.rglob("*.json"))
    assert {p.name for p in written} >= {"compare.json", "events.json", "run.json"}
    for path in written:
        _strict(path.read_text())
    methods = _strict((tmp_path / "compare.json").read_text())["methods"]
    unbuilt = [m for m in methods if m["thrust_model"] == "document" and m["note"]]
    assert unbuilt and all(m["s_m"] is None and m["note"] for m in unbuilt)
    # (b), the run's own thrust, is built for every method
    assert all(m["s_m"] is not None for m in methods if m["thrust_model"] == "jsbsim")
    # the CSV says the same per row: status and reason
    csv = pd.read_csv(tmp_path / "compare.csv")
    assert set(csv.status) <= {"ok", "no_liftoff", "not_applicable"}
    assert (csv[csv.thrust_model == "document"].status == "no_liftoff").sum() == len(unbuilt)


@pytest.mark.jsbsim
def test_compare_on_a_jet_names_why_a_does_not_apply_in_every_output(tmp_path):
    # T38 (a jet of the package): its engines drive no propeller, so the document's thrust model (a)
    # does not apply: a row with its reason in the terminal, the CSV and the JSON
    # (null), and exit 0
    got = clirun.run(["compare", "--aircraft", "T38", "--out", str(tmp_path)])
    assert got.returncode == 0, got.stderr
    assert got.stdout.count(NO_PROPELLER) == 6                 # one line per hand method
    csv = pd.read_csv(tmp_path / "compare.csv")
    a = csv[csv.thrust_model == "document"]
    assert (a.status == "not_applicable").all() and (a.note == NO_PROPELLER).all() and a.s_m.isna().all()
    methods = _strict((tmp_path / "compare.json").read_text())["methods"]
    assert all(m["s_m"] is None and m["status"] == "not_applicable" for m in methods if m["thrust_model"] == "document")
