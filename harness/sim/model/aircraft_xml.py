"""What the hand methods need, read from a JSBSim aircraft (one source of truth).

Two readers: ``read_xml`` checks and parses the aircraft file (gear layout, point
masses) before JSBSim sees it, so a malformed file gives a clear error; and
``ModelParameters.from_fdm`` reads the loaded model's properties in SI.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.sim import units
from harness.sim.paths import package_root

if TYPE_CHECKING:
    import jsbsim

PILOT_LB = 190.0   # FAA AC 120-27E: standard average adult, summer, with personal items


@dataclass(frozen=True)
class Contact:
    name: str
    x_in: float   # structural frame, aft positive [in]
    unit: int     # index i of gear/unit[i]: contacts count in file order, wheels and structure alike
    y_in: float = 0.0   # structural frame, right positive [in]
    z_in: float = 0.0   # structural frame, up positive [in]


#: one engine of an aircraft file: (engine kind, thruster kind, pitch), ``_engines``
Engine = tuple[str, str, str]


@dataclass(frozen=True)
class AircraftXml:
    """The part of an aircraft file the harness uses: its wheels."""

    contacts: tuple[Contact, ...]          # the wheels (BOGEY contacts), in file order
    engines: tuple[Engine, ...] = ()       # (engine kind, thruster kind, pitch) per engine,
    #                                        e.g. ("piston_engine", "propeller", "fixed")

    @property
    def propeller_driven(self) -> bool:
        """Every engine drives a propeller (the document's thrust model (a) applies)."""
        return bool(self.engines) and all(t == "propeller" for _, t, _ in self.engines)

    @property
    def nose_index(self) -> int:
        """Position in ``contacts`` of the wheel furthest forward (smallest structural x)."""
        return min(range(len(self.contacts)), key=lambda i: self.contacts[i].x_in)


def location_in(element: ET.Element | None, axis: str = "x") -> float:
    """A ``<location>``'s coordinate ``axis`` [in]; ValueError where there is none (the caller names the contact)."""
    text = element.findtext(axis) if element is not None else None
    if element is None or text is None:
        raise ValueError(f"no <location> with an <{axis}>")
    unit = (element.get("unit") or "IN").upper()
    value = float(text)
    return value * units.INCHES_PER[unit]


def _parse(path: str | Path, what: str) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except FileNotFoundError:
        raise ValueError(f"{what} {path}: not found") from None
    except ET.ParseError as exc:
        raise ValueError(f"{what} {path}: malformed XML ({exc})") from None


def _xml_name(name: str) -> str:
    return name if name.endswith(".xml") else name + ".xml"


def engine_folders(aircraft_folder: Path, jsbsim_root: str | Path) -> tuple[Path, ...]:
    """Where an aircraft's engine and thruster files are looked for, in order: its own ``Engines/``, the root's
    ``engine/``, and the jsbsim package's, so that a package model copied into a folder of one's own finds the
    engines it names (the session then gives JSBSim an engine folder that holds them)."""
    return (Path(aircraft_folder) / "Engines", Path(jsbsim_root) / "engine", package_root() / "engine")


def engine_files(path: str | Path, jsbsim_root: str | Path) -> list[Path]:
    """The engine and thruster files an aircraft file names, inline or in its ``<propulsion file>``, as found in
    ``engine_folders`` (ValueError naming one found nowhere)."""
    path = Path(path)
    root = _parse(path, "aircraft file")
    sections = [root] + [parsed for what, _, parsed in included_files(path, jsbsim_root, root) if what == "propulsion"]
    out = []
    for section in sections:
        for element in section.iter():
            if element.tag in ("engine", "thruster") and (name := element.get("file")):
                out.append(_find(name, engine_folders(path.parent, jsbsim_root), f"{element.tag} file"))
    return out


def _find(name: str, folders: Sequence[Path], what: str) -> Path:
    """The first of ``folders`` that holds ``name``(.xml), as JSBSim searches them."""
    for folder in folders:
        candidate = folder / _xml_name(name)
        if candidate.is_file():
            return candidate
    raise ValueError(f"{what} {name!r}: not found in {', '.join(str(f) for f in folders)}")


def included_files(path: str | Path, jsbsim_root: str | Path,
                   root: ET.Element | None = None) -> list[tuple[str, Path, ET.Element]]:
    """Every file an aircraft file pulls in, as JSBSim finds them: ``(what, path, parsed root)``.

    Sections with ``file="..."`` are read from the aircraft folder, ``<system file>`` also
    from its ``Systems/`` and the root's ``systems/``, engines and thrusters from its
    ``Engines/`` and the root's ``engine/``. Each is parsed here, once, so a missing or
    malformed one is named before JSBSim sees it. ``root``: the aircraft file, if parsed already.
    Engines and thrusters are looked for in ``engine_folders``.
    """
    folder = Path(path).parent
    root = _parse(path, "aircraft file") if root is None else root
    out = []
    for section in root:
        name = section.get("file")
        if name and section.tag == "system":
            found = _find(name, (folder, folder / "Systems", Path(jsbsim_root) / "systems"), "system file")
        elif name:
            found = _find(name, (folder,), f"<{section.tag}> file")
        else:
            continue
        out.append((section.tag, found, _parse(found, f"{section.tag} file")))
    for what, _, parsed in list(out):
        if what == "propulsion":
            for element in parsed.iter():
                if element.tag in ("engine", "thruster") and (file := element.get("file")):
                    found = _find(file, engine_folders(folder, jsbsim_root), f"{element.tag} file")
                    out.append((element.tag, found, _parse(found, f"{element.tag} file")))
    return out


def read_xml(path: str | Path, jsbsim_root: str | Path) -> AircraftXml:
    """Parse an aircraft file and its includes; ValueError naming the file and the fault if one is malformed."""
    path = Path(path)
    root = _parse(path, "aircraft file")
    if root.tag != "fdm_config":
        raise ValueError(f"aircraft file {path}: not a JSBSim aircraft (root element <{root.tag}>)")
    included = {what: parsed for what, _, parsed in included_files(path, jsbsim_root, root)}
    gear = included.get("ground_reactions", root.find("ground_reactions"))
    contacts = []
    for unit, c in enumerate(gear.iter("contact") if gear is not None else ()):
        if (c.get("type") or "").upper() != "BOGEY":
            continue
        loc = c.find("location")
        try:
            contacts.append(Contact(c.get("name") or f"unit{unit}", location_in(loc), unit,
                                    location_in(loc, "y"), location_in(loc, "z")))
        except (AttributeError, TypeError, ValueError, KeyError):
            raise ValueError(f"aircraft file {path}: contact {c.get('name')!r} has no usable <location>") from None
    if not contacts:
        raise ValueError(f"aircraft file {path}: no BOGEY contacts (no landing gear)")
    return AircraftXml(tuple(contacts),
                       _engines(path, jsbsim_root, included.get("propulsion", root.find("propulsion"))))


def _engines(path: Path, jsbsim_root: str | Path, propulsion: ET.Element | None) -> tuple[Engine, ...]:
    """``(engine kind, thruster kind, pitch)`` per engine: the root tags of their files (piston_engine,
    propeller, ...) and, for a propeller, "fixed" (minpitch = maxpitch) or "variable" (else "-")."""
    if propulsion is None:
        return ()
    folder = Path(path).parent
    out = []
    for engine in propulsion.findall("engine"):
        kinds, pitch = [], "-"
        for element, what in ((engine, "engine file"), (engine.find("thruster"), "thruster file")):
            name = element.get("file") if element is not None else None
            if not name:
                kinds.append("unknown")
                continue
            found = _find(name, engine_folders(folder, jsbsim_root), what)
            parsed = _parse(found, what)
            kinds.append(parsed.tag)
            if parsed.tag == "propeller":
                lo, hi = parsed.findtext("minpitch"), parsed.findtext("maxpitch")
                pitch = "variable" if lo and hi and float(lo) != float(hi) else "fixed"
        out.append((kinds[0], kinds[1], pitch))
    return tuple(out)


#: aero/polar/ground-effect-law of aircraft/c172_roll/polar.xml, by value
GROUND_EFFECT_LAW_OF = {0: "eq10", 1: "lifting-line"}


@dataclass(frozen=True)
class Polar:
    """The polar of a model written in the document's form (``aircraft/c172_roll/polar.xml``: c172_roll and
    c172m), as its ``aero/polar/*`` properties give it; a stock model has none.

    Parameters
    ----------
    cl0 : float
        Lift coefficient at zero wing incidence [-].
    cla_per_rad : float
        Lift-curve slope [1/rad].
    cd0 : float
        Zero-lift drag coefficient [-].
    oswald_e : float
        Oswald efficiency [-].
    cl_max : float
        Maximum lift coefficient [-].
    ground_effect : str
        The law of phi(h/b) (``analytic.aero.GROUND_EFFECT_LAWS``).
    """

    cl0: float
    cla_per_rad: float
    cd0: float
    oswald_e: float
    cl_max: float
    ground_effect: str


@dataclass(frozen=True)
class ModelParameters:
    """The loaded model's figures the hand methods take, SI [kg, m^2, m, -].

    ``polar`` and ``incidence_rad`` exist only for models written in the document's form
    (``aircraft/c172_roll/polar.xml``: c172_roll and c172m), ``v_rotate_cas_mps`` for those and for
    a calibrated aircraft; else None.
    """

    mass_kg: float
    wing_area_m2: float
    span_m: float
    mu: float
    polar: Polar | None = None
    incidence_rad: float | None = None
    v_rotate_cas_mps: float | None = None
    propeller_driven: bool = True     # every engine drives a propeller: the document's thrust model (a) applies
    min_mass_kg: float = 0.0          # the empty aircraft with one pilot
    max_mass_kg: float | None = None  # the maximum take-off mass, where the profile knows it
    mixed_friction: tuple[float, ...] = ()   # the wheels' rolling friction where they differ (``from_fdm``)

    def as_dict(self) -> dict[str, Any]:
        """The figures as one flat record (``run.json``'s ``model``): the polar's among the others, None for a
        stock model's."""
        polar = {f.name: None for f in fields(Polar)} if self.polar is None else asdict(self.polar)
        flat = {f.name: getattr(self, f.name) for f in fields(self) if f.name != "polar"}
        return {**polar, **flat}

    @classmethod
    def from_fdm(cls, fdm: jsbsim.FGFDMExec, document_aero: bool, wheels: Iterable[Contact],
                 max_mass_kg: float | None = None, empty_mass_kg: float | None = None) -> ModelParameters:
        """The loaded model's figures; ``wheels``: its contacts.

        ``mu`` is the rolling friction most of the wheels have: the main wheels' of a tricycle or a tail-dragger
        (two mains and one nose or tail wheel), the one the case's surface scales. Where the wheels differ (a
        tail skid, skids for mains), ``mixed_friction`` lists their coefficients and case (b) takes the friction
        the roll had (``harness.reconcile.cases.matched_inputs``).
        """
        wheel_mus = [round(fdm[f"gear/unit[{w.unit}]/rolling_friction_coeff"], 12) for w in wheels]
        if not wheel_mus:
            raise ValueError("aircraft: it has no wheels (BOGEY contacts) to roll on")
        counts = {mu: wheel_mus.count(mu) for mu in wheel_mus}
        mu = max(counts, key=lambda k: (counts[k], -k))      # the majority's; a tie takes the smaller
        empty_kg = empty_mass_kg if empty_mass_kg is not None else fdm["inertia/empty-weight-lbs"] * units.LB_KG
        common: dict[str, Any] = dict(
            mass_kg=fdm["inertia/mass-slugs"] * units.SLUG_KG,
            wing_area_m2=fdm["metrics/Sw-sqft"] * units.SQFT_M2,
            span_m=fdm["metrics/bw-ft"] * units.FT_M,
            mu=mu,
            mixed_friction=tuple(sorted(counts)) if len(counts) > 1 else (),
            # the empty aircraft with a pilot; a model that loads lighter (its file's empty weight holds the pilot,
            # or it carries none: dr1, L17, X15) is not refused its own loaded mass
            min_mass_kg=min(empty_kg + PILOT_LB * units.LB_KG, fdm["inertia/mass-slugs"] * units.SLUG_KG),
            max_mass_kg=max_mass_kg,
        )
        if not document_aero:
            return cls(**common)
        return cls(
            **common,
            polar=Polar(cl0=fdm["aero/polar/cl0"], cla_per_rad=fdm["aero/polar/cla-per-rad"],
                        cd0=fdm["aero/polar/cd0"], oswald_e=fdm["aero/polar/oswald-e"],
                        cl_max=fdm["aero/polar/clmax"],
                        ground_effect=GROUND_EFFECT_LAW_OF[round(fdm["aero/polar/ground-effect-law"])]),
            incidence_rad=fdm["aero/polar/incidence-deg"] * units.DEG_RAD,
            v_rotate_cas_mps=fdm["ap/pilot/vr-kcas"] * units.KT_MPS,
        )
