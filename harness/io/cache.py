"""A cache of what-if cases and of the report's flights, and of whole reports.

What-if cases: one small JSON file per case, written by the worker that flew it.

The key of a case is a hash of everything its rows depend on: the aircraft and the case's
keys, the rate, every file a run of that aircraft can read (``aircraft_hash``: its folder and those
its XML includes, its profile, the root's engines, systems, scripts and reference figures), the
versions of Python, jsbsim, numpy, scipy and pandas, and the source of ``analytic/`` and
``harness/``. Change any of them and the case is flown again. Each entry is written atomically
as soon as its case has finished, so an interrupted grid keeps what it flew and its next run
starts from there. Failed cases are not cached: a worker that died may not die again.

The report's flights (``harness.runner.flightcache``): one pickle per flight under ``flights/``, keyed by
the files of its aircraft alone (``aircraft_hash``), its case, the case function and the harness's
version, so that a change to one aircraft's files or profile flies that aircraft again and nothing
else. A whole report under ``reports/``, keyed by every flight's key and what else it reads (the
baseline). Pickles are code: the cache is the user's own folder, as Python's own ``__pycache__`` is.

Where: ``$TAKEOFF_HARNESS_CACHE``, else ``$XDG_CACHE_HOME/takeoff-harness``, else
``~/.cache/takeoff-harness``.
"""
from __future__ import annotations

import hashlib
import json
import os
import pickle
import re
from collections.abc import Iterable, Mapping
from functools import lru_cache
from pathlib import Path
from typing import Any

from harness.io import provenance
from harness.io.output import _plain, atomic_write_bytes, atomic_write_text

PACKAGES = ("jsbsim", "numpy", "scipy", "pandas")


def cache_dir() -> Path:
    explicit = os.environ.get("TAKEOFF_HARNESS_CACHE")
    if explicit:
        return Path(explicit)
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "takeoff-harness"


def _digest(hashes: Any) -> str:
    return hashlib.sha256(json.dumps(hashes, sort_keys=True).encode()).hexdigest()


@lru_cache(maxsize=None)
def code_hash() -> str:
    """The source of ``analytic/`` and ``harness/`` (as ``provenance.file_hashes`` hashes it)."""
    here = Path(__file__).resolve().parents[2]
    return _digest(provenance.file_hashes([(here, ["analytic", "harness"])]))


def versions() -> dict[str, str]:
    return provenance.versions(PACKAGES)


def case_key(context: Mapping[str, Any], case: Any) -> str:
    """The cache key of one case: ``context`` (aircraft, rate, hashes, versions) and the case itself."""
    text = json.dumps({"context": context, "case": case}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def discard(key: str, folder: str | Path | None = None) -> None:
    """The entry for ``key`` removed, where there is one (a damaged entry, so that its case flies again)."""
    (Path(folder or cache_dir()) / f"{key}.json").unlink(missing_ok=True)


def load(key: str, folder: str | Path | None = None) -> Any:
    path = Path(folder or cache_dir()) / f"{key}.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def store(key: str, rows: Any, folder: str | Path | None = None) -> None:
    # NaN stays NaN (Python's json reads it back): a distance not reached is not a number
    atomic_write_text(Path(folder or cache_dir()) / f"{key}.json", json.dumps(_plain(rows)))


#: what every aircraft's runs read besides its own folder: the engines and systems of the JSBSim root,
#: the take-off script, and the reference figures (a manual's speeds, the document's stall ratios)
SHARED = ("engine", "systems", "scripts", "reference")
#: the files a run may read, by their suffix (reference/ holds the printed figures as CSV)
READ_SUFFIXES = (".xml", ".py", ".toml", ".csv")
#: an XML attribute that names a file of another aircraft folder (c172m's airframe is c172_roll's)
_FILE_ATTRIBUTE = re.compile(r"""\bfile\s*=\s*["']([^"']+)["']""")


def _tree_hashes(folder: str | Path, relative_to: str | Path) -> dict[str, str]:
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    return {str(f.relative_to(relative_to)): provenance.file_hash(f) for f in sorted(folder.rglob("*"))
            if f.is_file() and f.suffix in READ_SUFFIXES and "__pycache__" not in f.parts}


def _sibling_folders(aircraft_dir: str | Path) -> list[Path]:
    """The other aircraft folders beside ``aircraft_dir`` whose files its XML files include."""
    aircraft_dir = Path(aircraft_dir).resolve()
    out = set()
    for xml in aircraft_dir.rglob("*.xml"):
        for name in _FILE_ATTRIBUTE.findall(xml.read_text(errors="replace")):
            target = (xml.parent / name).resolve()
            if target.parent.parent == aircraft_dir.parent and target.parent != aircraft_dir:
                out.add(target.parent)
    return sorted(out)


def aircraft_hash(aircraft_dir: str | Path, profile_file: str | Path | None, root: str | Path) -> str:
    """Every file one aircraft's runs may read: its folder, the folders of other aircraft its XML includes,
    its profile, and the root's ``SHARED`` folders; nothing of the other aircraft."""
    aircraft_dir = Path(aircraft_dir)
    hashes = {"aircraft": _tree_hashes(aircraft_dir, aircraft_dir.parent),
              "included": {p.name: _tree_hashes(p, p.parent) for p in _sibling_folders(aircraft_dir)},
              "profile": provenance.file_hash(profile_file) if profile_file else None,
              "shared": {d: _tree_hashes(Path(root) / d, root) for d in SHARED}}
    return _digest(hashes)


def files_hash(paths: Iterable[str | Path]) -> str:
    """The hash of some files' contents by their names (a missing file hashes as missing)."""
    return _digest({str(p): provenance.file_hash(p) if Path(p).is_file() else None for p in paths})


def load_pickle(key: str, folder: str | Path) -> Any:
    try:
        return pickle.loads((Path(folder) / f"{key}.pickle").read_bytes())
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError, TypeError, ValueError):
        return None    # absent, cut short or from another version of the code: flown again


def store_pickle(key: str, value: Any, folder: str | Path) -> None:
    # not fsynced: an entry lost to a power cut is flown again; rename keeps a cut-short one out
    atomic_write_bytes(Path(folder) / f"{key}.pickle", pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL),
                       durable=False)
