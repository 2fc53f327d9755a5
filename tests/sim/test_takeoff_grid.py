"""The 72-case grid on every aircraft: valid take-offs, on the centre line.

0-8000 ft pressure altitude x 0/20/40 C x concrete/grass x wind -2/+5 m/s at 1043 kg
(2300 lb): the tailwind and the headwind, the longest roll and the shortest, with no wind between
them. Above 3000 ft each run leans for maximum rpm (172M manual, chart note 1). Without its
profile's steering and run checks the stock c172p runs more than 5 m off the centre line in many of
these cases, and c172_roll does not lift off in the hot and high ones.
"""
import itertools

import pytest

from analytic.energy import SCREEN_HEIGHT_M
from harness.runner.batch import run_batch
from harness.sim import units

pytestmark = pytest.mark.jsbsim

GRID = [dict(pressure_altitude_m=pa_ft * units.FT_M, oat_c=float(oat), surface=surface, headwind_mps=float(wind),
             mass_kg=1043.0)
        for pa_ft, oat, surface, wind in itertools.product((0, 1600, 3200, 4800, 6400, 8000), (0, 20, 40),
                                                           ("concrete", "grass"), (-2, 5))]
#: c172_roll at sea level in every case of the 108-case grid (0/20/40 C x concrete/grass x wind -2/0/+5 m/s), and
#: the corners of the hot and high where it cannot climb out (1600, 4800, 8000 ft x 0/40 C, concrete, no wind):
#: a failed run flies on for the 90 s a climb is given, seven times a take-off's steps, so the whole grid
#: cost a fifth of the suite's flights to say the same
SEA_LEVEL = list(itertools.product((0, 20, 40), ("concrete", "grass"), (-2, 0, 5)))
DRAGGY_GRID = ([dict(pressure_altitude_m=0.0, oat_c=float(oat), surface=surface, headwind_mps=float(wind),
                     mass_kg=1043.0) for oat, surface, wind in SEA_LEVEL]
               + [dict(pressure_altitude_m=pa_ft * units.FT_M, oat_c=float(oat), surface="concrete", headwind_mps=0.0,
                       mass_kg=1043.0) for pa_ft, oat in itertools.product((1600, 4800, 8000), (0, 40))])


@pytest.mark.parametrize("aircraft", ["c172m", "c172p", "c172x"])
def test_every_case_lifts_off_within_3_m_of_the_centre_line(aircraft):
    outcomes = run_batch(aircraft, GRID, processes=2)
    assert len(outcomes) == 72
    bad = [(o.keys, o.error or o.result.status) for o in outcomes if not o.ok or o.result.status != "ok"]
    assert bad == []
    worst = max(o.result.checks["max_lateral_m"] for o in outcomes)
    assert worst < 3.0, worst
    leaned = [o.result.engine["leaned"] for o in outcomes]
    assert sum(leaned) == 4 * 12          # 3200, 4800, 6400, 8000 ft are above 3000 ft


def test_the_documents_draggy_polar_says_why_where_it_cannot_climb():
    # c172_roll (C_D0 = 0.10) cannot climb out of ground effect hot and high, or not even reach v_R;
    # those runs are not take-offs and say why, instead of reporting a distance
    outcomes = run_batch("c172_roll", DRAGGY_GRID, processes=2)
    assert all(o.ok for o in outcomes)
    failed = [o for o in outcomes if o.result.status != "ok"]
    assert failed, "expected hot/high cases without a climb-out"
    # both ways of not climbing out are among them: too little climb in 90 s, and settling back onto the runway
    assert any("no climb to the screen height" in o.result.status for o in failed)
    assert any("settled back" in o.result.status for o in failed)
    sea_level = [o for o in outcomes if o.keys["pressure_altitude_m"] == 0.0]
    assert len(sea_level) == 18 and all(o.result.status == "ok" for o in sea_level)
    for o in failed:
        status = o.result.status
        assert ("settled back" in status or "no climb to the screen height" in status
                or "the excess thrust reaches zero before" in status
                or "the excess thrust is gone before the lift-off speed" in status), status
        # at or below 800 ft every case flies; a run must reach 50 ft within 90 s of lift-off,
        # and from 1600 ft up some do not, with the excess power that decides it
        assert o.keys["pressure_altitude_m"] > 800 * units.FT_M
        if "screen height" in status or "settled back" in status:
            assert "excess power of" in status, status
        if "no climb to the screen height" in status:
            # energy: at that excess power the 90 s allowed gain less than the 50 ft screen height
            # (measured: +19 ft/min at most, 8.7 m)
            assert o.result.checks["excess_power_at_climb_speed_mps"] * 90.0 < SCREEN_HEIGHT_M, status
