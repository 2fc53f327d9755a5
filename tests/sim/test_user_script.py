"""A user's own JSBSim take-off script under the harness (``--script``).

The script is the project's own, written for this test (``tests/data/own_takeoff_c172x.xml``: the
jsbsim package's c172x, its own initial condition, engine start, brakes, pitch and heading holds
and an output file). Sources: the run checks, the code-to-code bound (docs/accuracy.md), and the
rules of --script (docs/commands/run.md, "Your own take-off script": keys the script decides are refused by
name; nothing written outside --out).
"""
import shutil
from pathlib import Path

import clirun
import numpy as np
import pandas as pd
import pytest

pytestmark = pytest.mark.jsbsim

SCRIPT = Path(__file__).resolve().parents[1] / "data" / "own_takeoff_c172x.xml"


def _cli(*args, cwd=None):
    got = clirun.run(args, cwd=cwd)
    return got.returncode, got.stdout, got.stderr


def test_a_users_script_flies_as_written_and_the_hand_methods_take_its_run():
    from harness.reconcile.compare import compare, gap_budget
    from harness.sim.flight.script_session import ScriptSession
    session = ScriptSession(SCRIPT)
    assert session.profile.name == "c172x" and session.pilot_parameters == {}   # its own pilot, no generic one
    result = session.run({"mass_kg": 1000.0})
    assert result.status == "ok", result.status
    ev = result.events
    assert ev["rotation"] is None                        # the script latches nothing; the harness finds the rest
    assert 0.0 < ev["v_lof_crossing"]["s_m"] <= ev["liftoff"]["s_m"] + 0.5 < ev["screen_50ft"]["s_m"]
    # v_LOF of the hand methods is the script's v_R: the calibrated airspeed where the nose wheel left the runway
    df = result.timehistory
    assert result.conditions.v_lof_cas_mps == pytest.approx(np.interp(ev["nose_off"]["t_s"], df.t_s, df.vcas_mps))
    assert ev["nose_off"]["t_s"] < ev["liftoff"]["t_s"]
    _table, cases = compare(result)
    budget = gap_budget(result, cases["jsbsim"])
    assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01)
    session.close()


@pytest.mark.parametrize("key, message", [
    ("v_lof_mps=30", "v_lof_mps: not with --script: the script's own pilot decides the rotation"),
    ("pressure_altitude_m=500", "pressure_altitude_m: not with --script: the script's initial condition"),
    ("slope_deg=1", "slope_deg: not with --script"),
])
def test_keys_the_script_decides_are_refused_by_name(key, message):
    code, _out, err = _cli("run", "--script", SCRIPT, "--set", key, "--out", "unused")
    assert code == 2 and message in err and "Traceback" not in err


def test_a_key_whose_property_the_script_sets_is_refused(tmp_path):
    windy = tmp_path / "windy.xml"
    windy.write_text(SCRIPT.read_text().replace(
        '<set name="fcs/throttle-cmd-norm" value="1.0"/>',
        '<set name="fcs/throttle-cmd-norm" value="1.0"/>\n'
        '      <set name="atmosphere/wind-north-fps" value="-10"/>', 1))
    code, _out, err = _cli("compare", "--script", windy, "--set", "headwind_mps=3")
    assert code == 2 and "headwind_mps: the script windy.xml sets it itself (atmosphere/wind-north-fps)" in err


def test_a_script_that_never_leaves_the_ground_exits_1_in_one_line(tmp_path):
    idle = tmp_path / "idle.xml"
    idle.write_text(SCRIPT.read_text().replace('<set name="fcs/throttle-cmd-norm" value="1.0"/>',
                                               '<set name="fcs/throttle-cmd-norm" value="0.2"/>', 1))
    code, _out, err = _cli("run", "--script", idle, "--out", tmp_path / "out")
    lines = err.strip().splitlines()
    assert code == 1 and len(lines) == 1 and "never left the ground" in lines[0] and "idle.xml" in lines[0]


