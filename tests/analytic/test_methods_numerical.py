"""Independent methods cross-checked (closed forms against quadrature, Euler and RK23 against the reference ODE)."""
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import minimize_scalar

import analytic
from analytic import aero
from analytic.inputs import build_case
from analytic.methods import eq23_coefficients
from analytic.thrust import ConstantThrust


@pytest.fixture(scope="module")
def case():
    return analytic.builtin_case()


def _mean_thrust(case):
    return float(case.forces(case.v_mean_air_mps - case.headwind_mps).thrust_n)


def test_euler_converges_first_order(case):
    # Euler is first order (Eqs. 25, 28): halving dt halves the error against the reference
    ref = float(analytic.ode_reference(case).s_m)
    errors = [abs(float(analytic.euler(case, dt_s=dt).s_m) - ref) for dt in (0.2, 0.1, 0.05, 0.025)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 2.0, atol=0.15)


def test_euler_time_converges_too(case):
    ref = float(analytic.ode_reference(case).t_s)
    errors = [abs(float(analytic.euler(case, dt_s=dt).t_s) - ref) for dt in (0.2, 0.1, 0.05, 0.025)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 2.0, atol=0.3)


@pytest.mark.parametrize("keys", [{}, {"surface": "grass", "headwind_mps": 5.14},
                                  {"pressure_altitude_m": 1500.0, "oat_c": 30.0}])
def test_rk23_agrees_with_reference_ode(keys):
    # RK23 (ode23) and the tight ODE agree within 0.1 %
    c = build_case(**keys).case
    rk23, ref = analytic.ode(c), analytic.ode_reference(c)
    assert float(rk23.s_m) == pytest.approx(float(ref.s_m), rel=1e-3)
    assert float(rk23.t_s) == pytest.approx(float(ref.t_s), rel=1e-3)


def test_reference_ode_equals_quadrature_of_eq4(case):
    # two independent numerical routes to Eq. (4) with the full force model
    ode, quad_ = analytic.ode_reference(case), analytic.eq4_quadrature(case)
    assert float(ode.s_m) == pytest.approx(float(quad_.s_m), rel=1e-8)
    assert float(ode.t_s) == pytest.approx(float(quad_.t_s), rel=1e-8)


@pytest.mark.parametrize("keys", [
    {},                                            # the document's case, v_W = 0
    {"headwind_mps": 5.14},                        # wind-extended Eq. (23)
    {"headwind_mps": -3.0, "slope_deg": 1.0},      # tailwind, uphill
    {"mu": 0.3, "thrust_n": 4000.0, "headwind_mps": 4.0},  # C_D - mu C_L < 0: the arctan branch
])
def test_eq23_equals_quadrature_of_eq4_under_its_assumptions(keys):
    # Eq. (23)'s assumptions: T constant at T(v_av), D and L ~ v^2. Quadrature of Eq. (4) with exactly
    # those forces must give the same distance and time (to quadrature precision).
    c = build_case(**keys).case
    const = replace(c, thrust=ConstantThrust(_mean_thrust(c)))
    closed, numeric = analytic.eq23(c), analytic.eq4_quadrature(const)
    assert float(closed.s_m) == pytest.approx(float(numeric.s_m), rel=1e-6)
    assert float(closed.t_s) == pytest.approx(float(numeric.t_s), rel=1e-6)


def test_eq23_wind_extension_reduces_to_document_form_at_zero_wind(case):
    # document Eq. (23) as printed, v_W = 0, gamma = 0
    m_s = float(case.mass_kg / case.wing_area_m2)
    rho, mu, g = float(case.rho_kgm3), float(case.mu), float(case.g_mps2)
    cd, cl = float(case.drag_coefficient), float(case.lift_coefficient)
    t_w = _mean_thrust(case) / float(case.weight_n)
    v = float(case.v_lof_tas_mps)
    printed = m_s / (rho * (cd - mu * cl)) * np.log(1.0 / (1.0 - 0.5 * rho * (cd - mu * cl) * v ** 2
                                                          / (g * m_s * (t_w - mu))))
    assert float(analytic.eq23(case).s_m) == pytest.approx(printed, rel=1e-12)
    a, b = eq23_coefficients(case)
    t_closed = float(case.mass_kg) / np.sqrt(a * b) * np.arctanh(v * np.sqrt(b / a))
    assert float(analytic.eq23(case).t_s) == pytest.approx(float(t_closed), rel=1e-12)


