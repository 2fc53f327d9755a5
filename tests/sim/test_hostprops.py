"""Properties a model reads from its simulator host, defined by the harness (six package aircraft
stopped with JSBSim's "The property ... does not exist").

Sources: the toy model written here (what it reads and what it declares is known by construction), the
jsbsim package's fokker100 (``aircraft/fokker100/Systems/pushback.xml`` reads
``/sim/model/pushback/position-norm``, which nothing in the model sets: JSBSim's own error on main
named it) and fokker50 (``fokker50.xml``: its EEC writes ``fcs/throttle-cmd-norm`` = 0.825, the
multiplier's default, x ``/controls/engines/engine/throttle`` every step).
"""
import json
import xml.etree.ElementTree as ET

import clirun
import jsbsim
import pytest

from harness.sim.flight import hostprops
from harness.sim.flight.xmlprep import mirror_controls

TOY = """<?xml version="1.0"?>
<fdm_config name="toy">
  <fileheader><description>reads and/or writes; for JSBSim/standalone.</description></fileheader>
  <system file="host"/>
  <flight_control name="fcs">
    <channel name="engine">
      <fcs_function name="fcs/throttle-from-host">
        <function><product>
          <property>fcs/multiplier</property>
          <property>/controls/engines/engine/throttle</property>
        </product></function>
        <output>fcs/throttle-cmd-norm</output>
      </fcs_function>
    </channel>
  </flight_control>
</fdm_config>
"""
HOST_SYSTEM = """<?xml version="1.0"?>
<system name="host">
  <property value="0">systems/host/declared</property>
  <channel name="c">
    <switch name="systems/host/linked">
      <default value="-1"/>
      <test value="systems/host/declared">
        /sim/model/pushback/position-norm gt 0.95
      </test>
    </switch>
    <fcs_function name="systems/host/scale">
      <function><quotient><value>0.026</value><property>systems/radar/range</property></quotient></function>
    </fcs_function>
    <summer name="systems/host/sum"><input>-gear/unit[0]/wheel-speed-fps</input></summer>
  </channel>
</system>
"""
#: what JSBSim would hold after loading the toy: its declarations, its components' names and outputs,
#: its own gear property, and the FCS's throttle command
TOY_TREE = {"fcs/multiplier", "fcs/throttle-cmd-norm", "fcs/throttle-from-host", "systems/host/declared",
            "systems/host/linked", "systems/host/scale", "systems/host/sum", "gear/unit[0]/wheel-speed-fps"}


class _Tree:
    """A loaded model's property tree, as far as ``hostprops.find`` asks it."""

    def __init__(self, names):
        self.names = set(names)

    def get_property_manager(self):
        return self

    def hasNode(self, name):
        return name in self.names


def test_the_scan_finds_the_properties_no_part_of_the_model_defines(tmp_path):
    (tmp_path / "Systems").mkdir()
    (tmp_path / "toy.xml").write_text(TOY)
    (tmp_path / "Systems" / "host.xml").write_text(HOST_SYSTEM)
    reads = hostprops.model_reads(tmp_path / "toy.xml", tmp_path)
    # the prose of the description is not read (and/or, JSBSim/standalone)
    assert not {"and/or", "JSBSim/standalone"} & set(reads.names)
    host = hostprops.find(_Tree(TOY_TREE), reads, controls=["fcs/throttle-cmd-norm"])
    assert list(host) == ["/controls/engines/engine/throttle", "/sim/model/pushback/position-norm",
                          "systems/radar/range"]
    # a switch's condition: 0 leaves it unthrown; a divisor: 1, since 0.026 / 0 is infinite
    assert host["/sim/model/pushback/position-norm"].value == 0.0
    assert host["systems/radar/range"].value == 1.0
    # the throttle command is computed from the host's throttle: the harness's setting goes there too
    throttle = host["/controls/engines/engine/throttle"]
    assert throttle.value == 0.0 and throttle.carries == "fcs/throttle-cmd-norm"


def test_a_carried_control_is_set_in_its_host_property_as_well():
    tree = ET.ElementTree(ET.fromstring(
        '<runscript><run><event name="Run-up"><set name="fcs/throttle-cmd-norm">'
        '<function><property>takeoff/runup-throttle</property></function></set>'
        '<set name="fcs/mixture-cmd-norm" value="1"/></event></run></runscript>'))
    mirror_controls(tree, {"fcs/throttle-cmd-norm": ["/controls/engines/engine/throttle"]})
    sets = tree.getroot().find("run/event").findall("set")
    assert [s.get("name") for s in sets] == ["fcs/throttle-cmd-norm", "/controls/engines/engine/throttle",
                                             "fcs/mixture-cmd-norm"]
    assert sets[1].findtext("function/property") == "takeoff/runup-throttle"


def test_a_property_jsbsim_names_at_run_ic_is_defined_and_tried_again():
    class Fdm:
        def __init__(self):
            self.values, self.calls = {}, 0

        def __setitem__(self, name, value):
            self.values[name] = value

        def run_ic(self):
            self.calls += 1
            for name in ("a/b", "c/d"):
                if name not in self.values:
                    raise jsbsim.BaseError(f"FGPropertyValue::GetValue() The property {name} does not exist")
    fdm, host = Fdm(), {}
    hostprops.run_ic(fdm, host)
    assert fdm.calls == 3 and fdm.values == {"a/b": 0.0, "c/d": 0.0} and list(host) == ["a/b", "c/d"]


@pytest.mark.jsbsim
def test_fokker100_flies_with_its_hosts_pushback_property_defined(tmp_path):
    got = clirun.run(["run", "--aircraft", "fokker100", "--out", tmp_path])
    assert got.returncode == 0, got.stderr
    run = json.loads((tmp_path / "run.json").read_text())
    pushback = run["host_properties"]["/sim/model/pushback/position-norm"]
    assert pushback["value"] == 0.0 and pushback["carries"] is None
    [line] = [x for x in got.stdout.splitlines() if "host properties defined by the harness" in x]
    assert "/sim/model/pushback/position-norm = 0" in line


@pytest.mark.jsbsim
def test_fokker50s_host_throttle_carries_the_harness_throttle():
    from harness.sim.flight.session import Session
    with Session("fokker50") as session:
        assert session.host_properties["/controls/engines/engine[1]/throttle"].carries == "fcs/throttle-cmd-norm[1]"
        session.run({})
        fdm = session.fdm
        # full throttle after brake release (scripts/takeoff.xml), through the EEC's 0.825 (fokker50.xml)
        assert fdm["/controls/engines/engine/throttle"] == 1.0
        assert fdm["fcs/throttle-cmd-norm"] == pytest.approx(0.825, abs=1e-12)
        assert fdm["fcs/throttle-cmd-norm[1]"] == pytest.approx(0.825, abs=1e-12)
