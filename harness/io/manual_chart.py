"""A flight manual's take-off chart as a user gives it: a CSV, units in the column names, a source per row.

The format ``harness calibrate`` and ``harness validate`` read. One row per cell of the chart:

========================  =======================================================  ========
quantity                  columns (one of)                                         required
========================  =======================================================  ========
pressure altitude         ``pressure_altitude_ft``, ``pressure_altitude_m``         yes
outside air temperature   ``oat_c``                                                yes
weight                    ``weight_lb``, ``mass_kg``                                yes
ground roll               ``ground_roll_ft``, ``ground_roll_m``                     yes
total over 50 ft          ``total_50ft_ft``, ``total_50ft_m``                       yes
lift-off speed            ``liftoff_kias``, ``liftoff_kcas``                        with the next
speed at 50 ft            ``at_50ft_kias``, ``at_50ft_kcas``                        with the previous
take-off flaps            ``flaps_deg``                                            no
source                    ``source`` (the manual, its page or figure)              yes
========================  =======================================================  ========

``read_chart`` returns the cells in SI (``pressure_altitude_m``, ``oat_c``, ``mass_kg``,
``ground_roll_m``, ``total_50ft_m``, ``liftoff_mps``, ``at_50ft_mps``, ``flaps_deg``, ``source``) with
the units the file gave, or raises ``ChartError``, one line naming the file, the column or row, and
the reason: a missing column, a quantity without its unit, an unknown column, a number that is not one,
a distance that is not positive, a total below its ground roll, a row without its source. A KIAS is
kept as given beside its m/s: which airspeed calibration turns it into KCAS is the aircraft's
(``harness.sim.model.technique.kias_to_kcas``), not the chart's.

A manual's climb table (``read_climb_table``, ``harness validate --climb``) has the same altitude, OAT,
weight, flaps and source columns, and ``climb_speed_kias`` (or ``_kcas``) and ``rate_of_climb_fpm``
(or ``_mps``) in place of the distances and speeds; flaps up where it has no ``flaps_deg``.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from analytic.inputs import PHYSICAL_RANGES
from harness.sim import units
from harness.sim.paths import JSBSIM_ROOT

#: quantity -> {unit suffix: factor to SI}
QUANTITIES: dict[str, dict[str, float]] = {
    "pressure_altitude": {"ft": units.FT_M, "m": 1.0},
    "weight": {"lb": units.LB_KG},
    "mass": {"kg": 1.0},
    "ground_roll": {"ft": units.FT_M, "m": 1.0},
    "total_50ft": {"ft": units.FT_M, "m": 1.0},
    "liftoff": {"kias": units.KT_MPS, "kcas": units.KT_MPS},
    "at_50ft": {"kias": units.KT_MPS, "kcas": units.KT_MPS},
    "climb_speed": {"kias": units.KT_MPS, "kcas": units.KT_MPS},
    "rate_of_climb": {"fpm": units.FT_M / 60.0, "mps": 1.0},
}
#: quantity -> its SI column in ``ManualChart.cells``
SI_NAME: dict[str, str] = {"pressure_altitude": "pressure_altitude_m", "weight": "mass_kg",
                           "ground_roll": "ground_roll_m", "total_50ft": "total_50ft_m", "liftoff": "liftoff_mps",
                           "at_50ft": "at_50ft_mps", "climb_speed": "climb_speed_mps",
                           "rate_of_climb": "rate_of_climb_mps"}
#: columns that carry their unit in their name already
PLAIN = ("oat_c", "flaps_deg", "source")


@dataclass(frozen=True)
class TableFormat:
    """What a manual's table file holds: its quantities (of ``QUANTITIES``), the required ones, those that
    must be positive, and a pair given together or not at all."""

    what: str                                   # "a take-off chart", in messages
    quantities: tuple[str, ...]
    required: tuple[str, ...]
    positive: tuple[str, ...]
    together: tuple[str, ...] = ()


TAKEOFF = TableFormat("a take-off chart",
                      ("pressure_altitude", "weight", "ground_roll", "total_50ft", "liftoff", "at_50ft"),
                      ("pressure_altitude", "oat_c", "weight", "ground_roll", "total_50ft", "source"),
                      ("weight", "ground_roll", "total_50ft", "liftoff", "at_50ft"), ("liftoff", "at_50ft"))
#: a manual's climb table (its maximum rate of climb): one row per altitude and temperature
CLIMB = TableFormat("a climb table", ("pressure_altitude", "weight", "climb_speed", "rate_of_climb"),
                    ("pressure_altitude", "oat_c", "weight", "climb_speed", "rate_of_climb", "source"),
                    ("weight", "climb_speed"))
REQUIRED = TAKEOFF.required


class ChartError(ValueError):
    """A take-off chart file that cannot be used; the message names the file and what is wrong."""


@dataclass(frozen=True)
class ManualChart:
    """A take-off chart's cells in SI (``cells``), the file, and the unit each quantity was given in."""

    path: Path
    cells: pd.DataFrame
    given_units: dict[str, str]

    @property
    def speeds_kias(self) -> bool:
        """The chart's speeds are indicated airspeeds (they need the aircraft's calibration)."""
        return self.given_units.get("liftoff") == "kias"


