"""The harness from Python: the functions the commands are built on, with the names a user imports.

``import harness`` gives them (``harness.__all__``). Each takes the case keys of ``harness keys`` as keyword
arguments, SI with the unit in the name (``mass_kg=1043``, ``pressure_altitude_m=1500``, ``oat_c=30``,
``surface="grass"``), and returns a dataclass or a DataFrame whose columns carry their units the same way.

=====================  ==================================================================================
``hand(**case)``       every hand method of the reference document on one case (no JSBSim)
``fly(aircraft, ...)``  one JSBSim take-off: a ``Run`` (events, run checks, time history, ``plot()``)
``compare(run)``       that take-off against every hand method, (a) the document's aeroplane and (b) the
                       run's own: a ``Comparison``
``whatif(grid, ...)``  a grid (or a sample) of take-offs against the hand methods: a ``WhatIf``
``limit(...)``         the largest mass (or altitude, OAT, tailwind) a runway allows: a ``Limit``
``validate(...)``      an aircraft over a flight manual's take-off charts and climb tables: a ``Validation``
``calibrate(...)``     a base aircraft calibrated on one row of its manual's chart: a ``Calibrated`` folder
``write_report(out)``  the reconciliation report of the default case matrix, written to ``out`` (named
                       so because ``harness.report`` is the package of its sections)
``register_method(f)``  a hand method of your own beside the document's, in every table and figure after
=====================  ==================================================================================

Hand methods that installed packages publish (the entry-point group ``takeoff_harness.methods``) are
registered when this module loads; one that cannot be loaded is a warning naming it.

Errors: a bad input raises ``ValueError`` naming the key and the reason (the commands' exit 2); JSBSim
failing a run raises ``RuntimeError`` (exit 1). A take-off that flew but did not lift off is no error: its
``Run.status`` says why.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from harness.report.core import Report
    from harness.sim.record.timehistory import RunResult

__all__ = ["Calibrated", "Comparison", "Limit", "Run", "Validation", "WhatIf", "calibrate", "compare", "fly", "hand",
           "in_units", "limit", "register_method", "unregister_method", "validate", "whatif", "write_report"]


# -- hand methods of your own ------------------------------------------------------------------------------------
def register_method(method: Callable[..., Any], *, id: str | None = None, label: str | None = None,
                    source: str | None = None, role: str = "hand", replace: bool = False) -> Any:
    """Add a hand method beside the document's: ``hand``, ``compare``, ``whatif``, ``validate``, ``limit``,
    ``write_report`` and the nightly list it from then on.

    Parameters
    ----------
    method
        ``method(case) -> GroundRoll | (s_m, t_s)``: a function of one ``analytic.Takeoff`` (every field SI,
        named with its unit) returning the distance [m] and time [s] from brake release to v_LOF; it may
        broadcast over a sweep of cases (fields that are arrays), else it is called case by case. Or an
        ``analytic.HandMethod``.
    id, label, source
        its name in every frame and file (letters, digits, ``_``), how tables name it, and where it is
        published; by default the function's name (its ``label`` and ``source`` attributes where it has them)
        and its docstring's first line
    role
        "hand" (default), "estimate" or "reference"
    replace
        replace a method of yours registered before under the same id

    Returns
    -------
    analytic.HandMethod
        what was registered. A method that raises, or answers NaN, a figure that is not positive or the
        wrong shape fails for that case only: its rows say "failed" with the reason, the others report.
    """
    from analytic import registry
    return registry.register(method, id=id, label=label, source=source, role=role, replace=replace)


def unregister_method(method_id: str) -> None:
    """Remove a method ``register_method`` added.

    Parameters
    ----------
    method_id
        its id [-] (the document's methods cannot be removed: ValueError)
    """
    from analytic import registry
    registry.unregister(method_id)


def _load_published_methods() -> None:
    import warnings

    from harness.reconcile.added_methods import load_entry_points
    for line in load_entry_points():
        warnings.warn(line, stacklevel=2)


_load_published_methods()


# -- one case by the hand methods -----------------------------------------------------------------------------
def hand(*, regulatory_wind: bool = False, units: str = "si", **case: Any) -> pd.DataFrame:
    """Every hand method of the reference document (and any registered) on one case: a DataFrame, one row per
    method.

    Parameters
    ----------
    regulatory_wind
        count 50 % of a headwind and 150 % of a tailwind (JAR-OPS 1.530(c)(6)) first
    units
        "si" (default) or "us": ``s_ft`` [ft] in place of ``s_m`` (``in_units``)
    **case
        the case keys of ``harness keys`` (``mass_kg``, ``pressure_altitude_m``, ``oat_c``, ``mu`` or
        ``surface``, ``headwind_mps``, ...); the m-file's C172 where a key is not given

    Returns
    -------
    DataFrame
        ``method`` (``analytic.METHODS``: Eq. (5) closed form, Eq. (15) estimate, Eq. (23) log formula,
        Table 3 Euler, the adaptive ODE like the m-file's ode23 and the DOP853 reference), ``label``, ``s_m``
        the ground roll to v_LOF [m] and ``t_s`` its time [s]. A case that cannot reach v_LOF raises ValueError;
        an added method that fails has NaN and a warning naming it.
    """
    import warnings

    from analytic import LABELS, registry
    from harness.io.case_units import to_si
    from harness.io.output_units import check_units
    from harness.io.output_units import in_units as convert
    from harness.reconcile.hand import hand_results
    check_units(units)             # an unknown system refused before anything runs
    _, results, _ = hand_results(to_si(case), regulatory_wind)
    for line in registry.take_failures():
        warnings.warn(line, stacklevel=2)
    rows = [{"method": m, "label": LABELS[m], "s_m": float(r.s_m), "t_s": float(r.t_s)} for m, r in results.items()]
    return convert(pd.DataFrame(rows), units)


def in_units(frame: pd.DataFrame, units: str = "us") -> pd.DataFrame:
    """Any frame the API returns (``Comparison.table``, ``WhatIf.frame``, ``Validation.cells``, ...) in ``units``:
    "us" renames each SI column with its US unit and converts it (``_m`` to ``_ft``, ``_kg`` to ``_lb``, ``_mps``
    to ``_kt``, ``_n`` to ``_lbf``; the international foot, pound and knot, standard gravity), "si" returns it.

    Parameters
    ----------
    frame
        columns named with their SI unit [m, kg, m/s, N]
    units
        "us" (default) or "si"
    """
    from harness.io.output_units import in_units as convert
    return convert(frame, units)


# -- one JSBSim take-off --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Run:
    """One JSBSim take-off (``fly``).

    Attributes
    ----------
    result
        the harness's record of the run (``harness.sim.record.timehistory.RunResult``): what was flown
        (``conditions``, SI), the model's parameters (``model``), the rate and steps
    """

    result: RunResult = field(repr=False)

    @property
    def aircraft(self) -> str:
        return self.result.aircraft

    @property
    def status(self) -> str:
        """"ok", "no lift-off: <why>" or "not a take-off: <why>" (a run check broken)."""
        return self.result.status

    @property
    def events(self) -> dict[str, dict[str, float] | None]:
        """Event name -> ``{"t_s", "s_m"}`` from brake release (None where not reached): ``brake_release``,
        ``v_lof_crossing`` (the airspeed crossing v_LOF, the document's end of the ground roll), ``rotation``,
        ``nose_off``, ``liftoff`` (the wheels leave the runway for good), ``screen_50ft``."""
        return dict(self.result.events)

    @property
    def checks(self) -> dict[str, Any]:
        """The run checks (``harness.sim.record.timehistory.run_checks``): the measures and what broke."""
        return dict(self.result.checks)

    @property
    def timehistory(self) -> pd.DataFrame:
        """The time history, SI, one row per recorded step: ``t_s``, ``vcas_mps``, ``vtas_mps``, ``vg_mps``,
        ``s_m``, ``h_agl_m``, ``thrust_n``, ``drag_n``, ``lift_n``, ``gear_fx_n``, ``alpha_deg``,
        ``theta_deg``, ``rpm``, ``power_w``, ``rho_kgm3``, ``wow`` and the rest of ``harness.sim.flight.recorder``."""
        return self.result.timehistory

    def _event(self, name: str, key: str) -> float:
        e = self.result.events.get(name)
        return float(e[key]) if e else float("nan")

    @property
    def ground_roll_m(self) -> float:
        """Brake release to lift-off [m]; NaN without a lift-off."""
        return self._event("liftoff", "s_m")

    @property
    def liftoff_s(self) -> float:
        """Time from brake release to lift-off [s]; NaN without a lift-off."""
        return self._event("liftoff", "t_s")

    @property
    def total_50ft_m(self) -> float:
        """Brake release to 50 ft above the runway [m] (CS/FAR 23's screen height); NaN where not reached."""
        return self._event("screen_50ft", "s_m")

    def summary(self) -> str:
        """The run in a few lines, as ``harness run`` prints it."""
        return self.result.summary()

    def plot(self) -> Figure:
        """Airspeed and height against the distance from brake release, the events marked: a matplotlib Figure
        (``harness.presentation.figures.run_figure``; a notebook shows it as the cell's value)."""
        from harness.presentation import figures
        return figures.run_figure(self.result, f"{self.aircraft}: {self.status}")

    def __str__(self) -> str:
        return self.summary()

    def __repr__(self) -> str:
        c = self.result.conditions
        return (f"Run({self.aircraft!r}, mass_kg={c.mass_kg:.1f}, pressure_altitude_m={c.pressure_altitude_m:g}, "
                f"oat_c={c.oat_c:g}, status={self.status!r}, ground_roll_m={self.ground_roll_m:.1f}, "
                f"total_50ft_m={self.total_50ft_m:.1f})")


def fly(aircraft: str | None = DEFAULT_AIRCRAFT, *, case_file: str | Path | None = None, regulatory_wind: bool = False,
        rate_hz: float = 120.0, aircraft_root: str | Path | None = None, script: str | Path | None = None,
        case_timeout_s: float = CASE_TIMEOUT_S, root: str | Path | None = None, **case: Any) -> Run:
    """One JSBSim take-off of ``aircraft``, flown in a worker process (a JSBSim crash comes back as an error).

    Parameters
    ----------
    aircraft
        a project aircraft (``c172_roll``, ``c172m``, ``c172s``), a jsbsim package aircraft, or one in
        ``aircraft_root``; None with ``script``: the script's own
    case_file
        a case file (TOML, the keys of ``harness keys``); ``case`` overrides it key by key
    regulatory_wind
        count 50 % of a headwind and 150 % of a tailwind (JAR-OPS 1.530(c)(6))
    rate_hz
        JSBSim's integration rate [Hz]
    aircraft_root
        a folder of your own aircraft (DIR/NAME/NAME.xml, its takeoff.toml), searched first
    script
        your own JSBSim take-off script, flown as written under the harness's recorder and checks
    case_timeout_s
        wall-clock limit of the run [s]
    root
        another JSBSim root than the project's (its aircraft/, engine/, systems/, scripts/)
    **case
        the case keys (``mass_kg``, ``pressure_altitude_m``, ``oat_c``, ``surface``, ``headwind_mps``, ...)

    Returns
    -------
    Run
    """
    from harness.io.case_units import to_si
    from harness.io.caseio import read_case_file
    from harness.runner.batch import run_batch
    keys = dict(read_case_file(case_file)) if case_file else {}
    keys.update(case)
    keys = to_si(keys)
    [outcome] = run_batch(aircraft, [keys],
                          regulatory_wind=regulatory_wind, processes=1, rate_hz=rate_hz, root=root,
                          aircraft_root=aircraft_root, case_timeout_s=case_timeout_s, script=script)
    if outcome.ok and outcome.result is not None:
        return Run(outcome.result)
    raise (ValueError if outcome.kind == "input" else RuntimeError)(outcome.error)


# -- the run against the hand methods -------------------------------------------------------------------------
@dataclass(frozen=True)
class Comparison:
    """A JSBSim take-off against every hand method (``compare``).

    Attributes
    ----------
    table
        one row per method x thrust model: ``method``, ``thrust_model`` ("document": (a), the m-file's
        aeroplane and propeller under the run's conditions; "jsbsim": (b), matched to the run's own
        propeller, aerodynamics and friction), ``status`` ("ok", "no_liftoff", "not_applicable"), ``s_m`` [m],
        ``t_s`` [s], ``note`` (why, where not "ok"), ``ds_vs_crossing_pct``, ``dt_vs_crossing_pct`` (against
        JSBSim's v_LOF crossing), ``ds_vs_liftoff_pct``, ``dt_vs_liftoff_pct`` (against its lift-off) [%]
    reasons
        thrust model -> why its case could not be built ({} where both were)
    notes
        how (b) was read from the run where it is not plain
    gap_budget
        the gap between the matched ODE (b) and JSBSim at the v_LOF crossing split into its causes
        [m] (``harness.reconcile.compare.gap_budget``), or None with ``gap_budget_why``
    """

    run: Run = field(repr=False)
    table: pd.DataFrame
    reasons: dict[str, str]
    notes: tuple[str, ...]
    gap_budget: dict[str, float] | None
    gap_budget_why: str = ""

    def methods(self, thrust_model: str = "jsbsim") -> pd.DataFrame:
        """The rows of one thrust model ("document" or "jsbsim"), indexed by method."""
        return self.table[self.table["thrust_model"] == thrust_model].set_index("method")


def compare(run: Run) -> Comparison:
    """``run`` against every hand method of the document, (a) and (b).

    Each method (Eq. (5), Eq. (15), Eq. (23), Table 3's Euler, the ODEs) is solved twice: (a) for the m-file's
    aeroplane and propeller under the run's conditions, (b) matched to the run (its propeller's thrust
    against speed, its aerodynamics and friction as JSBSim flew them); each distance [m] and time [s] is set
    against JSBSim's v_LOF crossing and its lift-off [%].

    Parameters
    ----------
    run
        a ``Run`` of ``fly``

    Returns
    -------
    Comparison

    Raises
    ------
    ValueError
        where the run never crossed v_LOF or broke a run check: there is nothing to compare
    """
    from harness.reconcile.compare import compare_many, gap_budget, matched_ode_m
    result = run.result
    if result.events.get("v_lof_crossing") is None or result.checks.get("broken"):
        raise ValueError(f"{result.aircraft}: nothing to compare: {result.status}")
    [got] = compare_many([result])
    if got.table is None:
        raise ValueError(got.error or "no hand-method case could be built for this run")
    budget: dict[str, float] | None = None
    why = got.reasons.get("jsbsim", "")
    if got.matched is not None:
        try:
            budget = gap_budget(result, got.matched, s_model_m=matched_ode_m(got.table))
        except (ValueError, RuntimeError) as exc:
            why = str(exc)
    return Comparison(run, got.table, dict(got.reasons), tuple(got.notes), budget, why)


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


def _grid_items(grid: Mapping[str, Any]) -> list[str]:
    """``{"oat_c": [0, 20, 40], "surface": "concrete,grass"}`` as the command's ``KEY=SPEC`` items."""
    items = []
    for key, values in grid.items():
        spec = values if isinstance(values, str) else ",".join(str(v) for v in values)
        items.append(f"{key}={spec}")
    return items


def whatif(grid: Mapping[str, Any] | None = None, aircraft: str = DEFAULT_AIRCRAFT, *,
           sample: Mapping[str, str] | Sequence[str] | None = None, samples: int | None = None, sampler: str = "lhs",
           seed: int = 0, units: str = "si", regulatory_wind: bool = False, processes: int | None = None,
           case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
           script: str | Path | None = None, use_cache: bool = True, keep_timehistories: str | Path | None = None,
           executor: str = "local", scheduler: str | None = None, large: bool = False, **case: Any) -> WhatIf:
    """Fly a grid or a sample of take-offs and reconcile each with the hand methods.

    Parameters
    ----------
    grid
        axis -> values, a list (``[0, 1000, 2000]``, ``["concrete", "grass"]``) or the command's text
        (``"0:2000:500"``); the axes of ``harness whatif --grid`` (``density_altitude_m`` among them)
    aircraft
        as for ``fly``
    sample
        key -> distribution (``{"oat_c": "uniform(0,40)"}``), or the command's ``KEY=DIST`` items as ``harness
        whatif --sample`` takes them, with ``samples``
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
    from harness.report import whatif as sections
    from harness.studies.grid import check_size, grid_cases, parse_grid
    from harness.studies.sampling import check_ranges, draw, parse_samples, sample_cases
    from harness.studies.whatif import aircraft_limits, run_cases
    if not grid and not sample:
        raise ValueError("--grid or --sample: give at least one axis or one sampled key")
    from harness.io.case_units import to_si
    case = to_si(case)
    axes = parse_grid(_grid_items(grid), large) if grid else {}
    bounded = {"mass_kg", "headwind_mps", "v_lof_mps"}
    limits = None
    if bounded & (set(axes) | set(case)):
        # a mass, a wind or a rotation speed the aircraft cannot fly: refused before anything flies, as a
        # sample's is, rather than flown and failed case by case
        limits = aircraft_limits(aircraft, aircraft_root, script)
        check_ranges({k: v for k, v in axes.items() if k in bounded}, limits, "--grid")
        check_ranges({k: [case[k]] for k in bounded & set(case) if isinstance(case[k], (int, float))}, limits,
                     "--set")
    options: dict[str, Any] = dict(regulatory_wind=regulatory_wind, processes=processes,
                                   case_timeout_s=case_timeout_s, aircraft_root=aircraft_root,
                                   keep_timehistories=keep_timehistories, use_cache=use_cache, executor=executor,
                                   scheduler=scheduler, script=script)
    dists = None
    if sample:
        items = [f"{k}={v}" for k, v in sample.items()] if isinstance(sample, Mapping) else list(sample)
        dists = parse_samples(items)
        if samples is None:
            raise ValueError("--samples: give the number of samples N with --sample")
        clash = sorted(set(dists) & (set(axes) | set(case)))
        if clash:
            raise ValueError(f"--sample {clash[0]}: also given by --grid, --set or the case file")
        if "density_altitude_m" in axes and {"oat_c", "pressure_altitude_m"} & set(dists):
            raise ValueError("--sample: a density-altitude grid fixes the pressure altitude and OAT of each cell; "
                             "sample neither with it")
        if {"mu", "surface"} <= set(dists) | set(axes) | set(case):
            raise ValueError("--sample mu: mu and surface both given (sampled, on the grid or set); give one")
        if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
            raise ValueError(f"--samples: a whole number of at least 1, got {samples!r}")
        # before anything is drawn: a million samples are hours of flying and a gigabyte of cases
        drawn_n = samples * (len(dists) + 2 if sampler == "saltelli" else 1)
        cells = int(np.prod([len(v) for v in axes.values()])) if axes else 1
        check_size(cells * drawn_n, "--samples" + (" on the grid" if axes else ""), large)
        drawn = draw(dists, samples, seed=seed, sampler=sampler)
        check_ranges(drawn, limits or aircraft_limits(aircraft, aircraft_root, script))
        cases = sample_cases(dists, drawn, grid_cases(axes, case) if axes else [({}, dict(case))])
        label_keys = list(axes) + ["sample"] + list(dists)
    else:
        cases = grid_cases(axes, case)
        label_keys = list(axes)
    frame = run_cases(aircraft, cases, **options)
    frame.attrs.update(axes=list(axes))
    failed_rows = frame[(frame.method == "failed") | ((frame.method == "jsbsim_liftoff") & (frame.status != "ok"))]
    failed = [(", ".join(f"{k} = {r[k]}" for k in label_keys), r["status"]) for _, r in failed_rows.iterrows()]
    if dists is None:
        return WhatIf(frame, sections.manual_tables(frame, units), sections.method_errors(frame),
                      sections.whatif_figures(frame, units),
                      failed, [], None, label_keys)
    tables, notes, pngs = sections.sampled_sections(frame, dists, list(axes), sampler, samples or 0, seed, units)
    return WhatIf(frame, tables, pd.DataFrame(), pngs, failed, notes, dict(dists), label_keys)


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


# -- against the flight manual -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Validation:
    """An aircraft against its flight manual's take-off charts and climb tables (``validate``).

    Attributes
    ----------
    cells
        one row per chart cell (``harness.reconcile.validate.csv_columns()``): the chart's and JSBSim's
        ground roll and total over 50 ft [m], their errors [%], the times, the lift-off CAS, the energy check's
        excess powers [ft/min], and each registered hand method's (b) ground roll [m] and its error against the
        chart [%] (``hand_columns()``); None without a chart
    summary
        worst and mean absolute error per quantity and weight, the cells failed; None without a chart
    stall_check
        how the charts' lift-off speeds compared with the model's stall speed
    figure
        the manual-page heatmaps (PNG bytes), or None
    climbs
        one row per climb-table row (``harness.reconcile.climb_check.CSV_COLUMNS``), or None
    climb_summary
        worst and mean absolute error of the rate of climb [%], or None
    flights
        what was flown and what was read from the cache, in one line
    """

    aircraft: str
    cells: pd.DataFrame | None = None
    summary: dict[str, Any] | None = None
    stall_check: Any = None
    figure: bytes | None = field(default=None, repr=False)
    panels: list[dict[str, Any]] = field(default_factory=list)
    climbs: pd.DataFrame | None = None
    climb_summary: dict[str, Any] | None = None
    flights: str = ""


def validate(aircraft: str = DEFAULT_AIRCRAFT, *, charts: Sequence[str | Path] = (),
             climbs: Sequence[str | Path] = (), processes: int | None = None,
             case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
             use_cache: bool = True, large: bool = False) -> Validation:
    """Fly ``aircraft`` over every cell of ``charts`` and every row of ``climbs`` (``harness validate``).

    Every file is read and every speed checked before anything flies (a ValueError names the file, the
    column or row and the reason). A chart is a CSV in ``harness.io.manual_chart``'s format; a climb table
    the same with ``climb_speed_kias`` and ``rate_of_climb_fpm``.

    Parameters
    ----------
    aircraft
        as for ``fly``
    charts
        take-off charts: pressure altitude [ft or m], OAT [C], weight [lb or kg], ground roll and
        total over 50 ft [ft or m], optionally the technique's speeds [KIAS or KCAS] and flaps [deg], a source
    climbs
        climb tables: the same position columns, the climb speed [KIAS or KCAS] and the rate of climb
        [ft/min or m/s]
    processes
        worker processes (default: all cores)
    use_cache
        read a cell flown before with the same files, case and code from the cache
    large
        fly more than ``harness.reconcile.validate.MAX_CELLS`` chart cells and climb rows; refused otherwise

    Returns
    -------
    Validation
    """
    from harness.presentation import figures
    from harness.reconcile import climb_check
    from harness.reconcile import validate as val
    from harness.runner.flightcache import FlightCache
    from harness.runner.flightplan import FlightPlan
    from harness.sim.model.aircraft import get_profile
    if not charts and not climbs:
        raise ValueError("give a take-off chart (--chart FILE.csv) or a climb table (--climb FILE.csv), or both")
    get_profile(aircraft, aircraft_root)
    cells = val.read_charts(charts) if charts else None
    table = climb_check.read_tables(climbs) if climbs else None
    from harness.studies.grid import check_size
    check_size((0 if cells is None else len(cells)) + (0 if table is None else len(table)), "--chart/--climb",
               large, val.MAX_CELLS)
    technique = val.profile_technique(aircraft, aircraft_root)
    if table is not None:      # flaps the profile cannot set: refused before anything flies
        climb_flights, climb_notes = climb_check.payloads(aircraft, table, technique, aircraft_root)
    out: dict[str, Any] = {"aircraft": aircraft}
    if cells is not None:
        out["stall_check"] = val.check_speeds(aircraft, cells, technique, aircraft_root)
        cache = FlightCache() if use_cache else None
        plan = FlightPlan(val.flights(aircraft, cells, aircraft_root), processes, case_timeout_s, flight_cache=cache)
        with plan:
            results = val.fly(aircraft, cells, processes, case_timeout_s, aircraft_root)
        flown = sum(plan.flown.values())
        read = f", {cache.read} read from the cache ({cache.folder})" if cache is not None else " (no cache)"
        rows = val.cell_rows(cells, results, technique, hand=True)
        names = ", ".join(Path(c).name for c in dict.fromkeys(str(c) for c in charts))
        out.update(cells=rows, summary=val.summary(rows), panels=val.panels(rows),
                   figure=figures.chart_error_maps(rows, f"{aircraft} against {names} [%]"),
                   flights=f"flights: {flown} flown{read}")
    if table is not None:
        rows = climb_check.fly(aircraft, table, climb_flights, climb_notes, processes, case_timeout_s,
                               aircraft_root)
        out.update(climbs=rows, climb_summary=climb_check.summary(rows))
    return Validation(**out)


@dataclass(frozen=True)
class Calibrated:
    """A project aircraft folder written by ``calibrate``.

    Attributes
    ----------
    folder
        the folder written (``takeoff.toml``, ``calibration.json``, ``README.md``)
    record
        the calibration record: ``constants`` (k_T [-], v_R [m/s CAS and kt CAS] at its mass [kg], q_R
        [deg/s], theta_R [deg] for the generic pilot), ``fitted``, ``residuals`` (the row's errors [%], the
        lift-off speed [kt CAS]), ``fit`` (tolerances, evaluations, restarts, the worst error in units of its
        tolerance, ``within_tolerances``), ``row`` and ``base`` (files, hashes, sources), ``derived``
    """

    folder: Path
    record: dict[str, Any] = field(repr=False)

    @property
    def within_tolerances(self) -> bool:
        """The fit met the row's tolerances (ground roll 3 %, total 5 %, lift-off speed 1 kt)."""
        return bool(self.record["fit"]["within_tolerances"])


def calibrate(base: str, chart: str | Path, name: str, *, out: str | Path | None = None,
              speeds: str | Path | None = None, airspeed_calibration: str | None = None,
              flaps_cmd_norm: float | None = None, mtow_lb: float | None = None,
              temperature_correction: str | None = None, start: tuple[float, float, float] | None = None,
              max_evaluations: int | None = None, aircraft_root: str | Path | None = None, replace: bool = False,
              climb: Iterable[str | Path] = (), say: Callable[[str], None] | None = None,
              progress: Callable[[str], None] | None = None) -> Calibrated:
    """Calibrate ``base`` on one row of its manual's take-off chart and write the aircraft folder ``name``.

    Three constants are fitted on the row alone (``harness.sim.model.calibration``): k_T, the propellers' thrust
    factor; v_R, the rotation speed; and q_R, the pilot's pitch rate (the project's pilot) or theta_R, the
    commanded rotation attitude (the generic pilot, whose climb-out attitude is measured on the model). Given the
    manual's climb table, a fourth is fitted on it alone: y, the power leaning gains over full rich
    (``harness.studies.climb_fit``).

    Parameters
    ----------
    base
        the JSBSim aircraft calibrated (a jsbsim package model or one of the project's; never copied)
    chart
        one row of the manual's take-off chart (``harness.io.manual_chart``'s CSV: one weight [lb or kg], one
        pressure altitude [ft or m], its temperatures [C], a source per row)
    name
        the new aircraft's folder name
    out
        where the folder is written (default the project's ``aircraft/``)
    speeds
        the technique by weight, CSV ``weight_lb, liftoff_kias, speed_50ft_kias, source``
    airspeed_calibration
        the manual whose KIAS-to-KCAS table (``reference/airspeed_calibration.csv``) applies
    flaps_cmd_norm
        the model's flap command for the chart's flaps [0..1]
    mtow_lb
        the maximum take-off weight [lb]
    temperature_correction
        "lycoming", to add Lycoming's power correction for temperature
    start
        the fit's start (k_T, v_R [kt CAS], q_R [deg/s] or theta_R [deg])
    max_evaluations
        the limit of row flights of each Nelder-Mead run (the first and each restart)
    aircraft_root
        a folder of your own aircraft, searched first
    replace
        write over an existing folder
    climb
        the manual's climb tables (``harness validate --climb``'s CSV): the leaned gain y is fitted on the rows
        flown leaned; the take-off row must be at or below the leaning altitude (3000 ft)
    say, progress
        callables that hear each line of what the command prints, and each evaluation of the fit

    Returns
    -------
    Calibrated
        the folder and its record

    Raises
    ------
    ValueError
        bad input; nothing written
    harness.studies.calibrate.FitFailed
        the fit did not converge; nothing written
    """
    from harness.studies.recipe import calibrate as recipe
    record, folder = recipe(base, chart, name, out=out, speeds_path=speeds,
                            airspeed_calibration=airspeed_calibration, flaps_cmd_norm=flaps_cmd_norm, mtow_lb=mtow_lb,
                            temperature_correction=temperature_correction, start=start,
                            max_evaluations=max_evaluations, aircraft_root=aircraft_root, replace=replace,
                            climb=tuple(climb), say=say or (lambda line: None), progress=progress)
    return Calibrated(folder, record)


# -- the report ------------------------------------------------------------------------------------------------
def write_report(out: str | Path, *, aircraft: Iterable[str] | None = None, processes: int | None = None,
           case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
           use_cache: bool = True, units: str = "si") -> Report:
    """Build the reconciliation report of the default case matrix and write it to ``out`` (``make report``).

    Writes ``out/report.html``, ``report.md`` and ``cases.csv``; returns the ``Report`` (its ``results``, the
    flights of the matrix; ``answer``, the table the page opens with; ``failed``; ``explanation``).

    Parameters
    ----------
    out
        the folder written
    aircraft
        the stock aircraft of the class section (default: the report's own list)
    processes
        worker processes (default: all cores)
    case_timeout_s
        wall-clock limit of one case [s]
    use_cache
        read a flight flown before with the same files, case and code from the cache
    units
        "si" or "us": the page's tables and figures and the CSV files' distances, speeds, masses and forces
        (``harness.io.output_units``)
    """
    from harness.report.aircraft_classes import CLASS_AIRCRAFT
    from harness.report.build import build_report
    from harness.report.render import write_report
    from harness.sim.model.aircraft import get_profile
    names = tuple(aircraft) if aircraft is not None else CLASS_AIRCRAFT
    if aircraft is not None and not names:
        raise ValueError("aircraft: give one or more aircraft names")
    for a in names:
        get_profile(a, aircraft_root)
    rep = build_report(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root,
                       class_aircraft=names, use_cache=use_cache, units=units)
    write_report(rep, out, units)
    return rep
