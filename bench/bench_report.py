"""Wall time of ``harness report`` in bare take-offs, and where it goes.

A bare take-off is the yardstick (``yardstick``: c172_roll on scripts/takeoff.xml, 6000 steps at
120 Hz, no harness code), measured in this same run just before the report and after it; the
report is ``harness report`` as ``make report`` runs it (the default matrix and every section, the
files written), in this process, on the cores given, first on a fresh cache and then again on the
same cache and an unchanged tree, in a fresh process as a user runs it (goal: within 1 s). Printed:
each run's wall time, the same in bare take-offs (the goals: the first <= 150, the second <= 30),
and each section's share of the first, timed by wrapping the section modules' entry points.

Also the floor its flights set: every run the report's workers fly (the matrix, the sections' cases,
the climbs) is recorded with its aircraft, case, settings and JSBSim steps, and after the report the
same runs are flown again bare (``bench/bare_runs.py``) on the same cores at once: the run's own
set-up (``Session.run`` with its step loop replaced by ``fdm.run()`` alone, the recorded number of
times, nothing read but the manual's leaning above 3000 ft), their CPU time summed and scaled by
the drift the unit take-off saw from the report to then. A step's cost depends on the aircraft and
the phase of the flight, and two JSBSim processes at once each step slower than one alone, so the
unit take-off's step cost on one core would put the floor elsewhere. The floor is that sum over
the processes: the report cannot be faster on these
cores without flying less. The workers' CPU over it is what the harness adds to each flight
(its step loop, the records, the time history and its way back to the parent); the report's wall
time over it also holds the parent's hand methods, tables and figures. The simpler floor, a bare take-off
a flight over the cores (goal: the first report within 2 times it), is printed beside it. And the CPU time of the
parent and of the workers: the report flies all its sections in one flight plan
(``harness.runner.flightplan``) while the parent reconciles and draws, so its wall time is
bounded below by their sum over the cores. Each section's time is then mostly its wait for its
flights. Printed, not asserted: this machine is shared and noisy.
"""
import contextlib
import io
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import numpy as np
from bare_runs import bare_cpu_s, recording
from history import record
from yardstick import BARE_STEPS, bare_loop

from harness.cli import main as harness
from harness.report import (
    aircraft_classes,
    all_cases,
    builtin_figures,
    density_altitude,
    document_example,
    flight_manual,
)
from harness.report import build as report_build

PROCESSES = 2
#: the report's sections, timed by wrapping these entry points
SECTIONS = ((flight_manual, "add"), (density_altitude, "add"), (aircraft_classes, "add"),
            (all_cases, "add_analysis"), (document_example, "add_builtin_notes"), (builtin_figures, "figures_of"))


def _timed(module, name, spent):
    inner = getattr(module, name)

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            spent[f"{module.__name__.rsplit('.', 1)[1]}.{name}"] = time.perf_counter() - start
    setattr(module, name, wrapper)


def _cpu_s():
    """CPU time [s] of this process and of its children that have ended (the report's workers)."""
    me, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime, children.ru_utime + children.ru_stime


