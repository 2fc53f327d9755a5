"""The aircraft the harness can fly, and how each is set up for the take-off script.

``c172_roll`` is the project's own model (``aircraft/c172_roll``, repo root = JSBSim
root). ``c172p`` and ``c172x`` are the jsbsim package's stock models, loaded from the
installed package (never copied) as independent second opinions. All fly
``scripts/takeoff.xml``.

What a profile holds is only what the model files cannot say: which point mass takes
a change of take-off mass, where the wheels touch at the start, and the gains of the
script's pitch pilot for aircraft without pilot aids of their own. Everything physical
(mass, S, b, mu, aerodynamics) is read from the loaded model (``harness.sim.model.aircraft_xml``).
"""
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from harness.sim import units
from harness.sim.model.airframe import runway_refusal, wheel_points
from harness.sim.model.calibration import Calibration
from harness.sim.model.profiles import PROFILE_NAME, ProfileError, read_profile
from harness.sim.model.technique import TECHNIQUES, StallRatios, Technique, document_stall_ratios, kias_to_kcas
from harness.sim.paths import JSBSIM_ROOT, package_root

REPO_ROOT = JSBSIM_ROOT       # in a checkout the two are one (the repo root is the JSBSim root)
#: the one default aircraft of every command and of the public API: the calibrated 172M
DEFAULT_AIRCRAFT = "c172m"


PACKAGE_ROOT = package_root()


def script_path(root: str | Path | None = None) -> Path:
    """The take-off script of a JSBSim root."""
    return Path(root or JSBSIM_ROOT) / "scripts" / "takeoff.xml"


def runway_ic_path(root: str | Path | None = None) -> Path:
    """The initial condition for aircraft that bring none of their own."""
    return Path(root or JSBSIM_ROOT) / "scripts" / "runway.xml"


@dataclass(frozen=True)
class AircraftProfile:
    """How the harness flies one JSBSim aircraft: its profile file, resolved (``harness.sim.model.profiles``).

    Parameters
    ----------
    name : JSBSim aircraft name (its folder and main file)
    aircraft_dir : the folder the model is loaded from
    from_package : True for the jsbsim package's stock aircraft
    profile_file : the TOML the profile came from, or None (defaults)
    initialize : initial-condition file name in the aircraft folder, or None for
        ``scripts/runway.xml`` with the wheels' start height measured
    mass_pointmasses : indices of the point masses that absorb a change of take-off mass:
        an increase goes to the first, a decrease empties them in this order
    signed_ballast : the first of them is a ballast at the CG that may go negative, so
        that any mass change leaves the CG where it is
    mass_tanks : fuel tanks that take a change of mass after the point masses, up to their capacity
    model_settings : JSBSim properties of the model set before every run (the profile's ``[set]``)
    pilot : "own" (the model's FCS flies the script's phases) or "generic" (the script's pilot)
    wing : "high" or "low" (the profile's word: the model files do not say it), or None
    script_parameters : ``takeoff/*`` properties of the script's generic pilot from the file
    technique : the flight manual's take-off technique the pilot flies: a name of
        ``harness.sim.model.technique.TECHNIQUES`` (flaps, lift-off and 50 ft speeds by weight), a
        ``Technique`` from the profile's own speeds, or None
    flap_cmd_norm : the take-off flaps as the model's ``fcs/flap-cmd-norm`` (0 for flaps up)
    document_aero : True if the model's roll aerodynamics are the document's form (its files
        set ``aero/polar/cd0``: C_L = C_L0 + C_L,alpha alpha, Eqs. 9-10 drag)
    sources : where each value came from: the file, "default", or what the model files say
    runup_throttle : the throttle on the brakes before brake release (full at release), or None:
        full, and where the brakes do not hold the aircraft at full power, idle (the run says so)
    base : the JSBSim aircraft a calibrated folder flies (its ``[aircraft] base``), or None: the folder's own
        ``NAME.xml``; ``aircraft_dir`` and ``model_file`` are then the base's
    calibration : the constants applied on top of the base (``harness.sim.model.calibration``), or None
    temperature_correction : "lycoming": the project's correction of the engine's power for temperature added
        to a base model that lacks it (``xmlprep.add_system``), or None
    """

    name: str
    aircraft_dir: Path
    from_package: bool
    profile_file: Path | None
    initialize: str | None
    mass_pointmasses: tuple[int, ...]
    signed_ballast: bool
    mass_tanks: tuple[int, ...]
    model_settings: dict[str, float]
    pilot: str
    wing: str | None
    script_parameters: dict[str, float]
    document_aero: bool
    mtow_kg: float | None
    empty_mass_kg: float | None
    technique: str | Technique | StallRatios | None
    flap_cmd_norm: float
    sources: dict[str, str | None] = field(default_factory=dict)
    runup_throttle: float | None = None
    base: str | None = None
    calibration: Calibration | None = None
    temperature_correction: str | None = None

    @property
    def model_file(self) -> Path:
        """The JSBSim aircraft file the session loads (the base's for a calibrated folder)."""
        return self.aircraft_dir / f"{self.base or self.name}.xml"


