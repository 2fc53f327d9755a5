"""Every hand method of the reference document on one case: the resolved inputs, the results, the derived figures.

``harness hand`` prints them, ``harness.hand`` returns them as a DataFrame.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from analytic import GroundRoll, build_case, run_all
from analytic.atmosphere import density_altitude_m
from analytic.inputs import Inputs
from analytic.methods import MAX_EULER_STEPS


def hand_results(keys: Mapping[str, Any], regulatory_wind: bool = False, large: bool = False
                 ) -> tuple[Inputs, dict[str, GroundRoll], dict[str, float]]:
    """Resolve the keys and run every method: (Inputs, {method: GroundRoll}, derived quantities). ``large``: no
    size guard on the Euler integration (``analytic.methods.MAX_EULER_STEPS``)."""
    inputs = build_case(regulatory_wind=regulatory_wind, **keys)
    case = inputs.case
    results = run_all(case, euler_dt_s=inputs.euler_dt_s, euler_max_steps=None if large else MAX_EULER_STEPS)
    mean = case.forces(case.v_mean_air_mps - case.headwind_mps)
    derived = {
        "rho_kgm3": float(case.rho_kgm3),
        "density_altitude_m": float(density_altitude_m(case.rho_kgm3)),
        "v_lof_tas_mps": float(case.v_lof_tas_mps),
        "v_ground_lof_mps": float(case.v_ground_lof_mps),
        "v_av_mps": float(case.v_mean_air_mps),
        "thrust_at_v_av_n": float(mean.thrust_n),
        "excess_thrust_at_v_av_n": float(mean.excess_n),
        "cl": float(case.lift_coefficient),
        "cd_ground_effect": float(case.drag_coefficient),
        "phi": float(case.phi),
    }
    return inputs, results, derived
