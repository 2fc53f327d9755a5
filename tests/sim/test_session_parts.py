"""The parts a ``Session`` is made of, each on its own: the mass stations, the XML
prepared in the sandbox, and the user-script session's own refusal. No JSBSim here: the sessions
built of these parts fly in test_jsbsim_model.py, test_user_script.py and the rest.

Expected weights come from the definition of the pound (0.45359237 kg exactly, the international
yard and pound agreement of 1959), and the rules the modules' docstrings state (fill in order up to
capacity, empty in order, a signed ballast takes a decrease).
"""
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from harness.sim.conditions import LEAN_RUNUP_LIMIT_S, T_LIMIT_S
from harness.sim.flight.stations import MassStations
from harness.sim.flight.xmlprep import all_engines, takeoff_script, without_output
from harness.sim.record.climb import CLIMB_RUN_LIMIT_S

LB_KG = 0.45359237        # the international pound [kg], by definition


def _stations(loaded, capacity, signed_ballast=False):
    props = tuple(f"station{i}" for i in range(len(loaded)))
    return MassStations("test", props, tuple(loaded), tuple(capacity), signed_ballast, "test.toml")


def test_an_increase_fills_the_stations_in_order_up_to_their_capacity():
    stations = _stations([10.0, 20.0], [50.0, np.inf])      # a tank (room 40 lb), then a point mass
    # 100 lb more: 40 fill the tank, the point mass takes the other 60
    assert stations.weights_lbs(1000.0 + 100.0 * LB_KG, 1000.0) == pytest.approx([50.0, 80.0])
    assert stations.room_lbs == np.inf


def test_an_increase_beyond_full_stations_is_refused_by_name():
    stations = _stations([10.0], [50.0])
    assert stations.room_lbs == pytest.approx(40.0)
    assert stations.weights_lbs(1000.0 + 40.0 * LB_KG, 1000.0) == pytest.approx([50.0])
    with pytest.raises(ValueError, match=r"mass_kg: .* above what test holds with its mass stations full \(station0\)"):
        stations.weights_lbs(1000.0 + 41.0 * LB_KG, 1000.0)


def test_a_decrease_empties_the_stations_in_order_and_not_below_empty():
    stations = _stations([10.0, 20.0], [50.0, np.inf])
    assert stations.weights_lbs(1000.0 - 15.0 * LB_KG, 1000.0) == pytest.approx([0.0, 15.0])
    with pytest.raises(ValueError, match="below what test weighs with its mass stations empty"):
        stations.weights_lbs(1000.0 - 31.0 * LB_KG, 1000.0)


def test_a_signed_ballast_takes_a_decrease_and_may_go_negative():
    stations = _stations([10.0, 20.0], [np.inf, np.inf], signed_ballast=True)
    assert stations.weights_lbs(1000.0 - 30.0 * LB_KG, 1000.0) == pytest.approx([-20.0, 20.0])


def test_no_stations_take_no_change_and_refuse_one_naming_the_profile():
    stations = _stations([], [])
    assert stations.weights_lbs(1000.0, 1000.0) == []
    with pytest.raises(ValueError, match=r"mass_kg: test's profile names no point masses or tanks .* in test.toml"):
        stations.weights_lbs(1010.0, 1000.0)


SCRIPT = """<runscript name="t">
  <use aircraft="c172x" initialize="reset00"/>
  <run start="0" end="30" dt="0.0083">
    <event name="Set-up">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="propulsion/magneto_cmd" value="3"/>
      <set name="fcs/throttle-cmd-norm" value="1"/>
      <set name="fcs/mixture-cmd-norm" value="1"/>
    </event>
    <event name="Run-up">
      <condition>
        propulsion/engine/set-running eq 1
      </condition>
      <set name="fcs/flap-cmd-norm" value="0"/>
    </event>
  </run>
</runscript>
"""


def _sets(tree, event):
    found = next(e for e in tree.getroot().iter("event") if e.get("name") == event)
    return [s.get("name") for s in found.findall("set")]


def test_a_twins_second_engine_gets_every_lever_and_must_run_too():
    tree = ET.ElementTree(ET.fromstring(SCRIPT))
    all_engines(tree, [("piston_engine", "propeller", "fixed")] * 2)
    assert _sets(tree, "Set-up") == ["propulsion/magneto_cmd", "fcs/throttle-cmd-norm", "fcs/throttle-cmd-norm[1]",
                                     "fcs/mixture-cmd-norm", "fcs/mixture-cmd-norm[1]"]
    condition = next(e for e in tree.getroot().iter("event") if e.get("name") == "Run-up").find("condition").text
    assert "propulsion/engine[1]/set-running eq 1" in condition


