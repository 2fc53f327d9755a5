"""The bare cost of the very runs a command flew: each run recorded, then flown again with nothing but
``fdm.run()`` (for the benches' floors, issue 18).

A JSBSim step's cost depends on the aircraft and on the phase of the flight (a c172_roll step
in a long climb at altitude costs about a quarter more than one of its sea-level take-off,
measured), so one take-off's step cost put a floor under a command's flights too low or too
high. Here every ``Session.run`` of a command, in its process and in the workers it forks,
appends what it flew to a file of its process: the aircraft, the case, the settings a climb
changes, the JSBSim steps. ``bare_cpu_s`` then flies those runs again through ``Session.run``'s
own set-up (the reset, the case, the atmosphere), its step loop replaced by ``fdm.run()`` the
recorded number of times with nothing read, and sums the CPU time of those loops.
"""
import json
import multiprocessing as mp
import os
import time
from pathlib import Path
from types import SimpleNamespace

from harness.sim import session as session_module
from harness.sim.session import Session


def record_runs(folder):
    """From now on every ``Session.run`` appends what it flew to ``folder``; returns the unrecorded ``run``."""
    run = Session.run

    def recorded(self, keys=None, regulatory_wind=False, conditions=None):
        result = run(self, keys, regulatory_wind, conditions)
        line = {"aircraft": self.profile.name, "keys": keys or {}, "regulatory_wind": regulatory_wind,
                "properties": dict(self.properties), "climb_limit_s": self.climb_limit_s,
                "n_steps": int(result.n_steps)}
        with open(Path(folder) / f"{os.getpid()}.jsonl", "a") as f:
            f.write(json.dumps(line) + "\n")
        return result
    Session.run = recorded
    return run


def recorded_runs(folder):
    """The runs ``record_runs`` wrote to ``folder``, as dicts."""
    return [json.loads(line) for path in sorted(Path(folder).glob("*.jsonl")) for line in path.read_text().splitlines()]


_sessions = {}


def _bare_run(record):
    """CPU time [s] of one recorded run's step loop flown bare (see the module's docstring)."""
    aircraft = record["aircraft"]
    session = _sessions.get(aircraft) or _sessions.setdefault(aircraft, Session(aircraft))
    spent = []

    def bare_fly(c, lean, lean_at, full_rows, nose_on):
        run = session.fdm.run
        start = time.process_time()
        for _ in range(record["n_steps"]):
            run()
        spent.append(time.process_time() - start)
        return record["n_steps"]

    session.properties, session.climb_limit_s = record["properties"], record["climb_limit_s"]
    session._fly = bare_fly
    stub = SimpleNamespace(checks={}, n_steps=record["n_steps"], engine={})   # what Session.run reads of it
    convert = session_module.to_timehistory
    session_module.to_timehistory = lambda *args, **kwargs: stub
    try:
        session.run(record["keys"], regulatory_wind=record["regulatory_wind"])
    finally:
        session_module.to_timehistory = convert
        del session._fly
    return sum(spent)


def bare_cpu_s(records, processes):
    """The CPU time [s] of the step loops of ``records`` flown bare, summed (on ``processes`` forked workers,
    so that the command's own process keeps its model of the harness)."""
    with mp.get_context("fork").Pool(processes) as pool:
        return sum(pool.map(_bare_run, sorted(records, key=lambda r: r["aircraft"]), chunksize=4))
