"""The folders a ``Session`` loads its model from, prepared in its sandbox.

The aircraft folder is the one found, or its sandbox copy without the model's own ``<output>``
(``harness.sim.flight.xmlprep.without_output``: a package model, a calibration's base); a user's copy
of a package model whose engines only the package has gets an engine folder that holds both; and the
base engine's file carries the calibration's power-lapse correction and the profile's Lycoming
temperature correction. ``model_paths`` gives the four folders a probe of the model alone loads from.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

from harness.sim.flight.probe import ModelPaths, engine_bsfc
from harness.sim.flight.xmlprep import add_system, calibrated_engine_dir, has_system, without_output
from harness.sim.model import power_lapse

if TYPE_CHECKING:
    from pathlib import Path

    from harness.sim.model.aircraft import AircraftProfile
    from harness.sim.model.calibration import Calibration

#: the project's temperature correction of a Lycoming's power and the property of its standard-day BSFC
TEMPERATURE_SYSTEM = "o320_temperature.xml"
TEMPERATURE_BSFC = "propulsion/o320/bsfc-std-lbs_hphr"


def prepared_aircraft_dir(profile: AircraftProfile, root: Path, sandbox: Path, outputs_to: Path | None,
                          calibration: Calibration | None) -> Path:
    """The aircraft folder JSBSim loads: the one found, or (a package model, a base, a calibration) its copy
    in ``sandbox`` without the model's own outputs (``outputs_to``: where they go instead; None, dropped). A
    user's own aircraft takes its engines, systems and scripts from ``root``."""
    if not (profile.from_package or profile.base or calibration is not None):
        return profile.aircraft_dir
    engine_dir = (profile.aircraft_dir.parents[1] if profile.from_package else root) / "engine"
    return without_output(profile.aircraft_dir, profile.name, sandbox, outputs_to, model=profile.base,
                          calibration=calibration, engine_dir=engine_dir)


def mirror_engines(profile: AircraftProfile, root: Path, sandbox: Path, package_engines: Path,
                   measured: dict[str, tuple[Any, str]]) -> Path | None:
    """The sandbox's engine folder for a model whose engines or propellers only the package has (a package
    model copied into a folder of one's own), None where the root's hold every one."""
    from harness.sim.model.aircraft_xml import engine_files
    if not any(path.parent == package_engines for path in engine_files(profile.model_file, root)):
        return None
    mirror = sandbox / "engine-mirror"
    mirror.mkdir()
    for folder in (package_engines, root / "engine"):     # the root's replace the package's of a name
        for entry in folder.iterdir() if folder.is_dir() else ():
            (mirror / entry.name).unlink(missing_ok=True)
            (mirror / entry.name).symlink_to(entry.absolute())
    measured["engines"] = (str(package_engines), "found: engines or propellers the model names that only "
                                                 "the jsbsim package has, flown from there")
    return mirror


def model_paths(profile: AircraftProfile, load_from: tuple[Path, Path], engine_mirror: Path | None,
                calibration: Calibration | None, sandbox: Path) -> ModelPaths:
    """(JSBSim root, aircraft folder, engine folder, systems folder) a model loaded from ``load_from`` (its
    root and aircraft folder) is flown from: a package aircraft's own engines and systems, the mirror of a
    user's copy of one, a calibration's engines in the sandbox."""
    root, aircraft_dir = load_from
    engine_path, systems_path = root / "engine", root / "systems"
    if profile.from_package:
        engine_path = profile.aircraft_dir.parents[1] / "engine"
        systems_path = profile.aircraft_dir.parents[1] / "systems"
    if engine_mirror is not None:
        engine_path = engine_mirror
    if calibration is not None:
        engine_path = calibrated_engine_dir(sandbox)
    return (root, aircraft_dir.parent, engine_path, systems_path)


def engine_corrections(aircraft_dir: Path, profile: AircraftProfile, calibration: Calibration | None, root: Path,
                       sandbox: Path, paths: ModelPaths, measured: dict[str, tuple[Any, str]]) -> None:
    """The base engine's power-lapse correction (a calibration's), then Lycoming's temperature correction
    (the profile's), added to the sandbox copy of the base's file in that order: both act through the
    engine's ISFC, the lapse's output being the temperature correction's standard-day value."""
    lapse = calibration.power_lapse if calibration is not None else ()
    gain = calibration.leaned_gain if calibration is not None else 0.0
    if gain and not lapse:
        lapse = power_lapse.NO_LAPSE
    temperature = profile.temperature_correction
    if not (lapse or temperature):
        return
    if temperature and not (profile.from_package or profile.base):
        raise ValueError(f"{profile.profile_file}: [aircraft] temperature_correction: for a base model "
                         "(a package aircraft or [aircraft] base); a model of your own includes the system")
    main = aircraft_dir / f"{profile.name}.xml"
    # a base of the project's own (c172m) carries the temperature correction in its file: the lapse then
    # writes that system's standard-day BSFC (the value it declares) and runs before it
    own = has_system(main, TEMPERATURE_SYSTEM.removesuffix(".xml"))
    bsfc = engine_bsfc(paths, profile.name, TEMPERATURE_BSFC if own else power_lapse.ENGINE_BSFC)
    if lapse:
        system = power_lapse.write_system(sandbox / "power_lapse.xml", [h for h, _ in lapse],
                                          [k for _, k in lapse],
                                          TEMPERATURE_BSFC if temperature or own else power_lapse.ENGINE_BSFC,
                                          leaned_gain=bool(gain))
        declared = {power_lapse.BASE_BSFC: bsfc}
        if gain:
            declared |= {power_lapse.LEANED_GAIN: gain, power_lapse.LEANED: 0.0}
            measured["leaned_gain"] = (gain, "the calibration's: the power leaning for maximum rpm gains "
                                             "over full rich, fitted on the manual's climb table")
        add_system(main, system, declared, before=TEMPERATURE_SYSTEM.removesuffix(".xml") if own else None)
        measured["power_lapse"] = (lapse, "the calibration's: the base engine's full-throttle power "
                                          "corrected to Gagg-Ferrar (harness.sim.model.power_lapse)")
    if temperature:
        add_system(main, root / "systems" / TEMPERATURE_SYSTEM, {TEMPERATURE_BSFC: bsfc})
        measured["bsfc_std"] = (bsfc, "measured: the base engine's BSFC as loaded, Lycoming's temperature "
                                      f"correction on top ({TEMPERATURE_SYSTEM})")
