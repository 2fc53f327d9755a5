"""The power-lapse correction of a base engine and the mixture a high field starts at: pure parts, no JSBSim.

Sources: Gagg & Farrar's lapse P/P_SL = 1.132 sigma - 0.132 (as given by Gudmundsson, *General Aviation
Aircraft Design*, 2014, Eq. (7-16)); the ICAO standard atmosphere (Doc 7488), computed here independently of
``analytic.atmosphere`` from its defining constants; JSBSim's piston engine, equivalence ratio =
1.3 x mixture x 101325 Pa / p_amb (FGPiston.cpp, doFuelFlow).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from harness.sim.flight.leaning import richest_running_mixture
from harness.sim.model import power_lapse
from harness.sim.model.calibration import Calibration

FT = 0.3048


def isa_sigma(h_m: float) -> float:
    """ICAO troposphere: T = 288.15 - 0.0065 h, p = p0 (T/T0)^(g0/(R L)), sigma = (p/p0) (T0/T)."""
    t = 288.15 - 0.0065 * h_m
    return (t / 288.15) ** (9.80665 / (287.05287 * 0.0065) - 1.0)


def isa_pressure_pa(h_m: float) -> float:
    return 101325.0 * ((288.15 - 0.0065 * h_m) / 288.15) ** (9.80665 / (287.05287 * 0.0065))


@pytest.mark.parametrize("h_ft", [0.0, 3000.0, 8000.0, 12000.0])
def test_the_law_is_gagg_ferrar_on_the_standard_day(h_ft):
    sigma = isa_sigma(h_ft * FT)
    assert power_lapse.law_ratio(h_ft * FT) == pytest.approx(1.132 * sigma - 0.132, rel=1e-6)


def test_next_factors_scale_by_target_over_measured_and_refuse_a_dead_engine():
    # k_next = k x target / measured, altitude by altitude
    assert power_lapse.next_factors([1.0, 0.9], [0.95, 0.80], [0.90, 0.76]) == pytest.approx(
        (0.90 / 0.95, 0.9 * 0.76 / 0.80))
    with pytest.raises(ValueError, match="did not run"):
        power_lapse.next_factors([1.0], [float("nan")], [0.9])
    with pytest.raises(ValueError, match="did not run"):
        power_lapse.next_factors([1.0], [0.0], [0.9])


@pytest.mark.parametrize("altitudes, factors, why", [
    ([0.0], [1.0], "at least two"),
    ([0.0, 0.0], [1.0, 1.0], "must rise"),
    ([0.0, 100.0], [1.0, 2.5], "outside"),
    ([0.0, 100.0], [1.0, float("nan")], "outside"),
])
def test_a_bad_table_is_refused_naming_why(altitudes, factors, why):
    with pytest.raises(ValueError, match=why):
        power_lapse.check_table(altitudes, factors)
    with pytest.raises(ValueError, match=why):
        Calibration(1.0, 25.0, 1000.0, 5.0, power_lapse=tuple(zip(altitudes, factors, strict=True)))


def test_the_system_divides_the_base_isfc_by_the_factor_of_the_pressure_altitude():
    system = power_lapse.system_element([0.0, 914.4], [1.0, 0.95], power_lapse.ENGINE_BSFC)
    rows = [line.split() for line in system.find(".//tableData").text.strip().splitlines()]
    assert [(float(h), float(k)) for h, k in rows] == [(0.0, 1.0), (pytest.approx(3000.0), 0.95)]  # ft, as JSBSim
    assert system.find(".//independentVar").text == "atmosphere/pressure-altitude"
    quotient = system.find(".//quotient")
    assert [p.text for p in quotient] == [power_lapse.BASE_BSFC, power_lapse.FACTOR]
    assert system.find(".//output").text == power_lapse.ENGINE_BSFC
    ET.fromstring(ET.tostring(system))      # well-formed


@pytest.mark.parametrize("h_ft", [0.0, 3000.0, 8000.0])
def test_full_rich_is_where_the_sweep_starts_while_the_engine_runs_on_it(h_ft):
    # phi at full rich = 1.3 x 101325 / p: 1.30, 1.45, 1.75 (below the 1.78 at which it is still taken)
    assert richest_running_mixture(isa_pressure_pa(h_ft * FT)) == 1.0


@pytest.mark.parametrize("h_ft", [10000.0, 12000.0])
def test_a_high_field_starts_leaned_to_a_mixture_the_engine_runs_on(h_ft):
    # full rich would be phi 1.89 / 2.01, past the end of JSBSim's mixture table (fuel/air 0.125, phi 1.84);
    # the start is phi 1.69: mixture = 1.69 / 1.3 x p / 101325
    p = isa_pressure_pa(h_ft * FT)
    mixture = richest_running_mixture(p)
    assert mixture == pytest.approx(1.69 / 1.3 * p / 101325.0)
    assert 1.3 * mixture * 101325.0 / p / 14.7 < 0.125


def test_theta_r_by_weight_interpolates_the_shift_and_holds_the_ends():
    cal = Calibration(1.0, 25.0, 1156.0, 5.0, theta_rotate_deg=10.0,
                      theta_rotate_shift=((998.0, 0.5), (1089.0, 0.2), (1156.0, 0.0)))
    assert cal.theta_rotate_at(1156.0) == 10.0
    assert cal.theta_rotate_at(1089.0) == pytest.approx(10.2)
    assert cal.theta_rotate_at((998.0 + 1089.0) / 2) == pytest.approx(10.35)
    assert cal.theta_rotate_at(900.0) == pytest.approx(10.5)            # the lightest weight's shift held
    assert Calibration(1.0, 25.0, 1156.0, 5.0).theta_rotate_at(1000.0) is None
    assert np.isclose(Calibration(1.0, 25.0, 1156.0, 5.0, theta_rotate_deg=9.0).theta_rotate_at(1.0), 9.0)
