"""The figures that set the hand methods side by side: the built-in case's ground roll per method and its
Euler convergence, the aircraft classes' error bands, the report's answer, a manual chart's error maps.

Each draws the numbers it is given (PNG bytes; the ``_figure`` variants return the Figure, for a caller that
inspects it).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import matplotlib.ticker
import numpy as np

from harness.io.output_units import axis_unit
from harness.presentation.canvas import MAX_WIDTH_IN, png, subplots
from harness.presentation.chart_page import chart_error_map_figure

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure
    from numpy.typing import NDArray

    from analytic.methods import GroundRoll


def ground_roll_bars(labels: Sequence[str], values_m: Sequence[float], colors: Sequence[str], poh_m: float,
                     title: str, system: str = "si") -> bytes:
    """s_G per method as bars, with the flight manual's figure as a line (PNG); ``system`` "us": in ft."""
    return png(ground_roll_bars_figure(labels, values_m, colors, poh_m, title, system))


def ground_roll_bars_figure(labels: Sequence[str], values_m: Sequence[float], colors: Sequence[str], poh_m: float,
                            title: str, system: str = "si") -> Figure:
    k, unit = axis_unit("_m", system)
    values_m, poh_m = [v * k for v in values_m], poh_m * k          # in the figure's unit from here
    fig, ax = subplots(figsize=(9, 4.5))
    x = np.arange(len(labels))
    ax.bar(x, values_m, color=colors)
    top = max(np.nanmax(values_m), poh_m)
    # headroom for the value labels: without it the tallest bar's label is cut at the frame
    ax.set_ylim(0.0, 1.12 * top)
    for xi, v in zip(x, values_m, strict=True):
        ax.annotate(f"{v:.0f}", (xi, v), xytext=(0, 2), textcoords="offset points", ha="center", va="bottom",
                    fontsize=8)
    ax.axhline(poh_m, color="black", ls="--", label=f"POH {poh_m:.0f} {unit}")
    ax.set_xticks(x, labels, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel(f"ground roll s_G [{unit}]")
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3, axis="y")
    return fig


def euler_convergence(steps_s: Sequence[float], rolls: Sequence[GroundRoll], reference: GroundRoll,
                      system: str = "si") -> tuple[bytes, NDArray[np.float64]]:
    """|Euler - reference ODE| against dt on log axes, with a first-order slope: (PNG, errors [m]).

    ``rolls``: Euler's ground roll at each step of ``steps_s`` [s] (``analytic.euler``); ``reference``: the
    reference ODE's (``analytic.ode_reference``).
    """
    fig, errors = euler_convergence_figure(steps_s, rolls, reference, system)
    return png(fig), errors


