"""What-if grids: the axes a user gives (``--grid KEY=SPEC``), the cases they span, resolved.

``SPEC`` is ``v1,v2,...`` or ``start:stop:step`` (stop included when it falls on the grid).
Every run key can be an axis, and so can ``density_altitude_m``: with ``oat_c`` given (on the
grid or by ``--set``) the pressure altitude that gives that density at that temperature is
solved for; alone, the ISA temperature of the density altitude is taken.
"""
from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, TypeVar

import numpy as np

from analytic import atmosphere
from analytic.inputs import PHYSICAL_RANGES
from analytic.surfaces import SURFACES
from harness.sim.conditions import RUN_KEYS

GRID_KEYS = (*RUN_KEYS, "density_altitude_m")
#: one case of a grid: ``(given, run_keys)``, the values as the user gave them and what a run takes
GridCase = tuple[dict[str, Any], dict[str, Any]]
_Parsed = TypeVar("_Parsed")
#: a grid larger than this is refused before anything runs (a typo in a step, most likely)
MAX_CASES = 100_000


#: where a grid value or a sampled one is refused before anything flies (besides the aircraft's own mass limits
#: and its rotation speed, which bound the mass and the wind, ``harness.studies.sampling``): the input ranges
INPUT_RANGES = {"mu": (0.0, 1.0), "pressure_altitude_m": (-500.0, 4500.0), **PHYSICAL_RANGES}


#: one axis as a user gives it: ``--grid``'s text (``"0:2000:500"``, ``"concrete,grass"``) or the values
AxisSpec = str | Sequence[float] | Sequence[str]


def parse_spec(key: str, spec: AxisSpec) -> list[float] | list[str]:
    """The values of one axis, from its text or as values; ValueError naming the axis for a bad one. An axis in a
    manual's unit (``headwind_kt``, ``pressure_altitude_ft``, ...: ``harness.io.case_units.ALIASES``) gives its
    values in SI. Values are checked as the text's are: numbers, finite, each once, within the input range."""
    from harness.io.case_units import ALIASES
    where = f"--grid {key}"
    if key in ALIASES:
        si, convert = ALIASES[key]
        given = parse_spec_si(si, spec, where, lambda v: float(convert(v)))
        return given
    if key not in GRID_KEYS:
        raise ValueError(f"{where}: not a grid key; a grid takes {', '.join(GRID_KEYS)} (or {', '.join(ALIASES)} "
                         "in a manual's units)")
    return parse_spec_si(key, spec, where, None)


def parse_spec_si(key: str, spec: AxisSpec, where: str,
                  convert: Callable[[float], float] | None) -> list[float] | list[str]:
    """``parse_spec`` of the SI axis ``key``, its values as given converted by ``convert`` (None: SI already)."""
    if not isinstance(spec, str):
        if not len(spec):
            raise ValueError(f"{where}: no values")
        if key == "surface":
            return _surfaces([str(v) for v in spec], where)
        given = _numbers(spec, where)
    else:
        spec = spec.strip()
        if not spec:
            raise ValueError(f"{where}: no values (give v1,v2,... or start:stop:step)")
        if key == "surface":
            return _surfaces([v.strip() for v in spec.split(",")], where)
        given = _range_values(spec, where) if ":" in spec else _listed_values(spec, where)
    twice = sorted({v for v in given if given.count(v) > 1})
    if twice:
        raise ValueError(f"{where}: {twice[0]:g} is given twice (a grid has each value once)")
    values = list(given) if convert is None else [convert(v) for v in given]
    _check_within_range(key, given, values, where, converted=convert is not None)
    return values


def _surfaces(values: list[str], where: str) -> list[str]:
    """The surfaces of a ``surface`` axis, each known and given once (ValueError otherwise)."""
    unknown = [v for v in values if v not in SURFACES]
    if unknown:
        raise ValueError(f"{where}: unknown surface(s) {', '.join(unknown)}; known: {', '.join(SURFACES)}")
    twice = sorted({v for v in values if values.count(v) > 1})
    if twice:
        raise ValueError(f"{where}: {twice[0]} is given twice (a grid has each value once)")
    return values


def _range_values(spec: str, where: str) -> list[float]:
    """The values of ``start:stop:step``, stop included when it falls on the grid (at most ``MAX_CASES``)."""
    parts = spec.split(":")
    if len(parts) != 3:
        raise ValueError(f"{where}: a range is start:stop:step, got {spec!r}")
    try:
        start, stop, step = (float(p) for p in parts)
    except ValueError:
        raise ValueError(f"{where}: start:stop:step must be numbers, got {spec!r}") from None
    if not np.isfinite([start, stop, step]).all() or step <= 0.0 or stop < start:
        raise ValueError(f"{where}: need start <= stop and step > 0, got {spec!r}")
    n = int(np.floor((stop - start) / step + 1e-9)) + 1
    if n > MAX_CASES:
        raise ValueError(f"{where}: {n} values; at most {MAX_CASES}")
    return [float(round(start + i * step, 12)) for i in range(n)]


def _listed_values(spec: str, where: str) -> list[float]:
    """The values of ``v1,v2,...``, finite numbers (ValueError otherwise)."""
    try:
        values = [float(v) for v in spec.split(",")]
    except ValueError:
        raise ValueError(f"{where}: values must be numbers, got {spec!r}") from None
    if not np.isfinite(values).all():
        raise ValueError(f"{where}: values must be finite, got {spec!r}")
    return values


