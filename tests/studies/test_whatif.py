"""``harness whatif``: grids, density altitude, every case written.

Sources: the ICAO standard atmosphere (ICAO Doc 7488; a density altitude is the ISA height of
that density), the document's section 8 trends (the roll grows with pressure altitude, OAT
and mass), and `harness run` itself for the equality of a grid with single runs.
"""
import json
import sys

import clirun
import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analytic import atmosphere
from harness.studies.grid import grid_cases, parse_grid, parse_spec


@pytest.mark.parametrize("spec, values", [
    ("0,500,1000", [0.0, 500.0, 1000.0]),
    ("0:1000:500", [0.0, 500.0, 1000.0]),     # stop on the grid: included
    ("0:1000:300", [0.0, 300.0, 600.0, 900.0]),  # stop off the grid: not reached
    ("0.1:0.3:0.1", [0.1, 0.2, 0.3]),         # decimal steps land on the stop
    ("7", [7.0]),
])
def test_grid_specs(spec, values):
    assert parse_spec("pressure_altitude_m", spec) == pytest.approx(values)


@pytest.mark.parametrize("item, message", [
    ("pressure_altitude_m=0:100", "--grid pressure_altitude_m: a range is start:stop:step"),
    ("oat_c=10:0:5", "--grid oat_c: need start <= stop and step > 0"),
    ("oat_c=0:10:0", "--grid oat_c: need start <= stop and step > 0"),
    ("mass_kg=heavy", "--grid mass_kg: values must be numbers"),
    ("surface=grass,ice_rink", "--grid surface: unknown surface(s) ice_rink"),
    ("cd0=0.03", "--grid cd0: not a grid key"),
    ("oat_c", "expected KEY=SPEC"),
])
def test_bad_grid_exits_2_naming_the_axis(tmp_path, item, message):
    got = clirun.run(["whatif", "--grid", item, "--out", str(tmp_path)])
    assert got.returncode == 2 and message in got.stderr and "Traceback" not in got.stderr


def test_density_altitude_needs_no_pressure_altitude_axis():
    with pytest.raises(ValueError, match="density_altitude_m: give it or pressure_altitude_m"):
        parse_grid(["density_altitude_m=0,1000", "pressure_altitude_m=0"])


@settings(max_examples=200, deadline=None)
@given(da=st.floats(-500.0, 4000.0), oat=st.floats(-40.0, 50.0))
def test_pressure_altitude_for_a_density_altitude(da, oat):
    # the pressure altitude found gives, at that OAT, the ISA density of the density altitude; where no pressure
    # altitude of the model's range (-610 .. 11 000 m) gives that density at that OAT (density falls with
    # altitude, so the range's two ends bracket every answer), it is refused, not extrapolated
    target = atmosphere.isa_density_kgm3(da)
    if not atmosphere.density_kgm3(11000.0, oat) <= target <= atmosphere.density_kgm3(-610.0, oat):
        with pytest.raises(ValueError, match=r"pressure_altitude_m .*must lie in"):
            atmosphere.pressure_altitude_for_density_m(da, oat)
        return
    pa = atmosphere.pressure_altitude_for_density_m(da, oat)
    assert atmosphere.density_kgm3(pa, oat) == pytest.approx(atmosphere.isa_density_kgm3(da), rel=1e-10)
    assert atmosphere.density_altitude_m(atmosphere.density_kgm3(pa, oat)) == pytest.approx(da, abs=1e-3)


def test_density_altitude_alone_is_isa():
    [(_given, keys)] = grid_cases({"density_altitude_m": [1500.0]}, {})
    assert keys["pressure_altitude_m"] == 1500.0
    assert keys["oat_c"] == pytest.approx(15.0 - 6.5 * 1.5)


