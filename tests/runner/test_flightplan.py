"""One pool for a whole job's flights (harness.runner.flightplan).

The plan's own rules are tested with stand-in loads and case functions (no JSBSim): each
batch gets exactly what a batch of its own would have given, one pool serves them all, a
case it does not hold joins it, dependent flights queue as their outcome lands, failures stay
with their case, and a plan that cannot load leaves each batch to fly its own. The JSBSim
test checks that run_matrix under a plan gives the numbers it gives alone.
"""
import functools
import os
import time
from pathlib import Path

import pytest

from harness.reconcile.matrix import Case, run_matrix
from harness.runner import batch
from harness.runner.executor import LocalExecutor
from harness.runner.flightplan import FlightPlan, current_plan
from harness.runner.worker import Flight, Spec

A, B = Spec("a"), Spec("b")


class _Loads:
    """A stand-in for a worker's sessions: each spec "loads" by writing a line to a file."""

    def __init__(self, specs, log_path, fail=False):
        with open(log_path, "a") as f:
            f.write(f"load {os.getpid()}\n")
        if fail:
            raise ValueError("the stand-in model did not load")
        self.sessions = {spec: spec.aircraft for spec in specs}


def _loader(log, fail=False):
    return lambda specs: _Loads(specs, log, fail)


def _square(session, payload):
    """A stand-in case: which session flew it, and payload squared; it logs that it flew."""
    log, x = payload
    with open(log, "a") as f:
        f.write(f"fly {session} {x}\n")
    if x == 13:
        raise ValueError("thirteen: not a case")
    if x == 14:
        raise RuntimeError("fourteen: JSBSim refused it")
    if x == 666:
        os._exit(9)
    time.sleep(0.01)
    return session, x * x


def _flown(log):
    return [line.split()[1:] for line in Path(log).read_text().splitlines() if line.startswith("fly")]


def _loads(log):
    return [line for line in Path(log).read_text().splitlines() if line.startswith("load")]


def _no_fallback():
    raise AssertionError("the plan should have served every case")


def test_the_plan_is_the_blocks_own_an_inner_one_gives_it_back_and_a_new_thread_has_none():
    # a plan with no flights starts no pool; what current_plan answers is the with-block's (a context variable)
    import threading
    seen = []
    with FlightPlan([]) as outer:
        with FlightPlan([]) as inner:
            assert current_plan() is inner
        assert current_plan() is outer
        thread = threading.Thread(target=lambda: seen.append(current_plan()))
        thread.start()
        thread.join()
    assert current_plan() is None and seen == [None]


def test_each_batch_gets_what_its_own_batch_would_from_one_pool(tmp_path):
    log = str(tmp_path / "log")
    a_payloads = [(log, x) for x in range(6)]
    b_payloads = [(log, x) for x in range(10, 13)]
    flights = [Flight(A, _square, p) for p in a_payloads] + [Flight(B, _square, p) for p in b_payloads]
    with FlightPlan(flights, processes=2, load=_loader(log)) as plan:
        assert current_plan() is plan
        got_a = plan.executor(A, _square, "stand-in", _no_fallback).map(a_payloads)
        got_b = plan.executor(B, _square, "stand-in", _no_fallback).map(b_payloads)
    assert current_plan() is None
    # the same values, in the caller's order, each from the spec asked for
    assert [(o.index, o.value) for o in got_a] == [(i, ("a", x * x)) for i, (_, x) in enumerate(a_payloads)]
    assert [(o.index, o.value) for o in got_b] == [(i, ("b", x * x)) for i, (_, x) in enumerate(b_payloads)]
    # one pool: two workers, each loaded once with both specs; every case flown once
    assert len(_loads(log)) == 2
    assert sorted(_flown(log)) == sorted([["a", str(x)] for x in range(6)] + [["b", str(x)] for x in range(10, 13)])


def test_a_case_the_plan_does_not_hold_joins_it_while_it_is_open(tmp_path):
    log = str(tmp_path / "log")
    with FlightPlan([Flight(A, _square, (log, 1))], processes=1, load=_loader(log)) as plan:
        got = plan.executor(A, _square, "stand-in", _no_fallback).map([(log, 1), (log, 7)])
    assert [o.value for o in got] == [("a", 1), ("a", 49)]
    assert len(_loads(log)) == 1          # flown by the plan's worker, not by a batch of its own