def test_eq5_equals_quadrature_when_forces_are_constant():
    # Choose C_D0 so that C_D,G = mu C_L: then T - D - mu (m g - L) does not depend on speed and
    # with constant thrust Eq. (5) is exact; Eq. (23) meets its B -> 0 limit there as well.
    base = build_case(mu=0.3, thrust_n=4500.0).case
    cl = float(base.lift_coefficient)
    induced = float(base.phi) * cl ** 2 / (np.pi * float(base.oswald_e) * float(base.aspect_ratio))
    c = replace(base, cd0=0.3 * cl - induced)
    excess = float(c.forces(0.0).excess_n)
    v1 = float(c.v_ground_lof_mps)
    s_quad = float(c.mass_kg) * quad(lambda v: v / excess, 0.0, v1)[0]
    t_quad = float(c.mass_kg) * quad(lambda v: 1.0 / excess, 0.0, v1)[0]
    for method in (analytic.eq5, analytic.eq23, analytic.eq4_quadrature):
        r = method(c)
        assert float(r.s_m) == pytest.approx(s_quad, rel=1e-6), method.__name__
        assert float(r.t_s) == pytest.approx(t_quad, rel=1e-6), method.__name__


def test_eq5_kinematics():
    # constant acceleration: s = v1 t / 2
    r = analytic.eq5(analytic.builtin_case())
    assert float(r.s_m) == pytest.approx(0.5 * 28.6 * float(r.t_s), rel=1e-6)


@pytest.mark.parametrize("mu", [0.02, 0.05, 0.10, 0.30])
def test_eq13_alpha_opt_minimises_drag_plus_friction(mu):
    # Eq. (13) is the stationary point of D + mu (m g - L) in alpha; find it numerically instead
    c = build_case(mu=mu).case
    lam, phi = float(c.aspect_ratio), float(c.phi)

    def resistance(alpha):
        cl = aero.lift_coefficient(alpha, float(c.cl0))
        cd = aero.drag_coefficient(cl, float(c.cd0), float(c.oswald_e), lam, phi)
        lift, drag = aero.lift_and_drag_n(20.0, 1.225, float(c.wing_area_m2), cl, cd)
        return float(drag + mu * (float(c.weight_n) - lift))

    found = minimize_scalar(resistance, bounds=(-0.5, 0.8), method="bounded", options={"xatol": 1e-10}).x
    assert float(aero.alpha_opt_rad(mu, float(c.oswald_e), lam, phi, float(c.cl0))) == pytest.approx(found, abs=1e-6)


def test_euler_table_has_table3_layout(case):
    df = analytic.euler_table(case, dt_s=0.1)
    assert list(df.columns) == ["n", "t_n", "v_G,n", "T_n", "D_n", "F_f,n", "f_n", "s_n"]
    first = df.iloc[0]
    # Table 3, row 0: v_G,0 = 0, D_0 = 0, F_f,0 = mu m g, f_0 = T_0/m - mu g, s_0 = 0
    assert first["v_G,n"] == 0.0 and first["D_n"] == 0.0 and first["s_n"] == 0.0
    assert first["F_f,n"] == pytest.approx(0.02 * 1043 * 9.81, rel=1e-12)
    assert first["f_n"] == pytest.approx(first["T_n"] / 1043 - 0.02 * 9.81, rel=1e-12)
    # the recurrences of the header row
    np.testing.assert_allclose(np.diff(df["t_n"]), 0.1, rtol=1e-9)
    np.testing.assert_allclose(df["v_G,n"].values[1:], (df["v_G,n"] + 0.1 * df["f_n"]).values[:-1], rtol=1e-12)
    np.testing.assert_allclose(df["s_n"].values[1:], (df["s_n"] + 0.1 * df["v_G,n"]).values[:-1], rtol=1e-12)
    # "Ende": first row at or above v_LOF - v_W; its force columns are empty
    assert df["v_G,n"].iloc[-1] >= 28.6 - 1e-9 > df["v_G,n"].iloc[-2]
    assert np.isnan(df["f_n"].iloc[-1])
    # the interpolated end agrees with euler()
    assert df.attrs["s_G_m"] == pytest.approx(float(analytic.euler(case, dt_s=0.1).s_m), rel=1e-12)


def test_sweep_of_100000_cases_is_one_call():
    masses = np.linspace(800.0, 1100.0, 100_000)
    c = build_case(mass_kg=masses).case
    s5, s23 = analytic.eq5(c).s_m, analytic.eq23(c).s_m
    assert s5.shape == s23.shape == (100_000,)
    single = analytic.eq23(build_case(mass_kg=masses[12345]).case).s_m
    assert s23[12345] == pytest.approx(float(single), rel=1e-12)


