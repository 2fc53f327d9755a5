"""The pages' figures (matplotlib, without pyplot, but for ``run_figure``), each returned as PNG bytes.

Every figure takes the numbers the analytic and harness APIs returned; none computes a result of its
own beyond what it plots. By what they show:

- ``run``: one JSBSim run, its time histories against the hand methods', its forces and thrust;
- ``methods``: the hand methods side by side: ground roll bars, Euler convergence, class and answer bands,
  a manual chart's error maps;
- ``whatif``: a what-if frame: distance against density altitude, small multiples, the flight-manual style
  chart, error maps, a sample's histograms and CDFs;
- ``nightly``: the nightly's trends.

The canvas and PNG encoding they share is ``harness.presentation.canvas``. Every figure is importable from
here too (``figures.ground_roll_bars``), and its family's module, with matplotlib, is imported when a figure is
first asked for: a report read whole from the cache draws nothing, and matplotlib's import was a third of
its time.
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

#: each name this package gives, by the module that holds it
_FROM = {
    "harness.presentation.canvas": ("DPI", "MAX_WIDTH_IN", "MIN_FONT_PT", "SHOWN_WIDTH_PX", "TEXT_KEY",
                                    "png_text_size"),
    "harness.presentation.figures.methods": ("answer_bands", "chart_error_maps", "class_bands", "euler_convergence",
                                             "euler_convergence_figure", "ground_roll_bars",
                                             "ground_roll_bars_figure"),
    "harness.presentation.figures.nightly": ("MAX_RUN_TICKS", "nightly_trends"),
    "harness.presentation.figures.run": ("EVENT_STYLE", "HandHistory", "forces_against_speed", "run_figure",
                                         "thrust_curves", "time_histories"),
    "harness.presentation.figures.whatif": ("ALONG", "MOST_LINES", "MOST_PANELS", "WHATIF_FIGURE_COLUMNS",
                                            "WHATIF_SERIES", "distance_vs_density_altitude", "sample_ecdfs",
                                            "sample_histograms", "whatif_distance_lines",
                                            "whatif_distance_lines_figure", "whatif_error_map",
                                            "whatif_manual_chart", "whatif_manual_chart_figure"),
}
_MODULE_OF = {name: module for module, names in _FROM.items() for name in names}

__all__ = [
    "ALONG", "DPI", "EVENT_STYLE", "MAX_RUN_TICKS", "MAX_WIDTH_IN", "MIN_FONT_PT", "MOST_LINES", "MOST_PANELS",
    "SHOWN_WIDTH_PX", "TEXT_KEY", "WHATIF_FIGURE_COLUMNS", "WHATIF_SERIES", "HandHistory", "answer_bands",
    "chart_error_maps", "class_bands", "distance_vs_density_altitude", "euler_convergence",
    "euler_convergence_figure", "forces_against_speed", "ground_roll_bars", "ground_roll_bars_figure",
    "nightly_trends", "png_text_size", "run_figure", "sample_ecdfs", "sample_histograms", "thrust_curves",
    "time_histories", "whatif_distance_lines", "whatif_distance_lines_figure", "whatif_error_map",
    "whatif_manual_chart", "whatif_manual_chart_figure",
]


def __getattr__(name: str) -> Any:
    """A figure (or a constant of the canvas) from its family's module, imported now."""
    if name not in _MODULE_OF:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_MODULE_OF[name]), name)
    globals()[name] = value        # asked once
    return value


def __dir__() -> list[str]:
    return __all__


if TYPE_CHECKING:
    from harness.presentation.canvas import (
        DPI,
        MAX_WIDTH_IN,
        MIN_FONT_PT,
        SHOWN_WIDTH_PX,
        TEXT_KEY,
        png_text_size,
    )
    from harness.presentation.figures.methods import (
        answer_bands,
        chart_error_maps,
        class_bands,
        euler_convergence,
        euler_convergence_figure,
        ground_roll_bars,
        ground_roll_bars_figure,
    )
    from harness.presentation.figures.nightly import MAX_RUN_TICKS, nightly_trends
    from harness.presentation.figures.run import (
        EVENT_STYLE,
        HandHistory,
        forces_against_speed,
        run_figure,
        thrust_curves,
        time_histories,
    )
    from harness.presentation.figures.whatif import (
        ALONG,
        MOST_LINES,
        MOST_PANELS,
        WHATIF_FIGURE_COLUMNS,
        WHATIF_SERIES,
        distance_vs_density_altitude,
        sample_ecdfs,
        sample_histograms,
        whatif_distance_lines,
        whatif_distance_lines_figure,
        whatif_error_map,
        whatif_manual_chart,
        whatif_manual_chart_figure,
    )
