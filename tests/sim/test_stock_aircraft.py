"""The jsbsim package's stock aircraft flown by their profiles: a valid take-off each, and
the code-to-code bound (docs/accuracy.md: the matched ODE (b) within 1 % of JSBSim's v_LOF crossing).

Sources: the profiles' masses (``profiles/*.toml``: MTOW from each type's manual or certificate
where found, else the loaded mass, each said in its file); the run checks; the document's
thrust model (a), which is a propeller's and does not apply to a jet.
"""
from pathlib import Path

import numpy as np
import pytest

import analytic
from harness.reconcile.compare import NO_PROPELLER, compare, gap_budget
from harness.sim.flight.session import Session
from harness.sim.record.timehistory import RUNWAY_HALF_WIDTH_M

pytestmark = pytest.mark.jsbsim


def _mass(session, which):
    return {"mtow": session.model.max_mass_kg, "loaded": session.model.mass_kg,
            "between": 0.5 * (session.model.mass_kg + (session.model.max_mass_kg or session.model.mass_kg))}[which]


@pytest.mark.parametrize("aircraft, which", [
    ("c172r", "mtow"),          # 172R, fixed pitch, high wing
    ("c182", "mtow"),           # constant-speed propeller; speeds from its stall speed (its profile)
    ("c182", "loaded"),
    ("pa28", "mtow"),           # low wing (ground effect), constant speed; flaps up, stall speeds, own gains
    ("pa28", "loaded"),
    ("c310", "loaded"),         # twin; no manual of its variant: its loaded 4350 lb
    ("737", "loaded"),          # turbofan; it cannot hold its MTOW (below)
    ("global5000", "mtow"),     # turbofan, yaw damper off ([set] in its profile)
])
def test_a_stock_aircraft_takes_off_and_the_matched_ode_holds(aircraft, which):
    session = Session(aircraft)
    result = session.run({"mass_kg": _mass(session, which)})
    assert result.status == "ok", result.status
    ev = result.events
    assert 0.0 < ev["v_lof_crossing"]["s_m"] <= ev["liftoff"]["s_m"] < ev["screen_50ft"]["s_m"]
    # the run check allows RUNWAY_HALF_WIDTH_M (9 m, ICAO's narrowest runway); the generic pilot holds well
    # inside it: pa28 at MTOW, whose nose wheel stays down to 73 kt, wanders the most (3.6 m in 600 m)
    assert result.checks["max_lateral_m"] < RUNWAY_HALF_WIDTH_M / 2
    table, cases = compare(result)
    budget = gap_budget(result, cases["jsbsim"])
    assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01)
    document = table[table.thrust_model == "document"]
    if session.model.propeller_driven:
        # the document's C172 propeller (a) on another aircraft gives a distance or says why it cannot
        # (c310 at 86.7 kt: its thrust is gone at 35.8 m/s)
        assert (document["s_m"].notna() | document["note"].str.contains("never lifts off")).all()
        assert document["s_m"].notna().any()
    else:
        assert document["s_m"].isna().all() and (document["note"] == NO_PROPELLER).all()
    session.close()


@pytest.mark.parametrize("aircraft", ["f16", "DHC6"])
def test_where_the_brakes_do_not_hold_full_power_the_run_up_is_at_idle(aircraft):
    # at full power on the brakes f16 rolled 78.7 m/s and DHC6 8.6 m/s by brake release (the run check of
    # HELD_SPEED_MPS); the harness then runs up at idle and opens the throttle at brake release, and says so
    session = Session(aircraft)
    result = session.run({})
    session.close()
    assert result.status == "ok", result.status
    assert result.checks["speed_at_brake_release_mps"] <= 1.0
    assert result.engine["runup"].startswith("idle on the brakes, full throttle at brake release")
    assert "run-up: idle on the brakes" in result.summary()
    df = result.timehistory
    assert df["thrust_n"][df["t_s"] > 5.0].iloc[0] > 2.0 * df["thrust_n"][df["t_s"] <= 0.0].iloc[-1]   # it spools up
    _table, cases = compare(result)
    budget = gap_budget(result, cases["jsbsim"])
    assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01)


