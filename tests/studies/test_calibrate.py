"""harness calibrate: the calibration layer, the folder it writes, its refusals, and c172m's recipe.

Expected numbers name their source: the reference files (``reference/``), c172m's own files (its constants),
the record a calibration wrote (flying its row again reproduces its residuals), or a calculation here.
"""
from __future__ import annotations

import json
import re
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path
from types import SimpleNamespace

import docs_site
import numpy as np
import pandas as pd
import pytest

from harness.cli import main
from harness.io.manual_chart import read_chart
from harness.sim import units
from harness.sim.model.aircraft import get_profile
from harness.sim.model.calibration import Calibration, calibrated_propellers
from harness.sim.model.profiles import ProfileError
from harness.studies import calibrate as cal
from harness.studies import calibration_folder, calibration_record
from harness.studies.climb_fit import BOUNDS as BOUNDS_Y
from harness.studies.recipe import CLIMB_ATTITUDE_SETTLED_DEG, climb_attitude_deg

REPO = Path(__file__).resolve().parents[2]
C172S_ROW = REPO / "reference" / "poh_c172s_takeoff_sea_level.csv"
C172S_SPEEDS = REPO / "reference" / "poh_c172s_speeds_by_weight.csv"
C172M_ROW = REPO / "reference" / "poh_c172m_takeoff_sea_level.csv"
C172S = REPO / "aircraft" / "c172s"


def c172m_constants() -> tuple[float, float, float]:
    """c172m's three constants as its files hold them (aircraft/c172m/README.md's calibration)."""
    def number(pattern, text):
        found = re.search(pattern, text)
        assert found is not None, pattern
        return float(found.group(1))
    k_t = number(r"<ct_factor>\s*([0-9.]+)\s*</ct_factor>", (REPO / "engine" / "prop_DTM7553.xml").read_text())
    model = (REPO / "aircraft" / "c172m" / "c172m.xml").read_text()
    v_r = number(r'<property value="([0-9.]+)">\s*ap/pilot/vr-kcas ', model)
    q_r = number(r'<property value="([0-9.]+)">\s*ap/pilot/rotate-rate-degps ', model)
    return k_t, v_r, q_r


def write_folder(root: Path, name: str, profile: dict, constants: Calibration | None = None) -> Path:
    folder = root / name
    folder.mkdir(parents=True)
    if constants is not None:
        profile = {**profile, "calibration": {"record": calibration_record.RECORD_NAME}}
        (folder / calibration_record.RECORD_NAME).write_text(json.dumps({"constants": {
            "ct_factor": constants.ct_factor, "v_rotate_cas_mps": constants.v_rotate_cas_mps,
            "v_rotate_mass_kg": constants.v_rotate_mass_kg, "rotate_rate_degps": constants.rotate_rate_degps}}))
    (folder / "takeoff.toml").write_text(calibration_folder.toml_text(profile, "test"))
    return folder


C172M_BASED = {"aircraft": {"base": "c172m", "initialize": "../c172_roll/reset_runway", "pilot": "own",
                            "wing": "high", "mtow_lb": 2300.0, "mass_pointmasses": [4], "signed_ballast": True},
               "technique": {"manual": "c172m", "flaps_cmd_norm": 0.0}}


# -- pure: the profile, the TOML, the XML of the layer ----------------------------------------------------------
def test_toml_text_reads_back_to_the_same_values():
    profile = {"aircraft": {"base": "c172r", "mtow_lb": 2550.0, "mass_pointmasses": [1, 2], "signed_ballast": False},
               "technique": {"liftoff_kias": [51.0, 48.0], "source": 'a "quoted" source'},
               "set": {"fcs/mixture-cmd-norm": 1.0}, "calibration": {"record": "calibration.json"}}
    assert tomllib.loads(calibration_folder.toml_text(profile, "two\nlines")) == profile


