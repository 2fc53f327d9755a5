"""``ImportsAhead``: modules imported on a thread of their own, from ``start`` on, joined by ``wait``.

Each test imports a module of its own, written to ``tmp_path``, that records the thread importing it.
"""
import importlib
import os
import sys
import threading

import pytest

from harness.runner.ahead import ImportsAhead


@pytest.fixture
def modules(tmp_path, monkeypatch):
    """``make(name, body)`` writes module ``name`` to a folder on ``sys.path``; the modules are forgotten after."""
    monkeypatch.syspath_prepend(str(tmp_path))
    made = []

    def make(name, body="import threading\nTHREAD = threading.current_thread().name\n"):
        (tmp_path / f"{name}.py").write_text(body)
        made.append(name)
        return name
    yield make
    for name in made:
        sys.modules.pop(name, None)


def test_the_modules_are_imported_on_a_thread_of_their_own(modules):
    names = [modules("ahead_one"), modules("ahead_two")]
    ahead = ImportsAhead(names)
    assert not any(n in sys.modules for n in names)        # nothing before start
    ahead.start()
    ahead.wait()
    assert [sys.modules[n].THREAD for n in names] == ["harness-imports-ahead"] * 2
    assert threading.current_thread().name != "harness-imports-ahead"


def test_wait_without_start_returns_and_imports_nothing(modules):
    name = modules("ahead_never")
    ImportsAhead([name]).wait()
    assert name not in sys.modules


def test_start_twice_starts_one_thread(modules, monkeypatch):
    started = []
    start = threading.Thread.start
    monkeypatch.setattr(threading.Thread, "start", lambda self: (started.append(self.name), start(self))[1])
    ahead = ImportsAhead([modules("ahead_twice")])
    ahead.start()
    ahead.start()
    ahead.wait()
    assert started == ["harness-imports-ahead"]


def test_a_fork_waits_for_the_imports_to_end(modules):
    # a child forked mid-import would hold a module lock no thread of it can release: the fork waits instead
    name = modules("ahead_slow", "import time\ntime.sleep(0.5)\nDONE = True\n")
    ahead = ImportsAhead([name])
    ahead.start()
    pid = os.fork()
    if pid == 0:                                            # the child: the module was whole when it was forked
        os._exit(0 if getattr(sys.modules.get(name), "DONE", False) else 1)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0
    ahead.wait()


def test_a_thread_that_cannot_start_imports_nothing_and_holds_up_no_fork(modules, monkeypatch):
    def refuse(self):
        raise RuntimeError("can't start new thread")
    monkeypatch.setattr(threading.Thread, "start", refuse)
    name = modules("ahead_refused")
    ahead = ImportsAhead([name])
    ahead.start()                                       # no exception: the imports come when they are used
    ahead.wait()
    assert name not in sys.modules
    pid = os.fork()                                     # would wait forever for a thread that never ran
    if pid == 0:
        os._exit(0)
    assert os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) == 0


def test_an_import_that_fails_is_left_for_the_callers_own_import(modules):
    broken = modules("ahead_broken", "raise ImportError('ahead_broken: a dependency is missing')\n")
    after = modules("ahead_after")
    ahead = ImportsAhead([broken, after])
    ahead.start()
    ahead.wait()                       # no exception on the thread reaches the caller
    assert broken not in sys.modules and after not in sys.modules     # it stops at the first failure
    with pytest.raises(ImportError, match="a dependency is missing"):
        importlib.import_module(broken)
