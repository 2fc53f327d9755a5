"""Silence JSBSim's own console output (banner, step-size notes) at the file-descriptor level.

JSBSim writes to the C++ streams regardless of the debug level for some messages; the
harness's stdout carries its summary and JSON, so those are sent to /dev/null.
"""
import contextlib
import os
import sys
from collections.abc import Iterator


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