def test_a_profile_can_fix_the_run_up_throttle(tmp_path):
    # [technique] runup_throttle: the file's value, and no fallback
    profiles = tmp_path / "profiles"
    profiles.mkdir()
    (profiles / "c172p.toml").write_text((Path(__file__).parents[2] / "profiles" / "c172p.toml").read_text()
                                         .replace("[technique]", "[technique]\nrunup_throttle = 0.5", 1))
    session = Session("c172p", root=_root_with_profiles(tmp_path / "root", profiles))
    result = session.run({})
    session.close()
    assert session.profile.runup_throttle == 0.5
    assert result.engine["runup"] == "throttle 0.5 on the brakes, full throttle at brake release"


def test_a_twin_flies_both_engines():
    session = Session("c310")
    result = session.run({})
    fdm = session.fdm
    assert len(session.xml.engines) == 2
    # each engine at full throttle and thrust at the end of the run
    assert fdm["fcs/throttle-cmd-norm[1]"] == 1.0 and fdm["propulsion/engine[1]/thrust-lbs"] > 100.0
    # the recorded thrust is both engines'
    df = result.timehistory
    assert df["thrust_n"].iloc[-1] == pytest.approx(
        (fdm["propulsion/engine[0]/thrust-lbs"] + fdm["propulsion/engine[1]/thrust-lbs"]) * 4.4482216152605, rel=0.05)
    session.close()


def test_an_aircraft_that_cannot_hold_its_mtow_says_so():
    # the 737 model: empty 83000 lb, its three tanks 35400 lb: 118400 lb at most, below 124500 lb
    session = Session("737")
    with pytest.raises(ValueError, match="above what 737 holds with its mass stations full"):
        session.run({"mass_kg": session.model.max_mass_kg})
    session.close()


def _root_with_profiles(tmp_path, folder):
    """A JSBSim root like the project's whose profiles/ is ``folder`` (the project's aircraft, scripts, engines)."""
    from harness.sim.paths import JSBSIM_ROOT
    tmp_path.mkdir(exist_ok=True)
    for entry in ("aircraft", "engine", "systems", "scripts", "reference"):
        (tmp_path / entry).symlink_to(JSBSIM_ROOT / entry)
    (tmp_path / "profiles").symlink_to(folder)
    return tmp_path


MANUAL_PROFILES = Path(__file__).parents[1] / "data" / "manual_profiles"


@pytest.mark.parametrize("aircraft, why", [
    # tests/data/manual_profiles/c182.toml: the 182T POH's flaps 20 and 60 KIAS at 50 ft at 3100 lb; the
    # model's C_L,max with flaps 20 (1.753, measured) puts that at 1.09 v_S: it climbs and stalls
    ("c182", "angle of attack"),
    # tests/data/manual_profiles/pa28.toml: the Archer II's flaps 25, rotate 49 KIAS at 2550 lb; the
    # model's elevator cannot raise the nose wheel
    ("pa28", "rotated"),
])
def test_where_a_stock_model_cannot_fly_its_manuals_technique_the_run_says_why_in_one_line(tmp_path, aircraft, why):
    session = Session(aircraft, root=_root_with_profiles(tmp_path, MANUAL_PROFILES))
    assert session.technique.source.startswith(("182T POH", "PA-28-181"))     # the manual's speeds, not stall ratios
    status = session.run({"mass_kg": session.model.max_mass_kg}).status
    session.close()
    assert status.startswith(("not a take-off: ", "no lift-off: ")) and "\n" not in status
    assert why in status, status


