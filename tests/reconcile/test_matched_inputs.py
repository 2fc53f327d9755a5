"""Case (b) read from a run as recorded, on runs synthesised here without JSBSim.

Each run is the document's force model of a ground roll (Eqs. 1-3, 8: constant C_L and C_D, a thrust
table, friction mu (m g - L)) integrated at 120 Hz with the exact kinematics of constant acceleration
per step, so every number ``matched_inputs`` must recover is known from the construction: C_L, C_D, mu,
the wind the aircraft felt. The (b) reference ODE must then land on the synthetic run's distance to v_LOF
within the integration's own error (the step's 1/120 s, bounded here by 0.05 %).
"""
import numpy as np
import pandas as pd
import pytest

from analytic.atmosphere import RHO_SL_KGM3
from analytic.sweep import ode_reference_many, stack_cases
from harness.reconcile.cases import (
    DEPARTURE_Q_TOLERANCE,
    airspeed_departure,
    matched_case,
    matched_inputs,
    roll_segment,
)
from harness.reconcile.compare import compare_many
from harness.sim.conditions import RunConditions
from harness.sim.model.aircraft_xml import ModelParameters
from harness.sim.record.timehistory import RunResult

G = 9.80665          # standard gravity [m/s^2]
MASS, S, SPAN = 1000.0, 16.0, 11.0
CL, CD, MU = 0.4, 0.05, 0.02
RATE_HZ = 120.0


def _thrust_n(v_air):
    return 2500.0 - 8.0 * v_air          # a propeller-like falling line [N]


def synthetic_run(*, wind_felt_mps=0.0, v_lof=30.0, mu_roll=MU, wheel_mus=(), tail_off_after_s=None,
                  settle_s=0.0, cl=CL):
    """A roll from rest at sea level, still air in the case, ``wind_felt_mps`` of headwind the aircraft felt.

    ``mu_roll``: the friction the gear had (``gear_fx / gear_fz``); ``wheel_mus``: the model's mixed wheels;
    ``tail_off_after_s``: the third wheel leaves the runway then (a tail raised); ``settle_s``: the first
    instants with no wheel on the runway (a script that starts just above it).
    """
    dt = 1.0 / RATE_HZ
    rows, v, s, t = [], 0.0, 0.0, 0.0
    v_stop = v_lof + 2.0
    # one row at rest before brake release (t < 0), as the recorder writes it
    while True:
        v_air = v + wind_felt_mps
        q = 0.5 * RHO_SL_KGM3 * v_air * abs(v_air)
        lift, drag, thrust = cl * q * S, CD * q * S, _thrust_n(v_air)
        normal = MASS * G - lift
        fx = -mu_roll * normal
        a = (thrust - drag + fx) / MASS
        on = t >= settle_s
        third = on and (tail_off_after_s is None or t < tail_off_after_s)
        rows.append(dict(t_s=t if rows else -dt, vg_mps=v, vtas_mps=abs(v_air), vcas_mps=abs(v_air), s_m=s,
                         qbar_pa=abs(q), rho_kgm3=RHO_SL_KGM3, lift_n=lift, drag_n=drag, thrust_along_n=thrust,
                         thrust_up_n=0.0, gear_fx_n=fx, gear_fz_n=normal, wow_left=int(on), wow_right=int(on),
                         wow_third=int(third)))
        if len(rows) == 1:
            continue
        if v >= v_stop:
            break
        s += v * dt + 0.5 * a * dt * dt
        v += a * dt
        t += dt
    df = pd.DataFrame(rows)
    i = int(np.argmax(df["vcas_mps"].to_numpy() >= v_lof))
    t_cross = float(np.interp(v_lof, df["vcas_mps"].iloc[i - 1:i + 1], df["t_s"].iloc[i - 1:i + 1]))
    s_cross = float(np.interp(t_cross, df["t_s"], df["s_m"]))
    conditions = RunConditions(MASS, MU, "concrete", 0.0, 0.0, 15.0, 0.0, v_lof, False)
    model = ModelParameters(MASS, S, SPAN, MU, mixed_friction=tuple(wheel_mus))
    events = {"v_lof_crossing": {"t_s": t_cross, "s_m": s_cross}, "liftoff": None}
    return RunResult("synthetic", conditions, model, df, events, RATE_HZ, MASS, len(df))


def _ode_m(inputs):
    return float(ode_reference_many(stack_cases([matched_case(inputs)])).s_m[0])


def test_plain_roll_gives_its_own_polar_mu_and_distance():
    """C_L, mu and the distance of the construction; no note (nothing departs)."""
    run = synthetic_run()
    got = matched_inputs(run)
    assert got.notes == ()
    assert got.keys["mu"] == MU and got.keys["headwind_mps"] == 0.0
    assert got.keys["cl0"] == pytest.approx(CL, rel=1e-12)
    assert _ode_m(got) == pytest.approx(run.events["v_lof_crossing"]["s_m"], rel=5e-4)


def test_departure_is_carried_as_wind_not_refused():
    """A wind of 2 m/s the case does not know (a wind gradient): (b) flies in it and lands on the run."""
    run = synthetic_run(wind_felt_mps=2.0)
    got = matched_inputs(run)
    # the offset is 2 m/s at every sample, so its dynamic-pressure mean is 2 m/s (to rounding)
    assert got.keys["headwind_mps"] == pytest.approx(2.0, abs=1e-9)
    assert any("departs from v_G + v_W by +2.000 m/s" in n for n in got.notes)
    assert _ode_m(got) == pytest.approx(run.events["v_lof_crossing"]["s_m"], rel=5e-4)


