"""The air distance in energy terms (analytic/energy.py), and what it says of the 172M chart.

Sources: kinematics (a straight climb at constant speed; a level run at constant
acceleration), the chart's sea-level row (``reference/poh_c172m_takeoff_sea_level.csv``) and
the manual's figures (``reference/poh_c172m_figures.csv``).
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from analytic.energy import SCREEN_HEIGHT_M, energy_height_gain_m, mean_specific_excess_power_mps
from harness.io.reference import kias_to_kcas, poh_c172m_figures, poh_c172m_sea_level
from harness.reconcile.manual import chart_excess_power_fpm
from harness.sim.units import FT_M, KT_MPS

speeds = st.floats(20.0, 60.0)
distances = st.floats(50.0, 2000.0)


@given(v=speeds, d=distances)
def test_a_steady_climb_needs_its_rate_of_climb(v, d):
    # constant speed along a straight path of length d: the screen height in t = d / v,
    # so dh/dt = h v / d, and all of the excess power goes into height
    assert mean_specific_excess_power_mps(d, v, v) == pytest.approx(SCREEN_HEIGHT_M * v / d, rel=1e-12)


@given(v1=speeds, dv=st.floats(0.5, 10.0), d=distances)
def test_a_level_acceleration_needs_v_times_its_acceleration_over_g(v1, dv, d):
    # level (no screen height), constant acceleration a = (v2^2 - v1^2) / (2 d): the specific excess
    # power is v a / g at every instant, and the time-mean of v is (v1 + v2) / 2
    v2 = v1 + dv
    a = (v2 ** 2 - v1 ** 2) / (2.0 * d)
    expected = a * (v1 + v2) / 2.0 / 9.80665
    assert mean_specific_excess_power_mps(d, v1, v2, screen_height_m=0.0) == pytest.approx(expected, rel=1e-12)


def test_energy_height_adds_the_kinetic_energy():
    # h_E = h + v^2 / (2 g): from 29 to 31 m/s at 15.24 m
    assert energy_height_gain_m(29.0, 31.0) == pytest.approx(15.24 + (31.0 ** 2 - 29.0 ** 2) / (2 * 9.80665), rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -5.0, np.nan])
def test_a_bad_air_distance_names_the_field(bad):
    with pytest.raises(ValueError, match="air_distance_m"):
        mean_specific_excess_power_mps(bad, 29.0, 31.0)


def test_the_charts_air_distance_at_15_c_needs_more_than_the_manuals_maximum_climb():
    # the evidence behind aircraft/c172m/README.md: at ISA sea level (15 C, between the 10 and 20 C
    # cells) the chart's air distance, 201 m, needs about 680 ft/min of specific excess power, more than
    # the manual's maximum rate of climb (645 ft/min at 78 KIAS), which no speed exceeds out of ground effect
    row = poh_c172m_sea_level()
    air = np.interp(15.0, row["oat_c"], row["total_50ft_m"] - row["ground_roll_m"])
    need = float(chart_excess_power_fpm(15.0, air))
    assert air == pytest.approx(201.2, abs=0.1)             # (1525 - 865) ft, the chart interpolated
    assert need == pytest.approx(682.0, abs=2.0)            # 23.04 m of energy height in 6.65 s
    assert need > poh_c172m_figures()["max_climb_sl_fpm"]


def test_whatever_the_speed_history_the_charts_air_distance_needs_more_than_the_maximum_climb():
    # the time of an air distance d flown at speeds rising from v_LOF to v_50 lies between d / v_50
    # and d / v_LOF (kinematics), so the mean excess power lies between h_E v_LOF / d and h_E v_50 / d:
    # at 15 C the lower end, 654 ft/min, is still above the manual's 645 fpm maximum rate of climb
    row = poh_c172m_sea_level()
    f = poh_c172m_figures()
    air = np.interp(15.0, row["oat_c"], row["total_50ft_m"] - row["ground_roll_m"])
    v1 = kias_to_kcas(f["liftoff_kias"]) * KT_MPS        # TAS = CAS at 15 C, sea level (ISA)
    v2 = kias_to_kcas(f["speed_50ft_kias"]) * KT_MPS
    lower_fpm = energy_height_gain_m(v1, v2) * v1 / air / FT_M * 60.0
    assert lower_fpm == pytest.approx(654.0, abs=2.0)
    assert lower_fpm > f["max_climb_sl_fpm"]
