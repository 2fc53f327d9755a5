"""Many take-offs from Python: a grid or a sample against the hand methods, and the runway limit
(``harness.whatif``, ``harness.limit``): a ``WhatIf`` and a ``Limit``."""
from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT

if TYPE_CHECKING:
    from harness.studies.sampling import Dist


# -- many take-offs ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class WhatIf:
    """A grid (or a sample) of take-offs against the hand methods (``whatif``).

    Attributes
    ----------
    frame
        one row per case x method: the case's keys, ``method`` (JSBSim's events ``jsbsim_v_lof_crossing``,
        ``jsbsim_rotation``, ``jsbsim_nose_off``, ``jsbsim_liftoff``, ``jsbsim_screen_50ft``, and each hand
        method), ``thrust_model``, ``status``, ``s_m`` [m], ``t_s`` [s], ...
    tables
        the flight manual's tables (a grid) or the spread's (a sample): title -> DataFrame
    errors
        each hand method's error against JSBSim over the cases (a grid; empty for a sample)
    figures
        title -> PNG bytes
    failed
        (case, why) of each case that did not fly or is no valid take-off
    notes
        the sample's convergence and warnings
    """

    frame: pd.DataFrame
    tables: dict[str, pd.DataFrame]
    errors: pd.DataFrame
    figures: dict[str, bytes]
    failed: list[tuple[str, str]]
    notes: list[str]
    dists: dict[str, Any] | None = None
    label_keys: list[str] = field(default_factory=list)


def whatif(grid: Mapping[str, str | Sequence[float] | Sequence[str]] | None = None, aircraft: str = DEFAULT_AIRCRAFT,
           *, sample: Mapping[str, str | Dist] | Sequence[str] | None = None, samples: int | None = None,
           sampler: str = "lhs", seed: int = 0, units: str = "si", regulatory_wind: bool = False,
           processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
           aircraft_root: str | Path | None = None, script: str | Path | None = None, use_cache: bool = True,
           keep_timehistories: str | Path | None = None, executor: str = "local", scheduler: str | None = None,
           large: bool = False, **case: Any) -> WhatIf:
    """Fly a grid or a sample of take-offs and reconcile each with the hand methods.

    Parameters
    ----------
    grid
        axis -> values, a list (``[0, 1000, 2000]``, ``["concrete", "grass"]``) or the command's text
        (``"0:2000:500"``); the axes of ``harness whatif --grid`` (``density_altitude_m`` among them), in SI
        or in a manual's unit (``pressure_altitude_ft``), each checked as the command checks its own
    aircraft
        as for ``fly``
    sample
        key -> distribution, a ``harness.studies.sampling.Dist`` or its text (``{"oat_c": "uniform(0,40)"}``),
        or the command's ``KEY=DIST`` items as ``harness whatif --sample`` takes them, with ``samples``
    samples
        how many samples (with ``sample``; on a grid, each cell flies them all)
    sampler
        "lhs" (a Latin hypercube), "random" or "saltelli" (Saltelli's design, for Sobol indices)
    seed
        the seed the samples are drawn from: the same seed and number give the same samples
    units
        "si" (m) or "us" (ft) in the flight manual's tables
    use_cache
        read a case flown before with the same files, case and code from the cache
    large
        fly more than ``harness.studies.grid.MAX_CASES`` cases (grid cells times samples); refused otherwise
    **case
        the keys fixed for every case

    Returns
    -------
    WhatIf
    """
    from harness.io.case_units import to_si
    from harness.report import whatif as sections
    from harness.runner.ahead import ImportsAhead
    from harness.studies.grid import grid_axes
    from harness.studies.whatif import aircraft_limits, run_cases
    from harness.studies.whatif_plan import failed_cases, plan_whatif
    case = to_si(case)
    plan = plan_whatif(grid_axes(grid, large) if grid else {}, case,
                       lambda: aircraft_limits(aircraft, aircraft_root, script), dists=_sampled(sample),
                       samples=samples, sampler=sampler, seed=seed, large=large)
    # what the figures import, imported while the workers fly
    ahead = ImportsAhead(sections.FIGURE_MODULES)
    try:
        frame = run_cases(aircraft, plan.cases, regulatory_wind=regulatory_wind, processes=processes,
                          case_timeout_s=case_timeout_s, aircraft_root=aircraft_root,
                          keep_timehistories=keep_timehistories, use_cache=use_cache, executor=executor,
                          scheduler=scheduler, script=script, once_flying=ahead.start)
    finally:
        ahead.wait()          # nothing left importing: not when the figures are drawn, nor after an error
    frame.attrs.update(axes=list(plan.axes))
    failed = failed_cases(frame, plan.label_keys)
    cores = processes or os.cpu_count() or 1        # the figures drawn on those the flights used
    if plan.dists is None:
        # while the tables are made
        drawing = sections.start_whatif_figures(frame, units, cores)
        tables, errors = sections.manual_tables(frame, units), sections.method_errors(frame)
        return WhatIf(frame, tables, errors, sections.whatif_figures(drawing), failed, [], None, plan.label_keys)
    tables, notes, pngs = sections.sampled_sections(frame, plan.dists, list(plan.axes), sampler, plan.samples, seed,
                                                    units, cores)
    return WhatIf(frame, tables, pd.DataFrame(), pngs, failed, notes, dict(plan.dists), plan.label_keys)