def test_folder_profile_of_c172s_carries_the_172s_technique_by_weight():
    chart = read_chart(C172S_ROW)
    prof = calibration_folder.folder_profile("c172r", chart, pd.read_csv(C172S_SPEEDS), "172S", mtow_lb=2550.0,
                                             temperature_correction="lycoming")
    t = prof["technique"]
    # reference/poh_c172s_speeds_by_weight.csv, heaviest first
    assert (t["liftoff_kias"], t["at_50ft_kias"], t["at_mass_lb"]) == ([51.0, 48.0, 44.0], [56.0, 54.0, 50.0],
                                                                         [2550.0, 2400.0, 2200.0])
    assert t["flaps_deg"] == 10.0 and t["airspeed_calibration"] == "172S"
    assert prof["aircraft"]["base"] == "c172r" and prof["aircraft"]["mtow_lb"] == 2550.0
    assert prof["calibration"] == {"record": calibration_record.RECORD_NAME}


def test_172s_airspeed_calibration_turns_51_kias_into_57_6_kcas(tmp_path):
    # reference/airspeed_calibration.csv, 172S flaps 10: 50 -> 57 and 60 -> 63 KCAS, linear: 57 + 0.1 x 6
    chart = read_chart(C172S_ROW)
    prof = calibration_folder.folder_profile("c172r", chart, pd.read_csv(C172S_SPEEDS), "172S", mtow_lb=2550.0)
    calibration_folder.trial_folder(tmp_path, "c172s_t", prof)
    technique, _ = cal.resolved("c172s_t", tmp_path)
    assert technique.liftoff_at(2550 * units.LB_KG) / units.KT_MPS == pytest.approx(57.6, abs=1e-9)
    assert cal.chart_row(chart, technique).liftoff_cas_mps / units.KT_MPS == pytest.approx(57.6, abs=1e-9)


def test_a_chart_of_two_weights_is_not_one_row(tmp_path):
    df = pd.read_csv(C172S_ROW)
    df.loc[0, "weight_lb"] = 2400
    df.to_csv(tmp_path / "two.csv", index=False)
    chart = read_chart(tmp_path / "two.csv")
    with pytest.raises(ValueError, match=r"one row of a chart.*2 values of weight"):
        cal.chart_row(chart, None)  # type: ignore[arg-type]


def test_chart_flaps_other_than_the_base_profiles_need_the_flap_command():
    chart = read_chart(C172M_ROW)      # flaps 0; c172r's profile flies flaps 10
    with pytest.raises(ValueError, match="--flaps-cmd-norm"):
        calibration_folder.folder_profile("c172r", chart, None, None)


def test_calibrated_propellers_inline_the_propulsion_file_and_set_ct_factor(tmp_path):
    (tmp_path / "ac").mkdir()
    (tmp_path / "eng").mkdir()
    (tmp_path / "ac" / "prop.xml").write_text('<propulsion><engine file="e"><thruster file="p1"/></engine>'
                                              '<engine file="e"><thruster file="p1"/></engine></propulsion>')
    (tmp_path / "eng" / "p1.xml").write_text("<propeller><ixx>1</ixx><ct_factor>0.9</ct_factor></propeller>")
    root = ET.fromstring('<fdm_config><metrics/><propulsion file="prop"/></fdm_config>')
    written = calibrated_propellers(root, tmp_path / "ac", tmp_path / "eng", tmp_path, 1.25)
    assert written == ["p1.xml", "p1.xml"]
    assert [t.get("file") for t in root.iter("thruster")] == ["p1_calibrated"] * 2
    copy = ET.parse(tmp_path / "p1_calibrated.xml").getroot()
    assert float(copy.find("ct_factor").text) == 1.25 and copy.find("ixx").text == "1"
    # the base's file is read, never changed
    assert "<ct_factor>0.9</ct_factor>" in (tmp_path / "eng" / "p1.xml").read_text()


def test_a_jet_has_no_propeller_to_calibrate(tmp_path):
    (tmp_path / "j.xml").write_text("<turbine_engine/>")
    root = ET.fromstring('<fdm_config><propulsion><engine file="x"><thruster file="j"/></engine></propulsion>'
                         "</fdm_config>")
    with pytest.raises(ValueError, match="no <propeller> thruster"):
        calibrated_propellers(root, tmp_path, tmp_path, tmp_path, 1.1)


@pytest.mark.parametrize("field, value", [("ct_factor", 0.0), ("v_rotate_cas_mps", -1.0), ("rotate_rate_degps", 0.0),
                                          ("theta_rotate_deg", 40.0), ("leaned_gain", 0.5)])
