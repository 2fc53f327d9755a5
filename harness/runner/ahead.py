"""Modules imported on a thread of their own while the workers fly: what the parent will need once the last
case has landed (a what-if's figures: matplotlib and the figure modules, half a second), imported while it
would otherwise only wait for the workers' answers.

A fork in the middle of an import would leave the child a module lock that no thread of it can release, so no
fork of this process starts while such a thread imports: ``os.register_at_fork`` makes every fork wait for it
(a worker forked again for one that was lost, the figures' children of ``harness.runner.forked``). The thread
starts once the workers are forked (``start``, called as the first case lands), so that the flights do not
wait for it. An import that fails on the thread is left for the caller's own import to raise, where it
happens without the thread; a thread that cannot be started imports nothing ahead.
"""
from __future__ import annotations

import contextlib
import importlib
import os
import threading
from collections.abc import Sequence

#: the name of every thread that imports ahead: a fork waits for those alive
THREAD_NAME = "harness-imports-ahead"


def _before_fork() -> None:
    for thread in threading.enumerate():
        if thread.name == THREAD_NAME and thread is not threading.current_thread():
            thread.join()


os.register_at_fork(before=_before_fork)


class ImportsAhead:
    """``modules`` imported on a daemon thread from ``start`` on; ``wait`` returns once they are.

    Parameters
    ----------
    modules : the dotted names, imported in this order
    """

    def __init__(self, modules: Sequence[str]) -> None:
        self.modules = list(modules)
        self._thread: threading.Thread | None = None

    def start(self) -> None:
        """Begin importing, once; a second call does nothing."""
        if self._thread is not None or not self.modules:
            return
        self._thread = threading.Thread(target=self._import, name=THREAD_NAME, daemon=True)
        # no thread to be had (a process or thread limit): the imports come when they are used
        with contextlib.suppress(RuntimeError):
            self._thread.start()

    def _import(self) -> None:
        for name in self.modules:
            try:
                importlib.import_module(name)
            except Exception:    # the caller's own import raises it, with its own traceback
                return

    def wait(self) -> None:
        """Return once the imports are done (at once where ``start`` was never called, or its thread never ran)."""
        if self._thread is not None and self._thread.ident is not None:
            self._thread.join()
