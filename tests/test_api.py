"""The public API as a user reads it: ``import harness`` and nothing else of the project.

Sources: ``make report``'s built-in case (c172_roll, 1043 kg, concrete, no wind) as the committed baseline holds
it (``results/baseline/cases.csv``, flown by the report) with the nightly's own tolerances for it
(``results/baseline/tolerances.toml``: |now - baseline| <= abs + rel |baseline|); ``harness hand --json`` for
the hand methods; the numpydoc layout (Parameters/Returns/Attributes sections) for the docstrings.
"""
import fnmatch
import inspect
import json
import pydoc
import tomllib
from pathlib import Path

import clirun
import matplotlib
import pandas as pd
import pytest

import harness

matplotlib.use("Agg")
BASELINE = Path(__file__).parent.parent / "results" / "baseline"
BUILTIN_CASE = "c172_roll, surface concrete, headwind_kt 0"        # the report's name of the built-in case


def test_every_public_name_is_in_all_and_documented_with_units():
    # the package's own modules and folders (imported on the way) are not the API
    folder = Path(harness.__file__).parent
    modules = {p.stem for p in folder.glob("*.py")}
    modules |= {p.name for p in folder.iterdir() if (p / "__init__.py").is_file()}
    assert sorted(harness.__all__) == sorted(n for n in dir(harness) if not n.startswith("_") and n not in modules)
    for name in harness.__all__:
        obj = getattr(harness, name)
        doc = inspect.getdoc(obj) or ""
        assert doc, name
        if inspect.isfunction(obj):
            assert "Parameters" in doc, f"harness.{name}: no Parameters section"
            assert "[" in doc, f"harness.{name}: no unit in its docstring"
        else:
            assert "Attributes" in doc, f"harness.{name}: no Attributes section"
    # what help(harness.fly) shows a user: the keywords with their units in their names, and the events
    text = pydoc.render_doc(harness.fly, renderer=pydoc.plaintext)
    for word in ("aircraft_root", "regulatory_wind", "case_timeout_s", "mass_kg", "Returns", "Run"):
        assert word in text, word


def test_hand_is_what_harness_hand_prints():
    """Two routes to the m-file's case by every hand method: harness.hand() and the command's JSON."""
    got = harness.hand(mass_kg=1100.0, oat_c=30.0).set_index("method")
    cli = clirun.run(["hand", "--set", "mass_kg=1100", "--set", "oat_c=30", "--json"])
    assert cli.returncode == 0, cli.stderr
    methods = json.loads(cli.stdout)["methods"]
    assert set(got.index) == set(methods)
    for m, r in methods.items():
        assert got.loc[m, "s_m"] == pytest.approx(r["s_m"], rel=1e-12)
        assert got.loc[m, "t_s"] == pytest.approx(r["t_s"], rel=1e-12)


def test_hand_and_any_frame_in_the_manuals_units():
    # the international foot (0.3048 m): the same distances in ft under s_ft; an unknown system named
    si, us = harness.hand(mass_lb=2000), harness.hand(mass_lb=2000, units="us")
    assert "s_ft" in us and "s_m" not in us
    assert list(us.s_ft) == pytest.approx(list(si.s_m / 0.3048), rel=1e-12)
    assert list(harness.in_units(si).s_ft) == list(us.s_ft) and harness.in_units(si, "si") is si
    with pytest.raises(ValueError, match="--units: 'imperial'"):
        harness.hand(units="imperial")


def test_bad_input_raises_a_value_error_naming_the_key():
    with pytest.raises(ValueError, match="mass_kg"):
        harness.hand(mass_kg=-5.0)
    with pytest.raises(ValueError, match="at least one axis"):
        harness.whatif({}, "c172m")


@pytest.fixture(scope="module")
def builtin():
    """The report's built-in case flown and reconciled through the public API alone."""
    run = harness.fly("c172_roll", mass_kg=1043.0, surface="concrete", headwind_mps=0.0)
    return run, harness.compare(run)


def _tolerance(figure, tolerances):
    for t in tolerances:
        if fnmatch.fnmatchcase(f"matrix/{figure}", t["figures"]):
            return t["rel"], t["abs"]
    raise AssertionError(f"no tolerance for {figure}")


