"""The benches' yardstick, the bare take-off: c172_roll on ``scripts/takeoff.xml`` at 120 Hz, 6000 JSBSim steps
from the loaded script, nothing read or set. It is JSBSim's own cost of a take-off, with no harness code.

This machine's speed drifts by a third within minutes, so a bench measures the yardstick in the same run as what
it sets against it, next to it in time, and states its figures as ratios: the median of three rounds, each round a
measurement and the yardstick flown next to it.
"""
import statistics
import time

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


def median(values):
    return statistics.median(values)
