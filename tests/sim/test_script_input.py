"""A user's script and aircraft as input: JSBSim's console kept off the terminal, bad input refused in one line.

Sources: the project's own script (``tests/data/own_takeoff_c172x.xml``) with a ``<notify>`` added here
(JSBSim prints "NAME (Event N) executed at time: T" for it), the jsbsim package's ``c1722.xml`` (c172x
at 4000 ft, reset01) and the project's rules (exit 2 for bad input, one line naming the file or field
and the reason, nothing written in ``--out``).
"""
import re
import shutil
from pathlib import Path

import clirun
import pytest

from harness.sim.model.aircraft import JSBSIM_ROOT, PACKAGE_ROOT

SCRIPT = Path(__file__).resolve().parents[1] / "data" / "own_takeoff_c172x.xml"
NOTICE = "executed at time"


def _refused(got, out, *parts):
    """Exit 2, one line on stderr holding every one of ``parts``, nothing in ``out``."""
    lines = got.stderr.strip().splitlines()
    assert got.returncode == 2 and len(lines) == 1, got.stderr
    for part in parts:
        assert part in lines[0], lines[0]
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.jsbsim
def test_jsbsims_notices_go_to_the_log_not_the_terminal(tmp_path):
    noisy = tmp_path / "noisy.xml"
    text = SCRIPT.read_text()
    assert '<event name="Brakes off">' in text
    noisy.write_text(text.replace('<event name="Brakes off">', '<event name="Brakes off">\n      <notify/>', 1))
    for command in ("run", "compare"):
        out = tmp_path / command
        # at 1000 kg, as tests/sim/test_user_script.py flies it (at its loaded mass it leaves the centre line)
        got = clirun.run([command, "--script", noisy, "--set", "mass_kg=1000", "--out", out])
        assert got.returncode == 0, got.stderr
        assert NOTICE not in got.stdout and NOTICE not in got.stderr
        log = (out / "jsbsim.log").read_text()
        assert re.search(rf"Brakes off \(Event 2\) {NOTICE}", log), log
        [written] = [line for line in got.stdout.splitlines() if line.startswith("written:")]
        assert "jsbsim.log" in written


def test_a_truncated_script_is_refused(tmp_path):
    cut = tmp_path / "cut.xml"
    text = SCRIPT.read_text()
    cut.write_text(text[:len(text) // 2])
    got = clirun.run(["run", "--script", cut, "--out", tmp_path / "out"])
    _refused(got, tmp_path / "out", f"--script {cut}: malformed XML")


def test_a_script_without_a_run_is_refused(tmp_path):
    bare = tmp_path / "bare.xml"
    bare.write_text(re.sub(r"<run .*</run>", "", SCRIPT.read_text(), flags=re.S))
    got = clirun.run(["run", "--script", bare, "--out", tmp_path / "out"])
    _refused(got, tmp_path / "out", f"--script {bare}: no <run end=...> element")


def test_a_script_whose_aircraft_is_not_found_is_refused(tmp_path):
    other = tmp_path / "other.xml"
    other.write_text(SCRIPT.read_text().replace('aircraft="c172x"', 'aircraft="no_such_plane"', 1))
    got = clirun.run(["compare", "--script", other, "--out", tmp_path / "out"])
    _refused(got, tmp_path / "out", f"--script {other}: <use aircraft='no_such_plane'>: unknown aircraft")


@pytest.mark.jsbsim
def test_a_script_that_starts_in_the_air_is_refused(tmp_path):
    script = PACKAGE_ROOT / "scripts" / "c1722.xml"
    got = clirun.run(["run", "--script", script, "--out", tmp_path / "out"])
    # reset01 puts c172x 4000 ft (1219 m) above the ground
    _refused(got, tmp_path / "out", f"--script {script}: starts in the air", "reset01", "1219 m above the ground")


@pytest.mark.jsbsim
def test_a_profile_setting_a_property_the_model_lacks_is_refused(tmp_path):
    # a user's copy of c172_roll, its folder given relative to the working directory
    shutil.copytree(JSBSIM_ROOT / "aircraft" / "c172_roll", tmp_path / "mine" / "c172_roll")
    profile = tmp_path / "mine" / "c172_roll" / "takeoff.toml"
    profile.write_text(profile.read_text() + '\n[set]\n"fcs/no-such-lever" = 1\n')
    got = clirun.run(["run", "--aircraft", "c172_roll", "--aircraft-root", "mine", "--out", "out"], cwd=tmp_path)
    _refused(got, tmp_path / "out", "takeoff.toml: [set] fcs/no-such-lever: c172_roll has no such property")
