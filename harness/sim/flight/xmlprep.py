"""The XML a session loads, prepared in its sandbox: functions of the tree and the profile, no JSBSim.

Two rewrites, each into the session's sandbox and never in place: a stock aircraft's main file
without the ``<input>`` sockets and ``<output>`` files JSBSim would open whatever
``disable_output`` says (``without_output``), and the harness's take-off script naming another
aircraft, its IC, every engine's levers and an end time the harness's own limits come before
(``takeoff_script``).
"""
from __future__ import annotations

import copy
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from harness.sim.conditions import LEAN_RUNUP_LIMIT_S, T_LIMIT_S
from harness.sim.flight import userscript
from harness.sim.model.calibration import Calibration, calibrated_propellers
from harness.sim.record.climb import CLIMB_RUN_LIMIT_S

if TYPE_CHECKING:
    from harness.sim.model.aircraft_xml import Engine

#: the levers the script sets for engine 0, repeated for every other engine
ENGINE_LEVERS = ("fcs/throttle-cmd-norm", "fcs/mixture-cmd-norm", "fcs/advance-cmd-norm")


def without_output(package_dir: Path, name: str, sandbox: Path, outputs_to: Path | None = None,
                   model: str | None = None, calibration: Calibration | None = None,
                   engine_dir: Path | None = None) -> Path:
    """The aircraft of ``package_dir`` as a sandbox folder ``name`` whose main file has no ``<output>`` or ``<input>``.

    JSBSim opens a model's output files at load and at every reset, whatever ``disable_output``
    says (c172x's ``JSBout172B.csv`` in the working directory). The folder links to the
    model's files; only the aircraft file is rewritten, in ``sandbox/aircraft/<name>/``, which
    the session deletes when it closes. ``outputs_to``: a user's script flies the aircraft; its
    ``<output>`` files are kept, written into that folder (its events may set their properties,
    as c1723.xml sets simulation/output/log_rate_hz); the ``<input>`` sockets go all the same
    (the 737 listens on a TCP and a UDP port).

    ``model``: the model file's name where the folder flies another aircraft's model (a calibrated
    folder's ``[aircraft] base``; default ``name``). Its sibling folders are linked beside it, so that
    a project model's ``file="../c172_roll/..."`` resolves. ``calibration``: its thrust factor is
    written into sandbox copies of the model's propellers (``harness.sim.model.calibration``), the engine
    files being looked up in the model's folder, then in ``engine_dir``; the session then flies from the
    sandbox's engine folder (``calibrated_engine_dir``), which links every file of ``engine_dir`` beside them.
    """
    model = model or name
    folder = Path(sandbox) / "aircraft" / name
    folder.mkdir(parents=True)
    for entry in package_dir.iterdir():
        if entry.name != f"{model}.xml":
            (folder / entry.name).symlink_to(entry)
    if model != name or calibration is not None:
        for sibling in package_dir.parent.iterdir():
            if sibling.is_dir() and not (folder.parent / sibling.name).exists():
                (folder.parent / sibling.name).symlink_to(sibling)
    tree = ET.parse(package_dir / f"{model}.xml")
    root = tree.getroot()
    dropped = root.findall("input") + ([] if outputs_to is not None else root.findall("output"))
    for element in dropped:
        root.remove(element)
    if outputs_to is not None:
        userscript.redirect_outputs(root, outputs_to)
    if calibration is not None:
        # JSBSim looks for a thruster in its engine path only: the sandbox's mirrors the engine folder
        engines = calibrated_engine_dir(sandbox)
        engines.mkdir()
        for entry in Path(engine_dir or package_dir).iterdir():
            (engines / entry.name).symlink_to(entry)
        calibrated_propellers(root, package_dir, engine_dir or package_dir, engines, calibration.ct_factor)
    tree.write(folder / f"{name}.xml")
    return folder


def add_system(main_file: Path, system_file: Path, properties: Mapping[str, float],
               before: str | None = None) -> None:
    """The sandbox aircraft file ``main_file`` with the project's ``system_file`` inline, ``properties`` declared in it.

    A base model from the package has its own systems folder: a system of the project's is written into the
    sandbox copy of its file rather than looked up (``<system file=...>``) where JSBSim would not find it.
    ``before``: the ``file`` of a ``<system>`` the new one must run before (JSBSim runs systems in file order);
    None, or no such system: after every other.
    """
    tree = ET.parse(main_file)
    system = ET.parse(system_file).getroot()
    for k, (name, value) in enumerate(properties.items()):
        element = ET.Element("property", value=repr(float(value)))
        element.text = f" {name} "
        system.insert(k, element)
    root = tree.getroot()
    later = [i for i, e in enumerate(root) if e.tag == "system" and before and e.get("file") == before]
    if later:
        root.insert(later[0], system)
    else:
        root.append(system)
    tree.write(main_file)


