"""A session on a user's own take-off script (``--script``), flown as written (``harness.sim.flight.userscript``).

The script brings its aircraft, IC, events and pilot: nothing of the profile's pilot, technique or
settings is added, and every run loads the script afresh, so that each starts from the script's load
as the first did and writes its own output files into the sandbox.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path
from typing import Any

import jsbsim
import numpy as np

from analytic import atmosphere
from harness.sim import units
from harness.sim.conditions import CLIMB_LIMIT_S, RunConditions, resolve_conditions
from harness.sim.flight import hostprops, userscript
from harness.sim.flight.apply_case import apply_mass_and_friction
from harness.sim.flight.quiet import quiet_stdout
from harness.sim.flight.session import ModelPaths, Session
from harness.sim.flight.userscript import UserScript
from harness.sim.model.aircraft import find_aircraft
from harness.sim.record.timehistory import LATCHED, RunResult, to_timehistory

#: FGFDMExec::ResetToInitialConditions's mode bits
START_NEW_OUTPUT, DONT_EXECUTE_RUN_IC = 1, 2


def check_aircraft(script: UserScript, aircraft_root: str | Path | None, root: str | Path | None) -> None:
    """ValueError naming the script where the aircraft its ``<use>`` names is not found."""
    try:
        find_aircraft(script.aircraft, aircraft_root, root)
    except ValueError as exc:
        raise ValueError(f"--script {script.path}: <use aircraft={script.aircraft!r}>: "
                         f"{str(exc).removeprefix('--aircraft: ')}") from None


class ScriptSession(Session):
    """A JSBSim FDM on a user's script ``script``; ``aircraft``, if given, must be the script's.

    The other parameters are ``Session``'s.
    """

    user_script: UserScript

    def __init__(self, script: str | Path, aircraft: str | None = None, rate_hz: float = 120.0,
                 root: str | Path | None = None, properties: dict[str, float] | None = None,
                 aircraft_root: str | Path | None = None, climb_limit_s: float = CLIMB_LIMIT_S) -> None:
        self.user_script = userscript.read(script)
        if aircraft not in (None, self.user_script.aircraft):
            raise ValueError(f"--aircraft: the script {self.user_script.path} flies {self.user_script.aircraft}, "
                             f"not {aircraft} (give no --aircraft with --script)")
        check_aircraft(self.user_script, aircraft_root, root)
        super().__init__(self.user_script.aircraft, rate_hz=rate_hz, root=root, properties=properties,
                         aircraft_root=aircraft_root, climb_limit_s=climb_limit_s)

    def _script_file(self) -> Path:
        return Path(self.user_script.path)

    def _outputs_to(self) -> Path | None:
        return self.sandbox / userscript.OUTPUT_FOLDER

    def _script_to_load(self, fdm: jsbsim.FGFDMExec) -> tuple[Path, str]:
        script = userscript.sandbox_copy(self.user_script, self._sandbox.name)
        fdm.set_output_path(str(self.sandbox))
        return Path(script), ""

    def _reads(self, aircraft_dir: Path) -> hostprops.Reads:
        # the script's own conditions and functions read properties too
        script = hostprops.reads([ET.parse(self.user_script.path).getroot()])
        return hostprops.merged(super()._reads(aircraft_dir), script)

    def _controls(self, script: Path) -> list[str]:
        return []            # the script's own pilot sets its controls: the harness sets none

    def _check_start(self, fdm: jsbsim.FGFDMExec) -> None:
        """A script whose initial condition is in the air is not a take-off: refused before it flies."""
        h_m = fdm["position/h-agl-ft"] * units.FT_M
        if fdm["gear/wow"] < 0.5 and h_m > userscript.AIRBORNE_START_M:
            raise ValueError(f"--script {self.user_script.path}: starts in the air (its initial condition "
                             f"{self.user_script.initialize or '(none named)'}: {h_m:.0f} m above the ground at "
                             f"{fdm['velocities/vc-kts']:.0f} kt CAS, no wheel on it): not a take-off")

    def _loaded(self, fdm: jsbsim.FGFDMExec) -> None:
        fdm["takeoff/phase"] = 0.0          # the recorder's channel; a user's script has no phases
        for name in LATCHED:
            fdm[name] = -1.0
        self._release_at_s = None

    def _set_up_pilot(self, fdm: jsbsim.FGFDMExec, paths: ModelPaths, wheels: list[int]) -> None:
        self.pilot_parameters = {}          # the script's own pilot flies

    def conditions(self, keys: dict[str, Any], regulatory_wind: bool = False) -> RunConditions:
        # a user's script flies its own speeds: the profile's technique is not its (nor measured for it)
        return resolve_conditions(keys, self.model, regulatory_wind, None)

    def run(self, keys: dict[str, Any] | None = None, regulatory_wind: bool = False,
            conditions: RunConditions | None = None) -> RunResult:
        """The script flown as written (``_fly``), its console output kept in the result (``Session.run``)."""
        if conditions is not None:
            raise ValueError("conditions: a user's script takes case keys, not resolved conditions")
        return super().run(keys, regulatory_wind)

    def _fly(self, keys: dict[str, Any] | None = None, regulatory_wind: bool = False,
             conditions: RunConditions | None = None) -> RunResult:
        """The script flown as written: the keys it does not decide applied, the events found here."""
        keys = keys or {}
        userscript.refuse(keys, self.user_script)
        if not self._first:
            self.fdm = self.load_fdm()
        self._first = False
        fdm = self.fdm
        # start new output files (the load's first record is dropped) and reset the models, without the
        # run_ic: a reset re-initialises the atmosphere's temperature bias and the tanks, so the case is
        # applied after it and the one run_ic below sees it; a second run_ic on open output files would
        # make JSBSim disable them
        userscript.clear_outputs(self._sandbox.name)
        with quiet_stdout():
            fdm.reset_to_initial_conditions(START_NEW_OUTPUT | DONT_EXECUTE_RUN_IC)
        c = self.conditions(keys, regulatory_wind)
        apply_mass_and_friction(fdm, c, self.model, self.stations)
        if "oat_c" in keys:
            h_m = fdm["position/h-sl-ft"] * units.FT_M
            fdm["atmosphere/delta-T"] = (c.oat_c - float(atmosphere.isa_temperature_c(h_m))) / units.RANKINE_K
        for name, value in self.properties.items():
            fdm[name] = value
        with quiet_stdout():
            fdm.run_ic()
        psi = fdm["attitude/psi-rad"]
        self.runway_heading_rad = float(psi)
        if c.headwind_mps:
            fdm["atmosphere/wind-north-fps"] = -c.headwind_mps * np.cos(psi) / units.FPS_MPS
            fdm["atmosphere/wind-east-fps"] = -c.headwind_mps * np.sin(psi) / units.FPS_MPS
        mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
        recorder = self._recorder()
        try:
            rows, nose_on, step, latched, end_s = recorder.fly_script(self.runway_heading_rad)
        except jsbsim.BaseError as exc:
            raise RuntimeError(f"{self.profile.name}: JSBSim failed during the script ({exc})") from None
        v_lof = latched.pop("vcas at lift-off")
        airborne_start = latched.pop("airborne start", None)
        if latched["takeoff/liftoff-time-sec"] < 0.0:
            # never airborne: the highest airspeed it reached stands in (the run is not a take-off)
            v_lof = float(np.nanmax(rows[:, recorder.names.index("velocities/vc-kts")])) * units.KT_MPS
        c = replace(c, v_lof_cas_mps=float(v_lof), v_screen_cas_mps=None)
        result = to_timehistory(rows, recorder.names, nose_on, step, latched, self._flown(), c, mass_kg)
        nose_off, liftoff = result.events["nose_off"], result.events["liftoff"]
        if nose_off and liftoff and nose_off["t_s"] < liftoff["t_s"]:
            # the script's rotation: where its nose wheel left the runway for good. The hand methods end at
            # v_LOF ~ v_R (the document's), on one attitude: their v_LOF is the airspeed there, as a
            # harness-flown run's is its v_R, not the lift-off's after the pitch-up
            df = result.timehistory
            v_rotate = float(np.interp(nose_off["t_s"], df["t_s"], df["vcas_mps"]))
            c = replace(c, v_lof_cas_mps=v_rotate)
            result = to_timehistory(rows, recorder.names, nose_on, step, latched, self._flown(), c, mass_kg)
        if latched["takeoff/liftoff-time-sec"] < 0.0:
            top = float(result.timehistory["vcas_mps"].max()) / units.KT_MPS
            result.checks["broken"].append(
                f"the script {self.user_script.path.name} ran to its end ({end_s:.0f} s) and the aircraft never left "
                f"the ground (at most {top:.1f} kt CAS)")
        if airborne_start:
            h_m, v_kt = airborne_start
            result.checks["broken"] = [f"the script {self.user_script.path.name} starts in the air ({h_m:.0f} m above "
                                       f"the ground at {v_kt:.0f} kt CAS, no wheel on it): not a take-off"]
        result.engine = {"mixture": None, "leaned": False}
        result.script_outputs = userscript.harvest(self._sandbox.name)
        return result
