"""``harness nightly`` and ``harness history``: baseline, tolerances, invariants, JUnit, the history they keep
(the database itself: tests/io/test_history.py).

Sources: the command's exit codes (docs/commands/nightly.md: 0 within tolerance, 1 moved or broken, 2 cannot run), the
JUnit XML schema as CI systems read it (testsuite counts, ``<failure>``), and the runs themselves: a
figure moved by this test is the figure that must be named.
"""
import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import ci_recipes
import clirun
import numpy as np
import pandas as pd
import pytest

from harness.io import history
from harness.io.junit import junit_xml
from harness.regression.nightly import Check, what_changed
from harness.regression.suite import SuiteError, Tolerance, load_suite, load_tolerances

CLI = [sys.executable, "-m", "harness.cli"]

SMALL_SUITE = """
[[group]]
name = "small"
description = "two c172m cases and the built-in c172_roll case: enough to move and to break"
aircraft = ["c172m", "c172_roll"]
set = { mass_kg = 1043.0 }
grid = { surface = "concrete,grass" }
"""


def nightly(tmp, *extra, env=None):
    args = ["nightly", "--suite", str(tmp / "suite.toml"), "--baseline", str(tmp / "baseline"),
                  "--history", str(tmp / "history.sqlite"), "--out", str(tmp / "out"), *extra]
    return clirun.run(args, env=env)


def junit_failures(path):
    root = ET.parse(path).getroot()
    suite = root.find("testsuite")
    failed = [(tc.get("classname"), tc.get("name"), tc.find("failure").get("message"))
              for tc in suite.iter("testcase") if tc.find("failure") is not None]
    return int(suite.get("tests")), int(suite.get("failures")), failed


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """A small suite with its own baseline, made by ``--update-baseline`` (one history row)."""
    tmp = tmp_path_factory.mktemp("nightly")
    (tmp / "suite.toml").write_text(SMALL_SUITE)
    made = nightly(tmp, "--update-baseline", "--reason", "the first baseline of this test")
    assert made.returncode == 0, made.stderr
    return tmp


# --- files that cannot be used: exit 2, the file named, before anything flies -------------------

def test_a_missing_baseline_exits_2_naming_the_file(tmp_path):
    (tmp_path / "suite.toml").write_text(SMALL_SUITE)
    got = nightly(tmp_path)
    assert got.returncode == 2
    assert str(tmp_path / "baseline" / "cases.csv") in got.stderr and "Traceback" not in got.stderr


def test_a_malformed_tolerance_file_exits_2_naming_the_file(tmp_path):
    (tmp_path / "suite.toml").write_text(SMALL_SUITE)
    (tmp_path / "baseline").mkdir()
    pd.DataFrame(columns=["group", "case", "aircraft", "given", "figure", "value"]).to_csv(
        tmp_path / "baseline" / "cases.csv", index=False)
    (tmp_path / "baseline" / "tolerances.toml").write_text("[[tolerance]\nfigures = '*'\n")
    got = nightly(tmp_path)
    assert got.returncode == 2
    assert "tolerances.toml" in got.stderr and "malformed" in got.stderr


def test_a_malformed_or_missing_suite_exits_2_naming_it(tmp_path):
    (tmp_path / "suite.toml").write_text("[[group]]\nname = 'x'\naircraft = ['c172m']\ngrid = { oat_c = '0:x:1' }\n")
    got = nightly(tmp_path, "--update-baseline", "--reason", "r")
    assert got.returncode == 2 and "suite.toml" in got.stderr and "oat_c" in got.stderr
    got = clirun.run(["nightly", "--suite", str(tmp_path / "none.toml")])
    assert got.returncode == 2 and "none.toml" in got.stderr


def test_suite_entries_are_checked(tmp_path):
    for text, message in (("[[group]]\nname = 'g'\naircraft = ['c999']\n", "c999"),
                          ("[[group]]\nname = 'g'\naircraft = ['c172m']\nset = { speed = 3 }\n", "speed"),
                          ("[[group]]\nname = 'g'\naircraft = ['c172m']\n[[group.band]]\nfigure = 'x'\n", "band")):
        path = tmp_path / "s.toml"
        path.write_text(text)
        with pytest.raises(SuiteError, match=message):
            load_suite(path)


def test_the_default_suite_and_tolerances_load():
    from harness.regression.baseline import DEFAULT_BASELINE
    groups = load_suite()
    assert [g.name for g in groups] == ["matrix", "manual", "density_altitude"]
    assert len(groups[0].cases) == 18 and len(groups[1].cases) == 5 and len(groups[2].cases) == 6
    assert all(t.reason for t in load_tolerances(DEFAULT_BASELINE / "tolerances.toml"))


