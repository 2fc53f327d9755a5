"""The nightly's history: an SQLite database that appends a run with its results, keeps NaN as NULL, matches case
names literally, and is never corrupted by a writer killed before COMMIT or by two writers at once.

Sources: SQLite's transactions (a write killed before COMMIT leaves nothing; a busy database waits, it does not
interleave) and ``PRAGMA integrity_check``.
"""
import signal
import sqlite3
import subprocess
import sys

import numpy as np

from harness.io import history


def _run(i):
    return dict(time_utc=f"2026-01-0{i}T00:00:00+00:00", git_commit="c", versions={"jsbsim": "1"}, file_hashes={},
                suite="s.toml", suite_hash="h", exit_code=0, kind="nightly")


def test_history_appends_a_run_with_its_results(tmp_path):
    path = tmp_path / "h.sqlite"
    for i in (1, 2):
        history.record_run(path, _run(i), [("g", "case", "jsbsim_liftoff.s_m", 100.0 + i, 100.0, 0.2, "ok"),
                                           ("g", "case", "jsbsim_screen_50ft.s_m", np.nan, np.nan, 0.0, "ok")])
    assert len(history.runs(path)) == 2
    s = history.series(path, figure="jsbsim_liftoff.s_m")
    assert list(s.value) == [101.0, 102.0]
    assert history.series(path, figure="jsbsim_screen_50ft.s_m").value.isna().all()   # NaN stored as NULL


WRITER = """
import sqlite3, sys, time
from harness.io import history
conn = history._connect(sys.argv[1])
conn.execute("BEGIN IMMEDIATE")
conn.execute("INSERT INTO runs (time_utc, versions, file_hashes, suite, suite_hash, exit_code, kind) "
             "VALUES ('t', '{}', '{}', 's', 'h', 0, 'nightly')")
conn.executemany("INSERT INTO results (run_id, grp, case_id, figure, value, status) "
                 "VALUES (99, 'g', 'c', 'f', ?, 'ok')",
                 [(float(i),) for i in range(20000)])
print("inside", flush=True)
time.sleep(60)
"""


def test_a_write_killed_before_commit_leaves_the_history_as_it_was(tmp_path):
    path = tmp_path / "h.sqlite"
    history.record_run(path, _run(1), [("g", "c", "f", 1.0, 1.0, 0.0, "ok")])
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "inside"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    with sqlite3.connect(path) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 1
        assert conn.execute("SELECT COUNT(*) FROM results").fetchone()[0] == 1


CONCURRENT = """
import sys
from harness.io import history
for i in range(int(sys.argv[2])):
    history.record_run(sys.argv[1], dict(time_utc="t", versions={}, file_hashes={}, suite="s", suite_hash="h",
                                         exit_code=0, kind="nightly"),
                       [("g", "c", "f%d" % k, float(k), None or 0.0, 0.0, "ok") for k in range(200)])
"""


def test_two_writers_at_once_do_not_corrupt_it(tmp_path):
    path = tmp_path / "h.sqlite"
    procs = [subprocess.Popen([sys.executable, "-c", CONCURRENT, str(path), "25"]) for _ in range(2)]
    assert [p.wait(timeout=300) for p in procs] == [0, 0]
    with sqlite3.connect(path) as conn:
        assert conn.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        assert conn.execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 50
        assert conn.execute("SELECT COUNT(*) FROM results").fetchone()[0] == 50 * 200


def test_case_names_are_matched_literally_in_the_history(tmp_path):
    path = tmp_path / "h.sqlite"
    history.record_run(path, _run(1), [("g", "c172m, x [1]", "f", 1.0, 1.0, 0.0, "ok"),
                                       ("g", "c172m, x 1", "f", 2.0, 2.0, 0.0, "ok")])
    assert list(history.series(path, figure="f", case=history.glob_literal("c172m, x [1]")).value) == [1.0]
