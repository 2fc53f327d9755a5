"""A what-if grid flown and reconciled: one row per case x method, failed cases kept with their reason.

Each case flies in a worker (``run_batch``: a dead or hung worker costs only its case), which
sends back JSBSim's events and the inputs of the hand methods (``harness.studies.whatif_rows``); the
parent makes the rows of a chunk of cases at once as they land, and keeps a few kB a case.
"""
from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd
from tqdm import tqdm  # type: ignore[import-untyped]  # tqdm ships no annotations (types-tqdm not installed)

from harness.io import cache, output
from harness.runner.batch import executor_for
from harness.runner.executor import CASE_TIMEOUT_S, Outcome
from harness.runner.worker import Flight, Spec
from harness.sim.conditions import V_ROTATE_DOCUMENT_MPS
from harness.sim.model.aircraft import JSBSIM_ROOT, get_profile
from harness.studies.grid import GridCase, grid_cases
from harness.studies.whatif_rows import ChunkedRows, FlownCase, flown_case

if TYPE_CHECKING:
    from harness.sim.flight.session import Session

PROGRESS_AFTER_S = 3.0   # the bar shows only once a grid has run this long


def fly_and_reconcile(session: Session, payload: tuple[Any, ...]) -> FlownCase:
    """A worker's case: fly, and send back only what the tables need (and write the run if asked).

    The time history stays in the worker: what crosses back is a few kB per case, so memory
    does not grow with the grid by more than that.
    """
    given, keys, regulatory_wind, keep_dir, cache_key, cache_folder = payload
    result = session.run(keys, regulatory_wind=regulatory_wind)
    if keep_dir is not None:
        output.write_run(result, keep_dir)
    flown = flown_case(given, keys, result)
    if cache_key is not None:      # at once, by the worker: an interrupted grid keeps what it flew
        cache.store(cache_key, flown.as_json(), cache_folder)
    return flown


def run_grid(aircraft: str, axes: Mapping[str, Sequence[Any]], fixed: Mapping[str, Any],
             **options: Any) -> pd.DataFrame:
    """Fly the grid; the DataFrame of every case's rows in grid order, failed cases included.

    ``options`` are those of ``run_cases``.
    """
    frame = run_cases(aircraft, grid_cases(axes, fixed), **options)
    frame.attrs.update(axes=list(axes))
    return frame


def model_limits(session: Session, _payload: Any) -> dict[str, float | None]:
    """A worker's answer: the loaded aircraft's mass limits and rotation speed."""
    m = session.model
    return {"min_mass_kg": m.min_mass_kg, "max_mass_kg": m.max_mass_kg, "v_rotate_cas_mps": m.v_rotate_cas_mps}


def aircraft_limits(aircraft: str, aircraft_root: str | Path | None = None,
                    script: str | Path | None = None) -> dict[str, tuple[float, float]]:
    """The physical ranges a sampled key must keep on this aircraft (asked of a worker, not loaded here):
    mass from the empty aircraft with a pilot to 1.5 x MTOW (the run checks' bounds), wind within
    0.95 of the rotation speed either way, a rotation speed within -20/+50 % of the aircraft's."""
    outcome = executor_for(aircraft, 1, model_limits, 1, aircraft_root=aircraft_root, script=script).map([None])[0]
    if not outcome.ok:
        raise ValueError(f"{aircraft}: could not read the aircraft's limits ({outcome.error})")
    m = outcome.value
    v_r = m["v_rotate_cas_mps"] or V_ROTATE_DOCUMENT_MPS
    return {"mass_kg": (m["min_mass_kg"], 1.5 * (m["max_mass_kg"] or m["min_mass_kg"] * 3.0)),
            "headwind_mps": (-0.95 * v_r, 0.95 * v_r), "v_lof_mps": (0.8 * v_r, 1.5 * v_r)}


def _payload(given: Mapping[str, Any], keys: Mapping[str, Any], regulatory_wind: bool, keep_dir: Path | None = None,
             cache_key: str | None = None, cache_folder: str | Path | None = None) -> tuple[Any, ...]:
    """A worker's case (``fly_and_reconcile``)."""
    return given, keys, regulatory_wind, keep_dir, cache_key, cache_folder


