"""The benches' bare re-flight (``bench/bare_runs.py``): what it records of a run, and that it flies the
same case for the recorded number of steps with nothing else (issue 18's floors rest on it)."""
import importlib.util
from pathlib import Path

import pytest

from harness.sim.session import Session

pytestmark = pytest.mark.jsbsim


def _bare_runs():
    path = Path(__file__).resolve().parents[1] / "bench" / "bare_runs.py"
    spec = importlib.util.spec_from_file_location("bare_runs", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_recorded_run_is_flown_again_bare_for_its_steps(tmp_path):
    bare_runs = _bare_runs()
    unrecorded = bare_runs.record_runs(tmp_path)
    try:
        session = Session("c172_roll")
        result = session.run({"mass_kg": 1000.0, "oat_c": 25.0})
    finally:
        Session.run = unrecorded
    (record,) = bare_runs.recorded_runs(tmp_path)
    assert record["aircraft"] == "c172_roll" and record["keys"] == {"mass_kg": 1000.0, "oat_c": 25.0}
    assert record["n_steps"] == result.n_steps and record["climb_limit_s"] == session.climb_limit_s
    cpu_s = bare_runs._bare_run(record)
    assert cpu_s > 0.0
    bare = bare_runs._sessions["c172_roll"]
    # JSBSim's clock: the same number of 1/120 s steps from the reset (the script's run-up included)
    assert bare.fdm["simulation/sim-time-sec"] == pytest.approx(result.n_steps / bare.rate_hz, abs=1.5 / bare.rate_hz)
    # the same case: the mass and the temperature the recorded run flew
    assert bare.fdm["inertia/mass-slugs"] == pytest.approx(session.fdm["inertia/mass-slugs"], rel=1e-12)
    assert bare.fdm["atmosphere/delta-T"] == session.fdm["atmosphere/delta-T"] != 0.0
    # and the harness is itself again afterwards: a run converts its records as before
    assert Session("c172_roll").run({}).timehistory["t_s"].size > 100
