"""A whole job's flights in one pool, read by the job's sections as they land.

The report has a dozen sections that each fly a batch of their own (the matrix, the flight
manual's row and rules, three sheets, the climbs, density altitude, the aircraft classes). One
pool per section and aircraft loads its workers, fills the cores with its first cases and
leaves one core idle while its last case flies: seventeen start-ups and seventeen tails, with
the parent's tables and figures in between, while the workers wait. A ``FlightPlan`` flies every
section's cases in one pool instead, whose workers hold all the job's aircraft loaded, in the
order the sections read them; the sections run as before in the main thread, and each one's
batch (``batch.executor_for``) takes its outcomes from the plan as they land. While the workers
fly the next section's cases, the parent reconciles and draws the last one's.

What a section gets is what its own batch would have given: the same case function on the
same payload in a worker of the same aircraft, with the same errors (a case's own, a worker's
death or time-out). Where the plan cannot serve a case (not planned and the plan is over, or
its pool could not load a model), the section's batch flies it as before, so a model that does
not load still ends the job with ``ModelLoadError``. One difference: a worker holds several
aircraft and resets its model between cases, so a case is rarely its worker's first flight;
reset runs agree with a fresh load to about 1e-8 relative (``Session.run``).
"""
from __future__ import annotations

import contextvars
import copy
import os
import threading
from collections import Counter, deque
from collections.abc import Callable, Iterable, Sequence
from types import TracebackType
from typing import TYPE_CHECKING, Any

from harness.runner.executor import CASE_TIMEOUT_S, LocalExecutor, ModelLoadError, Outcome, raise_if_interrupted
from harness.runner.worker import CaseFn, Flight, Spec, flight_key, load_session

if TYPE_CHECKING:
    from harness.runner.executor import Executor
    from harness.runner.flightcache import FlightCache
    from harness.sim.flight.session import Session

#: a flight's identity (``worker.flight_key``): its spec, its case function and its payload's pickle
FlightKey = tuple[Spec, CaseFn, bytes]

#: how the plan's pool signs a worker's death or time-out, until the batch names its model instead
POOL_WHAT = "the flight plan's pool"
#: the plan whose ``with`` block the code runs in, if any (``FlightPlan.__enter__``): a context variable, so
#: that the batches deep in a section find their plan without it being passed through every section, and a
#: thread or task of its own starts outside any plan
_CURRENT: contextvars.ContextVar[FlightPlan | None] = contextvars.ContextVar("flight_plan", default=None)


def current_plan() -> FlightPlan | None:
    """The flight plan of the ``with FlightPlan(...)`` block this code runs in, or None."""
    return _CURRENT.get()


class _Sessions:
    """A plan worker's state: a loaded ``Session`` per spec of the plan."""

    def __init__(self, specs: Iterable[Spec]) -> None:
        self.sessions: dict[Spec, Session] = {}
        try:
            for spec in specs:
                self.sessions[spec] = load_session(spec.aircraft, spec.rate_hz, spec.root, spec.aircraft_root,
                                                   spec.script)
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        for session in self.sessions.values():
            session.close()


def _fly(state: _Sessions, item: tuple[Spec, CaseFn, Any]) -> Any:
    spec, case_fn, payload = item
    if spec not in state.sessions:
        raise RuntimeError(f"{spec.aircraft}: not loaded in the flight plan's workers")
    return case_fn(state.sessions[spec], payload)


class _Feed:
    """The plan's queue: flights join it while the pool flies (``LocalExecutor.serve``)."""

    def __init__(self, lock: threading.Condition) -> None:
        self._lock = lock
        self._queue: deque[tuple[int, Any]] = deque()
        self.open = True
        self.aborted = False

    def put(self, index: int, item: Any) -> None:
        self._queue.append((index, item))
        self._lock.notify_all()

    def pending(self) -> bool:
        with self._lock:
            return bool(self._queue)

    def take(self) -> tuple[int, Any] | None:
        with self._lock:
            return self._queue.popleft() if self._queue else None

    def idle(self, timeout: float) -> None:
        with self._lock:
            if not self._queue and self.open and not self.aborted:
                self._lock.wait(timeout)

    def drain(self) -> list[int]:
        with self._lock:
            out = [index for index, _ in self._queue]
            self._queue.clear()
            return out


