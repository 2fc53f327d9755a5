"""The parent's memory per case of a what-if, measured at two sizes, not extrapolated.

Runs ``harness whatif`` without the cache, each size in a fresh process (the peak resident memory
of a process only grows), on c172m: a grid of mass x OAT x surface x wind, and a Latin hypercube
sample of mass, OAT, wind and friction. Printed for each: the parent's peak resident memory at
``--small`` and ``--large`` cases, the bytes per case between them (at most 5 kB; the
parent held every case's payload until the last had flown, 24 kB a case), the largest worker's
peak, the wall time. At 10 000 cases a grid takes about 10 minutes on 2 cores.
Printed, not asserted: this machine is shared and noisy.
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from history import record

OATS_C = "-5:40:5"            # 10
SURFACES = "concrete,grass"   # 2
WINDS_MPS = "-2,0,2,4,6"      # 5
SAMPLED = ("mass_kg=uniform(900,1100)", "oat_c=uniform(-5,40)", "headwind_mps=uniform(-2,6)",
           "mu=uniform(0.02,0.05)")


def whatif_args(kind, n):
    if kind == "grid":
        masses = n // 100
        return ["--grid", f"mass_kg=900:{900 + 2 * (masses - 1)}:2", "--grid", f"oat_c={OATS_C}",
                "--grid", f"surface={SURFACES}", "--grid", f"headwind_mps={WINDS_MPS}"]
    return [a for s in SAMPLED for a in ("--sample", s)] + ["--samples", str(n), "--seed", "1"]


def measure(kind, n):
    """Run one what-if in this process and print its figures as JSON (the child's side)."""
    import contextlib
    import io
    import resource
    import time

    from harness.cli import main as harness
    before_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            code = harness(["whatif", "--aircraft", "c172m", "--no-cache", "--processes", "2", *whatif_args(kind, n),
                            "--out", out])
        wall = time.perf_counter() - start
    print(json.dumps({"code": code, "wall_s": wall, "before_kb": before_kb,
                      "parent_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
                      "worker_kb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--small", type=int, default=2000, help="cases of the smaller what-if (a multiple of 100)")
    parser.add_argument("--large", type=int, default=10000, help="cases of the larger what-if (a multiple of 100)")
    parser.add_argument("--kinds", default="grid,sampled", help="grid, sampled or both")
    parser.add_argument("--record", action="store_true",
                        help="append the bytes per case to the benchmarks' history (bench/history.csv)")
    parser.add_argument("--child", nargs=2, metavar=("KIND", "N"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        measure(args.child[0], int(args.child[1]))
        return 0
    figures = []

    def say(line):
        print(line, flush=True)

    for kind in args.kinds.split(","):
        got = {}
        for n in (args.small, args.large):
            proc = subprocess.run([sys.executable, __file__, "--child", kind, str(n)], capture_output=True, text=True)
            if proc.returncode != 0:
                print(f"{kind} {n}: failed\n{proc.stderr[-2000:]}")
                return 1
            got[n] = json.loads(proc.stdout.strip().splitlines()[-1])
            g = got[n]
            say(f"{kind:8s} {n:6d} cases  exit {g['code']}  {g['wall_s']:7.1f} s "
                f"({1e3 * g['wall_s'] / n:.1f} ms a case)  "
                  f"parent peak {g['parent_kb'] / 1024:7.1f} MB (before the what-if {g['before_kb'] / 1024:.1f} MB)  "
                  f"largest worker {g['worker_kb'] / 1024:6.1f} MB")
        small, large = got[args.small], got[args.large]
        per_case = 1024 * (large["parent_kb"] - small["parent_kb"]) / (args.large - args.small)
        say(f"{kind:8s} parent: {per_case / 1024:.2f} kB more per case from {args.small} to {args.large} cases "
            "(at most 5 kB)")
        what = "grid" if kind == "grid" else "Latin hypercube sample"
        figures += [(f"parent memory per case, {what}, {args.small} to {args.large} cases", f"{per_case / 1024:.2f}",
                     "kB", "<= 5 kB"),
                    (f"parent peak, {what} of {args.large} cases", f"{large['parent_kb'] / 1024:.1f}", "MB", ""),
                    (f"wall time per case, {what} of {args.large} cases", f"{1e3 * large['wall_s'] / args.large:.1f}",
                     "ms", "")]
    if args.record:
        record("bench_whatif_memory", figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
