"""The engine audit of a calibrated base, the mixture at a high field and climbs that start in the air.

Sources: Gagg & Farrar's lapse, 1.132 sigma - 0.132 at constant rpm on the standard day (SAE 340096, 1934; the
law ``harness.sim.model.power_lapse`` cites); the ICAO standard atmosphere; the Cessna 172S flight manual's climb
table (``reference/poh_c172s_climb.csv``: its altitudes and OATs, not its rates) and speeds by weight
(``reference/poh_c172s_speeds_by_weight.csv``); c172s's calibration record (``aircraft/c172s/calibration.json``),
which the audit wrote: flying the base again reproduces what it measured.
"""
from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analytic.atmosphere import isa_temperature_c
from harness.sim import units
from harness.sim.flight.session import Session
from harness.sim.model.technique import kias_to_kcas
from harness.sim.record.climb import AIR_WINDOW_FT, measure_climb_from_air
from harness.studies import engine_audit

pytestmark = pytest.mark.jsbsim

REPO = Path(__file__).resolve().parents[2]
RECORD = json.loads((REPO / "aircraft" / "c172s" / "calibration.json").read_text())


@pytest.fixture(scope="module")
def c172s():
    with Session("c172s") as session:
        yield session


def _torque_ratios(session, altitudes_ft):
    torques = [engine_audit.runup(session, h * units.FT_M)["torque_nm"] for h in altitudes_ft]
    return np.array(torques) / torques[0]


@pytest.fixture(scope="module")
def without_gain(c172s):
    """c172s without the leaned gain its climb table fitted: the engine as the audit corrected it."""
    with Session("c172s", calibration=replace(c172s.calibration, leaned_gain=0.0)) as session:
        yield session


def test_c172s_full_throttle_torque_follows_gagg_ferrar_from_sea_level_to_8000_ft(without_gain):
    # the corrected engine, at the manual's mixture technique (full rich at 2000 ft, leaned at 6000 and 8000 ft)
    altitudes = [0.0, 2000.0, 6000.0, 8000.0]
    sigma = np.array([_density(h, float(isa_temperature_c(h * units.FT_M))) for h in altitudes]) / 1.225
    assert _torque_ratios(without_gain, altitudes) == pytest.approx(1.132 * sigma - 0.132, abs=0.005)


def test_the_leaned_gain_acts_on_a_leaned_engine_only(c172s, without_gain):
    """y on the indicated power of a leaned engine (``harness.sim.model.calibration``, constant 4): at 2000 ft,
    full rich, the run-up is the same to the last digit; at 6000 ft, leaned, the brake power rises by more than y (the
    friction and pumping losses do not grow with it) and by less than twice y."""
    y = c172s.calibration.leaned_gain
    assert y > 0.0
    low = [engine_audit.runup(s, 2000.0 * units.FT_M) for s in (c172s, without_gain)]
    assert low[0]["power_w"] == pytest.approx(low[1]["power_w"], rel=1e-12) and not low[0]["leaned"]
    high = [engine_audit.runup(s, 6000.0 * units.FT_M) for s in (c172s, without_gain)]
    assert high[0]["leaned"] and high[1]["leaned"]
    assert 1.0 + y < high[0]["power_w"] / high[1]["power_w"] < 1.0 + 2.0 * y


def test_the_base_engine_flown_again_departs_from_the_law_as_its_record_says(c172s):
    lapse = RECORD["engine"]["power_lapse"]
    assert lapse["corrected"] and lapse["base_worst_departure"] > engine_audit.LAPSE_TOLERANCE
    # the record's base table is at best-power mixture (leaned for maximum rpm at every altitude)
    with Session("c172s", calibration=replace(c172s.calibration, power_lapse=(), leaned_gain=0.0)) as bare:
        bare.lean_above_m = -np.inf
        ratio = _torque_ratios(bare, [0.0, 3000.0])[1]
    at = lapse["base"]["pressure_altitude_ft"].index(3000.0)
    assert ratio == pytest.approx(lapse["base"]["torque_ratio"][at], abs=1e-4)
    sigma = _density(3000.0, float(isa_temperature_c(3000.0 * units.FT_M))) / 1.225
    assert ratio > 1.132 * sigma - 0.132 + 0.03      # the package's IO-360 file: 3 % and more above the law


def test_a_high_field_take_off_runs_its_engine_from_a_leaned_start(c172s):
    # at 10 000 ft full rich is phi 1.89, beyond JSBSim's mixture table: the run-up starts leaned and is leaned
    result = c172s.run({"pressure_altitude_m": 10000.0 * units.FT_M})
    assert result.engine["leaned"] and result.engine["mixture"] < 0.85
    df = result.timehistory
    before = df.iloc[int(np.searchsorted(df["t_s"].to_numpy(), 0.0)) - 1]
    assert before["rpm"] > 1800.0
    assert result.events.get("liftoff"), result.status


