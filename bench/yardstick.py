"""The benches' yardstick, the bare take-off: c172_roll on ``scripts/takeoff.xml`` at 120 Hz, 6000 JSBSim steps
from the loaded script, nothing read or set. It is JSBSim's own cost of a take-off, with no harness code.

This machine's speed drifts by a third within minutes, so a bench measures the yardstick in the same run as what
it sets against it, next to it in time, and states its figures as ratios: the median of three rounds, each round a
measurement and the yardstick flown next to it. The yardstick is flown in a fresh process (``fresh_bare_takeoff_s``):
in a process that has run a what-if or a report, the same loop was measured at up to twice its time (its model
then lies scattered through a worn heap), while the commands themselves ran at their usual speed.

    python bench/yardstick.py      # prints the bare take-off's median of three [s], flown in this fresh process
"""
import statistics
import subprocess
import sys
import time
from pathlib import Path

import jsbsim

from harness.sim.flight.quiet import quiet_stdout
from harness.sim.model.aircraft import JSBSIM_ROOT, script_path

#: the steps of a bare take-off: 50 s at 120 Hz, the whole of scripts/takeoff.xml
BARE_STEPS = 6000
#: rounds of a bench's measurement; its figures are their medians
ROUNDS = 3


def bare_loop(n_steps=BARE_STEPS):
    """Wall time [s] of ``n_steps`` of ``fdm.run()`` on c172_roll's loaded take-off script (the load not counted)."""
    with quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(JSBSIM_ROOT))
        fdm.set_debug_level(0)
        fdm.load_script(str(script_path()))
        fdm.run_ic()
    start = time.perf_counter()
    for _ in range(n_steps):
        fdm.run()
    return time.perf_counter() - start


def bare_takeoff_s(repeats=ROUNDS):
    """The bare take-off's wall time [s]: the median of ``repeats`` flown now."""
    return statistics.median(bare_loop() for _ in range(repeats))


def fresh_bare_takeoff_s(repeats=ROUNDS):
    """``bare_takeoff_s`` flown in a fresh process [s]."""
    got = subprocess.run([sys.executable, str(Path(__file__).resolve()), str(repeats)], capture_output=True,
                         text=True, check=True)
    return float(got.stdout.strip().splitlines()[-1])


def median(values):
    return statistics.median(values)


if __name__ == "__main__":
    print(repr(bare_takeoff_s(int(sys.argv[1]) if len(sys.argv) > 1 else ROUNDS)))