def has_system(main_file: Path, name: str) -> bool:
    """True where the aircraft file ``main_file`` includes ``<system file="name">``."""
    return any(e.get("file") == name for e in ET.parse(main_file).getroot().iter("system"))


def calibrated_engine_dir(sandbox: Path) -> Path:
    """The engine folder of a sandbox whose aircraft flies a calibration's propellers."""
    return Path(sandbox) / "engine"


def takeoff_script(script: Path, aircraft: str, initialize: str | None, engines: Sequence[Engine],
                   climb_limit_s: float, sandbox: Path, carried: Mapping[str, Sequence[str]] | None = None) -> Path:
    """A sandbox copy of the take-off script ``script`` flying ``aircraft`` from ``initialize``.

    ``initialize``: the profile's IC file, or None for the harness's runway IC. The script's end
    time is pushed past the harness's own limits (a run-up of minutes while leaning, the roll, then
    the climb), so that they, not the script, end a run. ``engines``: the model's
    (``AircraftXml.engines``), each ``(kind, ...)``. ``carried``: control -> the host properties a
    component of the model computes it from (``harness.sim.flight.hostprops``), which get its settings too.
    """
    try:
        tree = ET.parse(script)
    except ET.ParseError as exc:
        raise ValueError(f"script file {script}: malformed XML ({exc})") from None
    use = tree.getroot().find("use")
    if use is None:
        raise ValueError(f"script file {script}: no <use> element (the aircraft and IC it flies)")
    use.set("aircraft", aircraft)
    use.set("initialize", initialize or "runway")
    all_engines(tree, engines)
    mirror_controls(tree, carried or {})
    run = tree.getroot().find("run")
    if run is not None:
        end = float(run.get("end", "0"))
        run.set("end", f"{max(end, LEAN_RUNUP_LIMIT_S + T_LIMIT_S + max(climb_limit_s, CLIMB_RUN_LIMIT_S)):.1f}")
    path = Path(sandbox) / Path(script).name
    tree.write(path)
    return path


def set_names(path: Path) -> list[str]:
    """The property names a script's ``<set>`` elements set, in file order, each once."""
    names = (s.get("name") for s in ET.parse(path).getroot().iter("set"))
    return list(dict.fromkeys(n for n in names if n))


def mirror_controls(tree: ET.ElementTree[ET.Element], carried: Mapping[str, Sequence[str]]) -> None:
    """Each ``<set>`` of a control in ``carried`` followed by the same ``<set>`` of its host properties.

    ``carried``: control (as the script names it) -> the host properties the model computes it from.
    Where a model's FCS overwrites a control from its host's property every step (fokker50's EEC:
    ``fcs/throttle-cmd-norm`` from ``/controls/engines/engine/throttle``), the script's setting must
    reach the host property to take effect. The tree is changed in place.
    """
    for event in tree.getroot().iter("event"):
        for element in list(event.findall("set")):
            hosts = carried.get(element.get("name") or "", ())
            at = list(event).index(element)
            for k, host in enumerate(hosts, start=1):
                twin = copy.deepcopy(element)      # with its <function>, if it has one
                twin.set("name", host)
                event.insert(at + k, twin)


def all_engines(tree: ET.ElementTree[ET.Element], engines: Sequence[Engine]) -> None:
    """Every engine of a twin (or more) gets the script's levers and must run before the run-up;
    turbines get their fuel cutoff off and no magnetos (each property exists only with its engine).

    ``engines``: ``(kind, ...)`` per engine, ``kind`` a JSBSim engine element (``piston_engine``,
    ``turbine_engine``, ``turboprop_engine``). The tree is changed in place.
    """
    for event in tree.getroot().iter("event"):
        sets = list(event.findall("set"))
        for element in sets:
            if element.get("name") in ENGINE_LEVERS:
                at = list(event).index(element)
                for i in range(1, len(engines)):
                    twin = copy.deepcopy(element)      # with its <function>, if it has one
                    twin.set("name", f"{element.get('name')}[{i}]")
                    event.insert(at + i, twin)
        condition = event.find("condition")
        if condition is not None and "propulsion/engine/set-running" in (condition.text or ""):
            condition.text = (condition.text or "") + "".join(f"  propulsion/engine[{i}]/set-running eq 1\n"
                                                              for i in range(1, len(engines)))
        if event.get("name") == "Set-up" and any(kind.startswith("turb") for kind, *_ in engines):
            cutoff = ET.SubElement(event, "set", {"name": "propulsion/cutoff_cmd", "value": "0"})
            cutoff.tail = "\n"
        if engines and not any(kind == "piston_engine" for kind, *_ in engines):
            # magnetos exist only where a piston engine has them
            for element in event.findall("set"):
                if element.get("name") == "propulsion/magneto_cmd":
                    event.remove(element)
