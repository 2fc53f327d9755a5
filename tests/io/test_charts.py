"""The package's own charts, climb tables and speeds by weight, named from any directory (``harness charts``)."""
from pathlib import Path

import clirun
import pytest

from harness.io.manual_chart import read_climb_table

REPO = Path(__file__).resolve().parents[2]


def test_charts_lists_every_input_file_the_package_ships(tmp_path):
    """From a directory outside the checkout: every reference file a command reads as its input (the manuals'
    take-off charts, climb tables and speeds by weight, by their names), and no figure file."""
    got = clirun.run(["charts"], cwd=tmp_path)
    assert got.returncode == 0, got.stderr
    listed = {line.split()[0] for line in got.stdout.splitlines()[1:]}
    inputs = {f"reference/{p.name}" for p in (REPO / "reference").glob("poh_*.csv")
              if any(k in p.name for k in ("takeoff", "climb", "speeds"))}
    assert listed == inputs and "reference/airspeed_calibration.csv" not in listed
    assert "climb table" in next(line for line in got.stdout.splitlines() if "poh_c172s_climb" in line)


@pytest.mark.parametrize("name", ["reference/poh_c172s_climb.csv", "poh_c172s_climb.csv", "poh_c172s_climb"])
def test_a_bundled_table_is_read_by_its_name_from_any_directory(tmp_path, monkeypatch, name):
    monkeypatch.chdir(tmp_path)
    assert read_climb_table(name).path == REPO / "reference" / "poh_c172s_climb.csv"


def test_a_file_of_that_name_here_comes_first(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "reference").mkdir()
    own = tmp_path / "reference" / "poh_c172s_climb.csv"
    own.write_text((REPO / "reference" / "poh_c172s_climb.csv").read_text().splitlines()[0] + "\n"
                   + (REPO / "reference" / "poh_c172s_climb.csv").read_text().splitlines()[1] + "\n")
    assert read_climb_table("reference/poh_c172s_climb.csv").path == Path("reference/poh_c172s_climb.csv")
    assert len(read_climb_table("reference/poh_c172s_climb.csv").cells) == 1


@pytest.mark.jsbsim
def test_validate_names_a_bundled_chart_from_outside_the_checkout(tmp_path):
    got = clirun.run(["validate", "--aircraft", "c172m", "--chart", "reference/poh_c172m_takeoff_sea_level.csv",
                      "--out", str(tmp_path / "v")], cwd=tmp_path)
    assert got.returncode == 0, got.stderr
    assert (tmp_path / "v" / "validate.csv").is_file()
