"""The case keys shared by ``harness hand``, case files and the Python API.

One table (``KEYS``) names every key with its unit, default and meaning; the CLI,
the README's key table (checked by a test) and ``build_case`` all read it. The
built-in case is the document's Cessna 172 at MTOW from its m-file ``fsG.m``.
"""
from collections.abc import Mapping, Sequence
from types import MappingProxyType
from typing import Any, NamedTuple

import numpy as np

from analytic import aero, atmosphere
from analytic._types import FloatArray
from analytic.case import G_DOCUMENT_MPS2, Takeoff
from analytic.surfaces import SURFACES, surface_mu
from analytic.thrust import POWER_LAPSE_LAWS, ConstantThrust, MFilePropellerThrust, ThrustModel
from analytic.validation import require_in_range
from analytic.wind import regulatory_wind_mps

#: m-file comment: v_S = 25.5 m/s CAS at MTOW 1043 kg (57 mph)
V_STALL_DOCUMENT_MPS = 25.5


class Key(NamedTuple):
    unit: str
    default: Any     # each key's own: a float, a name (str), or None (derived from other keys, or unset)
    help: str


_M = MFilePropellerThrust()

KEYS = MappingProxyType({
    "mass_kg": Key("kg", 1043.0, "take-off mass at brake release (m-file: MTOW)"),
    "wing_area_m2": Key("m^2", 16.3, "wing area S"),
    "span_m": Key("m", 10.97, "wing span b"),
    "wing_height_m": Key("m", 1.8, "height of the wing above the ground h, Eq. (10)"),
    "ground_effect": Key("name", "eq10", "law of the ground-effect factor phi(h/b): "
                                         + ", ".join(aero.GROUND_EFFECT_LAWS)
                                         + " (Eq. (10), or an elliptic wing's by lifting-line theory)"),
    "alpha_deg": Key("deg", 5.0, "angle of attack of the wing during the roll"),
    "cd0": Key("-", 0.10, "zero-lift drag coefficient C_D0 (m-file estimate)"),
    "cl0": Key("-", 0.2, "lift coefficient at alpha = 0, C_L0"),
    "oswald_e": Key("-", 0.74, "Oswald efficiency e"),
    "v_lof_mps": Key("m/s", 28.6, "lift-off speed v_LOF, calibrated airspeed (m-file: v_LOF ~ v_R)"),
    "cl_max": Key("-", None, "maximum lift coefficient, Eqs. (14)-(15); default from Eq. (14) "
                             "with the m-file's v_S = 25.5 m/s at 1043 kg, 1.225 kg/m^3: 1.576"),
    "mu": Key("-", None, "rolling-friction coefficient; default from `surface`; give one or the other"),
    "surface": Key("name", "concrete", "Table 2 preset for mu: " + ", ".join(
        f"{k} {v[0]:g}" for k, v in SURFACES.items())),
    "slope_deg": Key("deg", 0.0, "runway slope gamma, > 0 uphill"),
    "headwind_mps": Key("m/s", 0.0, "wind along the runway as used (< 0 tailwind); "
                                    "--regulatory-wind applies 50 %/150 % first"),
    "rho_kgm3": Key("kg/m^3", None, "air density; default from pressure_altitude_m and oat_c (ISA); "
                                    "give either rho_kgm3 or those"),
    "pressure_altitude_m": Key("m", 0.0, "pressure altitude of the runway"),
    "oat_c": Key("degC", None, "outside air temperature; default ISA at the pressure altitude"),
    "power_w": Key("W", _M.power_w, "sea-level engine power (m-file: 0.92 x 111855 W)"),
    "prop_diameter_m": Key("m", _M.prop_diameter_m, "propeller diameter d"),
    "prop_rps": Key("1/s", _M.prop_rps, "propeller speed during take-off n (2400 rpm)"),
    "cruise_speed_mps": Key("m/s", _M.cruise_speed_mps, "cruise speed v_c of the propeller model"),
    "cruise_rps": Key("1/s", _M.cruise_rps, "propeller speed in cruise n_c (2500 rpm)"),
    "v_jet_mps": Key("m/s", _M.v_jet_mps, "slipstream speed v_Jet of the m-file (assumed)"),
    "power_lapse": Key("name", _M.power_lapse, "power lapse with density: " + ", ".join(POWER_LAPSE_LAWS)),
    "thrust_n": Key("N", None, "constant thrust; replaces the propeller model in every method when given"),
    "euler_dt_s": Key("s", 0.05, "Euler step of Table 3"),
})

