"""Ctrl-C that Python swallowed still ends a job: the command line's SIGINT handler keeps it.

CPython drops an exception raised inside a weakref callback or a ``__del__`` ("Exception ignored in ...");
a SIGINT that lands in one during garbage collection raised its KeyboardInterrupt there and was lost (seen:
``harness report`` flew on for 60 s and exited 0 after Ctrl-C). The handler of ``harness.cli.main`` sets
``INTERRUPTED`` as well, and the parent's waits raise it again.
"""
import signal
import threading
import weakref

import pytest

from harness import cli
from harness.runner import executor


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_a_keyboard_interrupt_raised_in_a_weakref_callback_is_dropped_by_python():
    # the premise: what the handler's flag is for
    class Thing:
        pass

    def callback(_):
        raise KeyboardInterrupt

    thing = Thing()
    ref = weakref.ref(thing, callback)
    del thing                     # the callback raises; CPython prints "Exception ignored" and goes on
    assert ref() is None


def test_the_handler_keeps_the_interrupt_and_the_waits_raise_it_again():
    executor.INTERRUPTED.clear()
    with pytest.raises(KeyboardInterrupt):
        cli._on_sigint(signal.SIGINT, None)
    assert executor.INTERRUPTED.is_set()
    with pytest.raises(KeyboardInterrupt):
        executor.raise_if_interrupted()
    seen = []
    worker = threading.Thread(target=lambda: seen.append(executor.raise_if_interrupted()))
    worker.start()
    worker.join()
    assert seen == [None]         # only the main thread is interrupted: a plan's own thread goes on
    executor.INTERRUPTED.clear()
    executor.raise_if_interrupted()


def test_main_installs_the_handler_for_the_command_and_puts_the_previous_back(capsys):
    before = signal.getsignal(signal.SIGINT)
    seen = {}
    real = cli._command

    def command(args):
        seen["handler"] = signal.getsignal(signal.SIGINT)
        return real(args)

    cli._command = command
    try:
        assert cli.main(["keys"]) == 0
    finally:
        cli._command = real
    assert seen["handler"] is (cli._on_sigint if before is signal.default_int_handler else before)
    assert signal.getsignal(signal.SIGINT) is before


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_an_interrupt_dropped_in_a_weakref_callback_prints_no_traceback(capsys):
    """Python prints an exception raised in a weakref callback as "Exception ignored ... Traceback"; while a
    command runs, the interrupt its handler raised there is kept (INTERRUPTED) and not printed, and any other
    exception still is."""
    class Thing:
        pass

    def interrupted(_):
        raise cli.interrupt(signal.SIGINT)

    def broken(_):
        raise RuntimeError("not an interrupt")

    import sys
    previous = sys.unraisablehook
    sys.unraisablehook = cli._unraisable
    try:
        thing = Thing()
        ref = weakref.ref(thing, interrupted)
        del thing
        assert ref() is None and executor.INTERRUPTED.is_set()
        assert "Traceback" not in capsys.readouterr().err
        other = Thing()
        ref2 = weakref.ref(other, broken)
        del other
        assert ref2() is None and "not an interrupt" in capsys.readouterr().err
    finally:
        sys.unraisablehook = previous
        executor.INTERRUPTED.clear()
