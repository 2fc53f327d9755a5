"""A what-if grid of any size draws figures a person reads.

A four-axis grid (mass 900:1040:35, OAT 0:40:10, concrete and grass, headwind 0/3/6: 150
cases) drew six panels under a 30-entry legend that covered them, with 10 colours over 30 lines, and a
2000-case grid warned "Tight layout not applied". The frames here are what ``run_cases`` returns, with
distances from Eq. (5)'s proportionality s ~ m^2 / (rho (T - D)) (section 8): the figures' layout, not
the numbers, is under test. Each check is also run on a figure drawn the old way (a negative control).
"""
import warnings
from itertools import product

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from analytic import (
    LABELS,
    atmosphere,
)
from harness.presentation import canvas
from harness.presentation.figures import whatif as figures

SERIES = [(m, tm) for m, tm, _ in figures.WHATIF_SERIES] + [("jsbsim_screen_50ft", "jsbsim")]


def grid_frame(axes):
    """One row per case x series, as ``whatif.run_cases`` gives them, over the product of ``axes``."""
    rows = []
    for values in product(*axes.values()):
        case = dict(zip(axes, values, strict=True))
        pa, oat = case.get("pressure_altitude_m", 0.0), case.get("oat_c", 15.0)
        rho = float(atmosphere.density_kgm3(pa, oat))
        mu = 0.05 if case.get("surface") == "grass" else 0.02
        s = 300.0 * (case.get("mass_kg", 1043.0) / 1043.0) ** 2 * (1.225 / rho) * (1.0 + 5.0 * (mu - 0.02))
        s *= (1.0 - case.get("headwind_mps", 0.0) / 28.6) ** 2
        base = dict(case, pressure_altitude_m=pa, oat_c=oat,
                    density_altitude_m=float(atmosphere.density_altitude_m(rho)), status="ok")
        rows += [dict(base, method=m, thrust_model=tm, s_m=s * (1.0 + 0.01 * k), t_s=s / 15.0)
                 for k, (m, tm) in enumerate(SERIES)]
    frame = pd.DataFrame(rows)
    frame.attrs["axes"] = list(axes)
    return frame


ISSUE_GRID = {"mass_kg": [900.0, 935.0, 970.0, 1005.0, 1040.0], "oat_c": [0.0, 10.0, 20.0, 30.0, 40.0],
              "surface": ["concrete", "grass"], "headwind_mps": [0.0, 3.0, 6.0]}


def drawn_lines(ax):
    return [line for line in ax.get_lines() if len(line.get_xdata())]


def legend_over_data(fig):
    """The axes a legend of the figure covers (their drawn extents overlap)."""
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    return [ax for leg in legends for ax in fig.axes
            if leg.get_window_extent(renderer).overlaps(ax.get_window_extent(renderer))]


def test_the_issues_four_axis_grid_draws_few_lines_a_colour_each_and_a_legend_outside():
    frame = grid_frame(ISSUE_GRID)
    assert frame["mass_kg"].nunique() * frame["oat_c"].nunique() * 2 * 3 == 150
    fig = figures.whatif_distance_lines_figure(frame, list(ISSUE_GRID), LABELS)
    for ax in fig.axes:
        lines = drawn_lines(ax)
        assert 0 < len(lines) <= figures.MOST_LINES
        colours = [matplotlib.colors.to_hex(line.get_color()) for line in lines]
        assert len(set(colours)) == len(colours)                       # none repeated
        assert len(ax.collections) == len(lines)                        # a band under each line
    (legend,) = fig.legends
    assert len(legend.get_texts()) <= figures.MOST_LINES + 1
    assert legend_over_data(fig) == []
    # what is not drawn is stated: the held values and what the band spans
    assert fig.get_suptitle() == ("lines at surface = concrete, headwind_mps = 3; "
                                  "band: the range over surface, headwind_mps")
    assert legend.get_title().get_text() == "mass_kg"
    plt.close(fig)


def test_a_band_spans_the_distance_over_the_axes_held():
    # at each x, the band's edges are the shortest and longest distance over surface x wind for that mass
    frame = grid_frame(ISSUE_GRID)
    ok = frame[(frame.method == "jsbsim_liftoff")]
    _, _, held, drawn = figures._lines_and_bands(ok, "density_altitude_m", "mass_kg", ["surface", "headwind_mps"])
    assert held == {"surface": "concrete", "headwind_mps": 3.0}
    for mass, _xs, s, _xb, lo, hi in drawn:
        mine = ok[ok.mass_kg == mass]
        assert np.allclose(lo, mine.groupby("density_altitude_m")["s_m"].min().to_numpy())
        assert np.allclose(hi, mine.groupby("density_altitude_m")["s_m"].max().to_numpy())
        assert np.all((lo <= s) & (s <= hi))


