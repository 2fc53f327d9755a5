"""A frame of SI columns in the manual's units for a file a user reads (``--units us``).

The unit is in every column's name, SI inside (``chart_ground_roll_m``); in US units the column is renamed with
its unit and converted: metres to feet, kilograms to pounds, metres per second to knots, newtons to pounds-force
(the international foot and avoirdupois pound, the international knot, standard gravity). Other columns (a
weight already in lb, a speed in KCAS, a per cent, a temperature in C as the manuals print it) stay as they are.
"""
from __future__ import annotations

import pandas as pd

from harness.sim import units

#: an SI column's unit suffix -> (the US suffix, the factor into it)
US = {"_m": ("_ft", 1.0 / units.FT_M), "_kg": ("_lb", 1.0 / units.LB_KG), "_mps": ("_kt", 1.0 / units.KT_MPS),
      "_n": ("_lbf", 1.0 / units.LBF_N)}
UNITS = ("si", "us")


def in_units(frame: pd.DataFrame, system: str) -> pd.DataFrame:
    """``frame`` with its SI columns in ``system`` ("si": as it is; "us": ``US``); ValueError for another."""
    if system not in UNITS:
        raise ValueError(f"--units: {system!r}; choose one of {', '.join(UNITS)}")
    if system == "si":
        return frame
    out = {}
    for column in frame.columns:
        name = str(column)
        suffix = "_" + name.rsplit("_", 1)[-1] if "_" in name else ""
        if suffix in US and pd.api.types.is_numeric_dtype(frame[column]):
            new, factor = US[suffix]
            out[name[: -len(suffix)] + new] = frame[column] * factor
        else:
            out[name] = frame[column]
    return pd.DataFrame(out, index=frame.index)