def test_a_flight_that_needs_another_outcome_queues_when_it_lands(tmp_path):
    log = str(tmp_path / "log")

    def then(outcome):           # the class aircraft's way: its take-offs on the mass its description gives
        _, value = outcome.value
        return [Flight(B, _square, (log, value + 1))]
    # B's spec is in the plan (its description, say), so its workers hold it
    with FlightPlan([Flight(A, _square, (log, 3), then=then), Flight(B, _square, (log, 0))], processes=1,
                    load=_loader(log)) as plan:
        plan.executor(B, _square, "stand-in", _no_fallback).map([(log, 0)])
        first = plan.executor(A, _square, "stand-in", _no_fallback).map([(log, 3)])
        assert first[0].value == ("a", 9)
        deadline = time.monotonic() + 20.0
        while ["b", "10"] not in _flown(log) and time.monotonic() < deadline:
            time.sleep(0.05)     # flown before anyone asks for it
        assert ["b", "10"] in _flown(log)
        second = plan.executor(B, _square, "stand-in", _no_fallback).map([(log, 10)])
    assert second[0].value == ("b", 100)
    assert _flown(log).count(["b", "10"]) == 1


def test_a_case_that_fails_in_the_plan_fails_alone_as_in_its_own_batch(tmp_path):
    log = str(tmp_path / "log")
    payloads = [(log, x) for x in (1, 13, 2, 666, 3, 14)]
    with FlightPlan([Flight(A, _square, p) for p in payloads], processes=2, load=_loader(log),
                    case_timeout_s=30.0) as plan:
        got = plan.executor(A, _square, "stand-in", _no_fallback).map(payloads)
    alone = LocalExecutor(_loader(log), ((A,),), functools.partial(_fly_on, A), "stand-in", processes=2,
                          case_timeout_s=30.0).map(payloads)
    assert [o.ok for o in got] == [True, False, True, False, True, False] == [o.ok for o in alone]
    assert got[5].error == alone[5].error == "fourteen: JSBSim refused it" and got[5].kind == alone[5].kind == "run"
    assert got[1].error == alone[1].error == "thirteen: not a case" and got[1].kind == alone[1].kind == "input"
    # a worker's death reads as in a batch of its own, naming the batch's model, not the plan's pool
    assert got[3].kind == alone[3].kind == "worker" and got[3].error == alone[3].error
    assert "signal 9" in got[3].error or "exit code 9" in got[3].error
    assert [o.value for o in got if o.ok] == [("a", 1), ("a", 4), ("a", 9)]


def _fly_on(spec, state, payload):
    """A batch of its own: ``_square`` on the session of ``spec``."""
    return _square(state.sessions[spec], payload)


def _own_batch(spec, log, used):
    """A fallback: a batch of its own on ``spec`` (its loads logged in ``log``), counted in ``used``."""
    def fallback():
        used.append(1)
        return LocalExecutor(_loader(log), ((spec,),), functools.partial(_fly_on, spec), "stand-in", processes=1)
    return fallback


def test_payloads_that_are_equal_but_not_the_same_are_different_flights(tmp_path):
    log = str(tmp_path / "log")
    payloads = [(log, 0.0), (log, -0.0), (log, 2), (log, 2.0)]
    with FlightPlan([Flight(A, _square, p) for p in payloads], processes=1, load=_loader(log)) as plan:
        got = plan.executor(A, _square, "stand-in", _no_fallback).map(payloads)
    assert [str(o.value[1]) for o in got] == ["0.0", "0.0", "4", "4.0"]
    assert [x for _, x in _flown(log)] == ["0.0", "-0.0", "2", "2.0"]


def _as_dict(session, payload):
    return {"session": session, "value": _square(session, payload)[1]}


def test_a_flight_asked_for_twice_flies_once_and_is_let_go_after_its_last_reader(tmp_path):
    log = str(tmp_path / "log")
    with FlightPlan([Flight(A, _as_dict, (log, 5)), Flight(A, _as_dict, (log, 5))], processes=1,
                    load=_loader(log)) as plan:
        first = plan.executor(A, _as_dict, "stand-in", _no_fallback).map([(log, 5)])
        assert plan._landed                 # one reader to come: kept
        first[0].value["value"] = -1        # what one reader does to its copy, the next does not see
        second = plan.executor(A, _as_dict, "stand-in", _no_fallback).map([(log, 5)])
        assert not plan._landed             # the last reader has it: let go
    assert second[0].value == {"session": "a", "value": 25}
    assert _flown(log) == [["a", "5"]]


