"""Many take-offs: one loaded model per worker process, reset between cases, all cores busy.

The cases go through ``harness.runner.executor.LocalExecutor``: a case that fails (bad input, JSBSim
refusing it, a worker that dies or hangs) comes back as an error record and the other cases go
on; a model that does not load stops the batch at once (``ModelLoadError``, exit 2).
"""
from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.runner.executor import CASE_TIMEOUT_S, Executor, LocalExecutor
from harness.runner.flightplan import current_plan
from harness.runner.worker import CaseFn, Flight, Spec, describe, fly_case, load_session
from harness.sim.flight import userscript
from harness.sim.flight.script_session import check_aircraft
from harness.sim.model.aircraft import get_profile

if TYPE_CHECKING:
    from harness.sim.record.timehistory import RunResult


@dataclass
class CaseOutcome:
    index: int
    keys: dict[str, Any]
    result: RunResult | None = None
    error: str | None = None
    kind: str = ""             # of an error: "input", "run" or "worker" (harness.runner.executor.Outcome)

    @property
    def ok(self) -> bool:
        return self.error is None


EXECUTORS = ("local", "dask")


def executor_for(aircraft: str | None, n_cases: int, case_fn: CaseFn = fly_case, processes: int | None = None,
                 rate_hz: float = 120.0, root: str | Path | None = None, aircraft_root: str | Path | None = None,
                 case_timeout_s: float = CASE_TIMEOUT_S, executor: str = "local", scheduler: str | None = None,
                 script: str | Path | None = None) -> Executor:
    """The executor whose workers each load ``aircraft``: all cores, at most one per case.

    ``executor``: "local" (``LocalExecutor``, processes on this machine) or "dask"
    (``DaskExecutor``: a Dask cluster at ``scheduler``, or a local one).
    """
    if script is not None:
        user_script = userscript.read(script)
        if aircraft is None:
            check_aircraft(user_script, aircraft_root, root)   # the script's aircraft, named as the script's
            aircraft = user_script.aircraft
    if aircraft is None:
        raise ValueError("aircraft: none given, and no script to take it from")
    get_profile(aircraft, aircraft_root, root)  # an unknown name or a bad profile fails here, not in every worker
    processes = min(processes or os.cpu_count() or 1, max(n_cases, 1))
    spec = Spec(aircraft, rate_hz, root, aircraft_root, script)
    load_args = (spec.aircraft, spec.rate_hz, spec.root, spec.aircraft_root, spec.script)
    what = describe(aircraft, root, aircraft_root, script)

    def local() -> LocalExecutor:
        return LocalExecutor(load_session, load_args, case_fn, what, processes, case_timeout_s)
    plan = current_plan()
    if plan is not None and executor == "local" and not scheduler and plan.serves(spec):
        # a job flying all its cases in one pool (the report): this batch reads them from it
        return plan.executor(spec, case_fn, what, local)
    if executor == "dask":
        from harness.runner.dask_executor import DaskExecutor
        return DaskExecutor(load_session, load_args, case_fn, what, processes, scheduler)
    if executor != "local":
        raise ValueError(f"--executor: {executor!r}; choose one of {', '.join(EXECUTORS)}")
    if scheduler:
        raise ValueError("--scheduler: only with --executor dask")
    return local()


def flights(aircraft: str, cases: Iterable[Mapping[str, Any]], regulatory_wind: bool = False, rate_hz: float = 120.0,
            root: str | Path | None = None, aircraft_root: str | Path | None = None) -> list[Flight]:
    """``run_batch``'s cases as a flight plan's flights (``harness.runner.flightplan``)."""
    spec = Spec(aircraft, rate_hz, root, aircraft_root, None)
    return [Flight(spec, fly_case, (dict(keys), regulatory_wind)) for keys in cases]


def run_batch(aircraft: str | None, cases: Iterable[Mapping[str, Any]], regulatory_wind: bool = False,
              processes: int | None = None, rate_hz: float = 120.0, root: str | Path | None = None,
              aircraft_root: str | Path | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
              script: str | Path | None = None) -> list[CaseOutcome]:
    """Fly every case of ``cases`` (a list of key dicts) on ``aircraft``; outcomes in input order.

    ``script``: a user's own take-off script (``harness.sim.flight.userscript``); ``aircraft`` None takes its.
    """
    cases = [dict(keys) for keys in cases]
    executor = executor_for(aircraft, len(cases), fly_case, processes, rate_hz, root, aircraft_root, case_timeout_s,
                            script=script)
    outcomes = executor.map([(keys, regulatory_wind) for keys in cases])
    return [CaseOutcome(o.index, cases[o.index], o.value, o.error, o.kind) for o in outcomes]
