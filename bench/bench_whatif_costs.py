"""Where a what-if case's time goes on one process, each part in bare take-offs measured in the same run.

``bench_whatif.py`` times ``harness whatif`` on its 200-case c172m grid whole; this splits the same run, to
show what is left to cut and what is the flights' own:

- the command on one process, in a fresh process, with its phases timed: the start-up before the first case
  is handed out, the flights (until the last case lands and its rows are made), and what follows them (the
  figures, the tables, the files): each a case in bare take-offs, against the yardsticks flown before and
  after it;
- a worker's case split, in a fresh process flying ``N_WORKER_CASES`` cases of the grid (every fifth, so that
  every axis varies) in one ``Session``:
  each case flown as the worker flies it, then its step loop flown again bare (``fdm.run()`` the same number
  of times, nothing read), one after the other so that the machine's drift falls on both alike. The parts: the
  bare step loop, what recording adds to it (the records, the nose wheel each step), the fresh FDM each case
  loads (``load_fdm``: JSBSim's load, and the harness's properties defined in it), the case set on it (the rest
  of ``prepare``), the time history made of the records, and the worker's answer (``flown_case``); each a case
  in bare take-offs, against the yardstick flown next to it. These are CPU times (the worker's one thread), the
  yardstick and the command's phases wall times: a one-threaded loop's two agree but for what the machine
  takes from it. Not in the split: the answer's pickling and its way to the parent.

Three rounds of each; the medians printed. ``--record``: the split into ``bench/history.csv``.
"""
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_whatif import COMMAND_GRID, N_CASES
from history import record
from yardstick import ROUNDS, fresh_bare_takeoff_s, median

#: the cases a worker split flies: every fifth of the grid
N_WORKER_CASES = 40
#: the grid's axes as ``parse_grid`` reads them (the command's --grid items)
GRID_SPECS = [item for item in COMMAND_GRID if item != "--grid"]

#: the command, its phases timed: run_cases (the flights and their rows) and the whole, printed as JSON last
PHASED_CHILD = """import json, sys, time
start = time.perf_counter()
import harness.studies.whatif as studies
from harness.cli import main
flights = {}
run_cases = studies.run_cases
def timed(*args, **kwargs):
    flights["start"] = time.perf_counter() - start
    try:
        return run_cases(*args, **kwargs)
    finally:
        flights["end"] = time.perf_counter() - start
studies.run_cases = timed
code = main(sys.argv[1:])
print(json.dumps(dict(flights, total=time.perf_counter() - start, code=code)))
"""

#: a worker's case split: one Session, each case flown as a worker flies it and then bare; JSON last
WORKER_CHILD = """import json, sys, time
from harness.sim.flight import recorder, session
from harness.sim.flight.session import Session
from harness.studies import whatif
from harness.studies.grid import grid_cases, parse_grid
spent = dict.fromkeys(["case", "loop", "load", "prepare", "timehistory", "answer", "bare"], 0.0)
def timed(owner, name, part):
    f = getattr(owner, name)
    def g(*args, **kwargs):
        t = time.process_time()
        try:
            return f(*args, **kwargs)
        finally:
            spent[part] += time.process_time() - t
    setattr(owner, name, g)
    return g
flown = timed(recorder.Recorder, "fly_takeoff", "loop")
timed(session.Session, "load_fdm", "load")
timed(session.Session, "prepare", "prepare")
timed(session, "to_timehistory", "timehistory")
answer = timed(whatif, "flown_case", "answer")
class Bare(Exception):
    pass
def bare(steps):
    def fly(self, lean, lean_at, climb_limit_s):
        run = self.fdm.run
        t = time.process_time()
        for step in range(steps):
            run()
            if step == lean_at:
                lean_at = recorder.next_lean_step(lean, step)
        spent["bare"] += time.process_time() - t
        raise Bare
    return fly
cases = grid_cases(parse_grid(sys.argv[2:]), {})[::5][:int(sys.argv[1])]
s = Session("c172m")
s.run(cases[0][1])                 # the first run of a session flies its first load: not counted
for part in spent:
    spent[part] = 0.0
steps = 0
for given, keys in cases:
    recorder.Recorder.fly_takeoff = flown
    t = time.process_time()
    case = whatif.fly_and_reconcile(s, (given, keys, False, None, None, None))
    spent["case"] += time.process_time() - t
    steps += case.base["jsbsim_steps"]
    recorder.Recorder.fly_takeoff = bare(case.base["jsbsim_steps"])
    loaded, prepared = spent["load"], spent["prepare"]
    try:
        s.run(keys)
    except Bare:
        pass
    spent["load"], spent["prepare"] = loaded, prepared      # the bare flight's own load is not the case's
print(json.dumps(dict(spent, n=len(cases), steps=steps)))
"""


