"""Every case key of a JSBSim run moves the take-off the physical way; batches and bad input.

Directions (document section 8): s_G grows with mass, friction, uphill slope, temperature,
pressure altitude, v_LOF and tailwind; it shrinks with headwind. Flown as one batch on all
cores, which also checks that a batch returns what single runs return.
"""

import clirun
import numpy as np
import pytest

from analytic.atmosphere import density_kgm3
from harness.runner.batch import run_batch
from harness.sim.flight.session import Session

pytestmark = pytest.mark.jsbsim

PERTURBED = [
    ({"mass_kg": 1143.0}, +1),
    ({"surface": "grass"}, +1),
    ({"mu": 0.03}, +1),
    ({"headwind_mps": 5.0}, -1),
    ({"headwind_mps": -3.0}, +1),
    ({"slope_deg": 1.5}, +1),
    ({"slope_deg": -1.5}, -1),
    ({"oat_c": 35.0}, +1),
    ({"pressure_altitude_m": 1000.0}, +1),
    ({"v_lof_mps": 30.0}, +1),
]


@pytest.fixture(scope="module")
def batch():
    return run_batch("c172_roll", [{}] + [keys for keys, _ in PERTURBED] + [{"mass_kg": -5.0}], processes=2)


@pytest.mark.parametrize("index", range(len(PERTURBED)), ids=[str(k) for k, _ in PERTURBED])
def test_each_key_moves_the_roll_the_physical_way(batch, index):
    base, case = batch[0].result, batch[index + 1].result
    keys, sign = PERTURBED[index]
    for event in ("v_lof_crossing", "liftoff"):
        change = case.events[event]["s_m"] - base.events[event]["s_m"]
        assert sign * change > 0.5, (keys, event, change)


def test_batch_returns_what_a_single_run_returns(batch):
    single = Session("c172_roll").run({"surface": "grass"})
    assert batch[2].keys == {"surface": "grass"}
    assert batch[2].result.events["liftoff"]["s_m"] == pytest.approx(single.events["liftoff"]["s_m"], rel=1e-7)


def test_a_failed_case_is_reported_and_the_others_go_on(batch):
    failed = batch[-1]
    assert not failed.ok and "mass_kg: must be > 0" in failed.error
    assert all(o.ok for o in batch[:-1])


def test_jsbsim_air_is_the_isa_at_the_pressure_altitude(batch):
    # ICAO: p(PA) of the standard atmosphere, the case's OAT, ideal gas law (analytic.atmosphere);
    # the CG where JSBSim samples the air stands 1.2 m above the runway (0.015 % less dense)
    for outcome in (batch[8], batch[9]):
        c, df = outcome.result.conditions, outcome.result.timehistory
        rho = df.loc[df["t_s"].abs().idxmin(), "rho_kgm3"]
        assert rho == pytest.approx(float(density_kgm3(c.pressure_altitude_m, c.oat_c)), rel=3e-4)


def harness(*args):
    proc = clirun.run(args)
    return proc.returncode, proc.stdout, proc.stderr


def test_cli_run_writes_the_time_history_and_events(tmp_path):
    import json

    import pandas as pd
    code, out, err = harness("run", "--out", str(tmp_path), "--set", "surface=grass")
    assert code == 0, err
    df = pd.read_csv(tmp_path / "timehistory.csv")
    for column in ("t_s", "vg_mps", "vcas_mps", "vtas_mps", "s_m", "thrust_n", "drag_n", "lift_n",
                   "gear_fx_n", "gear_fz_n", "alpha_deg", "theta_deg", "rpm", "h_agl_m",
                   "wow_nose", "wow_left_main", "wow_right_main"):
        assert column in df.columns
    events = json.loads((tmp_path / "events.json").read_text())
    assert set(events) >= {"brake_release", "v_lof_crossing", "nose_off", "liftoff", "screen_50ft"}
    assert "liftoff" in out and "JSBSim" not in err


def test_cli_compare_runs_the_stock_c172p():
    code, out, err = harness("compare", "--aircraft", "c172p", "--set", "mass_kg=1043")
    assert code == 0, err
    assert "c172p" in out and "Eq. (23)" in out and "gap between" in out


@pytest.mark.parametrize("keys", [{}, {"mass_kg": 1043.0}, {"pressure_altitude_m": 1828.8, "oat_c": 30.0,
                                                             "surface": "grass", "headwind_mps": -2.0}])
def test_c172p_holds_the_centre_line(keys):
    # within 3 m of the centre line to lift-off. Its rudder and its steering turn the nose
    # opposite ways for the same input; with one sense for both it left the runway (10 m, 36 deg)
    result = Session("c172p").run(keys)
    assert result.status == "ok", result.status
    assert result.checks["max_lateral_m"] < 3.0 and result.checks["max_heading_change_deg"] < 5.0