def aircraft_folders(aircraft_root: str | Path | None = None, root: str | Path | None = None) -> list[Path]:
    """The folders searched for an aircraft, in order: ``--aircraft-root``, the project's, the package's."""
    if aircraft_root is not None and not Path(aircraft_root).is_dir():
        raise ValueError(f"--aircraft-root: {aircraft_root} is not a folder (expected NAME/NAME.xml in it)")
    out = [Path(aircraft_root)] if aircraft_root is not None else []
    return [*out, Path(root or JSBSIM_ROOT) / "aircraft", PACKAGE_ROOT / "aircraft"]


def _could_take_off(main_file: Path) -> bool:
    """A cheap look at an aircraft file: it names an engine and landing gear (``_check_folder`` is the real test)."""
    try:
        text = main_file.read_text(errors="replace")
    except OSError:
        return False
    return "<ground_reactions" in text and ("<engine" in text or "<propulsion file" in text)


def known_aircraft(aircraft_root: str | Path | None = None, root: str | Path | None = None) -> list[str]:
    """Names of every aircraft found (a folder ``NAME/NAME.xml`` naming an engine and gear), first folder
    first, each once (the package's ball, mk82 or weather balloon are not aircraft that take off)."""
    seen: dict[str, Path] = {}
    for folder in aircraft_folders(aircraft_root, root):
        if folder.is_dir():
            for d in sorted(folder.iterdir(), key=lambda p: p.name.lower()):
                if ((d / f"{d.name}.xml").is_file() and _could_take_off(d / f"{d.name}.xml")) or _calibrated(d):
                    seen.setdefault(d.name, d)
    return list(seen)


#: an aircraft's name: a folder's name, not a path (JSBSim loads NAME/NAME.xml)
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]*")


def check_name(name: object, field: str = "--aircraft") -> str:
    """``name`` as an aircraft's name, or ValueError naming ``field``: one folder name, no path."""
    if not isinstance(name, str) or not NAME_PATTERN.fullmatch(name):
        raise ValueError(f"{field}: {name!r} is not an aircraft name (a folder's name: letters, digits and _ . + -, "
                         "no path)")
    return name


def find_aircraft(name: str, aircraft_root: str | Path | None = None, root: str | Path | None = None,
                  field: str = "--aircraft") -> Path:
    """The folder of aircraft ``name``: the first of ``aircraft_folders`` that holds ``name/name.xml``;
    ValueError naming ``field`` (the option that gave the name) where there is none."""
    check_name(name, field)
    for folder in aircraft_folders(aircraft_root, root):
        if (folder / name / f"{name}.xml").is_file() or _calibrated(folder / name):
            return folder / name
    if aircraft_root is not None and (Path(aircraft_root) / name).is_dir():
        raise ValueError(f"--aircraft-root: {Path(aircraft_root) / name} has no {name}.xml")
    raise ValueError(f"{field}: unknown aircraft {name!r}; found: {', '.join(known_aircraft(aircraft_root, root))}")


def profile_file(name: str, aircraft_dir: Path, root: str | Path | None = None) -> Path | None:
    """The profile of an aircraft: beside it (``takeoff.toml``), else the project's ``profiles/NAME.toml``."""
    beside = aircraft_dir / PROFILE_NAME
    if beside.is_file():
        return beside
    project = Path(root or JSBSIM_ROOT) / "profiles" / f"{name}.toml"
    return project if project.is_file() else None


