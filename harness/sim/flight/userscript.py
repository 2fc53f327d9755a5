"""A user's own JSBSim take-off script, flown as written under the harness's recorder (``--script``).

The script brings its aircraft, its initial condition, its events and its pilot; the harness adds
nothing to them. It records the same channels as for ``scripts/takeoff.xml`` and finds the events
itself, step by step, since the script latches none: the start of the roll (the last step at rest
before the ground speed passes ``ROLLING_MPS``), lift-off (the first step with no wheel on the
ground, and, after a hop, the last), the 50 ft screen height; the hand methods' v_LOF is the
calibrated airspeed at lift-off (the document's v_LOF ~ v_R: a user's technique is not known).

Case keys the script itself decides are refused by name: the rotation speed (its pilot's), the
runway's place and pressure altitude (its initial condition), the slope (no slope force in a user's
aircraft), and any key whose properties the script sets (``SCRIPT_PROPERTIES``). Outputs the
script (or its aircraft's file) asks for are written into the session's sandbox (``OUTPUT_FOLDER``),
never beside the script or in the working directory; each run hands them back with its result
(``RunResult.script_outputs``) and ``harness run --out DIR`` keeps them in ``DIR/script-output/``.
A socket output becomes a CSV file of what it would have sent (no network here).

A script that starts in the air (no wheel on the ground and higher than ``AIRBORNE_START_M``, as
the package's at-altitude autopilot tests) is not a take-off, and its run says so.
"""
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

#: a roll has started once the ground speed passes this [m/s]; at rest below STILL_MPS
ROLLING_MPS, STILL_MPS = 0.5, 0.05
#: the sandbox's folder for the outputs a user's script asks for
OUTPUT_FOLDER = "script-output"
#: a script whose aircraft starts with no wheel on the ground and its CG this high is not a take-off [m]
AIRBORNE_START_M = 15.0
#: keys a user's script always decides, and why
ALWAYS_REFUSED = {
    "v_lof_mps": "the script's own pilot decides the rotation",
    "pressure_altitude_m": "the script's initial condition places the runway",
    "slope_deg": "a user's aircraft has no slope force (only c172_roll models a runway slope)",
}
#: property prefixes through which a script would set a key itself
SCRIPT_PROPERTIES = {
    "mass_kg": ("inertia/pointmass-weight", "propulsion/tank"),
    "mu": ("ground/rolling_friction", "gear/unit"),
    "surface": ("ground/rolling_friction", "gear/unit"),
    "headwind_mps": ("atmosphere/wind", "atmosphere/psiw", "atmosphere/turbulence"),
    "oat_c": ("atmosphere/delta-T", "atmosphere/T-sl"),
}


@dataclass(frozen=True)
class UserScript:
    path: Path
    aircraft: str
    initialize: str
    end_s: float
    sets: tuple[str, ...]  # every property the script's events <set>


def read(path: str | Path) -> UserScript:
    """The script's ``<use>``, ``<run end>`` and the properties it sets; ValueError naming what is wrong."""
    path = Path(path)
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ValueError(f"--script {path}: {'malformed XML' if isinstance(exc, ET.ParseError) else 'cannot be read'} "
                         f"({exc})") from None
    if root.tag != "runscript":
        raise ValueError(f"--script {path}: not a JSBSim script (<{root.tag}>, expected <runscript>)")
    use, run = root.find("use"), root.find("run")
    aircraft = use.get("aircraft") if use is not None else None
    if use is None or not aircraft:
        raise ValueError(f"--script {path}: no <use aircraft=...> element")
    end_text = run.get("end") if run is not None else None
    if end_text is None:
        raise ValueError(f"--script {path}: no <run end=...> element")
    try:
        end = float(end_text)
    except ValueError:
        raise ValueError(f"--script {path}: <run end={end_text!r}> is not a number of seconds") from None
    sets = tuple(name for s in root.iter("set") if (name := s.get("name")))
    return UserScript(path, aircraft, use.get("initialize") or "", end, sets)


def refuse(keys: Iterable[str], script: UserScript) -> None:
    """ValueError naming the first key the script decides itself."""
    for key in keys:
        if key in ALWAYS_REFUSED:
            raise ValueError(f"{key}: not with --script: {ALWAYS_REFUSED[key]}")
        for prefix in SCRIPT_PROPERTIES.get(key, ()):
            hit = next((s for s in script.sets if s.startswith(prefix)), None)
            if hit:
                raise ValueError(f"{key}: the script {script.path.name} sets it itself ({hit})")


def redirect_outputs(root: ET.Element, folder: str | Path) -> None:
    """Point every ``<output>`` under the XML element ``root`` at a file in ``folder`` (sockets as CSV).

    Names are made unique (the c172x file has two socket outputs, both "localhost").
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    taken: set[str] = set()
    for output in root.iter("output"):
        kind = (output.get("type") or "CSV").upper()
        name = Path(output.get("name") or "output.csv").name
        if kind in ("SOCKET", "FLIGHTGEAR", "QTJSBSIM"):
            output.set("type", "CSV")        # no network: what it would send is written instead
            name = f"{name}_{output.get('port', kind.lower())}.csv"
        stem, n = name, 1
        while name in taken:
            n += 1
            name = f"{Path(stem).stem}_{n}{Path(stem).suffix}"
        taken.add(name)
        output.set("name", str(folder / name))


def sandbox_copy(script: UserScript, folder: str | Path) -> Path:
    """The script as the session flies it: its outputs written into ``folder/OUTPUT_FOLDER``, never elsewhere."""
    tree = ET.parse(script.path)
    redirect_outputs(tree.getroot(), Path(folder) / OUTPUT_FOLDER)
    path = Path(folder) / script.path.name
    tree.write(path)
    return path


def clear_outputs(folder: str | Path) -> None:
    """Remove what the outputs wrote at the script's load (its first record), before a run starts new output."""
    where = Path(folder) / OUTPUT_FOLDER
    if where.is_dir():
        for path in where.iterdir():
            if path.is_file():
                path.unlink()


def harvest(folder: str | Path) -> dict[str, bytes]:
    """``{file name: bytes}`` of what the script's outputs wrote into ``folder/OUTPUT_FOLDER``; the files removed.

    JSBSim ends each record of a CSV output with a flush, so a finished run's files are complete. A
    run starts new output (``reset_to_initial_conditions(1)``), which JSBSim writes to NAME_0.csv:
    each file gets its script's name back.
    """
    out: dict[str, bytes] = {}
    where = Path(folder) / OUTPUT_FOLDER
    if where.is_dir():
        for path in sorted(where.iterdir()):
            if path.is_file():
                name = path.name
                if path.stem.endswith("_0"):
                    name = path.stem[:-2] + path.suffix
                out[name] = path.read_bytes()
                path.unlink()
    return out
