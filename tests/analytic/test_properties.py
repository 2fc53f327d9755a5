"""Property tests (hypothesis): s_G moves in the physical direction with every input, for every method.

Physics (document section 8): s_G grows with mass (~ m^2), friction, uphill slope and
lower density (temperature, pressure altitude), and falls with headwind and power.
Eq. (15) neglects friction, slope and wind by its derivation, so for those it must
stay exactly unchanged.
"""
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import analytic
from analytic.inputs import build_case

base_cases = st.fixed_dictionaries({
    "mass_kg": st.floats(800.0, 1150.0),
    "mu": st.floats(0.0, 0.08),
    "slope_deg": st.floats(-1.5, 1.5),
    "headwind_mps": st.floats(-4.0, 8.0),
    "oat_c": st.floats(-15.0, 40.0),
    "pressure_altitude_m": st.floats(0.0, 1500.0),
    "power_w": st.floats(85_000.0, 115_000.0),
})

#: key -> (smallest step drawn, +1 if s_G must grow, -1 if it must fall; whether Eq. 15 sees it)
DIRECTIONS = {
    "mass_kg": (5.0, +1, True),
    "mu": (0.005, +1, False),
    "slope_deg": (0.2, +1, False),
    "oat_c": (2.0, +1, True),
    "pressure_altitude_m": (50.0, +1, True),
    "headwind_mps": (0.25, -1, False),
    "power_w": (1000.0, -1, True),
}
METHOD_NAMES = list(analytic.METHODS)


def _realistic(case):
    """Keep drawn cases that accelerate at > 0.3 m/s^2 all the way to lift-off.

    Hot, high, heavy, uphill, low-power draws that cannot lift off, or only creep to
    it over kilometres, are outside these properties (and outside the accuracy the
    ODE tolerances are set for); the bad-input tests cover the former.
    """
    v = np.linspace(0.0, 1.0, 200)[:, None] * case.v_ground_lof_mps
    accel = case.forces(v).excess_n / case.mass_kg
    a, b = analytic.methods.eq23_coefficients(case)
    eq23_end = (a - b * case.v_lof_tas_mps ** 2) / case.mass_kg
    return bool(np.min(accel) > 0.3 and np.min(eq23_end) > 0.3 and np.min(a) > 0)


@pytest.mark.parametrize("name", METHOD_NAMES)
@pytest.mark.parametrize("key", list(DIRECTIONS))
@settings(max_examples=15, deadline=None)
@given(base=base_cases, step_fraction=st.floats(0.0, 1.0))
def test_ground_roll_moves_the_physical_way(key, name, base, step_fraction):
    min_step, sign, eq15_sees_it = DIRECTIONS[key]
    step = min_step * (1.0 + 4.0 * step_fraction)
    keys = dict(base)
    keys[key] = np.array([base[key], base[key] + step])
    case = build_case(**keys).case
    assume(_realistic(case))
    s = analytic.METHODS[name](case).s_m
    if name == "eq15" and not eq15_sees_it:
        assert s[1] == s[0]
    elif sign > 0:
        assert s[1] > s[0], (name, key, s)
    else:
        assert s[1] < s[0], (name, key, s)


@settings(max_examples=30, deadline=None)
@given(base=base_cases)
def test_methods_bracket_each_other(base):
    # Eq. (15) ignores drag and friction, so it is the shortest of all whenever the
    # resistances are not negative; the reference ODE and the Eq. (4) quadrature agree
    case = build_case(**base).case
    assume(_realistic(case))
    ref = analytic.ode_reference(case)
    assert float(analytic.eq4_quadrature(case).s_m) == pytest.approx(float(ref.s_m), rel=1e-7)
    assert float(analytic.ode(case).s_m) == pytest.approx(float(ref.s_m), rel=1e-3)
    if base["slope_deg"] >= 0 and base["headwind_mps"] == 0:
        assert float(analytic.eq15(case).s_m) < float(ref.s_m)
