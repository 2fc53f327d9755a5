"""Aircraft take-off profiles as data: one small TOML per aircraft, what the model files cannot say.

A profile says how the harness flies one JSBSim aircraft in the take-off script: its take-off
flaps and speeds (a manual's technique), the point masses that take a change of mass, its
empty mass and MTOW, and the pilot's gains where the script's generic pilot will not do.
Everything else is read from the model or measured on it (``harness.sim.model.aircraft``): the wheels'
start height from the gear's contact points, the senses of rudder and nose-wheel steering by a
short probe, the generic pitch gains scaled by the model's inertia and wing.

Where the file is: ``<folder>/<name>/takeoff.toml`` beside the aircraft (``--aircraft-root``, the
project's ``aircraft/``), else ``profiles/<name>.toml`` of the project (the jsbsim package's stock
aircraft). An aircraft without a profile flies with defaults at its loaded mass.

Keys carry their unit as a suffix (``mtow_kg`` or ``mtow_lb``); an unknown key, a missing value
or a wrong unit is a ``ProfileError`` naming the key and the file. The parsed values are SI,
each with its source: the file, or "default".
"""
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from harness.sim import units

PROFILE_NAME = "takeoff.toml"


class ProfileError(ValueError):
    """A profile file that cannot be used: the message names the file and the key."""


#: a quantity's units: suffix -> factor to SI
Units = dict[str, float]
#: a key's (kind, its units or choices or None, help)
KeySpec = tuple[str, Units | tuple[str, ...] | None, str]

MASS: Units = {"kg": 1.0, "lb": units.LB_KG}
#: a manual's speeds: KIAS are taken as KCAS unless the manual's calibration is in reference/ (said so)
SPEED: Units = {"kcas": units.KT_MPS, "kias": units.KT_MPS}

#: [aircraft]: key -> (kind, units or None, help)
AIRCRAFT_KEYS: dict[str, KeySpec] = {
    "base": ("str", None, "the JSBSim aircraft this one is calibrated on (a package or project model, loaded as it is; "
                          "the folder then holds no XML of its own: harness calibrate)"),
    "initialize": ("str", None, "initial-condition file in the aircraft folder (default: scripts/runway.xml, "
                                "wheels' height measured)"),
    "mtow": ("number", MASS, "maximum take-off mass"),
    "empty_mass": ("number", MASS, "empty mass (default: the model's inertia/empty-weight-lbs)"),
    "mass_pointmasses": ("int_list", None, "point masses (indices) that take a change of mass: an increase "
                                           "goes to the first, a decrease empties them in order"),
    "mass_tanks": ("int_list", None, "fuel tanks (indices) that take a change of mass after the point masses, "
                                     "each up to its capacity (fuel is frozen in the run)"),
    "signed_ballast": ("bool", None, "the first point mass is a ballast at the CG that may go negative"),
    "pilot": ("choice", ("own", "generic"), "own: the model's FCS flies the script's phases; generic: the "
                                            "script's pitch, roll and yaw pilot"),
    "temperature_correction": ("choice", ("lycoming",), "lycoming: Lycoming's correction of a piston engine's power "
                                                        "for a non-standard temperature, sqrt(T_std/T) "
                                                        "(systems/o320_temperature.xml, c172m's), added to a base "
                                                        "model's single engine in the sandbox (JSBSim's own goes "
                                                        "with 1/T)"),
    "wing": ("choice", ("high", "low"), "the wing's position, for the report's classes (the model files do not "
                                        "say it: a model's AERORP need not be at its wing)"),
}
#: [technique]
TECHNIQUE_KEYS: dict[str, KeySpec] = {
    "manual": ("str", None, "a flight manual's technique by name (harness.sim.model.technique.TECHNIQUES), "
                            "or give liftoff and at_50ft"),
    "flaps_cmd_norm": ("fraction", None, "take-off flaps as the model's fcs/flap-cmd-norm"),
    "flaps_deg": ("number", None, "the take-off flaps the manual's speeds are for (documentation)"),
    "liftoff": ("number", SPEED, "the manual's lift-off speed at at_mass (the rotation speed), or a list by weight"),
    "at_50ft": ("number", SPEED, "the manual's speed at 50 ft at at_mass (the climb-out), or a list by weight"),
    "at_mass": ("number", MASS, "the mass the speeds are given at (default mtow), or a list: the weights of the "
                                "lists of speeds"),
    "liftoff_of_50ft": ("fraction", None, "where the manual gives no lift-off speed: it as a fraction of at_50ft "
                                          "(say why in a comment)"),
    "stall_ratios": ("ratios", None, '"document" (its v_LOF = 1.12 v_S, v_2 = 1.23 v_S) or [lift-off, 50 ft]: '
                                      "the speeds as multiples of the model's stall speed at the take-off flaps, "
                                      "measured on it (where the model cannot fly a manual's speeds, or has none)"),
    "runup_throttle": ("fraction", None, "throttle on the brakes before brake release, full at release (default: "
                                         "full; idle where the brakes do not hold full power, said in run.json)"),
    "airspeed_calibration": ("str", None, "the manual whose airspeed calibration (reference/airspeed_calibration.csv, "
                                          "at flaps_deg) turns the KIAS speeds into KCAS; without it KIAS are taken "
                                          "as KCAS (said in the technique's source)"),
    "source": ("str", None, "where the speeds come from (manual, page)"),
}
#: [pilot]: the script's generic pilot (scripts/takeoff.xml, takeoff/<key with dashes>)
PILOT_KEYS: dict[str, KeySpec] = {
    "theta_rotate_deg": ("number", None, "rotation attitude"),
    "theta_climb_deg": ("number", None, "climb-out attitude"),
    "pitch_kp_per_deg": ("number", None, "pitch pilot, proportional"),
    "pitch_kd_per_degps": ("number", None, "pitch pilot, rate"),
    "pitch_integral_time_s": ("number", None, "pitch pilot, integral time T_i: the integral gain is the "
                                              "proportional one over T_i (default: none, proportional only)"),
    "roll_kp_per_deg": ("number", None, "roll pilot, proportional"),
    "roll_kd_per_degps": ("number", None, "roll pilot, rate"),
    "yaw_kp_per_deg": ("number", None, "heading pilot, proportional"),
    "yaw_kd_per_degps": ("number", None, "heading pilot, rate"),
    "yaw_ky_per_ft": ("number", None, "heading pilot, lateral offset"),
    "rudder_sense": ("sense", None, "+1 if a positive fcs/rudder-cmd-norm yaws the nose right (default: probed)"),
    "steer_sense": ("sense", None, "+1 if a positive fcs/steer-cmd-norm yaws the nose right (default: probed)"),
}
#: [calibration]: the constants ``harness calibrate`` fitted (harness.sim.model.calibration), kept in its record
CALIBRATION_KEYS: dict[str, KeySpec] = {
    "record": ("str", None, "the calibration record beside the profile (JSON written by harness calibrate): the "
                            "thrust factor, rotation speed and pitch rate (or rotation attitude) applied on top of "
                            "[aircraft] base"),
}
#: [technique] keys that may list one number per weight (the manual's speeds by weight)
BY_WEIGHT = ("liftoff", "at_50ft", "at_mass")
SECTIONS = {"aircraft": AIRCRAFT_KEYS, "technique": TECHNIQUE_KEYS, "pilot": PILOT_KEYS,
            "calibration": CALIBRATION_KEYS}