def flights(aircraft: str, cases: Iterable[GridCase], regulatory_wind: bool = False,
            aircraft_root: str | Path | None = None) -> list[Flight]:
    """``run_cases``'s flights without the cache or kept time histories, for a flight plan."""
    spec = Spec(aircraft, aircraft_root=aircraft_root)
    return [Flight(spec, fly_and_reconcile, _payload(given, keys, regulatory_wind)) for given, keys in cases]


def run_cases(aircraft: str, cases: Sequence[GridCase], regulatory_wind: bool = False, processes: int | None = None,
              case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
              keep_timehistories: str | Path | None = None, use_cache: bool = False,
              cache_folder: str | Path | None = None, executor: str = "local", scheduler: str | None = None,
              script: str | Path | None = None, once_flying: Callable[[], object] | None = None) -> pd.DataFrame:
    """Fly a list of ``(given, run_keys)`` cases (``grid_cases``) and reconcile them: the rows.

    ``keep_timehistories``: a folder; each case's run is written to ``caseNNNNN/`` in it (those
    cases are flown, not taken from the cache). ``use_cache``: take the cases the cache holds
    (``harness.io.cache``) and store the others as they finish. ``frame.attrs["n_flown"]`` says
    how many were flown. ``once_flying()`` is called as the first flown case lands, the workers forked by
    then (what the caller does meanwhile: ``harness.runner.ahead``).

    The cases are reconciled ``RECONCILE_CHUNK`` at a time as they land, in grid order, and what a
    worker sent back is let go once its chunk's rows are made: the parent holds the rows, a few kB
    a case, not every case's ``FlownCase`` until the last has flown (bench/bench_whatif_memory.py).
    """
    profile = get_profile(aircraft, aircraft_root)
    keep = Path(keep_timehistories) if keep_timehistories else None
    if script is not None:
        use_cache = False         # a user's script is not in the cache's model hash
    keys_of: list[str | None] = [None] * len(cases)
    todo = list(range(len(cases)))
    if use_cache and keep is None:
        context = {"aircraft": aircraft, "rate_hz": 120.0, "regulatory_wind": bool(regulatory_wind),
                   "model": cache.aircraft_hash(profile.aircraft_dir, profile.profile_file, JSBSIM_ROOT),
                   "code": cache.code_hash(), "versions": cache.versions()}
        keys_of = [cache.case_key(context, {"given": given, "keys": keys}) for given, keys in cases]
        todo = [i for i in todo if not _cached(keys_of[i], cache_folder)]
    rows = ChunkedRows(cases, {i for i in range(len(cases))} - set(todo), keys_of, cache_folder)
    rows.advance()                 # the chunks the cache holds whole, at once
    if todo:
        not_yet = once_flying

        def landed(i: int, flown: FlownCase) -> None:
            nonlocal not_yet
            if not_yet is not None:
                call, not_yet = not_yet, None
                call()
            rows.land(i, flown)
        runner = executor_for(aircraft, len(todo), fly_and_reconcile, processes, aircraft_root=aircraft_root,
                              script=script, case_timeout_s=case_timeout_s, executor=executor, scheduler=scheduler)
        # a progress bar on stderr for grids that take more than a few seconds; silent off a terminal
        with tqdm(total=len(todo), desc=f"{aircraft} what-if", unit="case", delay=PROGRESS_AFTER_S,
                  disable=not sys.stderr.isatty(), file=sys.stderr) as bar:
            runner.map([_payload(*cases[i], regulatory_wind, keep / f"case{i:05d}" if keep else None,
                                 keys_of[i], cache_folder) for i in todo], progress=bar.update,
                       done=lambda outcome: landed(todo[outcome.index], _landed(outcome)))
    frame = rows.frame()
    frame.attrs.update(axes=sorted({k for given, _ in cases for k in given}), n_cases=len(cases),
                       n_flown=len(todo))
    return frame


def _landed(outcome: Outcome) -> FlownCase:
    """A worker's outcome as the case it flew, or the case failed with the worker's error."""
    return outcome.value if outcome.error is None else FlownCase.failed(outcome.error)


def _cached(key: str | None, folder: str | Path | None) -> bool:
    """Whether the cache holds a case as this code reads it; a damaged entry (cut short, empty, not a case) is
    discarded, so that the case flies again and the cache heals, instead of failing on every rerun."""
    if key is None:
        return False
    try:
        FlownCase.from_json(cache.load(key, folder))
    except (KeyError, TypeError, ValueError, IndexError, AttributeError):
        cache.discard(key, folder)
        return False
    return True