def test_calibration_constants_outside_their_range_are_refused(field, value):
    args = {"ct_factor": 1.0, "v_rotate_cas_mps": 25.0, "v_rotate_mass_kg": 1000.0, "rotate_rate_degps": 5.0}
    with pytest.raises(ValueError, match=f"calibration {field}"):
        Calibration(**{**args, field: value})


def test_a_folder_without_xml_needs_a_base(tmp_path):
    write_folder(tmp_path, "nobase", {"aircraft": {"pilot": "generic"}})
    with pytest.raises(ProfileError, match=r"\[aircraft\] base: missing"):
        get_profile("nobase", tmp_path)


def test_a_base_that_is_itself_calibrated_is_refused(tmp_path):
    write_folder(tmp_path, "first", {"aircraft": {"base": "c172r", "pilot": "generic"}})
    write_folder(tmp_path, "second", {"aircraft": {"base": "first", "pilot": "generic"}})
    with pytest.raises(ProfileError, match="itself calibrated"):
        get_profile("second", tmp_path)


def test_speeds_by_weight_must_match_their_weights(tmp_path):
    write_folder(tmp_path, "uneven", {"aircraft": {"base": "c172r", "pilot": "generic", "mtow_lb": 2550.0},
                                      "technique": {"liftoff_kias": [51.0, 48.0], "at_50ft_kias": [56.0, 54.0],
                                                    "at_mass_lb": [2550.0]}})
    with pytest.raises(ProfileError, match="same length"):
        get_profile("uneven", tmp_path)


# -- the command's refusals: one line, exit 2, nothing written ---------------------------------------------------
def _calibrate(args, capsys):
    code = main(["calibrate", *args])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("drop, match", [("total_50ft_ft", "total_50ft"), ("unit", "unit")])
def test_a_malformed_chart_exits_2_in_one_line(tmp_path, capsys, drop, match):
    df = pd.read_csv(C172S_ROW)
    df = df.drop(columns=[drop]) if drop != "unit" else df.rename(columns={"ground_roll_ft": "ground_roll"})
    df.to_csv(tmp_path / "bad.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(tmp_path / "bad.csv"), "--name", "x",
                               "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and match in err
    assert not (tmp_path / "out").exists()


def test_speeds_file_without_its_column_exits_2(tmp_path, capsys):
    pd.read_csv(C172S_SPEEDS).drop(columns=["speed_50ft_kias"]).to_csv(tmp_path / "s.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(C172S_ROW), "--name", "x", "--speeds",
                               str(tmp_path / "s.csv"), "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and "speed_50ft_kias" in err and not (tmp_path / "out").exists()


@pytest.mark.jsbsim
def test_a_row_below_the_models_stall_speed_exits_2(tmp_path, capsys):
    # 30 KIAS at 2550 lb: below c172r's stall at flaps 10 (the 172S manual's own is 50-51 KCAS,
    # reference/poh_c172s_figures.csv)
    df = pd.read_csv(C172S_ROW).assign(liftoff_kias=30)
    df.to_csv(tmp_path / "slow.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(tmp_path / "slow.csv"), "--name", "x",
                               "--speeds", str(C172S_SPEEDS), "--mtow-lb", "2550", "--out", str(tmp_path / "out")],
                              capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "below" in err and "stall speed" in err
    assert not (tmp_path / "out").exists()


@pytest.mark.jsbsim
def test_a_fit_that_does_not_converge_exits_1_and_writes_nothing(tmp_path, capsys):
    # four evaluations are the first simplex alone: Nelder-Mead cannot converge in them
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(C172S_ROW), "--name", "x", "--speeds",
                               str(C172S_SPEEDS), "--airspeed-calibration", "172S", "--mtow-lb", "2550",
                               "--max-evaluations", "4", "--out", str(tmp_path / "out")], capsys)
    assert code == 1 and "did not converge within 4 evaluations" in err and "nothing written" in err
    assert not (tmp_path / "out" / "x").exists()