#: [set]: JSBSim properties of the model set before every run, "property/name" = number (what a stock
#: model lacks for a take-off: a yaw damper to switch off, a trim); names are checked when loaded
FREE_SECTIONS = ("set",)
#: the keys a profile must give (none: the pilot defaults to the script's generic one, as the docs say)
REQUIRED: set[tuple[str, str]] = set()


def _split_unit(section: str, key: str, spec: dict[str, KeySpec],
                path: Path) -> tuple[str, float] | tuple[None, None]:
    """``(base, factor)`` of a key written with a unit suffix, e.g. ``mtow_lb`` -> ("mtow", 0.4536)."""
    if key in spec and not isinstance(spec[key][1], dict):
        return None, None        # a key of its own that happens to begin like one with units
    for base, (kind, unit_table, _) in spec.items():
        if kind != "number" or not isinstance(unit_table, dict):
            continue
        if key.startswith(base + "_"):
            suffix = key[len(base) + 1:]
            if suffix not in unit_table:
                raise ProfileError(f"{path}: [{section}] {key}: wrong unit {suffix!r} for {base} "
                                   f"(give {' or '.join(base + '_' + u for u in unit_table)})")
            return base, unit_table[suffix]
        if key == base:
            raise ProfileError(f"{path}: [{section}] {key}: a unit is missing "
                               f"(give {' or '.join(base + '_' + u for u in unit_table)})")
    return None, None


