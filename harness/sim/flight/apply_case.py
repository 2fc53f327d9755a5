"""A case's ``RunConditions`` put into a loaded FDM, and read back: JSBSim's units meet SI here.

``apply_case`` sets what the take-off script reads (mass, friction, wind, speeds, flaps, slope);
``set_atmosphere`` places the runway at a pressure altitude in air of a temperature, iterated on
JSBSim's own readings; ``check_applied`` reads back what ``run_ic`` might have reset, so that no
condition is silently ignored.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import jsbsim
import numpy as np

from analytic import atmosphere
from harness.sim import units
from harness.sim.flight.quiet import quiet_stdout

if TYPE_CHECKING:
    from harness.sim.conditions import RunConditions
    from harness.sim.flight.stations import MassStations
    from harness.sim.model.aircraft_xml import ModelParameters

#: the runway-slope force, which only c172_roll carries (an external_reactions force of its own)
SLOPE_FORCE = "external_reactions/slope/weight-component-lbs"


def apply_mass_and_friction(fdm: jsbsim.FGFDMExec, c: RunConditions, model: ModelParameters,
                            stations: MassStations) -> None:
    """The case's mass through the mass stations and its mu through the friction factor."""
    stations.apply(fdm, c.mass_kg, model.mass_kg)
    if model.mu == 0.0 and c.mu != 0.0:
        raise ValueError("mu: the model's wheels have no rolling friction to scale")
    fdm["ground/rolling_friction-factor"] = c.mu / model.mu if model.mu else 1.0


def apply_case(fdm: jsbsim.FGFDMExec, c: RunConditions, model: ModelParameters, stations: MassStations,
               aircraft: str, flap_cmd_norm: float) -> None:
    """Everything of the case but the atmosphere, in the properties the take-off script reads."""
    apply_mass_and_friction(fdm, c, model, stations)
    fdm["takeoff/headwind-fps"] = c.headwind_mps / units.FPS_MPS
    fdm["takeoff/vr-kcas"] = c.v_lof_cas_mps / units.KT_MPS
    if c.v_screen_cas_mps is not None:
        # the project's pilot (systems/takeoff_pilot.xml) and the script's generic one
        fdm["ap/pilot/vcas-cmd-kts"] = c.v_screen_cas_mps / units.KT_MPS
        fdm["takeoff/vclimb-kcas"] = c.v_screen_cas_mps / units.KT_MPS
    fdm["takeoff/flap-cmd-norm"] = flap_cmd_norm
    slope_lbf = c.mass_kg * atmosphere.G0_MPS2 * np.sin(c.slope_rad) / units.LBF_N
    if fdm.get_property_manager().hasNode(SLOPE_FORCE):
        fdm[SLOPE_FORCE] = slope_lbf
    elif c.slope_rad != 0.0:
        raise ValueError(f"slope_deg: {aircraft} has no slope force (external_reactions/slope); "
                         "only c172_roll models a runway slope")


def set_atmosphere(fdm: jsbsim.FGFDMExec, c: RunConditions, aircraft: str) -> None:
    """Put the runway at pressure altitude ``c.pressure_altitude_m`` with air at ``c.oat_c``; ends with run_ic.

    JSBSim's atmosphere takes a geometric elevation and a temperature offset delta-T
    [degR] of its whole standard profile. On a non-standard day the geometric height of
    a pressure altitude differs (a warm column is taller: 1500 m PA at ISA+20 K lies
    about 100 m higher), and the temperature there is not T_ISA(PA) + delta-T. So the
    elevation and offset are iterated on JSBSim's own readings at the CG
    (``atmosphere/pressure-altitude``, ``atmosphere/T-R``) until both match.
    """
    elevation_m = c.pressure_altitude_m
    delta_k = c.oat_c - float(atmosphere.isa_temperature_c(c.pressure_altitude_m))
    for _ in range(40):
        fdm["ic/terrain-elevation-ft"] = elevation_m / units.FT_M
        fdm["atmosphere/delta-T"] = units.kelvin_delta_to_rankine(delta_k)
        try:
            with quiet_stdout():
                fdm.run_ic()
        except jsbsim.BaseError as exc:
            raise RuntimeError(f"{aircraft}: JSBSim refused the initial conditions ({exc})") from None
        h_cg_m = fdm["position/h-agl-ft"] * units.FT_M
        pa_error_m = c.pressure_altitude_m + h_cg_m - fdm["atmosphere/pressure-altitude"] * units.FT_M
        oat_error_k = c.oat_c + atmosphere.ZERO_CELSIUS_K - fdm["atmosphere/T-R"] * units.RANKINE_K
        if abs(pa_error_m) < 1e-3 and abs(oat_error_k) < 1e-4:
            return
        # a metre of height is T_std / T metres of pressure altitude in a column warmer than standard (the
        # hydrostatic equation): without that factor the step falls short by the ratio, and at 10 000 ft,
        # ISA + 45 K, twelve steps did not settle
        t_ratio = fdm["atmosphere/T-R"] * units.RANKINE_K / (float(atmosphere.isa_temperature_c(
            fdm["atmosphere/pressure-altitude"] * units.FT_M)) + atmosphere.ZERO_CELSIUS_K)
        elevation_m += pa_error_m * t_ratio
        delta_k += oat_error_k
    raise RuntimeError(f"pressure_altitude_m/oat_c: JSBSim's atmosphere did not settle at "
                       f"{c.pressure_altitude_m:g} m, {c.oat_c:g} C")


def check_applied(fdm: jsbsim.FGFDMExec, c: RunConditions) -> float:
    """Read back what run_ic may have reset; the mass JSBSim flies [kg]."""
    mass = float(fdm["inertia/mass-slugs"] * units.SLUG_KG)
    if abs(mass - c.mass_kg) > 1e-6 * c.mass_kg:
        raise RuntimeError(f"mass_kg: JSBSim flies {mass:.3f} kg, the case asks {c.mass_kg:.3f} kg")
    oat_c = fdm["atmosphere/T-R"] * units.RANKINE_K - atmosphere.ZERO_CELSIUS_K
    if abs(oat_c - c.oat_c) > 1e-3:
        raise RuntimeError(f"oat_c: JSBSim's air is at {oat_c:.3f} C, the case asks {c.oat_c:g} C")
    return mass