def measure(n_steps, say):
    """One measurement: the report on a fresh cache, again on the same cache, the floor; its ratios."""
    bare = min(bare_loop(n_steps) for _ in range(5))
    spent = {}
    for module, name in SECTIONS:
        _timed(module, name, spent)
    cache_folder = tempfile.mkdtemp(prefix="bench_report_cache_")
    os.environ["TAKEOFF_HARNESS_CACHE"] = cache_folder     # a fresh cache: the first report flies everything
    out = tempfile.mkdtemp(prefix="bench_report_out_")
    built = []
    real_build = report_build.build_report

    def build_report(**options):
        built.append(real_build(**options))
        return built[-1]
    report_build.build_report = build_report      # as harness.write_report calls it
    try:
        start = time.perf_counter()
        cpu0 = _cpu_s()
        with recording() as records, contextlib.redirect_stdout(io.StringIO()):
            code = harness(["report", "--out", out, "--processes", str(PROCESSES)])
        wall = time.perf_counter() - start
        parent_cpu, workers_cpu = (now - before for now, before in zip(_cpu_s(), cpu0, strict=True))
        # the same command again on the same cache and an unchanged tree, in a fresh process as a user runs it
        start = time.perf_counter()
        second = subprocess.run([sys.executable, "-c", "import sys\nfrom harness.cli import main\n"
                                 "sys.exit(main(sys.argv[1:]))", "report", "--out", out, "--processes",
                                 str(PROCESSES)], capture_output=True, text=True)
        wall_again = time.perf_counter() - start
        code_again = second.returncode
    finally:
        report_build.build_report = real_build
        shutil.rmtree(cache_folder, ignore_errors=True)
        shutil.rmtree(out, ignore_errors=True)
    [rep] = built
    again_flights = next((line.split("flights: ", 1)[1].rstrip(")") for line in second.stdout.splitlines()
                          if line.startswith("report: ") and "flights: " in line), second.stderr[-300:])
    # the machine's speed drifts: the bare take-off before and after the report, and their mean
    after = min(bare_loop(n_steps) for _ in range(5))
    say(f"bare take-off before {bare * 1e3:.1f} ms, after {after * 1e3:.1f} ms")
    bare = 0.5 * (bare + after)
    say(f"bare take-off (c172_roll, {n_steps} steps)  {bare * 1e3:8.1f} ms")
    say(f"harness report, {PROCESSES} processes          {wall:8.1f} s   (exit {code}; "
        f"{rep.provenance['cases']} matrix cases, {len(rep.failed)} failed; flights: {rep.provenance['flights']})")
    say(f"report in bare take-offs            {wall / bare:8.0f}     (<= 150 on a fresh cache)")
    say(f"harness report again, same cache    {wall_again:8.2f} s   (a fresh process; exit {code_again}; "
        f"flights: {again_flights})")
    say(f"the second in bare take-offs        {wall_again / bare:8.1f}     (<= 30)")
    n_all = sum(r["n_steps"] for r in records)
    say(f"its flights: {len(records)} runs, {n_all} JSBSim steps; at the unit take-off's step cost, over "
        f"{PROCESSES} processes {n_all * bare / n_steps / PROCESSES:.1f} s = {n_all / n_steps / PROCESSES:.0f} bare "
        "take-offs")
    # flown after the report: scaled by the unit take-off's drift from the report's mean to the bare flights'
    bare_all = bare_cpu_s(records, PROCESSES)
    then = 0.5 * (after + min(bare_loop(n_steps) for _ in range(5)))
    bare_all *= bare / then
    floor = bare_all / PROCESSES
    say(f"the same runs flown bare: {bare_all:.1f} s CPU ({bare_all / n_all * 1e6:.1f} us a step, the unit take-off "
        f"{bare / n_steps * 1e6:.1f}); over {PROCESSES} processes {floor:.1f} s = {floor / bare:.0f} bare take-offs "
        "(the floor)")
    say(f"report over its floor               {wall / floor:8.2f}     (<= 1.25)")
    # the floor in the unit take-off: a bare take-off a flight, over the cores
    unit_floor = len(records) * bare / PROCESSES
    say(f"its {len(records)} flights x the bare take-off / {PROCESSES} cores = {unit_floor:.1f} s; the report over "
        f"that {wall / unit_floor:8.2f}     (<= 2)")
    say(f"the workers' CPU over the bare runs' {workers_cpu / bare_all:8.2f}")
    say(f"CPU: the workers {workers_cpu:.1f} s, the parent {parent_cpu:.1f} s: on {PROCESSES} cores at least "
        f"{(workers_cpu + parent_cpu) / PROCESSES:.1f} s; the report took "
        f"{wall / ((workers_cpu + parent_cpu) / PROCESSES):.2f} times that")
    matrix = wall - sum(spent.values())
    say(f"  matrix and the rest               {matrix:8.1f} s")
    for name, seconds in spent.items():
        say(f"  {name:<32}  {seconds:8.1f} s")
    return {"ok": code == 0 and code_again == 0, "first": wall / bare, "second": wall_again / bare,
            "floor": wall / floor, "cpu_bound": (workers_cpu + parent_cpu) / PROCESSES / floor,
            "unit_floor": wall / unit_floor, "second_s": wall_again}


def main(argv=()):
    """``--repeat N``: N measurements, each in a fresh process as a user's ``harness report`` runs, and their
    medians (this machine's speed drifts by a third within a minute); ``--record``: append the medians to
    the benchmarks' history (``bench/history.py``)."""
    argv = list(argv)
    if "--child" in argv:
        got = measure(BARE_STEPS, print)
        print(json.dumps(got))
        return 0
    keep = "--record" in argv
    repeat = int(argv[argv.index("--repeat") + 1]) if "--repeat" in argv else 3

    def say(line):
        print(line, flush=True)

    got = []
    for k in range(repeat):
        say(f"-- measurement {k + 1} of {repeat}, in a fresh process")
        proc = subprocess.run([sys.executable, __file__, "--child"], capture_output=True, text=True)
        if proc.returncode != 0:
            print(proc.stderr[-3000:])
            return 1
        *printed, summary = proc.stdout.strip().splitlines()
        for line in printed:
            say(line)
        got.append(json.loads(summary))
    median = {key: float(np.median([g[key] for g in got]))
              for key in ("first", "second", "floor", "cpu_bound", "unit_floor", "second_s")}
    say(f"-- medians of {repeat}: the first report {median['first']:.0f} bare take-offs (<= 150), the "
        f"second {median['second']:.1f} (<= 30), the first over its floor {median['floor']:.2f} (<= 1.25); the "
        f"parent's and the workers' CPU over the cores alone is {median['cpu_bound']:.2f} floors")
    say(f"   the first over its flights x the bare take-off / cores {median['unit_floor']:.2f} (<= 2); the second "
        f"{median['second_s']:.2f} s (<= 1 s)")
    if keep and all(g["ok"] for g in got):
        record("bench_report", [
            (f"first report on a fresh cache, in bare take-offs (median of {repeat})", f"{median['first']:.0f}", "",
             "<= 150"),
            (f"second report on the same cache, in bare take-offs (median of {repeat})", f"{median['second']:.1f}",
             "", "<= 30"),
            (f"first report over its floor (median of {repeat})", f"{median['floor']:.2f}", "", "<= 1.25"),
            (f"the parent's and the workers' CPU over the {PROCESSES} cores, in floors (median of {repeat})",
             f"{median['cpu_bound']:.2f}", "", ""),
            (f"first report over its flights x the bare take-off / {PROCESSES} cores (median of {repeat})",
             f"{median['unit_floor']:.2f}", "", "<= 2"),
            (f"second report on the same cache, wall time (median of {repeat})", f"{median['second_s']:.2f}", "s",
             "<= 1 s")])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
