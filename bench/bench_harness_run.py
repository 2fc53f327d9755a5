"""Wall time of one take-off through the harness over a bare JSBSim step loop of the same steps.

Both fly c172_roll on scripts/takeoff.xml at 120 Hz from a loaded model; the harness run
includes applying the case, the atmosphere iteration, recording every channel each step,
the conversion to SI and the event detection. Target: ratio <= 1.25.

Then the same take-off as a batch case (at most 1.3x the bare steps): cases through
``executor_for(...).map`` on one worker process, the per-case time taken between the first
and the last case's return to the parent, so that it holds everything a batch pays per case
(the case set-up, the run, the time history and events, and their way back through the pipe)
but not the one model load. The speed of this shared machine drifts by 20 % within a minute,
so each repeat sets the mean of 8 batch cases against the mean of 8 bare loops flown just
before, and the median ratio of the repeats is printed. Printed, not asserted: this machine
is shared and noisy; best of several repeats, interleaved. ``--record``: both ratios into the benchmarks'
history (``bench/history.py``).
"""
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from history import record
from yardstick import bare_loop

from harness.runner.batch import executor_for
from harness.sim.flight.session import Session

REPEATS = 7
BATCH = 9          # cases per batch repeat: 8 intervals between returns
BATCH_REPEATS = 5


def harness_run(session):
    start = time.perf_counter()
    result = session.run({})
    return time.perf_counter() - start, result.n_steps


def main(argv=()):
    session = Session("c172_roll")
    _, n_steps = harness_run(session)
    bare, through = [], []
    for _ in range(REPEATS):
        bare.append(bare_loop(n_steps))
        through.append(harness_run(session)[0])
    b, h = min(bare), min(through)
    print(f"steps per take-off        {n_steps}")
    print(f"bare JSBSim step loop     {b * 1e3:8.1f} ms  ({b / n_steps * 1e6:.1f} us/step)")
    print(f"harness Session.run       {h * 1e3:8.1f} ms  ({h / n_steps * 1e6:.1f} us/step)")
    print(f"ratio harness / bare      {h / b:8.3f}   (target <= 1.25)")
    ratios, cases = [], []
    for _ in range(BATCH_REPEATS):
        bare_mean = sum(bare_loop(n_steps) for _ in range(BATCH - 1)) / (BATCH - 1)
        cases.append(batch_case_s())
        ratios.append(cases[-1] / bare_mean)
    ratios.sort()
    print(f"batch case, 1 worker      {sorted(cases)[len(cases) // 2] * 1e3:8.1f} ms  (median of {BATCH_REPEATS})")
    print(f"ratio batch case / bare   {ratios[len(ratios) // 2]:8.3f}   (target <= 1.3; "
          f"repeats {ratios[0]:.3f}..{ratios[-1]:.3f})")
    if "--record" in argv:
        record("bench_harness_run", [
            ("Session.run over a bare step loop of the same steps", f"{h / b:.3f}", "", "<= 1.25"),
            (f"batch case through the executor over a bare loop, median of {BATCH_REPEATS} "
             f"(repeats {ratios[0]:.2f}-{ratios[-1]:.2f})", f"{ratios[len(ratios) // 2]:.3f}", "", "<= 1.3")])


def batch_case_s():
    done = []
    executor = executor_for("c172_roll", BATCH, processes=1)
    executor.map([({}, False)] * BATCH, progress=lambda n=1: done.append(time.perf_counter()))
    return (done[-1] - done[0]) / (len(done) - 1)


if __name__ == "__main__":
    main(sys.argv[1:])
