"""The nightly suite (``suites/nightly.toml``) and the tolerances of a baseline (``tolerances.toml``).

Both are reviewed TOML files. Anything wrong in them is a ``SuiteError`` (exit 2) that names
the file and the entry, before anything flies.
"""
from __future__ import annotations

import fnmatch
import itertools
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from harness.sim import units
from harness.sim.conditions import RUN_KEYS
from harness.sim.model.aircraft import JSBSIM_ROOT, get_profile
from harness.studies.grid import parse_spec

DEFAULT_SUITE = JSBSIM_ROOT / "suites" / "nightly.toml"
#: chart columns a band may refer to (reference/poh_c172m_takeoff_sea_level.csv)
CHART_COLUMNS = ("ground_roll_m", "total_50ft_m")


class SuiteError(ValueError):
    """A suite, baseline or tolerance file that cannot be used (exit 2); the message names it."""


@dataclass(frozen=True)
class Band:
    figure: str
    chart: str
    within_pct: float
    reason: str
    known: str = ""


#: one case of a suite: (aircraft, given (the grid values as the suite gives them), run_keys)
SuiteCase = tuple[str, dict[str, Any], dict[str, Any]]


@dataclass
class Group:
    name: str
    description: str
    aircraft: tuple[str, ...]
    fixed: dict[str, Any]
    axes: dict[str, Any]        # key -> values as the suite gives them
    regulatory_wind: bool = False
    bands: tuple[Band, ...] = ()
    cases: list[SuiteCase] = field(default_factory=list)


def _read_toml(path: str | Path, what: str) -> dict[str, Any]:
    path = Path(path)
    if not path.is_file():
        raise SuiteError(f"{path}: no such {what}")
    try:
        return tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise SuiteError(f"{path}: malformed {what}: {exc}") from None


def _run_keys(fixed: dict[str, Any], given: dict[str, float | str], where: str) -> dict[str, Any]:
    """A case's run keys: the group's ``fixed`` ones and its grid values ``given``, a headwind in knots in m/s."""
    keys = dict(fixed)
    for k, v in given.items():
        if k != "headwind_kt":
            keys[k] = v
        elif isinstance(v, str):        # parse_spec gives names for surfaces only
            raise SuiteError(f"{where}: headwind_kt: {v!r} is not a speed")
        else:
            keys["headwind_mps"] = v * units.KT_MPS
    return keys


def _expand(group: Group, where: str) -> list[SuiteCase]:
    """The group's cases: every aircraft x every combination of its axes."""
    values: dict[str, Sequence[float | str]] = {}
    for key, spec in group.axes.items():
        run_key = "headwind_mps" if key == "headwind_kt" else key
        try:
            values[key] = parse_spec(run_key, str(spec))
        except ValueError as exc:
            raise SuiteError(f"{where}: {exc}") from None
    cases = []
    for aircraft in group.aircraft:
        for combo in itertools.product(*values.values()):
            given = dict(zip(values, combo, strict=True))
            cases.append((aircraft, given, _run_keys(group.fixed, given, where)))
    return cases


#: the entries a [[group]] of a suite may hold
GROUP_ENTRIES = ("name", "description", "aircraft", "set", "grid", "regulatory_wind", "band")


def _aircraft(g: dict[str, Any], where: str) -> list[str]:
    """The group's aircraft, each one whose profile loads."""
    aircraft = g.get("aircraft")
    if not isinstance(aircraft, list) or not aircraft:
        raise SuiteError(f"{where}: aircraft must be a list of aircraft names")
    for a in aircraft:
        try:
            get_profile(a)
        except ValueError as exc:
            raise SuiteError(f"{where}: {exc}") from None
    return aircraft


