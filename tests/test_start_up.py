"""What a process imports before its first case flies: nothing it does not use.

scipy's import costs a process most of a second here, and matplotlib's is not free. The hand methods load
``scipy.integrate`` where they integrate (``analytic.methods``), a sample's distributions and spread load
``scipy.stats`` where they draw and summarise (``harness.studies.sampling``, ``harness.studies.spread``), so a
JSBSim worker, which only flies, and a grid's what-if, which draws no sample, start without it. The figures'
families, and matplotlib with them, are imported when a figure is first asked for
(``harness.presentation.figures``): a report read whole from the cache draws nothing.
"""
import subprocess
import sys

import pytest

from harness.sim.model.aircraft import REPO_ROOT

#: the child's lines: scipy's modules after the imports, whether matplotlib is there, the same after a figure is
#: asked for and a sample drawn
CHILD = """import sys
import harness.cli, harness.runner.worker, harness.studies.whatif, harness.commands.whatif, harness.report.whatif
import harness.report.build, harness.report.render, harness.api, analytic
print(sorted(m for m in sys.modules if m.split('.')[0] == 'scipy'))
print('matplotlib' in sys.modules)
from harness.presentation import figures
figures.ground_roll_bars
from harness.studies.sampling import draw, parse_dist
draw({'oat_c': parse_dist('oat_c', 'normal(15,5)')}, 4, seed=1)
print('matplotlib' in sys.modules, 'scipy.stats' in sys.modules)
"""


@pytest.fixture(scope="module")
def child_lines():
    got = subprocess.run([sys.executable, "-c", CHILD], capture_output=True, text=True, cwd=REPO_ROOT, timeout=120)
    assert got.returncode == 0, got.stderr
    return got.stdout.splitlines()


def test_a_worker_a_grids_whatif_and_a_kept_report_start_without_scipy_or_matplotlib(child_lines):
    assert child_lines[:2] == ["[]", "False"]


def test_a_figure_asked_for_and_a_sample_drawn_bring_them(child_lines):
    # the same process afterwards: the checks above could fail
    assert child_lines[2] == "True True"


def test_every_name_of_the_figures_package_is_its_familys():
    import importlib

    from harness.presentation import figures
    assert sorted(figures.__all__) == sorted(figures._MODULE_OF) == sorted(dir(figures))
    for name in figures.__all__:
        assert getattr(figures, name) is getattr(importlib.import_module(figures._MODULE_OF[name]), name), name
    with pytest.raises(AttributeError, match="no attribute 'no_such_figure'"):
        figures.no_such_figure  # noqa: B018
