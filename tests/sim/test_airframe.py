"""Flying machines that do not take off by a ground roll are refused from their files.

Each kind of ``harness.sim.model.airframe.runway_refusal`` on a small aircraft file written here (the
numbers are this file's own: a 3-wheel gear, an engine and its thruster), one per kind, and a
conventional aircraft that passes. Then the CLI on the jsbsim package's helicopter and airship:
one line, exit 2, nothing written (the refusal comes before any flight). Sources: JSBSim's frames
(structural x aft, z up; a thruster's <orient> pitch 90 deg turns its thrust up) and its FGTurbine,
which hands its thruster its thrust [lbf] where FGPropeller takes power [ft lbf/s], 550 ft lbf/s a hp.
"""
from pathlib import Path

import clirun
import pytest

from harness.sim.model.airframe import keel_only, runway_refusal

TRICYCLE = """<ground_reactions>
  <contact type="BOGEY" name="NOSE"><location unit="IN"><x>0</x><y>0</y><z>-20</z></location></contact>
  <contact type="BOGEY" name="LEFT"><location unit="IN"><x>60</x><y>-40</y><z>-20</z></location></contact>
  <contact type="BOGEY" name="RIGHT"><location unit="IN"><x>60</x><y>40</y><z>-20</z></location></contact>
</ground_reactions>"""
#: a tail-sitter's gear: every wheel at the tail (one x), spread across the fuselage
ON_ITS_TAIL = """<ground_reactions>
  <contact type="BOGEY" name="LEFT"><location unit="IN"><x>200</x><y>-150</y><z>0</z></location></contact>
  <contact type="BOGEY" name="RIGHT"><location unit="IN"><x>200</x><y>150</y><z>0</z></location></contact>
  <contact type="BOGEY" name="TOP"><location unit="IN"><x>200</x><y>0</y><z>120</z></location></contact>
</ground_reactions>"""
METRICS = """<metrics><wingarea unit="FT2">170</wingarea><wingspan unit="FT">36</wingspan>
  <location name="AERORP" unit="IN"><x>40</x><y>0</y><z>{aero_z}</z></location></metrics>
<mass_balance><emptywt unit="LBS">1500</emptywt>
  <location name="CG" unit="IN"><x>40</x><y>0</y><z>0</z></location>{pointmass}</mass_balance>"""


def _engine(engine="my_engine", thruster="my_prop", pitch=0.0):
    return (f'<engine file="{engine}"><thruster file="{thruster}"><orient unit="DEG"><roll>0</roll>'
            f'<pitch>{pitch}</pitch><yaw>0</yaw></orient></thruster></engine>')


def _aircraft(tmp_path, engines=None, gear=TRICYCLE, extra="", aero_z=30.0, pointmass="",
              engine_xml='<piston_engine name="e"><maxhp>160</maxhp></piston_engine>',
              thruster_xml='<propeller name="p"><minpitch>20</minpitch><maxpitch>20</maxpitch></propeller>'):
    engines = (_engine(),) if engines is None else engines
    folder = tmp_path / "aircraft" / "mine"
    (folder / "Engines").mkdir(parents=True)
    (folder / "Engines" / "my_engine.xml").write_text(engine_xml)
    (folder / "Engines" / "my_prop.xml").write_text(thruster_xml)
    (folder / "mine.xml").write_text(
        f'<fdm_config name="mine">{METRICS.format(aero_z=aero_z, pointmass=pointmass)}{gear}'
        f'<propulsion>{"".join(engines)}</propulsion>{extra}</fdm_config>')
    return runway_refusal(folder / "mine.xml", tmp_path)


def test_a_conventional_aircraft_is_not_refused(tmp_path):
    # a tricycle gear, a propeller pulling along body x, the wing 30 in above the CG (a high wing)
    assert _aircraft(tmp_path) is None


def test_an_airship_is_refused(tmp_path):
    cells = '<buoyant_forces><gas_cell type="HELIUM"/></buoyant_forces>'
    reason = _aircraft(tmp_path, extra=cells)
    assert reason.startswith("is an airship: its lift is the buoyancy of a gas cell of helium")


def test_a_rotorcraft_is_refused(tmp_path):
    reason = _aircraft(tmp_path, engines=(_engine(pitch=90.0),), thruster_xml='<rotor name="r"/>')
    assert reason.startswith("is a rotorcraft (a helicopter): its thruster my_prop is a rotor")


def test_a_multirotor_is_refused(tmp_path):
    # four propellers at pitch 90 deg: their thrust along body -z, the normal of the wheels' plane
    reason = _aircraft(tmp_path, engines=(_engine(pitch=90.0),) * 4)
    assert reason.startswith("is a multirotor (a drone): the thrust of all its 4 propellers points up")
    assert "0 deg from vertical" in reason


