"""``harness`` commands run inside the test's own process, as a user's shell would see them.

A new Python process costs about 1.5 s of CPU before the first line of a command runs (numpy,
pandas, matplotlib and jsbsim imported again); the suite runs some sixty commands, most of them to
read one error line. ``run`` calls ``harness.cli.main`` here instead and gives back what
``subprocess.run(..., capture_output=True, text=True)`` gives: the exit code and everything written
to the standard streams, at the file descriptors too, so that JSBSim's own console output (written by
C++, not through ``sys.stdout``) still shows where a test looks for it. The working directory and
the environment are the command's own and restored afterwards.

What needs a process of its own stays one: a command interrupted or killed by a signal, and the
entry point as installed (``tests/test_install.py``, ``tests/runner/test_robust_batches.py``).
"""
import contextlib
import io
import os
import subprocess
import sys
import tempfile


@contextlib.contextmanager
def _fd_captured(fd):
    """Everything written to file descriptor ``fd`` inside goes to a temporary file; yields a reader of it."""
    with tempfile.TemporaryFile() as sink:
        saved = os.dup(fd)
        os.dup2(sink.fileno(), fd)
        got = []
        try:
            yield got
        finally:
            os.dup2(saved, fd)
            os.close(saved)
            sink.seek(0)
            got.append(sink.read().decode(errors="replace"))


def run(args, *, cwd=None, env=None, timeout=None):
    """Run ``harness ARGS`` in this process; returns a ``subprocess.CompletedProcess`` (text).

    ``env`` replaces the environment for the command, as ``subprocess.run``'s does; ``timeout`` is
    accepted for the callers' sake and not enforced (a command here cannot be stopped from outside).
    """
    from harness.cli import main

    args = [str(a) for a in args]
    saved_cwd, saved_env = os.getcwd(), dict(os.environ)
    out, err = io.StringIO(), io.StringIO()
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        if cwd is not None:
            os.chdir(cwd)
        if env is not None:
            os.environ.clear()
            os.environ.update(env)
        with _fd_captured(1) as c_out, _fd_captured(2) as c_err, \
                contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(args)
            except SystemExit as exc:            # argparse's usage errors, --help
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        os.chdir(saved_cwd)
        os.environ.clear()
        os.environ.update(saved_env)
    return subprocess.CompletedProcess(["harness", *args], 0 if code is None else code,
                                       out.getvalue() + c_out[0], err.getvalue() + c_err[0])
