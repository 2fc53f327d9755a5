"""The benches' bare re-flight (``bench/bare_runs.py``): what it records of a run, and that it flies the
same case for the recorded number of steps with nothing else but the leaning ."""
import importlib.util
from pathlib import Path

import pytest

from harness.sim import units
from harness.sim.flight.session import Session

pytestmark = pytest.mark.jsbsim


def _bare_runs():
    path = Path(__file__).resolve().parents[1] / "bench" / "bare_runs.py"
    spec = importlib.util.spec_from_file_location("bare_runs", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("aircraft, keys", [
    ("c172_roll", {"mass_kg": 1000.0, "oat_c": 25.0}),
    # above 3000 ft the manual leans on the brakes and then releases them: the re-flight must too
    ("c172m", {"pressure_altitude_m": 1524.0, "oat_c": 10.0}),
])
def test_a_recorded_run_is_flown_again_bare_for_its_steps(aircraft, keys):
    bare_runs = _bare_runs()
    session = Session(aircraft)
    with bare_runs.recording() as records:
        result = session.run(keys)
    (record,) = records
    assert record["aircraft"] == aircraft and record["keys"] == keys and record["aircraft_root"] is None
    assert record["n_steps"] == result.n_steps and record["climb_limit_s"] == session.climb_limit_s
    assert bare_runs._bare_run(record) > 0.0
    bare = bare_runs._session(record).fdm
    # JSBSim's clock: the same number of steps from the reset (the script's run-up included)
    assert bare["simulation/sim-time-sec"] == pytest.approx(result.n_steps / session.rate_hz, abs=1.5 / session.rate_hz)
    # the same case: the mass and the temperature offset the recorded run flew
    assert bare["inertia/mass-slugs"] == pytest.approx(session.fdm["inertia/mass-slugs"], rel=1e-12)
    assert bare["atmosphere/delta-T"] == session.fdm["atmosphere/delta-T"] != 0.0
    # the same flight: released, past the screen height, as far down the runway (one step's travel)
    assert bare["takeoff/phase"] == session.fdm["takeoff/phase"] == 5.0
    assert bare["position/from-start-neu-n-ft"] * units.FT_M == pytest.approx(
        session.fdm["position/from-start-neu-n-ft"] * units.FT_M, abs=1.0)
    assert bare["fcs/mixture-cmd-norm"] == session.fdm["fcs/mixture-cmd-norm"]
    # and the harness is itself again afterwards: a run converts its records as before
    assert Session("c172_roll").run({}).timehistory["t_s"].size > 100


def test_what_cannot_be_flown_again_is_refused():
    bare_runs = _bare_runs()
    session = Session("c172_roll")
    with bare_runs.recording() as records, pytest.raises(ValueError, match="conditions="):
        session.run(conditions=session.conditions({}))
    assert records == []
    assert Session.run.__name__ == "run"        # itself again after a refusal too
