"""What the report's tests share: the small report and a hand method of one's own registered beside the
document's, and the same report flown again on one worker."""
from collections import deque

import pytest
import small_report

import harness
from harness.report import aircraft_classes
from harness.report.build import build_report
from harness.report.build import flights as report_flights
from harness.report.render import write_report
from harness.runner.flightcache import FlightCache
from harness.runner.flightplan import FlightPlan

CASES = small_report.CASES
_anderson = small_report.anderson


@pytest.fixture(scope="module")
def own_method():
    """The reports of a module that asks for it are built with a hand method of one's own beside the document's
    (the small report is, ``tests/small_report.py``): each test holds it to what it holds the document's to, and
    the report does not fly or build again for it."""
    harness.register_method(_anderson())
    yield
    harness.unregister_method("anderson")


@pytest.fixture(scope="module")
def built(small_report, own_method):
    """The small report (``conftest.small_report``): (the report, the folder it was written to)."""
    return small_report


@pytest.fixture(scope="module")
def one_worker(tmp_path_factory):
    """Every flight of the report flown again on one worker, none read from a cache, and kept in a cache of their
    own; then the report built from those kept flights alone (that cache holds no report) and written.

    The two tests that compare it with ``built`` share it, as one report answers both: one flown on one worker, and
    one computed again from nothing but kept flights. A report for each would build the whole report a third time.

    Returns (the one worker's flight plan, the report, the folder it was written to).
    """
    folder = tmp_path_factory.mktemp("one-worker-cache")
    planned = report_flights(CASES, True, aircraft_classes.CLASS_AIRCRAFT, None)      # build_report's defaults
    with FlightPlan(planned, processes=1, flight_cache=FlightCache(folder / "flights")) as plan:
        # read as the report's sections read them: each flight, and those its outcome queues (a class aircraft's
        # take-offs at the mass its description gives)
        todo = deque(planned)
        while todo:
            flight = todo.popleft()
            [outcome] = plan.fetch(flight.spec, flight.case_fn, [flight.payload])
            if flight.then is not None:
                todo.extend(flight.then(outcome))
    rep = build_report(CASES, processes=1, use_cache=True, cache_folder=folder)
    out = tmp_path_factory.mktemp("one-worker-report")
    write_report(rep, out)
    return plan, rep, out
