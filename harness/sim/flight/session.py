"""One loaded JSBSim aircraft that flies ``scripts/takeoff.xml`` case after case.

A ``Session`` loads the model once (``load_fdm``): the XML prepared in its sandbox
(``harness.sim.flight.xmlprep``) with the folders it loads from (``harness.sim.flight.folders``), and what
the profile does not type measured on the model (``harness.sim.flight.probe``), the script's pilot among it
(``harness.sim.flight.pilot``). Each ``run`` resets it to the initial conditions, puts the case in
(``harness.sim.flight.apply_case``: the mass through the stations of ``harness.sim.flight.stations``, the
surface, wind, runway elevation and temperature, slope, rotation speed), flies it
(``harness.sim.flight.recorder``) and returns the time history in SI with the take-off events
(``harness.sim.record.timehistory``). What the model reads from its simulator host is defined at load
(``harness.sim.flight.hostprops``), and what JSBSim prints goes into the run's log (``harness.sim.flight.quiet``),
not the terminal. A user's own script has a session of its own
(``harness.sim.flight.script_session``). JSBSim's units are converted in these modules only, through
``harness.sim.units``.
"""
from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import jsbsim
import numpy as np

from harness.sim import units
from harness.sim.conditions import CLIMB_LIMIT_S, RunConditions, resolve_conditions
from harness.sim.flight import folders, hostprops, pilot
from harness.sim.flight.apply_case import apply_case, check_applied, set_atmosphere
from harness.sim.flight.hostprops import HostProperty
from harness.sim.flight.leaning import LEAN_ABOVE_M, lean_for_max_rpm, richest_running_mixture
from harness.sim.flight.probe import (
    SETTLE_S,
    ModelPaths,
    lift_curve,
    measure_cl_max,
    start_height_ft,
    wheels_at_rest,
)
from harness.sim.flight.quiet import console_to, quiet_stdout, take_log
from harness.sim.flight.recorder import Recorder
from harness.sim.flight.stations import MassStations
from harness.sim.flight.userscript import AIRBORNE_START_M
from harness.sim.flight.xmlprep import set_names, takeoff_script
from harness.sim.model import power_lapse
from harness.sim.model.aircraft import JSBSIM_ROOT, PACKAGE_ROOT, get_profile, runway_ic_path, script_path
from harness.sim.model.aircraft_xml import ModelParameters, read_xml
from harness.sim.model.airframe import keel_only
from harness.sim.model.calibration import THETA_PROPERTY, Calibration
from harness.sim.model.technique import TECHNIQUES, StallRatios, Technique
from harness.sim.record.timehistory import HELD_SPEED_MPS, LATCHED, Flown, RunResult, to_timehistory

if TYPE_CHECKING:
    from harness.sim.flight.userscript import UserScript