def test_a_turbine_gets_its_fuel_cutoff_off_and_no_magnetos():
    tree = ET.ElementTree(ET.fromstring(SCRIPT))
    all_engines(tree, [("turbine_engine", "direct", "fixed")])
    assert _sets(tree, "Set-up") == ["fcs/throttle-cmd-norm", "fcs/mixture-cmd-norm", "propulsion/cutoff_cmd"]


def test_the_take_off_script_names_the_aircraft_and_ends_after_the_harness_limits(tmp_path):
    script = tmp_path / "takeoff.xml"
    script.write_text(SCRIPT)
    sandbox = tmp_path / "sandbox"
    sandbox.mkdir()
    copy = takeoff_script(script, "c172m", None, [("piston_engine", "propeller", "fixed")], 200.0, sandbox)
    root = ET.parse(copy).getroot()
    assert copy.parent == sandbox and script.read_text() == SCRIPT          # a copy; the original untouched
    assert root.find("use").attrib == {"aircraft": "c172m", "initialize": "runway"}
    # a run-up while leaning, the roll, the longer of the caller's climb and the climb runs' limit
    assert float(root.find("run").get("end")) == pytest.approx(LEAN_RUNUP_LIMIT_S + T_LIMIT_S
                                                                + max(200.0, CLIMB_RUN_LIMIT_S), abs=0.05)


def test_a_malformed_or_aircraftless_script_is_refused_naming_the_file(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<runscript><run>")
    with pytest.raises(ValueError, match=r"script file .*bad.xml: malformed XML"):
        takeoff_script(bad, "c172m", None, [], 90.0, tmp_path)
    bare = tmp_path / "bare.xml"
    bare.write_text("<runscript><run end='10'/></runscript>")
    with pytest.raises(ValueError, match=r"script file .*bare.xml: no <use> element"):
        takeoff_script(bare, "c172m", None, [], 90.0, tmp_path)


def _package_aircraft(tmp_path):
    package = tmp_path / "package" / "jet"
    package.mkdir(parents=True)
    (package / "jet.xml").write_text('<fdm_config name="jet"><metrics/><input port="1137"/>'
                                     '<output name="jet.csv" type="CSV" rate="10"/></fdm_config>')
    (package / "engine_table.xml").write_text("<table/>")
    return package


def test_a_stock_aircraft_loses_its_sockets_and_outputs_in_a_sandbox_copy(tmp_path):
    package = _package_aircraft(tmp_path)
    folder = without_output(package, "jet", tmp_path / "sandbox")
    root = ET.parse(folder / "jet.xml").getroot()
    assert root.find("input") is None and root.find("output") is None and root.find("metrics") is not None
    assert (folder / "engine_table.xml").is_symlink() and (folder / "engine_table.xml").resolve() == \
        (package / "engine_table.xml").resolve()
    assert ET.parse(package / "jet.xml").getroot().find("output") is not None     # the package untouched


def test_under_a_users_script_its_outputs_stay_and_are_written_in_the_sandbox(tmp_path):
    package = _package_aircraft(tmp_path)
    outputs = tmp_path / "sandbox" / "script-output"
    folder = without_output(package, "jet", tmp_path / "sandbox", outputs_to=outputs)
    root = ET.parse(folder / "jet.xml").getroot()
    assert root.find("input") is None
    assert root.find("output").get("name") == str(outputs / "jet.csv")


def test_a_users_script_takes_keys_not_resolved_conditions():
    from harness.sim.flight.script_session import ScriptSession
    session = ScriptSession.__new__(ScriptSession)        # the refusal comes before anything is loaded
    with pytest.raises(ValueError, match="conditions: a user's script takes case keys"):
        session.run(conditions=object())


def test_a_case_without_a_mass_flies_the_model_as_loaded_held_to_its_mtow():
    """c172x loads at 1124.9 kg, above the 2400 lb (1088.6 kg) its profile holds it to (profiles/c172x.toml)."""
    from harness.sim.conditions import default_mass_kg, resolve_conditions
    from harness.sim.model.aircraft_xml import ModelParameters
    heavy = ModelParameters(mass_kg=1124.9, wing_area_m2=16.2, span_m=11.0, mu=0.02, max_mass_kg=1088.6)
    assert default_mass_kg(heavy) == 1088.6
    assert resolve_conditions({}, heavy).mass_kg == 1088.6
    assert resolve_conditions({"mass_kg": 1100.0}, heavy).mass_kg == 1100.0      # a given mass is the case's
    light = ModelParameters(mass_kg=852.7, wing_area_m2=16.2, span_m=11.0, mu=0.02, max_mass_kg=1088.6)
    assert default_mass_kg(light) == 852.7
    assert default_mass_kg(ModelParameters(mass_kg=852.7, wing_area_m2=16.2, span_m=11.0, mu=0.02)) == 852.7
