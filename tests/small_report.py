"""The small report the suite builds once (``conftest.small_report``): ``tests/report/test_report.py`` reads it, and the
installed wheel's ``harness report`` reads its flights (``tests/test_install.py``).

Its matrix is the built-in case, grass with 10 kt, and a case that must fail; every other section is the default
report's. It is built with the worked example of a hand method of one's own registered (``anderson``).
"""
import importlib.util
from pathlib import Path

from harness.reconcile.matrix import Case

CASES = [Case("c172_roll", "concrete", 0.0), Case("c172_roll", "grass", 10.0),
         Case("c172_roll", "concrete", 0.0, extra=(("mass_kg", -1.0),))]
EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "anderson_takeoff.py"


def anderson():
    """The worked example (``examples/anderson_takeoff.py``), loaded as a user's file is."""
    spec = importlib.util.spec_from_file_location("anderson_example", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.anderson


def build(cache_folder, out):
    """The report on two workers into ``cache_folder`` (its flights and itself), written to ``out``."""
    import analytic
    import harness
    from harness.report.build import build_report
    from harness.report.render import write_report
    mine = "anderson" not in analytic.METHODS        # test_report.py registers it for its own tests too
    if mine:
        harness.register_method(anderson())
    try:
        rep = build_report(CASES, processes=2, use_cache=True, cache_folder=cache_folder)
        write_report(rep, out)
    finally:
        if mine:
            harness.unregister_method("anderson")
    return rep, out
