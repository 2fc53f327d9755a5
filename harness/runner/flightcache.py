"""The report's flights kept between runs, so that a second report on an unchanged tree flies nothing.

A flight's key is what its outcome depends on: the files of its aircraft alone
(``cache.aircraft_hash``: its folder, the folders its XML includes, its profile, the JSBSim root's
engines, systems, scripts and reference figures), the session's settings, the case function, the
case (its payload), the harness's source and the versions of the packages it runs on. A change to
one aircraft's files or profile therefore flies that aircraft's flights again and no other's.

What is kept is the outcome a worker sent back: its value (a ``RunResult``, a climb's figures) or
its error. An error of the case itself (bad input, JSBSim refusing the case) is as deterministic
as a value and is kept; a worker's death or time-out is not, and is flown again next time.
"""
from __future__ import annotations

import hashlib
import pickle
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.io import cache
from harness.sim.model.aircraft import JSBSIM_ROOT, get_profile

if TYPE_CHECKING:
    from harness.runner.worker import Spec

#: the kinds of error a flight gives every time it is flown (``executor.Outcome.kind``)
KEPT_ERRORS = ("input", "run")


class FlightCache:
    """Outcomes of flights by their key, in ``folder`` (``cache.cache_dir() / "flights"`` by default).

    ``read`` counts the flights found since it was made.
    """

    def __init__(self, folder: str | Path | None = None) -> None:
        self.folder = Path(folder) if folder is not None else cache.cache_dir() / "flights"
        self._contexts: dict[Spec, dict[str, Any] | None] = {}
        self.read = 0

    def _context(self, spec: Spec) -> dict[str, Any] | None:
        """The part of a key that every flight of ``spec`` shares; None for a user's script (not hashed)."""
        if spec not in self._contexts:
            if spec.script is not None:
                self._contexts[spec] = None
            else:
                root = Path(spec.root or JSBSIM_ROOT)
                profile = get_profile(spec.aircraft, spec.aircraft_root, spec.root)
                self._contexts[spec] = {"aircraft": spec.aircraft, "rate_hz": float(spec.rate_hz),
                                        "files": cache.aircraft_hash(profile.aircraft_dir, profile.profile_file, root),
                                        "code": cache.code_hash(), "versions": cache.versions()}
        return self._contexts[spec]

    def key(self, spec: Spec, case_fn: Callable[..., Any], payload: Any) -> str | None:
        """The key of one flight, or None where it cannot be kept (a user's script)."""
        context = self._context(spec)
        if context is None:
            return None
        case = hashlib.sha256(pickle.dumps(payload, protocol=pickle.HIGHEST_PROTOCOL)).hexdigest()
        return cache.case_key(context, {"fn": f"{case_fn.__module__}.{case_fn.__qualname__}", "payload": case})

    def load(self, key: str | None) -> tuple[Any, str | None, str] | None:
        """``(value, error, kind)`` of a kept flight, or None."""
        got = cache.load_pickle(key, self.folder) if key is not None else None
        if got is not None:
            self.read += 1
        return got

    def store(self, key: str | None, value: Any, error: str | None, kind: str) -> None:
        """Keep a flight's outcome, unless it cannot be kept (no key, a worker's death or time-out)."""
        if key is not None and (error is None or kind in KEPT_ERRORS):
            cache.store_pickle(key, (value, error, kind), self.folder)
