"""The take-off speeds by weight (analytic/technique.py), against the law they follow.

Sources: L = W = 1/2 rho_0 v^2 S C_L at a fixed C_L gives v ~ sqrt(W) (the reference document's
Eq. (14) for the stall speed); the 172M chart headers' speeds by weight
(``reference/poh_c172m_speeds_by_weight.csv``) through its airspeed calibration
(``reference/airspeed_calibration.csv``).
"""
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from analytic.technique import scaled_speed, speeds_for_weight
from harness.sim import units
from harness.sim.model.technique import c172m, c172p, kias_to_kcas

W = np.array([861.8, 952.5, 1043.3])       # 1900, 2100, 2300 lb [kg]
V = np.array([53.2, 55.0, 56.4])           # the 172M's lift-off speeds there [kt CAS]


def test_the_printed_weights_give_the_printed_speeds():
    # the chart headers are what the pilot flies at those weights
    assert speeds_for_weight(W, W, V) == pytest.approx(V, rel=1e-12)


def test_beyond_the_table_the_speed_follows_sqrt_w():
    # a fixed C_L beyond the printed weights: v = v_end sqrt(W / W_end) (Eq. 14's law)
    assert speeds_for_weight(800.0, W, V) == pytest.approx(V[0] * np.sqrt(800.0 / W[0]), rel=1e-12)
    assert speeds_for_weight(1200.0, W, V) == pytest.approx(V[-1] * np.sqrt(1200.0 / W[-1]), rel=1e-12)


def test_a_single_printed_weight_is_the_stall_speed_law():
    # one chart weight (the 172P's 2400 lb): sqrt(W) everywhere
    m = np.linspace(700.0, 1300.0, 7)
    assert speeds_for_weight(m, [1088.6], [55.7]) == pytest.approx(55.7 * np.sqrt(m / 1088.6), rel=1e-12)


@given(a=st.floats(600.0, 1400.0), b=st.floats(600.0, 1400.0))
def test_a_heavier_aircraft_never_flies_slower(a, b):
    lo, hi = sorted((a, b))
    assert speeds_for_weight(lo, W, V) <= speeds_for_weight(hi, W, V) + 1e-12


def test_the_rotation_keeps_its_fraction_of_the_printed_lift_off_speeds():
    # at the chart's three weights, v_R over the chart's own lift-off speed (V, printed) stays what it is
    # at 2300 lb: c172m's calibrated 50.48 kt over the printed 56.4 kt
    v_r = scaled_speed(W, W[-1], 50.48, W, V)
    assert v_r / V == pytest.approx(np.full(3, 50.48 / 56.4), rel=1e-12)
    assert scaled_speed(W[-1], W[-1], 50.48, W, V) == pytest.approx(50.48, rel=1e-12)   # at its own mass, itself


@given(a=st.floats(600.0, 1400.0), b=st.floats(600.0, 1400.0))
def test_a_heavier_aircraft_never_rotates_slower(a, b):
    lo, hi = sorted((a, b))
    assert scaled_speed(lo, 1043.0, 50.48, W, V) <= scaled_speed(hi, 1043.0, 50.48, W, V) + 1e-12


@pytest.mark.parametrize("bad, field", [((-1.0, W, V), "mass_kg"), ((900.0, W, -V), "table_speed"),
                                        ((900.0, [900.0, 900.0], [50.0, 52.0]), "table_mass_kg"),
                                        ((900.0, W, V[::-1]), "table_speed")])
def test_bad_input_names_the_field(bad, field):
    with pytest.raises(ValueError, match=field):
        speeds_for_weight(*bad)


def test_the_172m_technique_reads_the_chart_headers_through_the_airspeed_calibration():
    # 52/50/47 KIAS lift-off and 59/56/54 KIAS at 50 ft; flaps up: 40->49, 50->55, 60->62 KCAS
    t = c172m()
    kcas = np.array(t.liftoff_cas_mps) / units.KT_MPS
    assert kcas == pytest.approx([56.4, 55.0, 53.2], abs=1e-9)
    # linear between the rows: 59 -> 55 + 0.9 x 7 = 61.3, 56 -> 59.2, 54 -> 57.8
    assert np.array(t.screen_cas_mps) / units.KT_MPS == pytest.approx([61.3, 59.2, 57.8], abs=1e-9)
    assert np.array(t.mass_kg) == pytest.approx(np.array([2300.0, 2100.0, 1900.0]) * units.LB_KG)


def test_the_172p_technique_is_flaps_10_and_its_chart_speeds():
    # 172P chart header: 2400 lb, flaps 10 deg, 51 and 56 KIAS; calibration flaps 10: 50->55, 60->62 KCAS
    t = c172p()
    assert t.flaps_deg == 10.0
    assert t.liftoff_at(2400.0 * units.LB_KG) / units.KT_MPS == pytest.approx(55.7, abs=1e-9)
    assert t.screen_at(2400.0 * units.LB_KG) / units.KT_MPS == pytest.approx(59.2, abs=1e-9)


def test_an_airspeed_outside_the_calibration_is_refused():
    with pytest.raises(ValueError, match="outside"):
        kias_to_kcas(30.0)


def test_a_table_whose_law_would_dip_between_its_weights_is_refused():
    # 60.0 kt at 800 kg and 60.1 kt at 1000 kg: the speeds rise, but c = v / sqrt(W) falls so fast that
    # v = c sqrt(W), c linear in W, falls over the last part of the segment (v(990 kg) > v(1000 kg))
    with pytest.raises(ValueError, match="table_speed"):
        speeds_for_weight(900.0, [800.0, 1000.0], [60.0, 60.1])
