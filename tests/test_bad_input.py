"""Bad input: a ValueError that names the field and the reason, never a silent NaN."""
import re

import numpy as np
import pandas as pd
import pytest

import analytic
from analytic.inputs import build_case

# Eq. (15) neglects drag and friction by its derivation: it has no lift-off limit to check
LIMITED_METHODS = [m for m in analytic.METHODS.values() if m is not analytic.eq15] + [analytic.eq4_quadrature]


@pytest.mark.parametrize("key, value, message", [
    ("mass_kg", 0.0, "mass_kg: must be > 0"),
    ("mass_kg", -10.0, "mass_kg: must be > 0"),
    ("wing_area_m2", 0.0, "wing_area_m2: must be > 0"),
    ("span_m", -1.0, "span_m: must be > 0"),
    ("rho_kgm3", 0.0, "rho_kgm3: must be > 0"),
    ("v_lof_mps", 0.0, "v_lof_mps: must be > 0"),
    ("mu", -0.01, "mu: must be >= 0"),
    ("mass_kg", float("nan"), "mass_kg: must be a finite number"),
    ("cd0", float("inf"), "cd0: must be a finite number"),
    ("headwind_mps", 28.6, "headwind_mps: a headwind of 28.60 m/s is at or above"),
    ("headwind_mps", 40.0, "headwind_mps"),
    ("surface", "mud", "surface: unknown surface"),
    ("power_lapse", "turbo", "power_lapse: unknown law"),
    ("thrust_n", -5.0, "thrust_n: must be > 0"),
    ("mass_kg", "heavy", "mass_kg: expected a number"),
    ("pressure_altitude_m", 20_000.0, "pressure_altitude_m: must lie in"),
])
def test_invalid_field_is_named(key, value, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        build_case(**{key: value})


def test_array_input_names_the_offending_index():
    with pytest.raises(ValueError, match=r"mass_kg: must be > 0, got -1 \(first at index \(2,\)\)"):
        build_case(mass_kg=np.array([900.0, 1000.0, -1.0]))


def test_unknown_key_and_conflicts():
    with pytest.raises(ValueError, match="unknown key"):
        build_case(mass=1000.0)
    with pytest.raises(ValueError, match="either mu or surface"):
        build_case(mu=0.03, surface="grass")
    with pytest.raises(ValueError, match="either rho_kgm3 or pressure_altitude_m"):
        build_case(rho_kgm3=1.1, oat_c=30.0)


def test_lift_reaching_weight_before_lof_is_refused():
    with pytest.raises(ValueError, match="v_lof_mps: at the roll attitude the lift reaches the weight"):
        build_case(alpha_deg=14.0)


@pytest.mark.parametrize("method", LIMITED_METHODS, ids=lambda m: m.__name__)
def test_case_that_never_lifts_off(method):
    # 10 kW: the m-file thrust is below friction + drag well before v_LOF
    case = build_case(power_w=10_000.0).case
    with pytest.raises(ValueError, match="never lifts off"):
        method(case)


def test_eq15_stays_finite_where_the_others_refuse():
    r = analytic.eq15(build_case(power_w=10_000.0).case)
    assert np.isfinite(r.s_m) and r.s_m > 0 and np.isfinite(r.t_s)


def test_the_speed_where_excess_thrust_vanishes_is_named():
    case = build_case(power_w=30_000.0).case
    with pytest.raises(ValueError, match=r"excess thrust reaches zero at v_G = \d+\.\d\d m/s, before the lift-off"):
        analytic.ode(case)


def test_eq23_log_argument_not_positive():
    # A = 300 - 0.02*1043*9.81 = 95 N > 0, but B v_LOF^2 ~ 925 N > A: ln of a negative number
    case = build_case(thrust_n=300.0).case
    with pytest.raises(ValueError, match=r"log argument of Eq\. \(23\) is not positive"):
        analytic.eq23(case)


def test_euler_step_must_be_positive():
    with pytest.raises(ValueError, match="euler_dt_s: must be > 0"):
        analytic.euler(analytic.builtin_case(), dt_s=0.0)


def test_an_unreachable_scheduler_is_one_line_exit_2_within_40_s(tmp_path, monkeypatch):
    # nothing listens on port 9. A user's Dask client gives up after CONNECT_TIMEOUT_S; this one after 1 s (the
    # hook), so that the 40 s are checked on the time measured with the user's wait put back in place of its own
    import subprocess
    import sys
    import time

    from harness.runner import dask_executor
    monkeypatch.delenv(dask_executor.CONNECT_TIMEOUT_HOOK, raising=False)
    assert dask_executor.connect_timeout_s() == dask_executor.CONNECT_TIMEOUT_S       # a user's wait, unhooked
    waited_s = 1.0
    monkeypatch.setenv(dask_executor.CONNECT_TIMEOUT_HOOK, f"{waited_s:g}")
    started = time.monotonic()
    got = subprocess.run([sys.executable, "-m", "harness.cli", "whatif", "--executor", "dask", "--scheduler",
                          "tcp://127.0.0.1:9", "--grid", "mass_kg=1000,1010", "--out", str(tmp_path / "w")],
                         capture_output=True, text=True, timeout=60)
    assert time.monotonic() - started - waited_s + dask_executor.CONNECT_TIMEOUT_S < 40.0
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and "tcp://127.0.0.1:9" in lines[0], got.stderr
    assert f"within {waited_s:g} s" in lines[0], got.stderr          # the hook's wait, not the user's


def test_processes_below_one_exit_2():
    import clirun
    for command in (["whatif", "--grid", "mass_kg=1000", "--out", "x"], ["report", "--out", "x"],
                    ["nightly"]):
        got = clirun.run([*command, "--processes", "0"])
        assert got.returncode == 2 and "--processes: must be at least 1, got 0" in got.stderr, command


# -- where a command writes, checked before anything flies -------------------------------------------------------
@pytest.mark.parametrize("command", [["run"], ["report"], ["whatif", "--grid", "mass_kg=1000"],
                                     ["validate", "--chart", "reference/poh_c172m_takeoff_2300lb.csv"],
                                     ["nightly", "--suite", "suites/nightly.toml"]])
@pytest.mark.parametrize("where", ["a file", "below a file", "read-only"])
def test_an_out_folder_that_cannot_be_written_is_one_line_exit_2(tmp_path, command, where):
    import clirun

    from harness.sim.model.aircraft import REPO_ROOT
    blocker = tmp_path / "file"
    blocker.write_text("x")
    out = {"a file": blocker, "below a file": blocker / "sub", "read-only": "/proc/harness-out"}[where]
    got = clirun.run([*command, "--out", str(out)], cwd=REPO_ROOT)
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and "--out" in lines[0], got.stderr
    assert "Traceback" not in got.stderr and blocker.read_text() == "x"


@pytest.mark.parametrize("command", ["nightly", "history"])
def test_a_history_that_is_not_sqlite_is_one_line_exit_2(tmp_path, command):
    import clirun

    from harness.sim.model.aircraft import REPO_ROOT
    bogus = tmp_path / "history.sqlite"
    bogus.write_text("not a database\n" * 100)
    got = clirun.run([command, "--history", str(bogus), *(["--out", str(tmp_path / "n")] if command == "nightly"
                                                            else [])], cwd=REPO_ROOT)
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and "--history" in lines[0] and "not an SQLite" in lines[0]
    assert bogus.read_text().startswith("not a database") and not (tmp_path / "n").exists()


def test_a_case_file_that_is_a_folder_is_one_line_exit_2(tmp_path):
    import clirun
    got = clirun.run(["run", "--case", str(tmp_path), "--out", str(tmp_path / "out")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and "case file" in lines[0] and "cannot be read" in lines[0]


# -- bad input that used to fly and fail: refused before anything flies -----------------------------------------
@pytest.mark.parametrize("grid, why", [
    ("oat_c=20,100", "--grid oat_c: 100 lies outside the physical range -60..60"),
    ("oat_c=0:100:50", "--grid oat_c: 100 lies outside the physical range -60..60"),
    ("mass_kg=1000,1010,1000", "--grid mass_kg: 1000 is given twice"),
    ("surface=grass,concrete,grass", "--grid surface: grass is given twice"),
])
def test_a_grid_value_that_cannot_be_a_case_is_one_line_exit_2(tmp_path, grid, why):
    import clirun
    got = clirun.run(["whatif", "--grid", grid, "--out", str(tmp_path / "w")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and why in lines[0], got.stderr
    assert not (tmp_path / "w").exists()


def test_a_list_in_a_case_file_is_one_line_exit_2(tmp_path):
    import clirun
    case = tmp_path / "case.toml"
    case.write_text("mass_kg = [1000.0, 1010.0]\n")
    got = clirun.run(["run", "--case", str(case), "--out", str(tmp_path / "out")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and "mass_kg must be a number" in lines[0], got.stderr


CHART_HEADER = "pressure_altitude_ft,oat_c,weight_lb,ground_roll_ft,total_50ft_ft,source\n"


@pytest.mark.parametrize("body, why", [
    ("0,500,2300,865,1525,x\n", "row 2: oat_c: 500 C lies outside the physical range -60..60 C"),
    # rows 2 and 3 differ; row 4 repeats row 2: the message names rows 4 and 2, not 2 and 3
    ("0,0,2300,795,1390,x\n0,10,2300,825,1450,x\n0,0,2300,800,1400,x\n", "row 4: the cell of row 2"),
])
def test_a_chart_cell_that_cannot_be_flown_is_named_by_its_row(tmp_path, body, why):
    import clirun
    chart = tmp_path / "chart.csv"
    chart.write_text(CHART_HEADER + body)
    got = clirun.run(["validate", "--aircraft", "c172m", "--chart", str(chart), "--out", str(tmp_path / "v")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and why in lines[0], got.stderr
    assert not (tmp_path / "v").exists()


def test_a_semicolon_separated_chart_gets_a_hint(tmp_path):
    import clirun
    chart = tmp_path / "chart.csv"
    chart.write_text(CHART_HEADER.replace(",", ";") + "0;15;2300;865;1525;x\n")
    got = clirun.run(["validate", "--aircraft", "c172m", "--chart", str(chart), "--out", str(tmp_path / "v")])
    assert got.returncode == 2 and "separated by ';'" in got.stderr and "comma-separated" in got.stderr


@pytest.mark.jsbsim
@pytest.mark.parametrize("key, value", [("headwind_mps", True), ("headwind_mps", "5"), ("mass_kg", None),
                                        ("mass_kg", [1000.0])])
def test_the_api_refuses_a_key_that_is_not_a_number(key, value):
    import harness
    with pytest.raises(ValueError, match=f"{key}: must be a number, got {re.escape(repr(value))}"):
        harness.fly("c172m", **{key: value})


# -- the size guard on every way of asking for work, and --large past it ---------------------------------------
@pytest.mark.parametrize("args, why", [
    (["--sample", "oat_c=uniform(0,40)", "--samples", "1000000"], "--samples: 1000000 cases, more than 100000"),
    (["--grid", "mass_kg=900:1000:1", "--sample", "oat_c=uniform(0,40)", "--samples", "1000"],
     "--samples on the grid: 101000 cases, more than 100000"),
    (["--sample", "oat_c=uniform(0,40)", "--sample", "mass_kg=uniform(900,1000)", "--samples", "30000",
      "--sampler", "saltelli"], "--samples: 120000 cases"),          # Saltelli: N (d + 2)
])
def test_a_what_if_beyond_the_size_guard_is_refused_before_anything_is_drawn(tmp_path, args, why):
    import clirun

    from harness.studies.grid import MAX_CASES
    assert MAX_CASES == 100_000            # the numbers of the messages above
    got = clirun.run(["whatif", *args, "--out", str(tmp_path / "w")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and why in lines[0] and "--large" in lines[0], got.stderr
    assert not (tmp_path / "w").exists()


def test_a_chart_beyond_the_size_guard_is_refused(tmp_path):
    import clirun

    from harness.reconcile.validate import MAX_CELLS
    assert MAX_CELLS == 5000               # as docs/commands/validate.md quotes it
    chart = tmp_path / "big.csv"
    chart.write_text(CHART_HEADER + "".join(f"0,15,{1000 + i},865,1525,x\n" for i in range(MAX_CELLS + 1)))
    got = clirun.run(["validate", "--aircraft", "c172m", "--chart", str(chart), "--out", str(tmp_path / "v")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and f"{MAX_CELLS + 1} cases" in lines[0] and "--large" in lines[0]


def test_the_euler_step_guard_and_large_past_it(monkeypatch):
    """Eq. (5) gives the built-in case about 21 s to lift-off: 0.01 s is some 2000 steps, refused by a guard of
    100 and flown without one; harness hand's --large lifts the guard."""
    import clirun

    from analytic.methods import MAX_EULER_STEPS
    from harness.reconcile import hand
    assert MAX_EULER_STEPS == 10 ** 6      # as docs/commands/hand.md quotes it
    case = analytic.builtin_case()
    with pytest.raises(ValueError, match=r"euler_dt_s: 0\.01 s takes about 2\.0.e\+03 steps"):
        analytic.euler(case, dt_s=0.01, max_steps=100)
    assert float(analytic.euler(case, dt_s=0.01, max_steps=None).s_m) > 0.0
    monkeypatch.setattr(hand, "MAX_EULER_STEPS", 100)
    got = clirun.run(["hand", "--set", "euler_dt_s=0.01"])
    assert got.returncode == 2 and "euler_dt_s: 0.01 s takes about" in got.stderr
    assert clirun.run(["hand", "--set", "euler_dt_s=0.01", "--large"]).returncode == 0


@pytest.mark.jsbsim
def test_large_flies_a_what_if_past_the_guard(tmp_path, monkeypatch):
    import clirun

    from harness.studies import grid
    monkeypatch.setattr(grid, "MAX_CASES", 3)
    args = ["whatif", "--grid", "mass_kg=1000,1010", "--sample", "oat_c=uniform(0,20)", "--samples", "2",
            "--processes", "1", "--no-cache", "--out", str(tmp_path / "w")]
    refused = clirun.run(args)
    assert refused.returncode == 2 and "4 cases, more than 3" in refused.stderr
    flown = clirun.run([*args, "--large"])
    assert flown.returncode == 0, flown.stderr
    assert len(pd.read_csv(tmp_path / "w" / "whatif.csv").query("method == 'jsbsim_liftoff'")) == 4


@pytest.mark.jsbsim
@pytest.mark.parametrize("args, why", [
    (["--grid", "mass_kg=400,1043"], "--grid mass_kg: 400 lies outside the range this aircraft can fly"),
    (["--grid", "oat_c=0,10", "--set", "headwind_mps=-100"], "--set headwind_mps: -100 lies outside the range"),
])
def test_a_mass_or_wind_the_aircraft_cannot_fly_is_refused_before_flying(tmp_path, args, why):
    """The aircraft's own bounds (the empty aircraft with a pilot to 1.5 MTOW, a wind within 0.95 of the
    rotation speed: ``harness.studies.whatif.aircraft_limits``), as a sampled value's are: a grid or fixed
    value outside them used to fly, fail and exit 1 with nothing on stderr."""
    import clirun
    got = clirun.run(["whatif", *args, "--out", str(tmp_path / "w")])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1 and why in lines[0], got.stderr
    assert not (tmp_path / "w").exists()
