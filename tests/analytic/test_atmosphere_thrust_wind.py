"""Atmosphere, thrust models and wind factors against independent references."""
import numpy as np
import pytest
from scipy.integrate import trapezoid
from scipy.optimize import brentq

from analytic import atmosphere
from analytic.surfaces import SURFACES, surface_mu
from analytic.thrust import ConstantThrust, MFilePropellerThrust, TabulatedThrust, power_ratio
from analytic.wind import eq12_wind_ratio, regulatory_wind_mps

ambiance = pytest.importorskip("ambiance")
EARTH_RADIUS_M = 6_356_766.0  # ICAO Doc 7488, for geopotential -> geometric height


def _geometric(h_geopotential_m):
    return EARTH_RADIUS_M * h_geopotential_m / (EARTH_RADIUS_M - h_geopotential_m)


@pytest.mark.parametrize("h_m", [-500.0, 0.0, 500.0, 1500.0, 3000.0, 6000.0, 10_000.0])
def test_isa_density_matches_ambiance(h_m):
    # ambiance (ICAO Doc 7488 tables, independent implementation) takes geometric height
    expected = float(ambiance.Atmosphere(_geometric(h_m)).density[0])
    assert float(atmosphere.density_kgm3(h_m)) == pytest.approx(expected, rel=1e-6)


def test_isa_sea_level():
    # ICAO Doc 7488: rho0 = 1.225 kg/m^3 at 101325 Pa, 288.15 K
    assert float(atmosphere.density_kgm3(0.0)) == pytest.approx(1.225, rel=1e-6)
    assert float(atmosphere.isa_temperature_c(0.0)) == 15.0


@pytest.mark.parametrize("h_m, oat_c", [(0.0, 35.0), (1000.0, 30.0), (2000.0, -10.0)])
def test_density_altitude_is_the_isa_height_of_that_density(h_m, oat_c):
    rho = float(atmosphere.density_kgm3(h_m, oat_c))
    # independent: the geopotential height where ambiance's ISA density equals rho
    expected = brentq(lambda z: float(ambiance.Atmosphere(_geometric(z)).density[0]) - rho, -2000.0, 8000.0, xtol=1e-6)
    assert float(atmosphere.density_altitude_m(rho)) == pytest.approx(expected, abs=0.05)


def test_hot_day_raises_density_altitude():
    # 35 degC at sea level is 20 K above ISA: rho = 101325 / (287.05287 * 308.15) by the gas law
    rho = float(atmosphere.density_kgm3(0.0, 35.0))
    assert rho == pytest.approx(101325.0 / (287.05287 * 308.15), rel=1e-12)
    assert float(atmosphere.density_altitude_m(rho)) > 600.0


def test_tas_from_cas():
    assert float(atmosphere.tas_from_cas_mps(28.6, 1.225)) == 28.6
    assert float(atmosphere.tas_from_cas_mps(28.6, 1.225 / 4.0)) == pytest.approx(57.2, rel=1e-12)


def test_mfile_efficiency_clamp_is_continuous():
    # the m-file clamps eta to 0.3361 below J_rel = 0.2; the polynomial there gives 0.33614
    below, above = MFilePropellerThrust.efficiency([0.2 - 1e-12, 0.2])
    assert below == 0.3361 and above == pytest.approx(0.3361, abs=1e-4)


def test_mfile_thrust_uses_airspeed_in_j_and_ground_speed_in_denominator():
    m = MFilePropellerThrust()
    # independent evaluation of the m-file lines at vG = 15, vW = 5
    j_rel = (20.0 / (40.0 * 1.91)) / (57.2 / (41.67 * 1.91))
    eta = -7.982 * j_rel ** 5 + 25.93 * j_rel ** 4 - 31.6 * j_rel ** 3 + 17.0 * j_rel ** 2 - 3.0 * j_rel + 0.47
    assert float(m(15.0, 5.0, 1.225)) == pytest.approx(eta * 0.92 * 111855 / (15.0 + 5.0), rel=1e-12)


