"""c172m against the 172M flight manual, and the code-to-code bound on it.

Sources: the sea-level row of the take-off chart (``reference/poh_c172m_takeoff_sea_level.csv``,
the 172M POH's Section 5 chart) and single figures of the manual
(``reference/poh_c172m_figures.csv``, each with its source and how it was read). The three
calibration constants (aircraft/c172m/README.md) were fitted on that row's ground rolls and
totals over 50 ft and on the chart's lift-off speed only; the speed at 50 ft, the rate of climb
and the static run-up are not fitted.
"""
import numpy as np
import pytest

from harness.io.reference import kias_to_kcas, poh_c172m_figures, poh_c172m_sea_level
from harness.reconcile.compare import compare, gap_budget
from harness.sim import units
from harness.sim.flight.session import Session

pytestmark = pytest.mark.jsbsim
ROW = poh_c172m_sea_level()
FIGURES = poh_c172m_figures()


@pytest.fixture(scope="module")
def sea_level_row():
    session = Session("c172m")
    runs = {oat: session.run({"oat_c": oat}) for oat in ROW["oat_c"]}
    session.close()
    return runs


def _at(result, event):
    df = result.timehistory
    return df.iloc[int(np.searchsorted(df["t_s"].to_numpy(), result.events[event]["t_s"]))]


@pytest.mark.parametrize("i", range(len(ROW)))
def test_ground_roll_on_the_sea_level_row_within_3_percent(sea_level_row, i):
    # the target (docs/accuracy.md): +-3 % in every cell (calibrated on this row: k_T and v_R)
    cell = ROW.iloc[i]
    s = sea_level_row[cell.oat_c].events["liftoff"]["s_m"]
    assert s == pytest.approx(cell.ground_roll_m, rel=0.03)


@pytest.mark.parametrize("i", range(len(ROW)))
def test_total_over_50ft_on_the_sea_level_row_within_5_percent(sea_level_row, i):
    # the target (docs/accuracy.md): +-5 % in every cell (calibrated on this row: k_T, v_R, q_R)
    cell = ROW.iloc[i]
    s = sea_level_row[cell.oat_c].events["screen_50ft"]["s_m"]
    assert s == pytest.approx(cell.total_50ft_m, rel=0.05)


def test_air_distance_is_longer_than_the_charts(sea_level_row):
    # the tension the fit leaves (aircraft/c172m/README.md): at the best fit the model's air distance, lift-off to
    # 50 ft, is longer than the chart's (total - ground roll) on every cell: measured 5.3-6.3 %
    # with the lifting-line ground effect and its refit (aircraft/c172m/README.md); held within 15 %
    air = np.array([sea_level_row[oat].events["screen_50ft"]["s_m"] - sea_level_row[oat].events["liftoff"]["s_m"]
                    for oat in ROW["oat_c"]])
    ratio = air / (ROW["total_50ft_m"] - ROW["ground_roll_m"]).to_numpy()
    assert np.all((ratio > 1.05) & (ratio < 1.15)), ratio


def test_lift_off_at_the_manuals_speed(sea_level_row):
    # chart header: lift-off 52 KIAS; airspeed calibration flaps up -> 56.4 KCAS. Part of the fit,
    # with a tolerance of 1 kt: the chart and the calibration print whole knots
    expected_kcas = kias_to_kcas(FIGURES["liftoff_kias"])
    for oat, result in sea_level_row.items():
        assert _at(result, "liftoff")["vcas_mps"] / units.KT_MPS == pytest.approx(expected_kcas, abs=1.0), oat


def test_speed_at_50ft_is_the_manuals(sea_level_row):
    # chart header: 59 KIAS at 50 ft -> 61.3 KCAS (the pilot's climb speed; not fitted). Every knot
    # above it is kinetic energy that costs about 4 % of the distance over 50 ft (measured)
    expected_kcas = kias_to_kcas(FIGURES["speed_50ft_kias"])
    for oat, result in sea_level_row.items():
        assert _at(result, "screen_50ft")["vcas_mps"] / units.KT_MPS == pytest.approx(expected_kcas, abs=0.5), oat


@pytest.mark.parametrize("pressure_altitude_ft", [3000.0, 6000.0, 8000.0])
def test_speed_at_50ft_is_the_manuals_at_altitude(pressure_altitude_ft):
    # the chart header's speeds hold for every row of the chart: 59 KIAS = 61.3 KCAS at 50 ft, hot
    # and cold (only the speeds are used here; nothing is fitted to the chart's distances above sea level)
    expected_kcas = kias_to_kcas(FIGURES["speed_50ft_kias"])
    session = Session("c172m")
    for oat in (0.0, 20.0, 40.0):
        result = session.run({"oat_c": oat, "pressure_altitude_m": pressure_altitude_ft * units.FT_M})
        assert _at(result, "screen_50ft")["vcas_mps"] / units.KT_MPS == pytest.approx(expected_kcas, abs=0.5), oat
    session.close()


