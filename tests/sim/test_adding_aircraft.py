"""Adding an aircraft as docs/adding-an-aircraft.md says: a jsbsim package model copied into a folder of one's own,
with a takeoff.toml of its MTOW alone, is profiled and flown (its engines found in the package, the generic pilot
by default), and the profile prints values a reader reads, not Python's reprs."""
import shutil

import clirun
import pytest

from harness.sim.model.aircraft import PACKAGE_ROOT

pytestmark = pytest.mark.jsbsim


@pytest.fixture(scope="module")
def copied(tmp_path_factory):
    root = tmp_path_factory.mktemp("mine")
    shutil.copytree(PACKAGE_ROOT / "aircraft" / "c172p", root / "myc172")
    (root / "myc172" / "c172p.xml").rename(root / "myc172" / "myc172.xml")
    (root / "myc172" / "takeoff.toml").write_text("[aircraft]\nmtow_lb = 2400.0   # 172P POH\n")
    assert not (root / "myc172" / "Engines").exists()       # its engines are the package's, not copied
    return root


def test_a_copied_package_model_is_profiled_with_the_documented_defaults(copied):
    got = clirun.run(["profile", "myc172", "--aircraft-root", str(copied)])
    assert got.returncode == 0, got.stderr
    lines = {line.split()[0]: line for line in got.stdout.splitlines()[1:] if line.strip()}
    assert "generic" in lines["pilot"] and "default: the take-off script's generic pilot" in lines["pilot"]
    assert f"{2400 * 0.45359237:.2f} kg" in lines["mtow"]
    assert "StallRatios(" not in got.stdout and "Technique(" not in got.stdout and " None " not in got.stdout
    assert "lift-off at 1.12 and 50 ft at 1.23 x the stall speed" in lines["technique"]


def test_a_copied_package_model_flies(copied, tmp_path):
    got = clirun.run(["run", "--aircraft", "myc172", "--aircraft-root", str(copied), "--out", str(tmp_path / "r")])
    assert got.returncode == 0, got.stderr
    assert (tmp_path / "r" / "run.json").is_file()
