"""Case keys from the command line (``--set KEY=VALUE``) and from case files (TOML).

Both end in ``analytic.inputs.build_case``; every error is a ValueError whose text
names the key (or the file) and the reason.
"""
from __future__ import annotations

import tomllib
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from analytic.inputs import _STRING_KEYS, KEYS, did_you_mean
from harness.io import case_units


def parse_set(items: Iterable[str] | None, known: Sequence[str] | None = None) -> dict[str, float | str]:
    """``["mass_kg=900", "surface=grass"]`` -> {"mass_kg": 900.0, "surface": "grass"}; ``known``: the keys the
    command takes (default every key), which a misspelt key's message lists, the closest named."""
    known = tuple(KEYS) if known is None else tuple(known)
    out: dict[str, float | str] = {}
    for item in items or ():
        key, sep, text = item.partition("=")
        key, text = key.strip(), text.strip()
        if not sep or not key:
            raise ValueError(f"--set {item!r}: expected KEY=VALUE")
        if key in case_units.KEYS and case_units.si_key(key) in known:
            try:
                out[key] = float(text)
            except ValueError:
                raise ValueError(f"--set {key}: {text!r} is not a number") from None
            continue
        if key not in known:
            if key in KEYS:
                from harness.sim.conditions import RUN_KEYS
                if tuple(known) == tuple(RUN_KEYS):
                    raise ValueError(f"--set {key}: not a condition of a JSBSim run (the model defines it); a run "
                                     f"takes {', '.join(known)}")
                raise ValueError(f"--set {key}: not a key this command takes; it takes {', '.join(known)}")
            raise ValueError(f"--set {key}: unknown key{did_you_mean(key, known)}; known keys: {', '.join(known)}")
        if key in _STRING_KEYS:
            out[key] = text
            continue
        try:
            out[key] = float(text)
        except ValueError:
            raise ValueError(f"--set {key}: {text!r} is not a number [{KEYS[key].unit}]") from None
    return out


def read_case_file(path: str | Path) -> dict[str, Any]:
    """Read a flat TOML case file of ``KEYS`` (e.g. ``mass_kg = 950.0``)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ValueError(f"case file {path}: no such file") from None
    except OSError as exc:          # a folder, a file it may not read
        raise ValueError(f"case file {path}: cannot be read ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise ValueError(f"case file {path}: not valid TOML ({exc})") from None
    unknown = sorted(set(data) - set(KEYS) - set(case_units.KEYS))
    if unknown:
        raise ValueError(f"case file {path}: unknown key(s) {', '.join(unknown)}; known keys: {', '.join(KEYS)}")
    for key, value in data.items():
        if key in case_units.KEYS:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"case file {path}: {key} must be a number, got {value!r}")
            continue
        wants_name = key in _STRING_KEYS
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if (isinstance(value, str) if wants_name else number) is False:
            kind = "a name (string)" if wants_name else f"a number [{KEYS[key].unit}]"
            raise ValueError(f"case file {path}: {key} must be {kind}, got {value!r}")
    return data


def gather(case_file: str | Path | None = None, set_items: Iterable[str] | None = None,
           known: Sequence[str] | None = None) -> dict[str, Any]:
    """Keys from a case file, then --set overrides on top; ``known``: the keys the command takes (``parse_set``)."""
    keys = read_case_file(case_file) if case_file else {}
    given = parse_set(set_items, known)
    for key in given:             # --set overrides the file's key in whichever unit either gives it
        for other in [k for k in keys if case_units.si_key(k) == case_units.si_key(key) and k != key]:
            keys.pop(other)
    keys.update(given)
    return case_units.to_si(keys)
