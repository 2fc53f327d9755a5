"""The engine and the run-up: Lycoming's temperature correction and leaning for maximum rpm.

Sources: Lycoming's temperature correction of full-throttle power, hp = hp_std sqrt(T_std/T)
(absolute temperatures; systems/o320_temperature.xml), the ISA temperature at the pressure
altitude (ICAO Doc 7488), and note 1 of the 172M flight manual's take-off chart
(172M POH (1976) Section 5): full rich at or below 3000 ft, above leaned to give maximum rpm in
a full-throttle static run-up.
"""
import shutil

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analytic import atmosphere
from harness.sim import units
from harness.sim.flight.leaning import LEAN_ABOVE_M
from harness.sim.flight.session import Session
from harness.sim.model.aircraft import REPO_ROOT

pytestmark = pytest.mark.jsbsim


@pytest.fixture(scope="module")
def c172m():
    session = Session("c172m")
    yield session
    session.close()


def _runup(session, keys):
    """The run-up on the brakes of one case, up to brake release: (result, last row before release)."""
    result = session.run(keys)
    df = result.timehistory
    return result, df.iloc[int(np.searchsorted(df["t_s"].to_numpy(), 0.0)) - 1]


@settings(max_examples=8, deadline=None)
@given(pa_m=st.floats(0.0, 2438.4), isa_offset_k=st.floats(-25.0, 30.0))
def test_bsfc_follows_the_lycoming_temperature_correction(c172m, pa_m, isa_offset_k):
    # ISFC_std sqrt(T_std/T) makes the indicated power go with 1/sqrt(T) instead of JSBSim's 1/T
    oat_c = float(atmosphere.isa_temperature_c(pa_m)) + isa_offset_k
    c = c172m.conditions({"pressure_altitude_m": pa_m, "oat_c": oat_c})
    c172m.prepare(c)
    fdm = c172m.fdm
    fdm.run()
    t_std_k = float(atmosphere.isa_temperature_c(fdm["atmosphere/pressure-altitude"] * units.FT_M)) + 273.15
    t_k = fdm["atmosphere/T-R"] * units.RANKINE_K
    expected = fdm["propulsion/o320/bsfc-std-lbs_hphr"] * np.sqrt(t_std_k / t_k)
    assert fdm["propulsion/engine/bsfc-lbs_hphr"] == pytest.approx(expected, rel=1e-6)


def test_hot_day_costs_lycoming_power_not_jsbsim_air_mass(c172m):
    # at sea level, ISA+20 K: Lycoming sqrt(288.15/308.15) = 0.967 on indicated power; measured on
    # brake power, whose friction is not scaled, and at the hot day's own (higher) static rpm
    _, std = _runup(c172m, {"oat_c": 15.0})
    _, hot = _runup(c172m, {"oat_c": 35.0})
    lycoming = np.sqrt(288.15 / 308.15)
    ratio = hot["power_w"] / std["power_w"]
    assert lycoming - 0.015 < ratio < lycoming + 0.005, ratio   # JSBSim alone: 0.915 (JSBSIM-NOTES)


@pytest.mark.parametrize("aircraft", ["c172_roll", "c172m", "c172p"])
def test_full_rich_at_or_below_3000_ft(aircraft):
    session = Session(aircraft)
    result, before = _runup(session, {"pressure_altitude_m": LEAN_ABOVE_M - 1.0})
    assert result.engine == {"mixture": 1.0, "leaned": False, "runup": "full throttle on the brakes"}
    assert before["mixture"] == 1.0


@pytest.mark.parametrize("aircraft, pa_ft", [("c172m", 5000.0), ("c172m", 8000.0), ("c172p", 7000.0)])
def test_leaning_finds_the_rpm_maximum(aircraft, pa_ft):
    # the procedure's mixture against a coarser, fully settled sweep on the brakes: none turns faster
    session = Session(aircraft)
    keys = {"pressure_altitude_m": pa_ft * units.FT_M}
    result, before = _runup(session, keys)
    assert result.engine["leaned"] and result.engine["mixture"] < 1.0
    assert before["mixture"] == pytest.approx(result.engine["mixture"])
    rpm_leaned = result.engine["rpm"]
    c = session.conditions(keys)
    coarse = {}
    for mixture in np.arange(1.0, 0.55, -0.05):
        session.prepare(c)          # a fresh load, the case, the atmosphere: as a run starts
        fdm = session.fdm
        fdm["takeoff/release-at-sec"] = 1e9
        while fdm["simulation/sim-time-sec"] < 2.0:
            fdm.run()
        fdm["fcs/mixture-cmd-norm"] = float(mixture)
        while fdm["simulation/sim-time-sec"] < 40.0:
            fdm.run()
        coarse[round(float(mixture), 2)] = fdm["propulsion/engine/engine-rpm"]
    best = max(coarse, key=coarse.get)
    assert coarse[best] <= rpm_leaned + 1.0, (coarse, result.engine)
    assert abs(best - result.engine["mixture"]) <= 0.05 + 1e-9
    assert rpm_leaned > coarse[1.0] + 5.0     # leaning pays above 3000 ft (JSBSIM-NOTES: up to 45 % of the power)