# -- the layer flies what the files fly; the records reproduce ---------------------------------------------------
@pytest.mark.jsbsim
def test_c172m_through_the_layer_flies_as_c172m(tmp_path):
    """c172m's constants applied on top of its own files (a based folder) fly c172m's take-off to the metre."""
    from harness.sim.flight.session import Session
    k_t, v_r, q_r = c172m_constants()
    with Session("c172m") as own:
        expected = own.run({"oat_c": 20.0})
        # v_R at c172m's own loaded mass, the mass its file's v_R is flown at (resolve_conditions)
        constants = Calibration(k_t, v_r * units.KT_MPS, own.model.mass_kg, q_r)
    write_folder(tmp_path, "c172m_layer", C172M_BASED, constants)
    with Session("c172m_layer", aircraft_root=tmp_path) as layered:
        got = layered.run({"oat_c": 20.0})
    for event in ("liftoff", "screen_50ft"):
        assert got.events[event]["s_m"] == pytest.approx(expected.events[event]["s_m"], abs=1e-6)


@pytest.mark.jsbsim
def test_the_thrust_factor_reaches_the_propeller(tmp_path):
    """k_T 1 against c172m's 0.836: the roll is shorter with the larger factor (thrust T = k_T C_T rho n^2 D^4)."""
    from harness.sim.flight.session import Session
    k_t, v_r, q_r = c172m_constants()
    rolls = []
    for k in (k_t, 1.0):
        with Session("c172m", calibration=Calibration(k, v_r * units.KT_MPS, 1043.0, q_r)) as s:
            r = s.run({"oat_c": 20.0})
            rolls.append(r.events["liftoff"]["s_m"])
            assert s.fdm["propulsion/engine/thrust-coefficient"] > 0
    assert rolls[1] < 0.9 * rolls[0]


def c172s_record() -> dict:
    return json.loads((C172S / calibration_record.RECORD_NAME).read_text())


@pytest.mark.jsbsim
def test_c172s_row_flown_again_reproduces_its_record():
    rec = c172s_record()
    chart = read_chart(REPO / rec["row"]["file"])
    profile = get_profile("c172s")
    technique, _ = cal.resolved("c172s", REPO / "aircraft")
    row = cal.chart_row(chart, technique)
    flown = cal.fly_row("c172s", REPO / "aircraft", profile.calibration, row)
    got = pd.DataFrame({"ground_roll_m": flown[:, 0], "total_50ft_m": flown[:, 1], "liftoff_kcas": flown[:, 2]})
    expected = pd.DataFrame(rec["residuals"])[["ground_roll_m", "total_50ft_m", "liftoff_kcas"]]
    diff = got - expected
    assert (diff.abs() < 1e-6).all().all(), diff


def test_c172s_record_names_its_base_row_and_sources():
    rec = c172s_record()
    assert rec["base"]["name"] == "c172r" and rec["base"]["from"] == "the jsbsim package"
    assert rec["row"]["file"].endswith("reference/poh_c172s_takeoff_sea_level.csv")
    assert rec["row"]["sha256"] == calibration_record._sha256(C172S_ROW)
    # the folder holds no JSBSim file: the base's are never copied
    assert not list(C172S.glob("*.xml"))
    assert get_profile("c172s").base == "c172r"


@pytest.mark.jsbsim
def test_c172s_stall_speed_flaps_10_against_the_172s_manual():
    """The model's stall speed at 2550 lb, flaps 10 (measured, Eq. (14)) against the 172S manual's 50-51 KCAS
    (reference/poh_c172s_figures.csv; not used by the calibration): within 1.5 kt of the range."""
    from analytic.aero import stall_speed_mps
    from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
    from harness.sim.flight.session import Session
    figures = pd.read_csv(REPO / "reference" / "poh_c172s_figures.csv").set_index("name")["value"]
    low, high = figures["stall_flaps10_aft_kcas"], figures["stall_flaps10_fwd_kcas"]
    with Session("c172s") as session:      # C_L,max measured in the air on the model at its take-off flaps
        cl_max, _, flaps_deg = session.measure_cl_max()
        wing_area_m2 = session.model.wing_area_m2
    assert flaps_deg == pytest.approx(10.0)
    v_s = float(stall_speed_mps(2550.0 * units.LB_KG, wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2)) / units.KT_MPS
    assert low - 1.5 <= v_s <= high + 1.5
    assert c172s_record()["model_stall_kcas"] == pytest.approx(v_s, abs=0.05)      # the record says the same