def test_the_atmosphere_settles_at_isa_plus_45_k_at_10000_ft(c172s):
    # the 172S climb table's hottest cell there: 40 C at 10 000 ft, ISA + 44.8 K
    c = c172s.conditions({"pressure_altitude_m": 10000.0 * units.FT_M, "oat_c": 40.0})
    c172s.prepare(c)
    fdm = c172s.fdm
    assert fdm["atmosphere/pressure-altitude"] - fdm["position/h-agl-ft"] == pytest.approx(10000.0, abs=0.01)
    assert fdm["atmosphere/T-R"] * units.RANKINE_K - 273.15 == pytest.approx(40.0, abs=1e-3)


@pytest.mark.parametrize("h_ft, oat_c", [(10000.0, 40.0), (12000.0, 20.0), (0.0, -20.0)])
def test_a_climb_table_row_is_flown_from_the_air_through_its_own_altitude(c172s, h_ft, oat_c):
    # rows of reference/poh_c172s_climb.csv a take-off at their altitude could not fly (10 000 ft at 40 C, 12 000
    # ft) or that lie at its coldest (sea level, -20 C): flown from the air at the table's 72/74 KIAS
    table = pd.read_csv(REPO / "reference" / "poh_c172s_climb.csv")
    row = table[(table.pressure_altitude_ft == h_ft) & (table.oat_c == oat_c)].iloc[0]
    v = float(kias_to_kcas(row.climb_speed_kias, "172S", 0.0)) * units.KT_MPS
    m = measure_climb_from_air(c172s, h_ft * units.FT_M, oat_c, v, mass_kg=row.weight_lb * units.LB_KG,
                               flap_cmd_norm=0.0)
    assert m["roc_mps"] > 0.0
    assert abs(m["h_mean_m"]) < 0.2 * (AIR_WINDOW_FT[1] - AIR_WINDOW_FT[0]) * units.FT_M   # about the row's altitude
    assert m["rho_kgm3"] == pytest.approx(_density(h_ft, oat_c), rel=0.02)


def _density(h_ft, oat_c):
    """rho = p / (R T) at the pressure altitude, the ICAO pressure of it (Doc 7488) and the row's OAT."""
    p = 101325.0 * (1.0 - 6.5e-3 * h_ft * units.FT_M / 288.15) ** 5.25588
    return p / (287.05287 * (oat_c + 273.15))


def test_the_session_flies_a_take_off_as_before_after_a_climb_from_the_air(c172s):
    first = c172s.run({"oat_c": 15.0})
    measure_climb_from_air(c172s, 4000.0 * units.FT_M, float(isa_temperature_c(4000.0 * units.FT_M)),
                           37.0, flap_cmd_norm=0.0)
    again = c172s.run({"oat_c": 15.0})
    assert again.events["liftoff"]["s_m"] == pytest.approx(first.events["liftoff"]["s_m"], rel=1e-6)


@pytest.mark.parametrize("weight_lb", [2550.0, 2200.0])
def test_the_generic_pilot_lifts_off_at_its_command_and_the_manuals_speed_by_weight(c172s, weight_lb):
    # reference/poh_c172s_speeds_by_weight.csv: 51 KIAS at 2550 lb (fitted on the row), 44 KIAS at 2200 lb (not
    # fitted), each through the 172S manual's airspeed calibration at flaps 10 (reference/airspeed_calibration.csv).
    # A proportional pitch loop lifted the package's c172r off 2.9 deg below its command (measured); with the
    # integral it overshoots by 0.7 deg (measured: the integral winds up while the rotation ramps), and the
    # lift-off is 0.8 kt fast at 2550 lb, 1.6 kt at 2200 lb
    speeds = pd.read_csv(REPO / "reference" / "poh_c172s_speeds_by_weight.csv").set_index("weight_lb")
    mass_kg = weight_lb * units.LB_KG
    result = c172s.run({"mass_kg": mass_kg, "oat_c": 15.0})
    df = result.timehistory
    k = int(np.searchsorted(df["t_s"].to_numpy(), result.events["liftoff"]["t_s"]))
    assert df["theta_deg"].iloc[k] == pytest.approx(c172s.calibration.theta_rotate_at(mass_kg), abs=1.0)
    manual_kcas = float(kias_to_kcas(speeds.loc[weight_lb, "liftoff_kias"], "172S", 10.0))
    assert df["vcas_mps"].iloc[k] / units.KT_MPS == pytest.approx(manual_kcas, abs=2.0)