def _numbers(values: Sequence[object], where: str) -> list[float]:
    """Values given as values, each a finite number (ValueError otherwise; a bool is no number)."""
    numbers = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise ValueError(f"{where}: values must be numbers, got {list(values)!r}")
        numbers.append(float(v))
    if not np.isfinite(numbers).all():
        raise ValueError(f"{where}: values must be finite, got {list(values)!r}")
    return numbers


def _check_within_range(key: str, given: Sequence[float], values: Sequence[float], where: str,
                        converted: bool) -> None:
    """ValueError naming the first value, as given and (``converted``) in SI, outside ``key``'s input range."""
    low, high = INPUT_RANGES.get(key, (-np.inf, np.inf))
    outside = [i for i, v in enumerate(values) if not low <= v <= high]
    if outside:
        shown = f" ({key} {values[outside[0]]:g})" if converted else ""
        raise ValueError(f"{where}: {given[outside[0]]:g}{shown} lies outside the physical range {low:g}..{high:g}"
                         + (f" of {key}" if converted else ""))


def parse_keyed(items: Iterable[str], option: str, form: str,
                parse: Callable[[str, str], _Parsed]) -> dict[str, _Parsed]:
    """``["KEY=TEXT", ...]`` of a repeatable option -> ``{key: parse(key, text)}`` in the order given."""
    out: dict[str, _Parsed] = {}
    for item in items:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep:
            raise ValueError(f"{option} {item}: expected {form}")
        if key in out:
            raise ValueError(f"{option} {key}: given twice")
        out[key] = parse(key, text)
    return out


def check_size(n_cases: int, what: str, large: bool = False, limit: int | None = None) -> None:
    """ValueError naming ``what`` where ``n_cases`` exceeds ``limit`` (default ``MAX_CASES``), unless ``large``
    (``--large``): a request that size is hours of flying, asked for knowingly or not at all."""
    limit = MAX_CASES if limit is None else limit
    if n_cases > limit and not large:
        raise ValueError(f"{what}: {n_cases} cases, more than {limit}; give --large to fly them knowingly")


def parse_grid(items: Iterable[str], large: bool = False) -> dict[str, list[float] | list[str]]:
    """``["KEY=SPEC", ...]`` -> ``{key: [values]}`` in the order given; more than ``MAX_CASES`` cases only
    ``large``."""
    given = parse_keyed(items, "--grid", "KEY=SPEC", parse_spec)
    if not given:
        raise ValueError("--grid: give at least one axis, KEY=SPEC")
    return _axes(given, large)


def grid_axes(grid: Mapping[str, AxisSpec], large: bool = False) -> dict[str, list[float] | list[str]]:
    """``{key: text or values}`` (``{"oat_c": [0, 20, 40], "surface": "concrete,grass"}``) -> ``{key: [values]}``
    in SI, each axis checked as ``parse_grid`` checks the command's; more than ``MAX_CASES`` cases only
    ``large``."""
    if not grid:
        raise ValueError("--grid: give at least one axis")
    return _axes({key: parse_spec(key, spec) for key, spec in grid.items()}, large)


def _axes(given: Mapping[str, list[float] | list[str]], large: bool) -> dict[str, list[float] | list[str]]:
    """Parsed axes as SI axes (an axis in a manual's unit is its SI axis), each once, within ``MAX_CASES``."""
    from harness.io.case_units import si_key
    axes: dict[str, list[float] | list[str]] = {}
    for key, values in given.items():      # an axis in a manual's unit is its SI axis
        if si_key(key) in axes:
            raise ValueError(f"--grid {key}: the axis {si_key(key)} is given twice (in two units)")
        axes[si_key(key)] = values
    if "density_altitude_m" in axes and "pressure_altitude_m" in axes:
        raise ValueError("--grid density_altitude_m: give it or pressure_altitude_m, not both")
    check_size(int(np.prod([len(v) for v in axes.values()])), "--grid", large)
    return axes


def grid_cases(axes: Mapping[str, Sequence[Any]], fixed: Mapping[str, Any]) -> list[GridCase]:
    """Every combination of the axes over the fixed keys: a list of ``(given, run_keys)``.

    ``given`` holds the grid values as the user gave them; ``run_keys`` what a run takes, with a
    density altitude turned into the pressure altitude (and OAT) that give that density.
    """
    if "density_altitude_m" in fixed:
        raise ValueError("--set density_altitude_m: a density altitude is a grid axis (--grid density_altitude_m=...)")
    clash = sorted(set(axes) & set(fixed))
    if clash:
        raise ValueError(f"--grid {clash[0]}: also given by --set or the case file")
    out: list[GridCase] = []
    for combo in itertools.product(*axes.values()):
        given = dict(zip(axes, combo, strict=True))
        keys = dict(fixed)
        keys.update({k: v for k, v in given.items() if k != "density_altitude_m"})
        if "density_altitude_m" in given:
            da = given["density_altitude_m"]
            oat = keys.get("oat_c")
            keys["pressure_altitude_m"] = float(atmosphere.pressure_altitude_for_density_m(da, oat))
            if oat is None:
                keys["oat_c"] = float(atmosphere.isa_temperature_c(da))
        out.append((given, keys))
    return out
