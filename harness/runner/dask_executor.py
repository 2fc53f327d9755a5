"""The cases on a Dask distributed cluster: the executor seam's second engine.

``DaskExecutor`` has ``LocalExecutor``'s interface (``map(payloads, progress)`` -> one
``Outcome`` per payload, in order), so the commands do not know which one runs them:

- each Dask worker process loads the model once, on its first chunk, and keeps it
  (``_STATES``) for every later chunk;
- the cases go in chunks of a few, so that the scheduler's cost per task (about a
  millisecond) stays far under 5 % of the work (tens of milliseconds per case);
- a worker lost mid-run (JSBSim's SIGSEGV, the out-of-memory killer, a machine gone) costs
  its chunk: the scheduler runs it once more on another worker (``allowed-failures = 1``),
  and if that worker dies too, its cases come back as ``worker died``; the rest go on;
- a model that does not load ends the batch with ``ModelLoadError`` (exit 2), as locally.

Without a scheduler address it starts a local cluster of ``processes`` single-threaded
workers. Dask is an optional extra: ``pip install .[dask]``.
"""
from __future__ import annotations

import importlib.util
import os
import signal
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from harness.runner.executor import ModelLoadError, Outcome, all_landed

#: test hook (environment): a Dask worker given the case of this index kills itself (SIGKILL)
KILL_HOOK = "TAKEOFF_HARNESS_TEST_KILL_CASE"
#: how long a scheduler given by address may take to answer [s]: a wrong address is one line well within a minute
CONNECT_TIMEOUT_S = 10
#: test hook (environment): that wait in seconds instead. A test of an unreachable scheduler need not sit
#: through the users' 10 s to see the one line it gives; it adds them back to the time it measured
CONNECT_TIMEOUT_HOOK = "TAKEOFF_HARNESS_TEST_CONNECT_TIMEOUT_S"

#: the scheduler runs a chunk once more after its worker died, then reports it
ALLOWED_FAILURES = 1
#: tasks the scheduler hands a worker per thread at a time. Dask's default, 1.1, rounds up to two on
#: a single-threaded worker, so a worker that dies holds a queued chunk too, and that chunk is charged
#: with the death: twice (the retry's worker holding it as well) and it came back as "worker died"
#: though it never ran (a flake of the kill test, about 1 in 10 runs here). At 1.0 a lost worker
#: costs only the chunk it was running.
WORKER_SATURATION = 1.0
#: the model loaded in this worker process, by how it was loaded
_STATES: dict[tuple[str, str, str], Any] = {}
#: a case as a chunk's task sends it back: (index, value, error, kind), ``Outcome``'s fields
Flown = tuple[int, Any, str | None, str]


@dataclass(frozen=True)
class LoadFailed:
    """A chunk's answer where its worker could not load the model: the loader's message."""

    message: str


def _state(load: Callable[..., Any], load_args: tuple[Any, ...]) -> Any:
    key = (load.__module__, load.__qualname__, repr(load_args))
    if key not in _STATES:
        _STATES[key] = load(*load_args)
    return _STATES[key]


def run_chunk(load: Callable[..., Any], load_args: tuple[Any, ...], case_fn: Callable[[Any, Any], Any],
              items: Iterable[tuple[int, Any]]) -> list[Flown] | LoadFailed:
    """A Dask task: the chunk's cases on this worker's model (``Flown`` each), or ``LoadFailed``."""
    try:
        state = _state(load, load_args)
    except (ValueError, RuntimeError) as exc:
        return LoadFailed(str(exc))
    kill = os.environ.get(KILL_HOOK)
    out: list[Flown] = []
    for index, payload in items:
        if kill is not None and int(kill) == index:
            os.kill(os.getpid(), signal.SIGKILL)
        try:
            out.append((index, case_fn(state, payload), None, ""))
        except ValueError as exc:
            out.append((index, None, str(exc), "input"))
        except RuntimeError as exc:
            out.append((index, None, str(exc), "run"))
    return out