def _number(where: str, options: Units | tuple[str, ...] | None, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProfileError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _fraction(where: str, options: Units | tuple[str, ...] | None, value: object) -> float:
    number = _number(where, options, value)
    if not 0.0 <= number <= 1.0:
        raise ProfileError(f"{where}: must lie in [0, 1], got {value!r}")
    return number


def _name(where: str, options: Units | tuple[str, ...] | None, value: object) -> str:
    if not isinstance(value, str) or not value:
        raise ProfileError(f"{where}: expected a name, got {value!r}")
    return value


def _bool(where: str, options: Units | tuple[str, ...] | None, value: object) -> bool:
    if not isinstance(value, bool):
        raise ProfileError(f"{where}: expected true or false, got {value!r}")
    return value


def _int_list(where: str, options: Units | tuple[str, ...] | None, value: object) -> tuple[int, ...]:
    if not isinstance(value, list) or not value or not all(isinstance(i, int) and not isinstance(i, bool)
                                                          and i >= 0 for i in value):
        raise ProfileError(f"{where}: expected a list of point-mass indices (integers >= 0), got {value!r}")
    return tuple(value)


def _choice(where: str, options: Units | tuple[str, ...] | None, value: object) -> str:
    choices = options if isinstance(options, tuple) else ()
    if not isinstance(value, str) or value not in choices:
        raise ProfileError(f"{where}: expected one of {', '.join(choices)}, got {value!r}")
    return value


def _ratios(where: str, options: Units | tuple[str, ...] | None, value: object) -> str | tuple[float, float]:
    if value == "document":
        return "document"
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
            or not 1.0 <= value[0] <= value[1]):
        raise ProfileError(f'{where}: expected "document" or [lift-off, 50 ft] with 1 <= lift-off <= 50 ft, '
                           f"got {value!r}")
    return (float(value[0]), float(value[1]))


def _sense(where: str, options: Units | tuple[str, ...] | None, value: object) -> float:
    if value not in (1, -1, 1.0, -1.0) or isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProfileError(f"{where}: expected +1 or -1, got {value!r}")
    return float(value)


#: a key's kind -> its check, ``(where, options, value) -> the value as the profile keeps it``
_KINDS: dict[str, Callable[[str, Units | tuple[str, ...] | None, object], Any]] = {
    "number": _number, "fraction": _fraction, "str": _name, "bool": _bool, "int_list": _int_list,
    "choice": _choice, "ratios": _ratios, "sense": _sense}


def _value(section: str, key: str, kind: str, options: Units | tuple[str, ...] | None, value: object,
           path: Path) -> Any:
    """``value`` checked as a key of ``kind`` (``options``: its choices), as the profile keeps it; else ProfileError."""
    if kind not in _KINDS:
        raise AssertionError(kind)
    return _KINDS[kind](f"{path}: [{section}] {key}", options, value)


def _load(path: Path) -> dict[str, Any]:
    """The file's TOML, its sections known; else ProfileError."""
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ProfileError(f"{path}: not valid TOML ({exc})") from None
    except OSError as exc:
        raise ProfileError(f"{path}: cannot be read ({exc.strerror})") from None
    unknown = sorted(set(raw) - set(SECTIONS) - set(FREE_SECTIONS))
    if unknown:
        raise ProfileError(f"{path}: unknown section(s) [{'], ['.join(unknown)}]; known: "
                           f"[{'], ['.join(tuple(SECTIONS) + FREE_SECTIONS)}]")
    return raw


def _section(section: str, spec: dict[str, KeySpec], table: object, path: Path) -> dict[str, Any]:
    """One section's keys checked and in SI (a key with a unit as its base and ``base:unit``)."""
    if not isinstance(table, dict):
        raise ProfileError(f"{path}: {section} must be a [{section}] table")
    values: dict[str, Any] = {}
    for key, value in table.items():
        base, factor = _split_unit(section, key, spec, path)
        if base is None:
            if key not in spec:
                raise ProfileError(f"{path}: [{section}] {key}: unknown key; known: "
                                   + ", ".join(_written(k, s) for k, s in spec.items()))
            kind, options, _ = spec[key]
            values[key] = _value(section, key, kind, options, value, path)
            continue
        if section == "technique" and base in BY_WEIGHT and isinstance(value, list):
            # a manual's speeds at several weights: one number per weight, in the same order
            if not value:
                raise ProfileError(f"{path}: [{section}] {key}: an empty list")
            values[base] = tuple(_value(section, key, "number", None, v, path) * factor for v in value)
        else:
            values[base] = _value(section, key, "number", None, value, path) * factor
        values[base + ":unit"] = key[len(base) + 1:]
    return values


def _settings(raw: dict[str, Any], path: Path) -> dict[str, float]:
    """The [set] table: model properties (not the script's ``takeoff/*``) and their numbers."""
    settings = raw.get("set", {})
    if not isinstance(settings, dict):
        raise ProfileError(f"{path}: set must be a [set] table of \"property/name\" = number")
    for name, value in settings.items():
        if "/" not in name or name.startswith("takeoff/"):
            raise ProfileError(f"{path}: [set] {name}: not a model property (\"fcs/...\", \"ap/...\"; the "
                               "script's takeoff/* are [pilot]'s)")
        _value("set", name, "number", None, value, path)
    return {k: float(v) for k, v in settings.items()}


