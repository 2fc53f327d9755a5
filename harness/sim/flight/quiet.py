"""JSBSim's own console output (banner, step-size notes, a script's event notices), kept off the terminal.

JSBSim 1.3 routes its messages through a logger (``jsbsim.set_logger``); the package's default one
prints them to Python's ``sys.stdout``, whatever that is at the time (the terminal, or a test's
capture). What older code paths of the C++ still write to file descriptors 1 and 2 directly, and
what C's stdio buffer holds of it, is caught at the descriptor level as well. The harness's stdout
carries its summary and JSON, so: the banner and the loading notes go nowhere (``quiet_stdout``);
what a session prints while it loads and flies goes into its log file (``console_to``), which the run
hands back (``RunResult.jsbsim_log``) and ``harness run --out DIR`` keeps in ``DIR/jsbsim.log``.
"""
from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from pathlib import Path

import jsbsim

try:
    _LIBC: ctypes.CDLL | None = ctypes.CDLL(None)
except OSError:           # no C library of the process to open (not a POSIX system)
    _LIBC = None


class _FileLogger(jsbsim.FGLogger):
    """A JSBSim logger that appends each record to a file (``path`` None: drops it)."""

    def __init__(self, path: str | Path | None) -> None:
        super().__init__()
        self.path = path
        self.parts: list[str] = []

    def set_level(self, level: jsbsim.LogLevel) -> None:
        self.parts = []

    def file_location(self, filename: str, line: int) -> None:
        self.parts.append(f"\nIn file {filename}: line {line}\n")

    def message(self, message: str) -> None:
        self.parts.append(message)

    def format(self, format: jsbsim.LogFormat) -> None:   # the argument's name is JSBSim's
        pass                                               # colours and emphasis: not in a file

    def flush(self) -> None:
        if self.path is not None and self.parts:
            with open(self.path, "a", encoding="utf-8", errors="replace") as log:
                log.write("".join(self.parts))
        self.parts = []


def _flush_all() -> None:
    """Python's streams and C's (``fflush(NULL)``), so that nothing buffered crosses a redirection."""
    sys.stdout.flush()
    sys.stderr.flush()
    if _LIBC is not None:
        _LIBC.fflush(None)


@contextlib.contextmanager
def _redirected(fds: tuple[int, ...], path: str | Path, log: str | Path | None) -> Iterator[None]:
    """File descriptors ``fds`` appended to ``path`` inside, and JSBSim's logger writing to ``log``."""
    _flush_all()
    saved = [os.dup(fd) for fd in fds]
    previous = jsbsim.get_logger()
    try:
        with open(path, "ab") as sink:
            for fd in fds:
                os.dup2(sink.fileno(), fd)
        jsbsim.set_logger(_FileLogger(log))
        yield
    finally:
        jsbsim.set_logger(previous)
        _flush_all()
        for fd, copy in zip(fds, saved, strict=True):
            os.dup2(copy, fd)
            os.close(copy)


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """JSBSim's messages and file descriptor 1 to nowhere inside: the banner and loading notes are dropped."""
    with _redirected((1,), os.devnull, None):
        yield


@contextlib.contextmanager
def console_to(path: str | Path) -> Iterator[None]:
    """JSBSim's messages and file descriptors 1 and 2 appended to the file ``path`` inside."""
    with _redirected((1, 2), path, path):
        yield


def take_log(path: str | Path) -> str:
    """The text of the log ``path`` (empty if there is none), and the log emptied for what comes next."""
    path = Path(path)
    if not path.is_file():
        return ""
    text = path.read_bytes().decode(errors="replace")
    path.write_bytes(b"")
    return text