def euler_convergence_figure(steps_s: Sequence[float], rolls: Sequence[GroundRoll], reference: GroundRoll,
                             system: str = "si") -> tuple[Figure, NDArray[np.float64]]:
    """The figure and the errors [m]; ``system`` "us": the axis in ft."""
    k, unit = axis_unit("_m", system)
    ref = float(reference.s_m)
    errors = np.array([abs(float(roll.s_m) - ref) for roll in rolls])
    fig, ax = subplots(figsize=(6, 4.5))
    ax.loglog(steps_s, errors * k, "o-", label="Euler (Table 3), interpolated end")
    ax.loglog(steps_s, errors[0] * k * np.asarray(steps_s) / steps_s[0], "k--", lw=0.8,
              label="first order: error ~ dt")
    # one plain label per step flown; matplotlib's minor log labels (2x10^-2, 3x10^-2, ...) ran into each other
    ax.set_xticks(list(steps_s), [f"{dt:g}" for dt in steps_s])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("time step dt [s]")
    ax.set_ylabel(f"|s_G(Euler) - s_G(ODE)| [{unit}]")
    ax.set_title("Euler error against the step, built-in case (a)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig, errors


def chart_error_maps(cells: pd.DataFrame, title: str) -> bytes:
    """One aircraft's errors against its manual's chart as the manual's page: a heatmap per weight and quantity
    (ground roll, total over 50 ft), pressure altitude down, OAT across, each on its own scale centred on 0.

    ``cells`` is ``harness.reconcile.validate.cell_rows``'s frame; the panels are ``harness.presentation.chart_page``'s.
    """
    return png(chart_error_map_figure(cells, title))


def class_bands(table: pd.DataFrame, labels: Mapping[str, str] | None = None) -> bytes:
    """Each hand method's distance error band against JSBSim, per aircraft: (b) bars, (a) hollow bars.

    ``table`` is ``harness.reconcile.classes.bands``: one row per aircraft x method; three methods a row.
    ``labels``: how the panels name each method id (``analytic.LABELS``), else by its id.
    """
    labels = labels or {}
    methods = list(dict.fromkeys(table["method"]))
    aircraft = list(dict.fromkeys(table["aircraft"]))
    cols = min(3, len(methods))
    rows = -(-len(methods) // cols)
    fig, axes = subplots(rows, cols, figsize=(MAX_WIDTH_IN, rows * (0.42 * len(aircraft) + 1.9)), sharey=True,
                         squeeze=False)
    y = np.arange(len(aircraft))
    for ax, method in zip(axes.flat, methods, strict=False):     # the panels past the last method: hidden below
        part = table[table["method"] == method].set_index("aircraft").reindex(aircraft)
        for tag, offset, style in (("b", -0.15, dict(color="C0", lw=5)), ("a", 0.15, dict(color="C3", lw=2))):
            for k, (lo, hi) in enumerate(zip(part[f"{tag}_ds_min_pct"], part[f"{tag}_ds_max_pct"], strict=True)):
                if np.isfinite(lo):
                    ax.plot([lo, hi] if hi > lo else [lo - 0.05, hi + 0.05], [y[k] + offset] * 2,
                            solid_capstyle="butt", label=f"({tag})" if k == 0 else None, **style)
        ax.axvline(0.0, color="black", lw=0.8)
        ax.set_title(labels.get(method, method), fontsize=9)
        ax.set_xlabel("vs JSBSim [%]", fontsize=9)
        ax.grid(True, axis="x", alpha=0.3)
        ax.tick_params(labelsize=9)
        ax.set_yticks(y, aircraft, fontsize=9)
    for ax in list(axes.flat)[len(methods):]:
        ax.set_visible(False)
    axes[0, 0].invert_yaxis()
    axes[0, 0].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return png(fig)


def answer_bands(bands: pd.DataFrame, labels: Mapping[str, str], manual_name: str) -> bytes:
    """The report's answer as a picture: a row per method, its distance error bands on one axis [%].

    ``bands``: ``harness.report.answer.Answer.bands`` (distance rows are drawn): against JSBSim (b) thick, (a)
    thin; against the manual, where given, the same two hollow.
    """
    dist = bands[bands["quantity"] == "distance"]
    methods = list(dict.fromkeys(dist["method"]))
    fig, ax = subplots(figsize=(MAX_WIDTH_IN, 0.55 * len(methods) + 1.6), layout="constrained")
    y = np.arange(len(methods))
    styles = (("jsbsim", "jsbsim", -0.24, dict(color="C0", lw=6), "(b) vs JSBSim"),
              ("jsbsim", "document", -0.08, dict(color="C3", lw=2.5), "(a) vs JSBSim"),
              ("manual", "jsbsim", 0.08, dict(color="C0", lw=6, alpha=0.35), f"(b) vs {manual_name}"),
              ("manual", "document", 0.24, dict(color="C3", lw=2.5, alpha=0.35), f"(a) vs {manual_name}"))
    for basis, thrust, offset, style, label in styles:
        part = dist[(dist["basis"] == basis) & (dist["thrust_model"] == thrust)].set_index("method")
        shown = False
        for k, m in enumerate(methods):
            if m not in part.index or not np.isfinite(part.loc[m, "err_min_pct"]):
                continue
            lo, hi = float(part.loc[m, "err_min_pct"]), float(part.loc[m, "err_max_pct"])
            ax.plot([lo, hi] if hi > lo else [lo - 0.05, hi + 0.05], [y[k] + offset] * 2, solid_capstyle="butt",
                    label=None if shown else label, **style)
            shown = True
    ax.axvline(0.0, color="black", lw=0.8)
    ax.set_yticks(y, [labels.get(m, m) for m in methods], fontsize=9)
    ax.invert_yaxis()
    ax.set_xlabel("distance to v_LOF, error band [%]", fontsize=9)
    ax.grid(True, axis="x", alpha=0.3)
    ax.tick_params(labelsize=9)
    ax.legend(fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, frameon=False)
    return png(fig)
