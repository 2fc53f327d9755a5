"""The c172_roll JSBSim model and its scripted take-off (marked jsbsim: each test flies JSBSim).

Sources: the document's m-file (m = 1043 kg, S = 16.3 m^2, b = 10.97 m, mu = 0.02,
C_L = C_L0 + 2 pi alpha, Eqs. 9-10), Table 2 (grass 0.05), and physical laws (static
equilibrium, Coulomb rolling friction), as each test says.
"""
import numpy as np
import pandas as pd
import pytest

from analytic.atmosphere import G0_MPS2
from harness.sim.flight.session import Session

pytestmark = pytest.mark.jsbsim


def _roll(df, v_min=0.0):
    """Rows of the ground roll (brake release to rotation), above a ground speed."""
    return df[(df["phase"] == 2) & (df["vg_mps"] > v_min)]


def test_model_figures_are_the_documents(base_run):
    m = base_run.model
    assert m.mass_kg == pytest.approx(1043.0, abs=0.01)      # m-file: m = 1043 kg (MTOW)
    assert m.wing_area_m2 == pytest.approx(16.3, rel=1e-6)   # m-file: S = 16.3
    assert m.span_m == pytest.approx(10.97, rel=1e-6)        # m-file: b = 10.97
    assert m.mu == 0.02                                      # Table 2 / m-file: concrete 0.02
    assert (m.polar.cl0, m.polar.cd0, m.polar.oswald_e) == (0.2, 0.1, 0.74)    # m-file: CL0, CD0, e


def test_standing_on_the_gear_the_wheels_carry_the_weight(base_run):
    # static equilibrium after the ground trim, throttle closed (sim time 0.6-0.95 s)
    df = base_run.timehistory
    t_sim = df["t_s"] - df["t_s"].iloc[0]
    at_rest = df[(df["phase"] == 0) & (t_sim > 0.6) & (t_sim < 0.95)]
    weight = base_run.model.mass_kg * G0_MPS2
    # 0.5 % bound (docs/accuracy.md); Earth's rotation relieves 0.06 % of m g0 at 52 deg N, inside it
    np.testing.assert_allclose(at_rest["gear_fz_n"], weight, rtol=5e-3)
    assert np.all(np.abs(at_rest["vg_mps"]) < 0.05)   # at rest but for the settling on the springs


def test_wing_stands_at_the_documents_attitude_and_height(base_run):
    roll = _roll(base_run.timehistory, 5.0)
    assert roll["alpha_wing_deg"].mean() == pytest.approx(5.0, abs=0.05)   # m-file: alpha = 5 deg
    assert roll["h_wing_m"].mean() == pytest.approx(1.8, abs=0.03)         # m-file: h = 1.8 m


@pytest.mark.parametrize("surface, mu", [("concrete", 0.02), ("grass", 0.05)])
def test_low_speed_gear_friction_is_mu(surface, mu):
    # Coulomb rolling friction, Eq. (3): along-runway gear force / normal force = mu (Table 2)
    session = Session("c172_roll")
    df = session.run({"surface": surface}).timehistory
    low = _roll(df, 1.0)
    low = low[low["vg_mps"] < 5.0]
    ratio = -low["gear_fx_n"] / low["gear_fz_n"]
    np.testing.assert_allclose(ratio, mu, rtol=0.02)


def test_roll_lift_and_drag_are_the_model_polar(base_run):
    # L/(qS), D/(qS) against C_L = C_L0 + 2 pi alpha_wing and Eqs. (9)-(10) at the recorded
    # attitude and wing height, computed here from the model's figures
    m = base_run.model
    roll = _roll(base_run.timehistory)
    roll = roll[roll["qbar_pa"] > 50.0]
    qs = roll["qbar_pa"] * m.wing_area_m2
    cl = m.polar.cl0 + 2 * np.pi * np.radians(roll["alpha_wing_deg"])
    x = (16 * roll["h_wing_m"] / m.span_m) ** 2
    cd = m.polar.cd0 + x / (1 + x) * cl ** 2 / (np.pi * m.polar.oswald_e * m.span_m ** 2 / m.wing_area_m2)
    np.testing.assert_allclose(roll["lift_n"] / qs, cl, rtol=0.01)
    np.testing.assert_allclose(roll["drag_n"] / qs, cd, rtol=0.01)


def test_event_order(base_run):
    e = base_run.events
    assert e["brake_release"]["t_s"] == 0.0 and e["brake_release"]["s_m"] == 0.0
    assert e["v_lof_crossing"]["t_s"] <= e["liftoff"]["t_s"] <= e["screen_50ft"]["t_s"]
    assert e["v_lof_crossing"]["s_m"] <= e["liftoff"]["s_m"] <= e["screen_50ft"]["s_m"]
    assert e["nose_off"]["t_s"] < e["liftoff"]["t_s"]
    assert base_run.status == "ok"


def test_distance_is_along_the_runway_from_brake_release(base_run):
    df = base_run.timehistory
    roll = df[df["t_s"] >= 0]
    # s is the integral of the ground speed (trapezoid), not a geodesic distance from the start
    s_int = np.concatenate([[0.0], np.cumsum(np.diff(roll["t_s"]) * 0.5
                                             * (roll["vg_mps"].values[1:] + roll["vg_mps"].values[:-1]))])
    np.testing.assert_allclose(roll["s_m"], s_int, atol=0.05)
    assert abs(roll[roll["wow"] > 0.5]["lateral_m"]).max() < 0.5   # straight down the centre line


