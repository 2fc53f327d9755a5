"""What kind of flying machine an aircraft file describes, and whether a runway take-off fits it.

The harness flies a ground roll to a wing's lift-off speed. A helicopter, a multirotor drone, a
tail-sitter, an airship or a paraglider do not take off that way, and a turbine engine that drives
a propeller in JSBSim gives no usable thrust. Each is recognised here from the files alone (no
JSBSim, no list of names), so that the harness refuses it before anything flies, in one line
naming what the files say it is (``runway_refusal``).

Frames: JSBSim's structural frame has x aft, y right, z up [in]; its body frame x forward, y right,
z down. A thruster's ``<orient>`` pitch turns its thrust axis from body x towards body -z (up).
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from harness.sim import units
from harness.sim.model.aircraft_xml import _find, _parse, included_files

#: inches per unit of a JSBSim ``<location>``
#: pounds per unit of a JSBSim weight
_LB_PER = {"LBS": 1.0, "LB": 1.0, "KG": 1.0 / units.LB_KG}
#: thrust counts as vertical when its axis is within this of the normal to the wheels' plane [deg]
VERTICAL_WITHIN_DEG = 45.0
#: the JSBSim root element of a jet's thrust model and of a shaft-power propeller
TURBINE, PROPELLER = "turbine_engine", "propeller"


@dataclass(frozen=True)
class Thruster:
    """One engine of an aircraft file as far as its thrust direction goes."""

    engine_file: str        # the engine file's name as the aircraft file gives it
    engine_kind: str        # its root element: piston_engine, turbine_engine, ... ("unknown": not found)
    thruster_file: str
    thruster_kind: str      # propeller, rotor, direct, nozzle ("unknown": not found)
    pitch_deg: float        # the thruster's <orient> pitch: 0 thrust forward, 90 thrust up
    engine_root: ET.Element | None = None


def _point_in(element: ET.Element | None) -> tuple[float, float, float] | None:
    """A ``<location>`` as (x, y, z) [in] in the structural frame; None where it has no usable x, y, z."""
    if element is None:
        return None
    scale = units.INCHES_PER.get((element.get("unit") or "IN").upper())
    try:
        values = tuple(float(element.findtext(k) or "nan") for k in "xyz")
    except ValueError:
        return None
    if scale is None or not all(math.isfinite(v) for v in values):
        return None
    return values[0] * scale, values[1] * scale, values[2] * scale


def _weight_lb(element: ET.Element | None) -> float:
    if element is None or element.text is None:
        return 0.0
    try:
        return float(element.text) * _LB_PER.get((element.get("unit") or "LBS").upper(), 1.0)
    except ValueError:
        return 0.0


#: an engine file's kind by its root element, as a table names it: the one table of engine kinds (an aircraft's
#: class is another matter: a ``turbine`` with direct thrust is a *jet*, with a propeller a *turboprop*)
ENGINE_KINDS = {"piston_engine": "piston", "turbine_engine": "turbine", "turboprop_engine": "turboprop",
                "rocket_engine": "rocket", "electric_engine": "electric", "brushless_dc_motor": "electric"}


def section(root: ET.Element, included: dict[str, ET.Element], tag: str) -> ET.Element | None:
    """An aircraft file's section: in the file itself or in the file its ``file=`` attribute names."""
    return included.get(tag, root.find(tag))


def _kind_of(name: str | None, folders: tuple[Path, ...]) -> tuple[str, ET.Element | None]:
    """The root element's tag of an engine or thruster file, and the root; "unknown" where it is not found
    (``read_xml`` names a missing or malformed file; this only classifies)."""
    if not name:
        return "unknown", None
    try:
        parsed = _parse(_find(name, folders, "file"), "file")
    except ValueError:
        return "unknown", None
    return parsed.tag, parsed


def thrusters(path: Path, jsbsim_root: Path, propulsion: ET.Element | None) -> list[Thruster]:
    """Every engine of the ``<propulsion>`` section, its kinds read from its files."""
    if propulsion is None:
        return []
    from harness.sim.model.aircraft_xml import engine_folders
    folders = engine_folders(path.parent, jsbsim_root)
    out = []
    for engine in propulsion.findall("engine"):
        thruster = engine.find("thruster")
        engine_kind, engine_root = _kind_of(engine.get("file"), folders)
        thruster_file = thruster.get("file") if thruster is not None else None
        thruster_kind, _ = _kind_of(thruster_file, folders)
        pitch = thruster.findtext("orient/pitch") if thruster is not None else None
        try:
            pitch_deg = float(pitch) if pitch else 0.0
        except ValueError:
            pitch_deg = 0.0
        out.append(Thruster(engine.get("file") or "?", engine_kind, thruster_file or "?", thruster_kind,
                            pitch_deg, engine_root))
    return out


