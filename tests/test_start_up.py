"""What a process imports before its first case flies: nothing it does not use.

scipy's import costs a process most of a second here. The hand methods load ``scipy.integrate`` where they
integrate (``analytic.methods``), a sample's distributions and spread load ``scipy.stats`` where they draw and
summarise (``harness.studies.sampling``, ``harness.studies.spread``), so a JSBSim worker, which only flies, and a
grid's what-if, which draws no sample, start without it. The figures' families, and matplotlib with them, are
imported when a figure is first asked for (``harness.presentation.figures``).
"""
import subprocess
import sys

import pytest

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


def test_the_figures_package_imports_matplotlib_when_a_figure_is_asked_for():
    # a report read whole from the cache draws nothing: its sections import the figures package, not matplotlib
    code = ("import sys\nimport harness.report.build, harness.report.render, harness.api\n"
            "from harness.presentation import figures\n"
            "print('matplotlib' in sys.modules)\nfigures.ground_roll_bars\nprint('matplotlib' in sys.modules)")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert got.returncode == 0 and got.stdout.split() == ["False", "True"], got.stderr


def test_every_name_of_the_figures_package_is_its_familys():
    import importlib

    from harness.presentation import figures
    assert sorted(figures.__all__) == sorted(figures._MODULE_OF) == sorted(dir(figures))
    for name in figures.__all__:
        assert getattr(figures, name) is getattr(importlib.import_module(figures._MODULE_OF[name]), name), name
    with pytest.raises(AttributeError, match="no attribute 'no_such_figure'"):
        figures.no_such_figure  # noqa: B018


def test_a_sample_loads_scipy_stats_where_it_draws():
    # the same modules, and a Latin hypercube drawn: now scipy.stats is there (the check above can fail)
    code = ("import sys\nfrom harness.studies.sampling import draw, parse_dist\n"
            "draw({'oat_c': parse_dist('oat_c', 'normal(15,5)')}, 4, seed=1)\n"
            "print('scipy.stats' in sys.modules)")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert got.returncode == 0 and got.stdout.strip() == "True", got.stderr
