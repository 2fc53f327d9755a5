"""A what-if's rows (``harness.studies.whatif_rows``): what a worker sends back of a case, read back from the
cache and the pickle as sent, and the rows made a chunk at a time, failed cases among them."""
import json
import pickle

import numpy as np
import pandas as pd

from harness.io.output import _plain
from harness.reconcile.cases import MatchedInputs
from harness.studies.whatif_rows import ChunkedRows, FlownCase, HandInputs, Reached


def test_the_chunks_rows_join_as_pd_concat_would_with_their_words_as_categories():
    # a chunk's words are categories (a byte a row); joined, the values are pd.concat's
    rows = ChunkedRows([], set(), [], None)
    a = pd.DataFrame({"mass_kg": [900.0, 950.0], "method": ["eq5", "ode"], "status": ["ok", "ok"]})
    b = pd.DataFrame({"mass_kg": [1000.0], "method": ["failed"], "status": ["no lift-off"], "s_m": [np.nan]})
    c = pd.DataFrame({"mass_kg": [1050.0], "method": ["eq5"], "status": ["ok"], "s_m": [301.5]})
    chunks = [{name: column for name, column in f.astype({"method": "category", "status": "category"}).items()}
              for f in (a, b, c)]
    rows.frames = list(chunks)
    got = rows.frame()
    want = pd.concat([a, b, c], ignore_index=True)
    assert list(got.columns) == list(want.columns)
    assert all(isinstance(got[n].dtype, pd.CategoricalDtype) for n in ("method", "status"))
    for name in want.columns:
        assert got[name].astype(object).where(got[name].notna(), None).tolist() == \
            want[name].astype(object).where(want[name].notna(), None).tolist(), name
    assert rows.frames == []          # let go: the joined frame is all that is held
    assert chunks == [{}, {}, {}]     # each chunk's column let go as its joined column was made


def _flown_case():
    matched = MatchedInputs(keys={"mass_kg": 1000.0, "mu": 0.02}, ground_effect="eq10",
                            airspeed_mps=np.array([0.0, 15.0, 30.0]), thrust_n=np.array([2500.0, 2200.0, 1800.0]),
                            g_mps2=9.812)
    return FlownCase({"mass_kg": 1000.0, "surface": "grass", "density_altitude_m": np.nan}, "ok",
                     {"jsbsim_v_lof_crossing": Reached(290.5, 11.25), "jsbsim_screen_50ft": None},
                     HandInputs({"mass_kg": 1000.0, "mu": 0.05}, matched))


def _from_cache(case):
    return FlownCase.from_json(json.loads(json.dumps(_plain(case.as_json()))))     # as cache.store and cache.load


def test_a_flown_case_reads_back_from_the_cache_and_the_pickle_as_it_was_sent():
    # a worker's answer is one typed value, written to the cache as JSON and pickled to the parent
    case = _flown_case()
    for back in (_from_cache(case), pickle.loads(pickle.dumps(case))):
        assert back.flew and back.status == "ok" and back.comparison_error == ""
        assert back.base["surface"] == "grass" and np.isnan(back.base["density_altitude_m"])
        assert back.events == case.events and back.events["jsbsim_v_lof_crossing"].s_m == 290.5
        assert back.inputs.document == {"mass_kg": 1000.0, "mu": 0.05}
        matched = back.inputs.jsbsim
        assert isinstance(matched.airspeed_mps, np.ndarray) and matched.airspeed_mps.tolist() == [0.0, 15.0, 30.0]
        assert matched.thrust_n.tolist() == [2500.0, 2200.0, 1800.0] and matched.keys == {"mass_kg": 1000.0, "mu": 0.02}
        assert (matched.ground_effect, matched.g_mps2) == ("eq10", 9.812)


def test_a_case_that_did_not_fly_is_a_failed_row_with_its_reason(tmp_path):
    # a worker's error and a case the cache lost land as the same type as a flown case: FlownCase.failed
    cases = [({"mass_kg": 900.0}, {"mass_kg": 900.0}), ({"mass_kg": 950.0}, {"mass_kg": 950.0})]
    rows = ChunkedRows(cases, {1}, [None, "not-in-the-cache"], tmp_path)
    assert not FlownCase.failed("x").flew
    rows.land(0, FlownCase.failed("worker died: signal 9 (SIGKILL)"))
    frame = rows.frame()
    assert frame["method"].astype(str).tolist() == ["failed", "failed"]
    assert frame["mass_kg"].tolist() == [900.0, 950.0]
    assert frame["status"].astype(str).tolist() == [
        "worker died: signal 9 (SIGKILL)", "the cache lost this case while the grid flew: run the what-if again"]