def test_same_inputs_give_an_identical_time_history(base_run):
    # a freshly loaded model flies the same case bit for bit
    again = Session("c172_roll").run({})
    pd.testing.assert_frame_equal(again.timehistory, base_run.timehistory, check_exact=True)


def test_a_reset_session_reproduces_a_fresh_load(base_run):
    # batches reuse one FDM; JSBSim's reset leaves ~1e-8 ft of the previous case in the gear
    # contact, so the events agree to 1e-7 relative rather than to the last bit
    session = Session("c172_roll")
    session.run({"surface": "grass", "mass_kg": 950.0, "pressure_altitude_m": 1000.0})
    after_reset = session.run({})
    for name in ("v_lof_crossing", "nose_off", "liftoff", "screen_50ft"):
        for key in ("t_s", "s_m"):
            assert after_reset.events[name][key] == pytest.approx(base_run.events[name][key], rel=1e-7), name


def test_rate_independence_120_vs_960_hz(base_run):
    fine = Session("c172_roll", rate_hz=960.0).run({})
    s120, s960 = base_run.events["v_lof_crossing"]["s_m"], fine.events["v_lof_crossing"]["s_m"]
    assert s120 == pytest.approx(s960, rel=5e-3)   # within 0.5 % (docs/accuracy.md)


def test_matched_ode_reproduces_jsbsim_to_the_v_lof_crossing(base_run):
    # the harness's proof: with JSBSim's own thrust curve, polar and mu the tight ODE
    # lands within 1 % of JSBSim's distance to the v_LOF crossing
    from harness.reconcile.compare import compare, gap_budget
    table, cases = compare(base_run)
    ode = table[(table.method == "ode") & (table.thrust_model == "jsbsim")].iloc[0]
    assert abs(ode["ds_vs_crossing_pct"]) < 1.0, table
    budget = gap_budget(base_run, cases["jsbsim"])
    parts = budget["from_aero_coefficients_m"] + budget["from_gear_friction_m"] + budget["from_non_quasi_steady_m"]
    assert budget["ode_matched_m"] + parts == pytest.approx(budget["jsbsim_m"], rel=1e-12)


@pytest.mark.parametrize("aircraft", ["c172p", "c172x"])
def test_stock_aircraft_fly_the_same_script(aircraft):
    # the jsbsim package's models, loaded from the package, at the document's 1043 kg
    from harness.reconcile.compare import compare
    r = Session(aircraft).run({"mass_kg": 1043.0})
    e = r.events
    assert r.flown_mass_kg == pytest.approx(1043.0, rel=1e-6)   # JSBSim converts lb to slug with its own g
    assert e["v_lof_crossing"]["s_m"] < e["liftoff"]["s_m"] < e["screen_50ft"]["s_m"]
    assert e["nose_off"]["t_s"] < e["liftoff"]["t_s"]
    th = r.timehistory
    to_vlof = th[(th.t_s >= 0) & (th.t_s <= e["v_lof_crossing"]["t_s"])]
    to_lof = th[(th.t_s >= 0) & (th.t_s <= e["liftoff"]["t_s"])]
    # the directional pilot holds the centre line while the nose wheel steers, and keeps the
    # aircraft within the 15 m half-width of a 30 m runway on the rudder alone after nose-off
    assert abs(to_vlof["lateral_m"]).max() < 3.0
    assert abs(to_lof["lateral_m"]).max() < 15.0
    # the matched ODE also meets these independent models, which are not of the document's form
    table, _ = compare(r)
    ode = table[(table.method == "ode") & (table.thrust_model == "jsbsim")].iloc[0]
    assert abs(ode["ds_vs_crossing_pct"]) < 1.0


def test_static_run_up_is_plausible(base_run):
    # full-throttle static run-up 2300-2420 rpm: the 172P handbook's range, the 172M's not found
    # (reference/poh_c172m_figures.csv says so); the static thrust of a 150 hp fixed-pitch
    # installation about 2.5-3.2 kN, not the m-file's 6.9 kN
    from harness.io.reference import poh_c172m_figures
    figures = poh_c172m_figures()
    df = base_run.timehistory
    settled = df[(df["phase"] == 1) & (df["t_s"] > -1.0)]
    assert figures["static_rpm_min"] <= settled["rpm"].mean() <= figures["static_rpm_max"]
    assert 2500.0 <= settled["thrust_n"].mean() <= 3200.0
    assert abs(settled["vg_mps"]).max() < 0.05        # the brakes hold


def test_the_model_carries_the_documents_aircraft(base_run):
    # one aircraft, two descriptions: the model's figures equal the built-in hand-method case
    # (the document's m-file), so comparison (a) and (b) describe the same aeroplane
    from analytic.inputs import KEYS
    m = base_run.model
    for key, value in (("mass_kg", m.mass_kg), ("wing_area_m2", m.wing_area_m2), ("span_m", m.span_m),
                       ("cd0", m.polar.cd0), ("cl0", m.polar.cl0), ("oswald_e", m.polar.oswald_e),
                       ("v_lof_mps", m.v_rotate_cas_mps)):
        assert value == pytest.approx(KEYS[key].default, rel=1e-5), key
