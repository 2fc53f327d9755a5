"""Random what-ifs: the distributions a user gives (``--sample KEY=DIST``) and the samples drawn.

``DIST`` is ``normal(mean,sd)``, ``uniform(lo,hi)``, ``triangular(lo,mode,hi)`` or
``choice(a,b,...)`` (``surface`` takes only ``choice``). The samples are drawn in the parent,
before anything flies, from a seed: Latin hypercube by default (scipy's ``qmc.LatinHypercube``),
plain random (numpy's ``default_rng``), or Saltelli's scheme (SALib), which allows Sobol
indices. The same seed and N give the same samples bit for bit, whatever runs them. Each value
is the inverse CDF of its distribution at a uniform number (scipy.stats), so each marginal is
exactly the distribution asked for.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from analytic.surfaces import SURFACES
from harness.sim.conditions import RUN_KEYS
from harness.studies.grid import INPUT_RANGES, GridCase, parse_keyed

SAMPLERS = ("lhs", "random", "saltelli")
#: where a sampled key is refused before anything runs (besides the aircraft's mass limits and
#: its rotation speed, which bound the mass and the wind): the input ranges of the project
STATIC_RANGES = INPUT_RANGES
_FORM = re.compile(r"^\s*(normal|uniform|triangular|choice)\s*\((.*)\)\s*$")


def scipy_stats() -> Any:
    """``scipy.stats``, imported where a distribution is evaluated or a sample summarised (``spread``): a grid's
    what-if imports these modules and never draws, and the import cost it most of a second before its first
    case flew."""
    from scipy import stats
    return stats


@dataclass(frozen=True)
class Dist:
    """One key's distribution; ``ppf`` maps uniform numbers in [0, 1) to its values."""

    kind: str
    params: tuple[float, ...] | tuple[str, ...]      # a choice of surfaces: their names

    def _numbers(self) -> tuple[float, ...]:
        """The parameters of a numeric distribution (ValueError for a choice of surfaces)."""
        numbers = tuple(p for p in self.params if not isinstance(p, str))
        if len(numbers) != len(self.params):
            raise ValueError(f"{self.kind}{self.params}: the parameters are not numbers")
        return numbers

    def ppf(self, u: NDArray[np.float64]) -> NDArray[Any]:
        if self.kind == "normal":
            mean, sd = self._numbers()
            return scipy_stats().norm.ppf(u, loc=mean, scale=sd)
        if self.kind == "uniform":
            lo, hi = self._numbers()
            return lo + u * (hi - lo)
        if self.kind == "triangular":
            lo, mode, hi = self._numbers()
            return scipy_stats().triang.ppf(u, (mode - lo) / (hi - lo), loc=lo, scale=hi - lo)
        k = np.minimum((np.asarray(u) * len(self.params)).astype(int), len(self.params) - 1)
        return np.asarray(self.params, dtype=object)[k]

    def cdf(self, x: ArrayLike) -> NDArray[np.float64]:
        """The distribution's CDF (numeric kinds), for the tests' Kolmogorov-Smirnov check."""
        if self.kind == "normal":
            mean, sd = self._numbers()
            return scipy_stats().norm.cdf(x, loc=mean, scale=sd)
        if self.kind == "uniform":
            lo, hi = self._numbers()
            return scipy_stats().uniform.cdf(x, loc=lo, scale=hi - lo)
        if self.kind == "triangular":
            lo, mode, hi = self._numbers()
            return scipy_stats().triang.cdf(x, (mode - lo) / (hi - lo), loc=lo, scale=hi - lo)
        raise ValueError("choice has no continuous CDF")


#: how many parameters each kind of distribution takes (a choice: one or more)
_N_PARAMS = {"normal": 2, "uniform": 2, "triangular": 3}


def parse_dist(key: str, text: str) -> Dist:
    """``KEY=DIST`` -> Dist; ValueError naming the key for anything it cannot use."""
    where = f"--sample {key}"
    if key not in RUN_KEYS:
        raise ValueError(f"{where}: not a run key; a sample takes {', '.join(RUN_KEYS)}")
    m = _FORM.match(text)
    if not m:
        raise ValueError(f"{where}: {text!r} is not normal(mean,sd), uniform(lo,hi), triangular(lo,mode,hi) "
                         "or choice(a,b,...)")
    kind, inner = m.group(1), [p.strip() for p in m.group(2).split(",")]
    if key == "surface":
        return _surface_choice(where, kind, inner)
    try:
        values = tuple(float(p) for p in inner)
    except ValueError:
        raise ValueError(f"{where}: {text!r}: the parameters must be numbers") from None
    if not all(np.isfinite(values)):
        raise ValueError(f"{where}: {text!r}: the parameters must be finite")
    _check_params(where, kind, values)
    return Dist(kind, values)


