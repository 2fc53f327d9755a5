"""One loaded JSBSim aircraft that flies ``scripts/takeoff.xml`` case after case.

A ``Session`` loads the model once; each ``run`` resets it to the initial conditions,
applies the case (mass, surface, wind, runway elevation and temperature, slope,
rotation speed), steps JSBSim to the end of the script and returns the time history
in SI with the take-off events. JSBSim's units are converted here and in
``harness.sim.timehistory`` only, through ``harness.sim.units``.
"""
import copy
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

import jsbsim
import numpy as np

from analytic import atmosphere
from analytic.inputs import KEYS, check_keys
from analytic.surfaces import surface_mu
from analytic.validation import require_finite, require_non_negative, require_positive
from analytic.wind import regulatory_wind_mps
from harness.sim import units, userscript
from harness.sim.aircraft import JSBSIM_ROOT, PACKAGE_ROOT, get_profile, runway_ic_path, script_path
from harness.sim.climb import CLIMB_RUN_LIMIT_S
from harness.sim.leaning import lean_for_max_rpm, needs_leaning
from harness.sim.model import ModelParameters, read_xml
from harness.sim.probe import (
    GENERIC_PILOT,
    NO_EFFECT_DEGPS,
    PITCH_GAIN_KEYS,
    PROBE_INPUT,
    PROBE_KT,
    SETTLE_S,
    measure_cl_max,
    pitch_capacity,
    probe_senses,
    scaled_pitch_gains,
    start_height_ft,
    wheels_at_rest,
)
from harness.sim.quiet import quiet_stdout
from harness.sim.technique import TECHNIQUES, StallRatios
from harness.sim.timehistory import (
    CHANNELS,
    ENGINE_POWER,
    ENGINE_RPM,
    HELD_SPEED_MPS,
    LATCHED,
    RECORD_HZ,
    Flown,
    to_timehistory,
)

#: FGFDMExec::ResetToInitialConditions's mode bits
START_NEW_OUTPUT, DONT_EXECUTE_RUN_IC = 1, 2
#: the case keys a JSBSim run takes; the rest describe the hand methods' aircraft
RUN_KEYS = ("mass_kg", "mu", "surface", "headwind_mps", "pressure_altitude_m", "oat_c", "slope_deg", "v_lof_mps")
#: the document's v_R = v_LOF (m-file) for aircraft that do not carry one
V_ROTATE_DOCUMENT_MPS = KEYS["v_lof_mps"].default
T_LIMIT_S = 90.0       # from brake release: beyond this, "no lift-off"
#: from lift-off to the screen height, by default; a caller climbing higher sets its own
CLIMB_LIMIT_S = 90.0
#: the longest run-up on the brakes (the leaning for maximum rpm above 3000 ft included)
LEAN_RUNUP_LIMIT_S = 120.0
#: a what-if may go past the maximum take-off mass (the document's section 8 question), not far
MASS_MARGIN = 1.5
S_LIMIT_M = 3000.0


@dataclass(frozen=True)
class RunConditions:
    """A case resolved for JSBSim, SI."""

    mass_kg: float
    mu: float
    surface: str
    headwind_mps: float        # as used (after the regulatory factors, if asked)
    pressure_altitude_m: float
    oat_c: float
    slope_rad: float
    v_lof_cas_mps: float       # rotation speed v_R, = the hand methods' v_LOF (document: v_LOF ~ v_R)
    regulatory_wind: bool
    v_screen_cas_mps: float | None = None   # the manual's climb-out speed at this mass; None: the model's own

    def as_dict(self):
        return dict(self.__dict__)


def resolve_conditions(keys, model, regulatory_wind=False, technique=None):
    """Case keys -> ``RunConditions``; the model's own figures where a key is not given.

    With a ``technique`` (``harness.sim.technique.Technique``) the speeds follow the mass: the
    climb-out speed is the manual's speed at 50 ft at this mass; the rotation speed, where the model
    carries one (a calibration, flown at the model's own mass), keeps its fraction of the manual's lift-off speed,
    and where it carries none it is the manual's lift-off speed (the document's v_LOF ~ v_R).
    """
    check_keys(keys)
    foreign = sorted(set(keys) - set(RUN_KEYS))
    if foreign:
        raise ValueError(f"{', '.join(foreign)}: not a condition of a JSBSim run (the model defines it); "
                         f"a run takes {', '.join(RUN_KEYS)}")
    # the same checks, and messages, as the hand methods' inputs
    check = {"mass_kg": require_positive, "v_lof_mps": require_positive, "mu": require_non_negative}
    values = {k: float(check.get(k, require_finite)(k, keys[k])) for k in keys if k != "surface"}
    surface = keys.get("surface", "concrete" if "mu" not in keys else "custom")
    mu = values.get("mu", surface_mu(surface) if "mu" not in keys else None)
    pa = values.get("pressure_altitude_m", 0.0)
    oat = values.get("oat_c", float(atmosphere.isa_temperature_c(pa)))
    wind = values.get("headwind_mps", 0.0)
    used = float(regulatory_wind_mps(wind)) if regulatory_wind else wind
    mass = values.get("mass_kg", model.mass_kg)
    v_screen = None
    if technique is None:
        v_r = model.v_rotate_cas_mps or V_ROTATE_DOCUMENT_MPS
    else:
        v_screen = technique.screen_at(mass)
        v_r = (technique.rotation_at(mass, model.v_rotate_cas_mps, model.mass_kg) if model.v_rotate_cas_mps
               else technique.liftoff_at(mass))
    v_lof = values.get("v_lof_mps", v_r)
    if used >= v_lof:
        raise ValueError(f"headwind_mps: a headwind of {used:.2f} m/s is at or above v_LOF = {v_lof:.2f} m/s")
    if -used >= v_lof:
        raise ValueError(f"headwind_mps: a tailwind of {-used:.2f} m/s is at or beyond v_LOF = {v_lof:.2f} m/s: "
                         "the aircraft would be airborne standing still")
    mass = values.get("mass_kg", model.mass_kg)
    if mass < model.min_mass_kg:
        raise ValueError(f"mass_kg: {mass:g} kg is below the empty aircraft with a pilot "
                         f"({model.min_mass_kg:.1f} kg)")
    if model.max_mass_kg is not None and mass > MASS_MARGIN * model.max_mass_kg:
        raise ValueError(f"mass_kg: {mass:g} kg is far above the maximum take-off mass of "
                         f"{model.max_mass_kg:.1f} kg (more than {MASS_MARGIN:g} x)")
    return RunConditions(mass, mu, surface, used, pa, oat,
                         float(np.radians(values.get("slope_deg", 0.0))), v_lof, bool(regulatory_wind), v_screen)


