"""A case's keys in the manual's units: each taken into its SI key where the user gives it.

A pilot or an engineer gives a weight in lb, an altitude in ft, a wind in kt, an OAT in F, a field elevation
with its QNH: ``mass_lb``, ``pressure_altitude_ft``, ``headwind_kt``, ``oat_f``, ``density_altitude_ft``, and
``field_elevation_ft`` (or ``_m``) with ``qnh_hpa`` (or ``qnh_inhg``), which together give the pressure altitude
(``analytic.atmosphere.pressure_altitude_from_qnh_m``). The unit is in the key, as the SI keys carry theirs;
everything inside is SI (``to_si``), from the command line (``--set``, ``--grid``, a case file) and from Python
alike. Conversions: the international foot and avoirdupois pound, the international knot (1852 m per hour),
F = 9/5 C + 32, 1 inHg = 3386.389 Pa (at 0 C, the altimeter's standard).
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from analytic.atmosphere import pressure_altitude_from_qnh_m
from harness.sim import units

INHG_PA = 3386.389
HPA_PA = 100.0

#: key in a manual's unit -> (the SI key, the conversion into it)
ALIASES: dict[str, tuple[str, Callable[[Any], Any]]] = {
    "mass_lb": ("mass_kg", lambda x: x * units.LB_KG),
    "pressure_altitude_ft": ("pressure_altitude_m", lambda x: x * units.FT_M),
    "density_altitude_ft": ("density_altitude_m", lambda x: x * units.FT_M),
    "headwind_kt": ("headwind_mps", lambda x: x * units.KT_MPS),
    "oat_f": ("oat_c", lambda x: (x - 32.0) * 5.0 / 9.0),
}
#: the field elevation and the QNH, in either unit: together, the pressure altitude
ELEVATION = {"field_elevation_ft": units.FT_M, "field_elevation_m": 1.0}
QNH = {"qnh_hpa": HPA_PA, "qnh_inhg": INHG_PA}
KEYS = (*ALIASES, *ELEVATION, *QNH)


def si_key(key: str) -> str:
    """The SI key a key in a manual's unit stands for (itself for an SI key); the field elevation and QNH stand
    for the pressure altitude."""
    if key in ALIASES:
        return ALIASES[key][0]
    if key in ELEVATION or key in QNH:
        return "pressure_altitude_m"
    return key


def to_si(keys: Mapping[str, Any], where: str = "") -> dict[str, Any]:
    """``keys`` with every key in a manual's unit replaced by its SI key and value; ValueError naming the key
    where one is given twice (in two units) or the field elevation comes without the QNH (or the other way)."""
    prefix = f"{where} " if where else ""
    out = {k: v for k, v in keys.items() if k not in KEYS}
    for key, (si, convert) in ALIASES.items():
        if key in keys:
            if si in keys:
                raise ValueError(f"{prefix}{key}: also given as {si}; give one")
            out[si] = convert(_number(keys[key], f"{prefix}{key}"))
    elevation = [k for k in ELEVATION if k in keys]
    qnh = [k for k in QNH if k in keys]
    if len(elevation) > 1 or len(qnh) > 1:
        raise ValueError(f"{prefix}{(elevation if len(elevation) > 1 else qnh)[1]}: given in two units; give one")
    if elevation or qnh:
        if not (elevation and qnh):
            given, missing = (elevation[0], "qnh_hpa or qnh_inhg") if elevation else (qnh[0], "field_elevation_ft")
            raise ValueError(f"{prefix}{given}: give {missing} with it (together they give the pressure altitude)")
        if "pressure_altitude_m" in out:
            raise ValueError(f"{prefix}{elevation[0]}: the field elevation and QNH give the pressure altitude; "
                             "give them or pressure_altitude_m, not both")
        h = _number(keys[elevation[0]], f"{prefix}{elevation[0]}") * ELEVATION[elevation[0]]
        q = _number(keys[qnh[0]], f"{prefix}{qnh[0]}") * QNH[qnh[0]]
        try:
            out["pressure_altitude_m"] = pressure_altitude_from_qnh_m(h, q)
        except ValueError as exc:
            raise ValueError(f"{prefix}{qnh[0] if 'qnh' in str(exc) else elevation[0]}: {exc}") from None
        if np.ndim(out["pressure_altitude_m"]) == 0:
            out["pressure_altitude_m"] = float(out["pressure_altitude_m"])
    return out


def _number(value: Any, where: str) -> Any:
    if isinstance(value, (bool, str)) or value is None:
        raise ValueError(f"{where}: must be a number, got {value!r}")
    return np.asarray(value, dtype=float) if np.ndim(value) else float(value)


#: what each key in a manual's unit is, for ``harness keys`` and the docs
DESCRIPTIONS = {
    "mass_lb": "take-off weight [lb]",
    "pressure_altitude_ft": "pressure altitude [ft]",
    "density_altitude_ft": "density altitude [ft] (a what-if grid axis)",
    "headwind_kt": "headwind [kt] (negative: tailwind)",
    "oat_f": "outside air temperature [F]",
    "field_elevation_ft": "field elevation [ft], with qnh_hpa or qnh_inhg: the pressure altitude",
    "field_elevation_m": "field elevation [m], with qnh_hpa or qnh_inhg: the pressure altitude",
    "qnh_hpa": "QNH [hPa], with the field elevation",
    "qnh_inhg": "QNH [inHg], with the field elevation",
}


def keys_markdown() -> str:
    """The keys in a manual's units as a markdown table: key, the SI key it gives, what it is."""
    lines = ["| key | gives | what |", "|---|---|---|"]
    lines += [f"| `{k}` | `{si_key(k)}` | {DESCRIPTIONS[k]} |" for k in KEYS]
    return "\n".join(lines)