def test_c172m_recipe_rerun_reproduces_c172m_constants():
    """harness calibrate on c172m's base and its sea-level row (``make calibrate-c172m``, results/) against the
    constants in c172m's files: k_T and v_R within c172m's own fit's first steps (0.005 and 0.5 kt,
    aircraft/c172m/calibrate.py STEPS), its worst error no worse than c172m's 0.680 (c172m's README) by more
    than the objective's step noise. q_R is not compared: the row determines it poorly (c172m's README)."""
    recipe = REPO / "results" / "calibrate_c172m" / "c172m_recipe"
    rec = json.loads((recipe / calibration_record.RECORD_NAME).read_text())
    k_t, v_r, _ = c172m_constants()
    c = rec["constants"]
    assert abs(c["ct_factor"] - k_t) <= 0.005
    assert abs(c["v_rotate_kcas"] - v_r) <= 0.5
    assert rec["fit"]["worst"] <= 0.680 + 0.02
    assert rec["fit"]["start"][0] == 1.0        # from the neutral constants, not from c172m's
    assert np.isfinite(c["rotate_rate_degps"])


def test_the_accuracy_table_says_what_the_c172s_record_says():
    """The docs' accuracy row for c172s says "missed" exactly when the record's fit missed a tolerance; the
    folder's README is the text generated from the record, and the docs show it as it is."""
    accuracy = docs_site.page("accuracy.md")
    row = next(line for line in accuracy.splitlines() if line.startswith("| c172s (c172r calibrated"))
    assert ("missed" in row) == (not c172s_record()["fit"]["within_tolerances"])
    assert (C172S / "README.md").read_text() == calibration_record.readme_text(c172s_record())
    # an XML element's name is code there, which the site's HTML would otherwise drop as a tag
    assert "their `<ct_factor>`" in (C172S / "README.md").read_text()
    _, body = calibration_record.readme_text(c172s_record()).split("\n", 1)   # under the page's heading, as it is,
    body = docs_site.hooks()._demoted(body, 2)                           # its own headings two levels down
    assert body.strip() in docs_site.page("adding-an-aircraft.md")


# -- the generic pilot's third constant: theta_R, and its climb attitude ------------------------------------------
def test_the_generic_pilots_fit_varies_theta_r_and_keeps_q_r_neutral():
    """Fit.constants by pilot kind (harness.sim.model.calibration): the generic pilot's third constant is theta_R, its
    q_R at NEUTRAL_RATE_DEGPS; the project's pilot's is q_R."""
    row = SimpleNamespace(mass_kg=1000.0)
    generic = cal.Fit("x", row, Path("."), 30.0, pilot="generic").constants(np.array([1.05, 50.0, 10.5]))
    assert (generic.theta_rotate_deg, generic.rotate_rate_degps) == (10.5, cal.NEUTRAL_RATE_DEGPS)
    own = cal.Fit("x", row, Path("."), 30.0, pilot="own").constants(np.array([1.05, 50.0, 10.5]))
    assert (own.theta_rotate_deg, own.rotate_rate_degps) == (None, 10.5)
    # clipped into its bounds: 2-20 deg
    assert cal.Fit("x", row, Path("."), 30.0, pilot="generic").constants(np.array([1.0, 50.0, 45.0])
                                                                      ).theta_rotate_deg == 20.0


def test_theta_r_is_refused_for_the_projects_own_pilot():
    from harness.sim.flight.session import Session
    with pytest.raises(ValueError, match="only the generic pilot flies a commanded rotation attitude"):
        Session("c172m", calibration=Calibration(1.0, 25.0, 1043.0, 5.0, theta_rotate_deg=10.0))


@pytest.mark.jsbsim
def test_a_higher_commanded_attitude_lifts_c172s_off_slower():
    """theta_R reaches the generic pilot (takeoff/theta-rotate-deg) and does what it stands for: lift = weight at
    a higher attitude (a larger alpha, C_L) comes at a lower speed (Eq. (14)), so the lift-off CAS falls."""
    from harness.sim.flight.session import Session
    rec = c172s_record()["constants"]
    speeds = []
    for theta in (rec["theta_rotate_deg"] - 1.0, rec["theta_rotate_deg"] + 1.0):
        constants = Calibration(rec["ct_factor"], rec["v_rotate_cas_mps"], rec["v_rotate_mass_kg"],
                                rec["rotate_rate_degps"], theta_rotate_deg=theta)
        with Session("c172s", calibration=constants) as s:
            assert s.pilot_parameters["takeoff/theta-rotate-deg"] == theta
            r = s.run({"oat_c": 15.0, "mass_kg": 2550 * units.LB_KG})
            df = r.timehistory
            speeds.append(float(np.interp(r.events["liftoff"]["t_s"], df["t_s"], df["vcas_mps"])))
    assert speeds[1] < speeds[0] - 0.5 * units.KT_MPS