def test_tolerance_semantics():
    tol = Tolerance("*", rel=1e-3, abs=0.01, reason="test")
    assert tol.allows(100.0, 100.0 + 0.1 + 0.01 - 1e-9) and not tol.allows(100.0, 100.11 + 1e-6)
    assert tol.allows(np.nan, np.nan)               # not reached, still not reached
    assert not tol.allows(np.nan, 5.0) and not tol.allows(5.0, np.nan)


def test_junit_counts_failures_and_known_ones():
    checks = [Check("baseline", "g", "c172m, oat_c 0", "jsbsim_liftoff.s_m", True),
              Check("baseline", "g", "c172m, oat_c 0", "ode(jsbsim).s_m", False, "baseline 1, now 2, tolerance 0.1"),
              Check("invariant", "g", "c172m, oat_c 0", "band", False, "+13 %", skipped="a known target")]
    root = ET.fromstring(junit_xml(checks))
    suite = root.find("testsuite")
    assert (suite.get("tests"), suite.get("failures"), suite.get("skipped")) == ("3", "1", "1")
    failure = [tc for tc in suite.iter("testcase") if tc.find("failure") is not None]
    assert failure[0].get("name") == "c172m, oat_c 0: ode(jsbsim).s_m"
    assert "baseline 1, now 2, tolerance 0.1" in failure[0].find("failure").get("message")


def test_what_changed_names_files_versions_and_commit():
    before = {"git_commit": "a", "versions": {"jsbsim": "1.3.3"}, "file_hashes": {"aircraft/x.xml": "1", "y": "2"}}
    now = {"git_commit": "b", "versions": {"jsbsim": "1.3.4"}, "file_hashes": {"aircraft/x.xml": "9", "y": "2"}}
    lines = what_changed(before, now)
    assert lines == ["commit a -> b", "package jsbsim 1.3.3 -> 1.3.4", "file aircraft/x.xml changed (1 -> 9)"]


# --- flown: the small suite ----------------------------------------------------------------------

@pytest.mark.jsbsim
def test_a_clean_run_exits_0_with_a_junit_file_without_failures(small):
    got = nightly(small, "--junit", str(small / "clean.xml"))
    assert got.returncode == 0, got.stderr
    tests, failures, _ = junit_failures(small / "clean.xml")
    assert failures == 0 and tests > 100
    runs = history.runs(small / "history.sqlite")
    assert list(runs.kind[:2]) == ["baseline-update", "nightly"]     # two runs, two rows
    md = (small / "out" / "nightly.md").read_text()
    assert "all within tolerance" in md


@pytest.mark.jsbsim
def test_a_baseline_value_moved_by_5_percent_exits_1_and_names_that_case(small, tmp_path):
    moved = tmp_path / "moved"
    (moved / "baseline").mkdir(parents=True)
    (moved / "suite.toml").write_text(SMALL_SUITE)
    base = pd.read_csv(small / "baseline" / "cases.csv")
    pick = (base.case == "c172m, surface grass") & (base.figure == "jsbsim_liftoff.s_m")
    assert pick.sum() == 1
    base.loc[pick, "value"] *= 1.05
    base.to_csv(moved / "baseline" / "cases.csv", index=False)
    for name in ("tolerances.toml", "provenance.json"):
        (moved / "baseline" / name).write_text((small / "baseline" / name).read_text())
    got = nightly(moved, "--junit", str(moved / "j.xml"), "--units", "us")
    assert got.returncode == 1
    _, failures, failed = junit_failures(moved / "j.xml")
    assert failures == 1
    classname, name, message = failed[0]
    assert (classname, name) == ("nightly.small.baseline", "c172m, surface grass: jsbsim_liftoff.s_m")   # SI
    assert "baseline" in message and "now" in message and "tolerance" in message and "-4.76" in message
    # --units us: the page's table in ft (the international foot, 0.3048 m); JUnit and the baseline stay SI
    md = (moved / "out" / "nightly.md").read_text()
    row = next(line for line in md.splitlines() if "jsbsim_liftoff.s_ft" in line)
    assert f"| {float(base.loc[pick, 'value'].iloc[0]) / 0.3048:.1f} |" in row        # the table's 0.1