def _split(column: str, quantities: Iterable[str]) -> tuple[str, str | None]:
    """``"ground_roll_ft"`` -> ``("ground_roll", "ft")``; a bare quantity -> ``(name, None)``."""
    for quantity in (*quantities, "mass"):
        for unit in QUANTITIES[quantity]:
            if column == f"{quantity}_{unit}":
                return quantity, unit
    return column, None


def _units_hint(quantity: str) -> str:
    names = [f"{quantity}_{u}" for u in QUANTITIES[quantity]]
    if quantity == "weight":
        names.append("mass_kg")
    return " or ".join(names)


#: the package's own charts, climb tables and speeds by weight (``harness charts`` lists them)
BUNDLED = JSBSIM_ROOT / "reference"


def bundled(path: str | Path) -> Path:
    """``path`` where it is a file; else the package's own file of that name, so that a chart the package
    ships can be named from any directory: ``reference/poh_c172s_climb.csv`` (as in the checkout),
    ``poh_c172s_climb.csv`` or ``poh_c172s_climb``. ``path`` itself where neither is (the reader says "not
    found")."""
    given = Path(path)
    if given.is_file():
        return given
    for candidate in (JSBSIM_ROOT / given, BUNDLED / given.name, BUNDLED / f"{given.name}.csv"):
        if candidate.is_file():
            return candidate
    return given


def read_chart(path: str | Path) -> ManualChart:
    """The take-off chart in ``path`` (the module's format), in SI; ``ChartError`` naming what is wrong."""
    chart = read_table(path, TAKEOFF)
    frame = chart.cells
    below = np.nonzero(frame["total_50ft_m"].to_numpy() < frame["ground_roll_m"].to_numpy())[0]
    if len(below):
        column = f"total_50ft_{chart.given_units['total_50ft']}"
        raise ChartError(f"{chart.path}: row {int(below[0]) + 2}: {column}: the total over 50 ft is shorter "
                         "than the ground roll")
    return chart


def read_climb_table(path: str | Path) -> ManualChart:
    """A manual's climb table in ``path``, in SI: ``pressure_altitude_m``, ``oat_c``, ``mass_kg``,
    ``climb_speed_mps`` (its KIAS or KCAS, ``given_units["climb_speed"]`` says which), ``rate_of_climb_mps``,
    ``flaps_deg`` (0, flaps up, where the file has no such column) and ``source``; ``ChartError`` naming
    what is wrong. The columns are those of a take-off chart's format for altitude, OAT, weight, flaps and
    source, and ``climb_speed_kias`` (or ``_kcas``) and ``rate_of_climb_fpm`` (or ``_mps``)."""
    chart = read_table(path, CLIMB)
    if "flaps_deg" not in chart.cells:
        chart.cells["flaps_deg"] = 0.0
    return chart


def read_table(path: str | Path, fmt: TableFormat) -> ManualChart:
    """A manual's table in ``path`` in the format ``fmt``, in SI; ``ChartError`` naming what is wrong. A name
    that is no file here may be one of the package's (``bundled``)."""
    path = bundled(path)
    raw = _read_csv(path, fmt)
    given = _given_units(raw, path, fmt)
    _check_columns(given, raw, path, fmt)
    columns = {q: ("mass_kg" if q == "weight" and u == "kg" else f"{q}_{u}") for q, u in given.items()}
    frame = pd.DataFrame(_si_cells(raw, given, columns, path))
    _check_rows(frame, columns, path, fmt)
    return ManualChart(path, frame, given)


def _read_csv(path: Path, fmt: TableFormat) -> pd.DataFrame:
    """The file's cells as text, its column names stripped; ``ChartError`` where it is no CSV of rows."""
    try:
        raw = pd.read_csv(path, dtype=str, keep_default_na=False, skipinitialspace=True)
    except FileNotFoundError:
        raise ChartError(f"{path}: not found") from None
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ChartError(f"{path}: not a CSV file ({str(exc).splitlines()[0]})") from None
    raw.columns = [str(c).strip() for c in raw.columns]
    if len(raw.columns) == 1 and ";" in raw.columns[0]:
        raise ChartError(f"{path}: one column {raw.columns[0][:40]!r}: the file looks separated by ';'; {fmt.what} "
                         "is comma-separated (CSV)")
    if raw.empty:
        raise ChartError(f"{path}: no rows: {fmt.what} gives one row per cell")
    return raw


