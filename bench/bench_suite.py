"""The README's second command as a new user meets it: ``make test`` on a fresh clone.

Clones the checkout's HEAD into a temporary folder and times ``make test`` there (the install of
``.venv``, Chromium where it is missing, the whole suite on every core), and a bare take-off of
c172_roll (its default take-off, a bare JSBSim step loop) before and after it, so that the time is
also printed in bare take-offs measured in the same run: this machine's speed drifts by a third
within minutes. Prints the 15 slowest tests as pytest gives them. Printed, not asserted.

    python bench/bench_suite.py [--keep] [--record]
"""
import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from history import record
from yardstick import bare_loop

from harness.sim.flight.session import Session

CHECKOUT = Path(__file__).resolve().parents[1]
GOAL_S = 360.0          # within 6 minutes of wall time, the install included


def bare_takeoff_s(n_steps):
    return min(bare_loop(n_steps) for _ in range(5))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", action="store_true", help="keep the clone and its make.log")
    parser.add_argument("--record", action="store_true",
                        help="append the wall time to the benchmarks' history (bench/history.csv)")
    args = parser.parse_args(argv)
    n_steps = Session("c172_roll").run({}).n_steps
    before = bare_takeoff_s(n_steps)
    had_chromium = shutil.which("chromium") is not None
    folder = Path(tempfile.mkdtemp(prefix="bench_suite_"))
    try:
        subprocess.run(["git", "clone", "-q", str(CHECKOUT), str(folder / "c")], check=True)
        start = time.perf_counter()
        made = subprocess.run(["make", "test"], cwd=folder / "c", capture_output=True, text=True)
        wall = time.perf_counter() - start
        log = made.stdout + made.stderr
        (folder / "make.log").write_text(log)
    finally:
        if not args.keep:
            shutil.rmtree(folder, ignore_errors=True)
    after = bare_takeoff_s(n_steps)
    bare = 0.5 * (before + after)
    summary = re.findall(r"^=* ?(\d+ (?:passed|failed).*? in [\d.]+s)", log, re.M)
    slowest = re.search(r"^=+ slowest 15 durations =+\n(.*?)^=+", log, re.M | re.S)
    pytest_s = re.search(r" in ([\d.]+)s", summary[-1]) if summary else None
    lines = [f"bare take-off (c172_roll, {n_steps} steps)  before {before * 1e3:.1f} ms, after {after * 1e3:.1f} ms",
             f"make test on a fresh clone      {wall:6.1f} s  (exit {made.returncode}; "
             f"{summary[-1] if summary else 'no pytest summary'})"]
    if pytest_s:
        lines.append(f"  of which pytest               {float(pytest_s.group(1)):6.1f} s, the set-up "
                     f"{wall - float(pytest_s.group(1)):.1f} s (.venv; Chromium "
                     f"{'was there' if had_chromium else 'installed by it'})")
    lines.append(f"in bare take-offs               {wall / bare:6.0f}     (within {GOAL_S:.0f} s, "
                 f"{GOAL_S / bare:.0f} bare take-offs at this speed)")
    if slowest:
        lines += ["the 15 slowest tests:", slowest.group(1).rstrip()]
    print("\n".join(lines))
    if args.record and made.returncode == 0:
        counts = f" ({summary[-1].rsplit(' in ', 1)[0]})" if summary else ""
        record("bench_suite", [
            (f"make test on a fresh clone{counts}", f"{wall:.1f}", "s", f"within {GOAL_S:.0f} s"),
            ("make test on a fresh clone, in bare take-offs", f"{wall / bare:.0f}", "", "")])
    if args.keep:
        print(f"kept: {folder}")
    return made.returncode


if __name__ == "__main__":
    sys.exit(main())
