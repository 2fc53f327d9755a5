"""``harness limit``: the document's section 8 question, how heavy for this runway.

Verified the only way that counts: by flying JSBSim at the answer (it fits) and 2 % beyond (it
does not), and by evaluating each hand method at its own answer (it gives the runway).
"""
import json

import clirun
import pytest

from analytic import METHODS, build_case
from harness.runner.batch import run_batch

pytestmark = pytest.mark.jsbsim


def _limit(*args):
    got = clirun.run(["limit", *args])
    return got.returncode, got.stdout, got.stderr


def _liftoff(keys, aircraft="c172m"):
    [o] = run_batch(aircraft, [keys], processes=1)
    assert o.ok and o.result.status == "ok", o.error or o.result.status
    return o.result.events["liftoff"]["s_m"]


def test_largest_mass_for_a_runway_flies_at_the_answer_and_not_2_percent_more():
    code, out, err = _limit("--available-m", "300", "--solve", "mass_kg", "--json")
    assert code == 0, err
    answer = json.loads(out)
    assert set(answer) == {"solve", "value", "s_m", "distance", "available_m", "factor", "runs", "methods", "envelope"}
    assert answer["solve"] == "mass_kg" and answer["available_m"] == 300.0 and answer["factor"] == 1.0
    m = answer["value"]
    assert 300.0 * (1 - 1e-3) <= answer["s_m"] <= 300.0      # to 0.1 % of the distance, on the safe side
    assert _liftoff({"mass_kg": m}) <= 300.0
    assert _liftoff({"mass_kg": 1.02 * m}) > 300.0
    # each hand method's answer is its own: at that mass it gives the runway (a: the document's model,
    # ending at the lift-off speed JSBSim had at its answer)
    for _method, by in answer["methods"].items():
        assert set(by) == {"document", "jsbsim"}
    assert answer["methods"]["eq23"]["document"] is not None and answer["methods"]["ode"]["jsbsim"] is not None
    # 300 m takes more than c172m's MTOW, 2300 lb (its profile, the 172M manual): the answer says so, and the
    # mass it may take off with is the MTOW, limited by it, not by the runway
    mtow_kg = 2300 * 0.45359237
    assert m > mtow_kg
    assert answer["envelope"] == {"mtow_kg": pytest.approx(mtow_kg), "within": False,
                                  "allowed": pytest.approx(mtow_kg), "limited_by": "MTOW"}



def test_the_command_says_when_the_runway_allows_more_than_the_mtow(monkeypatch):
    """The text ``harness limit`` prints for an answer above the MTOW (the answer given, not flown again)."""
    from harness.api import Limit
    from harness.commands import limit as command
    mtow_kg = 2300 * 0.45359237
    answer = {"solve": "mass_kg", "value": 1100.0, "s_m": 299.9, "distance": "liftoff", "available_m": 300.0,
              "factor": 1.0, "runs": [], "methods": {"note": "no hand methods here"},
              "envelope": {"mtow_kg": mtow_kg, "within": False, "allowed": mtow_kg, "limited_by": "MTOW"}}
    monkeypatch.setattr(command, "limit", lambda *a, **k: Limit("mass_kg", 1100.0, 299.9, {}, [], answer,
                                                                answer["envelope"]))
    code, text, _ = _limit("--available-m", "300", "--solve", "mass_kg")
    assert code == 0 and "above the MTOW: the runway allows 1100.00 kg" in text
    assert f"{mtow_kg:.2f} kg, limited by the MTOW, not the runway" in text
    # in the manual's units: the international pound (0.45359237 kg) and foot (0.3048 m)
    code, text, _ = _limit("--available-m", "300", "--solve", "mass_kg", "--units", "us")
    assert code == 0 and f"the largest mass_lb for a liftoff distance x 1 within {300 / 0.3048:g} ft" in text
    assert f": {1100 / 0.45359237:.2f} (JSBSim: {299.9 / 0.3048:.1f} ft" in text
    assert "mass 2300.00 lb; the mass it may take off with is 2300.00 lb, limited by the MTOW" in text