def _child(code, *args):
    got = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                         cwd=Path(__file__).resolve().parent)
    if got.returncode not in (0, 1):
        raise SystemExit(f"bench child exited {got.returncode}: {got.stderr[-2000:]}")
    return json.loads(got.stdout.strip().splitlines()[-1])


def phases(say, k):
    """``harness whatif`` on one process, its phases a case in bare take-offs: (start-up, flights, after)."""
    before = fresh_bare_takeoff_s()
    with tempfile.TemporaryDirectory() as out:
        got = _child(PHASED_CHILD, "whatif", "--aircraft", "c172m", "--no-cache", "--processes", "1", "--out", out,
                     *COMMAND_GRID)
    after = fresh_bare_takeoff_s()
    bare = 0.5 * (before + after)
    parts = (got["start"], got["end"] - got["start"], got["total"] - got["end"])
    per_case = [p / N_CASES / bare for p in parts]
    say(f"round {k}: bare take-off {1e3 * before:.1f}, {1e3 * after:.1f} ms; whatif 1 process {got['total']:.1f} s: "
        f"start-up {parts[0]:.2f} s, flights {parts[1]:.2f} s, after them {parts[2]:.2f} s = "
        + " + ".join(f"{x:.3f}" for x in per_case) + f" = {sum(per_case):.2f} bare take-offs a case")
    return per_case


#: a worker's parts, in the order printed: (JSON key or computed, what it is)
WORKER_PARTS = ["the step loop flown bare", "recording (the records, the nose wheel each step)",
                "the FDM loaded fresh (load_fdm: JSBSim's load, the harness's properties)",
                "the case set on it (prepare)", "the time history", "the worker's answer (flown_case)",
                "the rest of a case"]


def worker_split(say, k):
    """A worker's case, its parts a case in bare take-offs (``WORKER_PARTS``)."""
    before = fresh_bare_takeoff_s()
    got = _child(WORKER_CHILD, str(N_WORKER_CASES), *GRID_SPECS)
    after = fresh_bare_takeoff_s()
    bare_takeoff = 0.5 * (before + after)
    n = got["n"]
    rest = got["case"] - got["loop"] - got["prepare"] - got["timehistory"] - got["answer"]
    ms = [got["bare"], got["loop"] - got["bare"], got["load"], got["prepare"] - got["load"], got["timehistory"],
          got["answer"], rest]
    per_case = [x / n / bare_takeoff for x in ms]
    say(f"round {k}: bare take-off {1e3 * before:.1f}, {1e3 * after:.1f} ms; a worker's case "
        f"{1e3 * got['case'] / n:.1f} ms ({got['steps'] / n:.0f} steps) = {sum(per_case):.3f} bare take-offs: "
        + ", ".join(f"{name} {1e3 * x / n:.1f} ms" for name, x in zip(WORKER_PARTS, ms, strict=True)))
    return per_case


def main(argv=()):
    def say(line):
        print(line, flush=True)
    started = time.perf_counter()
    rounds = [phases(say, k + 1) for k in range(ROUNDS)]
    command = [median(r[i] for r in rounds) for i in range(3)]
    split = [worker_split(say, k + 1) for k in range(ROUNDS)]
    worker = [median(r[i] for r in split) for i in range(len(WORKER_PARTS))]
    say(f"medians of {ROUNDS}, a case in bare take-offs: start-up {command[0]:.3f}, flights {command[1]:.3f}, "
        f"after them {command[2]:.3f}; total {sum(command):.2f} (goal <= 1.0)")
    say("a worker's case: " + ", ".join(f"{name} {x:.3f}" for name, x in zip(WORKER_PARTS, worker, strict=True))
        + f"; total {sum(worker):.3f}")
    say(f"({time.perf_counter() - started:.0f} s)")
    if "--record" in argv:
        rows = [(f"whatif {N_CASES}-case grid, 1 process, {name}: a case in bare take-offs (median of {ROUNDS})",
                 f"{x:.3f}", "", "") for name, x in zip(("start-up", "flights", "after the flights"), command,
                                                         strict=True)]
        rows += [(f"a worker's case, {name}: in bare take-offs (median of {ROUNDS})", f"{x:.3f}", "", "")
                 for name, x in zip(WORKER_PARTS, worker, strict=True)]
        record("bench_whatif_costs", rows)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
