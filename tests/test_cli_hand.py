"""``harness hand``: table, JSON, --set, --case, exit codes (the command run in this process, ``tests/clirun.py``;
the closed pipe through ``python -m harness.cli`` of its own)."""
import json
import subprocess
import sys

import clirun
import pytest

import analytic
from analytic.inputs import KEYS, build_case

REQUIRED_METHODS = ("eq15", "eq5", "eq23", "euler", "ode")


def run(*args):
    proc = clirun.run(["hand", *args])
    return proc.returncode, proc.stdout, proc.stderr


def test_table_lists_every_method_with_the_document_values():
    code, out, err = run()
    assert code == 0, err
    for label in ("Eq. (15)", "Eq. (5)", "Eq. (23)", "Euler", "RK23", "DOP853"):
        assert label in out
    # the built-in case: Eq. (5) 297.3 m (document 298 m), section 11
    assert "297.3" in out and "305.7" in out


def test_json_carries_inputs_and_the_api_numbers():
    code, out, err = run("--json")
    assert code == 0, err
    data = json.loads(out)
    assert set(REQUIRED_METHODS) <= set(data["methods"])
    assert set(KEYS) <= set(data["inputs"])
    # no second computation path: the CLI prints what the API returns
    api = analytic.run_all(analytic.builtin_case())
    for name in REQUIRED_METHODS:
        assert data["methods"][name]["s_m"] == pytest.approx(float(api[name].s_m), rel=1e-12)
        assert data["methods"][name]["t_s"] == pytest.approx(float(api[name].t_s), rel=1e-12)


def test_set_overrides_and_regulatory_wind():
    code, out, _ = run("--json", "--set", "mass_kg=950", "--set", "surface=grass",
                       "--set", "headwind_mps=-2", "--regulatory-wind")
    assert code == 0
    data = json.loads(out)
    assert data["inputs"]["mass_kg"] == 950.0 and data["inputs"]["mu"] == 0.05
    assert data["inputs"]["headwind_used_mps"] == pytest.approx(-3.0)   # 150 % of a tailwind
    api = analytic.ode_reference(build_case(mass_kg=950.0, surface="grass", headwind_mps=-3.0).case)
    assert data["methods"]["ode"]["s_m"] == pytest.approx(float(api.s_m), rel=1e-12)


def test_case_file(tmp_path):
    path = tmp_path / "hot.toml"
    path.write_text('mass_kg = 1000.0\npressure_altitude_m = 1200\noat_c = 30.0\nsurface = "grass"\n')
    code, out, err = run("--json", "--case", str(path), "--set", "mass_kg=990")
    assert code == 0, err
    data = json.loads(out)
    assert data["inputs"]["mass_kg"] == 990.0            # --set wins over the file
    assert data["inputs"]["oat_c"] == 30.0
    assert data["derived"]["rho_kgm3"] < 1.225


@pytest.mark.parametrize("args, message", [
    (("--set", "massa=3"), "--set massa: unknown key"),
    (("--set", "mass_kg=heavy"), "--set mass_kg: 'heavy' is not a number [kg]"),
    (("--set", "mass_kg"), "expected KEY=VALUE"),
    (("--set", "mass_kg=-5"), "mass_kg: must be > 0"),
    (("--set", "mu=-0.1"), "mu: must be >= 0"),
    (("--set", "power_w=10000"), "never lifts off"),
    (("--set", "headwind_mps=30"), "headwind_mps"),
    (("--set", "mu=0.03", "--set", "surface=grass"), "either mu or surface"),
    (("--case", "/nonexistent.toml"), "no such file"),
    (("--set", "oat_c=200"), "oat_c: must lie in [-60, 60], got 200"),   # in hand too
    (("--set", "slope_deg=-12"), "slope_deg: must lie in [-10, 10], got -12"),
])
def test_bad_input_exits_2_with_a_message(args, message):
    code, _out, err = run(*args)
    assert code == 2
    assert message in err
    assert "Traceback" not in err


@pytest.mark.parametrize("text, message", [
    ("mass_kg = \n", "not valid TOML"),
    ("mass = 1000.0\n", "unknown key(s) mass"),
    ('mass_kg = "heavy"\n', "mass_kg must be a number [kg]"),
    ("surface = 5\n", "surface must be a name"),
])
def test_malformed_case_file_exits_2(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    code, _, err = run("--case", str(path))
    assert code == 2 and message in err and "Traceback" not in err


def test_a_closed_pipe_is_not_a_traceback():
    # `harness report | head`: the reader leaves while the CLI still writes; simulated by a
    # subcommand whose print meets a closed pipe
    code = ("import sys, harness.commands.hand, harness.cli\n"
            "def closed(args):\n    raise BrokenPipeError(32, 'Broken pipe')\n"
            "harness.commands.hand.main = closed\n"
            "sys.exit(harness.cli.main(['hand']))\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 1
    assert "Traceback" not in proc.stderr


def test_units_us_prints_the_table_in_the_manuals_units():
    # the same case in lb and kt: the international pound (0.45359237 kg), knot (1852/3600 m/s), foot (0.3048 m)
    code, out, err = run("--units", "us", "--set", "mass_lb=2000", "--set", "headwind_kt=5")
    assert code == 0, err
    si = analytic.run_all(build_case(mass_kg=2000 * 0.45359237, headwind_mps=5 * 1852 / 3600).case)
    assert "2000 lb" in out and "wind used +5.0 kt" in out and "s_G [ft]" in out
    row = next(line for line in out.splitlines() if line.startswith("ODE DOP853 reference"))
    assert float(row.split()[3]) == pytest.approx(float(si["ode"].s_m) / 0.3048, abs=0.05)
    code, out, _ = run("--units", "us", "--json")
    assert code == 0 and "mass_kg" in json.loads(out)["inputs"]          # JSON stays SI