def test_a_factor_and_the_distance_to_50_ft():
    code, out, err = _limit("--available-m", "700", "--distance", "50ft", "--factor", "1.15",
                            "--solve", "oat_c", "--json")
    assert code == 0, err
    answer = json.loads(out)
    oat = answer["value"]
    [o] = run_batch("c172m", [{"oat_c": oat}], processes=1)
    assert 1.15 * o.result.events["screen_50ft"]["s_m"] <= 700.0
    [o2] = run_batch("c172m", [{"oat_c": oat + 2.0}], processes=1)
    assert 1.15 * o2.result.events["screen_50ft"]["s_m"] > 700.0
    assert "ground roll only" in answer["methods"]["note"]


def test_largest_tailwind():
    code, out, err = _limit("--available-m", "300", "--solve", "headwind_mps", "--json")
    assert code == 0, err
    wind = json.loads(out)["value"]
    assert wind < 0.0                                         # a tailwind
    assert _liftoff({"headwind_mps": wind}) <= 300.0
    assert _liftoff({"headwind_mps": wind * 1.02}) > 300.0


def test_hand_method_answers_solve_their_own_equation():
    # the document's and a method of one's own (the worked example, Anderson's Eq. (6.95)) alike
    import small_report

    from analytic import registry
    from harness.studies.limit import hand_answers
    [o] = run_batch("c172m", [{"mass_kg": 1000.0}], processes=1)
    registry.register(small_report.anderson())
    try:
        answers = hand_answers(o.result, "mass_kg", 280.0, 700.0, 1500.0)
    finally:
        registry.unregister("anderson")
    df = o.result.timehistory
    import numpy as np
    v_lof = float(df["vcas_mps"].iloc[int(np.searchsorted(df["t_s"].to_numpy(), o.result.events["liftoff"]["t_s"]))])
    c = o.result.conditions
    anderson = small_report.anderson()
    for method in ("eq5", "eq23", "ode", "anderson"):
        mass = answers[method]["document"]
        case = build_case(mass_kg=mass, mu=c.mu, headwind_mps=c.headwind_mps, pressure_altitude_m=c.pressure_altitude_m,
                          oat_c=c.oat_c, slope_deg=0.0, v_lof_mps=v_lof).case
        fn = anderson if method == "anderson" else METHODS[method]
        assert float(fn(case).s_m) == pytest.approx(280.0, rel=1e-5)


@pytest.mark.parametrize("args, message", [
    (("--available-m", "100", "--solve", "mass_kg"), "nothing fits"),
    (("--available-m", "5000", "--solve", "mass_kg"), "everything fits"),
])
def test_no_answer_is_said_plainly(args, message):
    code, out, _err = _limit(*args)
    assert code == 1 and message in out


@pytest.mark.parametrize("args, message", [
    (("--available-m", "-5", "--solve", "mass_kg"), "--available-m: must be > 0"),
    (("--available-m", "300", "--solve", "mass_kg", "--factor", "0.5"), "--factor: must be >= 1"),
    (("--available-m", "300", "--solve", "mass_kg", "--set", "mass_kg=900"), "--set mass_kg: it is the key"),
    (("--available-m", "300", "--solve", "mass_kg", "--set", "oat_c=99"), "oat_c: must lie in [-60, 60]"),
])
def test_bad_arguments_exit_2(args, message):
    code, _out, err = _limit(*args)
    assert code == 2 and message in err and "Traceback" not in err


def test_largest_tailwind_on_a_stock_model():
    # the stock c172p carries no v_R of its own: the tailwind range comes from the rotation speed its run used
    # (its no-wind roll is about half of 420 m, so a tailwind of some 14 m/s fills the runway)
    code, out, err = _limit("--aircraft", "c172p", "--available-m", "420", "--solve", "headwind_mps", "--json")
    assert code == 0, err
    wind = json.loads(out)["value"]
    assert wind < 0.0                                         # a tailwind
    assert _liftoff({"headwind_mps": wind}, "c172p") <= 420.0
    # as test_largest_tailwind: 2 % more does not fit
    assert _liftoff({"headwind_mps": wind * 1.02}, "c172p") > 420.0