def test_broadcast_sweep_matches_single_cases_for_every_method():
    c = build_case(mass_kg=np.array([[900.0], [1043.0]]), headwind_mps=np.array([0.0, 3.0, -2.0])).case
    assert c.shape == (2, 3)
    for name, method in analytic.METHODS.items():
        swept = method(c)
        for index, one in c.cases():
            single = method(one)
            assert swept.s_m[index] == pytest.approx(float(single.s_m), rel=1e-9), name
            assert swept.t_s[index] == pytest.approx(float(single.t_s), rel=1e-9), name


def test_table_integration_of_a_constant_acceleration_is_kinematics():
    """Constant a: s = v^2 / (2 a), t = v / a (uniform acceleration from rest)."""
    from analytic.methods import integrate_table_to_speed
    s, t = integrate_table_to_speed(np.array([0.0, 10.0, 40.0]), np.full(3, 2.5), 30.0)
    assert s == pytest.approx(30.0 ** 2 / (2 * 2.5), rel=1e-13)
    assert t == pytest.approx(30.0 / 2.5, rel=1e-13)


def test_table_integration_of_a_linear_acceleration_is_the_closed_form():
    """a = a0 - k v: t = ln(a0 / a1) / k, s = (a0 t - v1) / k (Eq. 4 integrated by hand), one panel."""
    from analytic.methods import integrate_table_to_speed
    a0, k, v1 = 3.0, 0.04, 28.0
    s, t = integrate_table_to_speed(np.array([0.0, v1]), np.array([a0, a0 - k * v1]), v1)
    t_exact = np.log(a0 / (a0 - k * v1)) / k
    assert t == pytest.approx(t_exact, rel=1e-13)
    assert s == pytest.approx((a0 * t_exact - v1) / k, rel=1e-12)


def test_table_integration_equals_the_dop853_ode_on_the_same_table():
    """A recorded-force table (kinked at every knot, held beyond its ends): the quadrature in v_G and
    ``integrate_to_speed`` (DOP853, rtol 1e-11, in time) integrate the same Eq. (4) by two routes."""
    from analytic.methods import integrate_table_to_speed, integrate_to_speed
    rng = np.random.default_rng(7)
    v = np.cumsum(rng.uniform(0.02, 0.08, 600)) + 0.3          # like JSBSim's 30 Hz samples of v_G
    a = 2.4 - 0.0012 * v ** 2 + rng.normal(0.0, 0.03, v.size)   # noisy, as recorded
    v1 = 0.9 * v[-1]
    s, t = integrate_table_to_speed(v, a, v1)
    s_ode, t_ode, _ = integrate_to_speed(lambda x: float(np.interp(x, v, a)), v1)
    assert s == pytest.approx(s_ode, rel=1e-7)
    assert t == pytest.approx(t_ode, rel=1e-7)


@pytest.mark.parametrize("slope", [0.0, 1e-9, 1e-5, 1e-3, 0.02])
def test_table_integration_is_exact_for_nearly_constant_accelerations(slope):
    """Across the switch to the series (small relative change of a over a panel): the same closed form,
    by quad (scipy, to 1e-13) on a = a0 - slope v, five panels."""
    from analytic.methods import integrate_table_to_speed
    a0, v1 = 2.0, 30.0
    knots = np.linspace(0.0, 40.0, 6)
    s, t = integrate_table_to_speed(knots, a0 - slope * knots, v1)
    assert t == pytest.approx(quad(lambda v: 1.0 / (a0 - slope * v), 0.0, v1, epsabs=0, epsrel=1e-13)[0], rel=1e-12)
    assert s == pytest.approx(quad(lambda v: v / (a0 - slope * v), 0.0, v1, epsabs=0, epsrel=1e-13)[0], rel=1e-12)


def test_table_integration_refuses_an_acceleration_that_reaches_zero():
    from analytic.methods import integrate_table_to_speed
    with pytest.raises(ValueError, match=r"reaches zero at v_G = 20.00 m/s, before v_G = 30.00 m/s"):
        integrate_table_to_speed(np.array([0.0, 10.0, 20.0, 40.0]), np.array([2.0, 1.0, 0.0, -1.0]), 30.0)
    with pytest.raises(ValueError, match="must rise strictly"):
        integrate_table_to_speed(np.array([0.0, 10.0, 10.0]), np.ones(3), 5.0)