@pytest.mark.jsbsim
def test_density_altitude_reaches_jsbsim(tmp_path):
    # JSBSim's air at brake release has the ISA density of the grid's density altitude, within 0.1 %
    from harness.studies.whatif import run_grid
    frame = run_grid("c172m", {"density_altitude_m": [0.0, 1500.0, 2400.0]}, {"oat_c": 30.0}, processes=2)
    rows = frame[frame.method == "jsbsim_liftoff"]
    for rho, da in zip(rows.rho_kgm3, (0.0, 1500.0, 2400.0), strict=True):     # JSBSim's air at brake release
        assert rho == pytest.approx(float(atmosphere.isa_density_kgm3(da)), rel=1e-3)
    assert list(rows.density_altitude_m) == pytest.approx([0.0, 1500.0, 2400.0], abs=0.5)


@pytest.mark.jsbsim
def test_a_2x2_grid_equals_four_runs(tmp_path):
    got = clirun.run(["whatif", "--grid", "mass_kg=950,1043", "--grid", "surface=concrete,grass",
                                "--out", str(tmp_path / "wi")])
    assert got.returncode == 0, got.stderr
    frame = pd.read_csv(tmp_path / "wi" / "whatif.csv")
    for mass in (950, 1043):
        for surface in ("concrete", "grass"):
            out = tmp_path / f"run_{mass}_{surface}"
            single = clirun.run(["run", "--aircraft", "c172m", "--set", f"mass_kg={mass}", "--set",
                                           f"surface={surface}", "--out", str(out)])
            assert single.returncode == 0, single.stderr
            events = json.loads((out / "events.json").read_text())
            row = frame[(frame.mass_kg == mass) & (frame.surface == surface) & (frame.method == "jsbsim_liftoff")]
            # a reset FDM against a fresh load: 1e-7 relative (docs/accuracy.md, JSBSim's reset)
            assert float(row.s_m.iloc[0]) == pytest.approx(events["liftoff"]["s_m"], rel=1e-6)
    assert set(frame.method) >= {"jsbsim_v_lof_crossing", "jsbsim_liftoff", "jsbsim_screen_50ft", "eq5", "eq23",
                                 "euler", "ode23", "ode", "eq15"}
    assert set(frame.thrust_model) >= {"document", "jsbsim"}


@pytest.mark.jsbsim
def test_trends_and_flight_manual_tables(tmp_path):
    # section 8: the roll grows with pressure altitude, OAT and mass
    got = clirun.run(["whatif", "--grid", "pressure_altitude_m=0:1200:1200", "--grid", "oat_c=0,30",
                                "--grid", "mass_kg=950,1043", "--units", "us", "--out", str(tmp_path)])
    assert got.returncode == 0, got.stderr
    # whatif.csv in ft and lb: back into SI by the international foot and pound, the grid's own values again
    f = pd.read_csv(tmp_path / "whatif.csv")
    assert {"s_ft", "mass_lb", "pressure_altitude_ft"} <= set(f.columns) and "s_m" not in f
    f = f.assign(pressure_altitude_m=(f.pressure_altitude_ft * 0.3048).round(6),
                 mass_kg=(f.mass_lb * 0.45359237).round(6), s_m=f.s_ft * 0.3048)
    lof = f[f.method == "jsbsim_liftoff"].set_index(["pressure_altitude_m", "oat_c", "mass_kg"])["s_m"]
    for pa in (0.0, 1200.0):
        for oat in (0.0, 30.0):
            assert lof[(pa, oat, 1043.0)] > lof[(pa, oat, 950.0)]
        for m in (950.0, 1043.0):
            assert lof[(pa, 30.0, m)] > lof[(pa, 0.0, m)]
    for oat in (0.0, 30.0):
        for m in (950.0, 1043.0):
            assert lof[(1200.0, oat, m)] > lof[(0.0, oat, m)]
    md = (tmp_path / "whatif.md").read_text()
    assert f"JSBSim ground roll (lift-off) [ft], mass_lb = {1043 / 0.45359237:.6g}" in md
    assert "| pressure altitude [ft] |" in md
    # the table's cell is the CSV's distance in feet
    s_ft = lof[(1200.0, 30.0, 1043.0)] / 0.3048
    assert f"{s_ft:.0f}" in md or f"{s_ft:.1f}" in md
    page = (tmp_path / "whatif.html").read_text()
    assert "<table>" in page and page.count("<img") == 3 and "http" not in page
    import matplotlib.image as mpimg

    from harness.presentation.canvas import SHOWN_WIDTH_PX, png_text_size
    # the distance against density altitude (small multiples), the flight-manual chart, the error maps:
    # each drawn, and its smallest text at least 9 pt as the page shows it
    for i in (0, 1, 2):
        assert mpimg.imread(tmp_path / f"whatif_{i}.png").std() > 0.01
        width, _, shown_pt = png_text_size((tmp_path / f"whatif_{i}.png").read_bytes())
        assert width <= SHOWN_WIDTH_PX and shown_pt >= 9.0, (i, width, shown_pt)
    # the page opens with the answer: its bands are whatif.csv's, recomputed here
    from analytic import LABELS
    from harness.report import answer
    assert md.split("\n## ")[1].startswith(answer.TITLE)
    axes = ["pressure_altitude_m", "oat_c", "mass_kg"]
    cross = f[f.method == "jsbsim_v_lof_crossing"].set_index(axes)
    for m in ("eq5", "eq23", "ode"):
        mine = f[(f.method == m) & (f.thrust_model == "jsbsim")].set_index(axes)
        d = 100.0 * (mine["s_m"] / cross["s_m"].reindex(mine.index) - 1.0)
        t = 100.0 * (mine["t_s"] / cross["t_s"].reindex(mine.index) - 1.0)
        digits = 2 if m == "ode" else 1
        assert f"| {LABELS[m]} | {d.min():+.{digits}f} to {d.max():+.{digits}f} | {t.min():+.{digits}f} to " \
               f"{t.max():+.{digits}f} |" in md
    import browser
    page_width, wide = browser.wider_than_window(tmp_path / "whatif.html", tmp_path, width=1280)
    assert wide == [] and page_width <= 1280, wide