def _fixed_and_axes(g: dict[str, Any], where: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The group's ``set`` keys (a headwind in knots as m/s) and its ``grid`` axes as the suite gives them."""
    fixed, axes = g.get("set", {}), g.get("grid", {})
    if not isinstance(fixed, dict) or not isinstance(axes, dict):
        raise SuiteError(f"{where}: set and grid are tables (set = {{ key = value }})")
    for key in list(fixed) + list(axes):
        if key not in RUN_KEYS and key != "headwind_kt":
            raise SuiteError(f"{where}: {key!r} is not a run key ({', '.join(RUN_KEYS)}, headwind_kt)")
    clash = set(fixed) & set(axes)
    if clash:
        raise SuiteError(f"{where}: {sorted(clash)[0]} is both in set and in grid")
    if {"headwind_kt", "headwind_mps"} <= set(fixed) | set(axes):
        raise SuiteError(f"{where}: give headwind_kt or headwind_mps, not both")
    fixed = dict(fixed)
    if "headwind_kt" in fixed:           # knots at the unit boundary, as on the grid
        fixed["headwind_mps"] = float(fixed.pop("headwind_kt")) * units.KT_MPS
    return fixed, dict(axes)


def _bands(g: dict[str, Any], where: str) -> tuple[Band, ...]:
    """The group's bands against the chart."""
    bands = []
    for b in g.get("band", []):
        try:
            band = Band(str(b["figure"]), str(b["chart"]), float(b["within_pct"]), str(b["reason"]),
                        str(b.get("known", "")))
        except (KeyError, TypeError, ValueError) as exc:
            raise SuiteError(f"{where}: a band needs figure, chart, within_pct and reason ({exc})") from None
        if band.chart not in CHART_COLUMNS or band.within_pct <= 0:
            raise SuiteError(f"{where}: band {band.figure}: chart one of {', '.join(CHART_COLUMNS)}, "
                             "within_pct > 0")
        bands.append(band)
    return tuple(bands)


def _group(g: dict[str, Any], where: str) -> Group:
    """One [[group]] entry of a suite, with its cases."""
    unknown = set(g) - set(GROUP_ENTRIES)
    if unknown:
        raise SuiteError(f"{where}: unknown entry {sorted(unknown)[0]!r}")
    if not isinstance(g.get("name"), str) or not g["name"]:
        raise SuiteError(f"{where}: needs a name")
    aircraft = _aircraft(g, where)
    fixed, axes = _fixed_and_axes(g, where)
    group = Group(g["name"], str(g.get("description", "")), tuple(aircraft), fixed, axes,
                  bool(g.get("regulatory_wind", False)), _bands(g, where))
    group.cases = _expand(group, where)
    return group


def load_suite(path: str | Path = DEFAULT_SUITE) -> list[Group]:
    """The groups of a suite file, each with its cases; ``SuiteError`` naming the file and entry."""
    data = _read_toml(path, "suite file")
    entries = data.get("group")
    if not isinstance(entries, list) or not entries:
        raise SuiteError(f"{path}: a suite needs one or more [[group]] entries")
    groups = [_group(g, f"{path}: group {g.get('name', i + 1)!s}") for i, g in enumerate(entries)]
    names = [g.name for g in groups]
    if len(set(names)) != len(names):
        raise SuiteError(f"{path}: two groups share a name")
    return groups


@dataclass(frozen=True)
class Tolerance:
    figures: str          # fnmatch pattern on "group/figure"
    rel: float
    abs: float
    reason: str

    def allows(self, baseline: float, now: float) -> bool:
        """|now - baseline| <= abs + rel |baseline|; NaN (not reached) only matches NaN."""
        if baseline != baseline or now != now:
            return baseline != baseline and now != now
        return abs(now - baseline) <= self.abs + self.rel * abs(baseline)

    def width(self, baseline: float) -> float:
        return self.abs + self.rel * abs(baseline) if baseline == baseline else 0.0


def load_tolerances(path: str | Path) -> list[Tolerance]:
    """The tolerances of a baseline folder, in file order (the first match applies)."""
    data = _read_toml(path, "tolerance file")
    entries = data.get("tolerance")
    if not isinstance(entries, list) or not entries:
        raise SuiteError(f"{path}: needs one or more [[tolerance]] entries")
    out = []
    for i, t in enumerate(entries):
        where = f"{path}: tolerance {i + 1}"
        try:
            tol = Tolerance(str(t["figures"]), float(t.get("rel", 0.0)), float(t.get("abs", 0.0)), str(t["reason"]))
        except (KeyError, TypeError, ValueError) as exc:
            raise SuiteError(f"{where}: needs figures, reason and rel and/or abs ({exc})") from None
        if not (0 <= tol.rel < float("inf") and 0 <= tol.abs < float("inf")) or not tol.reason.strip():
            raise SuiteError(f"{where}: rel and abs must be finite and >= 0, and the reason given")
        out.append(tol)
    return out


def tolerance_for(tolerances: Sequence[Tolerance], group: str, figure: str, path: str | Path) -> Tolerance:
    """The first tolerance whose pattern matches ``group/figure``; a figure none covers is an error."""
    name = f"{group}/{figure}"
    for tol in tolerances:
        if fnmatch.fnmatchcase(name, tol.figures):
            return tol
    raise SuiteError(f"{path}: no tolerance covers {name}")
