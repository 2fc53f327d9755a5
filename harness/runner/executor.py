"""Cases on worker processes that each hold one loaded model, and survive what a worker does.

Every JSBSim take-off flies in a child process, a single ``harness run`` too, because JSBSim
can crash (SIGSEGV on a script element it does not know) or be killed (the out-of-memory
killer), and a crash must come back as a message, not take the command with it.

``LocalExecutor`` is the seam other engines plug into: ``map(payloads)`` returns
one ``Outcome`` per payload, in order. What it guarantees:

- the model is loaded once in the first worker before anything fans out; a model that does
  not load ends the batch at once with ``ModelLoadError`` (a ValueError: exit 2), naming the
  file and the reason, or the signal that killed JSBSim while loading;
- a worker that dies costs only the case it held (``worker died: signal 9``); a fresh worker
  takes over and the rest go on;
- a case that runs longer than ``case_timeout_s`` is stopped (its worker is killed and
  replaced) and reported as timed out;
- Ctrl-C (KeyboardInterrupt in the parent) kills every worker before it propagates, so no
  child is left behind; workers ignore SIGINT themselves so that the parent decides. Python drops
  a KeyboardInterrupt raised inside a weakref callback or a ``__del__`` during garbage collection
  ("Exception ignored in ..."): the command line's handler also sets ``INTERRUPTED``, and the
  parent's waits raise it again (``raise_if_interrupted``), so such a Ctrl-C still ends the job.

The workers are ``multiprocessing`` processes joined by pipes: unlike ``Pool.map``, the parent
knows which case each worker holds, so a death is charged to the right case.
"""
from __future__ import annotations

import ctypes
import multiprocessing as mp
import os
import signal
import threading
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from multiprocessing.context import ForkContext, SpawnContext

#: default wall-clock limit of one case [s]: a few times the slowest take-off on a loaded machine
CASE_TIMEOUT_S = 60.0
LOAD_TIMEOUT_S = 60.0
#: test hooks (environment): a worker given the case of this index sleeps instead of flying it
HANG_HOOK = "TAKEOFF_HARNESS_TEST_HANG_CASE"
#: Ctrl-C seen by the command line's SIGINT handler (``harness.cli.main``), kept after its KeyboardInterrupt
INTERRUPTED = threading.Event()


#: the signal the command line's handler saw (SIGINT or SIGTERM), while ``INTERRUPTED`` is set
INTERRUPTED_BY: list[int] = []


class Terminated(KeyboardInterrupt):
    """SIGTERM (what ``timeout``, ``kill`` and a cancelled CI job send), handled as Ctrl-C is: the workers are
    killed, nothing half written is left, and the command exits 143 with one line."""


def interrupt(signum: int) -> KeyboardInterrupt:
    """Remember ``signum`` (``INTERRUPTED``) and return the exception that ends the command for it."""
    INTERRUPTED_BY[:] = [signum]
    INTERRUPTED.set()
    return Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()


def raise_if_interrupted() -> None:
    """KeyboardInterrupt (``Terminated`` for SIGTERM) in the main thread once a signal was seen, though Python
    swallowed the first one."""
    if INTERRUPTED.is_set() and threading.current_thread() is threading.main_thread():
        raise Terminated() if INTERRUPTED_BY == [signal.SIGTERM] else KeyboardInterrupt()


class Feed(Protocol):
    """What ``LocalExecutor.serve`` flies from: ``ListFeed``, or a flight plan's queue that grows as it flies."""

    aborted: bool         # stop: the busy workers are killed
    open: bool            # more may come: wait for it

    def pending(self) -> bool: ...
    def take(self) -> tuple[int, Any] | None: ...
    def idle(self, timeout: float) -> None: ...
    def drain(self) -> list[int]: ...