def test_an_aircraft_the_plan_did_not_load_is_left_to_its_own_batch(tmp_path):
    log = str(tmp_path / "log")
    fell_back = []
    fallback = _own_batch(B, str(tmp_path / "own"), fell_back)
    with FlightPlan([Flight(A, _square, (log, 2))], processes=1, load=_loader(log)) as plan:
        got = plan.executor(B, _square, "stand-in", fallback).map([(log, 4)])
        plan.executor(A, _square, "stand-in", _no_fallback).map([(log, 2)])
    assert fell_back == [1] and got[0].value == ("b", 16)


def test_a_plan_whose_model_does_not_load_leaves_each_batch_to_fly_its_own(tmp_path):
    log = str(tmp_path / "log")
    fell_back = []
    fallback = _own_batch(A, str(tmp_path / "own"), fell_back)
    with FlightPlan([Flight(A, _square, (log, 2))], processes=1, load=_loader(log, fail=True)) as plan:
        assert "did not load" in plan.broken and not plan.serves(A)
        got = plan.executor(A, _square, "stand-in", fallback).map([(log, 2)])
    assert fell_back == [1] and got[0].value == ("a", 4)


def test_a_pool_that_breaks_mid_run_leaves_the_rest_to_each_batch(tmp_path):
    log = str(tmp_path / "log")

    def then(outcome):
        raise KeyError("a dependent flight that cannot be built")
    own = []
    fallback = _own_batch(A, str(tmp_path / "own"), own)
    payloads = [(log, x) for x in range(4)]
    with FlightPlan([Flight(A, _square, payloads[0], then=then)] + [Flight(A, _square, p) for p in payloads[1:]],
                    processes=1, load=_loader(log)) as plan:
        got = plan.executor(A, _square, "stand-in", fallback).map(payloads)
        assert "KeyError" in plan.broken
    assert [o.value for o in got] == [("a", x * x) for x in range(4)] and own == [1]


def test_leaving_the_plan_stops_its_workers_and_flies_nothing_more(tmp_path):
    log = str(tmp_path / "log")
    slow = [Flight(A, _square, (log, x)) for x in range(200)]
    with FlightPlan(slow, processes=2, load=_loader(log)) as plan:
        plan.executor(A, _square, "stand-in", _no_fallback).map([(log, 0)])
        pids = [int(line.split()[1]) for line in _loads(log)]
    time.sleep(0.2)
    assert len(_flown(log)) < 200             # the unread rest was not flown
    for pid in pids:
        assert not Path(f"/proc/{pid}").exists() or "Z" in Path(f"/proc/{pid}/stat").read_text().split()[2]


@pytest.mark.jsbsim
def test_run_matrix_under_a_plan_gives_the_numbers_it_gives_alone(monkeypatch):
    cases = [Case("c172_roll", "concrete", 0.0), Case("c172m", "grass", 10.0),
             Case("c172m", "concrete", 0.0, extra=(("mass_kg", -1.0),))]
    alone = run_matrix(cases, processes=2, reconcile="table")
    maps = []
    real_map = LocalExecutor.map
    monkeypatch.setattr(LocalExecutor, "map", lambda self, *a, **k: maps.append(self.what) or real_map(self, *a, **k))
    with FlightPlan(batch.flights("c172_roll", [cases[0].keys], True)
                    + batch.flights("c172m", [c.keys for c in cases[1:]], True), processes=2):
        planned = run_matrix(cases, processes=2, reconcile="table")
    assert maps == []                         # no batch of its own: all from the plan's pool
    assert [r.ok for r in planned] == [r.ok for r in alone] == [True, True, False]
    assert planned[2].error == alone[2].error and "mass_kg" in planned[2].error
    for p, a in zip(planned[:2], alone[:2], strict=True):
        for event in ("v_lof_crossing", "liftoff"):
            # Session.run: a reset run agrees with a fresh load to about 1e-8 relative
            assert p.run.events[event]["s_m"] == pytest.approx(a.run.events[event]["s_m"], rel=1e-7)
        assert p.table.s_m.to_numpy() == pytest.approx(a.table.s_m.to_numpy(), rel=1e-7)