@pytest.mark.jsbsim
def test_c172s_climb_attitude_is_its_own_steady_climb_at_the_50ft_speed():
    """[pilot] theta_climb_deg of c172s's profile, derived by harness calibrate, measured again here with the
    record's constants: the model's mean attitude in the steady climb at the 172S header's 56 KIAS (the
    calibration's 60.6 KCAS), within the settling tolerance of its derivation."""
    profile = get_profile("c172s")
    technique, _ = cal.resolved("c172s", REPO / "aircraft")
    mass = 2550 * units.LB_KG
    theta = climb_attitude_deg("c172s", REPO / "aircraft", mass, technique.screen_at(mass), 0.0, profile.calibration)
    assert theta == pytest.approx(profile.script_parameters["takeoff/theta-climb-deg"],
                                  abs=CLIMB_ATTITUDE_SETTLED_DEG + 0.01)


@pytest.mark.jsbsim
def test_a_calibrated_generic_pilots_second_run_flies_as_its_first():
    """A reset puts a script's <property> values back (takeoff/rotate-rate-degps to 0, the 1.5 s ramp); the
    session sets the calibration's q_R again before each run, so the same case flown first and flown again
    by one session gives the same distances (they differed by 3.5 m of ground roll before, c172s at 10 C)."""
    from harness.sim.flight.session import Session
    with Session("c172s") as s:
        first, again = (s.run({"oat_c": 10.0, "mass_kg": 2550 * units.LB_KG}) for _ in range(2))
        assert s.fdm["takeoff/rotate-rate-degps"] == pytest.approx(c172s_record()["constants"]["rotate_rate_degps"])
    for event in ("liftoff", "screen_50ft"):
        assert again.events[event]["s_m"] == pytest.approx(first.events[event]["s_m"], abs=1e-6)


# -- the climb table as a second source: the leaned gain y (harness.studies.climb_fit) ---------------------------
C172S_CLIMB = REPO / "reference" / "poh_c172s_climb.csv"