class ListFeed:
    """The cases of one ``map``: a fixed list, handed out in order."""

    aborted = False
    open = False          # nothing comes after the list

    def __init__(self, payloads: list[Any]) -> None:
        self.payloads = payloads
        self._queue = list(range(len(payloads)))[::-1]

    def pending(self) -> bool:
        return bool(self._queue)

    def take(self) -> tuple[int, Any] | None:
        """The next ``(index, payload)``, or None."""
        if not self._queue:
            return None
        index = self._queue.pop()
        return index, self.payloads[index]

    def idle(self, timeout: float) -> None:
        pass

    def drain(self) -> list[int]:
        out, self._queue = self._queue[::-1], []
        return out


class Executor(Protocol):
    """What ``batch.executor_for`` gives: ``LocalExecutor``, ``DaskExecutor`` or a flight plan's."""

    def map(self, payloads: Iterable[Any], progress: Callable[[int], object] | None = None,
            done: Callable[[Outcome], object] | None = None) -> list[Outcome]: ...
    def close(self) -> None: ...


class ModelLoadError(ValueError):
    """The model or script did not load in the worker (exit 2)."""


@dataclass
class Outcome:
    index: int
    value: Any = None          # what the case function returned
    error: str | None = None
    kind: str = ""             # of an error: "input" (ValueError), "run" (RuntimeError), "worker" (died, hung)

    @property
    def ok(self) -> bool:
        return self.error is None


def _signal_name(exitcode: int | None) -> str:
    if exitcode is not None and exitcode < 0:
        try:
            return f"signal {-exitcode} ({signal.Signals(-exitcode).name})"
        except ValueError:
            return f"signal {-exitcode}"
    return f"exit code {exitcode}"


def _leave(signum: int, frame: object) -> None:
    raise SystemExit(128 + signum)       # through the worker's finally: its sandbox is removed


#: prctl's option that sends the calling process a signal when its parent dies (linux/prctl.h)
PR_SET_PDEATHSIG = 1


def die_with_parent(parent: int) -> None:
    """SIGTERM to this worker when its parent dies, however it dies (kill -9 too), on Linux; elsewhere a dead
    parent is seen only when the worker next reads its pipe. Leaves at once where the parent is already gone."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent:
        raise SystemExit(1)


def _worker(conn: Connection, load: Callable[..., Any], load_args: tuple[Any, ...],
            case_fn: Callable[[Any, Any], Any], parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _leave)
    die_with_parent(parent)
    try:
        state = load(*load_args)
    except (ValueError, RuntimeError) as exc:
        conn.send(("load-error", str(exc)))
        return
    conn.send(("ready", os.getpid()))
    hang = os.environ.get(HANG_HOOK)
    try:
        while True:
            try:
                message = conn.recv()
            except EOFError:
                return
            if message is None:
                return
            index, payload = message
            if hang is not None and int(hang) == index:
                time.sleep(3600.0)
            try:
                conn.send(("done", index, case_fn(state, payload), None, ""))
            except ValueError as exc:
                conn.send(("done", index, None, str(exc), "input"))
            except RuntimeError as exc:
                conn.send(("done", index, None, str(exc), "run"))
    finally:
        # a forked child leaves by os._exit, past atexit: release what the state holds (temporary files)
        close = getattr(state, "close", None)
        if close is not None:
            close()


def _start_context() -> ForkContext | SpawnContext:
    """Fork where the platform can (a worker starts at once, the model's modules already imported), else spawn."""
    if "fork" in mp.get_all_start_methods():
        return mp.get_context("fork")
    return mp.get_context("spawn")


def all_landed(outcomes: list[Outcome | None]) -> list[Outcome]:
    """The outcomes of a ``map`` once every case has landed; RuntimeError naming a case that did not."""
    out: list[Outcome] = []
    for index, outcome in enumerate(outcomes):
        if outcome is None:
            raise RuntimeError(f"case {index}: no outcome came back for it")
        out.append(outcome)
    return out


class _Worker:
    def __init__(self, ctx: ForkContext | SpawnContext, load: Callable[..., Any], load_args: tuple[Any, ...],
                 case_fn: Callable[[Any, Any], Any]) -> None:
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker, args=(child, load, load_args, case_fn, os.getpid()), daemon=True)
        self.process.start()
        child.close()
        self.task: tuple[int, float] | None = None          # (index, started [s, monotonic])

    def wait_ready(self, what: str) -> None:
        """Block until the worker has loaded the model; ModelLoadError if it could not."""
        deadline = time.monotonic() + LOAD_TIMEOUT_S
        while time.monotonic() < deadline:
            raise_if_interrupted()
            ready = wait([self.conn, self.process.sentinel], timeout=0.5)
            if self.conn in ready:
                try:
                    kind, detail = self.conn.recv()
                except EOFError:
                    kind, detail = "died", None
                if kind == "ready":
                    return
                if kind == "load-error":
                    self.kill()
                    raise ModelLoadError(detail)
            if self.process.sentinel in ready or not self.process.is_alive():
                self.process.join()
                raise ModelLoadError(f"{what}: JSBSim crashed while loading ({_signal_name(self.process.exitcode)})")
        self.kill()
        raise ModelLoadError(f"{what}: the model did not load within {LOAD_TIMEOUT_S:g} s")

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join()
        self.conn.close()


