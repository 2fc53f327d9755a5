"""The harness installs like any package: a wheel that carries its aircraft.

Builds the wheel, installs it (no dependencies: those come from the test's own environment,
added by a .pth file, so no download is needed) into a fresh venv, and runs ``harness run``
and ``harness report`` from a directory outside the checkout; the report reads the sheet cells that
the checkout's tests flew from the cache, which proves the wheel's aircraft files are the checkout's.
"""
import os
import re
import site
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
import small_report as small

from harness.sim.model.aircraft import REPO_ROOT

pytestmark = [pytest.mark.slow, pytest.mark.jsbsim]


def _run(*args, env=None, **kw):
    # the installed wheel alone: a PYTHONPATH that names the checkout would import it instead
    env = {k: v for k, v in (env or os.environ).items() if k != "PYTHONPATH"}
    return subprocess.run(args, capture_output=True, text=True, env=env, **kw)


#: a module a build of long ago left in build/lib, moved or deleted since: setup.py clears build/lib first
STALE = "harness/moved_long_ago.py"


def _sources(tmp_path):
    """The checkout as it stands, with what an old build left in ``build/lib`` (``STALE``)."""
    import shutil
    junk = shutil.ignore_patterns("build", ".venv", ".git", "*.egg-info", "__pycache__", ".*_cache", "site")
    sources = shutil.copytree(REPO_ROOT, tmp_path / "sources", ignore=junk)
    stale = sources / "build" / "lib" / STALE
    stale.parent.mkdir(parents=True)
    stale.write_text("raise ImportError('a module of an old build')\n")
    return sources


def test_wheel_runs_outside_the_checkout(tmp_path, small_report, report_cache):
    dist = tmp_path / "dist"
    got = _run(sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(_sources(tmp_path)))
    assert got.returncode == 0, got.stderr
    [wheel] = dist.glob("takeoff_harness-*.whl")
    import zipfile
    shipped = zipfile.ZipFile(wheel).namelist()
    assert STALE not in shipped and "harness/studies/whatif_rows.py" in shipped     # the checkout's, no more
    venv = tmp_path / "venv"
    # a venv without its own pip (ensurepip costs seconds); this environment's pip installs into it
    assert _run(sys.executable, "-m", "venv", "--without-pip", str(venv)).returncode == 0
    python = venv / "bin" / "python"
    got = _run(sys.executable, "-m", "pip", "--python", str(python), "install", "-q", "--no-deps", "--no-index",
               str(wheel))
    assert got.returncode == 0, got.stderr
    purelib = Path(_run(str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])").stdout.strip())
    (purelib / "deps.pth").write_text("\n".join([*site.getsitepackages(), sysconfig.get_paths()["purelib"]]) + "\n")
    away = tmp_path / "elsewhere"
    away.mkdir()
    where = _run(str(python), "-c", "import harness.sim.paths as p; print(p.JSBSIM_ROOT, p.CHECKOUT)", cwd=away)
    assert where.stdout.split() == [str(purelib / "harness" / "jsbsim_root"), "None"], where   # the wheel's data
    harness = str(venv / "bin" / "harness")
    # outside the checkout the version comes from the wheel's metadata alone (harness/_version.py)
    from harness import __version__
    got = _run(harness, "--version", cwd=away)
    assert got.returncode == 0 and got.stdout.startswith(f"harness {__version__} (jsbsim "), got
    got = _run(harness, "run", "--aircraft", "c172m", "--out", "out", cwd=away)
    assert got.returncode == 0, got.stderr
    assert (away / "out" / "run.json").is_file()
    # the report from the wheel reads the flights the checkout's small report flew (tests/small_report.py: every
    # section but the matrix is the default report's): a flight's key holds every file its aircraft's runs read,
    # so they are read only if the wheel's files are the checkout's, byte for byte; the matrix cases the small
    # report has not fly from the wheel. Its flights alone, copied: not the small report itself
    import shutil

    from harness.reconcile.matrix import default_matrix
    from harness.report import aircraft_classes
    from harness.report.build import flights as report_flights
    from harness.runner.flightcache import FlightCache
    shutil.copytree(report_cache / "flights", tmp_path / "cache" / "flights")
    env = dict(os.environ, TAKEOFF_HARNESS_CACHE=str(tmp_path / "cache"))
    keys = FlightCache(tmp_path / "keys")
    planned = {name: {keys.key(f.spec, f.case_fn, f.payload)
                      for f in report_flights(cases, True, aircraft_classes.CLASS_AIRCRAFT, None)}
               for name, cases in (("default", default_matrix()), ("small", small.CASES))}
    shared = planned["default"] & planned["small"]
    # with a hand method of the user's own, a file outside the project and the wheel (the example's, copied)
    (away / "my_method.py").write_text((REPO_ROOT / "examples" / "anderson_takeoff.py").read_text())
    got = _run(harness, "hand", "--method", "my_method:anderson", cwd=away)      # a module beside the user
    assert got.returncode == 0 and "Anderson Eq. (6.95)" in got.stdout, got.stderr
    got = _run(harness, "report", "--out", "rep", "--processes", "2", "--method", "my_method.py:anderson",
               cwd=away, timeout=600, env=env)
    assert got.returncode == 0, got.stderr
    assert (away / "rep" / "report.html").is_file()
    md = (away / "rep" / "report.md").read_text()
    assert "Against the flight manual" in md and "| Anderson Eq. (6.95) |" in md
    [line] = [x for x in md.splitlines() if "read from the cache" in x]
    flown, read = (int(n) for n in re.search(r"(\d+) flown.*?, (\d+) read from the cache", line).groups())
    # those, and only those: what the two reports share read (and what its class aircraft queue), the rest flown
    assert read >= len(shared) > 0 and flown == len(planned["default"] - shared) > 0, line