def test_departure_tolerance_is_a_share_of_the_liftoff_dynamic_pressure():
    """2 v dv / v_LOF^2: 1 cm/s everywhere at v_LOF 30 m/s is 2 * 0.01 / 30 = 6.7e-4 < 1e-3; 2 cm/s is over."""
    for felt, over in ((0.01, False), (0.02, True)):
        run = synthetic_run(wind_felt_mps=felt)
        offset, residual = airspeed_departure(run.timehistory[run.timehistory.t_s > 0], 0.0, 30.0)
        assert offset == pytest.approx(felt, rel=1e-9) and residual == pytest.approx(0.0, abs=1e-12)
        assert (2.0 * felt / 30.0 > DEPARTURE_Q_TOLERANCE) == over
        assert bool(matched_inputs(run).notes) == over


def test_mixed_wheel_friction_takes_the_rolls_own_mu():
    """Wheels of 0.02 and a tail skid: the roll's mu is its gear force over its normal force, 0.035 by construction."""
    run = synthetic_run(mu_roll=0.035, wheel_mus=(0.02, 0.1))
    got = matched_inputs(run)
    assert got.keys["mu"] == pytest.approx(0.035, rel=1e-12)
    assert any("rolling friction differs" in n for n in got.notes)
    assert _ode_m(got) == pytest.approx(run.events["v_lof_crossing"]["s_m"], rel=5e-4)


def test_segment_leaves_out_the_settling_and_a_raised_tail():
    """The rows before the wheels touch are not the roll's; a tail up for most of it is named."""
    window = synthetic_run(settle_s=0.5).timehistory
    segment, note = roll_segment(window[window.t_s > 0])
    assert segment["t_s"].min() >= 0.5 and note == ""
    window = synthetic_run(tail_off_after_s=3.0).timehistory
    segment, note = roll_segment(window[window.t_s > 0])
    assert len(segment) == (window.t_s > 0).sum() and "other than third" in note


def test_fly_off_takes_the_liftoff_lift_coefficient():
    """A C_L that carries the weight before v_LOF: (b) uses C_L = m g / (q_LOF S), below the weight by 1e-6."""
    v_lof = 30.0
    cl_liftoff = MASS * G / (0.5 * RHO_SL_KGM3 * v_lof ** 2 * S)
    run = synthetic_run(cl=cl_liftoff * 0.999, v_lof=v_lof)      # rolls on its wheels to v_LOF
    run.timehistory["lift_n"] *= 1.01 / 0.999                    # the recorded mean C_L 1 % above the lift-off's
    got = matched_inputs(run)
    assert any("a fly-off" in n for n in got.notes)
    g = min(got.g_mps2, 9.81)        # the lower of the run's g and the document's, which build_case checks at
    assert got.keys["cl0"] == pytest.approx(MASS * g / (0.5 * RHO_SL_KGM3 * v_lof ** 2 * S) * (1 - 1e-6), rel=1e-9)
    matched_case(got)                # builds: the wheels carry to v_LOF under both g


def test_a_case_that_cannot_be_built_is_a_row_with_its_reason():
    """(b) that cannot be built (here a model whose span is not positive) gives (b) rows 'not_applicable' with
    build_case's reason, while (a), the document's aircraft, is still reconciled."""
    run = synthetic_run()
    run = RunResult(run.aircraft, run.conditions, ModelParameters(MASS, S, -SPAN, MU), run.timehistory, run.events,
                    RATE_HZ, MASS, run.n_steps)
    [got] = compare_many([run])
    assert got.matched is None and not got.ok and "span_m" in got.reasons["jsbsim"]
    b = got.table[got.table.thrust_model == "jsbsim"]
    a = got.table[got.table.thrust_model == "document"]
    assert (b.status == "not_applicable").all() and b.note.str.startswith("(b) does not apply: span_m").all()
    assert b.s_m.isna().all()
    assert (a.status == "ok").all() and a.s_m.notna().all()


def test_a_run_without_thrust_says_so_not_an_airspeed_it_levelled_off_at():
    """X15 and x24b load with empty propellant tanks: the status names the missing thrust, not a 0.0 kt 'level-off'."""
    run = synthetic_run()
    df = run.timehistory.iloc[:1].assign(thrust_n=0.0, vcas_mps=0.0)
    still = RunResult(run.aircraft, run.conditions, run.model, df, {"liftoff": None, "v_lof_crossing": None},
                      RATE_HZ, MASS, 1, checks={"broken": [], "max_vcas_mps": 0.0})
    assert still.status == "no lift-off: its engines gave no thrust in the whole run"
    # Pterosaur records no propulsive force yet rolls to 28.5 kt: the status says what moved it did not
    pushed = RunResult(run.aircraft, run.conditions, run.model, df, {"liftoff": None, "v_lof_crossing": None},
                       RATE_HZ, MASS, 1, checks={"broken": [], "max_vcas_mps": 28.5 * 1852 / 3600})
    assert pushed.status.endswith("(it reached 28.5 kt CAS by forces other than its engines')")