def test_one_engine_pointing_forward_keeps_a_multirotor_flying(tmp_path):
    # a lift engine among them is no refusal: one thrust axis along the runway is enough to roll
    assert _aircraft(tmp_path, engines=(_engine(pitch=90.0), _engine(pitch=90.0), _engine(pitch=0.0))) is None


def test_a_tail_sitter_is_refused(tmp_path):
    # its thrust along body x, the normal of a gear that lies in one x = const plane
    reason = _aircraft(tmp_path, gear=ON_ITS_TAIL)
    assert reason.startswith("is a tail-sitter: its wheels (LEFT, RIGHT, TOP) lie in a plane across its fuselage")


def test_a_wing_hung_over_its_load_is_refused(tmp_path):
    # 1500 lb at z = 0 and a 200 lb pilot at z = -300 in: the CG at -300 x 200 / 1700 = -35.3 in;
    # the wing at z = +200 in lies 235.3 in (20 ft) above it, more than half the 36 ft span
    pilot = '<pointmass name="pilot"><weight unit="LBS">200</weight><location unit="IN"><x>40</x><y>0</y>' \
            '<z>-300</z></location></pointmass>'
    reason = _aircraft(tmp_path, aero_z=200.0, pointmass=pilot)
    assert reason.startswith("is a wing hung over its load (a paraglider): its aerodynamic reference point lies "
                             "20 ft above its loaded centre of gravity, more than half its 36 ft span")
    # the same wing 100 in (8 ft) above the CG, under half the span: a high wing, no refusal
    assert _aircraft(tmp_path / "low", aero_z=64.7, pointmass=pilot) is None


def test_a_turbine_engine_driving_a_propeller_is_refused(tmp_path):
    # FGTurbine gives its thruster 1100 lbf; a propeller takes it as 1100 ft lbf/s = 2.0 hp
    reason = _aircraft(tmp_path, engines=(_engine(),) * 2,
                       engine_xml='<turbine_engine name="t"><milthrust>1100</milthrust></turbine_engine>')
    assert reason.startswith("has 2 engines my_engine of type <turbine_engine> (a jet's thrust model) driving a "
                             "<propeller> my_prop")
    assert "(its 1100 lbf of thrust become 2.0 hp per engine)" in reason


def test_a_hull_resting_on_its_keel_is_refused_and_a_gear_on_its_mains_is_not():
    assert keel_only([("NOSE", 0.0), ("REAR", 0.0)]).startswith("rests on its keel: the contacts that carry it "
                                                                  "at rest (NOSE, REAR) all lie on its plane")
    assert keel_only([("NOSE", 0.0), ("LEFT", -43.0), ("RIGHT", 43.0)]) is None


def test_a_glider_is_named(tmp_path):
    from harness.sim.model.aircraft import get_profile
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "mine.xml").write_text(f'<fdm_config name="mine">{TRICYCLE}<propulsion/></fdm_config>')
    with pytest.raises(ValueError, match=r"has no engine .*: a glider \(launched by a winch or a tow\), it cannot "
                                         r"take off from a runway under its own power"):
        get_profile("mine", aircraft_root=tmp_path)


@pytest.mark.parametrize("name, what", [("ah1s", "is a rotorcraft (a helicopter)"),
                                        ("ZLT-NT", "is an airship")])
def test_the_package_helicopter_and_airship_exit_2_in_one_line(tmp_path, name, what):
    out = tmp_path / "out"
    got = clirun.run(["compare", "--aircraft", name, "--out", out])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and f"aircraft {name} {what}" in lines[0], got.stderr
    assert not Path(out).exists()      # refused before anything flew: nothing written


def test_a_run_whose_gear_does_not_hold_it_says_so_with_the_run_s_own_numbers():
    # L410's way (its FCS retracts the gear on the runway): the CG falls below the runway on the
    # run-up; the check names that with the record's own times and depth, and nothing else
    import numpy as np
    import pandas as pd

    from harness.sim.record.timehistory import run_checks
    t = np.linspace(-10.0, 20.0, 301)
    h = np.where(t < -9.0, 1.75, 1.75 - 5.0 * (t + 9.0))        # below 0 after t = -8.65 s, -143.25 m at the end
    df = pd.DataFrame({"t_s": t, "vg_mps": 0 * t, "vcas_mps": 0 * t, "lateral_m": 0 * t, "psi_rad": 0 * t,
                       "wow": 0 * t, "alpha_deg": 0 * t, "h_agl_m": h})
    broken = run_checks(df, {"brake_release": {"t_s": 0.0, "s_m": 0.0}, "liftoff": {"t_s": 0.0, "s_m": 0.0}})["broken"]
    assert broken == ["its wheels did not hold it: its centre of gravity went below the runway 8.6 s before brake "
                      "release, and 143 m below it by the end of the run (the landing gear carried no weight)"]