_STRING_KEYS = ("surface", "power_lapse", "ground_effect")


class Inputs(NamedTuple):
    """A resolved case: the ``Takeoff`` the methods take, the Euler step, and every key's value."""

    case: Takeoff
    euler_dt_s: float
    values: dict[str, Any]


def _number(name: str, value: object) -> FloatArray:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.ndarray, list, tuple, np.number)):
        raise ValueError(f"{name}: expected a number [{KEYS[name].unit}], got {value!r}")
    return np.asarray(value, dtype=float)


#: the physical range of keys a take-off case can sensibly hold; outside, no method is valid
#: (ICAO Doc 7488 tabulates the atmosphere far wider, but no aeroplane of this class
#: operates outside -60 .. +60 C; runway slopes beyond 10 deg are not runways)
PHYSICAL_RANGES = {"oat_c": (-60.0, 60.0), "slope_deg": (-10.0, 10.0)}


def did_you_mean(key: str, known: Sequence[str]) -> str:
    """`` (did you mean oat_c?)``: the closest of ``known`` to a misspelt ``key``, or "" where none is close."""
    import difflib
    close = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    return f" (did you mean {close[0]}?)" if close else ""


def unknown_keys_message(unknown: Sequence[str], known: Sequence[str]) -> str:
    """``unknown key(s): oat (did you mean oat_c?); known keys: ...``, the known ones those the caller takes."""
    named = [key + did_you_mean(key, known) for key in unknown]
    return f"unknown key(s): {', '.join(named)}; known keys: {', '.join(known)}"


def check_keys(given: Mapping[str, Any], known: Sequence[str] | None = None) -> None:
    """Refuse unknown keys (``known``: the keys the caller takes, default ``KEYS``), the one conflict every
    consumer shares (mu and surface both given), and values outside ``PHYSICAL_RANGES``."""
    known = tuple(KEYS) if known is None else tuple(known)
    unknown = sorted(set(given) - set(known))
    if unknown:
        raise ValueError(unknown_keys_message(unknown, known))
    if "mu" in given and "surface" in given:
        raise ValueError("mu: give either mu or surface, not both")
    for name, (low, high) in PHYSICAL_RANGES.items():
        if given.get(name) is not None:
            require_in_range(name, _number(name, given[name]), low, high)


def _typed_values(given: Mapping[str, Any]) -> dict[str, Any]:
    """Every key's value, the given ones over the defaults: the names checked as names, the rest as numbers."""
    v: dict[str, Any] = {k: given.get(k, spec.default) for k, spec in KEYS.items()}
    for k in KEYS:
        if k in _STRING_KEYS:
            if not isinstance(v[k], str):
                raise ValueError(f"{k}: expected a name, got {v[k]!r}")
        elif v[k] is not None:
            v[k] = _number(k, v[k])
    return v


def _derive_unset(v: dict[str, Any]) -> None:
    """The keys left unset derived in place: mu from the surface, the density from the pressure altitude and
    temperature (ISA where none is given), C_L,max from the m-file's stall speed."""
    if v["mu"] is None:
        v["mu"] = np.asarray(surface_mu(v["surface"]))
    else:
        v["surface"] = "custom"
    if v["rho_kgm3"] is None:
        if v["oat_c"] is None:
            v["oat_c"] = atmosphere.isa_temperature_c(v["pressure_altitude_m"])
        v["rho_kgm3"] = atmosphere.density_kgm3(v["pressure_altitude_m"], v["oat_c"])
    if v["cl_max"] is None:
        v["cl_max"] = aero.cl_max_from_stall_speed(V_STALL_DOCUMENT_MPS, KEYS["mass_kg"].default,
                                                   KEYS["wing_area_m2"].default, atmosphere.RHO_SL_KGM3,
                                                   G_DOCUMENT_MPS2)


