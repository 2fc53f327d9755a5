"""A run that says it took off has taken off.

Each check of ``harness.sim.record.timehistory.run_checks`` on a forced failure and on a clean run:
a steering fault (the heading hold commanded 40 deg off the runway) drives c172_roll off
the runway; it must come back as "not a take-off" with the reason, exit 1 from the CLI,
and as a failed case in a batch. The bounds are the runway's (ICAO Annex 14: an 18 m code 1
runway, 9 m either side of the centre line) and the event order of a take-off.
"""
import json

import numpy as np
import pandas as pd
import pytest

from harness.io.output import write_run
from harness.sim.flight.session import Session
from harness.sim.record.timehistory import RUNWAY_HALF_WIDTH_M, run_checks

pytestmark = pytest.mark.jsbsim
FAULT = {"ap/pilot/psi-cmd-deg": 40.0}   # the steering fault: the heading hold 40 deg off the runway's


@pytest.fixture(scope="module")
def veered_off():
    session = Session("c172_roll", properties=FAULT)
    yield session.run({})
    session.close()


def test_a_clean_take_off_passes_every_check(base_run):
    checks = base_run.checks
    assert checks["broken"] == [] and base_run.status == "ok"
    assert checks["max_lateral_m"] < 0.5 and checks["max_heading_change_deg"] < 1.0
    assert checks["min_ground_speed_mps"] >= -0.01 and not checks["touched_again"]


def test_a_steering_fault_is_not_a_take_off(veered_off, tmp_path):
    checks = veered_off.checks
    assert checks["max_lateral_m"] > RUNWAY_HALF_WIDTH_M
    assert checks["max_heading_change_deg"] > 30.0
    assert veered_off.status.startswith("not a take-off: ")
    assert "off the centre line before lift-off" in veered_off.status
    write_run(veered_off, tmp_path)
    run = json.loads((tmp_path / "run.json").read_text())
    assert run["status"] == veered_off.status and run["checks"]["broken"] == checks["broken"]


def _synthetic(t, vg, lateral=0.0, psi=0.0, wow=1.0):
    return pd.DataFrame({"t_s": t, "vg_mps": vg, "vcas_mps": vg, "lateral_m": lateral + 0 * t, "psi_rad": psi + 0 * t,
                         "wow": wow + 0 * t, "alpha_deg": 5.0 + 0 * t})


def test_reversed_ground_speed_touch_down_and_event_order():
    # checks that need no JSBSim: a ground speed that turns negative, a wheel that touches after
    # lift-off, a 50 ft crossing before lift-off
    t = np.linspace(-1.0, 20.0, 211)
    df = _synthetic(t, np.where(t < 5, t, 10 - t))
    events = {"brake_release": {"t_s": 0.0, "s_m": 0.0}, "liftoff": None}
    assert any("reversed" in b for b in run_checks(df, events)["broken"])
    df = _synthetic(t, t, wow=np.where((t > 10) & (t < 11), 1.0, np.where(t > 8, 0.0, 1.0)))
    events = {"brake_release": {"t_s": 0.0, "s_m": 0.0}, "liftoff": {"t_s": 8.0, "s_m": 100.0},
              "screen_50ft": {"t_s": 15.0, "s_m": 300.0}}
    df["h_agl_m"] = np.where((t > 8) & (t < 10), 0.5, 0.0)
    broken = run_checks(df, events)["broken"]
    assert len(broken) == 1 and broken[0].startswith("a wheel touched the runway again after lift-off (it rose 0.50 m")
    events["screen_50ft"] = {"t_s": 7.0, "s_m": 90.0}
    df = _synthetic(t, t, wow=np.where(t > 8, 0.0, 1.0))
    df["h_agl_m"] = 0.0 * t
    assert any(b.startswith("events out of order: screen_50ft") for b in run_checks(df, events)["broken"])


def test_cli_says_why_and_exits_1(tmp_path):
    # the same fault in a user's modified copy of the model (--root): one line, exit 1
    import shutil

    import clirun

    from harness.sim.model.aircraft import REPO_ROOT
    root = tmp_path / "root"
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO_ROOT / folder, root / folder)
    xml = root / "aircraft" / "c172_roll" / "c172_roll.xml"
    xml.write_text(xml.read_text().replace('<system file="takeoff_pilot">',
                   '<system file="takeoff_pilot">\n    <property value="40.0"> ap/pilot/psi-cmd-deg </property>', 1))
    got = clirun.run(["run", "--aircraft", "c172_roll", "--out", tmp_path / "out", "--root", root])
    assert got.returncode == 1, got.stderr
    lines = got.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("harness run: not a take-off: ") and "Traceback" not in got.stderr


def test_batch_shows_it_failed_with_the_reason(veered_off, monkeypatch):
    from harness.reconcile import matrix
    from harness.runner.batch import CaseOutcome
    monkeypatch.setattr(matrix, "run_batch", lambda aircraft, cases, **kw: [CaseOutcome(0, cases[0], veered_off)])
    results = matrix.run_matrix([matrix.Case("c172_roll", "concrete", 0.0)], processes=1)
    assert not results[0].ok and results[0].error == veered_off.status
    frame = matrix.cases_frame(results)
    assert list(frame.method) == ["failed"] and frame.error.iloc[0].startswith("not a take-off: ")


def test_hot_high_uphill_climb_out_is_a_clean_take_off():
    # lift-off below the climb speed (1500 m, 30 C, grass, 2 m/s tailwind): the pilot keeps the
    # rotation attitude instead of pushing the nose down, so no wheel touches again; and the slope's
    # weight component (m g sin 1 deg) stops acting once the aircraft has left the runway
    session = Session("c172m")
    result = session.run({"pressure_altitude_m": 1500.0, "oat_c": 30.0, "slope_deg": 1.0, "mass_kg": 1000.0,
                          "surface": "grass", "headwind_mps": -2.0})
    assert result.status == "ok", result.status
    assert not result.checks["touched_again"] and result.events["screen_50ft"] is not None
    fdm = session.fdm
    weight_component_lbf = 1000.0 / 0.45359237 * np.sin(np.radians(1.0))
    assert fdm["external_reactions/slope/weight-component-lbs"] == pytest.approx(weight_component_lbf, rel=1e-3)
    assert fdm["gear/wow"] == 0 and fdm["forces/fbx-external-lbs"] == 0.0
