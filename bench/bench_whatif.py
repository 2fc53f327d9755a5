"""What a what-if grid costs, in bare take-offs measured in the same run.

``harness whatif`` on a 200-case c172m grid (mass x OAT x surface x wind), without the cache, end to end
in this process as a user runs it (start-up, flights, hand methods, tables, figures, files), on 1 and on
2 processes. The yardstick is the bare take-off (``yardstick``: c172_roll on scripts/takeoff.xml, 6000
steps, no harness code), flown before, between and after the two, each run set against the mean of the
bare take-offs next to it (this machine's speed drifts within seconds). Three rounds; printed for each and
as their medians:

- the wall time a case on one process, in bare take-offs (goal <= 1.0);
- the two-process efficiency c1 / (2 c2), each run in its own bare take-offs (goal >= 0.9), and the serial
  part 2 c2 - c1 [s].

Then, once, what the grid's own flights cost JSBSim: every run of the one-process what-if recorded
(``bare_runs``) and flown again bare, their CPU time a case in bare take-offs. A c172m take-off is
not the yardstick's: it stands on its brakes for the run-up, climbs to 50 ft, and its model steps
dearer; this is the least a case can cost without flying less. And a cached re-run of a 120-case grid
against its first run (goal < 0.1).

Printed, not asserted: this machine is shared and noisy. ``--record``: the medians into the
benchmarks' history (``bench/history.py``).
"""
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bare_runs import bare_cpu_s, recorded_runs
from history import record
from yardstick import ROUNDS, fresh_bare_takeoff_s, median

from harness.studies.whatif import run_grid

#: a grid of 200 cases end to end, as a user runs it
COMMAND_GRID = ["--grid", "mass_kg=900:1035:15", "--grid", "oat_c=0,10,20,30,40", "--grid", "surface=concrete,grass",
                "--grid", "headwind_mps=0,5"]
N_CASES = 200
N_MASSES = 60   # x 2 surfaces = 120 cases: the cached re-run


def command(processes, record_to=None):
    """``harness whatif`` on the 200-case grid, without the cache, in a fresh process as a user runs it: its wall
    time [s]. ``record_to``: a folder the process records its runs in (``bare_runs``), to fly them bare."""
    with tempfile.TemporaryDirectory() as out:
        args = ["whatif", "--aircraft", "c172m", "--no-cache", "--processes", str(processes), "--out", out,
                *COMMAND_GRID]
        child = CHILD if record_to is None else RECORDING_CHILD.format(folder=str(record_to))
        start = time.perf_counter()
        got = subprocess.run([sys.executable, "-c", child, *args], capture_output=True, text=True,
                             cwd=Path(__file__).resolve().parent)
        wall = time.perf_counter() - start
    if got.returncode != 0:
        raise SystemExit(f"harness whatif exited {got.returncode}: {got.stderr[-2000:]}")
    return wall


#: the command as the ``harness`` entry point runs it
CHILD = "import sys\nfrom harness.cli import main\nsys.exit(main(sys.argv[1:]))"
#: the same, every ``Session.run`` of it and of its workers recorded into a folder (``bare_runs``)
RECORDING_CHILD = ("import sys\nimport bare_runs\nfrom harness.cli import main\n"
                   "bare_runs.record_runs({folder!r})\nsys.exit(main(sys.argv[1:]))")


def one_round(k, say):
    """The what-if on 1 and 2 processes, the bare take-off flown before, between and after them: (c1 in bare
    take-offs a case, the efficiency c1 / (2 c2) with each in the bare take-offs flown next to it, 2 c2 - c1 [s]).

    The machine's speed drifts within seconds, so each run is set against the mean of the bare take-offs just
    before and just after it."""
    before = fresh_bare_takeoff_s()
    c1 = command(1)
    between = fresh_bare_takeoff_s()
    c2 = command(2)
    after = fresh_bare_takeoff_s()
    b1, b2 = 0.5 * (before + between), 0.5 * (between + after)
    per_case, efficiency = c1 / N_CASES / b1, (c1 / b1) / (2 * c2 / b2)
    say(f"round {k}: bare take-off {1e3 * before:.1f}, {1e3 * between:.1f}, {1e3 * after:.1f} ms; whatif 1 process "
        f"{c1:6.1f} s ({per_case:.2f} bare a case), 2 processes {c2:6.1f} s (efficiency {efficiency:.2f})")
    return per_case, efficiency, 2 * c2 - c1


def own_floor(say):
    """The one-process what-if's flights flown bare: their CPU a case in bare take-offs, and the steps a case."""
    with tempfile.TemporaryDirectory() as folder:
        command(1, record_to=folder)
        runs = recorded_runs(folder)
    bare = fresh_bare_takeoff_s()
    cpu = bare_cpu_s(runs, 1)
    steps = sum(r["n_steps"] for r in runs) / len(runs)
    say(f"its flights flown bare: {1e3 * cpu / len(runs):.1f} ms a case ({steps:.0f} steps) = "
        f"{cpu / len(runs) / bare:.2f} bare take-offs (bare {1e3 * bare:.1f} ms)")
    return cpu / len(runs) / bare, steps


def cached_rerun():
    """A 120-case grid on 2 workers into a fresh cache, then again from it: the second's time over the first's."""
    grid = {"mass_kg": [900.0 + 3.0 * i for i in range(N_MASSES)], "surface": ["concrete", "grass"]}
    with tempfile.TemporaryDirectory() as folder:
        times = []
        for _ in range(2):
            start = time.perf_counter()
            run_grid("c172m", grid, {}, processes=2, use_cache=True, cache_folder=folder)
            times.append(time.perf_counter() - start)
    return times[1] / times[0]


def main(argv=()):
    def say(line):
        print(line, flush=True)

    rounds = [one_round(k + 1, say) for k in range(ROUNDS)]
    per_case = median(r[0] for r in rounds)
    efficiency = median(r[1] for r in rounds)
    serial = median(max(0.0, r[2]) for r in rounds)
    floor, steps = own_floor(say)
    hit = cached_rerun()
    say(f"medians of {ROUNDS}: a case on 1 process {per_case:.2f} bare take-offs (goal <= 1.0), "
        f"efficiency on 2 {efficiency:.2f} (goal >= 0.9), serial part {serial:.1f} s")
    say(f"a case over its own flight flown bare: {per_case / floor:.2f}")
    say(f"cached re-run / first {hit:.3f} (goal < 0.1)")
    if "--record" in argv:
        record("bench_whatif", [
            (f"harness whatif, {N_CASES}-case c172m grid, 1 process: a case in bare take-offs (median of {ROUNDS})",
             f"{per_case:.2f}", "", "<= 1.0"),
            (f"the same on 2 processes, efficiency c1 / (2 c2) (median of {ROUNDS})", f"{efficiency:.2f}", "",
             ">= 0.9"),
            (f"the grid's own flights flown bare, a case in bare take-offs ({steps:.0f} steps a case)",
             f"{floor:.2f}", "", ""),
            ("cached re-run over the first", f"{hit:.3f}", "", "< 0.1")])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
