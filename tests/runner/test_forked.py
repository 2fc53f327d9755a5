"""Jobs on what the parent holds, in forked children (``harness.runner.forked``): each job's result in order,
from a child where more than one process is allowed, from the parent otherwise; a job's error raised in the
parent; a child that dies, or a pool that cannot be made, costs only time, its job run in the parent; a child
ignores Ctrl-C."""
import os
import signal

import pytest

from harness.runner.forked import Forked

PARENT = os.getpid()


def _pid_and(value):
    return lambda: (os.getpid(), value)


def test_the_results_come_in_order_from_children():
    got = Forked([_pid_and(i) for i in range(5)], processes=2).results()
    assert [v for _, v in got] == list(range(5))
    assert all(pid != PARENT for pid, _ in got) and len({pid for pid, _ in got}) <= 2


@pytest.mark.parametrize("processes, jobs", [(1, 3), (0, 3), (4, 1)])
def test_one_process_or_one_job_runs_in_the_parent(processes, jobs):
    got = Forked([_pid_and(i) for i in range(jobs)], processes=processes).results()
    assert got == [(PARENT, i) for i in range(jobs)]


def test_a_jobs_error_is_raised_in_the_parent():
    def bad():
        raise ValueError("oat_c: no such temperature")
    with pytest.raises(ValueError, match="oat_c: no such temperature"):
        Forked([_pid_and(0), bad], processes=2).results()


def test_a_child_that_dies_costs_its_job_nothing_but_time():
    def dies_in_a_child():
        if os.getpid() != PARENT:
            os.kill(os.getpid(), signal.SIGKILL)
        return (os.getpid(), "drawn")
    got = Forked([dies_in_a_child, dies_in_a_child], processes=2).results()
    assert got == [(PARENT, "drawn"), (PARENT, "drawn")]


def test_a_pool_that_cannot_be_made_runs_the_jobs_in_the_parent(monkeypatch):
    from harness.runner import forked

    def no_semaphores(*args, **kwargs):
        raise OSError(38, "Function not implemented")       # sem_open without /dev/shm
    monkeypatch.setattr(forked, "ProcessPoolExecutor", no_semaphores)
    assert Forked([_pid_and(0), _pid_and(1)], processes=2).results() == [(PARENT, 0), (PARENT, 1)]


def test_a_child_ignores_ctrl_c_and_the_parent_keeps_nothing_of_its_jobs():
    # Ctrl-C reaches the whole process group: a child goes on (the parent says what was interrupted); the jobs,
    # and what they hold (a what-if's frame), are not kept in the parent once the children are forked
    from harness.runner import forked

    def interrupted():
        os.kill(os.getpid(), signal.SIGINT)
        return os.getpid()
    drawing = Forked([interrupted, interrupted], processes=2)
    assert forked._JOBS == []
    assert all(pid != PARENT for pid in drawing.results())