@pytest.mark.jsbsim
def test_a_changed_aircraft_file_exits_1_and_names_exactly_the_figures_that_moved(small, tmp_path):
    from aircraft_copy import with_c172m_cd0
    copy = with_c172m_cd0(tmp_path / "aircraft", 0.045)
    got = nightly(small, "--aircraft-root", str(copy), "--junit", str(tmp_path / "j.xml"),
                  "--out", str(tmp_path / "out"))
    assert got.returncode == 1
    _, _, failed = junit_failures(tmp_path / "j.xml")
    named = {(n.split(": ")[0], n.split(": ")[1]) for c, n, _ in failed if c.endswith(".baseline")}
    # what moved, from the two runs' own figures and the baseline's tolerances
    from harness.regression.suite import tolerance_for
    before = pd.read_csv(small / "baseline" / "cases.csv")
    now = pd.read_csv(tmp_path / "out" / "figures.csv")
    both = before.merge(now, on=["group", "case", "figure"], suffixes=("_b", "_n"))
    tolerances = load_tolerances(small / "baseline" / "tolerances.toml")
    beyond = {(r.case, r.figure) for r in both.itertuples()
              if not tolerance_for(tolerances, r.group, r.figure, "t").allows(r.value_b, r.value_n)}
    assert named == beyond
    assert all(case.startswith("c172m") for case, _ in named)                  # c172_roll did not move
    assert not any("(document)" in f for _, f in named)                        # (a) knows nothing of C_D0
    assert {("c172m, surface concrete", "jsbsim_liftoff.s_m"), ("c172m, surface grass", "jsbsim_liftoff.s_m")} <= named
    md = (tmp_path / "out" / "nightly.md").read_text()
    assert "file aircraft/c172m/c172m.xml changed" in md


@pytest.mark.jsbsim
def test_update_baseline_rewrites_it_and_records_old_and_new(small, tmp_path):
    import shutil
    work = tmp_path / "w"
    shutil.copytree(small, work)
    got = nightly(work, "--update-baseline", "--reason", "the same numbers again")
    assert got.returncode == 0, got.stderr
    prov = json.loads((work / "baseline" / "provenance.json").read_text())
    assert prov["reason"] == "the same numbers again"
    assert not list(work.glob(".baseline.*"))          # the temporary folders are gone
    runs = history.runs(work / "history.sqlite")
    assert runs.kind.iloc[-1] == "baseline-update" and runs.reason.iloc[-1] == "the same numbers again"
    got = nightly(work, "--update-baseline")
    assert got.returncode == 2 and "--reason" in got.stderr


#: a hand method of the engineer's own, outside the project: Eq. (5)'s answer scaled by SCALE, so that a
#: change of it is a known change of its figures
OWN_METHOD = """
import os
from analytic import eq5

def scaled_eq5(case):
    got = eq5(case)
    return got.s_m * float(os.environ.get("SCALE", "1")), got.t_s
"""


@pytest.mark.jsbsim
def test_an_added_method_is_shown_until_baselined_then_guarded_as_the_documents(small, tmp_path):
    import shutil
    work = tmp_path / "w"
    shutil.copytree(small, work)
    (tmp_path / "own.py").write_text(OWN_METHOD)
    method = ("--method", f"{tmp_path / 'own.py'}:scaled_eq5")
    # not in the baseline yet: its figures are shown and counted as known, not failed
    got = nightly(work, *method, "--junit", str(work / "new.xml"))
    assert got.returncode == 0, got.stderr
    md = (work / "out" / "nightly.md").read_text()
    assert "method 'scaled_eq5' added: not baselined yet" in md
    got = nightly(work, *method, "--update-baseline", "--reason", "scaled_eq5 taken in")
    assert got.returncode == 0, got.stderr
    base = pd.read_csv(work / "baseline" / "cases.csv")
    assert {"scaled_eq5(jsbsim).s_m", "scaled_eq5(document).t_s"} <= set(base.figure)
    # baselined, it is guarded: gone, or moved by 5 % (beyond the (b) tolerance of 0.2 %), is a failure
    gone = nightly(work, "--junit", str(work / "gone.xml"))
    assert gone.returncode == 1
    _, _, failed = junit_failures(work / "gone.xml")
    assert failed and all("scaled_eq5(" in name and "gone" in message for _, name, message in failed)
    moved = nightly(work, *method, "--junit", str(work / "moved.xml"), env=dict(os.environ, SCALE="1.05"))
    assert moved.returncode == 1
    _, _, failed = junit_failures(work / "moved.xml")
    # its distances alone: its times, unscaled, and every other figure are within their tolerances
    assert failed and {name.split(": ")[1] for _, name, _ in failed} == {"scaled_eq5(jsbsim).s_m",
                                                                         "scaled_eq5(document).s_m"}


