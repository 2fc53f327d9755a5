"""Where a result comes from: the commit, the package versions, the hash of every input file."""
from __future__ import annotations

import hashlib
import platform
import subprocess
from collections.abc import Iterable, Sequence
from importlib import metadata
from pathlib import Path

from harness.sim.model.aircraft import REPO_ROOT

PACKAGES = ("jsbsim", "numpy", "scipy", "pandas", "matplotlib")


def git_commit() -> str:
    """HEAD of the checkout (marked when the work tree differs), or why there is none."""
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True,
                                check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO_ROOT,
                               capture_output=True, text=True, check=True).stdout.strip()
        return commit + (" (with uncommitted changes)" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"


def versions(packages: Iterable[str] = PACKAGES) -> dict[str, str]:
    """The Python version and each package's, or "not installed"."""
    out = {"python": platform.python_version()}
    for package in packages:
        try:
            out[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            out[package] = "not installed"
    return out


def file_hashes(roots: Iterable[tuple[str | Path, Sequence[str]]]) -> dict[str, str]:
    """{name relative to its root: sha256 (16 hex digits)} of the .xml, .py and .toml files.

    ``roots``: (root, [subfolders]) pairs; the names are the same in a checkout and an install,
    so that a baseline made in one is compared file by file with a run in the other.
    """
    out = {}
    for root, subfolders in roots:
        root = Path(root)
        for sub in subfolders:
            folder = root / sub
            if not folder.exists():
                continue
            for f in sorted(folder.rglob("*")):
                if (f.is_file() and f.suffix in (".xml", ".py", ".toml") and "__pycache__" not in f.parts
                        and "jsbsim_root" not in f.relative_to(root).parts):
                    out[str(f.relative_to(root))] = hashlib.sha256(f.read_bytes()).hexdigest()[:16]
    return out


def file_hash(path: str | Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