def wheel_points(gear: ET.Element | None) -> list[tuple[str, tuple[float, float, float]]]:
    """The BOGEY contacts (name, structural location [in]): what stands on the runway."""
    out = []
    for contact in gear.iter("contact") if gear is not None else ():
        point = _point_in(contact.find("location"))
        if (contact.get("type") or "").upper() == "BOGEY" and point is not None:
            out.append((contact.get("name") or "?", point))
    return out


def ground_normal(points: list[tuple[float, float, float]]) -> np.ndarray:
    """The unit normal of the plane the wheels lie in, in body axes; body z where they span no plane.

    The runway is that plane when the aircraft stands on them: a conventional gear's normal is
    about body z, a tail-sitter's (its wheels at its tail) about body x.
    """
    if len(points) >= 3:
        body = np.array([(-x, y, -z) for x, y, z in points])
        centred = body - body.mean(axis=0)
        _, s, vt = np.linalg.svd(centred)
        # a plane needs two directions of spread; collinear or coincident points span none
        if s[1] > 1e-6 * max(s[0], 1e-12):
            return vt[2]
    return np.array([0.0, 0.0, 1.0])


def thrust_axis(pitch_deg: float) -> np.ndarray:
    """A thruster's thrust direction in body axes from its <orient> pitch (yaw and roll keep its elevation)."""
    p = math.radians(pitch_deg)
    return np.array([math.cos(p), 0.0, -math.sin(p)])


def _airship(root: ET.Element) -> str | None:
    cells = root.findall("buoyant_forces/gas_cell")
    if not cells:
        return None
    gases = sorted({(c.get("type") or "gas").lower() for c in cells})
    cell = "a gas cell" if len(cells) == 1 else f"{len(cells)} gas cells"
    return (f"is an airship: its lift is the buoyancy of {cell} of {', '.join(gases)} "
            "(<buoyant_forces>), not a wing's; it does not take off by a ground roll")


def _rotorcraft(engines: list[Thruster]) -> str | None:
    rotors = [e.thruster_file for e in engines if e.thruster_kind == "rotor"]
    if not rotors:
        return None
    its = f"thruster {rotors[0]} is a rotor" if len(rotors) == 1 else f"thrusters {', '.join(rotors)} are rotors"
    return (f"is a rotorcraft (a helicopter): its {its} (JSBSim <rotor>), which lift it off vertically, not by "
            "a ground roll to a wing's lift-off speed")


def _vertical_thrust(engines: list[Thruster], wheels: list[tuple[str, tuple[float, float, float]]]) -> str | None:
    """Every engine's thrust points up when the aircraft stands on its wheels: it lifts off vertically."""
    if not engines or not wheels:
        return None
    normal = ground_normal([p for _, p in wheels])
    up = [abs(float(thrust_axis(e.pitch_deg) @ normal)) for e in engines]
    limit = math.cos(math.radians(VERTICAL_WITHIN_DEG))
    if min(up) < limit:
        return None
    off_deg = max(math.degrees(math.acos(min(u, 1.0))) for u in up)
    if abs(normal[0]) >= limit:
        names = ", ".join(n for n, _ in wheels)
        return (f"is a tail-sitter: its wheels ({names}) lie in a plane across its fuselage axis, so it stands "
                f"on its tail with its thrust pointing up ({off_deg:.0f} deg from vertical); it lifts off vertically, "
                "not by a ground roll")
    kinds = sorted({e.thruster_kind for e in engines if e.thruster_kind != "unknown"}) or ["thruster"]
    what = "a multirotor (a drone)" if len(engines) >= 3 else "a vertical take-off aircraft"
    return (f"is {what}: the thrust of all its {len(engines)} {'/'.join(kinds)}s points up (thruster pitch "
            f"{', '.join(sorted({f'{e.pitch_deg:g}' for e in engines}))} deg: {off_deg:.0f} deg from vertical on its "
            "wheels), none along the runway; it lifts off vertically, not by a ground roll")