@pytest.mark.jsbsim
def test_a_grid_that_cannot_all_fly_writes_every_case(tmp_path):
    # mu 0.4 flies but never lifts off (a mass the aircraft cannot fly is refused before anything flies)
    got = clirun.run(["whatif", "--grid", "mass_kg=1000,1043", "--grid", "mu=0.02,0.4", "--out", str(tmp_path)])
    assert got.returncode == 1
    f = pd.read_csv(tmp_path / "whatif.csv")
    assert len(f[f.method.isin(["failed", "jsbsim_liftoff"])]) == 4          # every case has its row
    stuck = f[(f.mu == 0.4) & (f.method == "jsbsim_liftoff")]
    assert len(stuck) == 2 and stuck.status.iloc[0].startswith("not reached; no lift-off")
    assert np.isnan(stuck.s_m).all()
    assert (f[(f.mu == 0.02) & (f.method == "jsbsim_liftoff")].status == "ok").all()
    md = (tmp_path / "whatif.md").read_text()
    assert "## Failed cases" in md and md.count("\n- mass_kg") == 2
    # and said where a shell sees it: one line on stderr, the first case and how many more
    lines = got.stderr.strip().splitlines()
    assert len(lines) == 1 and "2 of 4 cases failed; mass_kg = 1000.0, mu = 0.4: not reached" in lines[0], lines
    assert "1 more" in lines[0]


@pytest.fixture(scope="module")
def density_grid():
    """A 12-case c172m grid: density altitude x mass x headwind, the frame ``run_grid`` gives."""
    from harness.studies.whatif import run_grid
    return run_grid("c172m", {"density_altitude_m": [0.0, 1200.0, 2400.0], "mass_kg": [950.0, 1043.0],
                              "headwind_mps": [0.0, 2.57]}, {}, processes=2)