# A constant-speed load in place of the fixed-pitch propeller, so that the engine's full-throttle
# power can be compared at one rpm, as Lycoming's charts give it: the governor holds 2400 rpm by
# the blade angle (C_P from 0.001 at 5 deg to 0.12 at 60 deg), and it gives no thrust.
_GOVERNED_LOAD = """<?xml version="1.0"?>
<propeller name="constant-speed test load, 2400 rpm">
  <ixx unit="SLUG*FT2"> 2.9 </ixx>
  <diameter unit="IN"> 75.0 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 1.0 </gearratio>
  <minpitch> 5 </minpitch> <maxpitch> 60 </maxpitch>
  <minrpm> 2400 </minrpm> <maxrpm> 2400 </maxrpm>
  <constspeed> 1 </constspeed>
  <table name="C_THRUST" type="internal"> <tableData>
          5     60
    0.0   0.0   0.0
    1.0   0.0   0.0
  </tableData> </table>
  <table name="C_POWER" type="internal"> <tableData>
          5     60
    0.0   0.001 0.12
    1.0   0.001 0.12
  </tableData> </table>
</propeller>
"""


@pytest.fixture(scope="module")
def governed(tmp_path_factory):
    root = tmp_path_factory.mktemp("governed")
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO_ROOT / folder, root / folder)
    (root / "engine" / "prop_DTM7553.xml").write_text(_GOVERNED_LOAD)
    session = Session("c172m", root=root)
    yield session
    session.close()


def _best_power_at_2400_rpm(session, pa_m, oat_c):
    """Full throttle on the brakes, 2400 rpm held, the mixture of most power (swept as the harness leans)."""
    session.prepare(session.conditions({"pressure_altitude_m": pa_m, "oat_c": oat_c}))
    fdm = session.fdm               # prepare loads it afresh
    fdm["takeoff/release-at-sec"] = 1e9
    while fdm["simulation/sim-time-sec"] < 20.0:
        fdm.run()
    assert fdm["propulsion/engine/engine-rpm"] == pytest.approx(2400.0, abs=1.0)
    best = 0.0
    for mixture in np.arange(1.0, 0.55, -0.01):
        fdm["fcs/mixture-cmd-norm"] = float(mixture)
        fdm.run()
        fdm.run()
        best = max(best, fdm["propulsion/engine/power-hp"])
    return best


@settings(max_examples=10, deadline=None)
@given(pa_ft=st.floats(0.0, 8000.0), isa_offset_k=st.floats(-20.0, 25.0))
def test_full_throttle_power_lapse_against_lycoming(governed, pa_ft, isa_offset_k):
    # at one rpm, best-power mixture: P / P_SL,ISA = Gagg-Ferrar (1.132 sigma - 0.132, sigma at the
    # standard temperature of the pressure altitude) x Lycoming's sqrt(T_std / T). Measured: within
    # -3.4 .. +0.8 % over 0-8000 ft x ISA-20..+20 (JSBSim's friction makes it a little steeper)
    pa_m = pa_ft * units.FT_M
    t_std_c = float(atmosphere.isa_temperature_c(pa_m))
    sigma = float(atmosphere.density_kgm3(pa_m, t_std_c)) / atmosphere.RHO_SL_KGM3
    expected = (1.132 * sigma - 0.132) * np.sqrt((t_std_c + 273.15) / (t_std_c + isa_offset_k + 273.15))
    p0 = _best_power_at_2400_rpm(governed, 0.0, 15.0)
    p = _best_power_at_2400_rpm(governed, pa_m, t_std_c + isa_offset_k)
    assert p / p0 == pytest.approx(expected, rel=0.04)