def test_a_malformed_climb_table_exits_2_before_anything_flies(tmp_path, capsys):
    pd.read_csv(C172S_CLIMB).drop(columns=["rate_of_climb_fpm"]).to_csv(tmp_path / "climb.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(C172S_ROW), "--name", "x", "--climb",
                               str(tmp_path / "climb.csv"), "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and "rate_of_climb" in err
    assert not (tmp_path / "out").exists()


def test_a_take_off_row_flown_leaned_cannot_take_a_climb_table(tmp_path, capsys):
    """y acts on a leaned engine: a take-off row above the manual's 3000 ft (here the 172S sea-level row moved to
    4000 ft) would move with it, and the two fits would no longer be independent."""
    pd.read_csv(C172S_ROW).assign(pressure_altitude_ft=4000).to_csv(tmp_path / "high.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(tmp_path / "high.csv"), "--name", "x", "--climb",
                               str(C172S_CLIMB), "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and "--climb" in err and "flown leaned" in err and not (tmp_path / "out").exists()


@pytest.mark.jsbsim
def test_the_leaned_gain_fitted_on_one_leaned_row_flies_its_rate_and_leaves_full_rich_alone(tmp_path):
    """Two rows of the 172S climb table (reference/poh_c172s_climb.csv): 2000 ft at -20 C, flown full rich, and
    8000 ft at 0 C, 405 ft/min, flown leaned. With one leaned row the minimax is that row's error, so the fit
    flies 405 ft/min (within 0.5 %: Brent stops within 5e-4 of y, where the rate moves about 0.2 % per 1e-3);
    the full-rich row is the same climb at the fitted y as without one (y acts on a leaned engine only)."""
    from dataclasses import replace

    from harness.reconcile.climb_check import payloads, read_tables
    from harness.sim.flight.leaning import LEAN_ABOVE_M
    from harness.studies.climb_fit import fit_leaned_gain, fly_rows
    table = pd.read_csv(C172S_CLIMB)
    two = table[((table.pressure_altitude_ft == 2000) & (table.oat_c == -20))
                | ((table.pressure_altitude_ft == 8000) & (table.oat_c == 0))]
    two.to_csv(tmp_path / "two.csv", index=False)
    profile = get_profile("c172s")
    base = replace(profile.calibration, leaned_gain=0.0)
    y, climb = fit_leaned_gain("c172s", REPO / "aircraft", base, [tmp_path / "two.csv"], profile.technique,
                               LEAN_ABOVE_M)
    rows = {r["pressure_altitude_ft"]: r for r in climb["rows"]}
    assert (rows[2000.0]["fitted"], rows[8000.0]["fitted"]) == (False, True)
    assert rows[8000.0]["table_roc_fpm"] == pytest.approx(405.0, rel=0.002)   # the table's, at the height flown
    assert abs(rows[8000.0]["roc_error_pct"]) < 0.5 and climb["worst_fitted_pct"] < 0.5
    full_rich = read_tables([tmp_path / "two.csv"]).iloc[:1]
    flown, _ = payloads("c172s", full_rich, profile.technique)
    without = fly_rows("c172s", REPO / "aircraft", base, full_rich, flown)
    assert rows[2000.0]["jsbsim_roc_fpm"] == pytest.approx(float(without["jsbsim_roc_fpm"].iloc[0]), rel=1e-12)
    assert climb["leaned_gain"] == y and BOUNDS_Y[0] < y < BOUNDS_Y[1]


def test_c172s_record_fits_y_on_the_leaned_rows_of_its_climb_table_alone():
    """c172s's record (``make calibrate``): y fitted on the rows of reference/poh_c172s_climb.csv whose climb starts
    above 3000 ft (every row from 4000 ft: their climbs start 600 ft below), the others reported, not fitted;
    the take-off constants come from the sea-level row, which y does not move (it is flown full rich)."""
    rec = c172s_record()
    climb = rec["climb"]
    assert climb["tables"][0]["sha256"] == calibration_record._sha256(C172S_CLIMB)
    assert rec["constants"]["leaned_gain"] == climb["leaned_gain"] and "leaned_gain" in rec["fitted"]
    assert [r["fitted"] for r in climb["rows"]] == [r["pressure_altitude_ft"] >= 4000.0 for r in climb["rows"]]
    assert len(climb["rows"]) == len(pd.read_csv(C172S_CLIMB))
    assert max(r["pressure_altitude_m"] for r in rec["row"]["cells"]) == 0.0


# -- refusals of the command's own options: one line, exit 2, nothing written anywhere -------------------------
@pytest.mark.parametrize("args, why", [
    (["--name", "../escaped"], "--name: '../escaped' is not an aircraft name"),
    (["--name", "a/b"], "--name: 'a/b' is not an aircraft name"),
    (["--name", ".."], "--name: '..' is not an aircraft name"),
    (["--name", "x", "--base", "nosuch"], "--base: unknown aircraft 'nosuch'"),
    (["--name", "x", "--max-evaluations", "0"], "--max-evaluations: must be at least 1, got 0"),
])
def test_calibrates_options_are_checked_before_anything_is_made(tmp_path, capsys, args, why):
    out = tmp_path / "deep" / "out"
    base = [] if "--base" in args else ["--base", "c172r"]
    code, _, err = _calibrate([*base, "--chart", str(C172S_ROW), "--out", str(out), *args], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1 and why in err, err
    assert not (tmp_path / "deep").exists() and not (tmp_path / "escaped").exists()


def test_a_chart_row_given_twice_is_refused_by_calibrate_as_by_validate(tmp_path, capsys):
    df = pd.read_csv(C172S_ROW)
    pd.concat([df, df.iloc[[0]]]).to_csv(tmp_path / "twice.csv", index=False)
    code, _, err = _calibrate(["--base", "c172r", "--chart", str(tmp_path / "twice.csv"), "--name", "x",
                               "--out", str(tmp_path / "out")], capsys)
    assert code == 2 and f"row {len(df) + 2}: the cell of row 2" in err and "given twice" in err