@pytest.mark.jsbsim
def test_a_nightly_killed_halfway_leaves_the_history_unchanged(small, tmp_path):
    import shutil
    work = tmp_path / "w"
    shutil.copytree(small, work)
    before = history.runs(work / "history.sqlite")
    env = dict(os.environ, TAKEOFF_HARNESS_TEST_HANG_CASE="1")     # the second case hangs in its worker
    args = [*CLI, "nightly", "--suite", str(work / "suite.toml"), "--baseline", str(work / "baseline"),
            "--history", str(work / "history.sqlite"), "--out", str(work / "out2")]
    proc = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    time.sleep(8.0)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    after = history.runs(work / "history.sqlite")
    assert len(after) == len(before)
    with sqlite3.connect(work / "history.sqlite") as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"


@pytest.mark.jsbsim
def test_history_prints_and_plots_a_figure(small, tmp_path):
    nightly(small)
    got = clirun.run(["history", "--history", str(small / "history.sqlite"), "--figure",
                                "jsbsim_liftoff.s_m", "--plot", str(tmp_path / "h.png")])
    assert got.returncode == 0, got.stderr
    assert "c172m, surface grass jsbsim_liftoff.s_m" in got.stdout
    assert (tmp_path / "h.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    us = clirun.run(["history", "--history", str(small / "history.sqlite"), "--figure", "jsbsim_liftoff.s_m",
                     "--case", "c172m, surface grass", "--units", "us"])
    si = clirun.run(["history", "--history", str(small / "history.sqlite"), "--figure", "jsbsim_liftoff.s_m",
                     "--case", "c172m, surface grass"])
    assert us.returncode == 0 and "c172m, surface grass jsbsim_liftoff.s_ft" in us.stdout
    value = [float(line.split("|")[-2]) for text in (si.stdout, us.stdout)
             for line in text.splitlines()[2:3]]
    # the international foot; both printed to 0.1, so 0.05 m and 0.05 ft apart at most
    assert value[1] == pytest.approx(value[0] / 0.3048, abs=0.05 / 0.3048 + 0.05)


# --- the committed suite on the committed baseline ---------------------------------------------

@pytest.mark.jsbsim
def test_the_committed_suite_passes_on_the_committed_baseline(ci_nightly):
    # flown as the CI recipes run it (tests/conftest.py): no --suite, no --baseline, so the committed ones
    workspace, args, got = ci_nightly
    assert ci_recipes.option(args, "--suite") is None and ci_recipes.option(args, "--baseline") is None
    assert got.returncode == 0, got.stderr[-3000:]
    junit = ci_recipes.resolve(ci_recipes.option(args, "--junit"), workspace)
    tests, failures, _ = junit_failures(junit)
    assert failures == 0 and tests > 1000
    root = ET.parse(junit).getroot()
    # no known failure is left in the suite (the 50 ft band is met)
    assert int(root.find("testsuite").get("skipped")) == 0


@pytest.mark.jsbsim
def test_the_nightly_page_renders_in_headless_chromium(small, tmp_path):
    import browser
    got = nightly(small)
    assert got.returncode == 0, got.stderr
    page = small / "out" / "nightly.html"
    images, broken = browser.images_in_page(page, tmp_path)
    assert images == 1 and broken == 0            # the trend of the headline figures
    assert browser.drawn_rows(browser.screenshot(page, tmp_path)) > 100
    # the status rendered, not markdown; nothing wider than a 1280 px window
    text = page.read_text()
    assert "**" not in text and "<strong class='ok'>all within tolerance</strong>" in text
    page_width, wide = browser.wider_than_window(page, tmp_path, width=1280)
    assert wide == [] and page_width <= 1280, wide


def test_the_trend_axis_counts_whole_runs_and_shows_their_dates():
    # with one run the axis had read 0.945 ... 1.050; each tick is now a run: its id and its date
    import io

    import matplotlib.image

    from harness.presentation.figures import nightly
    captured = {}
    real = nightly.png

    def keep(fig):
        ax = fig.axes[-1]
        captured["ticks"] = list(ax.get_xticks())
        captured["labels"] = [t.get_text() for t in ax.get_xticklabels()]
        return real(fig)

    one = pd.DataFrame({"run_id": [7], "time_utc": ["2026-12-16T03:00:00+00:00"], "figure": ["s_m"],
                        "case_id": ["c172m"], "value": [250.0]})
    nightly.png, png = keep, None
    try:
        png = nightly.nightly_trends(one, "one run")
    finally:
        nightly.png = real
    assert captured["ticks"] == [7] and captured["labels"] == ["7\n2026-12-16"]
    assert matplotlib.image.imread(io.BytesIO(png)).std() > 0.01