def _suspended_wing(root: ET.Element, included: dict[str, ET.Element]) -> str | None:
    """The wing hangs far above the load (a paraglider's canopy): more than half its span above the CG."""
    metrics, mass = section(root, included, "metrics"), section(root, included, "mass_balance")
    if metrics is None or mass is None:
        return None
    aero = _point_in(metrics.find("location[@name='AERORP']"))
    span = metrics.find("wingspan")
    empty = _point_in(mass.find("location[@name='CG']"))
    if aero is None or span is None or empty is None:
        return None
    try:
        span_in = float(span.text or "nan") * units.INCHES_PER.get((span.get("unit") or "FT").upper(), 12.0)
    except ValueError:
        return None
    weights = [(_weight_lb(mass.find("emptywt")), empty[2])]
    for pm in mass.findall("pointmass"):
        point = _point_in(pm.find("location"))
        if point is not None:
            weights.append((_weight_lb(pm.find("weight")), point[2]))
    total = sum(w for w, _ in weights)
    if not (total > 0.0 and math.isfinite(span_in) and span_in > 0.0):
        return None
    cg_z = sum(w * z for w, z in weights) / total
    above_in = aero[2] - cg_z
    if above_in <= 0.5 * span_in:
        return None
    return (f"is a wing hung over its load (a paraglider): its aerodynamic reference point lies "
            f"{above_in / 12.0:.0f} ft above its loaded centre of gravity, more than half its {span_in / 12.0:.0f} ft "
            "span; it is launched on foot, not rolled on wheels to a lift-off speed")


def _turbine_propeller(engines: list[Thruster]) -> str | None:
    """A <turbine_engine> driving a <propeller>: JSBSim passes the turbine's thrust as the propeller's power."""
    bad = [e for e in engines if e.engine_kind == TURBINE and e.thruster_kind == PROPELLER]
    if not bad:
        return None
    first = bad[0]
    milthrust = first.engine_root.findtext("milthrust") if first.engine_root is not None else None
    try:
        lbf = float(milthrust) if milthrust else float("nan")
    except ValueError:
        lbf = float("nan")
    # FGTurbine hands its thruster the thrust [lbf]; FGPropeller takes its argument as power [ft lbf/s]
    power = (f" (its {lbf:.0f} lbf of thrust become {lbf / 550.0:.1f} hp per engine)" if math.isfinite(lbf) else "")
    many = f"{len(bad)} engines" if len(bad) > 1 else "an engine"
    return (f"has {many} {first.engine_file} of type <turbine_engine> (a jet's thrust model) driving "
            f"a <propeller> {first.thruster_file}: JSBSim hands the propeller the turbine's thrust in lbf as its "
            f"shaft power in ft lbf/s{power}, too little to roll it to a lift-off speed; a turboprop's engine "
            "file is a <turboprop_engine>")


def runway_refusal(path: str | Path, jsbsim_root: str | Path) -> str | None:
    """Why the aircraft of file ``path`` cannot take off from a runway, as a clause after its name; None: it may.

    ``jsbsim_root``: the root whose ``engine/`` holds the engine and thruster files the aircraft's
    own ``Engines/`` does not. The files are the only source: an airship (gas cells), a rotorcraft
    (a rotor), a multirotor, a tail-sitter or any aircraft whose every engine's thrust points up on
    its wheels, a wing hung over its load, and turbine engines driving propellers (no thrust in
    JSBSim) are refused; what the files do not say is left to the flight.
    """
    path, jsbsim_root = Path(path), Path(jsbsim_root)
    root = _parse(path, "aircraft file")
    try:
        included = {what: parsed for what, _, parsed in included_files(path, jsbsim_root, root)}
    except ValueError:
        included = {}      # a missing include is read_xml's to name; classify what there is
    engines = thrusters(path, jsbsim_root, section(root, included, "propulsion"))
    wheels = wheel_points(section(root, included, "ground_reactions"))
    for reason in (_airship(root), _rotorcraft(engines), _vertical_thrust(engines, wheels),
                   _suspended_wing(root, included), _turbine_propeller(engines)):
        if reason:
            return reason
    return None


def keel_only(contacts: list[tuple[str, float]]) -> str | None:
    """The contacts that carry the aircraft at rest, ``(name, y [in])``, all on its plane of symmetry: a hull.

    A wheeled gear stands on a pair of wheels either side of the centre line (a bicycle gear on
    its outriggers); a flying boat's hull rests on its keel alone. None: not a keel.
    """
    if not contacts or any(abs(y) > 1.0 for _, y in contacts):
        return None
    return (f"rests on its keel: the contacts that carry it at rest ({', '.join(n for n, _ in contacts)}) all lie "
            "on its plane of symmetry, with no wheel either side: a flying boat's hull, not a landing gear")