@pytest.mark.xfail(strict=True, reason="measured 1.286 against the manual's 1.329 since c172m's lifting-line ground "
                                       "effect and its refit: 0.003 outside; it was 1.29 with Eq. (10)")
def test_ground_roll_rises_with_temperature_like_the_manual(sea_level_row):
    # 0 -> 40 C: the manual 1.33; the calibration fixes the mean, not this slope
    s = [sea_level_row[oat].events["liftoff"]["s_m"] for oat in ROW["oat_c"]]
    assert s[-1] / s[0] == pytest.approx(ROW["ground_roll_m"].iloc[-1] / ROW["ground_roll_m"].iloc[0], abs=0.04)


def test_static_run_up_rpm_in_the_published_range(sea_level_row):
    result = sea_level_row[ROW["oat_c"].iloc[1]]    # 10 C
    df = result.timehistory
    before = df.iloc[int(np.searchsorted(df["t_s"].to_numpy(), 0.0)) - 1]
    assert FIGURES["static_rpm_min"] <= before["rpm"] <= FIGURES["static_rpm_max"]
    # installed static thrust: the BEM propeller's static thrust times k_T (0.8358, calibration constant 2),
    # about 2.6 kN
    assert 2450.0 < before["thrust_n"] < 2750.0


def test_rate_of_climb_at_78_kias_against_the_manual():
    # not fitted: the manual's maximum rate of climb at sea level, 645 fpm at 78 KIAS (= 78 KCAS),
    # measured on the climb-out between 400 and 650 ft
    session = Session("c172m", properties={"ap/pilot/vcas-cmd-kts": FIGURES["max_climb_sl_kias"],
                                           "takeoff/screen-height-ft": 700.0})
    df = session.run({}).timehistory
    h = df["h_agl_m"].to_numpy()
    sel = (h > 400.0 * units.FT_M) & (h < 650.0 * units.FT_M)
    roc_fpm = np.polyfit(df["t_s"].to_numpy()[sel], h[sel], 1)[0] / units.FT_M * 60.0
    assert roc_fpm == pytest.approx(FIGURES["max_climb_sl_fpm"], rel=0.08)


def test_matched_ode_within_1_percent_of_jsbsim(sea_level_row):
    # the code-to-code bound (docs/accuracy.md) on c172m too: ODE (b) to the v_LOF crossing
    for oat, result in sea_level_row.items():
        _table, cases = compare(result)
        budget = gap_budget(result, cases["jsbsim"])
        assert budget["ode_matched_m"] == pytest.approx(budget["jsbsim_m"], rel=0.01), oat


#: half the first simplex steps of c172m's own fit when its constants were written (k_T, v_R [kt], q_R [deg/s]):
#: the distances move in steps of dt (1/120 s), so a finer probe measures the step noise, not the fit
HALF_STEPS = (0.0025, 0.25, 1.0)


def test_no_step_from_the_committed_constants_improves_the_fit():
    # aircraft/c172m/calibrate.py is harness calibrate's recipe on c172m (harness.studies.calibrate.Fit): it
    # minimises the worst error of the row in units of its tolerance. The constants in the model files are
    # its answer, not numbers typed in by hand: half a step along any constant does not do better
    import sys
    from pathlib import Path
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "aircraft" / "c172m"))
    import calibrate
    committed = calibrate.current()
    fit = calibrate.row_fit()
    here = fit.worst(committed)
    assert here <= 1.0                                   # every target met (the cell tests say which)
    low, high = np.array(fit.bounds()).T
    for i, step in enumerate(HALF_STEPS):
        for sign in (-1.0, 1.0):
            x = committed.copy()
            x[i] += sign * step
            if low[i] <= x[i] <= high[i]:
                assert fit.worst(x) >= here - 0.02, (calibrate.NAMES[i], x, here)


def test_a_tailwind_does_not_push_it_along_the_runway_on_its_brakes():
    # in a tailwind the relative wind comes from behind (alpha near -180 deg): the polar's linear lift
    # curve gave C_L = -16 there and, through Eq. (9), ~1.5 kN of "drag" pushing it forward; with the
    # stall break mirrored the brakes hold the full-power run-up (run check: < 1 m/s at release).
    # The force of a 10 kt tailwind at rest is of the order q S C_D = 15 Pa x 16 m^2 x 0.1 = 25 N
    session = Session("c172m")
    result = session.run({"headwind_mps": -10.0 * units.KT_MPS})
    df = result.timehistory
    at_release = df[df["t_s"] <= 0.0].iloc[-1]
    assert result.status == "ok", result.status
    assert abs(at_release["vg_mps"]) < 0.05 and abs(at_release["drag_n"]) < 50.0
    session.close()
