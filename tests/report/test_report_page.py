"""The report's page as a reader meets it: a self-contained HTML page whose figures are PNGs with content, drawn at
the size shown and in the units asked for, opening with the answer's picture; rendered by headless Chromium.

Reads the small report (``tests/small_report.py``) the report's other tests read: nothing is flown or built again.
"""
import base64
import html
import re
from html.parser import HTMLParser

import browser
import matplotlib.image as mpimg
import numpy as np
import pytest
import small_report

import analytic
from harness.report import aircraft_classes
from harness.report.build import build_report
from harness.report.build import flights as report_flights
from harness.runner.flightcache import FlightCache

pytestmark = [pytest.mark.jsbsim, pytest.mark.usefixtures("own_method")]
CASES = small_report.CASES


class _Sources(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links = []
        self.images = []

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("src", "href", "action", "data"):
                self.links.append(value)
            if tag == "img" and name == "src":
                self.images.append(value)


def test_every_figure_is_a_png_with_content(built):
    rep, out = built
    names = {"time_histories", "forces", "thrust", "ground_roll", "euler_convergence", "density_altitude",
             "manual_sheet_c172m", "manual_sheet_c172_roll", "manual_sheet_c172p", "manual_sheet_c172s", "class_bands",
             "answer_bands"}
    assert set(rep.figures) == names
    for name in names:
        path = out / "figures" / f"{name}.png"
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        pixels = mpimg.imread(path)
        assert pixels.shape[0] > 200 and pixels.shape[1] > 200
        assert np.std(pixels[..., :3]) > 0.05     # not a blank canvas


def test_html_is_self_contained(built):
    page = (built[1] / "report.html").read_text()
    parser = _Sources()
    parser.feed(page)
    assert parser.images and all(link.startswith(("data:", "#")) for link in parser.links)
    text_only = re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]+", "", page)
    assert not re.search(r"(https?:)?//[\w.-]+\.\w", text_only)
    for src in parser.images:
        png = base64.b64decode(src.split(",", 1)[1], validate=True)
        assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_html_renders_in_headless_chromium_without_broken_images(built, tmp_path):
    images, broken = browser.images_in_page(built[1] / "report.html", tmp_path)
    assert images == len(built[0].figures)
    assert broken == 0
    shot = browser.screenshot(built[1] / "report.html", tmp_path)
    assert browser.drawn_rows(shot) > 200          # text, tables and figures, not a blank page


def test_every_figure_reads_at_the_size_shown(built):
    # no figure wider than the page's text column, no text below 9 pt as the page shows it
    from harness.presentation.canvas import SHOWN_WIDTH_PX, png_text_size
    for name, (_, png) in built[0].figures.items():
        width, smallest, shown_pt = png_text_size(png)
        assert width <= SHOWN_WIDTH_PX and shown_pt >= 9.0, (name, width, smallest, shown_pt)


def test_nothing_sticks_out_of_a_1280_px_window(built, tmp_path):
    # the 172M sea-level row was 1848 px wide; a table of many columns is shown transposed
    page_width, wide = browser.wider_than_window(built[1] / "report.html", tmp_path, width=1280)
    assert wide == [] and page_width <= 1280, wide


def test_the_answer_opens_the_report_as_a_picture_of_its_bands(built):
    """The answer's bands as a figure right under its title, before the table and any paragraph: a reader sees it
    before reading it. The picture is drawn from the answer's own bands (the same PNG again from them)."""
    from analytic import LABELS
    from harness.presentation import figures
    from harness.report import answer
    rep, out = built
    page = (out / "report.html").read_text()
    start = page.index(f"<h2>{html.escape(answer.TITLE)}</h2>")
    assert page.index("<img", start) < page.index("<table", start) < page.index("<p>", start)
    assert page.index("<img", start) == page.index("<img")            # the first figure of the page
    assert page.count(f"alt='{answer.FIGURE}'") == 1                    # not again under Figures
    png = (out / "figures" / f"{answer.FIGURE}.png").read_bytes()
    assert png == figures.answer_bands(rep.answer.bands, LABELS, rep.answer.manual_name)
    md = (out / "report.md").read_text()
    assert md.index(f"](figures/{answer.FIGURE}.png)") < md.index("| method |")


def test_the_reports_figures_in_us_units(built):
    """build_report(units="us") draws the figures in ft, kt and lbf (their cache key says so); the figures that
    return their Figure show the axes and the data scaled by the international foot (0.3048 m), the others are
    other PNGs than the SI ones. Drawn here from the small report's own runs: nothing flown again."""
    from harness.presentation import figures
    from harness.report import build, builtin_figures, core, regression
    rep, _ = built
    builtin = core.find_case(rep.results, *core.BUILTIN)
    si, us = (builtin_figures.figures_of(builtin, rep.results, system) for system in ("si", "us"))
    assert set(si) == set(us) and all(si[name][1] != us[name][1] for name in si)
    bars = {s: figures.ground_roll_bars_figure(["a", "b"], [300.0, 320.0], ["k", "k"], 264.0, "t", s)
            for s in ("si", "us")}
    assert bars["us"].axes[0].get_ylabel() == "ground roll s_G [ft]"
    heights = {s: [p.get_height() for p in bars[s].axes[0].patches] for s in bars}
    assert heights["us"] == pytest.approx([h / 0.3048 for h in heights["si"]], rel=1e-12)
    rolls = [analytic.euler(builtin.document, dt_s=dt) for dt in (0.1, 0.05)]
    fig, errors = figures.euler_convergence_figure([0.1, 0.05], rolls, analytic.ode_reference(builtin.document), "us")
    assert fig.axes[0].get_ylabel() == "|s_G(Euler) - s_G(ODE)| [ft]"
    assert list(fig.axes[0].get_lines()[0].get_ydata()) == pytest.approx(list(errors / 0.3048), rel=1e-12)
    planned = report_flights(CASES, True, aircraft_classes.CLASS_AIRCRAFT, None)
    keys = {u: build.report_key(planned, FlightCache(), regression.BASELINE, CASES, True,
                                aircraft_classes.CLASS_AIRCRAFT, u) for u in ("si", "us")}
    assert None not in keys.values() and keys["si"] != keys["us"]
    with pytest.raises(ValueError, match="--units: 'metric'"):
        build_report(CASES, units="metric")