def _sampled(sample: Mapping[str, str | Dist] | Sequence[str] | None) -> dict[str, Dist] | None:
    """``whatif``'s ``sample``: key -> ``Dist`` or its text (``"uniform(0,40)"``), or ``KEY=DIST`` items."""
    from harness.studies.sampling import Dist, parse_dist, parse_samples
    if not sample:
        return None
    if not isinstance(sample, Mapping):
        return parse_samples(sample)
    return {key: dist if isinstance(dist, Dist) else parse_dist(key, dist) for key, dist in sample.items()}


@dataclass(frozen=True)
class Limit:
    """The largest value of one key that fits a runway (``limit``): JSBSim's and each hand method's.

    Attributes
    ----------
    solve
        the key solved for (``mass_kg``, ``pressure_altitude_m``, ``oat_c``, ``headwind_mps``)
    value
        JSBSim's answer, in that key's unit
    s_m
        JSBSim's distance at it [m]
    methods
        method -> {"document": answer or None, "jsbsim": answer or None} ((a) and (b))
    runs
        each JSBSim run of the search (the key's value, its distance, its status)
    answer
        everything, as ``harness limit --json`` prints it
    envelope
        for the mass: the aircraft's MTOW [kg], whether the runway's answer lies within it, the mass the
        aircraft may take off with (the smaller of the two, ``allowed``) and what limits it ("runway" or
        "MTOW"); None for another key
    """

    solve: str
    value: float
    s_m: float
    methods: dict[str, Any]
    runs: list[dict[str, Any]]
    answer: dict[str, Any] = field(repr=False)
    envelope: dict[str, Any] | None = None


def limit(solve: str, available_m: float, aircraft: str = DEFAULT_AIRCRAFT, *, distance: str = "liftoff",
          factor: float = 1.0, case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
          **case: Any) -> Limit:
    """The largest ``solve`` (mass, pressure altitude, OAT; the strongest tailwind) within ``available_m``.

    Parameters
    ----------
    solve
        "mass_kg", "pressure_altitude_m", "oat_c" or "headwind_mps"
    available_m
        the runway available [m]
    distance
        "liftoff" (the ground roll) or "50ft" (the distance to the screen height)
    factor
        a factor >= 1 on the distance (a margin)
    **case
        the keys fixed

    Raises
    ------
    harness.studies.limit.NoAnswer
        nothing in the key's range fits, or everything does
    """
    from harness.io.case_units import to_si
    from harness.studies.limit import solve as solve_limit
    answer = solve_limit(aircraft, solve, available_m, distance, factor, to_si(case), case_timeout_s=case_timeout_s,
                         aircraft_root=aircraft_root)
    return Limit(answer["solve"], float(answer["value"]), float(answer["s_m"]), answer["methods"], answer["runs"],
                 answer, answer.get("envelope"))
