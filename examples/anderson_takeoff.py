"""A textbook take-off formula as a hand method of your own: Anderson's ground roll.

Anderson, J. D., *Aircraft Performance and Design*, McGraw-Hill, 1999, section 6.7.1, Eq. (6.95):

    s_g = 1.44 W^2 / (g rho S C_L,max {T - [D + mu_r (W - L)]}_(0.7 V_LO))

the ground roll at constant acceleration to V_LO = 1.2 V_stall, with the accelerating force taken at
0.7 V_LO. It differs from the reference document's Eq. (5) in the lift-off speed (1.2 V_stall from
C_L,max, not the case's v_LOF) and in where the forces are read (0.7 V_LO, not v_LOF / sqrt(2)), and
it is written for still air on a level runway. Here it is taken as written: the distance is the
still-air one, whatever the case's wind (the forces are read at the airspeed 0.7 V_LO, where the run's
thrust table has them), and the slope enters through the resisting force of the case
(``Takeoff.forces``). The time to V_LO at constant acceleration is t = 2 s_g / V_LO.

Register it on the command line,

    harness hand --method examples/anderson_takeoff.py:anderson
    harness whatif --method examples/anderson_takeoff.py:anderson --grid headwind_kt=0,10 --out wi

or in Python, ``harness.register_method(anderson)``; a package publishes it under the entry-point group
``takeoff_harness.methods``. Every field of the case it gets is SI and named with its unit
(``analytic.Takeoff``); it broadcasts over a sweep of cases, as numpy does.
"""
from analytic import GroundRoll, Takeoff
from analytic.aero import stall_speed_mps


def anderson(case: Takeoff) -> GroundRoll:
    """Anderson (1999), Eq. (6.95): the ground roll at the forces of 0.7 V_LO, V_LO = 1.2 V_stall."""
    v_lo = 1.2 * stall_speed_mps(case.mass_kg, case.wing_area_m2, case.rho_kgm3, case.cl_max, case.g_mps2)
    # T - [D + mu (W - L)] - W sin(gamma) at the airspeed 0.7 V_LO (forces() takes the ground speed)
    accelerating_n = case.forces(0.7 * v_lo - case.headwind_mps).excess_n
    s = case.mass_kg * v_lo ** 2 / (2.0 * accelerating_n)       # = 1.44 W^2 / (g rho S C_L,max F)
    return GroundRoll(s, 2.0 * s / v_lo)


anderson.label = "Anderson Eq. (6.95)"          # type: ignore[attr-defined]
anderson.source = ("Anderson, Aircraft Performance and Design (1999), sec. 6.7.1, "  # type: ignore[attr-defined]
                   "Eq. (6.95): forces at 0.7 V_LO, V_LO = 1.2 V_stall, still air")
