"""Modules imported on a thread of their own while the workers fly: what the parent will need once the last
case has landed (a what-if's figures: matplotlib and the figure modules, half a second), imported while it
would otherwise only wait for the workers' answers.

The thread starts only once the workers are forked (``start``, called as the first case lands): a fork in
the middle of an import would leave the child a module lock that no thread of it can release. ``wait`` joins
it, and is called before anything else forks (the figures' children, ``harness.runner.forked``); a worker
forked again meanwhile, for one that was lost, imports nothing of what is imported here. An import
that fails on the thread is left for the caller's own import to raise, where it happens without the thread.
"""
from __future__ import annotations

import importlib
import threading
from collections.abc import Sequence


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
        if self._thread is None and self.modules:
            self._thread = threading.Thread(target=self._import, name="harness-imports-ahead", daemon=True)
            self._thread.start()

    def _import(self) -> None:
        for name in self.modules:
            try:
                importlib.import_module(name)
            except Exception:    # the caller's own import raises it, with its own traceback
                return

    def wait(self) -> None:
        """Return once the imports are done (at once where ``start`` was never called)."""
        if self._thread is not None:
            self._thread.join()