def test_stock_output_files_are_never_opened(tmp_path, monkeypatch):
    # c172x's own <output> (JSBout172B.csv in the working directory) is removed before JSBSim loads it
    monkeypatch.chdir(tmp_path)
    session = Session("c172x")
    session.run({"mass_kg": 1043.0})
    session.run({"mass_kg": 1043.0})     # JSBSim reopens outputs at every reset
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("args, code, message", [
    (("run", "--out", "{tmp}", "--aircraft", "b747"), 2, "unknown aircraft 'b747'"),
    (("run", "--out", "{tmp}", "--set", "mass_kg=-100"), 2, "mass_kg: must be > 0"),
    (("run", "--out", "{tmp}", "--set", "cd0=0.05"), 2, "cd0: not a condition of a JSBSim run"),
    (("run", "--out", "{tmp}", "--case", "{tmp}/bad.toml"), 2, "not valid TOML"),
    (("run", "--out", "{tmp}", "--set", "mu=0.4"), 1, "NO LIFT-OFF"),
    (("run", "--out", "{tmp}", "--aircraft", "c172p", "--set", "slope_deg=1"), 2, "has no slope force"),
    # bad run conditions, one line and exit 2 before JSBSim runs
    (("run", "--out", "{tmp}", "--set", "oat_c=200"), 2, "oat_c: must lie in [-60, 60], got 200"),
    (("run", "--out", "{tmp}", "--set", "oat_c=-90"), 2, "oat_c: must lie in [-60, 60], got -90"),
    (("run", "--out", "{tmp}", "--set", "headwind_mps=-30"), 2,
     "headwind_mps: a tailwind of 30.00 m/s is at or beyond v_LOF"),
    (("run", "--out", "{tmp}", "--set", "slope_deg=30"), 2, "slope_deg: must lie in [-10, 10], got 30"),
    (("run", "--out", "{tmp}", "--aircraft", "c172m", "--set", "mass_kg=400"), 2,
     "mass_kg: 400 kg is below the empty aircraft with a pilot (715.3 kg)"),   # 1387 + 190 lb
    (("run", "--out", "{tmp}", "--set", "mass_kg=2000"), 2, "mass_kg: 2000 kg is far above the maximum take-off mass"),
    (("compare", "--aircraft", "c172m", "--set", "oat_c=61"), 2, "oat_c: must lie in [-60, 60]"),
])
def test_cli_bad_input(tmp_path, args, code, message):
    (tmp_path / "bad.toml").write_text("mass_kg = = 3\n")
    got, out, err = harness(*(a.format(tmp=tmp_path) for a in args))
    assert got == code, (out, err)
    assert message in out + err
    assert "Traceback" not in err


def _copy_root(tmp_path):
    import shutil

    from harness.sim.model.aircraft import REPO_ROOT
    root = tmp_path / "root"
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO_ROOT / folder, root / folder)
    return root


@pytest.mark.parametrize("aircraft, name, old, new", [
    ("c172_roll", "c172_roll.xml", '<metrics file="metrics"/>', '<metrics file="metrics">'),
    ("c172_roll", "gear.xml", "</ground_reactions>", "</ground_reaction>"),
    ("c172m", "gear.xml", "</ground_reactions>", "</ground_reaction>"),   # shared: c172m's too
    ("c172m", "polar.xml", "<aerodynamics>", "<aerodynamics"),
])
def test_cli_malformed_aircraft_xml(tmp_path, aircraft, name, old, new):
    root = _copy_root(tmp_path)
    xml = root / "aircraft" / "c172_roll" / name
    assert old in xml.read_text()
    xml.write_text(xml.read_text().replace(old, new, 1))
    code, _, err = harness("run", "--aircraft", aircraft, "--out", str(tmp_path / "out"), "--root", str(root))
    assert code == 2 and "malformed XML" in err and name in err and "Traceback" not in err


def test_cli_missing_engine_file(tmp_path):
    root = _copy_root(tmp_path)
    (root / "engine" / "prop_DTM7553.xml").unlink()
    code, _, err = harness("run", "--aircraft", "c172m", "--out", str(tmp_path / "out"), "--root", str(root))
    assert code == 2 and "thruster file 'prop_DTM7553': not found" in err and "Traceback" not in err


def test_compare_hot_high_heavy_uphill_tailwind_grass():
    # a what-if at the edge: the m-file model (a) cannot lift off here (Gagg-Ferrar lapse, section 8
    # "hot and high"), JSBSim can; the comparison reports both instead of failing, and the matched
    # ODE (b) still meets JSBSim, with a tailwind (signed airspeed v_G + v_W, document section 5)
    from harness.reconcile.compare import compare
    result = Session("c172_roll").run({"pressure_altitude_m": 1500.0, "oat_c": 30.0, "slope_deg": 1.0,
                                       "mass_kg": 1000.0, "surface": "grass", "headwind_mps": -2.0})
    table, _ = compare(result)
    doc_ode = table[(table.method == "ode") & (table.thrust_model == "document")].iloc[0]
    assert np.isnan(doc_ode.s_m) and "never lifts off" in doc_ode.note
    ode_b = table[(table.method == "ode") & (table.thrust_model == "jsbsim")].iloc[0]
    assert abs(ode_b.ds_vs_crossing_pct) < 1.0


def test_a_session_is_a_context_manager_that_removes_its_sandbox():
    # the loaded model's files live in a sandbox folder of its own (JSBSim's output, a user's script copy):
    # gone when the block ends, normally or by an exception
    from pathlib import Path
    with Session("c172_roll") as session:
        sandbox = Path(session._sandbox.name)
        assert sandbox.is_dir()
    assert not sandbox.exists()
    with pytest.raises(RuntimeError, match="inside"), Session("c172_roll") as session:
        sandbox = Path(session._sandbox.name)
        raise RuntimeError("inside")
    assert not sandbox.exists()
