"""Many take-offs: one loaded model per worker process, reset between cases, all cores busy.

The cases go through ``harness.runner.executor.LocalExecutor``: a case that fails (bad input, JSBSim
refusing it, a worker that dies or hangs) comes back as an error record and the other cases go
on; a model that does not load stops the batch at once (``ModelLoadError``, exit 2).
"""
import os
from dataclasses import dataclass

from harness.runner.executor import CASE_TIMEOUT_S, LocalExecutor
from harness.runner.flightplan import current_plan
from harness.runner.worker import Flight, Spec, describe, fly_case, load_session
from harness.sim import userscript
from harness.sim.aircraft import get_profile


@dataclass
class CaseOutcome:
    index: int
    keys: dict
    result: object = None      # RunResult
    error: str | None = None
    kind: str = ""             # of an error: "input", "run" or "worker" (harness.runner.executor.Outcome)

    @property
    def ok(self):
        return self.error is None


EXECUTORS = ("local", "dask")


def executor_for(aircraft, n_cases, case_fn=fly_case, processes=None, rate_hz=120.0, root=None,
                 aircraft_root=None, case_timeout_s=CASE_TIMEOUT_S, executor="local", scheduler=None, script=None):
    """The executor whose workers each load ``aircraft``: all cores, at most one per case.

    ``executor``: "local" (``LocalExecutor``, processes on this machine) or "dask"
    (``DaskExecutor``: a Dask cluster at ``scheduler``, or a local one).
    """
    if script is not None:
        aircraft = userscript.read(script).aircraft if aircraft is None else aircraft
    get_profile(aircraft, aircraft_root, root)  # an unknown name or a bad profile fails here, not in every worker
    processes = min(processes or os.cpu_count() or 1, max(n_cases, 1))
    load_args = (aircraft, rate_hz, root, aircraft_root, script)
    what = describe(aircraft, root, aircraft_root, script)

    def local():
        return LocalExecutor(load_session, load_args, case_fn, what, processes, case_timeout_s)
    plan = current_plan()
    spec = Spec(*load_args)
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


def flights(aircraft, cases, regulatory_wind=False, rate_hz=120.0, root=None, aircraft_root=None):
    """``run_batch``'s cases as a flight plan's flights (``harness.runner.flightplan``)."""
    spec = Spec(aircraft, rate_hz, root, aircraft_root, None)
    return [Flight(spec, fly_case, (dict(keys), regulatory_wind)) for keys in cases]


def run_batch(aircraft, cases, regulatory_wind=False, processes=None, rate_hz=120.0, root=None,
              aircraft_root=None, case_timeout_s=CASE_TIMEOUT_S, script=None):
    """Fly every case of ``cases`` (a list of key dicts) on ``aircraft``; outcomes in input order.

    ``script``: a user's own take-off script (``harness.sim.userscript``); ``aircraft`` None takes its.
    """
    cases = [dict(keys) for keys in cases]
    executor = executor_for(aircraft, len(cases), fly_case, processes, rate_hz, root, aircraft_root, case_timeout_s,
                            script=script)
    outcomes = executor.map([(keys, regulatory_wind) for keys in cases])
    return [CaseOutcome(o.index, cases[o.index], o.value, o.error, o.kind) for o in outcomes]
