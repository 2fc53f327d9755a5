"""A what-if planned before anything flies: its grid's axes and its sample's draws as cases, every rule checked.

A what-if is a grid (axes of values), a sample (keys drawn from distributions, ``harness.studies.sampling``)
or a sample on every cell of a grid, over the keys fixed for every case. The rules a request must keep are
checked here, each refusal naming the option and the reason, so that a bad request costs no flight: a mass,
a wind or a rotation speed the aircraft cannot fly; a key given twice (sampled and on the grid or set); a
density-altitude grid with a sampled pressure altitude or OAT; both ``mu`` and ``surface``; a sample size
that is hours of flying.
"""
from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from harness.studies.grid import GridCase, check_size, grid_cases
from harness.studies.sampling import Dist, check_ranges, check_sampler, draw, sample_cases

#: the keys whose range is the aircraft's own (its masses, the wind within its rotation speed, the rotation
#: speed): checked against ``harness.studies.whatif.aircraft_limits``, asked of the model once
BOUNDED_KEYS = frozenset({"mass_kg", "headwind_mps", "v_lof_mps"})
#: the aircraft's bounds, asked for only where a bounded key is given
Limits = Mapping[str, tuple[float, float]]


@dataclass(frozen=True)
class WhatIfPlan:
    """The cases of a what-if, and how its rows are named.

    Attributes
    ----------
    axes
        the grid's axes, key -> values in SI ({} for a sample alone)
    cases
        ``(given, run_keys)`` per case (``harness.studies.grid.grid_cases``), a sample's index and values in
        ``given``
    label_keys
        the keys that name a case in the tables and in the list of failed cases
    dists
        key -> distribution of a sample, or None for a grid
    samples
        the number of samples N (0 for a grid)
    """

    axes: dict[str, list[float] | list[str]]
    cases: list[GridCase]
    label_keys: list[str]
    dists: dict[str, Dist] | None = None
    samples: int = 0


def plan_whatif(axes: Mapping[str, list[float] | list[str]], fixed: Mapping[str, Any],
                limits: Callable[[], Limits], *, dists: Mapping[str, Dist] | None = None,
                samples: int | None = None, sampler: str = "lhs", seed: int = 0, large: bool = False) -> WhatIfPlan:
    """The cases of a grid ``axes`` (key -> SI values), sampled ``dists`` or both, over the ``fixed`` keys.

    ``limits`` gives the aircraft's bounds (``BOUNDED_KEYS``), called at most once and only where a bounded key
    is on the grid, set or sampled. ValueError, naming the option, for a request that breaks a rule.
    """
    if not axes and not dists:
        raise ValueError("--grid or --sample: give at least one axis or one sampled key")
    bounds = functools.cache(limits)      # asked of the model once, where first needed
    _check_bounded(axes, fixed, bounds)
    if not dists:
        return WhatIfPlan(dict(axes), grid_cases(axes, fixed), list(axes))
    n = _checked_samples(samples, dists, axes, fixed, sampler, large)
    drawn = draw(dists, n, seed=seed, sampler=sampler)
    check_ranges(drawn, bounds())
    cells = grid_cases(axes, fixed) if axes else [({}, dict(fixed))]
    return WhatIfPlan(dict(axes), sample_cases(dists, drawn, cells), [*axes, "sample", *dists], dict(dists), n)


def _check_bounded(axes: Mapping[str, Sequence[Any]], fixed: Mapping[str, Any],
                   bounds: Callable[[], Limits]) -> None:
    """A mass, a wind or a rotation speed the aircraft cannot fly: refused before anything flies, as a sample's
    is, rather than flown and failed case by case."""
    if not BOUNDED_KEYS & (set(axes) | set(fixed)):
        return
    check_ranges({k: v for k, v in axes.items() if k in BOUNDED_KEYS}, bounds(), "--grid")
    check_ranges({k: [fixed[k]] for k in BOUNDED_KEYS & set(fixed) if isinstance(fixed[k], (int, float))},
                 bounds(), "--set")


def _checked_samples(samples: int | None, dists: Mapping[str, Dist], axes: Mapping[str, Sequence[Any]],
                     fixed: Mapping[str, Any], sampler: str, large: bool) -> int:
    """The number of samples N, after every rule a sample keeps (ValueError naming the option)."""
    if samples is None:
        raise ValueError("--samples: give the number of samples N with --sample")
    clash = sorted(set(dists) & (set(axes) | set(fixed)))
    if clash:
        raise ValueError(f"--sample {clash[0]}: also given by --grid, --set or the case file")
    if "density_altitude_m" in axes and {"oat_c", "pressure_altitude_m"} & set(dists):
        raise ValueError("--sample: a density-altitude grid fixes the pressure altitude and OAT of each cell; "
                         "sample neither with it")
    if {"mu", "surface"} <= set(dists) | set(axes) | set(fixed):
        raise ValueError("--sample mu: mu and surface both given (sampled, on the grid or set); give one")
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        raise ValueError(f"--samples: a whole number of at least 1, got {samples!r}")
    check_sampler(sampler)
    # before anything is drawn: a million samples are hours of flying and a gigabyte of cases
    drawn_n = samples * (len(dists) + 2 if sampler == "saltelli" else 1)
    cells = int(np.prod([len(v) for v in axes.values()])) if axes else 1
    check_size(cells * drawn_n, "--samples" + (" on the grid" if axes else ""), large)
    return samples


def failed_cases(frame: pd.DataFrame, label_keys: Sequence[str]) -> list[tuple[str, str]]:
    """(case, why) of each case of ``frame`` (``run_cases``'s rows) that did not fly or is no valid take-off."""
    rows = frame[(frame.method == "failed") | ((frame.method == "jsbsim_liftoff") & (frame.status != "ok"))]
    return [(", ".join(f"{k} = {r[k]}" for k in label_keys), str(r["status"])) for _, r in rows.iterrows()]
