"""A model's errors against a manual's take-off chart, shaped as the manual's own page: a grid per weight.

The manual prints one grid per weight: pressure altitude down, outside air temperature across, a
distance in each cell. The cells come in as a frame with ``pressure_altitude_m``, ``oat_c``, ``mass_kg``
and one column per quantity's error [%]; the grids carry pressure altitudes and weights in the chart's
units (ft, lb), as printed. ``harness.presentation.chart_page`` draws them.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from harness.sim import units

#: error column -> what it is, as a panel names it
QUANTITIES: dict[str, str] = {"ground_roll_error_pct": "ground roll", "total_error_pct": "total over 50 ft"}


def chart_pages(cells: pd.DataFrame,
                quantities: Sequence[str] = tuple(QUANTITIES)) -> dict[tuple[float, str], pd.DataFrame]:
    """One grid per (weight [lb], error column): pressure altitude [ft] down (ascending), OAT [C] across.

    A cell the chart prints and the model did not fly (or could not) is NaN; each (altitude, OAT) appears once
    per weight (ValueError where a cell is given twice: a chart has one number per cell).
    """
    frame = cells.assign(pressure_altitude_ft=np.round(cells["pressure_altitude_m"] / units.FT_M, 3),
                         weight_lb=np.round(cells["mass_kg"] / units.LB_KG, 3))
    keys = ["weight_lb", "pressure_altitude_ft", "oat_c"]
    twice = frame.duplicated(keys)
    if twice.any():
        row = frame[twice].iloc[0]
        raise ValueError(f"chart: the cell {row.weight_lb:g} lb, {row.pressure_altitude_ft:g} ft, {row.oat_c:g} C "
                         "is given twice")
    pages = {}
    for weight, page in frame.groupby("weight_lb", sort=True):
        for quantity in quantities:
            grid = page.pivot(index="pressure_altitude_ft", columns="oat_c", values=quantity).sort_index()
            pages[(float(weight), quantity)] = grid.sort_index(axis=1)
    return pages
