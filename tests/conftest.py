import pytest


@pytest.fixture(scope="session")
def base_run():
    """The built-in case on c172_roll at 120 Hz, flown once for the tests that only read it."""
    from harness.sim.flight.session import Session
    session = Session("c172_roll")
    yield session.run({})
    session.close()


@pytest.fixture(autouse=True, scope="session")
def _private_cache(tmp_path_factory):
    """The cache of the tests lives in a temporary folder, never in the user's: one folder for the whole run, which
    both xdist workers share (their base folders are siblings), so that a flight one test file flies is read by
    another instead of flown again (entries are written atomically, whoever writes first). A test that counts
    what it flies, or needs a flight flown, gives a cache folder of its own."""
    import os
    base = tmp_path_factory.getbasetemp()
    shared = (base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base) / "shared-cache"
    shared.mkdir(exist_ok=True)
    os.environ["TAKEOFF_HARNESS_CACHE"] = str(shared)
    yield


#: test files that read the same flights: one xdist group, so that one worker flies them once for both
#: (``make test`` runs ``--dist loadgroup``; every other file is a group of its own, as ``--dist loadfile``)
SHARED_FLIGHTS = {"test_c172m_sheets.py": "sheets", "test_validate.py": "sheets",
                  "test_report.py": "report", "test_report_page.py": "report", "test_install.py": "report",
                  "test_nightly.py": "nightly", "test_workflow.py": "nightly"}


def pytest_collection_modifyitems(items):
    for item in items:
        item.add_marker(pytest.mark.xdist_group(SHARED_FLIGHTS.get(item.path.name, item.path.name)))


@pytest.fixture(scope="session")
def sheet_flights(tmp_path_factory):
    """c172m's and c172p's whole manual sheets (``harness.reconcile.sheets``), flown once into a cache that
    the tests which fly the same cells read (the report's sheet section flies them too).

    Returns (the section, the cache folder: its flights under ``flights/``, as ``harness report`` keeps them).
    """
    from harness.reconcile import sheets
    from harness.runner.flightcache import FlightCache
    from harness.runner.flightplan import FlightPlan
    folder = tmp_path_factory.mktemp("sheet-flights")
    aircraft = ("c172m", "c172p")
    with FlightPlan(sheets.flights(aircraft=aircraft), processes=2, flight_cache=FlightCache(folder / "flights")):
        section = sheets.build(aircraft=aircraft)
    return section, folder


@pytest.fixture(scope="session")
def ci_nightly(tmp_path_factory):
    """The committed suite on the committed baseline, flown once, as the CI recipes run it: the one
    ``harness nightly`` line of ``.github/workflows/nightly.yml`` (``tests/ci_recipes.py``; the GitLab
    block of ``docs/ci.md`` must give the same line), run in an empty folder that stands for the job's
    checkout, so that its relative paths (history, JUnit file, page) land there. ``tests/regression/test_nightly.py``
    checks what it finds, ``tests/regression/test_workflow.py`` that the recipes' paths are the files it wrote.

    Returns (the workspace, the arguments as run, the ``CompletedProcess``).
    """
    import ci_recipes
    import clirun
    workspace = tmp_path_factory.mktemp("ci-workspace")
    args = ci_recipes.nightly_commands(workspace)["github"]
    return workspace, args, clirun.run(args, cwd=workspace, timeout=900)


@pytest.fixture(scope="session")
def report_cache(tmp_path_factory):
    """The cache the small report keeps its flights and itself in (``small_report``)."""
    return tmp_path_factory.mktemp("report-cache")


@pytest.fixture(scope="session")
def small_report(tmp_path_factory, report_cache):
    """The small report (``tests/small_report.py``), built once on two workers into ``report_cache``: (the report,
    the folder it was written to)."""
    import small_report as small
    return small.build(report_cache, tmp_path_factory.mktemp("report"))



@pytest.fixture(scope="module")
def own_method():
    """The reports of a module that asks for it are built with a hand method of one's own beside the document's
    (the small report is, ``tests/small_report.py``): each test holds it to what it holds the document's to, and
    the report does not fly or build again for it."""
    import small_report

    import harness
    harness.register_method(small_report.anderson())
    yield
    harness.unregister_method("anderson")


@pytest.fixture(scope="module")
def built(small_report, own_method):
    """The small report (``small_report`` above): (the report, the folder it was written to)."""
    return small_report


@pytest.fixture(scope="module")
def kept_flights_report(tmp_path_factory, report_cache, small_report):
    """The small report built again from its kept flights alone: the flights ``small_report`` kept, copied into a
    cache of their own that holds no report, so that every table, case and figure is computed again from them.

    Returns (the report, the folder it was written to).
    """
    import shutil

    from small_report import CASES

    from harness.report.build import build_report
    from harness.report.render import write_report
    folder = tmp_path_factory.mktemp("kept-flights-cache")
    shutil.copytree(report_cache / "flights", folder / "flights")
    rep = build_report(CASES, processes=1, use_cache=True, cache_folder=folder)
    out = tmp_path_factory.mktemp("kept-flights-report")
    write_report(rep, out)
    return rep, out


#: every how-many-th of the small report's flights ``one_worker`` flies again: a fifth of them, each after another
#: predecessor than on two workers, every aircraft and section among them (``test_report.py`` checks that)
ONE_WORKER_STRIDE = 5


@pytest.fixture(scope="module")
def one_worker(tmp_path_factory, small_report):
    """A fifth of the small report's flights (every ``ONE_WORKER_STRIDE``-th, in the order its sections read them)
    flown again on one worker, none read from a cache, and kept in a cache of their own.

    All of them again on one worker took a sixth of the suite's time; a flight is flown on a freshly loaded FDM
    whichever case it follows (``tests/sim/test_bit_identical.py``), so a fifth, each after a predecessor it did
    not follow on two workers, shows the same as all of them would.

    Returns (the flights flown, those queued included, the one worker's flight plan, the folder of its cache).
    """
    from collections import deque

    from small_report import CASES

    from harness.report import aircraft_classes
    from harness.report.build import flights as report_flights
    from harness.runner.flightcache import FlightCache
    from harness.runner.flightplan import FlightPlan
    folder = tmp_path_factory.mktemp("one-worker-cache")
    planned = report_flights(CASES, True, aircraft_classes.CLASS_AIRCRAFT, None)[::ONE_WORKER_STRIDE]
    with FlightPlan(planned, processes=1, flight_cache=FlightCache(folder / "flights")) as plan:
        # read as the report's sections read them: each flight, and those its outcome queues (a class aircraft's
        # take-off at the mass its description gives)
        todo, fetched = deque(planned), []
        while todo:
            flight = todo.popleft()
            [outcome] = plan.fetch(flight.spec, flight.case_fn, [flight.payload])
            fetched.append(flight)
            if flight.then is not None:
                todo.extend(flight.then(outcome))
    return fetched, plan, folder