def _calibrated(folder: Path) -> bool:
    """A project folder that flies another model with a calibration on top: a profile and no XML of its own."""
    return (folder / PROFILE_NAME).is_file() and not (folder / f"{folder.name}.xml").exists()


def _document_aero(aircraft_dir: Path, name: str) -> bool:
    # the document's form sets its polar's numbers as properties in the aircraft's own file
    try:
        return "aero/polar/cd0" in (aircraft_dir / f"{name}.xml").read_text(errors="replace")
    except OSError:
        return False


def _check_folder(aircraft_dir: Path, name: str) -> None:
    """An aircraft folder must hold what a take-off needs: an engine and landing gear."""
    try:
        root = ET.parse(aircraft_dir / f"{name}.xml").getroot()
    except ET.ParseError as exc:
        raise ValueError(f"aircraft file {aircraft_dir / (name + '.xml')}: malformed XML ({exc})") from None
    if root.tag != "fdm_config":
        raise ValueError(f"aircraft file {aircraft_dir / (name + '.xml')}: not a JSBSim aircraft (<{root.tag}>, "
                         "expected <fdm_config>)")
    missing = [what for what, tag in (("no engine (no <propulsion>)", "propulsion"),
                                      ("no landing gear (no <ground_reactions>)", "ground_reactions"))
               if root.find(tag) is None]
    propulsion = root.find("propulsion")
    if (not missing and propulsion is not None and propulsion.get("file") is None
            and root.find("propulsion/engine") is None):
        missing.append("no engine (its <propulsion> has no <engine>)")
    if missing:
        # wheels and a wing but no engine: a glider (a ball, a bomb or a balloon has no gear to roll on)
        glider = (len(missing) == 1 and missing[0].startswith("no engine") and root.find("buoyant_forces") is None
                  and len(wheel_points(root.find("ground_reactions"))) >= 2)
        why = ("a glider (launched by a winch or a tow), it cannot take off from a runway under its own power"
               if glider else "it cannot take off")
        raise ValueError(f"aircraft {name} ({aircraft_dir}) has {' and '.join(missing)}: {why}")


def _check_kind(aircraft_dir: Path, name: str, jsbsim_root: Path) -> None:
    """A flying machine that does not take off by a ground roll (``harness.sim.model.airframe``) is refused here."""
    reason = runway_refusal(aircraft_dir / f"{name}.xml", jsbsim_root)
    if reason:
        raise ValueError(f"aircraft {name} {reason}")


def _declared_technique(t: dict[str, Any], a: dict[str, Any], path: Path | None, sources: dict[str, str | None],
                        src: str | None) -> str | Technique | StallRatios | None:
    """The technique a profile declares in its [technique] table: a manual's name, the file's own speeds
    (``_file_technique``) or stall ratios (``_stall_ratios``), the last given winning; None where it declares
    none. ``sources["manual"]`` says where it came from."""
    technique: str | Technique | StallRatios | None = t.get("manual")
    sources["manual"] = src if "manual" in t else "default"
    if technique is not None and technique not in TECHNIQUES:
        raise ProfileError(f"{path}: [technique] manual: unknown technique {technique!r}; "
                           f"known: {', '.join(TECHNIQUES)}")
    # (a [technique] table comes from a profile file: without one, ``t`` is empty)
    if "liftoff" in t and path is not None:
        technique = _file_technique(t, a, path)
        sources["manual"] = src
    if "stall_ratios" in t and path is not None:
        technique = _stall_ratios(t, path)
        sources["manual"] = src
    return technique