class Session:
    """A JSBSim FDM with one aircraft loaded on the take-off script, reused across cases.

    Parameters
    ----------
    aircraft : an aircraft name (``harness.sim.model.aircraft.find_aircraft``: ``aircraft_root``, the
        project's aircraft, the jsbsim package's)
    rate_hz : integration rate [Hz]; the script's is 120
    root : JSBSim root holding ``aircraft/<name>`` for the project's aircraft (default: the repo)
    properties : JSBSim properties set before every run, after the profile's (a fault to inject, in tests)
    aircraft_root : a folder of the user's own aircraft folders, searched first
    climb_limit_s : from lift-off to the screen height at most [s]

    ``measured`` holds what the profile did not type and the session measured on the model:
    ``{key: (value, how)}`` (the wheels' start height, the senses, the scaled pitch gains).
    ``with Session("c172m") as s:`` closes its sandbox however the block ends.
    """

    #: a user's own script (``ScriptSession``); None: the harness's take-off script
    user_script: UserScript | None = None
    #: the take-off script's run-up time [s] as loaded (``takeoff/release-at-sec``); None: a user's script
    _release_at_s: float | None
    #: above this pressure altitude the run-up leans for maximum rpm [m]: the manual's 3000 ft
    #: (``harness.sim.flight.leaning``); the engine audit sets it to -inf (best power everywhere) or +inf (full rich)
    lean_above_m: float = LEAN_ABOVE_M
    #: a climb that starts in the air (``harness.sim.record.climb.measure_climb_from_air``): (height above the
    #: runway [m], calibrated airspeed [m/s]) of the initial condition; None, a take-off from the runway
    air_start: tuple[float, float] | None = None

    def __init__(self, aircraft: str, rate_hz: float = 120.0, root: str | Path | None = None,
                 properties: dict[str, float] | None = None, aircraft_root: str | Path | None = None,
                 climb_limit_s: float = CLIMB_LIMIT_S, calibration: Calibration | None = None) -> None:
        self.profile = get_profile(aircraft, aircraft_root, root)
        #: the constants flown on top of the model: the profile's record's, or a fit's trial (``calibration``)
        self.calibration = calibration if calibration is not None else self.profile.calibration
        self.aircraft_root = aircraft_root          # a user's folder searched first, as given (or None)
        t = self.profile.technique
        #: the profile's technique; its stall ratios become a ``Technique`` measured when the model loads
        self.technique: Technique | StallRatios | None = TECHNIQUES[t]() if isinstance(t, str) else t
        if not (np.isfinite(climb_limit_s) and climb_limit_s > 0.0):
            raise ValueError(f"climb_limit_s: must be > 0 s, got {climb_limit_s}")
        self.climb_limit_s = float(climb_limit_s)
        self.properties = dict(properties or {})
        if not (np.isfinite(rate_hz) and 10.0 <= rate_hz <= 10_000.0):
            raise ValueError(f"rate_hz: must lie in [10, 10000], got {rate_hz}")
        self.rate_hz = float(rate_hz)
        self.root = Path(root) if root is not None else JSBSIM_ROOT
        self.measured: dict[str, tuple[Any, str]] = {}
        self.runway_heading_rad = 0.0
        self.script = self._script_file()
        if not self.script.is_file():
            raise ValueError(f"script file {self.script}: not found")
        package_engines = None if self.profile.from_package else PACKAGE_ROOT / "engine"
        self.xml = read_xml(self.profile.model_file, PACKAGE_ROOT if self.profile.from_package else self.root)
        self._sandbox = tempfile.TemporaryDirectory(prefix=f"takeoff-{self.profile.name}-")
        aircraft_dir = folders.prepared_aircraft_dir(self.profile, self.root, self.sandbox, self._outputs_to(),
                                                     self.calibration)
        #: a user's copy of a package model whose engines only the package has: JSBSim is given one engine folder
        #: that holds the root's and the package's (the root's first), as the harness found them
        self._engine_mirror = (folders.mirror_engines(self.profile, self.root, self.sandbox, package_engines,
                                                      self.measured) if package_engines is not None else None)
        # absolute: JSBSim takes a relative aircraft path from its root, not from the working directory
        self._load_from = (self.root, aircraft_dir.absolute())
        folders.engine_corrections(aircraft_dir, self.profile, self.calibration, self.root, self.sandbox,
                                   self.model_paths(), self.measured)
        #: the host properties the model reads and nothing defines, as the last load defined them
        self.host_properties: dict[str, HostProperty] = {}
        #: control -> the host properties whose component computes it (the script sets them too)
        self._carried: dict[str, list[str]] = {}
        #: the take-off script last written into the sandbox, what it was written for, and its <set> names: a
        #: case loads a fresh FDM, but the script only changes with the climb's limit or the carried controls
        self._written: tuple[tuple[Any, ...], Path, list[str]] | None = None
        #: what JSBSim prints on its console goes here, and with each run's result (``RunResult.jsbsim_log``)
        self._log = self.sandbox / "jsbsim.log"
        self._loaded_once = False
        #: the pilot's settings, as the first load measured them and every load sets them
        self.pilot_parameters: dict[str, float] = {}
        with console_to(self._log):
            self.fdm = self.load_fdm()
        self._first = True

    @property
    def sandbox(self) -> Path:
        """The session's own folder (the prepared XML, a user's script's outputs), gone once it closes."""
        return Path(self._sandbox.name)

    # -- loading -----------------------------------------------------------------
    def load_fdm(self) -> jsbsim.FGFDMExec:
        """A freshly loaded FDM on the session's script, as a run flies it; sets ``model`` and ``stations``.

        What the first load measured (the wheels at rest, the technique, the generic pilot's senses and gains) is
        set again, not measured again, so that every load puts the FDM in the same state.
        """
        #: bound to this FDM at its first run (``_recorder``), after the case's run_ic
        self.recorder: Recorder | None = None
        known = dict(self.host_properties)
        fdm, paths = self._fresh_fdm()
        if self._loaded_once:
            self.host_properties = {**known, **self.host_properties}
        if any(p.carries and p.carries not in self._carried for p in self.host_properties.values()):
            # a control the script sets reaches the model through a host property: load the script again
            # with its settings of that control written into the host property too
            first = self.host_properties
            for p in first.values():
                if p.carries:
                    self._carried.setdefault(p.carries, []).append(p.name)
            fdm, paths = self._fresh_fdm()
            # the script's <set> of a carried host property creates it at load: still the harness's
            self.host_properties = {**first, **self.host_properties}
        self.stations = MassStations.of(fdm, self.profile)
        wheels = [c.unit for c in self.xml.contacts]
        if not self.profile.initialize and len(wheels) > 3 and "wheels" not in self.measured:
            # more contacts than a tricycle or a tail-wheel gear: skids and wing tips besides the wheels
            loaded = wheels_at_rest(paths, self.profile.name, wheels)
            names = {c.unit: c.name for c in self.xml.contacts}
            self.measured["wheels"] = ([names[i] for i in loaded], f"measured: the contacts with weight on them "
                                       f"{SETTLE_S:g} s at rest on the runway (of {', '.join(names.values())})")
            self.xml = replace(self.xml, contacts=tuple(c for c in self.xml.contacts if c.unit in loaded))
            wheels = loaded
        # a hull resting on its keel rolls on no landing gear: refused before anything flies
        keel = keel_only([(c.name, fdm[f"gear/unit[{c.unit}]/y-position"]) for c in self.xml.contacts])
        if keel:
            raise ValueError(f"aircraft {self.profile.name} {keel}")
        self._set_up_pilot(fdm, paths, wheels)
        with quiet_stdout():
            hostprops.run_ic(fdm, self.host_properties)
        self._check_start(fdm)
        self.model = replace(ModelParameters.from_fdm(fdm, self.profile.document_aero, self.xml.contacts,
                                                      self.profile.mtow_kg, empty_mass_kg=self.profile.empty_mass_kg),
                             propeller_driven=self.xml.propeller_driven)
        if self.calibration is not None:
            self.model = replace(self.model, v_rotate_cas_mps=self._calibrated_rotation(self.calibration))
        self._loaded_once = True
        return fdm

    def _calibrated_rotation(self, cal: Calibration) -> float:
        """The calibration's v_R carried to the model's own mass, the mass ``resolve_conditions`` scales it from."""
        technique = self.technique
        if not isinstance(technique, Technique):
            raise ValueError(f"{self.profile.profile_file}: [calibration] record: a rotation speed needs the "
                             "manual's speeds in [technique] (its fraction of the lift-off speed follows the mass)")
        return technique.rotation_at(self.model.mass_kg, cal.v_rotate_cas_mps, cal.v_rotate_mass_kg)

    def model_paths(self) -> ModelPaths:
        """(JSBSim root, aircraft folder, engine folder, systems folder) the session loads its model from, for
        a probe of the model alone (``harness.sim.flight.probe``): a package aircraft's own engines and systems."""
        return folders.model_paths(self.profile, self._load_from, self._engine_mirror, self.calibration, self.sandbox)

    def _fresh_fdm(self) -> tuple[jsbsim.FGFDMExec, ModelPaths]:
        """A new FDM with the session's script loaded and the host properties its model reads defined."""
        root, aircraft_dir = self._load_from
        with quiet_stdout():
            fdm = jsbsim.FGFDMExec(str(root))
        fdm.set_debug_level(0)
        paths = self.model_paths()
        fdm.set_aircraft_path(str(paths[1]))
        if self.profile.from_package:
            fdm.set_systems_path(str(paths[3]))
        if self.profile.from_package or self.calibration is not None or self._engine_mirror is not None:
            fdm.set_engine_path(str(paths[2]))
        script, initfile = self._script_to_load(fdm)
        try:
            with quiet_stdout():
                ok = fdm.load_script(str(script), 1.0 / self.rate_hz, initfile)
        except Exception as exc:  # jsbsim raises its own error types on parse failures
            why = " ".join(str(exc).split())     # one line: JSBSim's messages end in a newline, some span two
            raise ValueError(f"aircraft {self.profile.name}: JSBSim could not load it ({why})") from None
        if not ok:
            raise ValueError(f"aircraft {self.profile.name}: JSBSim could not load the take-off script with it")
        self._loaded(fdm)
        self.host_properties = hostprops.find(fdm, self._reads(aircraft_dir), self._controls(script))
        hostprops.define(fdm, self.host_properties)
        return fdm, paths

    def _reads(self, aircraft_dir: Path) -> hostprops.Reads:
        """What the model's files read (``harness.sim.flight.hostprops``)."""
        return hostprops.model_reads(aircraft_dir / f"{self.profile.name}.xml",
                                     PACKAGE_ROOT if self.profile.from_package else self.root)

    def _controls(self, script: Path) -> list[str]:
        """The properties the harness sets on the model: its take-off script's ``<set>`` names."""
        if self._written is not None and self._written[1] == script:
            return self._written[2]
        return set_names(script)

    def _script_file(self) -> Path:
        return script_path(self.root)

    def _check_start(self, fdm: jsbsim.FGFDMExec) -> None:
        """A profile's initial condition in the air is not a take-off: refused before anything flies."""
        h_m = fdm["position/h-agl-ft"] * units.FT_M
        if self.profile.initialize and fdm["gear/wow"] < 0.5 and h_m > AIRBORNE_START_M:
            raise ValueError(f"{self.profile.profile_file}: [aircraft] initialize {self.profile.initialize}: starts "
                             f"in the air ({h_m:.0f} m above the ground at {fdm['velocities/vc-kts']:.0f} kt CAS, "
                             "no wheel on it): not a take-off")

    def _outputs_to(self) -> Path | None:
        """Where a stock aircraft's own ``<output>`` files go; None: they are dropped (``xmlprep.without_output``)."""
        return None

    def _script_to_load(self, fdm: jsbsim.FGFDMExec) -> tuple[Path, str]:
        """The script file to load and its IC file ("": the script's own)."""
        return self._takeoff_script(), "" if self.profile.initialize else str(runway_ic_path(self.root))

    def _takeoff_script(self) -> Path:
        """The sandbox's take-off script, written again only where what it is written for changed."""
        written_for = (self.climb_limit_s, tuple((k, tuple(v)) for k, v in sorted(self._carried.items())))
        if self._written is None or self._written[0] != written_for or not self._written[1].is_file():
            script = takeoff_script(self.script, self.profile.name, self.profile.initialize, self.xml.engines,
                                    self.climb_limit_s, self.sandbox, self._carried)
            self._written = (written_for, script, set_names(script))
        return self._written[1]

    def _loaded(self, fdm: jsbsim.FGFDMExec) -> None:
        fdm.disable_output()   # a run writes only what the harness writes (stock <output> removed above)
        self._release_at_s = fdm["takeoff/release-at-sec"]          # the run-up time

    def _set_up_pilot(self, fdm: jsbsim.FGFDMExec, paths: ModelPaths, wheels: list[int]) -> None:
        """The runway IC, the technique and the script's pilot for this model: typed or measured
        (``harness.sim.flight.pilot``)."""
        if not self.profile.initialize:
            self._place_on_runway(fdm, wheels)
        if isinstance(self.technique, StallRatios):
            self.technique = pilot.stall_technique(fdm, paths, self.profile, self.technique, self.measured)
        if self._loaded_once:           # as the first load set them, the calibration's among them
            for name, value in self.pilot_parameters.items():
                fdm[name] = value
            for name, value in self.profile.model_settings.items():
                fdm[name] = value
            return
        self.pilot_parameters = dict(self.profile.script_parameters)
        if self.profile.pilot == "generic":
            self.pilot_parameters = pilot.generic_pilot(fdm, paths, wheels, self.profile, self._flown_technique(),
                                                        self.xml.contacts, self.measured)
        for name, value in self.pilot_parameters.items():
            fdm[name] = value
        if self.calibration is not None:
            pilot.calibrated_pilot(fdm, self.profile, self.calibration, self.pilot_parameters, self.measured)
        pilot.set_model_settings(fdm, self.profile)

    def _place_on_runway(self, fdm: jsbsim.FGFDMExec, wheels: list[int]) -> None:
        """The runway IC: the wheels just touch at a level attitude (the CG is placed by a first run_ic)."""
        with quiet_stdout():
            hostprops.run_ic(fdm, self.host_properties)
        height = start_height_ft(fdm, wheels)
        self.measured["start_height_ft"] = (height, "measured: the loaded CG over the lowest wheel's contact "
                                                    "point (inertia/cg-z-in, gear/unit[i]/z-position)")
        fdm["ic/h-agl-ft"] = height

    def _flown_technique(self) -> Technique | None:
        """The technique the runs fly: once the model is loaded, never the profile's stall ratios."""
        if isinstance(self.technique, StallRatios):
            raise RuntimeError(f"{self.profile.name}: the technique of its stall ratios is measured when the model "
                               "loads (Session.load_fdm)")
        return self.technique

    def measure_cl_max(self) -> tuple[float, float, float]:
        """``(C_L,max, alpha there [deg], flaps [deg])`` of the model at its take-off flaps, measured in the air
        (``harness.sim.flight.probe.measure_cl_max``; ValueError where it cannot be measured)."""
        return measure_cl_max(self.model_paths(), self.profile.name, self.profile.flap_cmd_norm,
                              self.profile.model_settings)

    def lift_curve(self) -> tuple[np.ndarray, np.ndarray, float]:
        """``(alpha [deg], C_L, flaps [deg])`` of the model at its take-off flaps up to its stall, measured in the
        air (``harness.sim.flight.probe.lift_curve``)."""
        return lift_curve(self.model_paths(), self.profile.name, self.profile.flap_cmd_norm,
                          self.profile.model_settings)

    @property
    def heaviest_mass_kg(self) -> float:
        """The most the profile's mass stations let this model weigh [kg] (inf with a point mass among them)."""
        return self.model.mass_kg + self.stations.room_lbs * units.LB_KG

    # -- one case ----------------------------------------------------------------
    def conditions(self, keys: dict[str, Any], regulatory_wind: bool = False) -> RunConditions:
        """The case's keys resolved on this model and the profile's technique (``resolve_conditions``)."""
        return resolve_conditions(keys, self.model, regulatory_wind, self._flown_technique())

    def run(self, keys: dict[str, Any] | None = None, regulatory_wind: bool = False,
            conditions: RunConditions | None = None) -> RunResult:
        """Fly one case (``_fly``) with JSBSim's console output kept in the result, not on the terminal;
        the result also lists the host properties the harness defined (``harness.sim.flight.hostprops``)."""
        try:
            with console_to(self._log):
                result = self._fly(keys, regulatory_wind, conditions)
        finally:
            log = take_log(self._log)      # a failed run's output is not the next run's
        result.jsbsim_log = log
        result.host_properties = {name: p.as_dict() for name, p in self.host_properties.items()}
        return result

    def _fly(self, keys: dict[str, Any] | None = None, regulatory_wind: bool = False,
             conditions: RunConditions | None = None) -> RunResult:
        """Fly one case; returns a ``RunResult`` (``harness.sim.record.timehistory``).

        The first run of a session flies the freshly loaded model and is reproducible bit
        for bit. Later runs reset JSBSim to the initial conditions, which is not bit-exact:
        the gear contact keeps a trace (~1e-8 ft) of the previous case, so event times and
        distances agree with a fresh load to about 1e-8 relative, not to the last bit.

        The run ends with the script, or T_LIMIT_S / S_LIMIT_M after brake release without a
        lift-off (then ``result.status`` is "no lift-off"), or ``climb_limit_s`` after lift-off
        without the screen height.
        """
        c = conditions or self.conditions(keys or {}, regulatory_wind)
        given = self.profile.runup_throttle
        result = self._run_takeoff(c, 1.0 if given is None else given)
        speed = result.checks.get("speed_at_brake_release_mps", 0.0)
        held = not np.isfinite(speed) or speed <= HELD_SPEED_MPS     # no speed recorded: nothing to retry for
        if given is None and not held and self.air_start is None:
            # what a pilot does when the brakes will not hold full power (a jet, a turboprop): run up
            # at idle and open the throttle at brake release; the spool-up is then part of the roll
            first_steps = result.n_steps
            result = self._run_takeoff(c, 0.0)
            result.n_steps += first_steps      # what the case cost JSBSim: both flights
            result.engine["runup"] = (f"idle on the brakes, full throttle at brake release: at full power the "
                                      f"brakes did not hold it ({speed:.1f} m/s at release)")
        return result

    def prepare(self, c: RunConditions, runup_throttle: float = 1.0) -> float:
        """The FDM reset (after the first run) and set to case ``c``, on the brakes at ``runup_throttle``,
        its atmosphere settled (the last ``run_ic``): the mass JSBSim flies [kg]."""
        if not self._first:
            # a fresh load, not a reset: JSBSim keeps state across reset_to_initial_conditions (its initial
            # condition's position to the last bits, and more), so a case flown after another differed from
            # itself flown first by 1e-8; loaded again, each case flies the same bits whatever came before
            self.fdm = self.load_fdm()
        fdm = self.fdm
        self._first = False
        apply_case(fdm, c, self.model, self.stations, self.profile.name, self.profile.flap_cmd_norm)
        fdm["takeoff/runup-throttle"] = runup_throttle
        for name, value in self.properties.items():   # after the case: a test's own settings win
            fdm[name] = value
        set_atmosphere(fdm, c, self.profile.name)
        mass_kg = check_applied(fdm, c)
        if self.calibration is not None and self.calibration.theta_rotate_shift:
            # the generic pilot's rotation attitude at the case's weight, as the manual's speeds by weight ask
            theta = self.calibration.theta_rotate_at(mass_kg)
            if theta is not None:
                fdm[THETA_PROPERTY] = theta
        return mass_kg

    def _run_takeoff(self, c: RunConditions, runup_throttle: float) -> RunResult:
        """One flight of the take-off script with the run-up on the brakes at ``runup_throttle``."""
        fdm_mass_kg = self.prepare(c, runup_throttle)
        fdm = self.fdm        # after prepare, which loads a fresh FDM for every run but the first
        for name in LATCHED:
            fdm[name] = -1.0
        if self.air_start is not None:
            return self._fly_from_air(c, fdm_mass_kg, *self.air_start)
        # the manual's mixture: full rich at or below 3000 ft, else leaned for maximum rpm on the
        # brakes, which then holds the brake release until the rpm has settled
        # (leaning is a full-throttle procedure: not with a run-up at part throttle)
        engine = {"mixture": 1.0, "leaned": self._leans_at(c.pressure_altitude_m)
                  and fdm["takeoff/runup-throttle"] == 1.0,
                  "runup": "full throttle on the brakes" if runup_throttle == 1.0 else
                           f"throttle {runup_throttle:g} on the brakes, full throttle at brake release"}
        if self._release_at_s is None:
            raise RuntimeError(f"{self.profile.name}: no run-up time loaded (a user's script flies its own run)")
        fdm["takeoff/release-at-sec"] = 1e9 if engine["leaned"] else self._release_at_s
        return self._record(c, fdm_mass_kg, engine, "the run")

    def _leans_at(self, pressure_altitude_m: float) -> bool:
        """The manual's mixture technique leans at this pressure altitude (pistons only: a turbine has no mixture)."""
        pistons = bool(self.xml.engines) and all(kind == "piston_engine" for kind, *_ in self.xml.engines)
        return pistons and pressure_altitude_m > self.lean_above_m

    def _record(self, c: RunConditions, fdm_mass_kg: float, engine: dict[str, Any], what: str) -> RunResult:
        """Fly the prepared FDM to the script's end, leaning where ``engine`` says so, into a ``RunResult``."""
        fdm = self.fdm
        if "leaned_gain" in self.measured:
            fdm[power_lapse.LEANED] = 1.0 if engine["leaned"] else 0.0
        lean = lean_for_max_rpm(fdm, self.rate_hz, engine, len(self.xml.engines)) if engine["leaned"] else None
        recorder = self._recorder()
        try:
            raw, nose_on, step = recorder.fly_takeoff(lean, 0 if lean else -1, self.climb_limit_s)
        except jsbsim.BaseError as exc:
            why = " ".join(str(exc).split())     # one line: JSBSim's messages end in a newline
            raise RuntimeError(f"{self.profile.name}: JSBSim failed during {what} ({why})") from None
        latched = {name: fdm[name] for name in LATCHED}
        result = to_timehistory(raw, recorder.names, nose_on, step, latched, self._flown(), c, fdm_mass_kg)
        result.engine = engine
        return result

    def _fly_from_air(self, c: RunConditions, fdm_mass_kg: float, height_m: float, v_cas_mps: float) -> RunResult:
        """One flight of the script's climb from an initial condition in the air, trimmed where JSBSim's trim can.

        Nothing of the runway's initial condition needs putting back: the session's next run loads its FDM afresh
        (``prepare``).
        """
        fdm = self.fdm
        fdm["takeoff/air-start"] = 1.0
        fdm["takeoff/ground-trim"] = 0.0
        fdm["fcs/flap-cmd-norm"] = fdm["takeoff/flap-cmd-norm"]
        fdm["ic/h-agl-ft"] = height_m / units.FT_M
        fdm["ic/vc-kts"] = v_cas_mps / units.KT_MPS
        fdm["ic/gamma-deg"] = 0.0

        def start() -> None:
            """The initial condition in the air, the engine running at a mixture it runs on there."""
            hostprops.run_ic(fdm, self.host_properties)
            fdm["takeoff/air-start-mixture"] = richest_running_mixture(fdm["atmosphere/P-psf"] * units.PSF_PA)
            fdm["fcs/mixture-cmd-norm"] = fdm["takeoff/air-start-mixture"]
            fdm["propulsion/set-running"] = -1

        with quiet_stdout():
            start()
            trimmed = True
            try:
                fdm["simulation/do_simple_trim"] = 1     # level flight at the speed; the script opens the throttle
            except jsbsim.BaseError:
                # a failed trim leaves the engine stopped and the controls where it gave up: start again
                # from the initial condition, untrimmed (the pilot's speed hold settles it below the band)
                trimmed = False
                start()
        # the manual's mixture for the altitude the climb starts at, not for the runway far below it
        engine = {"mixture": float(fdm["takeoff/air-start-mixture"]),
                  "leaned": self._leans_at(fdm["atmosphere/pressure-altitude"] * units.FT_M),
                  "runup": "none: a climb started in the air" + ("" if trimmed else " (JSBSim's trim failed: "
                                                                                    "started untrimmed)")}
        return self._record(c, fdm_mass_kg, engine, "the climb")

    def _recorder(self) -> Recorder:
        """The recorder of the loaded FDM, bound at its first run."""
        if self.recorder is None:
            self.recorder = Recorder(self.fdm, self.xml, bool(self.profile.document_aero), self.rate_hz)
        return self.recorder

    def _flown(self) -> Flown:
        return Flown(self.profile.name, self.model, tuple(self.xml.contacts), bool(self.profile.document_aero),
                     self.rate_hz, self.runway_heading_rad)

    def close(self) -> None:
        self._sandbox.cleanup()

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc_info: object) -> None:
        # ``with Session("c172m") as s:``: the sandbox of the loaded model goes however the block ends
        self.close()
