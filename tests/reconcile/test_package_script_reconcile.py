"""Take-off scripts reconciled as recorded: the package's T37.xml, and a user's own.

``scripts/T37.xml`` (the package's T-37 "taxi run") is everything a harness-flown run is not: it starts
moving at 3 m/s about 1 m above the runway on a heading of 150 deg, settles onto its gear, stops, spools
its engines up without brakes and flies off without rotation. Sources of the expectations: Newton's
laws (the thrust pushes the aircraft along its way and the rolling friction opposes it, so along the
runway the one is positive and the other negative), the user-script rules (docs/commands/run.md: the roll
starts from the last rest; the nose wheel leaves the runway once, before lift-off) and the code-to-code bound
(docs/accuracy.md)
((b)'s reference ODE within 1 % of JSBSim's v_LOF crossing).
"""
import jsbsim
import numpy as np
import pytest

from harness.reconcile.compare import compare_many, gap_budget

pytestmark = pytest.mark.jsbsim

T37 = f"{jsbsim.get_default_root_dir()}/scripts/T37.xml"


@pytest.fixture(scope="module")
def t37():
    from harness.sim.flight.script_session import ScriptSession
    with ScriptSession(T37) as session:
        yield session.run({})


def test_forces_along_a_runway_that_is_not_north(t37):
    """Heading 150 deg: thrust along the runway > 0 and gear force < 0 through the roll."""
    ev = t37.events
    df = t37.timehistory
    roll = df[(df.t_s > 1.0) & (df.t_s < ev["nose_off"]["t_s"])]
    assert len(roll) > 100
    assert (roll.thrust_along_n > 0).all() and (roll.gear_fx_n < 0).all()


def test_the_roll_starts_from_the_last_rest_and_the_nose_leaves_once(t37):
    ev = t37.events
    df = t37.timehistory
    # at brake release the aircraft is at rest (the recorder's 0.5 m/s "rolling" threshold not yet passed)
    assert abs(np.interp(0.0, df.t_s, df.vg_mps)) < 0.5
    assert ev.get("first_liftoff") is None          # the settling at the start is not a hop
    # the nose wheel leaves the runway before lift-off, late in the roll (a fly-off: no rotation)
    assert ev["rotation"] is None
    assert 0.5 * ev["liftoff"]["t_s"] < ev["nose_off"]["t_s"] <= ev["liftoff"]["t_s"]


def test_b_reconciles_the_fly_off_within_one_percent(t37):
    """v_LOF is the script's v_R, the airspeed where its nose wheel left the runway, as a harness-flown run's."""
    df, ev = t37.timehistory, t37.events
    assert t37.conditions.v_lof_cas_mps == pytest.approx(np.interp(ev["nose_off"]["t_s"], df.t_s, df.vcas_mps))
    assert ev["v_lof_crossing"]["t_s"] == pytest.approx(ev["nose_off"]["t_s"], abs=1.0 / t37.rate_hz)
    [got] = compare_many([t37])
    assert got.ok, got.reasons
    budget = gap_budget(t37, got.matched)
    assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01)


def test_a_users_script_on_its_own_heading_reconciles_and_names_how_it_rolled():
    """tests/data/own_takeoff_pa28_heading150.xml (written for this test, as a user brings a script): the
    package's pa28 on its reset00 runway heading of 150 deg, the script's own pilot. With no roll control on
    the runway its right main wheel leaves the runway late in the roll; (b) reads the roll on the other
    wheels, says so, and lands within 1 % (the code-to-code bound, docs/accuracy.md)."""
    from pathlib import Path

    from harness.sim.flight.script_session import ScriptSession
    script = Path(__file__).resolve().parents[1] / "data" / "own_takeoff_pa28_heading150.xml"
    with ScriptSession(script) as session:
        run = session.run({})
    assert run.status == "ok", run.status
    [got] = compare_many([run])
    assert got.ok, got.reasons
    assert any("other than right_main" in n for n in got.notes)
    budget = gap_budget(run, got.matched)
    assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01)
