"""The same inputs give the same bytes: whatever the number of workers, the order of the cases and the cache.

A session loads its FDM afresh for every case (``Session.prepare``): JSBSim keeps state across a reset, and a
case flown after another used to differ from itself flown first by up to 1e-7 relative, so that a what-if on one
worker and on two disagreed and a nightly needed a tolerance to say "nothing moved".
"""
import os

import clirun
import pandas as pd
import pytest

from harness.sim.flight.session import Session

pytestmark = pytest.mark.jsbsim

GRID = ["--grid", "mass_kg=950,1043", "--grid", "oat_c=0,30", "--grid", "surface=concrete,grass"]


@pytest.mark.parametrize("a", [
    {"mass_kg": 1000.0, "oat_c": 15.0, "pressure_altitude_m": 0.0},
    # above 3000 ft: leaned on the brakes, which holds the brake release until the rpm has settled
    {"mass_kg": 1000.0, "oat_c": 25.0, "pressure_altitude_m": 1800.0},
], ids=["full rich", "leaned"])
def test_a_case_flies_the_same_bits_first_and_after_another(a):
    b = {"mass_kg": 900.0, "oat_c": 35.0, "pressure_altitude_m": 1500.0, "surface": "grass"}
    with Session("c172m") as session:
        first = session.run(a)
    with Session("c172m") as session:
        session.run(b)
        after = session.run(a)
    pd.testing.assert_frame_equal(first.timehistory, after.timehistory, check_exact=True)
    assert first.engine == after.engine


def _run(args, env):
    got = clirun.run(args, env=env)
    assert got.returncode == 0, got.stderr
    return got


def test_a_what_if_is_the_same_bytes_on_one_and_two_workers_cached_or_not(tmp_path):
    env = {**os.environ, "TAKEOFF_HARNESS_CACHE": str(tmp_path / "cache")}
    _run(["whatif", *GRID, "--processes", "1", "--no-cache", "--out", str(tmp_path / "one")], env)
    _run(["whatif", *GRID, "--processes", "2", "--out", str(tmp_path / "two")], env)          # fills the cache
    cached = _run(["whatif", *GRID, "--processes", "2", "--out", str(tmp_path / "cached")], env)
    assert "0 of 8 cases flown" in cached.stdout
    one, two, again = ((tmp_path / d / "whatif.csv").read_bytes() for d in ("one", "two", "cached"))
    assert one == two == again


def test_validate_is_the_same_bytes_on_one_and_two_workers(tmp_path):
    env = {**os.environ, "TAKEOFF_HARNESS_CACHE": str(tmp_path / "cache")}
    chart = "reference/poh_c172m_takeoff_sea_level.csv"
    for n in ("1", "2"):
        _run(["validate", "--aircraft", "c172m", "--chart", chart, "--processes", n, "--no-cache",
              "--out", str(tmp_path / n)], env)
    assert (tmp_path / "1" / "validate.csv").read_bytes() == (tmp_path / "2" / "validate.csv").read_bytes()
