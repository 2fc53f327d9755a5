"""The numbers the reference document prints, reproduced from its inputs.

Sources: section 11 "Beispiel" (v_av, T, Eqs. 15/5/23, numerical 306 m) and Bild 7
(numerical integration, 50 % headwind, grass mu = 0.05), as transcribed with a source per
number in reference/document_figures.csv (the file the report reads too). The document
prints whole metres; each tolerance says how close the printed figure allows us to get.
"""
import numpy as np
import pytest

import analytic
from analytic.inputs import build_case
from analytic.wind import regulatory_wind_mps
from harness.io.reference import document_figures, document_value

KT_MPS = 1852.0 / 3600.0  # international knot


@pytest.fixture(scope="module")
def case():
    return analytic.builtin_case()


def test_section11_mean_speed_eq7_is_20_2(case):
    # document section 11: "v_av = 20,2 m/s nach Gleichung (7)"; printed to 0.1 m/s
    assert document_value("mean_airspeed", "eq7") == 20.2
    assert case.v_mean_air_mps == pytest.approx(document_value("mean_airspeed", "eq7"), abs=0.05)


def test_section11_mean_thrust_is_2100_n(case):
    # document section 11: "ein mittlerer Schub T von 2100 N"; printed to two figures
    thrust = case.forces(case.v_mean_air_mps - case.headwind_mps).thrust_n
    assert thrust == pytest.approx(document_value("mean_thrust", "mfile"), abs=10.0)


@pytest.mark.parametrize("method, printed_as", [
    ("eq15", "eq15"),        # section 11: Gleichung (15): s_G = 232 m
    ("eq5", "eq5"),          # section 11: Gleichung (5): s_G = 298 m
    ("eq23", "eq23"),        # section 11: Gleichung (23): s_G = 309 m
    ("ode", "numerical"),    # Bild 6: numerische Integration, s_G = 306 m
    ("ode23", "numerical"),  # the m-file integrates with ode23
])
def test_section11_ground_roll(case, method, printed_as):
    printed_m = document_value("ground_roll", printed_as)
    assert float(analytic.METHODS[method](case).s_m) == pytest.approx(printed_m, abs=1.5)


def test_the_transcription_holds_the_printed_figures():
    # the numbers as printed in section 11 and Bild 7, so that a slip in the data file shows here
    printed = {("eq15", "concrete", 0): 232, ("eq5", "concrete", 0): 298, ("eq23", "concrete", 0): 309,
               ("numerical", "concrete", 0): 306, ("numerical", "grass", 0): 359, ("numerical", "concrete", 10): 223,
               ("numerical", "grass", 10): 254, ("numerical", "concrete", 20): 157, ("numerical", "grass", 20): 176}
    for (method, surface, wind), value in printed.items():
        assert document_value("ground_roll", method, surface, wind) == value
    assert document_figures()["source"].str.len().min() > 10      # every number names its source


@pytest.mark.parametrize("wind_kt", [0.0, 10.0, 20.0])
def test_bild7_numerical_integration(wind_kt):
    # Bild 7: numerical integration, 50 % of the headwind (JAR-OPS 1.530(c)(6)), grass mu = 0.05
    for surface in ("concrete", "grass"):
        printed = document_value("ground_roll", "numerical", surface, wind_kt)
        case = build_case(headwind_mps=wind_kt * KT_MPS, surface=surface, regulatory_wind=True).case
        assert float(analytic.ode_reference(case).s_m) == pytest.approx(printed, abs=2.0), surface


def test_bild7_wind_counted_at_half():
    # Bild 7 caption and m-file comments: 10 kt -> vW = 2.57 m/s, 20 kt -> 5.14 m/s
    used = regulatory_wind_mps(np.array([10.0, 20.0]) * KT_MPS)
    np.testing.assert_allclose(used, [2.57, 5.14], atol=0.005)


def test_mfile_static_thrust_is_6_9_kn():
    # the m-file model gives about 6.9 kN at standstill;
    # independent: T = 0.3361 * 0.92 * 111855 W / (0 + 10/2 m/s) = 6917.4 N
    case = analytic.builtin_case()
    assert float(case.thrust(0.0, 0.0, 1.225)) == pytest.approx(0.3361 * 0.92 * 111855 / 5.0, rel=1e-12)


def test_default_cl_max_is_eq14_solved_by_hand_for_the_m_files_stall_speed():
    # independent: Eq. (14) solved for C_L,max by hand, with the m-file's own inputs (the document's
    # worked example, section 11: m = 1043 kg, S = 16.3 m^2, rho = 1.225 kg/m^3, g = 9.81, v_S = 25.5 m/s)
    cl_max = 2.0 * 9.81 * (1043.0 / 16.3) / (1.225 * 25.5 ** 2)           # = 1.5762
    case = analytic.builtin_case()
    assert case.cl_max == pytest.approx(cl_max, rel=1e-12)
    # and the m-file's 25.5 m/s is its comment's 57 mph (1 mph = 0.44704 m/s exactly): 25.48 m/s
    assert pytest.approx(25.5, abs=0.05) == 57 * 0.44704


def test_eq14_gives_back_the_stall_speed_it_was_solved_for():
    # Eq. (14) forwards, at the C_L,max the test above solved for: v_S = 25.5 m/s at 1043 kg; at 1.21 times
    # the mass (a heavier case), 1.1 times the speed (v_S ~ sqrt(m/S), Eq. (14))
    from analytic.aero import stall_speed_mps
    case = analytic.builtin_case()
    v_s = float(stall_speed_mps(case.mass_kg, case.wing_area_m2, 1.225, case.cl_max, case.g_mps2))
    assert v_s == pytest.approx(25.5, rel=1e-12)
    assert float(stall_speed_mps(1.21 * case.mass_kg, case.wing_area_m2, 1.225, case.cl_max, case.g_mps2)) == \
        pytest.approx(1.1 * v_s, rel=1e-12)