@pytest.mark.jsbsim
def test_sensitivities_beside_the_rules_of_thumb(density_grid):
    # fitted over the grid: the distance grows with density altitude and mass, falls with headwind;
    # the matched ODE (b) follows JSBSim's distance to v_R within a tenth of each sensitivity
    from harness.report.whatif import sensitivities
    s = sensitivities(density_grid).set_index("axis")
    assert s.loc["per 1000 ft of density altitude", "JSBSim lift-off [%]"] > 0
    assert s.loc["per 100 kg", "JSBSim lift-off [%]"] > 0 and s.loc["per kt of headwind", "JSBSim lift-off [%]"] < 0
    for axis in s.index:
        jsb, ode = s.loc[axis, "JSBSim to v_R [%]"], s.loc[axis, "ODE (b) [%]"]
        assert abs(ode - jsb) < 0.1 * abs(jsb), axis
    assert "s ~ m^2, section 8" in s.loc["per 100 kg", "rule of thumb"]


@pytest.mark.jsbsim
def test_the_figures_drawn_in_forked_children_are_the_figures_drawn_here(density_grid):
    # the page's figures drawn while the tables are made: the same PNG bytes as drawn one after another in
    # this process, in the same order (no flight-manual chart: the grid has no pressure altitude and OAT axes)
    from harness.report import whatif as sections
    here = sections.whatif_figures(density_grid)          # a frame given: drawn in this process
    apart = sections.whatif_figures(sections.start_whatif_figures(density_grid, processes=2))
    assert list(here) == [sections.DISTANCE_LINES, sections.ERROR_MAP]
    assert list(apart) == list(here) and all(apart[c] == here[c] for c in here)


@pytest.mark.jsbsim
def test_a_whatif_imports_what_its_figures_need_while_its_worker_flies(tmp_path, monkeypatch):
    # a module put first among those the figures import records the thread that imports it and the workers
    # alive then: the imports-ahead thread, the worker forked before it started and still flying the other case
    import harness
    from harness.report import whatif as sections
    monkeypatch.syspath_prepend(str(tmp_path))
    (tmp_path / "ahead_probe.py").write_text("import multiprocessing, threading\n"
                                             "THREAD = threading.current_thread().name\n"
                                             "WORKERS = len(multiprocessing.active_children())\n")
    named = list(sections.FIGURE_MODULES)
    monkeypatch.setattr(sections, "FIGURE_MODULES", ["ahead_probe", *named])
    monkeypatch.delitem(sys.modules, "ahead_probe", raising=False)
    got = harness.whatif({"mass_kg": [1000.0, 1043.0]}, "c172_roll", processes=1, use_cache=False)
    probe = sys.modules.pop("ahead_probe")
    assert (probe.THREAD, probe.WORKERS) == ("harness-imports-ahead", 1)
    # and the modules named are there (an import that fails on the thread fails in silence)
    assert named and all(name in sys.modules for name in named)
    assert list(got.figures) == [sections.DISTANCE_LINES, sections.ERROR_MAP]


@pytest.mark.jsbsim
def test_keep_timehistories_writes_each_case(tmp_path):
    got = clirun.run(["whatif", "--grid", "mass_kg=950,1043", "--keep-timehistories", "--out", str(tmp_path)])
    assert got.returncode == 0, got.stderr
    for i, mass in enumerate((950.0, 1043.0)):
        run = json.loads((tmp_path / "runs" / f"case{i:05d}" / "run.json").read_text())
        assert run["conditions"]["mass_kg"] == mass
        assert (tmp_path / "runs" / f"case{i:05d}" / "timehistory.csv").stat().st_size > 10_000


class _Terminal:
    """A stderr that says it is a terminal, and keeps what is written to it."""

    def __init__(self, tty):
        self.tty, self.text = tty, []

    def isatty(self):
        return self.tty

    def write(self, s):
        self.text.append(s)

    def flush(self):
        pass


@pytest.mark.jsbsim
@pytest.mark.parametrize("tty", [True, False])
def test_progress_bar_on_a_terminal_only(monkeypatch, tty):
    from harness.studies import whatif
    terminal = _Terminal(tty)
    monkeypatch.setattr(sys, "stderr", terminal)
    monkeypatch.setattr(whatif, "PROGRESS_AFTER_S", 0.0)
    whatif.run_grid("c172m", {"mass_kg": [950.0, 1000.0, 1043.0]}, {}, processes=2)
    shown = "".join(terminal.text)
    if tty:
        assert "c172m what-if" in shown and "3/3" in shown
    else:
        assert shown == ""
