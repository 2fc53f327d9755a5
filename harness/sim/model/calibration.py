"""A calibration applied on top of a base JSBSim aircraft: three constants, never a copy of its files.

``harness calibrate`` (``harness.studies.calibrate``) fits them on one row of a manual's take-off chart and
writes them into a project aircraft folder's ``takeoff.toml`` (``[aircraft] base`` names the model they sit
on, ``[calibration]`` holds them); a session applies them when it loads the base:

1. ``ct_factor`` k_T, the installed thrust over the isolated propeller's: written as the ``<ct_factor>`` of
   each of the base's propellers (it replaces the base's own, 1 where it gives none) in a copy of the
   propeller file made in the session's sandbox, which the sandbox's aircraft file names instead of the
   base's. The base's files are read, never changed, and nothing of them lands in the project.
2. ``v_rotate_cas_mps`` v_R at ``v_rotate_mass_kg``, the rotation speed: a manual prints the lift-off speed,
   not the speed at which the pilot starts raising the nose. At another mass it keeps its fraction of the
   manual's lift-off speed there (``Technique.rotation_at``), as c172m's v_R does.
3. ``rotate_rate_degps`` q_R, the pilot's pitch rate in the rotation: the manual gives none. The project's
   pilot (``systems/takeoff_pilot.xml``) takes it as ``ap/pilot/rotate-rate-degps``; the script's generic
   pilot as ``takeoff/rotate-rate-degps`` (0 there: its default ramp to the rotation attitude in 1.5 s).
   Fitted for the project's pilot. For the generic pilot it stays at its neutral value and the third
   constant is instead
3'. ``theta_rotate_deg`` theta_R, the generic pilot's commanded rotation attitude (``takeoff/theta-rotate-deg``):
   what sets its lift-off speed, which q_R barely moves (c172m's recipe rerun found q_R anywhere between 6 and
   14 deg/s). A calibrated folder gives the generic pilot's pitch loop an integral ([pilot]
   pitch_integral_time_s), without which it held the package's c172r 2.9 deg below the command on the main
   wheels (the gear's nose-down moment); theta_R follows the weight as the lift curve's attitude at the
   manual's lift-off speed does (``theta_rotate_shift``), so that the lift-off speed follows the manual's by
   weight.

Besides the constants, a calibration carries the base engine's power-lapse correction (``power_lapse``,
``harness.sim.model.power_lapse``): measured on the base before the fit, not fitted. Where the manual's climb table is
given (``harness calibrate --climb``), a fourth constant is fitted on it alone:

4. ``leaned_gain`` y, the power that leaning for maximum rpm gains over full rich: JSBSim's piston engine makes
   the same power at full rich as at best power up to about 3000 ft (its mixture table is flat there), where a
   real engine's full-rich mixture, set rich for detonation and cooling margin, costs a few per cent. The
   manual's technique flies full rich up to 3000 ft and leaned above, so its climb table steps at that altitude,
   and the take-off row (full rich at sea level) cannot see it. Applied on the indicated power of an engine the
   technique has leaned (``harness.sim.model.power_lapse``): 1 + y there, 1 at full rich.

This module only shapes the XML (no JSBSim): ``calibrated_propellers`` rewrites an aircraft tree.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: the pitch-rate property of each pilot kind (``[aircraft] pilot``)
RATE_PROPERTY = {"own": "ap/pilot/rotate-rate-degps", "generic": "takeoff/rotate-rate-degps"}
#: the generic pilot's rotation attitude (scripts/takeoff.xml), theta_R where a calibration fits it
THETA_PROPERTY = "takeoff/theta-rotate-deg"
#: the name a calibrated copy of a propeller file takes in the sandbox
CALIBRATED_SUFFIX = "_calibrated"


@dataclass(frozen=True)
class Calibration:
    """The three constants of a calibration, SI (the profile's ``[calibration]``).

    Parameters
    ----------
    ct_factor : k_T, the propellers' installed over isolated thrust (their ``<ct_factor>``) [-]
    v_rotate_cas_mps : v_R, the rotation speed at ``v_rotate_mass_kg`` [m/s CAS]
    v_rotate_mass_kg : the mass v_R was fitted at [kg]
    rotate_rate_degps : q_R, the pilot's commanded pitch rate in the rotation [deg/s]
    theta_rotate_deg : theta_R, the generic pilot's commanded rotation attitude [deg], or None (the profile's)
    theta_rotate_shift : the generic pilot's rotation attitude by weight: pairs of (mass [kg], shift [deg]) added
        to theta_R at that mass (linear between, the ends held): the model's lift-curve attitude at the manual's
        lift-off speed there over its attitude at ``v_rotate_mass_kg``; () for theta_R at every mass
    power_lapse : the base engine's full-throttle power correction k(h_p) to Gagg-Ferrar, pairs of (pressure
        altitude [m], factor [-]) rising in altitude, or () for none (``harness.sim.model.power_lapse``)
    leaned_gain : y, the leaned engine's indicated power over the full-rich engine's, minus 1: fitted on the
        manual's climb table (``harness calibrate --climb``), else 0 [-]
    record : the calibration record (JSON) the constants come from, or None (a fit's trial)
    """

    ct_factor: float
    v_rotate_cas_mps: float
    v_rotate_mass_kg: float
    rotate_rate_degps: float
    theta_rotate_deg: float | None = None
    theta_rotate_shift: tuple[tuple[float, float], ...] = field(default=(), repr=False)
    power_lapse: tuple[tuple[float, float], ...] = field(default=(), repr=False)
    leaned_gain: float = 0.0
    record: Path | None = None

    def __post_init__(self) -> None:
        for name, low, high in (("ct_factor", 0.2, 2.0), ("v_rotate_cas_mps", 1.0, 200.0),
                                ("v_rotate_mass_kg", 1.0, 1e6), ("rotate_rate_degps", 0.1, 60.0),
                                ("theta_rotate_deg", 0.5, 25.0), ("leaned_gain", -0.2, 0.3)):
            value = getattr(self, name)
            if value is None and name == "theta_rotate_deg":
                continue
            if not low <= value <= high:
                raise ValueError(f"calibration {name}: {value!r} lies outside [{low:g}, {high:g}]")
        if self.power_lapse:
            from harness.sim.model.power_lapse import check_table
            check_table([h for h, _ in self.power_lapse], [k for _, k in self.power_lapse])


    def theta_rotate_at(self, mass_kg: float) -> float | None:
        """theta_R at ``mass_kg`` with its shift by weight [deg]; None where the calibration has no theta_R."""
        if self.theta_rotate_deg is None:
            return None
        if not self.theta_rotate_shift:
            return self.theta_rotate_deg
        masses, shifts = zip(*sorted(self.theta_rotate_shift), strict=True)
        return float(self.theta_rotate_deg + np.interp(mass_kg, masses, shifts))


def _file_of(name: str, folders: Sequence[Path]) -> Path:
    """``name`` (as an XML ``file`` attribute gives it, with or without ``.xml``) in the first folder holding it."""
    stem = name[:-4] if name.endswith(".xml") else name
    for folder in folders:
        path = Path(folder) / f"{stem}.xml"
        if path.is_file():
            return path
    raise ValueError(f"calibration: the file {name!r} a propulsion element names is in none of "
                     + ", ".join(str(f) for f in folders))


def calibrated_propellers(root: ET.Element, aircraft_dir: Path, engine_dir: Path, out_dir: Path,
                          ct_factor: float) -> list[str]:
    """Point every propeller of the aircraft tree ``root`` at a copy of its file with ``<ct_factor>`` k_T.

    A ``<propulsion file=...>`` is taken inline first, so that its thrusters can be renamed in the tree. The
    copies are written into ``out_dir`` (the sandbox's engine folder: JSBSim looks for a thruster in its
    engine path only). Returns the propeller files rewritten; ValueError where the aircraft has no
    propeller (a jet's thrust has no ``<ct_factor>``: the calibration of k_T is a propeller's).
    """
    propulsion = root.find("propulsion")
    if propulsion is not None and propulsion.get("file"):
        inline = ET.parse(_file_of(propulsion.get("file", ""), [aircraft_dir])).getroot()
        root.insert(list(root).index(propulsion), inline)
        root.remove(propulsion)
        propulsion = inline
    written: list[str] = []
    for thruster in ([] if propulsion is None else propulsion.iter("thruster")):
        source = _file_of(thruster.get("file", ""), [aircraft_dir, engine_dir])
        tree = ET.parse(source)
        if tree.getroot().tag != "propeller":
            continue
        factor = tree.getroot().find("ct_factor")
        if factor is None:
            factor = ET.SubElement(tree.getroot(), "ct_factor")
        factor.text = f" {ct_factor:.6f} "
        name = source.stem + CALIBRATED_SUFFIX
        target = Path(out_dir) / f"{name}.xml"
        if target.is_symlink():
            target.unlink()          # a linked file of that name in the mirrored folder: the copy replaces it
        if not target.exists():      # two engines on one propeller file: one copy
            tree.write(target)
        thruster.set("file", name)
        written.append(source.name)
    if not written:
        raise ValueError("calibration ct_factor: the aircraft has no <propeller> thruster to scale")
    return written
