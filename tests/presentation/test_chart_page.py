"""A model's errors against a chart, shaped as the manual's page (pressure altitude down,
OAT across, one grid per weight and quantity, a diverging colour scale centred on 0, the number in each cell).

The cells are made up here; each expected number is the one put in.
"""
import numpy as np
import pandas as pd
import pytest

from harness.presentation.chart_page import MIN_SCALE_PCT, chart_error_map_figure
from harness.reconcile.chart_cells import chart_pages

FT, LB = 0.3048, 0.45359237        # by definition


def _cells():
    rows = []
    for weight_lb in (2550.0, 2200.0):
        for pa_ft in (2000.0, 0.0, 1000.0):               # not in order: the page sorts them
            for oat in (0.0, 20.0, 40.0):
                ground = pa_ft / 1000.0 + oat / 10.0 + (100.0 if weight_lb == 2550.0 else 0.0)
                rows.append(dict(pressure_altitude_m=pa_ft * FT, oat_c=oat, mass_kg=weight_lb * LB,
                                 ground_roll_error_pct=ground, total_error_pct=-ground))
    return pd.DataFrame(rows)


def test_one_grid_per_weight_and_quantity_altitude_down_oat_across():
    pages = chart_pages(_cells())
    assert set(pages) == {(w, q) for w in (2200.0, 2550.0) for q in ("ground_roll_error_pct", "total_error_pct")}
    grid = pages[(2200.0, "ground_roll_error_pct")]
    assert list(grid.index) == [0.0, 1000.0, 2000.0] and list(grid.columns) == [0.0, 20.0, 40.0]
    assert grid.loc[1000.0, 40.0] == pytest.approx(1.0 + 4.0)
    assert pages[(2550.0, "total_error_pct")].loc[2000.0, 0.0] == pytest.approx(-(2.0 + 100.0))


def test_a_cell_given_twice_is_refused():
    cells = _cells()
    with pytest.raises(ValueError, match="is given twice"):
        chart_pages(pd.concat([cells, cells.iloc[[0]]]))


def test_a_model_within_a_few_tenths_is_not_painted_as_far_off():
    cells = _cells().assign(ground_roll_error_pct=0.2, total_error_pct=-0.3)
    fig = chart_error_map_figure(cells, "close")
    assert all(ax.get_images()[0].get_clim() == (-MIN_SCALE_PCT, MIN_SCALE_PCT) for ax in fig.axes if ax.get_title())


def test_each_panel_is_centred_on_zero_and_writes_its_numbers():
    cells = _cells()
    cells.loc[0, "ground_roll_error_pct"] = np.nan                 # a cell not flown
    fig = chart_error_map_figure(cells, "made-up model against a made-up chart")
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert len(panels) == 4
    for ax in panels:
        [image] = ax.get_images()
        lo, hi = image.get_clim()
        assert lo == -hi and hi >= MIN_SCALE_PCT
        texts = [t.get_text() for t in ax.texts]
        assert len(texts) == 9
    # the 2550 lb ground-roll panel: its scale reaches the +104 % cell, not squashed by another panel's
    heavy = next(ax for ax in panels if ax.get_title() == "ground roll, 2550 lb")
    assert heavy.get_images()[0].get_clim()[1] == pytest.approx(2.0 + 4.0 + 100.0)
    assert "-" in [t.get_text() for t in heavy.texts] and "+104.0" in [t.get_text() for t in heavy.texts]
    light = next(ax for ax in panels if ax.get_title() == "ground roll, 2200 lb")
    assert light.get_images()[0].get_clim()[1] == pytest.approx(2.0 + 4.0)   # its own largest, 2000 ft and 40 C
