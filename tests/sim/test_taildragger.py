"""A tail-dragger flown by the generic pilot's tail-dragger technique (scripts/takeoff.xml, "Tail up").

The jsbsim package's J3Cub (the fastest of its tail-draggers to fly): its gear found from its contact
points (harness.sim.model.gear), it holds the centre line and lifts off with its tail raised in the roll.
Sources: the run check's runway half width (RUNWAY_HALF_WIDTH_M, ICAO's narrowest runway); the
three-point attitude from the contact points of J3Cub.xml (12.1 deg, tests/sim/test_gear.py).
"""
import pytest

from harness.sim.flight.session import Session
from harness.sim.model.gear import THETA_TAIL_UP_DEG, tail_dragger
from harness.sim.record.timehistory import RUNWAY_HALF_WIDTH_M

pytestmark = pytest.mark.jsbsim


@pytest.fixture(scope="module")
def cub():
    session = Session("J3Cub")
    result = session.run({})
    gear = tail_dragger(session.xml.contacts, session.fdm["inertia/cg-x-in"])
    session.close()
    return result, gear


def test_the_cub_holds_the_centre_line_and_lifts_off(cub):
    result, gear = cub
    assert gear is not None
    assert result.status == "ok", result.status
    assert result.checks["max_lateral_m"] < RUNWAY_HALF_WIDTH_M
    assert result.events["liftoff"]["s_m"] > 0.0


def test_the_cub_rolls_with_its_tail_up(cub):
    result, gear = cub
    df = result.timehistory
    roll = df[df["phase"] == 2]
    # at rest on the brakes it sits at its three-point attitude (the springs' compression: within 1 deg)
    assert roll["theta_deg"].iloc[0] == pytest.approx(gear.three_point_deg, abs=1.0)
    # in the roll the pilot raises the tail towards the level attitude: the tail wheel leaves the runway
    # before the rotation and the attitude comes down by most of the way to the level
    assert roll["wow_tail"].iloc[-1] == 0
    drop_deg = gear.three_point_deg - roll["theta_deg"].min()
    assert drop_deg > 0.75 * (gear.three_point_deg - THETA_TAIL_UP_DEG)
