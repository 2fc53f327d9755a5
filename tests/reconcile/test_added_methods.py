"""Hand methods of one's own: registered by entry point, by ``--method`` or in Python, listed wherever the
document's are, and failing one case at a time with one line that names them.

Sources: Anderson, *Aircraft Performance and Design* (1999), sec. 6.7.1, Eq. (6.95), for the worked example
(computed again here in the form the book prints it); the registry's contract in ``analytic/registry.py``.
"""
import math
import subprocess
import sys
from pathlib import Path

import clirun
import numpy as np
import pandas as pd
import pytest

import analytic
from analytic import registry
from analytic.inputs import build_case
from analytic.sweep import run_many, stack_cases

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "anderson_takeoff.py"

#: a method written outside the project's tree, as an engineer's own file is
OUTSIDE = '''
import math

def constant_accel(case):
    """Static thrust less friction, constant to v_LOF: the crudest hand method (Newton's second law)."""
    accel = (case.thrust(0.0, 0.0, case.rho_kgm3) - case.mu * case.weight_n) / case.mass_kg
    v = case.v_ground_lof_mps
    return v ** 2 / (2 * accel), v / accel

constant_accel.label = "constant acceleration"
constant_accel.source = "s = v^2 / 2a with a at brake release"

def scalar_only(case):
    """Like constant_accel, but with math.sqrt: it cannot take a sweep."""
    accel = (case.thrust(0.0, 0.0, case.rho_kgm3) - case.mu * case.weight_n) / case.mass_kg
    v = math.sqrt(float(case.v_ground_lof_mps) ** 2)
    return v ** 2 / (2 * accel), v / accel

def boom(case):
    """raises"""
    raise ZeroDivisionError("the engineer's bug")

def nan(case):
    return float("nan"), 1.0

def wrong_shape(case):
    return np.ones(2), np.ones(2)

import numpy as np
'''


@pytest.fixture
def outside(tmp_path):
    path = tmp_path / "my_methods.py"
    path.write_text(OUTSIDE)
    return path


@pytest.fixture
def clean_registry():
    yield
    for m in registry.added():
        registry.unregister(m.id)