def test_stall_ratio_speeds_are_the_documents_multiples_of_the_models_stall_speed():
    # profiles/c182.toml: stall_ratios = "document"; the m-file's v_LOF = 1.12 v_S, v_2 = 1.23 v_S
    # (reference/document_figures.csv), v_S from Eq. (14) with the C_L,max measured on the model
    from analytic.aero import stall_speed_mps
    from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
    session = Session("c182")
    cl_max = session.measured["cl_max"][0]
    # the model's own lift table with flaps 20 (aero/coefficient/CLwbh and the flap increment): a
    # clear stall between 1.5 and 2.0, not the 1.3 read off a run past the stall
    assert 1.5 < cl_max < 2.0
    m = session.model.max_mass_kg
    v_s = stall_speed_mps(m, session.model.wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2)
    assert session.technique.liftoff_at(m) == pytest.approx(1.12 * v_s, rel=1e-9)
    assert session.technique.screen_at(m) == pytest.approx(1.23 * v_s, rel=1e-9)
    # sqrt(W) at any other mass (Eq. 14)
    assert session.technique.liftoff_at(0.8 * m) == pytest.approx(1.12 * v_s * np.sqrt(0.8), rel=1e-9)
    session.close()


def test_the_report_section_per_aircraft_class():
    # each hand method's error band against JSBSim, (a) and (b), per aircraft flown; a
    # jet has (b) only. The bands are the min and max over the aircraft's cases (concrete and grass,
    # no wind and 10 kt)
    from analytic import LABELS
    from harness.presentation.figures import class_bands
    from harness.reconcile import classes
    from harness.report.aircraft_classes import class_paragraphs, shown
    table, info, failed = classes.build(("c172m", "737"))
    assert failed == []
    assert set(table["aircraft"]) == {"c172m", "737"} and len(table) == 2 * len(analytic.registry_ids())
    assert "jet" in info["737"]["class"] and "fixed-pitch propeller" in info["c172m"]["class"]
    assert info["c172m"]["mass_is"] == "MTOW" and info["737"]["mass_is"].startswith("the heaviest it holds")
    # the speeds flown, and where they come from (reference/poh_c172m_speeds_by_weight.csv: 51 KIAS at 2300 lb)
    assert info["c172m"]["speeds"].startswith("v_R ") and "poh_c172m_speeds_by_weight" in info["c172m"]["speeds"]
    jet = table[table["aircraft"] == "737"]
    assert jet["a_ds_min_pct"].isna().all()
    assert (shown(table)[table["aircraft"] == "737"]["(a) distance [%]"] == "does not apply").all()
    ode = table[(table["method"] == "ode")]
    for lo, hi in zip(ode["b_ds_min_pct"], ode["b_ds_max_pct"], strict=True):
        assert -1.0 < lo <= hi < 1.0              # the code-to-code bound (docs/accuracy.md)
    assert class_bands(table, LABELS)[:8] == b"\x89PNG\r\n\x1a\n"
    sentences = class_paragraphs(table, info)
    assert len(sentences) == len(analytic.registry_ids()) and all("over 2 aircraft" in s for s in sentences)


def test_report_refuses_an_unknown_aircraft_before_it_flies():
    import clirun
    got = clirun.run(["report", "--aircraft", "c172m,nope", "--out", "x"])
    assert got.returncode == 2 and "unknown aircraft 'nope'" in got.stderr and "Traceback" not in got.stderr


def test_brakes_that_do_not_hold_the_run_up_are_named(tmp_path):
    # the jsbsim package's DHC6 rolls on its brakes at full power (52 m before brake release); flown so
    # (a profile that asks for the full-power run-up) its distances would start short by that much,
    # so the run is not a take-off and says why
    profiles = tmp_path / "profiles"
    profiles.mkdir()
    (profiles / "DHC6.toml").write_text('[aircraft]\npilot = "generic"\n[technique]\nrunup_throttle = 1.0\n')
    session = Session("DHC6", root=_root_with_profiles(tmp_path / "root", profiles))
    result = session.run({})
    session.close()
    assert result.status.startswith("not a take-off: the brakes did not hold it on the run-up"), result.status
    assert result.engine["runup"] == "full throttle on the brakes"
