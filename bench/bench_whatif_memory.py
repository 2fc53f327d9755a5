"""Peak memory of a 10 000-case what-if, measured, not extrapolated (issue 8: under 1 GB).

Runs ``harness whatif`` in this process (so that this process is the command's parent) on a
c172m grid of mass x OAT x surface x wind, without the cache, and prints the parent's peak
resident memory, the largest worker's, the bytes per case they come to, and the wall time.
``--masses N`` scales the grid (100 masses: 10 000 cases, about 10 minutes on 2 cores).
Printed, not asserted: this machine is shared and noisy.
"""
import argparse
import contextlib
import io
import resource
import sys
import tempfile
import time

from harness.cli import main as harness

OATS_C = "-5:40:5"            # 10
SURFACES = "concrete,grass"   # 2
WINDS_MPS = "-2,0,2,4,6"      # 5


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--masses", type=int, default=100, help="masses on the grid (x 100 cases)")
    args = parser.parse_args(argv)
    masses = f"900:{900 + 2 * (args.masses - 1)}:2"
    n = args.masses * 100
    before_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):
            code = harness(["whatif", "--aircraft", "c172m", "--no-cache", "--grid", f"mass_kg={masses}",
                            "--grid", f"oat_c={OATS_C}", "--grid", f"surface={SURFACES}",
                            "--grid", f"headwind_mps={WINDS_MPS}", "--out", out])
        wall = time.perf_counter() - start
    parent_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    worker_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    print(f"cases                      {n}  (exit code {code})")
    print(f"wall time                  {wall:8.1f} s  ({1e3 * wall / n:.1f} ms per case)")
    print(f"parent peak RSS            {parent_kb / 1024:8.1f} MB  (before the grid {before_kb / 1024:.1f} MB; "
          f"{1024 * (parent_kb - before_kb) / n:.0f} bytes per case)")
    print(f"largest worker peak RSS    {worker_kb / 1024:8.1f} MB")
    print("goal: the parent under 1 GB for 10 000 cases")
    return 0


if __name__ == "__main__":
    sys.exit(main())