def _load(path, name):
    import importlib.util
    spec = importlib.util.spec_from_file_location(f"_t_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_example_is_andersons_equation_as_printed():
    anderson = _load(EXAMPLE, "anderson").anderson
    case = analytic.builtin_case()
    got = anderson(case)
    # Eq. (6.95) as printed: s = 1.44 W^2 / (g rho S C_Lmax {T - [D + mu (W - L)]} at 0.7 V_LO), V_LO = 1.2 V_stall
    w = case.mass_kg * case.g_mps2
    v_stall = math.sqrt(2 * w / (case.rho_kgm3 * case.wing_area_m2 * case.cl_max))
    v = 0.7 * 1.2 * v_stall
    q = 0.5 * case.rho_kgm3 * v ** 2 * case.wing_area_m2
    force = float(case.thrust(v, 0.0, case.rho_kgm3)) - (q * case.drag_coefficient
                                                         + case.mu * (w - q * case.lift_coefficient))
    s = 1.44 * w ** 2 / (case.g_mps2 * case.rho_kgm3 * case.wing_area_m2 * case.cl_max * force)
    assert float(got.s_m) == pytest.approx(s, rel=1e-12)
    assert float(got.t_s) == pytest.approx(2 * s / (1.2 * v_stall), rel=1e-12)     # constant acceleration


def test_register_names_the_field_and_the_reason(clean_registry):
    f = _load(EXAMPLE, "anderson").anderson
    for kwargs, field in (({"id": "9lives"}, "id"), ({"id": "a-b"}, "id"), ({"id": "eq5"}, "id"),
                          ({"id": "jsbsim_x"}, "id"), ({"id": "failed"}, "id"), ({"role": "guess"}, "role"),
                          ({"label": " "}, "label")):
        with pytest.raises(ValueError, match=f"register: {field}"):
            registry.register(f, **kwargs)
    with pytest.raises(ValueError, match="not callable"):
        registry.register(42)
    registry.register(f)
    with pytest.raises(ValueError, match="taken by a method registered before"):
        registry.register(f)
    registry.register(f, replace=True)
    assert registry.registry_ids() == ("eq15", "eq5", "eq23", "euler", "anderson", "ode23", "ode")  # before the ODEs
    assert analytic.LABELS["anderson"] == "Anderson Eq. (6.95)" and "anderson" in analytic.hand_ids()
    registry.unregister("anderson")
    assert "anderson" not in analytic.METHODS
    with pytest.raises(ValueError, match="not an added method"):
        registry.unregister("eq5")


def test_a_failing_method_fails_its_cases_only_and_the_others_report(outside, clean_registry):
    mine = _load(outside, "fail")
    sweep = stack_cases([build_case(mass_kg=m).case for m in (900.0, 1000.0, 1043.0)])
    before = run_many(sweep)
    for name in ("boom", "nan", "wrong_shape"):
        registry.register(getattr(mine, name))

    def only_the_middle(case):
        s = np.where(case.mass_kg == 1000.0, np.nan, 100.0)
        return s, s / 10

    registry.register(only_the_middle)
    got = run_many(sweep)
    for name in before:                    # the document's methods answer as without the failing ones
        np.testing.assert_array_equal(got[name][0], before[name][0])
        assert not any(got[name][2])
    assert all("raised ZeroDivisionError: the engineer's bug" in e and "'boom'" in e for e in got["boom"][2])
    assert all("s_m is nan" in e for e in got["nan"][2])
    assert all("s_m has shape (2,)" in e for e in got["wrong_shape"][2])
    assert [bool(e) for e in got["only_the_middle"][2]] == [False, True, False]
    np.testing.assert_array_equal(got["only_the_middle"][0][[0, 2]], [100.0, 100.0])
    lines = registry.take_failures()
    assert len(lines) == 4 and registry.take_failures() == []        # one line per method, then cleared
    assert any("'only_the_middle'" in line and "in 1 of 3 cases" in line for line in lines)


def test_a_method_that_takes_no_sweep_is_called_case_by_case(outside, clean_registry):
    mine = _load(outside, "scalar")
    registry.register(mine.scalar_only)
    registry.register(mine.constant_accel)
    cases = [build_case(mass_kg=m, headwind_mps=w).case for m, w in ((900.0, 0.0), (1043.0, 5.0))]
    got = run_many(stack_cases(cases))
    assert not any(got["scalar_only"][2])
    np.testing.assert_allclose(got["scalar_only"][0], got["constant_accel"][0], rtol=1e-12)
    for i, case in enumerate(cases):         # each case's answer is the function's on that case alone
        assert got["scalar_only"][0][i] == pytest.approx(mine.constant_accel(case)[0], rel=1e-12)


def test_hand_lists_a_method_written_outside_the_project(outside):
    proc = clirun.run(["hand", "--method", f"{outside}:constant_accel", "--method", f"{outside}:boom",
                       "--method", f"{outside}:nan", "--json"])
    assert proc.returncode == 0, proc.stderr
    import json
    data = json.loads(proc.stdout)["methods"]
    s, _t = _load(outside, "hand").constant_accel(analytic.builtin_case())
    assert data["constant_accel"]["s_m"] == pytest.approx(float(s), rel=1e-12)
    assert data["boom"]["s_m"] is None and data["eq5"]["s_m"] == pytest.approx(297.3, abs=0.05)  # doc. sec. 11
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 2 and "'boom'" in lines[0] and "'nan'" in lines[1]
    assert all("the other methods are reported" in line for line in lines)
    table = clirun.run(["hand", "--method", f"{outside}:constant_accel"])
    assert "constant acceleration" in table.stdout
    assert "constant_accel" not in analytic.METHODS          # the command's own: gone after it


@pytest.mark.parametrize("spec, says", [("nosuch_module_x:f", "could not import nosuch_module_x"),
                                        ("{outside}:missing", "has no 'missing'"),
                                        ("no_colon", "give MODULE:FUNCTION"),
                                        ("/no/such/file.py:f", "no such file")])
def test_a_bad_method_option_exits_2_naming_it(outside, spec, says):
    proc = clirun.run(["hand", "--method", spec.format(outside=outside)])
    assert proc.returncode == 2
    assert f"--method {spec.format(outside=outside)}" in proc.stderr and says in proc.stderr
    assert "Traceback" not in proc.stderr


def test_register_method_in_python(clean_registry):
    import harness
    harness.register_method(_load(EXAMPLE, "api").anderson)
    frame = harness.hand(mass_kg=1000.0)
    assert "anderson" in set(frame["method"]) and "Anderson Eq. (6.95)" in set(frame["label"])


def test_an_installed_package_registers_its_method_by_entry_point(tmp_path):
    # a distribution as pip leaves it: a module and a dist-info whose entry_points.txt names the group
    (tmp_path / "shop_methods.py").write_text(OUTSIDE)
    info = tmp_path / "shop_methods-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: shop-methods\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text("[takeoff_harness.methods]\nconstant_accel = shop_methods:constant_accel"
                                           "\nbroken = shop_methods:no_such_function\n")
    env = {"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run([sys.executable, "-m", "harness.cli", "hand"], capture_output=True, text=True,
                          env=env, cwd=tmp_path, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "constant acceleration" in proc.stdout
    [line] = proc.stderr.strip().splitlines()
    assert "entry point broken = shop_methods:no_such_function" in line and "not registered" in line


# --- with JSBSim: compare (a) and (b), the manual's columns, a what-if ------------------------------------------

@pytest.mark.jsbsim
def test_compare_lists_the_method_for_a_and_b(base_run, outside, clean_registry):
    from harness.reconcile.compare import compare_many
    mine = _load(outside, "compare")
    registry.register(mine.constant_accel)
    registry.register(mine.boom)
    [got] = compare_many([base_run])
    table = got.table.set_index(["method", "thrust_model"])
    for model, case in got.cases.items():
        row = table.loc[("constant_accel", model)]
        assert row.status == "ok" and row.s_m == pytest.approx(float(mine.constant_accel(case)[0]), rel=1e-12)
        assert table.loc[("boom", model)].status == "failed" and "'boom'" in table.loc[("boom", model)].note
        assert table.loc[("eq5", model)].status == "ok"
    registry.take_failures()


@pytest.mark.jsbsim
def test_the_compare_command_prints_the_method_in_feet_and_its_failure_once(outside):
    proc = clirun.run(["compare", "--aircraft", "c172_roll", "--units", "us", "--method",
                       f"{EXAMPLE}:anderson", "--method", f"{outside}:boom"])
    assert proc.returncode == 0, proc.stderr
    rows = {tuple(line.split()[:4]): line for line in proc.stdout.splitlines() if line.startswith("Anderson")}
    assert len(rows) == 2 and "s_G [ft]" in proc.stdout
    for model in ("document", "jsbsim"):
        assert any(f"boom {model}" in " ".join(line.split()[:2]) and "raised ZeroDivisionError" in line
                   for line in proc.stdout.splitlines())
    [line] = proc.stderr.strip().splitlines()
    assert "'boom'" in line and "in 2 of 2 cases" in line


@pytest.mark.jsbsim
def test_the_manual_columns_carry_the_method(base_run, clean_registry):
    from harness.reconcile import manual
    registry.register(_load(EXAMPLE, "manual").anderson)
    [row] = manual._hands([base_run], 28.6)
    assert np.isfinite(row[manual.hand_column("anderson", "a", "s_m")])
    assert np.isfinite(row[manual.hand_column("anderson", "b", "t_s")])


@pytest.mark.jsbsim
def test_a_whatif_reports_the_example_with_its_band(tmp_path):
    out = tmp_path / "wi"
    proc = clirun.run(["whatif", "--aircraft", "c172m", "--grid", "headwind_kt=0,10", "--method",
                       f"{EXAMPLE}:anderson", "--units", "us", "--out", str(out)])
    assert proc.returncode == 0, proc.stderr
    assert "anderson" not in proc.stderr          # it answered every case
    frame = pd.read_csv(out / "whatif.csv")
    mine = frame[frame.method == "anderson"]
    assert set(mine.thrust_model) == {"document", "jsbsim"} and len(mine) == 4 and (mine.status == "ok").all()
    md = (out / "whatif.md").read_text()
    answer = md.split("## The answer")[1].split("##")[0]
    assert "| Anderson Eq. (6.95) |" in answer
    sensitivities = md.split("## Sensitivities")[1].split("##")[0]
    assert "Anderson Eq. (6.95) (b) [%]" in sensitivities.splitlines()[2]      # a column of its own
    # the band docs/own-method.md quotes, measured: (b) against JSBSim's distance to v_LOF, by wind
    crossing = frame[frame.method == "jsbsim_v_lof_crossing"].set_index("headwind_kt").s_ft
    b = mine[mine.thrust_model == "jsbsim"].set_index("headwind_kt").s_ft
    band = (100 * (b / crossing - 1)).sort_index()
    page = (REPO / "docs" / "own-method.md").read_text()
    calm, windy = (f"**{band.iloc[k]:+.0f} %**" for k in (0, 1))
    assert f"its distance is {calm} from JSBSim's distance to v_LOF with no wind and {windy} with 10 kt" in " ".join(
        page.split())
    # and its cause the page names: 1.2 V_stall against the v_LOF of the model's technique
    import harness
    from analytic.aero import stall_speed_mps
    from harness.reconcile.compare import compare_many
    [got] = compare_many([harness.fly("c172m").result])
    b = got.matched
    ratio = 1.2 * stall_speed_mps(b.mass_kg, b.wing_area_m2, b.rho_kgm3, b.cl_max, b.g_mps2) / b.v_lof_tas_mps
    assert f"**{100 * (ratio - 1):.0f} %** above the v_LOF of c172m's technique" in " ".join(page.split())


@pytest.mark.jsbsim
def test_validate_puts_each_method_beside_the_chart(tmp_path):
    out = tmp_path / "va"
    proc = clirun.run(["validate", "--aircraft", "c172m", "--chart", "reference/poh_c172m_takeoff_sea_level.csv",
                       "--method", f"{EXAMPLE}:anderson", "--units", "us", "--out", str(out)], cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    rows = pd.read_csv(out / "validate.csv")
    assert len(rows) == 5                             # the 172M chart's sea-level row: 0..40 C
    for m in ("eq5", "anderson", "ode"):
        error = rows[f"{m}_b_ground_roll_error_pct"]
        # the column's error is the column's distance against the chart's, both in ft here
        np.testing.assert_allclose(error, 100 * (rows[f"{m}_b_ground_roll_ft"] / rows.chart_ground_roll_ft - 1),
                                   rtol=1e-9)
    assert rows["anderson_b_ground_roll_ft"].notna().all()
