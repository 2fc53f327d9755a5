"""The version of takeoff-harness, written in one place: ``[project] version`` in pyproject.toml.

An install (a wheel, or the editable install of ``make``) writes it into the distribution's
metadata, where ``importlib.metadata`` reads it; the source on ``sys.path`` without any install
reads the checkout's pyproject.toml itself. ``harness.__version__`` and ``harness --version`` show it.
"""
from __future__ import annotations

import tomllib
from importlib import metadata
from pathlib import Path

#: the distribution's name, pyproject.toml's ``[project] name``
DISTRIBUTION = "takeoff-harness"


def _version() -> str:
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        pyproject = Path(__file__).resolve().parents[1] / "pyproject.toml"
        try:
            return str(tomllib.loads(pyproject.read_text())["project"]["version"])
        except (OSError, KeyError, tomllib.TOMLDecodeError):
            return "unknown (not installed)"


__version__ = _version()
