"""The tail-dragger detection from the gear's contact points (harness.sim.model.gear).

Sources: the contact points and empty CGs of the jsbsim package's aircraft files (their
<ground_reactions> and <mass_balance><location name="CG">, read here), and the geometry of a
point dz above and dx aft of the main axle touching the ground at a nose-up pitch atan2(dz, dx).
"""
import math
import xml.etree.ElementTree as ET

import pytest

from harness.sim.model.aircraft import PACKAGE_ROOT
from harness.sim.model.aircraft_xml import Contact, read_xml
from harness.sim.model.gear import tail_dragger, three_point_deg


def _file_cg_x_in(name):
    """The empty CG's x of a package aircraft, as its file writes it (inches in these files)."""
    root = ET.parse(PACKAGE_ROOT / "aircraft" / name / f"{name}.xml").getroot()
    location = root.find("mass_balance/location")
    assert (location.get("unit") or "IN").upper() == "IN"
    return float(location.findtext("x"))


def _wheels(name):
    return read_xml(PACKAGE_ROOT / "aircraft" / name / f"{name}.xml", PACKAGE_ROOT).contacts


def test_the_j3cub_is_a_tail_dragger_with_its_files_three_point_attitude():
    # J3Cub.xml: CG x -3.94 in; LEFT_MAIN/RIGHT_MAIN at x -12.60, y -/+35.83, z -77.17; TAIL at
    # x 189.37, z -33.86: the mains ahead of the CG, the tail wheel aft
    gear = tail_dragger(_wheels("J3Cub"), _file_cg_x_in("J3Cub"))
    assert gear is not None
    assert {m.name for m in gear.mains} == {"LEFT_MAIN", "RIGHT_MAIN"} and gear.tail.name == "TAIL"
    assert gear.three_point_deg == pytest.approx(math.degrees(math.atan2(-33.86 + 77.17, 189.37 + 12.60)), abs=1e-9)
    assert gear.three_point_deg == pytest.approx(12.10, abs=0.01)


def test_the_p51d_is_a_tail_dragger():
    # p51d.xml: CG x 96.5 in; mains at x 78, z -89.5; TAIL_LG at x 282, z -47 (its structure points are no wheels)
    gear = tail_dragger(_wheels("p51d"), _file_cg_x_in("p51d"))
    assert gear is not None and gear.tail.name == "TAIL_LG"
    assert gear.three_point_deg == pytest.approx(math.degrees(math.atan2(89.5 - 47.0, 282.0 - 78.0)), abs=1e-9)


@pytest.mark.parametrize("name", ["c172x", "c172p", "wrightFlyer1903"])
def test_a_tricycle_or_a_gear_all_ahead_of_the_cg_is_not_a_tail_dragger(name):
    # c172x.xml: nose gear x -6.8 ahead of the CG (41.0), mains x 58.2 aft; wrightFlyer1903.xml: its four
    # skids at x -25 and -5, all ahead of its CG at x 0
    assert tail_dragger(_wheels(name), _file_cg_x_in(name)) is None


def test_written_layouts():
    mains = [Contact("L", 0.0, 0, -30.0, -60.0), Contact("R", 0.0, 1, 30.0, -60.0)]
    tail = Contact("T", 200.0, 2, 0.0, -25.0)
    # a point 35 in above and 200 in aft of the main axle: atan2(35, 200)
    assert three_point_deg(mains, tail) == pytest.approx(math.degrees(math.atan2(35.0, 200.0)))
    assert tail_dragger([*mains, tail], cg_x_in=20.0) is not None
    # the same wheels with the CG behind the tail wheel, or ahead of the mains: not a tail-dragger
    assert tail_dragger([*mains, tail], cg_x_in=210.0) is None
    assert tail_dragger([*mains, tail], cg_x_in=-10.0) is None
    # a bicycle: two wheels ahead on the centre line
    centre = [Contact("F1", 0.0, 0), Contact("F2", -20.0, 1), tail]
    assert tail_dragger(centre, cg_x_in=20.0) is None
    # a wheel exactly under the CG belongs to neither side: no layout is guessed
    assert tail_dragger([*mains, tail, Contact("C", 20.0, 3)], cg_x_in=20.0) is None
