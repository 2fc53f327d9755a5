"""What a process imports before its first case flies: nothing it does not use.

scipy's import costs a process most of a second here. The hand methods load ``scipy.integrate`` where they
integrate (``analytic.methods``), a sample's distributions and spread load ``scipy.stats`` where they draw and
summarise (``harness.studies.sampling``, ``harness.studies.spread``), so a JSBSim worker, which only flies, and a
grid's what-if, which draws no sample, start without it.
"""
import subprocess
import sys

from harness.sim.model.aircraft import REPO_ROOT


def _scipy_modules_after(*modules):
    code = ("import sys\n" + "".join(f"import {m}\n" for m in modules)
            + "print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert got.returncode == 0, got.stderr
    return got.stdout.strip()


def test_a_worker_and_a_grids_whatif_start_without_scipy():
    assert _scipy_modules_after("harness.runner.worker", "harness.studies.whatif", "harness.commands.whatif",
                                "harness.report.whatif", "analytic") == "[]"


def test_a_sample_loads_scipy_stats_where_it_draws():
    # the same modules, and a Latin hypercube drawn: now scipy.stats is there (the check above can fail)
    code = ("import sys\nfrom harness.studies.sampling import draw, parse_dist\n"
            "draw({'oat_c': parse_dist('oat_c', 'normal(15,5)')}, 4, seed=1)\n"
            "print('scipy.stats' in sys.modules)")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert got.returncode == 0 and got.stdout.strip() == "True", got.stderr