def _file_technique(t: dict[str, Any], a: dict[str, Any], path: Path) -> Technique:
    """The file's own speeds: one weight, the stall speed's sqrt(W) beyond it (``analytic.technique``); KIAS
    through the manual's airspeed calibration where ``reference/`` has it."""
    kias = t.get("liftoff:unit") == "kias" or t.get("at_50ft:unit") == "kias"
    at = t["at_mass"] if "at_mass" in t else a["mtow"]     # read_profile refuses a file with neither
    flaps_deg = float(t.get("flaps_deg", 0.0))
    manual = t.get("airspeed_calibration")

    def by_weight(v: float | tuple[float, ...], key: str) -> tuple[float, ...]:
        values = tuple(v) if isinstance(v, tuple) else (float(v),)
        if manual is None or t.get(f"{key}:unit") != "kias":
            return values
        try:
            kcas = np.atleast_1d(kias_to_kcas(np.array(values) / units.KT_MPS, manual, flaps_deg))
        except ValueError as exc:
            raise ProfileError(f"{path}: [technique] {key}_kias: {exc}") from None
        return tuple(float(k) * units.KT_MPS for k in kcas)
    how = (f"; KIAS through the {manual} manual's airspeed calibration, flaps {flaps_deg:g} deg "
           "(reference/airspeed_calibration.csv))" if manual else
           "; KIAS taken as KCAS: no airspeed calibration of this manual in reference/)")
    # the manual of the airspeed calibration names the technique, as "172M" does c172m's (Technique.manual)
    return Technique(manual or "file", flaps_deg, by_weight(at, "at_mass"), by_weight(t["liftoff"], "liftoff"),
                     by_weight(t["at_50ft"], "at_50ft"),
                     f"{t.get('source', 'the profile')} ({path.name}" + (how if kias else ")"))


def _stall_ratios(t: dict[str, Any], path: Path) -> StallRatios:
    """The profile's multiples of the stall speed: its own pair, or the document's ("document")."""
    ratios = t["stall_ratios"]
    if ratios == "document":
        liftoff, screen, how = document_stall_ratios()
    else:
        (liftoff, screen), how = ratios, f"{t.get('source', 'the profile')} ({path.name})"
    return StallRatios(liftoff, screen, how)


def get_profile(name: str, aircraft_root: str | Path | None = None, root: str | Path | None = None) -> AircraftProfile:
    """The resolved profile of aircraft ``name`` (ValueError naming what is wrong)."""
    folder = find_aircraft(name, aircraft_root, root)
    path = profile_file(name, folder, root)
    data = read_profile(path) if path else {"aircraft": {}, "technique": {}, "pilot": {}, "set": {}, "calibration": {}}
    src = f"file {path}" if path else None
    a, t, p = data["aircraft"], data["technique"], data["pilot"]
    base, calibration = _base_and_calibration(name, folder, path, data, aircraft_root, root)
    aircraft_dir = find_aircraft(base, aircraft_root, root) if base else folder
    _check_folder(aircraft_dir, base or name)
    from_package = aircraft_dir.resolve().is_relative_to(PACKAGE_ROOT.resolve())
    _check_kind(aircraft_dir, base or name, PACKAGE_ROOT if from_package else Path(root or JSBSIM_ROOT))
    sources: dict[str, str | None] = {}

    def take(table: dict[str, Any], key: str, default: Any, what_default: str = "default") -> Any:
        if key in table:
            sources[key] = src
            return table[key]
        sources[key] = what_default
        return default

    pilot = take(a, "pilot", "generic", "default: the take-off script's generic pilot")
    technique = _declared_technique(t, a, path, sources, src)
    document_aero = _document_aero(aircraft_dir, base or name)
    if technique is None and not document_aero:
        # no manual's speeds: the document's multiples of the model's own stall speed, not the document's
        # C172 v_R (55.6 kt would rotate a 747 at a fifth of its lift-off speed); a document-form model
        # carries its own v_R (ap/pilot/vr-kcas)
        liftoff, screen, how = document_stall_ratios()
        technique = StallRatios(liftoff, screen, how, default=True)
        sources["manual"] = "default: " + how
    params = {f"takeoff/{k.replace('_', '-')}": v for k, v in p.items()}
    for k in p:
        sources[f"takeoff/{k.replace('_', '-')}"] = src
    for k in data["set"]:
        sources[k] = src
    sources["document_aero"] = (f"model files ({base or name}.xml {'sets' if document_aero else 'does not set'} "
                                "aero/polar/cd0)")
    if calibration is not None:
        sources["calibration"] = f"file {calibration.record}"
    return AircraftProfile(
        name=name, aircraft_dir=aircraft_dir, from_package=from_package, profile_file=path,
        initialize=take(a, "initialize", None, "default: scripts/runway.xml, wheels' height measured"),
        mass_pointmasses=take(a, "mass_pointmasses", ()), signed_ballast=take(a, "signed_ballast", False),
        mass_tanks=take(a, "mass_tanks", ()), model_settings=dict(data["set"]),
        pilot=pilot, wing=take(a, "wing", None), script_parameters=params, document_aero=document_aero,
        mtow_kg=take(a, "mtow", None),
        empty_mass_kg=take(a, "empty_mass", None, "model files (inertia/empty-weight-lbs)"),
        technique=technique, flap_cmd_norm=take(t, "flaps_cmd_norm", 0.0), sources=sources,
        runup_throttle=take(t, "runup_throttle", None, "default: full, idle where the brakes do not hold full power"),
        base=base, calibration=calibration,
        temperature_correction=take(a, "temperature_correction", None, "default: the model's engine as it is"))