def test_gagg_ferrar_power_lapse():
    # Gagg & Farrar: P/P0 = 1.132 sigma - 0.132 (Gudmundsson 2014, Eq. 7-16)
    assert float(power_ratio(1.225)) == pytest.approx(1.0)
    assert float(power_ratio(0.8 * 1.225)) == pytest.approx(1.132 * 0.8 - 0.132)
    assert float(power_ratio(0.8 * 1.225, "sigma")) == pytest.approx(0.8)
    assert float(power_ratio(0.5, "none")) == 1.0
    with pytest.raises(ValueError, match="power_lapse"):
        power_ratio(1.0, "turbo")


def test_constant_and_tabulated_thrust():
    assert np.all(ConstantThrust(2100.0)(np.array([0.0, 10.0]), 0.0, 1.225) == 2100.0)
    tab = TabulatedThrust((0.0, 10.0, 30.0), (3000.0, 2800.0, 2000.0))
    assert float(tab(5.0, 0.0, 1.225)) == pytest.approx(2900.0)
    assert float(tab(15.0, 5.0, 1.225)) == pytest.approx(2400.0)   # airspeed 20 m/s
    with pytest.raises(ValueError, match="covers airspeeds"):
        tab.check_airspeed_range(0.0, 31.0)
    with pytest.raises(ValueError, match="increase"):
        TabulatedThrust((0.0, 0.0), (1.0, 2.0))


def test_regulatory_wind_factors():
    # JAR-OPS 1.530(c)(6), FAR 121.177(b): 50 % of headwind, 150 % of tailwind
    np.testing.assert_allclose(regulatory_wind_mps([10.0, -4.0, 0.0]), [5.0, -6.0, 0.0])


def test_eq12_wind_ratio_is_the_constant_acceleration_roll_with_wind():
    # independent: a roll at constant acceleration a to the air speed v_LOF, into a headwind v_W,
    # covers the ground from ground speed 0 to v_LOF - v_W; integrated numerically here, over the
    # roll without wind it is Eq. (12)'s ratio (the law Eq. (12) states, not its formula)
    a_mps2, v_lof_mps = 2.0, 28.6
    for v_w in (2.57, 5.14, -2.0):
        t = np.linspace(0.0, (v_lof_mps - v_w) / a_mps2, 20001)
        with_wind = trapezoid(a_mps2 * t, t)
        t0 = np.linspace(0.0, v_lof_mps / a_mps2, 20001)
        assert float(eq12_wind_ratio(v_w, v_lof_mps)) == pytest.approx(with_wind / trapezoid(a_mps2 * t0, t0),
                                                                      rel=1e-9)


def test_eq12_against_the_ratios_bild_7_prints():
    # Bild 7 prints Eq. (12)'s ratios as 0.82 and 0.65 for 10 and 20 kt counted at 50 % (2.57 and 5.14 m/s)
    # with v_LOF = 28.6 m/s (section 11); reference/document_figures.csv holds them. Eq. (12) gives 0.828 and
    # 0.673: 10 kt agrees to the print's two digits, 20 kt does not (0.023 off, more than its rounding);
    # the document's 0.65 is not reproduced by its own equation at its own v_LOF (docs/hand-methods.md, the deviations)
    from harness.io.reference import document_table
    printed = document_table("wind_ratio", "eq12")
    assert abs(float(eq12_wind_ratio(2.57, 28.6)) - printed[("concrete", 10.0)]) < 0.01
    off = float(eq12_wind_ratio(5.14, 28.6)) - printed[("concrete", 20.0)]
    assert 0.015 < off < 0.03, off


def test_table2_surfaces():
    # Table 2: concrete 0.02, grass (dry, short) 0.05, long grass 0.10, gravel 0.04
    assert surface_mu("concrete") == 0.02 and surface_mu("grass") == 0.05
    assert surface_mu("long_grass") == 0.10 and surface_mu("gravel") == 0.04
    for name, (mu, (lo, hi), _note) in SURFACES.items():
        assert lo <= mu <= hi, name
    with pytest.raises(ValueError, match="surface: unknown surface 'mud'"):
        surface_mu("mud")