class LocalExecutor:
    """Run ``case_fn(state, payload)`` for many payloads, ``state = load(*load_args)`` once per worker.

    Parameters
    ----------
    load, case_fn : module-level functions (they are pickled for spawn start methods)
    what : the model's name for messages ("aircraft c172m, script scripts/takeoff.xml")
    processes : worker processes (at most one per payload)
    case_timeout_s : wall-clock limit of one case [s]
    """

    def __init__(self, load: Callable[..., Any], load_args: tuple[Any, ...], case_fn: Callable[[Any, Any], Any],
                 what: str, processes: int = 1, case_timeout_s: float = CASE_TIMEOUT_S) -> None:
        if not case_timeout_s > 0:
            raise ValueError(f"--case-timeout-s: must be > 0, got {case_timeout_s}")
        self.load, self.load_args, self.case_fn, self.what = load, load_args, case_fn, what
        self.processes = max(1, int(processes))
        self.case_timeout_s = float(case_timeout_s)
        self.ctx = _start_context()
        self.workers: list[_Worker] = []

    @property
    def worker_pids(self) -> list[int | None]:
        return [w.process.pid for w in self.workers if w.process.is_alive()]

    def _start(self) -> _Worker:
        worker = _Worker(self.ctx, self.load, self.load_args, self.case_fn)
        try:
            worker.wait_ready(self.what)
        except BaseException:
            worker.kill()
            raise
        self.workers.append(worker)
        return worker

    def start_workers(self, n: int) -> None:
        """Fork ``n`` workers and wait until all have loaded (in parallel); ModelLoadError if one cannot."""
        started = [_Worker(self.ctx, self.load, self.load_args, self.case_fn) for _ in range(n)]
        try:
            for worker in started:
                worker.wait_ready(self.what)
        except BaseException:
            for worker in started:
                worker.kill()
            raise
        self.workers += started

    def map(self, payloads: Iterable[Any], progress: Callable[[int], object] | None = None,
            done: Callable[[Outcome], object] | None = None) -> list[Outcome]:
        """One ``Outcome`` per payload, in order; ``progress(n)`` is called as n more cases finish.

        ``done(outcome)``: each outcome handed over as it lands, and not kept (``map`` returns an empty list),
        so that a caller reducing them as they come holds no more than it needs (a what-if of 100 000 cases).
        """
        payloads = list(payloads)
        kept: list[Outcome | None] = [None] * len(payloads) if done is None else []

        def landed(outcome: Outcome) -> None:
            if done is None:
                kept[outcome.index] = outcome
            else:
                done(outcome)
            if progress:
                progress(1)
        if payloads:
            self.serve(ListFeed(payloads), landed)
        return all_landed(kept)

    def serve(self, feed: Feed, done: Callable[[Outcome], object]) -> None:
        """Fly what ``feed`` hands out until it is closed and empty; ``done(outcome)`` as each case finishes.

        ``feed``: a ``ListFeed`` (``map``), or a queue that grows while the workers fly (a flight plan,
        ``harness.runner.flightplan``), which may also abort: then the busy workers are killed.
        """
        try:
            if not self.workers:
                self._start()    # the first worker loads the model before anything fans out
            to_start = self.processes - len(self.workers)
            while not feed.aborted and (feed.pending() or feed.open or self._busy()):
                raise_if_interrupted()
                self._hand_out(feed)
                if to_start > 0 and feed.pending():
                    # the others load while the first already flies; only at start-up: a worker lost
                    # later is replaced below, where a replacement that does not load is survived
                    to_start -= 1
                    self._start()
                    continue
                busy = self._busy()
                if not busy:
                    feed.idle(0.2)         # an open feed: wait for more
                    continue
                ready = wait([w.conn for w in busy] + [w.process.sentinel for w in busy], timeout=0.2)
                for w in busy:
                    if not self._collect(w, ready, feed, done):
                        return
        finally:
            self.close()

    def _busy(self) -> list[_Worker]:
        return [w for w in self.workers if w.task]

    def _hand_out(self, feed: Feed) -> None:
        """The next cases of ``feed`` to the idle workers, one each, while it has any."""
        for w in self.workers:
            if w.task is None:
                item = feed.take()
                if item is None:
                    break
                w.conn.send(item)
                w.task = (item[0], time.monotonic())

    def _collect(self, w: _Worker, ready: Sequence[object], feed: Feed, done: Callable[[Outcome], object]) -> bool:
        """A busy worker's case: its outcome if it sent one, else the case lost if the worker died or hung (the
        worker replaced). False where no worker is left to fly the rest (each of them then says why)."""
        received = self._received(w, ready)
        if received is not None:
            # the worker's next case first: what the parent does with this one (a what-if reconciles a chunk)
            # then overlaps with the worker's flying instead of keeping it idle; a case's time-out counts from
            # when done() returned, so that the parent's own work is never charged to it
            handed = time.monotonic()
            self._hand_out(feed)
            done(received)
            now = time.monotonic()
            for other in self.workers:
                if other.task is not None and other.task[1] >= handed:
                    other.task = (other.task[0], now)
            return True
        lost = self._lost(w, ready)
        if lost is None:
            return True                    # still flying
        w.kill()
        self.workers.remove(w)
        done(lost)
        return self._replace(feed, done)

    @staticmethod
    def _received(w: _Worker, ready: Sequence[object]) -> Outcome | None:
        """The outcome the worker sent back, if it sent one (its task is done then)."""
        if w.conn not in ready:
            return None
        try:
            _, done_index, value, error, kind = w.conn.recv()
        except (EOFError, OSError):
            return None
        w.task = None
        return Outcome(done_index, value, error, kind)

    def _lost(self, w: _Worker, ready: Sequence[object]) -> Outcome | None:
        """The worker's case as lost where the worker died or ran past ``case_timeout_s``; None while it flies."""
        if w.task is None:
            raise RuntimeError("a busy worker has no task")
        index, started = w.task
        if not w.process.is_alive() or w.process.sentinel in ready:
            w.process.join()
            return Outcome(index, error=f"worker died: {_signal_name(w.process.exitcode)} ({self.what})",
                           kind="worker")
        if time.monotonic() - started > self.case_timeout_s:
            return Outcome(index, error=f"timed out after {self.case_timeout_s:g} s "
                                        f"(the worker was stopped; {self.what})", kind="worker")
        return None

    def _replace(self, feed: Feed, done: Callable[[Outcome], object]) -> bool:
        """A fresh worker for a lost one while cases remain; False where it does not load and none is left, the
        cases still queued each handed over as lost."""
        if not (feed.pending() or feed.open):
            return True
        try:
            self._start()
        except ModelLoadError as exc:
            if not self.workers:     # nothing left to fly the rest: each says why
                for i in feed.drain():
                    done(Outcome(i, error=f"no worker: {exc}", kind="worker"))
                return False
        return True

    def close(self) -> None:
        """Idle workers are asked to leave (and clean up); busy or stuck ones are killed."""
        for w in self.workers:
            if w.process.is_alive() and w.task is None:
                try:
                    w.conn.send(None)
                    w.process.join(timeout=2.0)
                except (BrokenPipeError, OSError):
                    pass
            w.kill()
        self.workers = []