# --- found in review ------------------------------------------------------------------------------

def test_a_figure_without_a_tolerance_exits_2_before_anything_flies(tmp_path):
    (tmp_path / "suite.toml").write_text(SMALL_SUITE)
    (tmp_path / "baseline").mkdir()
    pd.DataFrame(columns=["group", "case", "aircraft", "given", "figure", "value"]).to_csv(
        tmp_path / "baseline" / "cases.csv", index=False)
    (tmp_path / "baseline" / "tolerances.toml").write_text(
        "[[tolerance]]\nfigures = 'small/jsbsim_*'\nabs = 0.01\nreason = 'only JSBSim'\n")
    started = time.perf_counter()
    got = nightly(tmp_path)
    assert got.returncode == 2 and "no tolerance covers small/" in got.stderr
    assert time.perf_counter() - started < 20.0 and not (tmp_path / "history.sqlite").exists()


def test_headwind_in_knots_in_a_set_is_converted(tmp_path):
    from harness.sim import units
    path = tmp_path / "s.toml"
    path.write_text("[[group]]\nname = 'g'\naircraft = ['c172m']\nset = { headwind_kt = 10.0 }\n"
                    "grid = { oat_c = '0,20' }\n")
    group = load_suite(path)[0]
    assert all(keys["headwind_mps"] == pytest.approx(10.0 * units.KT_MPS) and "headwind_kt" not in keys
               for _, _, keys in group.cases)
    path.write_text("[[group]]\nname = 'g'\naircraft = ['c172m']\nset = 5\n")
    with pytest.raises(SuiteError, match="tables"):
        load_suite(path)


def test_names_that_look_like_numbers_stay_names(tmp_path):
    from harness.regression.baseline import DEFAULT_BASELINE, load_baseline
    pd.DataFrame([("2024", "NA", "c172m", "{}", "static_rpm", 2350.0)],
                 columns=["group", "case", "aircraft", "given", "figure", "value"]).to_csv(tmp_path / "cases.csv",
                                                                                          index=False)
    (tmp_path / "tolerances.toml").write_text((DEFAULT_BASELINE / "tolerances.toml").read_text())
    base, _, _ = load_baseline(tmp_path)
    assert base.group.iloc[0] == "2024" and base.case.iloc[0] == "NA"


def test_a_figure_moved_from_zero_says_so():
    from harness.regression.nightly import baseline_checks
    now = pd.DataFrame([("g", "c", "a", "{}", "static_thrust_n", 5.0)],
                       columns=["group", "case", "aircraft", "given", "figure", "value"])
    check = baseline_checks(now, now.assign(value=0.0), [Tolerance("*", 0.0, 0.5, "r")], "t")[0]
    assert not check.ok and "from zero" in check.message


@pytest.mark.jsbsim
def test_update_baseline_refuses_a_run_whose_cases_did_not_fly(small, tmp_path):
    import shutil
    work = tmp_path / "w"
    shutil.copytree(small, work)
    before = (work / "baseline" / "cases.csv").read_text()
    # the first case's worker hangs (the executor's test hook) and is stopped at the case timeout: a case that
    # did not fly, whatever the machine's load (a timeout of 1 ms raced the flight's own 30 ms under load)
    from harness.runner.executor import HANG_HOOK
    updates_before = len(history.updates(work / "history.sqlite"))
    got = nightly(work, "--update-baseline", "--reason", "broken", "--case-timeout-s", "2",
                  env={**os.environ, HANG_HOOK: "0"})
    assert got.returncode == 1 and "refused" in got.stderr
    assert (work / "baseline" / "cases.csv").read_text() == before
    # the history says what happened: a refused update with the command's exit code, and no baseline change
    runs = history.runs(work / "history.sqlite")
    assert (runs.kind.iloc[-1], int(runs.exit_code.iloc[-1])) == ("baseline-refused", 1)
    assert len(history.updates(work / "history.sqlite")) == updates_before


@pytest.mark.jsbsim
def test_a_nightly_whose_page_cannot_be_written_is_stored_with_the_exit_code_it_gives(small, tmp_path):
    import shutil
    work = tmp_path / "w"
    shutil.copytree(small, work)
    page = work / "out" / "nightly.html"
    page.unlink(missing_ok=True)
    page.mkdir(parents=True)                                  # the page's name taken by a folder
    got = nightly(work)
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 1 and "nightly.html" in lines[-1] and "Traceback" not in got.stderr
    runs = history.runs(work / "history.sqlite")
    assert (runs.kind.iloc[-1], int(runs.exit_code.iloc[-1])) == ("nightly", 1)