def test_the_legend_check_sees_the_old_legend_over_the_panels():
    # the figure as before: a line per combination of the other axes, the legend inside the first panel
    frame = grid_frame(ISSUE_GRID)
    fig, panels = plt.subplots(2, 3, figsize=(canvas.MAX_WIDTH_IN, 7.0), sharex=True, sharey=True)
    ok = frame[frame.method == "jsbsim_liftoff"]
    for k, (combination, part) in enumerate(ok.groupby(["mass_kg", "surface", "headwind_mps"])):
        panels[0, 0].plot(part["density_altitude_m"], part["s_m"], "o-", color=f"C{k % 10}", label=str(combination))
    panels[0, 0].legend(fontsize=8, loc="upper left")
    assert len(drawn_lines(panels[0, 0])) == 30 > figures.MOST_LINES
    assert legend_over_data(fig) != []
    plt.close(fig)


@pytest.mark.parametrize("n_masses", [20, 100])
def test_a_2000_or_10000_case_grid_lays_out_without_a_warning(n_masses):
    # the bench's grid (bench/bench_whatif_memory.py): masses x OAT (10) x surface (2) x wind (5)
    axes = {"mass_kg": list(np.arange(900.0, 900.0 + 2 * n_masses, 2.0)), "oat_c": list(np.arange(-5.0, 45.0, 5.0)),
            "surface": ["concrete", "grass"], "headwind_mps": [-2.0, 0.0, 2.0, 4.0, 6.0]}
    frame = grid_frame(axes)
    with warnings.catch_warnings():
        warnings.simplefilter("error")             # "Tight layout not applied" and its kind fail here
        fig = figures.whatif_distance_lines_figure(frame, list(axes), LABELS)
        png = canvas.png(fig)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    fig = figures.whatif_distance_lines_figure(frame, list(axes), LABELS)
    assert fig.legends[0].get_title().get_text() == f"mass_kg ({figures.MOST_LINES} of its {n_masses} values)"
    assert legend_over_data(fig) == []
    plt.close(fig)


def test_the_flight_manual_chart_holds_three_panels_and_six_altitudes_at_most():
    axes = {"pressure_altitude_m": list(np.arange(0.0, 2500.0, 152.4)), "oat_c": [0.0, 10.0, 20.0, 30.0, 40.0],
            "mass_kg": list(np.arange(900.0, 1100.0, 10.0)), "surface": ["concrete", "grass"]}
    frame = grid_frame(axes)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig = figures.whatif_manual_chart_figure(frame, list(axes))
        fig.canvas.draw()
    assert len(fig.axes) == 2 * figures.MOST_PANELS
    masses = [ax.get_title() for ax in fig.axes[:figures.MOST_PANELS]]
    assert masses[0].endswith(", 900 kg") and masses[-1].endswith(", 1090 kg")     # the lightest and heaviest
    for ax in fig.axes:
        assert len(drawn_lines(ax)) == figures.MOST_LINES
    assert legend_over_data(fig) == []
    assert fig.get_suptitle() == "surface = concrete, 3 of 20 masses"
    plt.close(fig)


def test_spread_values_keep_the_ends_and_never_repeat():
    assert figures._spread_values([3, 1, 2]) == [1, 2, 3]
    picked = figures._spread_values(list(range(100)), 6)
    assert picked[0] == 0 and picked[-1] == 99 and len(picked) == 6 and picked == sorted(set(picked))


def test_us_units_draw_the_same_lines_in_ft_and_lb():
    # the international foot (0.3048 m) and pound (0.45359237 kg): the same points, scaled, and the axes say so
    axes = {"pressure_altitude_m": [0.0, 609.6, 1219.2], "oat_c": [0.0, 20.0, 40.0], "mass_kg": [900.0, 1043.0]}
    frame = grid_frame(axes)
    si = figures.whatif_manual_chart_figure(frame, list(axes))
    us = figures.whatif_manual_chart_figure(frame, list(axes), "us")
    for a, b in zip(si.axes, us.axes, strict=True):
        for la, lb in zip(drawn_lines(a), drawn_lines(b), strict=True):
            np.testing.assert_allclose(lb.get_ydata(), np.asarray(la.get_ydata()) / 0.3048, rtol=1e-12)
    assert us.axes[0].get_ylabel() == "distance [ft]" and si.axes[0].get_ylabel() == "distance [m]"
    assert us.axes[0].get_title().endswith(", 1984 lb") and si.axes[0].get_title().endswith(", 900 kg")
    lines_si = figures.whatif_distance_lines_figure(frame, list(axes), LABELS)
    lines_us = figures.whatif_distance_lines_figure(frame, list(axes), LABELS, "us")
    first_si, first_us = drawn_lines(lines_si.axes[0])[0], drawn_lines(lines_us.axes[0])[0]
    np.testing.assert_allclose(first_us.get_xdata(), np.asarray(first_si.get_xdata()) / 0.3048, rtol=1e-12)
    np.testing.assert_allclose(first_us.get_ydata(), np.asarray(first_si.get_ydata()) / 0.3048, rtol=1e-12)
    assert lines_us.axes[3].get_xlabel() == "density altitude [ft]"
    assert lines_si.axes[3].get_xlabel() == "density altitude [m]"
    for fig in (si, us, lines_si, lines_us):
        plt.close(fig)