def connect_timeout_s() -> float:
    """How long a scheduler given by address may take to answer [s]: ``CONNECT_TIMEOUT_S`` but for the test hook."""
    return float(os.environ.get(CONNECT_TIMEOUT_HOOK, CONNECT_TIMEOUT_S))


def chunk_size(n_cases: int, n_workers: int) -> int:
    """Cases per task: about eight tasks per worker, at most 16 cases (what a lost worker costs)."""
    return max(1, min(16, n_cases // max(1, 8 * n_workers)))


class DaskExecutor:
    """``LocalExecutor``'s interface on a Dask cluster (``scheduler``: its address, or None for a local one)."""

    def __init__(self, load: Callable[..., Any], load_args: tuple[Any, ...], case_fn: Callable[[Any, Any], Any],
                 what: str, processes: int = 1, scheduler: str | None = None) -> None:
        if importlib.util.find_spec("distributed") is None:
            raise ValueError("--executor dask: Dask is not installed; pip install 'takeoff-harness[dask]'")
        self.load, self.load_args, self.case_fn, self.what = load, load_args, case_fn, what
        self.processes = max(1, int(processes))
        self.scheduler = scheduler

    def _client(self) -> tuple[Any, Any]:
        import logging

        import dask
        from distributed import Client, LocalCluster
        if self.scheduler:
            timeout_s = connect_timeout_s()
            try:
                return Client(self.scheduler, timeout=f"{timeout_s:g}s"), None
            except (OSError, TimeoutError) as exc:
                raise ValueError(f"--scheduler: no Dask scheduler answered at {self.scheduler} within "
                                 f"{timeout_s:g} s ({type(exc).__name__})") from None
        with dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
                              "distributed.scheduler.worker-saturation": WORKER_SATURATION}):
            cluster = LocalCluster(n_workers=self.processes, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.CRITICAL)
        return Client(cluster), cluster

    def map(self, payloads: Iterable[Any], progress: Callable[[int], object] | None = None,
            done: Callable[[Outcome], object] | None = None) -> list[Outcome]:
        """``LocalExecutor.map``: the outcomes in order, or each handed to ``done`` as it lands (and an empty
        list returned)."""
        payloads = list(payloads)
        if not payloads:
            return []
        kept: list[Outcome | None] = [None] * len(payloads) if done is None else []

        def land(outcome: Outcome) -> None:
            if done is None:
                kept[outcome.index] = outcome
            else:
                done(outcome)
        client, cluster = self._client()
        try:
            self._fly(client, payloads, land, progress)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
        return all_landed(kept)

    def _fly(self, client: Any, payloads: list[Any], land: Callable[[Outcome], None],
             progress: Callable[[int], object] | None) -> None:
        """The payloads in chunks on ``client``'s cluster, each case's ``Outcome`` to ``land`` as its chunk ends."""
        from distributed import as_completed
        workers = max(1, len(client.scheduler_info()["workers"]))
        size = chunk_size(len(payloads), workers)
        items = list(enumerate(payloads))
        chunks = [items[i:i + size] for i in range(0, len(items), size)]
        futures = {client.submit(run_chunk, self.load, self.load_args, self.case_fn, chunk, pure=False): chunk
                   for chunk in chunks}
        for future in as_completed(futures):
            chunk = futures[future]
            for outcome in self._chunk_outcomes(future, chunk):
                land(outcome)
            if progress:
                progress(len(chunk))

    def _chunk_outcomes(self, future: Any, chunk: list[tuple[int, Any]]) -> list[Outcome]:
        """A finished chunk's outcomes: its cases', or each lost with its worker; ``ModelLoadError`` where the
        model did not load."""
        try:
            flown = future.result()
        except Exception as exc:      # KilledWorker: its worker died twice with this chunk
            return [Outcome(index, error=f"worker died: the Dask worker was lost running this case "
                                         f"({type(exc).__name__}; {self.what})", kind="worker")
                    for index, _ in chunk]
        if isinstance(flown, LoadFailed):
            raise ModelLoadError(flown.message)
        return [Outcome(index, value, error, kind) for index, value, error, kind in flown]

    def close(self) -> None:
        """Nothing to release: each ``map`` closes the client (and the local cluster) it opened."""