def _thrust_model(v: Mapping[str, Any]) -> ThrustModel:
    """A constant thrust where ``thrust_n`` is given, else the m-file's propeller model of the keys."""
    if v["thrust_n"] is not None:
        return ConstantThrust(v["thrust_n"])
    return MFilePropellerThrust(power_w=v["power_w"], prop_diameter_m=v["prop_diameter_m"],
                                prop_rps=v["prop_rps"], cruise_speed_mps=v["cruise_speed_mps"],
                                cruise_rps=v["cruise_rps"], v_jet_mps=v["v_jet_mps"],
                                power_lapse=v["power_lapse"])


def build_case(regulatory_wind: bool = False, **given: Any) -> Inputs:
    """Resolve case keys (``KEYS``) into a ``Takeoff``; unknown keys and conflicts raise ValueError.

    Numeric keys may be arrays and broadcast (a sweep). Only the keys given are
    overrides; the rest take the built-in case's defaults. ``regulatory_wind=True``
    counts 50 % of a headwind and 150 % of a tailwind (``analytic.wind``).
    """
    check_keys(given)
    if "rho_kgm3" in given and ({"pressure_altitude_m", "oat_c"} & set(given)):
        raise ValueError("rho_kgm3: give either rho_kgm3 or pressure_altitude_m/oat_c, not both")
    v = _typed_values(given)
    _derive_unset(v)
    thrust = _thrust_model(v)
    wind = regulatory_wind_mps(v["headwind_mps"]) if regulatory_wind else v["headwind_mps"]
    case = Takeoff(
        mass_kg=v["mass_kg"], wing_area_m2=v["wing_area_m2"], span_m=v["span_m"],
        wing_height_m=v["wing_height_m"], alpha_rad=np.radians(v["alpha_deg"]), cd0=v["cd0"],
        cl0=v["cl0"], oswald_e=v["oswald_e"], v_lof_mps=v["v_lof_mps"], cl_max=v["cl_max"],
        mu=v["mu"], slope_rad=np.radians(v["slope_deg"]), headwind_mps=wind, rho_kgm3=v["rho_kgm3"],
        thrust=thrust, ground_effect=v["ground_effect"],
    )
    dt = v["euler_dt_s"]
    if np.ndim(dt) != 0:
        raise ValueError("euler_dt_s: must be a single number")
    values = {k: (x.tolist() if isinstance(x, np.ndarray) else x) for k, x in v.items()}
    values["headwind_used_mps"] = np.asarray(wind).tolist()
    values["regulatory_wind"] = bool(regulatory_wind)
    return Inputs(case, float(dt), values)


def _default_text(name: str) -> str:
    spec = KEYS[name]
    if spec.default is None:
        return "unset" if name == "thrust_n" else "derived"
    if isinstance(spec.default, str):
        return f"`{spec.default}`"
    return f"{spec.default:g}"


def keys_markdown() -> str:
    """The table of case keys: what ``harness keys`` prints and the docs' keys page shows (``docs/hooks.py``)."""
    rows = ["| key | unit | default | meaning |", "|---|---|---|---|"]
    rows += [f"| `{k}` | {s.unit} | {_default_text(k)} | {s.help} |" for k, s in KEYS.items()]
    return "\n".join(rows)


def builtin_case() -> Takeoff:
    """The document's Cessna 172 at MTOW, sea-level ISA, concrete, no wind (m-file ``fsG.m``)."""
    return build_case().case