def _surface_choice(where: str, kind: str, names: list[str]) -> Dist:
    """A surface's distribution: a choice of known surfaces (ValueError otherwise)."""
    if kind != "choice":
        raise ValueError(f"{where}: a surface is sampled with choice(a,b,...)")
    unknown = [p for p in names if p not in SURFACES]
    if unknown:
        raise ValueError(f"{where}: unknown surface(s) {', '.join(unknown)}; known: {', '.join(SURFACES)}")
    return Dist(kind, tuple(names))


def _check_params(where: str, kind: str, values: tuple[float, ...]) -> None:
    """ValueError where the parameters do not make a distribution of ``kind``."""
    need = _N_PARAMS.get(kind)
    if need is not None and len(values) != need:
        raise ValueError(f"{where}: {kind} takes {need} parameters, got {len(values)}")
    if kind == "normal" and values[1] <= 0:
        raise ValueError(f"{where}: normal(mean,sd) needs sd > 0")
    if kind == "uniform" and not values[0] < values[1]:
        raise ValueError(f"{where}: uniform(lo,hi) needs lo < hi")
    if kind == "triangular" and not (values[0] <= values[1] <= values[2] and values[0] < values[2]):
        raise ValueError(f"{where}: triangular(lo,mode,hi) needs lo <= mode <= hi, lo < hi")
    if kind == "choice" and not values:
        raise ValueError(f"{where}: choice() needs one or more values")


def parse_samples(items: Iterable[str]) -> dict[str, Dist]:
    """The ``--sample KEY=DIST`` options -> {key: Dist}, in the order given."""
    return parse_keyed(items, "--sample", "KEY=DIST", parse_dist)


def check_sampler(sampler: str) -> None:
    """ValueError naming ``--sampler`` where ``sampler`` is none of ``SAMPLERS``."""
    if sampler not in SAMPLERS:
        raise ValueError(f"--sampler: {sampler!r}; choose one of {', '.join(SAMPLERS)}")


def unit_samples(d: int, n: int, seed: int, sampler: str = "lhs") -> NDArray[np.float64]:
    """n points in [0, 1)^d: the sampler's design, reproducible from the seed."""
    if n < 1:
        raise ValueError(f"--samples: must be >= 1, got {n}")
    check_sampler(sampler)
    if sampler == "lhs":
        from scipy.stats import qmc
        return qmc.LatinHypercube(d=d, rng=np.random.default_rng(seed)).random(n)
    if sampler == "random":
        return np.random.default_rng(seed).random((n, d))
    if sampler == "saltelli":
        from SALib.sample import sobol  # type: ignore[import-untyped]  # SALib ships no annotations (no py.typed)
        problem = {"num_vars": d, "names": [f"x{i}" for i in range(d)], "bounds": [[0.0, 1.0]] * d}
        u = sobol.sample(problem, n, calc_second_order=False, seed=seed)
        return np.clip(u, 0.0, np.nextafter(1.0, 0.0))
    raise RuntimeError(f"--sampler {sampler!r}: in SAMPLERS but drawn by no branch here")


def draw(dists: Mapping[str, Dist], n: int, seed: int = 0, sampler: str = "lhs") -> dict[str, NDArray[Any]]:
    """{key: values} of the samples (length n, or n (d + 2) for Saltelli)."""
    u = unit_samples(len(dists), n, seed, sampler)
    return {key: dist.ppf(u[:, j]) for j, (key, dist) in enumerate(dists.items())}


def check_ranges(samples: Mapping[str, ArrayLike], limits: Mapping[str, tuple[float, float]],
                 option: str = "--sample") -> None:
    """Refuse, naming the key, any sample outside its physical range.

    ``limits``: the aircraft's own bounds, {"mass_kg": (lo, hi), "headwind_mps": (lo, hi),
    "v_lof_mps": (lo, hi)}; the rest are ``STATIC_RANGES``. ``option``: what gave the values, for the message
    (a grid's and a fixed key's are checked the same way).
    """
    ranges = dict(STATIC_RANGES, **limits)
    for key, values in samples.items():
        if key == "surface" or key not in ranges:
            continue
        lo, hi = ranges[key]
        x = np.asarray(values, dtype=float)
        bad = (x < lo) | (x > hi)
        if np.any(bad):
            if option == "--sample":
                raise ValueError(f"--sample {key}: {int(bad.sum())} of {x.size} samples lie outside the physical "
                                 f"range {lo:g}..{hi:g} (first {x[bad][0]:g}); narrow the distribution")
            raise ValueError(f"{option} {key}: {x[bad][0]:g} lies outside the range this aircraft can fly, "
                             f"{lo:g}..{hi:g}")


def sample_cases(dists: Mapping[str, Dist], samples: Mapping[str, NDArray[Any]],
                 cells: Iterable[GridCase]) -> list[GridCase]:
    """Every grid cell with every sample: (given, run_keys) with the sample's index and values."""
    n = len(next(iter(samples.values())))
    out: list[GridCase] = []
    for cell_given, cell_keys in cells:
        for i in range(n):
            values = {k: (v[i] if k == "surface" else float(v[i])) for k, v in samples.items()}
            out.append((dict(cell_given, sample=i, **values), dict(cell_keys, **values)))
    return out
