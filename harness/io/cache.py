"""A cache of what-if cases: one small JSON file per case, written by the worker that flew it.

The key of a case is a hash of everything its rows depend on: the aircraft and the case's
keys, the rate, every file of the JSBSim root a run can read (aircraft, engines, systems,
scripts), the versions of Python, jsbsim, numpy, scipy and pandas, and the source of ``analytic/`` and
``harness/``. Change any of them and the case is flown again. Each entry is written atomically
as soon as its case has finished, so an interrupted grid keeps what it flew and its next run
starts from there. Failed cases are not cached: a worker that died may not die again.

Where: ``$TAKEOFF_HARNESS_CACHE``, else ``$XDG_CACHE_HOME/takeoff-harness``, else
``~/.cache/takeoff-harness``.
"""
import hashlib
import json
import os
from functools import lru_cache
from pathlib import Path

from harness.io import provenance
from harness.io.output import _plain, atomic_write_text

PACKAGES = ("jsbsim", "numpy", "scipy", "pandas")


def cache_dir():
    explicit = os.environ.get("TAKEOFF_HARNESS_CACHE")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "takeoff-harness"


def _hash_files(paths):
    h = hashlib.sha256()
    for path in sorted(paths):
        h.update(str(path.name).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def model_hash(jsbsim_root, aircraft_root=None):
    """Every file a run may read: the root's aircraft (or the user's copy), engines, systems, scripts."""
    root = Path(jsbsim_root)
    folders = [Path(aircraft_root) if aircraft_root else root / "aircraft", root / "engine", root / "systems",
               root / "scripts"]
    return _hash_files([p for f in folders if f.is_dir() for p in f.rglob("*.xml")])


@lru_cache(maxsize=None)
def code_hash():
    here = Path(__file__).resolve().parents[2]
    return _hash_files([p for pkg in ("analytic", "harness") for p in (here / pkg).rglob("*.py")])


def versions():
    return provenance.versions(PACKAGES)


def case_key(context, case):
    """The cache key of one case: ``context`` (aircraft, rate, hashes, versions) and the case itself."""
    text = json.dumps({"context": context, "case": case}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def load(key, folder=None):
    path = Path(folder or cache_dir()) / f"{key}.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def store(key, rows, folder=None):
    # NaN stays NaN (Python's json reads it back): a distance not reached is not a number
    atomic_write_text(Path(folder or cache_dir()) / f"{key}.json", json.dumps(_plain(rows)))
