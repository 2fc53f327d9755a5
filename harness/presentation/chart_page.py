"""A model's errors against a manual's take-off chart, drawn as the manual's own page.

The manual prints one grid per weight: pressure altitude down, outside air temperature across, a
distance in each cell. ``harness.reconcile.chart_cells.chart_pages`` shapes a model's error in % the same
way, one grid per weight and quantity (ground roll, total over 50 ft); ``chart_error_map_figure`` draws
each grid as a heatmap on a diverging colour scale centred on 0 (blue short of the chart, red beyond it),
the error written in its cell, so that c172_roll's +100 % and c172m's ±3 % each read on their own scale,
not squashed on one axis. Pressure altitudes and weights are shown in the chart's units (ft, lb), as printed.
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from harness.presentation.canvas import subplots
from harness.reconcile.chart_cells import QUANTITIES, chart_pages

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: the colour scale's half range never below this [%]: a model within a few tenths is not painted as far off
MIN_SCALE_PCT = 5.0


def _scale(values: np.ndarray) -> float:
    finite = np.abs(values[np.isfinite(values)])
    return max(MIN_SCALE_PCT, float(finite.max()) if finite.size else 0.0)


def chart_error_map_figure(cells: pd.DataFrame, title: str,
                           quantities: Mapping[str, str] = QUANTITIES) -> Figure:
    """The error grids of ``chart_pages`` as heatmaps, a row per weight and a column per quantity.

    Each panel's colour scale is symmetric about 0 (``vmin = -vmax``, at least ``MIN_SCALE_PCT``), each cell
    holds its error as text ("+2.1"), a cell not flown shows "-".
    """
    pages = chart_pages(cells, tuple(quantities))
    weights = sorted({w for w, _ in pages})
    fig, axes = subplots(len(weights), len(quantities), squeeze=False,
                         figsize=(4.6 * len(quantities), 0.9 + 0.45 * max(len(g) for g in pages.values())
                                  * len(weights) + 0.6 * len(weights)))
    for i, weight in enumerate(weights):
        for j, (quantity, name) in enumerate(quantities.items()):
            ax, grid = axes[i][j], pages[(weight, quantity)]
            values = grid.to_numpy(dtype=float)
            bound = _scale(values)
            image = ax.imshow(values, cmap="RdBu_r", vmin=-bound, vmax=bound, aspect="auto")
            for (r, c), v in np.ndenumerate(values):
                text = f"{v:+.1f}" if np.isfinite(v) else "-"
                dark = np.isfinite(v) and abs(v) > 0.6 * bound
                ax.text(c, r, text, ha="center", va="center", fontsize=8, color="white" if dark else "black")
            ax.set_xticks(range(len(grid.columns)), [f"{c:g}" for c in grid.columns], fontsize=8)
            ax.set_yticks(range(len(grid.index)), [f"{p:g}" for p in grid.index], fontsize=8)
            ax.set_xlabel("OAT [C]", fontsize=9)
            ax.set_ylabel("pressure altitude [ft]", fontsize=9)
            ax.set_title(f"{name}, {weight:g} lb", fontsize=9)
            bar = fig.colorbar(image, ax=ax)
            bar.set_label("model vs chart [%]", fontsize=8)
            bar.ax.tick_params(labelsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return fig
