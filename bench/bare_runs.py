"""The bare cost of the very runs a command flew: each run recorded, then flown again with nothing but
``fdm.run()`` and the pilot's own procedure (for the benches' floors).

A JSBSim step's cost depends on the aircraft and on the phase of the flight, and two JSBSim
processes at once each step slower than one alone (shared caches), so one take-off on one core
put a floor under a command's flights that was too low. Here every ``Session.run`` of a command,
in its process and in the workers it forks, appends what it flew to a file of its process: the
aircraft and the session's settings (rate, JSBSim root, aircraft folder), the case, the settings a climb
changes, the JSBSim steps. ``bare_cpu_s`` then flies those runs again on the cores given,
through ``Session.run``'s own set-up (the reset, the case, the atmosphere), with its step loop
replaced by ``fdm.run()`` the recorded number of times and nothing read, and sums the CPU time of
those loops. The one thing the loop still does is the manual's leaning above 3000 ft
(``harness.sim.flight.leaning``): it sets the mixture on the brakes and releases them, so without it a
leaned run would stand on its brakes for all its steps. A jet's retry at idle (two flights,
``Session.run``) is flown as one flight of both flights' steps.

Not supported, and refused: a run given ``conditions=`` instead of keys, and a user's own script
(its own step loop). No bench flies either.
"""
import contextlib
import json
import multiprocessing as mp
import multiprocessing.util
import os
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

from harness.sim.flight import session as session_module
from harness.sim.flight.recorder import Recorder, next_lean_step
from harness.sim.flight.session import Session


@contextlib.contextmanager
def recording():
    """``with recording() as runs:`` inside, every ``Session.run`` (here and in the workers forked here) records
    what it flew; on leaving, ``Session.run`` is itself again and ``runs`` holds the records, as dicts."""
    runs = []
    with tempfile.TemporaryDirectory(prefix="bare_runs_") as folder:
        unrecorded = record_runs(folder)
        try:
            yield runs
        finally:
            Session.run = unrecorded
            runs.extend(recorded_runs(folder))


def record_runs(folder):
    """From now on every ``Session.run`` appends what it flew to ``folder``; returns the unrecorded ``run``."""
    run = Session.run

    def recorded(self, keys=None, regulatory_wind=False, conditions=None):
        if conditions is not None or self.user_script:
            raise ValueError("bench/bare_runs.py: a run given conditions=, or of a user's script, cannot be flown "
                             "again bare")
        result = run(self, keys, regulatory_wind, conditions)
        line = {"aircraft": self.profile.name, "rate_hz": self.rate_hz, "root": str(self.root),
                "aircraft_root": str(self.aircraft_root) if self.aircraft_root is not None else None,
                "keys": keys or {}, "regulatory_wind": regulatory_wind, "properties": dict(self.properties),
                "climb_limit_s": self.climb_limit_s, "n_steps": int(result.n_steps)}
        with open(Path(folder) / f"{os.getpid()}.jsonl", "a") as f:
            f.write(json.dumps(line, default=float) + "\n")
        return result
    Session.run = recorded
    return run


def recorded_runs(folder):
    """The runs ``record_runs`` wrote to ``folder``, as dicts."""
    return [json.loads(line) for path in sorted(Path(folder).glob("*.jsonl")) for line in path.read_text().splitlines()]


_sessions: dict[tuple, Session] = {}


def _session(record):
    key = (record["aircraft"], record["rate_hz"], record["root"], record["aircraft_root"])
    if key not in _sessions:
        _sessions[key] = Session(record["aircraft"], rate_hz=record["rate_hz"], root=record["root"],
                                 aircraft_root=record["aircraft_root"])
        # a pool's worker ends through multiprocessing's exit: its sandbox goes with it
        multiprocessing.util.Finalize(_sessions[key], _sessions[key].close, exitpriority=10)
    return _sessions[key]


def _bare_run(record):
    """CPU time [s] of one recorded run's step loop flown bare (see the module's docstring)."""
    session = _session(record)
    spent = []

    def bare_fly(recorder, lean, lean_at, climb_limit_s):
        run = recorder.fdm.run
        start = time.process_time()
        for step in range(record["n_steps"]):
            run()
            if step == lean_at:        # as Recorder.fly_takeoff: the leaning's next check, then the release
                lean_at = next_lean_step(lean, step)
        spent.append(time.process_time() - start)
        return None, None, record["n_steps"]

    session.properties, session.climb_limit_s = record["properties"], record["climb_limit_s"]
    stub = SimpleNamespace(checks={}, n_steps=record["n_steps"], engine={})   # what Session.run reads of it
    fly, convert = Recorder.fly_takeoff, session_module.to_timehistory
    Recorder.fly_takeoff = bare_fly
    session_module.to_timehistory = lambda *args, **kwargs: stub
    try:
        session.run(record["keys"], regulatory_wind=record["regulatory_wind"])
    finally:
        Recorder.fly_takeoff, session_module.to_timehistory = fly, convert
    return sum(spent)


def bare_cpu_s(records, processes):
    """The CPU time [s] of the step loops of ``records`` flown bare, summed (on ``processes`` forked workers
    at once, as the command used its cores)."""
    pool = mp.get_context("fork").Pool(processes)
    try:
        return sum(pool.map(_bare_run, sorted(records, key=lambda r: r["aircraft"]), chunksize=4))
    finally:
        pool.close()       # not terminate: each worker's finalizers close its sessions
        pool.join()