@pytest.mark.jsbsim
def test_the_builtin_case_reproduces_the_reports_baseline(builtin):
    run, comparison = builtin
    assert run.status == "ok" and run.aircraft == "c172_roll"
    got = {}
    for event, e in run.events.items():
        if e and event != "brake_release":
            got[f"jsbsim_{event}.s_m"], got[f"jsbsim_{event}.t_s"] = e["s_m"], e["t_s"]
    for r in comparison.table.itertuples():
        if r.status == "ok":
            got[f"{r.method}({r.thrust_model}).s_m"], got[f"{r.method}({r.thrust_model}).t_s"] = r.s_m, r.t_s
    base = pd.read_csv(BASELINE / "cases.csv")
    base = base[(base["group"] == "matrix") & (base["case"] == BUILTIN_CASE)].set_index("figure")["value"]
    tolerances = tomllib.loads((BASELINE / "tolerances.toml").read_text())["tolerance"]
    rows = []
    for figure, value in base.items():
        if figure not in got:
            continue        # the report's own derived figures (static run-up, ...) are not the run's events
        rel, abs_ = _tolerance(figure, tolerances)
        rows.append({"figure": figure, "baseline": value, "api": got[figure], "diff": got[figure] - value,
                     "allowed": abs_ + rel * abs(value)})
    diffs = pd.DataFrame(rows)
    assert len(diffs) >= 20, diffs          # the six events' and every method's distance and time, (a) and (b)
    bad = diffs[diffs["diff"].abs() > diffs["allowed"]]
    assert bad.empty, "\n" + bad.to_string()
    # the properties a user reads: the same events
    assert run.ground_roll_m == run.events["liftoff"]["s_m"] and run.total_50ft_m == run.events["screen_50ft"]["s_m"]


@pytest.mark.jsbsim
def test_a_comparison_by_thrust_model_and_the_gap_budget(builtin):
    run, comparison = builtin
    matched = comparison.methods("jsbsim")
    assert {"eq5", "eq23", "euler", "ode"} <= set(matched.index)
    # the matched ODE (b) against JSBSim's v_LOF crossing: the gap budget's own total
    budget = comparison.gap_budget
    assert budget is not None and budget["ode_matched_m"] == pytest.approx(matched.loc["ode", "s_m"], rel=1e-9)
    assert budget["jsbsim_m"] == pytest.approx(run.events["v_lof_crossing"]["s_m"], rel=1e-9)


@pytest.mark.jsbsim
def test_run_plot_draws_speed_and_height_with_the_events(builtin):
    run, _ = builtin
    fig = run.plot()
    top, bottom = fig.axes
    assert top.get_xlabel() == "" and bottom.get_xlabel().startswith("distance from brake release [m]")
    marked = [line.get_xdata()[0] for line in top.lines if line.get_linestyle() == "-" and len(line.get_xdata()) == 2]
    assert any(x == pytest.approx(run.ground_roll_m) for x in marked)


def test_calibrate_refuses_a_chart_without_its_ground_roll_and_writes_nothing(tmp_path):
    """harness.calibrate checks its input before anything flies (harness.io.manual_chart: a missing column)."""
    chart = tmp_path / "row.csv"
    chart.write_text("pressure_altitude_ft,oat_c,weight_lb,total_50ft_ft,source\n0,15,2300,1525,test row\n")
    with pytest.raises(ValueError, match="missing column: ground_roll"):
        harness.calibrate("c172m", chart, "new", out=tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_a_part_of_harness_imports_without_the_api():
    """Every worker process imports ``harness`` first: the package loads its API on first use (PEP 562), so
    ``import harness.sim.units`` brings neither ``harness.api`` nor pandas (it cost 1.4 s a process, eagerly)."""
    import subprocess
    import sys
    code = "import sys, harness.sim.units; print('harness.api' in sys.modules, 'pandas' in sys.modules)"
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert got.stdout.split() == ["False", "False"]
    assert harness.fly.__module__ == "harness.api.takeoff"  # and loads it when asked