@lru_cache(maxsize=1)
def _c172p_pitch_reference():
    """c172p's pitch capacity at its rotation and the gains its profile gives (the generic gains' origin)."""
    profile = get_profile("c172p")
    with quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(PACKAGE_ROOT))
        fdm.set_debug_level(0)
        fdm.load_model("c172p")
        fdm.disable_output()
        fdm["ic/h-agl-ft"] = 20.0
        fdm.run_ic()
    mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
    v_r_kcas = TECHNIQUES[profile.technique]().liftoff_at(mass_kg) / units.KT_MPS
    return pitch_capacity(fdm, v_r_kcas), {k: profile.script_parameters[k] for k in PITCH_GAIN_KEYS}


def next_lean_step(lean, step):
    """The step at which the leaning (``lean_for_max_rpm``'s generator) looks again after ``step``; -1 once
    it is done (the mixture set, the brakes released)."""
    try:
        return step + next(lean)
    except StopIteration:
        return -1


class Session:
    """A JSBSim FDM with one aircraft loaded on the take-off script, reused across cases.

    Parameters
    ----------
    aircraft : an aircraft name (``harness.sim.aircraft.find_aircraft``: ``aircraft_root``, the
        project's aircraft, the jsbsim package's)
    rate_hz : integration rate [Hz]; the script's is 120
    root : JSBSim root holding ``aircraft/<name>`` for the project's aircraft (default: the repo)
    aircraft_root : a folder of the user's own aircraft folders, searched first

    ``measured`` holds what the profile did not type and the session measured on the model:
    ``{key: (value, how)}`` (the wheels' start height, the senses, the scaled pitch gains).
    """

    def __init__(self, aircraft="c172_roll", rate_hz=120.0, root=None, properties=None, aircraft_root=None,
                 climb_limit_s=CLIMB_LIMIT_S, script=None):
        # a user's own take-off script (harness.sim.userscript): its aircraft, IC, events and pilot
        self.user_script = userscript.read(script) if script else None
        if self.user_script:
            if aircraft not in (None, self.user_script.aircraft):
                raise ValueError(f"--aircraft: the script {self.user_script.path} flies {self.user_script.aircraft}, "
                                 f"not {aircraft} (give no --aircraft with --script)")
            aircraft = self.user_script.aircraft
        self.profile = get_profile(aircraft, aircraft_root, root)
        self.aircraft_root = aircraft_root          # a user's folder searched first, as given (or None)
        t = self.profile.technique
        self.technique = TECHNIQUES[t]() if isinstance(t, str) else t
        if not (np.isfinite(climb_limit_s) and climb_limit_s > 0.0):
            raise ValueError(f"climb_limit_s: must be > 0 s, got {climb_limit_s}")
        self.climb_limit_s = float(climb_limit_s)
        # JSBSim properties set before every run, after the profile's (a fault to inject, in tests)
        self.properties = dict(properties or {})
        if not (np.isfinite(rate_hz) and 10.0 <= rate_hz <= 10_000.0):
            raise ValueError(f"rate_hz: must lie in [10, 10000], got {rate_hz}")
        self.rate_hz = float(rate_hz)
        root = Path(root) if root is not None else JSBSIM_ROOT
        self.root = root
        # the aircraft folder found (a user's own aircraft: engines, systems and scripts from the root)
        aircraft_dir = self.profile.aircraft_dir
        self.measured = {}
        self.runway_heading_rad = 0.0
        self.script = script_path(root) if not self.user_script else self.user_script.path
        if not self.script.is_file():
            raise ValueError(f"script file {self.script}: not found")
        self.xml = read_xml(aircraft_dir / f"{aircraft}.xml", PACKAGE_ROOT if self.profile.from_package else root)
        self._sandbox = tempfile.TemporaryDirectory(prefix=f"takeoff-{aircraft}-")
        if self.profile.from_package:
            aircraft_dir = self._without_output(aircraft_dir)
        self._load_from = (root, aircraft_dir)
        self.fdm = self._load(root, aircraft_dir)
        self._nodes = None
        self._first = True

    # -- loading -----------------------------------------------------------------
    def _load(self, root, aircraft_dir):
        with quiet_stdout():
            fdm = jsbsim.FGFDMExec(str(root))
        fdm.set_debug_level(0)
        fdm.set_aircraft_path(str(aircraft_dir.parent))
        engine_path, systems_path = root / "engine", root / "systems"
        if self.profile.from_package:
            engine_path = self.profile.aircraft_dir.parents[1] / "engine"
            systems_path = self.profile.aircraft_dir.parents[1] / "systems"
            fdm.set_engine_path(str(engine_path))
            fdm.set_systems_path(str(systems_path))
        if self.user_script:
            script = userscript.sandbox_copy(self.user_script, self._sandbox.name)
            fdm.set_output_path(str(self._sandbox.name))
            initfile = ""
        else:
            script = self._script_for_aircraft()
            initfile = "" if self.profile.initialize else str(runway_ic_path(root))
        try:
            with quiet_stdout():
                ok = fdm.load_script(str(script), 1.0 / self.rate_hz, initfile)
        except Exception as exc:  # jsbsim raises its own error types on parse failures
            raise ValueError(f"aircraft {self.profile.name}: JSBSim could not load it ({exc})") from None
        if not ok:
            raise ValueError(f"aircraft {self.profile.name}: JSBSim could not load the take-off script with it")
        if not self.user_script:
            fdm.disable_output()   # a run writes only what the harness writes (stock <output> removed above)
        if self.user_script:
            fdm["takeoff/phase"] = 0.0          # the recorder's channel; a user's script has no phases
            for name in LATCHED:
                fdm[name] = -1.0
        self._release_at_s = fdm["takeoff/release-at-sec"] if not self.user_script else None   # the run-up time
        self._pointmass0 = [fdm[p] for p in self._pointmass_props]
        self._capacity = [self._station_capacity_lbs(fdm, p) for p in self._pointmass_props]
        wheels = [c.unit for c in self.xml.contacts]
        if not self.profile.initialize and len(wheels) > 3:
            # more contacts than a tricycle or a tail-wheel gear: skids and wing tips besides the wheels
            loaded = wheels_at_rest((root, aircraft_dir.parent, engine_path, systems_path), self.profile.name, wheels)
            names = {c.unit: c.name for c in self.xml.contacts}
            self.measured["wheels"] = ([names[i] for i in loaded], f"measured: the contacts with weight on them "
                                       f"{SETTLE_S:g} s at rest on the runway (of {', '.join(names.values())})")
            self.xml = replace(self.xml, contacts=tuple(c for c in self.xml.contacts if c.unit in loaded))
            wheels = loaded
        if not self.profile.initialize and not self.user_script:
            # the runway IC: the wheels just touch at a level attitude (the CG is placed by a first run_ic)
            with quiet_stdout():
                fdm.run_ic()
            height = start_height_ft(fdm, wheels)
            self.measured["start_height_ft"] = (height, "measured: the loaded CG over the lowest wheel's contact "
                                                        "point (inertia/cg-z-in, gear/unit[i]/z-position)")
            fdm["ic/h-agl-ft"] = height
        if isinstance(self.technique, StallRatios) and not self.user_script:
            self.technique = self._stall_technique(fdm, (root, aircraft_dir.parent, engine_path, systems_path))
        self.pilot_parameters = dict(self.profile.script_parameters) if not self.user_script else {}
        self._fdm_loading = fdm
        if self.profile.pilot == "generic" and not self.user_script:
            self.pilot_parameters = self._generic_pilot(root, aircraft_dir, engine_path, systems_path, wheels)
        for name, value in self.pilot_parameters.items():
            fdm[name] = value
        pm = fdm.get_property_manager()
        for name, value in (self.profile.model_settings.items() if not self.user_script else ()):
            if not pm.hasNode(name):
                raise ValueError(f"{self.profile.profile_file}: [set] {name}: {self.profile.name} has no such property")
            fdm[name] = value
        with quiet_stdout():
            fdm.run_ic()
        self.model = replace(ModelParameters.from_fdm(fdm, self.profile.document_aero, self.xml.contacts,
                                                      self.profile.mtow_kg, empty_mass_kg=self.profile.empty_mass_kg),
                             propeller_driven=self.xml.propeller_driven)
        return fdm

    def _stall_technique(self, fdm, paths):
        """The profile's stall ratios as a technique, with the model's C_L,max measured at its take-off flaps."""
        cl_max, alpha_deg, flaps_deg = measure_cl_max(paths, self.profile.name, self.profile.flap_cmd_norm,
                                                      self.profile.model_settings)
        wing_area_m2 = fdm["metrics/Sw-sqft"] * units.SQFT_M2
        mass_kg = fdm["inertia/mass-slugs"] * units.SLUG_KG
        how = (f"C_L,max {cl_max:.3f} at alpha {alpha_deg:g} deg, flaps {flaps_deg:g} deg, measured in the air "
               "(harness.sim.probe.measure_cl_max)")
        self.measured["cl_max"] = (cl_max, "measured: " + how)
        return self.technique.technique(cl_max, wing_area_m2, flaps_deg, mass_kg, how)

    def _generic_pilot(self, root, aircraft_dir, engine_path, systems_path, wheels):
        """The script's generic pilot for this model: the file's gains, the rest measured or scaled."""
        params = dict(self.profile.script_parameters)
        missing = [k for k in ("takeoff/rudder-sense", "takeoff/steer-sense") if k not in params]
        if missing:
            senses = probe_senses((root, aircraft_dir.parent, engine_path, systems_path), self.profile.name, wheels)
            for k in missing:
                sense, rate = senses[k]
                params[k] = sense
                effect = ("no effect, so +1" if abs(rate) < NO_EFFECT_DEGPS else
                          f"so {sense:+.0f}")
                self.measured[k] = (sense, f"measured: {PROBE_INPUT:+g} of its control at {PROBE_KT[k]:g} kt on the "
                                           f"runway gives {rate:+.2f} deg/s of yaw rate, {effect}")
        if not all(k in params for k in PITCH_GAIN_KEYS):
            mass_kg = self._fdm_loading["inertia/mass-slugs"] * units.SLUG_KG
            v_r_kcas = (self.technique.liftoff_at(mass_kg) if self.technique else V_ROTATE_DOCUMENT_MPS) / units.KT_MPS
            reference, reference_gains = _c172p_pitch_reference()
            gains, ratio = scaled_pitch_gains(pitch_capacity(self._fdm_loading, v_r_kcas), reference, reference_gains)
            for k in PITCH_GAIN_KEYS:
                if k not in params:
                    params[k] = gains[k]
                    self.measured[k] = (gains[k], f"scaled: c172p's x {ratio:.3f}, Iyy / (v_R^2 S c) over c172p's "
                                                  f"(v_R {v_r_kcas:.1f} kt CAS)")
        for k, v in GENERIC_PILOT.items():
            if k not in params:
                params[k] = v
                self.measured[k] = (v, "default: the generic pilot's (c172p's gains)")
        return params

    def _without_output(self, package_dir):
        """The stock aircraft as a sandbox folder whose main file has no ``<output>`` or ``<input>`` elements.

        JSBSim opens a model's output files at load and at every reset, whatever
        ``disable_output`` says (c172x's ``JSBout172B.csv`` in the working directory). The
        folder links to the package's files; only the aircraft file is rewritten, in the
        sandbox that the session deletes when it closes.
        """
        folder = Path(self._sandbox.name) / "aircraft" / self.profile.name
        folder.mkdir(parents=True)
        for entry in package_dir.iterdir():
            if entry.name != f"{self.profile.name}.xml":
                (folder / entry.name).symlink_to(entry)
        tree = ET.parse(package_dir / f"{self.profile.name}.xml")
        # its <input> sockets (the 737 listens on a TCP and a UDP port), and its <output> files: under a
        # user's script they are kept, written into the sandbox (its events may set their properties,
        # as c1723.xml sets simulation/output/log_rate_hz)
        dropped = tree.getroot().findall("input") + ([] if self.user_script else tree.getroot().findall("output"))
        for element in dropped:
            tree.getroot().remove(element)
        if self.user_script:
            userscript.redirect_outputs(tree.getroot(), Path(self._sandbox.name) / userscript.OUTPUT_FOLDER)
        tree.write(folder / f"{self.profile.name}.xml")
        return folder

    def _script_for_aircraft(self):
        """The take-off script itself, or a sandbox copy naming another aircraft and IC."""
        try:
            tree = ET.parse(self.script)
        except ET.ParseError as exc:
            raise ValueError(f"script file {self.script}: malformed XML ({exc})") from None
        use = tree.getroot().find("use")
        use.set("aircraft", self.profile.name)
        use.set("initialize", self.profile.initialize or "runway")
        self._all_engines(tree)
        run = tree.getroot().find("run")
        if run is not None:
            # the harness's own limits end a run (no lift-off, no climb); the script's end time must
            # not come first: a run-up of minutes while leaning, the roll, then the climb
            end = float(run.get("end", "0"))
            run.set("end",
                    f"{max(end, LEAN_RUNUP_LIMIT_S + T_LIMIT_S + max(self.climb_limit_s, CLIMB_RUN_LIMIT_S)):.1f}")
        path = Path(self._sandbox.name) / self.script.name
        tree.write(path)
        return path

    #: the levers the script sets for engine 0, repeated for every other engine
    ENGINE_LEVERS = ("fcs/throttle-cmd-norm", "fcs/mixture-cmd-norm", "fcs/advance-cmd-norm")

    def _all_engines(self, tree):
        """Every engine of a twin (or more) gets the script's levers and must run before the run-up;
        turbines get their fuel cutoff off and no magnetos (each property exists only with its engine)."""
        engines = self.xml.engines
        for event in tree.getroot().iter("event"):
            sets = list(event.findall("set"))
            for element in sets:
                if element.get("name") in self.ENGINE_LEVERS:
                    at = list(event).index(element)
                    for i in range(1, len(engines)):
                        twin = copy.deepcopy(element)      # with its <function>, if it has one
                        twin.set("name", f"{element.get('name')}[{i}]")
                        event.insert(at + i, twin)
            condition = event.find("condition")
            if condition is not None and "propulsion/engine/set-running" in (condition.text or ""):
                condition.text += "".join(f"  propulsion/engine[{i}]/set-running eq 1\n"
                                          for i in range(1, len(engines)))
            if event.get("name") == "Set-up" and any(kind.startswith("turb") for kind, *_ in engines):
                cutoff = ET.SubElement(event, "set", {"name": "propulsion/cutoff_cmd", "value": "0"})
                cutoff.tail = "\n"
            if engines and not any(kind == "piston_engine" for kind, *_ in engines):
                # magnetos exist only where a piston engine has them
                for element in event.findall("set"):
                    if element.get("name") == "propulsion/magneto_cmd":
                        event.remove(element)

    @property
    def _pointmass_props(self):
        """The mass stations a change of mass goes to: the profile's point masses, then its fuel tanks."""
        return ([f"inertia/pointmass-weight-lbs[{i}]" for i in self.profile.mass_pointmasses]
                + [f"propulsion/tank[{i}]/contents-lbs" for i in self.profile.mass_tanks])

    @property
    def heaviest_mass_kg(self):
        """The most the profile's mass stations let this model weigh [kg] (inf with a point mass among them)."""
        room_lb = sum(c - w for c, w in zip(self._capacity, self._pointmass0))
        return self.model.mass_kg + room_lb * units.LB_KG

    @staticmethod
    def _station_capacity_lbs(fdm, prop):
        """A tank holds at most its capacity (contents over its fraction full); a point mass has no limit."""
        if not prop.startswith("propulsion/tank["):
            return np.inf
        tank = prop.rsplit("/", 1)[0]
        full = fdm[f"{tank}/pct-full"] / 100.0
        return fdm[prop] / full if full > 0.0 else np.inf

    def _pointmass_weights_lbs(self, mass_kg):
        """Weights of the profile's mass stations (point masses, tanks) that give ``mass_kg`` [lb]."""
        change = (mass_kg - self.model.mass_kg) / units.LB_KG
        stations = self._pointmass_props
        if not stations and abs(change) > 0.01:
            raise ValueError(f"mass_kg: {self.profile.name}'s profile names no point masses or tanks to take a change "
                             f"of mass (it flies at its loaded {self.model.mass_kg:.1f} kg); give [aircraft] "
                             f"mass_pointmasses or mass_tanks in "
                             f"{self.profile.profile_file or 'a profile (takeoff.toml beside the aircraft)'}")
        if not stations:
            return []
        weights = list(self._pointmass0)
        if change < 0.0 and self.profile.signed_ballast:
            weights[0] += change
            return weights
        if change >= 0.0:
            for i, prop in enumerate(stations):
                add = min(self._capacity[i] - weights[i], change)
                weights[i] += add
                change -= add
            if change > 0.01:   # [lb]: a mass given to the gram may round past the last station's capacity
                raise ValueError(f"mass_kg: {mass_kg:.1f} kg is above what {self.profile.name} holds with its "
                                 f"mass stations full ({', '.join(stations)})")
            return weights
        for i, w in enumerate(weights):
            take = min(w, -change)
            weights[i] -= take
            change += take
        if change < -1e-9:
            raise ValueError(f"mass_kg: {mass_kg:.1f} kg is below what {self.profile.name} weighs "
                             f"with point masses {self.profile.mass_pointmasses} empty")
        return weights

    # -- one case ----------------------------------------------------------------
    def conditions(self, keys, regulatory_wind=False):
        # a user's script flies its own speeds: the profile's technique is not its (nor measured for it)
        technique = None if self.user_script else self.technique
        return resolve_conditions(keys, self.model, regulatory_wind, technique)

    def _apply_mass_and_friction(self, c):
        """The case's mass through the profile's mass stations and its mu through the friction factor."""
        fdm = self.fdm
        for prop, weight in zip(self._pointmass_props, self._pointmass_weights_lbs(c.mass_kg)):
            fdm[prop] = weight
        if self.model.mu == 0.0 and c.mu != 0.0:
            raise ValueError("mu: the model's wheels have no rolling friction to scale")
        fdm["ground/rolling_friction-factor"] = c.mu / self.model.mu if self.model.mu else 1.0

    def _apply(self, c):
        fdm = self.fdm
        self._apply_mass_and_friction(c)
        fdm["takeoff/headwind-fps"] = c.headwind_mps / units.FPS_MPS
        fdm["takeoff/vr-kcas"] = c.v_lof_cas_mps / units.KT_MPS
        if c.v_screen_cas_mps is not None:
            # the project's pilot (systems/takeoff_pilot.xml) and the script's generic one
            fdm["ap/pilot/vcas-cmd-kts"] = c.v_screen_cas_mps / units.KT_MPS
            fdm["takeoff/vclimb-kcas"] = c.v_screen_cas_mps / units.KT_MPS
        fdm["takeoff/flap-cmd-norm"] = self.profile.flap_cmd_norm
        slope_lbf = c.mass_kg * atmosphere.G0_MPS2 * np.sin(c.slope_rad) / units.LBF_N
        if fdm.get_property_manager().hasNode("external_reactions/slope/weight-component-lbs"):
            fdm["external_reactions/slope/weight-component-lbs"] = slope_lbf
        elif c.slope_rad != 0.0:
            raise ValueError(f"slope_deg: {self.profile.name} has no slope force (external_reactions/slope); "
                             "only c172_roll models a runway slope")

    def _set_atmosphere(self, c):
        """Put the runway at pressure altitude ``pressure_altitude_m`` with air at ``oat_c``.

        JSBSim's atmosphere takes a geometric elevation and a temperature offset delta-T
        [degR] of its whole standard profile. On a non-standard day the geometric height of
        a pressure altitude differs (a warm column is taller: 1500 m PA at ISA+20 K lies
        about 100 m higher), and the temperature there is not T_ISA(PA) + delta-T. So the
        elevation and offset are iterated on JSBSim's own readings at the CG
        (``atmosphere/pressure-altitude``, ``atmosphere/T-R``) until both match.
        """
        fdm = self.fdm
        elevation_m = c.pressure_altitude_m
        delta_k = c.oat_c - float(atmosphere.isa_temperature_c(c.pressure_altitude_m))
        for _ in range(12):
            fdm["ic/terrain-elevation-ft"] = elevation_m / units.FT_M
            fdm["atmosphere/delta-T"] = units.kelvin_delta_to_rankine(delta_k)
            try:
                with quiet_stdout():
                    fdm.run_ic()
            except jsbsim.BaseError as exc:
                raise RuntimeError(f"{self.profile.name}: JSBSim refused the initial conditions ({exc})") from None
            h_cg_m = fdm["position/h-agl-ft"] * units.FT_M
            pa_error_m = c.pressure_altitude_m + h_cg_m - fdm["atmosphere/pressure-altitude"] * units.FT_M
            oat_error_k = c.oat_c + atmosphere.ZERO_CELSIUS_K - fdm["atmosphere/T-R"] * units.RANKINE_K
            if abs(pa_error_m) < 1e-3 and abs(oat_error_k) < 1e-4:
                return
            elevation_m += pa_error_m
            delta_k += oat_error_k
        raise RuntimeError(f"pressure_altitude_m/oat_c: JSBSim's atmosphere did not settle at "
                           f"{c.pressure_altitude_m:g} m, {c.oat_c:g} C")

    def _check_applied(self, c):
        """Read back what run_ic may have reset: no condition is silently ignored."""
        fdm = self.fdm
        mass = fdm["inertia/mass-slugs"] * units.SLUG_KG
        if abs(mass - c.mass_kg) > 1e-6 * c.mass_kg:
            raise RuntimeError(f"mass_kg: JSBSim flies {mass:.3f} kg, the case asks {c.mass_kg:.3f} kg")
        oat_c = fdm["atmosphere/T-R"] * units.RANKINE_K - atmosphere.ZERO_CELSIUS_K
        if abs(oat_c - c.oat_c) > 1e-3:
            raise RuntimeError(f"oat_c: JSBSim's air is at {oat_c:.3f} C, the case asks {c.oat_c:g} C")
        return mass

    def run(self, keys=None, regulatory_wind=False, conditions=None):
        """Fly one case; returns a ``RunResult`` (``harness.sim.timehistory``).

        The first run of a session flies the freshly loaded model and is reproducible bit
        for bit. Later runs reset JSBSim to the initial conditions, which is not bit-exact:
        the gear contact keeps a trace (~1e-8 ft) of the previous case, so event times and
        distances agree with a fresh load to about 1e-8 relative, not to the last bit.

        The run ends with the script, or T_LIMIT_S / S_LIMIT_M after brake release without a
        lift-off (then ``result.status`` is "no lift-off"), or ``climb_limit_s`` after lift-off
        without the screen height.
        """
        if self.user_script:
            return self._run_user_script(keys or {}, regulatory_wind)
        c = conditions or self.conditions(keys or {}, regulatory_wind)
        given = self.profile.runup_throttle
        result = self._run_takeoff(c, 1.0 if given is None else given)
        speed = result.checks.get("speed_at_brake_release_mps", 0.0)
        held = not np.isfinite(speed) or speed <= HELD_SPEED_MPS     # no speed recorded: nothing to retry for
        if given is None and not held:
            # what a pilot does when the brakes will not hold full power (a jet, a turboprop): run up
            # at idle and open the throttle at brake release; the spool-up is then part of the roll
            first_steps = result.n_steps
            result = self._run_takeoff(c, 0.0)
            result.n_steps += first_steps      # what the case cost JSBSim: both flights
            result.engine["runup"] = (f"idle on the brakes, full throttle at brake release: at full power the "
                                      f"brakes did not hold it ({speed:.1f} m/s at release)")
        return result

    def _run_takeoff(self, c, runup_throttle):
        """One flight of the take-off script with the run-up on the brakes at ``runup_throttle``."""
        fdm = self.fdm
        if not self._first:
            fdm.reset_to_initial_conditions(0)
            fdm["simulation/terminate"] = 0   # the script's end sets it; a reset does not clear it
            for name, value in self.pilot_parameters.items():
                fdm[name] = value
            for name, value in self.profile.model_settings.items():
                fdm[name] = value
        self._first = False
        self._apply(c)
        fdm["takeoff/runup-throttle"] = runup_throttle
        for name, value in self.properties.items():   # after the case: a test's own settings win
            fdm[name] = value
        self._set_atmosphere(c)   # ends with run_ic
        fdm_mass_kg = self._check_applied(c)
        if self._nodes is None:
            self._bind()
        for name in LATCHED:
            fdm[name] = -1.0
        # the manual's mixture: full rich at or below 3000 ft, else leaned for maximum rpm on the
        # brakes, which then holds the brake release until the rpm has settled
        # (pistons only: a turbine has no mixture)
        pistons = bool(self.xml.engines) and all(kind == "piston_engine" for kind, *_ in self.xml.engines)
        # (leaning is a full-throttle procedure: not with a run-up at part throttle)
        engine = {"mixture": 1.0, "leaned": pistons and needs_leaning(c.pressure_altitude_m)
                  and fdm["takeoff/runup-throttle"] == 1.0,
                  "runup": "full throttle on the brakes" if runup_throttle == 1.0 else
                           f"throttle {runup_throttle:g} on the brakes, full throttle at brake release"}
        lean = lean_for_max_rpm(fdm, self.rate_hz, engine, len(self.xml.engines)) if engine["leaned"] else None
        fdm["takeoff/release-at-sec"] = 1e9 if lean else self._release_at_s
        lean_at = 0 if lean else -1
        full_rows, nose_on = [], []
        try:
            step = self._fly(c, lean, lean_at, full_rows, nose_on)
        except jsbsim.BaseError as exc:
            raise RuntimeError(f"{self.profile.name}: JSBSim failed during the run ({exc})") from None
        latched = {name: fdm[name] for name in LATCHED}
        # the records laid end to end (a flat list converts several times faster than a list of rows)
        raw = np.array(full_rows, dtype=float).reshape(-1, len(self._names))
        result = to_timehistory(raw, self._names, np.array(nose_on), step, latched, self._flown(), c, fdm_mass_kg)
        result.engine = engine
        return result

    def _run_user_script(self, keys, regulatory_wind):
        """A user's script flown as written: the keys it does not decide applied, the events found here."""
        userscript.refuse(keys, self.user_script)
        fdm = self.fdm
        if not self._first:
            # a fresh FDM per run: each run starts from the script's load, as the first did, and
            # writes its own output files
            self.fdm = fdm = self._load(*self._load_from)
            self._nodes = None
        self._first = False
        # start new output files (the load's first record is dropped) and reset the models, without the
        # run_ic: a reset re-initialises the atmosphere's temperature bias and the tanks, so the case is
        # applied after it and the one run_ic below sees it; a second run_ic on open output files would
        # make JSBSim disable them
        userscript.clear_outputs(self._sandbox.name)
        with quiet_stdout():
            fdm.reset_to_initial_conditions(START_NEW_OUTPUT | DONT_EXECUTE_RUN_IC)
        c = self.conditions(keys, regulatory_wind)
        self._apply_mass_and_friction(c)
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
        if self._nodes is None:
            self._bind()
        rows, nose_on = [], []
        try:
            step, latched, end_s = self._fly_user_script(rows, nose_on)
        except jsbsim.BaseError as exc:
            raise RuntimeError(f"{self.profile.name}: JSBSim failed during the script ({exc})") from None
        v_lof = latched.pop("vcas at lift-off")
        airborne_start = latched.pop("airborne start", None)
        if latched["takeoff/liftoff-time-sec"] < 0.0:
            # never airborne: the highest airspeed it reached stands in (the run is not a take-off)
            v_lof = float(np.nanmax(np.array(rows)[:, self._names.index("velocities/vc-kts")])) * units.KT_MPS
        c = replace(c, v_lof_cas_mps=float(v_lof), v_screen_cas_mps=None)
        result = to_timehistory(np.array(rows), self._names, np.array(nose_on), step, latched, self._flown(), c,
                                mass_kg)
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

    def _fly_user_script(self, rows, nose_on):
        """Step the user's script to its end; the events it does not latch, latched here per step."""
        fdm = self.fdm
        full_get, nose_get = self._full_getters, self._nose_getter
        every = max(1, int(round(self.rate_hz / RECORD_HZ)))
        pm = fdm.get_property_manager()
        wow = pm.get_node("gear/wow").get_double_value
        vg = pm.get_node("velocities/vg-fps").get_double_value
        t_node = pm.get_node("simulation/sim-time-sec").get_double_value
        north = pm.get_node("position/from-start-neu-n-ft").get_double_value
        east = pm.get_node("position/from-start-neu-e-ft").get_double_value
        cos_h, sin_h = np.cos(self.runway_heading_rad), np.sin(self.runway_heading_rad)

        def n_node():           # along the runway, the script's initial heading
            return north() * cos_h + east() * sin_h
        vc = pm.get_node("velocities/vc-kts").get_double_value
        latched = {name: -1.0 for name in LATCHED}
        latched["takeoff/release-n-ft"] = latched["takeoff/liftoff-n-ft"] = latched["takeoff/rotation-n-ft"] = 0.0
        latched["vcas at lift-off"] = np.nan
        still = (t_node(), n_node())
        rolling, airborne, step, nose_down = False, False, 0, True
        rolling_fps, still_fps = userscript.ROLLING_MPS / units.FPS_MPS, userscript.STILL_MPS / units.FPS_MPS
        h_agl = pm.get_node("position/h-agl-ft").get_double_value
        first = True
        while fdm.run():
            if first:
                first = False
                if wow() < 0.5 and h_agl() * units.FT_M > userscript.AIRBORNE_START_M:
                    latched["airborne start"] = (h_agl() * units.FT_M, vc())
                    rows.append([g() for g in full_get])
                    nose_on.append(False)
                    break
            if nose_down:
                on = nose_get() > 0.5
                nose_on.append(on)
                nose_down = on or not rolling
            if not rolling:
                speed = vg()
                if speed <= still_fps:
                    still = (t_node(), n_node())
                elif speed > rolling_fps:
                    rolling = True
                    latched["takeoff/release-time-sec"], latched["takeoff/release-n-ft"] = still
            elif wow() < 0.5 and not airborne:
                airborne = True
                latched["takeoff/liftoff-time-sec"], latched["takeoff/liftoff-n-ft"] = t_node(), n_node()
                latched["vcas at lift-off"] = vc() * units.KT_MPS
                if latched["takeoff/first-liftoff-time-sec"] < 0.0:
                    latched["takeoff/first-liftoff-time-sec"] = t_node()
            elif wow() > 0.5 and airborne:
                airborne = False
                latched["takeoff/touch-time-sec"] = t_node()
            if step % every == 0:
                rows.append([g() for g in full_get])
            step += 1
        return step, latched, t_node()

    def _fly(self, c, lean, lean_at, full_rows, nose_on):
        """The hot loop; returns the number of steps flown."""
        fdm = self.fdm
        full_get, nose_get = self._full_getters, self._nose_getter
        every = max(1, int(round(self.rate_hz / RECORD_HZ)))
        record, nose_append = full_rows.extend, nose_on.append
        phase_i, n_i = CHANNELS.index("takeoff/phase"), CHANNELS.index("position/from-start-neu-n-ft")
        s_limit_ft = S_LIMIT_M / units.FT_M
        steps_limit = int(T_LIMIT_S * self.rate_hz)
        climb_steps = int(self.climb_limit_s * self.rate_hz)
        run = fdm.run
        step, nose_down, release_step, liftoff_step = 0, True, None, None
        # the hot loop (issue 3: the harness may cost at most 25 % over bare stepping): the full
        # record every `every` steps; every step only the nose wheel until it leaves the ground.
        # The other events are latched by the script at their exact step (LATCHED).
        while run():
            if step == lean_at:
                lean_at = next_lean_step(lean, step)
            if nose_down:
                # until the nose leaves the ground after brake release: it may hop while the
                # aircraft settles onto its gear from a start with the lowest wheel just touching
                on = nose_get() > 0.5
                nose_append(on)
                nose_down = on or release_step is None
            if step % every == 0:
                row = [g() for g in full_get]
                record(row)
                if release_step is None:
                    if row[phase_i] >= 2:
                        release_step, n_released = step, row[n_i]
                elif liftoff_step is None:
                    if row[phase_i] >= 4:
                        liftoff_step = step
                    elif step - release_step > steps_limit or row[n_i] - n_released > s_limit_ft:
                        break
                elif step - liftoff_step > climb_steps:
                    break
            step += 1
        return step

    def _bind(self):
        pm = self.fdm.get_property_manager()
        names = CHANNELS + [f"gear/unit[{w.unit}]/WOW" for w in self.xml.contacts]
        if self.profile.document_aero:
            names = names + ["aero/polar/alpha-wing-deg", "aero/h_b-mac-ft", "aero/polar/phi-ground"]
        # every engine's thrust; the rpm and power of engine 0 (a turbine: N1 [%], no shaft power)
        names += [f"propulsion/engine[{i}]/thrust-lbs" for i in range(max(len(self.xml.engines), 1))]
        engine_channels = {ENGINE_RPM: ("propulsion/engine/engine-rpm", "propulsion/engine/n1"),
                           ENGINE_POWER: ("propulsion/engine/power-hp",)}
        nose = f"gear/unit[{self.xml.contacts[self.xml.nose_index].unit}]/WOW"
        self._nodes = [pm.get_node(n) for n in names]
        self._full_getters = [node.get_double_value for node in self._nodes]
        for channel, candidates in engine_channels.items():
            node = next((pm.get_node(c) for c in candidates if pm.hasNode(c)), None)
            self._full_getters.append(node.get_double_value if node is not None else (lambda: float("nan")))
            names.append(channel)
        self._names = names
        self._nose_getter = pm.get_node(nose).get_double_value

    def _flown(self):
        return Flown(self.profile.name, self.model, tuple(self.xml.contacts), bool(self.profile.document_aero),
                     self.rate_hz, self.runway_heading_rad)

    def close(self):
        self._sandbox.cleanup()

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        # ``with Session("c172m") as s:``: the sandbox of the loaded model goes however the block ends
        self.close()
