"""The what-if cache: served when nothing changed, invalidated when a model file does,
and an interrupted grid starts from what it had flown."""
import multiprocessing
import shutil

import pandas as pd
import pytest

from harness.runner.executor import HANG_HOOK
from harness.sim.model.aircraft import REPO_ROOT
from harness.studies.whatif import run_grid

pytestmark = pytest.mark.jsbsim
AXES = {"mass_kg": [950.0, 1000.0], "surface": ["concrete", "grass"]}


def _rows(frame):
    return frame.sort_values(["mass_kg", "surface", "method", "thrust_model"]).reset_index(drop=True)


def test_a_repeated_grid_is_served_from_the_cache(tmp_path):
    # what the caller does while the workers fly (harness.runner.ahead) starts once, as the first case lands,
    # both workers forked by then; and never for a grid the cache holds whole
    flying = []
    first = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path,
                     once_flying=lambda: flying.append(len(multiprocessing.active_children())))
    again = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path,
                     once_flying=lambda: flying.append("from the cache"))
    assert first.attrs["n_flown"] == 4 and again.attrs["n_flown"] == 0
    assert flying == [2]
    pd.testing.assert_frame_equal(_rows(first), _rows(again))
    # entries damaged on disk (cut short, emptied, not a case) fly again and heal the cache; the others are read
    entries = sorted(tmp_path.glob("*.json"))
    entries[0].write_text(entries[0].read_text()[:50])
    entries[1].write_text("")
    entries[2].write_text("[]")
    healed = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path)
    assert healed.attrs["n_flown"] == 3 and (healed.method == "failed").sum() == 0
    pd.testing.assert_frame_equal(_rows(first), _rows(healed))
    assert run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path).attrs["n_flown"] == 0
    bypass = run_grid("c172m", AXES, {}, processes=2, use_cache=False, cache_folder=tmp_path)
    assert bypass.attrs["n_flown"] == 4


def test_a_changed_model_file_flies_again(tmp_path):
    aircraft = tmp_path / "aircraft"
    shutil.copytree(REPO_ROOT / "aircraft", aircraft)
    cache = tmp_path / "cache"
    assert run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=cache,
                    aircraft_root=aircraft).attrs["n_flown"] == 4
    gear = aircraft / "c172_roll" / "gear.xml"       # the rolling friction of the shared gear
    gear.write_text(gear.read_text().replace("<rolling_friction> 0.02 </rolling_friction>",
                                             "<rolling_friction> 0.025 </rolling_friction>"))
    moved = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=cache, aircraft_root=aircraft)
    assert moved.attrs["n_flown"] == 4


def test_an_interrupted_grid_resumes_where_it_stopped(tmp_path, monkeypatch):
    monkeypatch.setenv(HANG_HOOK, "1")               # the second case hangs and is stopped
    partial = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path, case_timeout_s=3.0)
    assert partial.attrs["n_flown"] == 4 and (partial.method == "failed").sum() == 1
    monkeypatch.delenv(HANG_HOOK)
    resumed = run_grid("c172m", AXES, {}, processes=2, use_cache=True, cache_folder=tmp_path)
    assert resumed.attrs["n_flown"] == 1 and (resumed.method == "failed").sum() == 0
    assert len(list(tmp_path.glob("*.json"))) == 4