def _given_units(raw: pd.DataFrame, path: Path, fmt: TableFormat) -> dict[str, str]:
    """quantity -> the unit its column names; ``ChartError`` for a quantity without a unit, twice, or unknown."""
    given: dict[str, str] = {}
    for column in raw.columns:
        quantity, unit = _split(column, fmt.quantities)
        if unit is not None:
            if quantity == "mass":
                quantity = "weight"
            if quantity in given:
                raise ChartError(f"{path}: {column}: {quantity} is given twice")
            given[quantity] = unit
        elif column in fmt.quantities or column in ("weight", "mass"):
            hint = _units_hint("weight" if column in ("weight", "mass") else column)
            raise ChartError(f"{path}: {column}: no unit given (name the column {hint})")
        elif column not in PLAIN:
            raise ChartError(f"{path}: {column}: not a column of {fmt.what} (harness.io.manual_chart)")
    return given


def _check_columns(given: dict[str, str], raw: pd.DataFrame, path: Path, fmt: TableFormat) -> None:
    """``ChartError`` for a required column missing, or one of the pair ``fmt.together`` without the other."""
    for need in fmt.required:
        if need not in given and need not in raw.columns:
            what = "the source of its numbers" if need == "source" else (need if need == "oat_c" else _units_hint(need))
            raise ChartError(f"{path}: missing column: {need} ({what})")
    if fmt.together and (fmt.together[0] in given) != (fmt.together[1] in given):
        raise ChartError(f"{path}: {fmt.together[1] if fmt.together[0] in given else fmt.together[0]}: give the "
                         "lift-off speed and the speed at 50 ft together (the chart's technique)")


def _numbers(raw: pd.DataFrame, column: str, path: Path) -> np.ndarray:
    """The column's values as floats; ``ChartError`` naming the first row that is not a number."""
    values: np.ndarray = pd.to_numeric(raw[column].str.strip(), errors="coerce").to_numpy(dtype=float)
    bad = np.nonzero(~np.isfinite(values))[0]
    if len(bad):
        row = int(bad[0])
        raise ChartError(f"{path}: row {row + 2}: {column}: {raw[column].iloc[row]!r} is not a number")
    return values


def _si_cells(raw: pd.DataFrame, given: dict[str, str], columns: dict[str, str], path: Path) -> dict[str, np.ndarray]:
    """The cells' columns in SI (``SI_NAME``), ``oat_c`` (within its physical range), ``flaps_deg`` and ``source``."""
    cells: dict[str, np.ndarray] = {}
    for quantity, column in columns.items():
        factor = QUANTITIES["mass" if column == "mass_kg" else quantity][given[quantity]]
        cells[SI_NAME[quantity]] = _numbers(raw, column, path) * factor
    cells["oat_c"] = _numbers(raw, "oat_c", path)
    low, high = PHYSICAL_RANGES["oat_c"]
    outside = np.nonzero((cells["oat_c"] < low) | (cells["oat_c"] > high))[0]
    if len(outside):
        row = int(outside[0])
        raise ChartError(f"{path}: row {row + 2}: oat_c: {raw['oat_c'].iloc[row].strip()} C lies outside the "
                         f"physical range {low:g}..{high:g} C")
    if "flaps_deg" in raw.columns:
        cells["flaps_deg"] = _numbers(raw, "flaps_deg", path)
    cells["source"] = raw["source"].str.strip().to_numpy()
    return cells


def _check_rows(frame: pd.DataFrame, columns: dict[str, str], path: Path, fmt: TableFormat) -> None:
    """``ChartError`` for a quantity of ``fmt.positive`` not positive, a row without a source, a cell given twice."""
    for quantity in fmt.positive:
        if quantity in columns:
            bad = np.nonzero(frame[SI_NAME[quantity]].to_numpy() <= 0.0)[0]
            if len(bad):
                raise ChartError(f"{path}: row {int(bad[0]) + 2}: {columns[quantity]}: must be positive")
    unsourced = np.nonzero(frame["source"].to_numpy() == "")[0]
    if len(unsourced):
        raise ChartError(f"{path}: row {int(unsourced[0]) + 2}: source: empty (every number names its source)")
    keys = [k for k in ("mass_kg", "pressure_altitude_m", "oat_c", "flaps_deg") if k in frame]
    again = np.nonzero(frame.duplicated(keys, keep="first").to_numpy())[0]
    if len(again):
        j = int(again[0])
        first = int(np.nonzero((frame[keys] == frame.iloc[j][keys]).all(axis=1).to_numpy())[0][0])
        named = {"mass_kg": "weight", "pressure_altitude_m": "pressure altitude", "oat_c": "OAT", "flaps_deg": "flaps"}
        raise ChartError(f"{path}: row {j + 2}: the cell of row {first + 2} ({', '.join(named[k] for k in keys)}) is "
                         "given twice: a chart has one number per cell")
