"""Sampled what-ifs at scale (issue 11): 10 000 Latin hypercube cases on local processes and on Dask.

Runs ``harness whatif --sample ...`` in this process on c172m (mass, friction, wind, OAT and the
pilot's rotation speed sampled), without the cache: first on 2 local worker processes, then on
a 2-worker local Dask cluster, and prints the cases per second of each, their ratio (goal:
Dask at least 0.9 of local) and the parent's peak resident memory (goal under 1 GB, the what-if
issue's bound). ``--samples N`` scales it. Printed, not asserted: this machine is shared and noisy.
"""
import argparse
import contextlib
import io
import resource
import sys
import tempfile
import time

from harness.cli import main as harness

SAMPLES = ["mass_kg=triangular(900,1000,1043)", "mu=uniform(0.015,0.03)", "headwind_mps=normal(2,1.5)",
           "oat_c=normal(15,8)", "v_lof_mps=normal(24.2,0.5)"]


def timed(n, executor):
    args = ["whatif", "--aircraft", "c172m", "--no-cache", "--samples", str(n), "--seed", "1",
            "--processes", "2", "--executor", executor]
    for s in SAMPLES:
        args += ["--sample", s]
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):
            code = harness(args + ["--out", out])
        return time.perf_counter() - start, code


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples", type=int, default=10_000)
    n = parser.parse_args(argv).samples
    t_local, code_local = timed(n, "local")
    t_dask, code_dask = timed(n, "dask")
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"samples                      {n}  (exit codes {code_local}, {code_dask})")
    print(f"local, 2 processes           {n / t_local:8.1f} cases/s  ({t_local:.0f} s)")
    print(f"Dask, 2-worker local cluster {n / t_dask:8.1f} cases/s  ({t_dask:.0f} s)")
    print(f"Dask / local                 {t_local / t_dask:8.3f}   (goal >= 0.9)")
    print(f"parent peak RSS              {peak_mb:8.1f} MB (goal < 1 GB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
