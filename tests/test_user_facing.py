"""What a user meets first: a misspelt key named with its closest match and only the keys the command takes,
files that follow the umask, tables that any markdown renderer reads, a Run that prints what it is."""
import os

import clirun
import markdown
import pandas as pd
import pytest

from harness.io import output
from harness.presentation.tables import markdown_table


@pytest.mark.parametrize("command, known, unknown", [
    (["run", "--out", "{tmp}/r"], "known keys: mass_kg, mu, surface, headwind_mps", "euler_dt_s"),
    (["hand"], "known keys: mass_kg, wing_area_m2", None),
])
def test_a_misspelt_key_is_named_with_the_closest_and_the_keys_the_command_takes(tmp_path, command, known, unknown):
    args = [a.format(tmp=tmp_path) for a in command]
    got = clirun.run([*args, "--set", "oat=30"])
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1, got.stderr
    assert "--set oat: unknown key (did you mean oat_c?)" in lines[0] and known in lines[0]
    if unknown:         # a hand method's key, which a JSBSim run does not take: not listed, and refused as such
        assert unknown not in lines[0]
        got = clirun.run([*args, "--set", f"{unknown}=0.1"])
        assert got.returncode == 2 and f"--set {unknown}: not a condition of a JSBSim run" in got.stderr


def test_written_files_follow_the_umask(tmp_path):
    mask = os.umask(0o022)
    os.umask(mask)
    path = tmp_path / "x.csv"
    output.atomic_write_text(path, "a\n")
    assert path.stat().st_mode & 0o777 == 0o666 & ~mask


def test_a_table_with_pipes_in_its_header_renders_as_a_table_in_a_markdown_parser():
    """Python-Markdown's tables extension (what the docs site uses): a header "mean |error| [%]" used to end its
    cell at the first pipe; escaped, the table has its two columns and its row."""
    df = pd.DataFrame({"method": ["Eq. (5)"], "mean |error| [%]": [2.5]})
    page = markdown.markdown(markdown_table(df), extensions=["tables"])
    assert page.count("<th>") == 2 and page.count("<td>") == 2 and "mean |error| [%]" in page


@pytest.mark.jsbsim
def test_a_run_prints_what_it_is():
    import harness
    run = harness.fly("c172m", mass_kg=1000.0)
    text = repr(run)
    assert text.startswith("Run('c172m', mass_kg=1000.0, ") and f"ground_roll_m={run.ground_roll_m:.1f}" in text


@pytest.mark.jsbsim
def test_run_and_compare_write_us_units_under_their_names(tmp_path):
    """--units us: the time history and compare.csv in ft, kt and lbf (the international foot and knot, the
    pound-force of standard gravity), each column renamed with its unit; the same flight as in SI."""
    for system in ("si", "us"):
        got = clirun.run(["compare", "--units", system, "--out", str(tmp_path / system)])
        assert got.returncode == 0, got.stderr
    si, us = (pd.read_csv(tmp_path / s / "timehistory.csv") for s in ("si", "us"))
    assert "s_m" not in us and list(us["t_s"]) == list(si["t_s"])
    assert list(us["s_ft"]) == pytest.approx(list(si["s_m"] / 0.3048), rel=1e-10, abs=1e-9)
    assert list(us["vcas_kt"]) == pytest.approx(list(si["vcas_mps"] / (1852 / 3600)), rel=1e-10, abs=1e-9)
    assert list(us["thrust_lbf"]) == pytest.approx(list(si["thrust_n"] / (0.45359237 * 9.80665)), rel=1e-10)
    table = {s: pd.read_csv(tmp_path / s / "compare.csv") for s in ("si", "us")}
    assert list(table["us"]["s_ft"]) == pytest.approx(list(table["si"]["s_m"] / 0.3048), rel=1e-10, nan_ok=True)
