"""The printed reference figures of ``reference/`` (flight manual), read once, in SI.

Every figure there carries its source; this module only converts units.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Any

import pandas as pd

from harness.sim import units
from harness.sim.model.technique import kias_to_kcas  # noqa: F401  (the manuals' airspeed calibration, one place)
from harness.sim.paths import JSBSIM_ROOT

FOLDER = JSBSIM_ROOT / "reference"


@lru_cache(maxsize=None)
def poh_c172m_sea_level() -> pd.DataFrame:
    """The 172M take-off chart's sea-level row: ``oat_c, ground_roll_m, total_50ft_m, source``."""
    df = pd.read_csv(FOLDER / "poh_c172m_takeoff_sea_level.csv")
    return pd.DataFrame({"oat_c": df["oat_c"].astype(float),
                         "ground_roll_m": df["ground_roll_ft"] * units.FT_M,
                         "total_50ft_m": df["total_50ft_ft"] * units.FT_M,
                         "source": df["source"]})


@lru_cache(maxsize=None)
def poh_c172m_figures() -> dict[str, float]:
    """name -> value (in the unit of the file's ``unit`` column) of ``poh_c172m_figures.csv``."""
    df = pd.read_csv(FOLDER / "poh_c172m_figures.csv")
    return dict(zip(df["name"], df["value"].astype(float), strict=True))


@lru_cache(maxsize=None)
def poh_c172m_climb() -> pd.DataFrame:
    """The 172M climb table, 2300 lb, flaps up, standard temperature (``manual_chart.read_climb_table``):
    ``pressure_altitude_ft, pressure_altitude_m, oat_c, climb_kias, rate_of_climb_fpm, rate_of_climb_mps, source``."""
    return climb_table("poh_c172m_climb.csv")


def climb_table(name: str) -> pd.DataFrame:
    """A manual's climb table in ``reference/`` (``manual_chart.read_climb_table``'s format) in SI and in the
    manual's units: ``pressure_altitude_ft, pressure_altitude_m, oat_c, weight_lb, mass_kg, flaps_deg,
    climb_kias, rate_of_climb_fpm, rate_of_climb_mps, source``."""
    from harness.io.manual_chart import read_climb_table
    table = read_climb_table(FOLDER / name)
    if table.given_units["climb_speed"] != "kias":
        raise ValueError(f"reference/{name}: its climb speeds are not KIAS, as a manual prints them")
    cells = table.cells
    return pd.DataFrame({"pressure_altitude_ft": (cells["pressure_altitude_m"] / units.FT_M).round(6),
                         "pressure_altitude_m": cells["pressure_altitude_m"],
                         "oat_c": cells["oat_c"].astype(float),
                         "weight_lb": (cells["mass_kg"] / units.LB_KG).round(6), "mass_kg": cells["mass_kg"],
                         "flaps_deg": cells["flaps_deg"].astype(float),
                         "climb_kias": (cells["climb_speed_mps"] / units.KT_MPS).round(6),
                         "rate_of_climb_fpm": (cells["rate_of_climb_mps"] * 60.0 / units.FT_M).round(6),
                         "rate_of_climb_mps": cells["rate_of_climb_mps"],
                         "source": cells["source"]})


@lru_cache(maxsize=None)
def poh_c172p_figures() -> dict[str, float]:
    """name -> value of ``poh_c172p_figures.csv`` (the 172P chart header: weight, flaps, speeds)."""
    df = pd.read_csv(FOLDER / "poh_c172p_figures.csv")
    return dict(zip(df["name"], df["value"].astype(float), strict=True))


@lru_cache(maxsize=None)
def document_figures() -> pd.DataFrame:
    """The reference document's printed figures (section 11, Bild 6, Bild 7), each row with its source."""
    df = pd.read_csv(FOLDER / "document_figures.csv")
    df["headwind_kt"] = df["headwind_kt"].astype(float)
    return df


def document_table(name: str, method: str) -> dict[tuple[Any, float], float]:
    """``{(surface, headwind_kt): value}`` of one printed quantity and method (``document_figures.csv``)."""
    df = document_figures()
    rows = df[(df["name"] == name) & (df["method"] == method)]
    return {(r.surface, r.headwind_kt): float(r.value) for r in rows.itertuples()}


def document_value(name: str, method: str, surface: str = "concrete", headwind_kt: float = 0.0) -> float:
    return document_table(name, method)[(surface, float(headwind_kt))]
