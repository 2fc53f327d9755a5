"""The aircraft the harness can fly, and how each is set up for the take-off script.

``c172_roll`` is the project's own model (``aircraft/c172_roll``, repo root = JSBSim
root). ``c172p`` and ``c172x`` are the jsbsim package's stock models, loaded from the
installed package (never copied) as independent second opinions. All fly
``scripts/takeoff.xml``.

What a profile holds is only what the model files cannot say: which point mass takes
a change of take-off mass, where the wheels touch at the start, and the gains of the
script's pitch pilot for aircraft without pilot aids of their own. Everything physical
(mass, S, b, mu, aerodynamics) is read from the loaded model (``harness.model``).
"""
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import jsbsim

from harness.sim import units
from harness.sim.paths import JSBSIM_ROOT

REPO_ROOT = JSBSIM_ROOT       # in a checkout the two are one (the repo root is the JSBSim root)


def _package_root():
    """The jsbsim wheel's own root (its stock aircraft): beside the jsbsim module, where the wheel puts it.

    ``jsbsim.get_default_root_dir()`` only looks in the interpreter's site directories, which
    misses a jsbsim that is on ``sys.path`` another way.
    """
    beside = Path(jsbsim.__file__).resolve().parent
    return beside if (beside / "aircraft").is_dir() else Path(jsbsim.get_default_root_dir())


PACKAGE_ROOT = _package_root()


def script_path(root=None):
    """The take-off script of a JSBSim root."""
    return Path(root or JSBSIM_ROOT) / "scripts" / "takeoff.xml"


def runway_ic_path(root=None):
    """The initial condition for aircraft that bring none of their own."""
    return Path(root or JSBSIM_ROOT) / "scripts" / "runway.xml"


#: maximum take-off masses: C172M 2300 lb (the document's 1043 kg; POH), C172P 2400 lb (its POH,
#: normal category); c172x, a C172 of the same class, is held to the latter
MTOW_C172M_KG = 2300.0 * units.LB_KG
MTOW_C172P_KG = 2400.0 * units.LB_KG

# the gains the stock C172 models fly with (tuned here: stable rotation and climb-out)
_STOCK_PILOT = {
    "takeoff/theta-rotate-deg": 8.0,
    "takeoff/theta-climb-deg": 8.0,
    "takeoff/pitch-kp-per-deg": 0.1,
    "takeoff/pitch-kd-per-degps": 0.05,
    "takeoff/roll-kp-per-deg": 0.05,
    "takeoff/roll-kd-per-degps": 0.02,
}
# the directional pilot's gains on a nose-right command (the senses per aircraft below)
_STOCK_YAW = {"takeoff/yaw-kp-per-deg": 0.1, "takeoff/yaw-kd-per-degps": 0.05, "takeoff/yaw-ky-per-ft": 0.02}


@dataclass(frozen=True)
class AircraftProfile:
    """How the harness flies one JSBSim aircraft.

    Parameters
    ----------
    name : JSBSim aircraft name (folder under ``aircraft/``)
    from_package : True for the jsbsim package's stock aircraft
    initialize : initial-condition file name in the aircraft folder, or None for
        ``scripts/runway.xml`` with ``ic_h_agl_ft``
    ic_h_agl_ft : CG height above ground at which the wheels just touch [ft] (JSBSim IC unit)
    mass_pointmasses : indices of the point masses that absorb a change of take-off mass:
        an increase goes to the first, a decrease empties them in this order
    signed_ballast : the first of them is a ballast at the CG that may go negative, so
        that any mass change leaves the CG where it is
    technique : the flight manual whose take-off technique the pilot flies (a name of
        ``harness.sim.technique.TECHNIQUES``: flaps, lift-off and 50 ft speeds by weight), or None
        for the aircraft's own speeds (c172_roll: the document's m-file)
    flap_cmd_norm : the take-off flaps as the model's ``fcs/flap-cmd-norm`` (0 for flaps up)
    script_parameters : ``takeoff/*`` properties of the script for this aircraft
    document_aero : True if the model's roll aerodynamics are the document's form
        (C_L = C_L0 + 2 pi alpha, Eq. 9-10 drag), with its parameters as properties
    """

    name: str
    from_package: bool
    initialize: str | None
    ic_h_agl_ft: float | None
    mass_pointmasses: tuple
    script_parameters: dict = field(default_factory=dict)
    document_aero: bool = False
    signed_ballast: bool = False
    mtow_kg: float | None = None
    technique: str | None = None
    flap_cmd_norm: float = 0.0

    @property
    def aircraft_dir(self):
        return (PACKAGE_ROOT if self.from_package else JSBSIM_ROOT) / "aircraft" / self.name


PROFILES = MappingProxyType({
    # c172_roll follows takeoff/phase with its own attitude and speed holds (its FCS)
    "c172_roll": AircraftProfile("c172_roll", False, "reset_runway", None, (4,), {}, document_aero=True,
                                 signed_ballast=True, mtow_kg=MTOW_C172M_KG),
    # c172m: the same airframe (it includes c172_roll's files) with the published C172 polar and
    # the flight manual's short-field technique; it starts from c172_roll's initial condition
    # The manual's speeds by weight set its rotation (v_R, calibrated at 2300 lb, kept at the same
    # fraction of the lift-off speed) and its climb-out speed at every mass.
    "c172m": AircraftProfile("c172m", False, "../c172_roll/reset_runway", None, (4,), {}, document_aero=True,
                             signed_ballast=True, mtow_kg=MTOW_C172M_KG, technique="c172m"),
    # c172p: the co-pilot seat, next to the CG (loaded as 852.7 kg). Its rudder and its nose-wheel
    # steering turn the nose opposite ways for the same sign of input (measured here: +0.3 rudder
    # gives -2.2 deg/s of yaw at 16 kt, +0.3 steering +7.9 deg/s), so the script gives each its sense;
    # with one sense for both, the rudder undid the steering as the speed rose and c172p left the runway.
    # It flies its own manual's short-field technique (the 172P's): flaps 10 deg, which is 1/3 of
    # its flap command (c172p.xml, "Flaps Control": 0, 10, 20, 30 deg over 0..1); rotation at the
    # manual's lift-off speed (the model has no rotation speed of its own, and nothing is tuned
    # on it), the climb-out at its speed at 50 ft.
    "c172p": AircraftProfile("c172p", True, None, 4.5, (1,), dict(
        _STOCK_PILOT, **_STOCK_YAW, **{"takeoff/rudder-sense": -1.0, "takeoff/steer-sense": 1.0}),
        mtow_kg=MTOW_C172P_KG, technique="c172p", flap_cmd_norm=1.0 / 3.0),
    # c172x loads as 1125 kg: for the document's 1043 kg its pesticide tank and luggage go first.
    # Both its rudder and its steering turn the nose left for a positive input.
    "c172x": AircraftProfile("c172x", True, None, 4.5, (5, 4, 3, 2), dict(
        _STOCK_PILOT, **_STOCK_YAW, **{"takeoff/rudder-sense": -1.0, "takeoff/steer-sense": -1.0}),
        mtow_kg=MTOW_C172P_KG),
})


def get_profile(name):
    try:
        return PROFILES[name]
    except KeyError:
        raise ValueError(f"--aircraft: unknown aircraft {name!r}; known: {', '.join(PROFILES)}") from None
