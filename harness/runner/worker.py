"""What a worker process loads and flies: the leaf that batches and the flight plan both build on.

A ``Spec`` names a model as a worker loads it (``load_session``'s arguments); a ``Flight`` is one
case of it, ``case_fn(session, payload)``; ``fly_case`` is the take-off case of a batch.
"""
from __future__ import annotations

import pickle
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.sim.flight.script_session import ScriptSession
from harness.sim.flight.session import Session

if TYPE_CHECKING:      # the executor's record; an import at run time would make the leaf depend on it
    from harness.runner.executor import Outcome
    from harness.sim.record.timehistory import RunResult

#: a case function: the worker's loaded session and a case's payload (pickled to it), its answer (pickled back)
CaseFn = Callable[[Session, Any], Any]


@dataclass(frozen=True)
class Spec:
    """What a worker loads: ``load_session``'s arguments.

    ``root``: the JSBSim root (None: the project's); ``aircraft_root``: a folder of the user's own aircraft,
    searched first; ``script``: a user's take-off script (``harness.sim.flight.userscript``), or None for the
    harness's own.
    """

    aircraft: str
    rate_hz: float = 120.0
    root: str | Path | None = None
    aircraft_root: str | Path | None = None
    script: str | Path | None = None


@dataclass(frozen=True)
class Flight:
    """One case of a section: ``case_fn(session of spec, payload)`` in a worker.

    ``then(outcome)``: the flights that depend on this one's outcome (a class aircraft's take-offs
    on the mass its description gives), queued as it lands.
    """

    spec: Spec
    case_fn: CaseFn
    payload: Any
    then: Callable[[Outcome], list[Flight]] | None = field(default=None, compare=False)

    @property
    def key(self) -> tuple[Spec, CaseFn, bytes]:
        return flight_key(self.spec, self.case_fn, self.payload)


def flight_key(spec: Spec, case_fn: CaseFn, payload: Any) -> tuple[Spec, CaseFn, bytes]:
    """A flight's identity: its spec, its case function and its payload's pickle.

    The pickle tells apart what equality would merge (0.0 and -0.0, 1 and 1.0, a numpy float and a
    Python one) and takes any payload a worker can be sent. Two equal payloads built in another
    order (a dict's keys) are two flights: the second flies again, never the wrong case.
    """
    return (spec, case_fn, pickle.dumps(payload, protocol=pickle.HIGHEST_PROTOCOL))


def load_session(aircraft: str, rate_hz: float, root: str | Path | None, aircraft_root: str | Path | None,
                 script: str | Path | None = None) -> Session:
    """The session a worker flies: on the harness's take-off script, or on a user's own (``script``)."""
    if script:
        return ScriptSession(script, aircraft, rate_hz=rate_hz, root=root, aircraft_root=aircraft_root)
    return Session(aircraft, rate_hz=rate_hz, root=root, aircraft_root=aircraft_root)


def fly_case(session: Session, payload: tuple[dict[str, Any], bool]) -> RunResult:
    keys, regulatory_wind = payload
    return session.run(keys, regulatory_wind=regulatory_wind)


def describe(aircraft: str, root: str | Path | None = None, aircraft_root: str | Path | None = None,
             script: str | Path | None = None) -> str:
    """How a message names the model: the aircraft and where its files are."""
    where = f" from {aircraft_root}" if aircraft_root else f" in {root}" if root else ""
    return f"aircraft {aircraft}{where}, script {script or 'scripts/takeoff.xml'}"
