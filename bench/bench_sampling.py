"""Sampled what-ifs at scale: the cost per case at 500 and at 10 000 cases, against
bare JSBSim stepping, and local processes against Dask.

Runs ``harness whatif --sample ...`` in this process on c172m (mass, friction, wind, OAT and the
pilot's rotation speed sampled), without the cache, on 2 local worker processes, at each size of
``--sizes`` (default 500 and 10 000), and prints for each:

- the cases per second and the wall time per case; their ratio at the largest size over the
  smallest (the same cost per case at 10 000 as at 500, a ratio near 1);
- the throughput against bare JSBSim take-offs on the same cores (goal: >= 0.8): every
  case's JSBSim steps at the bare step cost, divided by the cores, over the wall time. It holds
  everything the command costs: the start-up, the workers, the flights, the hand methods, the
  tables, the bootstrap and the figures. The bare step cost is measured two ways: c172m's
  default take-off flown bare (4000 steps from the load, before and after each size: the
  machine drifts), and the run's own cases flown bare (``bench/bare_runs.py``: ``SAMPLED_BARE``
  of its runs, drawn at random, through ``Session.run``'s set-up with ``fdm.run()`` alone, just
  after it, on both cores at once as the run used them), scaled by the drift the default
  take-off saw between the run and then;
- the parent's peak resident memory (goal under 1 GB, the what-if's memory requirement).

``--dask`` adds the largest size on a 2-worker local Dask cluster (at least 0.9 of
local). Printed, not asserted: this machine is shared and noisy. ``--record``: the throughputs, the cost ratio,
Dask over local and the peak into the benchmarks' history (``bench/history.py``).
"""
import argparse
import contextlib
import io
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).parent))

from bare_runs import bare_cpu_s, recording
from history import record

from harness.cli import main as harness
from harness.sim.flight.quiet import quiet_stdout
from harness.sim.flight.session import Session

SAMPLES = ["mass_kg=triangular(900,1000,1043)", "mu=uniform(0.015,0.03)", "headwind_mps=normal(2,1.5)",
           "oat_c=normal(15,8)", "v_lof_mps=normal(24.2,0.5)"]
PROCESSES = 2
#: how many of a size's runs are flown again bare to measure its own bare step cost
SAMPLED_BARE = 200


def bare_step_s(aircraft="c172m", n_steps=4000, repeats=5):
    """The bare cost of one JSBSim step of ``aircraft`` on the harness's take-off script [s]: the model
    loaded as a run loads it, then ``fdm.run()`` alone, nothing read or set (best of ``repeats``)."""
    session = Session(aircraft)
    best = float("inf")
    for _ in range(repeats):
        with quiet_stdout():
            fdm = session.load_fdm()     # the script and IC a run of this session flies
            fdm.run_ic()
        start = time.perf_counter()
        for _ in range(n_steps):
            fdm.run()
        best = min(best, (time.perf_counter() - start) / n_steps)
    session.close()
    return best


def timed(n, executor):
    args = ["whatif", "--aircraft", "c172m", "--no-cache", "--samples", str(n), "--seed", "1",
            "--processes", str(PROCESSES), "--executor", executor]
    for s in SAMPLES:
        args += ["--sample", s]
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        with recording() as records, contextlib.redirect_stdout(io.StringIO()):
            code = harness([*args, "--out", out])
        wall = time.perf_counter() - start
        frame = pd.read_csv(Path(out) / "whatif.csv", usecols=["sample", "jsbsim_steps"]) if code == 0 else None
    steps = float(frame.groupby("sample")["jsbsim_steps"].first().sum()) if frame is not None else float("nan")
    return wall, code, steps, records


def own_bare_step_s(records):
    """The bare cost of one JSBSim step [s] of ``SAMPLED_BARE`` of the runs ``records``, drawn at random."""
    picked = [records[i] for i in np.random.default_rng(0).permutation(len(records))[:SAMPLED_BARE]]
    return bare_cpu_s(picked, PROCESSES) / sum(r["n_steps"] for r in picked)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", default="500,10000", help="comma-separated sample sizes")
    parser.add_argument("--dask", action="store_true", help="also the largest size on a local Dask cluster")
    parser.add_argument("--record", action="store_true", help="append the figures to bench/history.csv")
    args = parser.parse_args(argv)
    sizes = [int(x) for x in args.sizes.split(",")]
    per_case = {}
    figures = []
    before = bare_step_s()
    for n in sizes:
        wall, code, steps, records = timed(n, "local")
        after = bare_step_s()
        own = own_bare_step_s(records)
        then = 0.5 * (after + bare_step_s())
        # the machine's speed drifts: the bare step before and after the run, and their mean; the run's own
        # cases, flown bare after it, scaled by the default take-off's drift from the run's mean to then
        step_s = 0.5 * (before + after)
        own_s = own * step_s / then
        per_case[n] = wall / n
        print(f"{n:6d} cases, {PROCESSES} processes       {n / wall:8.1f} cases/s  {1e3 * wall / n:7.1f} ms per case "
              f"({wall:.0f} s, exit {code}); {steps / n:.0f} steps per case")
        print(f"   bare step: c172m's default take-off {before * 1e6:.1f} us before, {after * 1e6:.1f} us after; "
              f"{min(SAMPLED_BARE, len(records))} of the run's {len(records)} cases flown bare after it "
              f"{own * 1e6:.1f} us")
        print(f"   throughput / bare: {steps * step_s / PROCESSES / wall:6.3f} at the default take-off's step, "
              f"{steps * own_s / PROCESSES / wall:6.3f} at the run's own cases' (goal >= 0.8)")
        own_ratio, default_ratio = steps * own_s / PROCESSES / wall, steps * step_s / PROCESSES / wall
        figures += [(f"{n} cases on {PROCESSES} processes", f"{n / wall:.1f}", "cases/s", ""),
                    (f"throughput over bare at {n} cases: the run's own cases on both cores / one core's default "
                     "take-off doubled", f"{own_ratio:.2f} / {default_ratio:.2f}", "", ">= 0.8")]
        before = after
    if len(sizes) > 1:
        print(f"cost per case at {sizes[-1]} / at {sizes[0]}   "
              f"{per_case[sizes[-1]] / per_case[sizes[0]]:8.3f}   (goal ~1)")
        figures.append((f"cost per case at {sizes[-1]} over at {sizes[0]}",
                        f"{per_case[sizes[-1]] / per_case[sizes[0]]:.2f}", "", "~1"))
    if args.dask:
        wall, code, *_ = timed(sizes[-1], "dask")
        print(f"Dask, 2-worker local cluster     {sizes[-1] / wall:8.1f} cases/s (exit {code}); "
              f"Dask / local {per_case[sizes[-1]] * sizes[-1] / wall:6.3f} (goal >= 0.9)")
        figures.append((f"Dask (2-worker local cluster) over local, {sizes[-1]} cases",
                        f"{per_case[sizes[-1]] * sizes[-1] / wall:.2f}", "", ">= 0.9"))
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"parent peak RSS                  {peak_mb:8.1f} MB (goal < 1 GB)")
    if args.record:
        record("bench_sampling", [*figures, (f"parent peak, {sizes[-1]} cases", f"{peak_mb:.0f}", "MB", "< 1 GB")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