class FlightPlan:
    """Fly ``flights`` in one pool of ``processes`` workers while the job reads them (``with plan:``).

    Each worker loads every spec of ``flights`` once (``load``, by default a ``Session`` each) and flies
    the flights in their order, one at a time, as workers come free.

    Inside the ``with``, ``batch.executor_for`` serves any batch whose cases the plan holds from the
    plan (``executor``); a case it does not hold joins the plan's queue while the plan is open.
    """

    def __init__(self, flights: Iterable[Flight], processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
                 load: Callable[[tuple[Spec, ...]], Any] | None = None,
                 flight_cache: FlightCache | None = None) -> None:
        flights = list(flights)
        self.flight_cache = flight_cache   # a ``flightcache.FlightCache``: kept flights land at once
        self._cache_keys: list[str | None] = []     # the cache key of each flight, by the pool's index
        self.unsettled = False         # an outcome was a worker's death or time-out (not what the case gives)
        self.flown: Counter[str] = Counter()        # outcomes that came from the pool, by aircraft
        self.load = load or _Sessions     # specs -> a worker's state with ``sessions[spec]``
        self.specs = tuple(dict.fromkeys(f.spec for f in flights))
        self.processes = max(1, int(processes or os.cpu_count() or 1))
        self.case_timeout_s = case_timeout_s
        self._lock = threading.Condition()
        self._feed = _Feed(self._lock)
        self._flights: list[tuple[Flight, FlightKey]] = []   # (flight, key) by the pool's index
        self._index: dict[FlightKey, int] = {}               # key -> pool index
        self._wanted: dict[FlightKey, int] = {}              # key -> reads still to come
        self._landed: dict[FlightKey, Outcome] = {}          # key -> Outcome
        self._over = False             # the pool has stopped
        self.broken: str | None = None                       # why the pool stopped before its end, if it did
        self._thread: threading.Thread | None = None
        with self._lock:
            self._queue(flights)

    # -- the pool -------------------------------------------------------------------
    def _queue(self, flights: Iterable[Flight]) -> None:
        """Add flights (under the lock); one flight per key, however often it is asked for. A flight
        of an aircraft the workers did not load is left to its section's own batch."""
        for f in flights:
            if f.spec not in self.specs:
                continue
            key = f.key
            self._wanted[key] = self._wanted.get(key, 0) + 1
            if key in self._index:
                continue
            index = len(self._flights)
            self._index[key] = index
            self._flights.append((f, key))
            cache_key: str | None = None
            kept: tuple[Any, str | None, str] | None = None
            if self.flight_cache is not None:
                cache_key = self.flight_cache.key(f.spec, f.case_fn, f.payload)
                kept = self.flight_cache.load(cache_key)     # None where it cannot be kept (no key) or is not
            self._cache_keys.append(cache_key)
            if kept is None:
                self._feed.put(index, (f.spec, f.case_fn, f.payload))
            else:                      # flown before with the same files, case and code: it lands now
                self._landed_now(Outcome(index, *kept))

    def _landed_now(self, outcome: Outcome) -> None:
        """(Under the lock.) An outcome is there: its readers may take it, its dependent flights queue."""
        flight, key = self._flights[outcome.index]
        self._landed[key] = outcome
        if flight.then is not None and self._feed.open:
            self._queue(flight.then(outcome))
        self._lock.notify_all()

    def _land(self, outcome: Outcome) -> None:
        if self.flight_cache is not None:      # kept before anyone reads it: an interrupted job keeps it
            self.flight_cache.store(self._cache_keys[outcome.index], outcome.value, outcome.error, outcome.kind)
        with self._lock:
            self.flown[self._flights[outcome.index][0].spec.aircraft] += 1
            self.unsettled = self.unsettled or outcome.kind == "worker"
            self._landed_now(outcome)

    def _pool(self) -> LocalExecutor:
        # a worker's death or time-out names the pool; each batch puts its own model's name there
        return LocalExecutor(self.load, (self.specs,), _fly, POOL_WHAT, self.processes, self.case_timeout_s)

    def _serve(self, pool: LocalExecutor) -> None:
        try:
            pool.serve(self._feed, self._land)
        except Exception as exc:       # never lose the job to the plan: the batches fly as before
            self.broken = f"{type(exc).__name__}: {exc}"
        finally:
            with self._lock:
                self._over = True
                self._lock.notify_all()

    def __enter__(self) -> FlightPlan:
        if not self._feed.pending():
            self._over = True          # every flight was kept: no worker needs to load anything
            self._token = _CURRENT.set(self)
            return self
        pool = self._pool()
        try:
            # forked here, before the serving thread starts; only a worker that replaces a lost one
            # is forked from that thread
            pool.start_workers(min(self.processes, len(self._flights)) or 1)
        except ModelLoadError as exc:
            self.broken = str(exc)     # each section's own batch then flies its cases, and says so
            self._over = True
        else:
            self._thread = threading.Thread(target=self._serve, args=(pool,), name="flight plan", daemon=True)
            self._thread.start()
        self._token = _CURRENT.set(self)
        return self

    def __exit__(self, kind: type[BaseException] | None, value: BaseException | None,
                 traceback: TracebackType | None) -> None:
        _CURRENT.reset(self._token)
        with self._lock:
            # what is still queued, nobody reads (a section skipped): the workers stop now
            self._feed.open = False
            self._feed.aborted = True
            self._lock.notify_all()
        if self._thread is not None:
            self._thread.join()

    # -- the sections' side -----------------------------------------------------------
    def serves(self, spec: Spec) -> bool:
        return spec in self.specs and self.broken is None

    def fetch(self, spec: Spec, case_fn: CaseFn, payloads: Sequence[Any],
              progress: Callable[[int], object] | None = None) -> list[Outcome | None]:
        """Each payload's ``Outcome`` (its index in ``payloads``), or None where the plan cannot serve it.

        A payload the plan does not hold joins its queue while the plan is open. Each read uses up
        one of the reads the plan was built with; after the last, the plan lets the outcome go (a
        later read flies it again).
        """
        keys = [flight_key(spec, case_fn, p) for p in payloads]
        with self._lock:
            if not self._over and self._feed.open:
                self._queue([Flight(spec, case_fn, p) for k, p in zip(keys, payloads, strict=True)
                             if k not in self._index])
        out: list[Outcome | None] = []
        for i, key in enumerate(keys):
            with self._lock:
                while key in self._index and key not in self._landed and not self._over:
                    raise_if_interrupted()
                    self._lock.wait(0.5)
                got = self._landed.get(key)
                if got is not None:
                    self._wanted[key] -= 1
                    if self._wanted[key] <= 0:     # its last reader
                        del self._landed[key], self._index[key], self._wanted[key]
                    else:                          # each reader its own, as from a batch of its own
                        got = copy.deepcopy(got)
            if got is not None and progress:
                progress(1)
            out.append(None if got is None else Outcome(i, got.value, got.error, got.kind))
        return out

    def executor(self, spec: Spec, case_fn: CaseFn, what: str, fallback: Callable[[], Executor]) -> _PlanExecutor:
        """A batch's executor that takes its cases from the plan; ``fallback()`` flies what the plan cannot.

        ``what``: the batch's model as its messages name it (``worker.describe``).
        """
        return _PlanExecutor(self, spec, case_fn, what, fallback)