def _base_and_calibration(name: str, folder: Path, path: Path | None, data: dict[str, dict[str, Any]],
                          aircraft_root: str | Path | None, root: str | Path | None
                          ) -> tuple[str | None, Calibration | None]:
    """A calibrated folder's base aircraft and the constants of its record (``harness.sim.model.calibration``)."""
    base = data["aircraft"].get("base")
    record = data.get("calibration", {}).get("record")
    if _calibrated(folder) and base is None:
        raise ProfileError(f"{path}: [aircraft] base: missing (the folder {folder} has no {name}.xml of its own)")
    if base is not None and (folder / f"{name}.xml").exists():
        raise ProfileError(f"{path}: [aircraft] base: the folder has its own {name}.xml; give one of the two")
    if base is not None:
        if base == name:
            raise ProfileError(f"{path}: [aircraft] base: {base!r} is the aircraft itself")
        base_folder = find_aircraft(base, aircraft_root, root)
        if _calibrated(base_folder):
            raise ProfileError(f"{path}: [aircraft] base: {base!r} is itself calibrated on another model; "
                               "calibrate on the model it flies")
    if record is None:
        return base, None
    return base, read_record_constants(folder / record, f"{path}: [calibration] record")


def _record_pairs(doc: dict[str, Any], path: tuple[str, ...], x: str, y: str) -> tuple[tuple[float, float], ...]:
    """The table at ``path`` of a calibration record, its columns ``x`` and ``y`` as pairs; () where it has none:
    the engine's power-lapse correction (pressure altitude [m], factor) and theta_R by weight (mass [kg], deg)."""
    table: Any = doc
    for key in path:
        table = table.get(key) or {}
    if not table:
        return ()
    return tuple((float(a), float(b)) for a, b in zip(table[x], table[y], strict=True))


def read_record_constants(record: Path, where: str) -> Calibration:
    """The constants of a calibration record (JSON written by ``harness calibrate``); ProfileError if unusable."""
    import json
    try:
        doc = json.loads(Path(record).read_text())
        c = doc["constants"]
        return Calibration(ct_factor=float(c["ct_factor"]), v_rotate_cas_mps=float(c["v_rotate_cas_mps"]),
                           v_rotate_mass_kg=float(c["v_rotate_mass_kg"]),
                           rotate_rate_degps=float(c["rotate_rate_degps"]),
                           theta_rotate_deg=None if c.get("theta_rotate_deg") is None else float(c["theta_rotate_deg"]),
                           theta_rotate_shift=_record_pairs(doc, ("technique_by_weight", "theta_rotate_shift"),
                                                            "mass_kg", "shift_deg"),
                           power_lapse=_record_pairs(doc, ("engine", "power_lapse", "correction"),
                                                     "pressure_altitude_m", "factor"),
                           leaned_gain=float(c.get("leaned_gain") or 0.0), record=Path(record))
    except OSError as exc:
        raise ProfileError(f"{where}: {record} cannot be read ({exc.strerror})") from None
    except (ValueError, KeyError, TypeError) as exc:
        raise ProfileError(f"{where}: {record} is not a calibration record ({exc})") from None
