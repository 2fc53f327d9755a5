"""What a what-if grid costs: time per case on 1 and 2 workers, and the parent's memory.

First, end to end: ``harness whatif`` on a 200-case c172m grid (mass x OAT x surface x
wind), without the cache, on 1 and on 2 processes; the efficiency t1 / (2 t2) (goal >= 0.85) and
the serial part it implies, 2 t2 - t1 (start-up, the parent's reconciliation, tables, figures).

Prints, in one run: the wall time per case of a c172m grid (fly, lean where needed, compare
with every hand method in the worker) on 1 and on 2 worker processes, the parallel efficiency
(t1 / (2 t2), goal >= 0.85 on 2 cores), a cached re-run against its first run
(goal < 0.1), and the parent's peak resident memory with the
bytes per case the results cost there, extrapolated to 10 000 cases (goal < 1 GB). Printed, not
asserted: this machine is shared and noisy. ``--record``: the ratios into the benchmarks' history
(``bench/history.py``).
"""
import contextlib
import io
import resource
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from history import record

from harness.cli import main as harness
from harness.studies.whatif import run_grid

N_MASSES = 60   # x 2 surfaces = 120 cases


def grid():
    return {"mass_kg": [900.0 + 3.0 * i for i in range(N_MASSES)], "surface": ["concrete", "grass"]}


def timed(processes):
    start = time.perf_counter()
    frame = run_grid("c172m", grid(), {}, processes=processes)
    return time.perf_counter() - start, frame


#: a grid of 200 cases end to end, as a user runs it (start-up, tables and figures included)
COMMAND_GRID = ["--grid", "mass_kg=900:1035:15", "--grid", "oat_c=0,10,20,30,40", "--grid", "surface=concrete,grass",
                "--grid", "headwind_mps=0,5"]


def command(processes):
    """``harness whatif`` on the 200-case grid, without the cache: its wall time [s] in this process."""
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):
            code = harness(["whatif", "--aircraft", "c172m", "--no-cache", "--processes", str(processes),
                            "--out", out, *COMMAND_GRID])
        wall = time.perf_counter() - start
    if code != 0:
        raise SystemExit(f"harness whatif exited {code}")
    return wall


def main(argv=()):
    c1, c2 = command(1), command(2)
    print(f"harness whatif, 200-case grid  1 process {c1:6.1f} s, 2 processes {c2:6.1f} s")
    print(f"end-to-end efficiency c1/(2 c2) {c1 / (2 * c2):8.2f}   (goal >= 0.85); "
          f"serial part (Amdahl) {max(0.0, 2 * c2 - c1):.1f} s")
    before_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t1, frame = timed(1)
    t2, _ = timed(2)
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        run_grid("c172m", grid(), {}, processes=2, use_cache=True, cache_folder=folder)
        t_fill = time.perf_counter() - start
        start = time.perf_counter()
        run_grid("c172m", grid(), {}, processes=2, use_cache=True, cache_folder=folder)
        t_hit = time.perf_counter() - start
    n = frame.attrs["n_cases"]
    peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    per_case = frame.memory_usage(deep=True).sum() / n
    print(f"cases                          {n}")
    print(f"1 worker                       {1e3 * t1 / n:8.1f} ms per case")
    print(f"2 workers                      {1e3 * t2 / n:8.1f} ms per case")
    print(f"parallel efficiency t1/(2 t2)  {t1 / (2 * t2):8.2f}   (goal >= 0.85)")
    print(f"cached re-run / first          {t_hit / t_fill:8.3f}   (goal < 0.1)")
    print(f"parent peak RSS                {peak_kb / 1024:8.1f} MB (before the grids {before_kb / 1024:.1f} MB)")
    print(f"results in the parent          {per_case:8.0f} bytes per case -> "
          f"{per_case * 10_000 / 2**20:.0f} MB for 10 000 cases (goal: peak < 1 GB)")
    if "--record" in argv:
        record("bench_whatif", [
            ("harness whatif, 200-case c172m grid, no cache, 1 / 2 processes", f"{c1:.1f} / {c2:.1f}", "s", ""),
            ("the same, end-to-end efficiency c1 / (2 c2)", f"{c1 / (2 * c2):.2f}", "", ">= 0.85"),
            (f"run_grid alone, {n} cases, per case on 1 / 2 workers", f"{1e3 * t1 / n:.0f} / {1e3 * t2 / n:.0f}", "ms",
             ""),
            ("run_grid alone, parallel efficiency t1 / (2 t2)", f"{t1 / (2 * t2):.2f}", "", ">= 0.85"),
            ("cached re-run over the first", f"{t_hit / t_fill:.3f}", "", "< 0.1")])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