class _PlanExecutor:
    """``LocalExecutor.map``'s contract, served by a ``FlightPlan``."""

    def __init__(self, plan: FlightPlan, spec: Spec, case_fn: CaseFn, what: str,
                 fallback: Callable[[], Executor]) -> None:
        self.plan, self.spec, self.case_fn, self.what, self.fallback = plan, spec, case_fn, what, fallback

    def map(self, payloads: Iterable[Any], progress: Callable[[int], object] | None = None,
            done: Callable[[Outcome], object] | None = None) -> list[Outcome]:
        """``LocalExecutor.map``: the outcomes in order, or each handed to ``done`` (and an empty list returned)."""
        payloads = list(payloads)
        fetched = [self._named(o) for o in self.plan.fetch(self.spec, self.case_fn, payloads, progress)]
        missing = [i for i, o in enumerate(fetched) if o is None]
        flown: dict[int, Outcome] = {}
        if missing:
            flown = dict(zip(missing, self.fallback().map([payloads[i] for i in missing], progress), strict=True))
        outcomes = [o if o is not None else Outcome(i, flown[i].value, flown[i].error, flown[i].kind)
                    for i, o in enumerate(fetched)]
        if done is None:
            return outcomes
        for o in outcomes:             # a plan's batches are a report section's: small, handed over at once
            done(o)
        return []

    def _named(self, outcome: Outcome | None) -> Outcome | None:
        """A worker's death or time-out in the pool, named by this batch's model instead of the pool."""
        if outcome is None or outcome.kind != "worker" or outcome.error is None:
            return outcome
        return Outcome(outcome.index, outcome.value, outcome.error.replace(POOL_WHAT, self.what), outcome.kind)

    def close(self) -> None:
        pass
