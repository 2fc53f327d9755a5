"""Work on what the parent already holds, done in forked children while the parent goes on: a what-if's
figures, each drawn from the frame the parent has (the children read it copy-on-write, nothing is pickled
to them), while the parent makes its tables.

Only where the platform forks and more than one process is allowed and useful; else each job runs in the
parent, when its result is asked for. A job's exception is raised in the parent as it would have been there.
A child that dies (killed, out of memory), or a pool that cannot be made (no fork left, no semaphores, a
daemonic parent), costs nothing but time: the job runs in the parent. A child ignores Ctrl-C, as the flights'
workers do (the parent says what was interrupted), and ends with its parent.
"""
from __future__ import annotations

import gc
import multiprocessing as mp
import os
import signal
from collections.abc import Callable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from harness.runner.executor import die_with_parent

#: the jobs of the pool being forked: a child finds its job here by index (a closure does not pickle); cleared
#: once its children are forked, so that the parent does not keep what they drew from
_JOBS: list[Callable[[], Any]] = []


def _run(index: int) -> Any:
    return _JOBS[index]()


def _child(parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    die_with_parent(parent)


class Forked:
    """``jobs`` started in up to ``processes`` forked children; ``results()`` waits for them, in order.

    Parameters
    ----------
    jobs : functions of no argument, each returning something that pickles (a figure's PNG bytes)
    processes : children at most; 1 or fewer, or one job, or no ``fork`` on this platform: in the parent
    """

    def __init__(self, jobs: Sequence[Callable[[], Any]], processes: int) -> None:
        self.jobs = list(jobs)
        self._pool: ProcessPoolExecutor | None = None
        self._futures: list[Future[Any]] = []
        if processes > 1 and len(self.jobs) > 1 and "fork" in mp.get_all_start_methods():
            self._start(min(processes, len(self.jobs)))

    def _start(self, processes: int) -> None:
        global _JOBS
        _JOBS = self.jobs
        try:
            self._pool = ProcessPoolExecutor(processes, mp_context=mp.get_context("fork"), initializer=_child,
                                             initargs=(os.getpid(),))
            # with fork, every child is forked at the first submit, and none later
            self._futures = [self._pool.submit(_run, i) for i in range(len(self.jobs))]
        except (OSError, AssertionError, RuntimeError, BrokenProcessPool):
            # no fork left, no semaphores (no /dev/shm), or a daemonic process that may have no children
            self._close()
            self._futures = []
        finally:
            _JOBS = []

    def _close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def results(self) -> list[Any]:
        """Each job's result, in the order given."""
        if self._pool is None:
            drawn = [job() for job in self.jobs]
            if drawn:
                # a figure's artists hold its data in reference cycles: let them go now, not at the
                # collector's next turn, when more may be on top of them (a sample's figures: 2 kB a case)
                gc.collect()
            return drawn
        out = []
        try:
            for job, future in zip(self.jobs, self._futures, strict=True):
                try:
                    out.append(future.result())
                except BrokenProcessPool:
                    out.append(job())
        finally:
            self._close()
        return out
