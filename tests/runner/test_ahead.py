"""``ImportsAhead``: modules imported on a thread of their own, from ``start`` on, joined by ``wait``.

Each test imports a module of its own, written to ``tmp_path``, that records the thread importing it.
"""
import importlib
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


def test_start_twice_imports_once(modules):
    name = modules("ahead_counted", "import builtins\nbuiltins.ahead_count = getattr(builtins, 'ahead_count', 0) + 1\n")
    ahead = ImportsAhead([name])
    ahead.start()
    ahead.start()
    ahead.wait()
    import builtins
    try:
        assert builtins.ahead_count == 1
    finally:
        del builtins.ahead_count


def test_an_import_that_fails_is_left_for_the_callers_own_import(modules):
    broken = modules("ahead_broken", "raise ImportError('ahead_broken: a dependency is missing')\n")
    after = modules("ahead_after")
    ahead = ImportsAhead([broken, after])
    ahead.start()
    ahead.wait()                       # no exception on the thread reaches the caller
    assert broken not in sys.modules and after not in sys.modules     # it stops at the first failure
    with pytest.raises(ImportError, match="a dependency is missing"):
        importlib.import_module(broken)