def _check_aircraft(out: dict[str, dict[str, Any]], path: Path) -> None:
    """The keys a profile must give, a signed ballast's point mass, an empty mass below the MTOW."""
    for section, key in REQUIRED:
        if key not in out[section]:
            choices = SECTIONS[section][key][1] or ()
            raise ProfileError(f"{path}: [{section}] {key}: missing (one of {', '.join(choices)})")
    a = out["aircraft"]
    if a.get("signed_ballast") and not a.get("mass_pointmasses"):
        raise ProfileError(f"{path}: [aircraft] signed_ballast: needs mass_pointmasses "
                           "(which point mass is the ballast)")
    if "mtow" in a and "empty_mass" in a and not a["empty_mass"] < a["mtow"]:
        raise ProfileError(f"{path}: [aircraft] empty_mass: must be below mtow")


def _derive_liftoff(t: dict[str, Any], path: Path) -> None:
    """``liftoff_of_50ft``: the lift-off speed (each weight's) as that fraction of the speed at 50 ft, in ``t``."""
    if "liftoff_of_50ft" not in t:
        return
    if "liftoff" in t:
        raise ProfileError(f"{path}: [technique] liftoff_of_50ft: give either liftoff or liftoff_of_50ft")
    if "at_50ft" in t:
        f = t["liftoff_of_50ft"]
        t["liftoff"] = tuple(v * f for v in t["at_50ft"]) if isinstance(t["at_50ft"], tuple) else t["at_50ft"] * f


def _check_technique(t: dict[str, Any], aircraft: dict[str, Any], path: Path) -> None:
    """One of a manual, the speeds (a pair, at a mass) or stall ratios; the speeds by weight of one length."""
    if ("liftoff" in t) != ("at_50ft" in t):
        raise ProfileError(f"{path}: [technique] {'at_50ft' if 'liftoff' in t else 'liftoff'}: missing "
                           "(a technique's speeds come as a pair: liftoff, or liftoff_of_50ft, and at_50ft)")
    if "stall_ratios" in t and ("liftoff" in t or "manual" in t):
        raise ProfileError(f"{path}: [technique] stall_ratios: give one of manual, the speeds, or stall_ratios")
    if "liftoff" in t and "manual" in t:
        raise ProfileError(f"{path}: [technique] liftoff: give either manual or the speeds, not both")
    if "liftoff" in t and "at_mass" not in t and "mtow" not in aircraft:
        raise ProfileError(f"{path}: [technique] at_mass: missing (the speeds' mass; or give [aircraft] mtow)")
    given = [k for k in BY_WEIGHT if k in t]
    lengths = {len(t[k]) if isinstance(t[k], tuple) else 1 for k in given}
    if any(isinstance(t[k], tuple) for k in given) and (not isinstance(t.get("at_mass"), tuple) or len(lengths) != 1):
        raise ProfileError(f"{path}: [technique] {', '.join(given)}: speeds by weight "
                           "need at_mass as a list of the same length as liftoff and at_50ft")
    if "liftoff" in t and not all(0.0 < lo <= hi for lo, hi in zip(np.atleast_1d(t["liftoff"]),
                                                                    np.atleast_1d(t["at_50ft"]), strict=True)):
        raise ProfileError(f"{path}: [technique] at_50ft: must be at or above the lift-off speed, and both > 0")


def read_profile(path: str | Path) -> dict[str, dict[str, Any]]:
    """The profile file at ``path`` as ``{section: {key: SI value}}``; ProfileError if it cannot be used."""
    path = Path(path)
    raw = _load(path)
    out = {section: _section(section, spec, raw.get(section, {}), path) for section, spec in SECTIONS.items()}
    out["set"] = _settings(raw, path)
    _check_aircraft(out, path)
    _derive_liftoff(out["technique"], path)
    _check_technique(out["technique"], out["aircraft"], path)
    for key in ("mtow", "empty_mass"):
        if key in out["aircraft"] and not out["aircraft"][key] > 0.0:
            raise ProfileError(f"{path}: [aircraft] {key}: must be > 0")
    return out


def _written(key: str, spec: KeySpec) -> str:
    kind, options, _ = spec
    if kind == "number" and isinstance(options, dict):
        return "/".join(f"{key}_{u}" for u in options)
    return key


def keys_markdown() -> str:
    """The profile keys as a markdown table: the docs' profile page shows it (``docs/hooks.py``)."""
    lines = ["| section | key | meaning |", "|---|---|---|"]
    for section, spec in SECTIONS.items():
        for key, s in spec.items():
            lines.append(f"| `[{section}]` | `{_written(key, s)}` | {s[2]} |")
    lines.append('| `[set]` | `"property/name"` | a JSBSim property of the model set before every run (a yaw damper '
                 'to switch off, a trim the model lacks); a name the model does not have is refused when it loads |')
    return "\n".join(lines)