def test_nothing_the_script_writes_lands_outside_out(tmp_path):
    scripts, work = tmp_path / "scripts", tmp_path / "work"
    scripts.mkdir()
    work.mkdir()
    shutil.copy(SCRIPT, scripts / SCRIPT.name)
    code, out, err = _cli("run", "--script", scripts / SCRIPT.name, "--set", "mass_kg=1000", "--out",
                          tmp_path / "out", cwd=work)
    assert code == 0, err
    assert list(work.iterdir()) == [] and [p.name for p in scripts.iterdir()] == [SCRIPT.name]
    # what the script asked for is kept inside --out, whole: its own log at 10 Hz from load to its end
    # (tests/data/own_takeoff_c172x.xml: <output name="own_takeoff_log.csv" rate="10">, <run end="70.0">),
    # and its aircraft file's (c172x.xml: JSBout172B.csv)
    kept = tmp_path / "out" / "script-output"
    assert sorted(p.name for p in kept.iterdir()) == ["JSBout172B.csv", "own_takeoff_log.csv"]
    log = pd.read_csv(kept / "own_takeoff_log.csv")
    assert len(log) == pytest.approx(70 * 10, abs=2) and log["Time"].iloc[-1] == pytest.approx(70.0, abs=0.2)
    assert "script-output/own_takeoff_log.csv" in out
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["events.json", "run.json", "script-output",
                                                                    "timehistory.csv"]


def test_two_runs_of_one_case_give_the_same_numbers_and_each_its_outputs():
    from harness.sim.flight.script_session import ScriptSession
    session = ScriptSession(SCRIPT)
    first, second = (session.run({"mass_kg": 1000.0}) for _ in range(2))
    session.close()
    assert first.events == second.events
    assert first.script_outputs.keys() == second.script_outputs.keys() == {"JSBout172B.csv", "own_takeoff_log.csv"}
    assert first.script_outputs == second.script_outputs


def test_the_keys_the_script_leaves_open_apply(tmp_path):
    # oat_c and mass_kg act on a script's run as on the harness's own: hotter air and more mass, a longer roll
    # (section 8); JSBSim's air is at the OAT asked (a reset re-initialises the temperature bias, so the case is
    # applied after it)
    from harness.sim.flight.script_session import ScriptSession
    session = ScriptSession(SCRIPT)
    base = session.run({"mass_kg": 1000.0})
    hot = session.run({"mass_kg": 1000.0, "oat_c": 35.0})
    heavy = session.run({"mass_kg": 1100.0})
    session.close()
    assert hot.status == base.status == heavy.status == "ok"
    assert hot.events["liftoff"]["s_m"] > base.events["liftoff"]["s_m"]
    assert heavy.events["liftoff"]["s_m"] > base.events["liftoff"]["s_m"]
    assert hot.conditions.oat_c == 35.0 and heavy.flown_mass_kg == pytest.approx(1100.0, abs=0.5)
    assert hot.timehistory["rho_kgm3"].iloc[0] < base.timehistory["rho_kgm3"].iloc[0]


def test_a_script_on_an_aircraft_with_stall_ratio_speeds_flies(tmp_path):
    # profiles/c310.toml gives stall ratios; under a user's script the script flies its own speeds
    from harness.sim.flight.script_session import ScriptSession
    script = tmp_path / "c310_own.xml"
    # the package's c310 folder has reset00.xml (on the runway), not c172x's reset_at_rest
    script.write_text(SCRIPT.read_text().replace('<use aircraft="c172x" initialize="reset_at_rest"/>',
                                                 '<use aircraft="c310" initialize="reset00"/>', 1))
    session = ScriptSession(script)
    assert session.technique is not None and session.conditions({}).v_screen_cas_mps is None
    session.close()


def test_whatif_flies_a_users_script_over_a_grid(tmp_path):
    import pandas as pd
    code, _out, err = _cli("whatif", "--script", SCRIPT, "--grid", "mass_kg=980,1000", "--out", tmp_path / "wi",
                          "--processes", "1")
    assert code == 0, err
    frame = pd.read_csv(tmp_path / "wi" / "whatif.csv")
    assert set(frame["mass_kg"]) == {980.0, 1000.0}
    assert {"jsbsim", "document"} <= set(frame["thrust_model"])


def test_a_script_for_another_aircraft_or_malformed_is_refused(tmp_path):
    code, _out, err = _cli("run", "--script", SCRIPT, "--aircraft", "c172p", "--out", tmp_path / "o")
    assert code == 2 and "the script" in err and "flies c172x, not c172p" in err
    bad = tmp_path / "bad.xml"
    bad.write_text(SCRIPT.read_text().replace("</runscript>", "</runscrip>"))
    code, _out, err = _cli("run", "--script", bad, "--out", tmp_path / "o")
    assert code == 2 and "bad.xml: malformed XML" in err and "Traceback" not in err
