"""The nightly history: an SQLite database (the standard library's ``sqlite3``).

Tables:

``runs``
    one row per nightly or baseline update: time (UTC, ISO 8601), commit, package versions and
    the hash of every model, script and code file (JSON), the suite file and its hash, the exit
    code, the kind (``nightly`` or ``baseline-update``) and, for an update, its reason;
``results``
    one row per run x case x figure: the value now, the baseline's, the tolerance and the status
    (``ok``, ``failed`` (moved, new or gone), ``known``; ``baseline`` for an update's figures);
``baseline_updates``
    one row per figure an update changed: the old and the new value and the reason.

Each run is written in one transaction (``BEGIN IMMEDIATE``): a run killed before it commits
leaves the history as it was, and two nightlies at once take turns (SQLite's own locking,
waited for up to ``LOCK_TIMEOUT_S``) instead of corrupting it.
"""
from __future__ import annotations

import json
import sqlite3
from collections.abc import Iterable, Mapping
from contextlib import closing
from pathlib import Path
from typing import Any

import pandas as pd

LOCK_TIMEOUT_S = 120.0

SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    time_utc TEXT NOT NULL,
    git_commit TEXT,
    versions TEXT NOT NULL,
    file_hashes TEXT NOT NULL,
    suite TEXT NOT NULL,
    suite_hash TEXT NOT NULL,
    exit_code INTEGER NOT NULL,
    kind TEXT NOT NULL,
    reason TEXT
);
CREATE TABLE IF NOT EXISTS results (
    run_id INTEGER NOT NULL REFERENCES runs(id),
    grp TEXT NOT NULL,
    case_id TEXT NOT NULL,
    figure TEXT NOT NULL,
    value REAL,
    baseline REAL,
    tolerance REAL,
    status TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS results_by_figure ON results (figure, case_id);
CREATE TABLE IF NOT EXISTS baseline_updates (
    run_id INTEGER NOT NULL REFERENCES runs(id),
    grp TEXT NOT NULL,
    case_id TEXT NOT NULL,
    figure TEXT NOT NULL,
    old REAL,
    new REAL,
    reason TEXT NOT NULL
);
"""


def check(path: str | Path, writes: bool = True) -> Path:
    """``--history`` checked before anything flies: an SQLite database where the file exists, else a place one
    can be made (``writes``); ValueError naming the field and the reason."""
    path = Path(path)
    if path.is_file():
        try:
            conn = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        except sqlite3.Error as exc:
            raise ValueError(f"--history: {path} cannot be opened ({exc})") from None
        try:
            conn.execute("PRAGMA schema_version").fetchone()
        except sqlite3.DatabaseError as exc:
            raise ValueError(f"--history: {path} is not an SQLite database ({exc})") from None
        finally:
            conn.close()
    if writes or path.exists():
        from harness.io.output import check_target
        check_target(path, "--history", folder=False)
    return path


def _connect(path: str | Path) -> sqlite3.Connection:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    conn = sqlite3.connect(path, timeout=LOCK_TIMEOUT_S, isolation_level=None)
    conn.executescript(SCHEMA)
    return conn


def _real(x: float) -> float | None:
    x = float(x)
    return None if x != x else x      # NaN (not reached) is stored as NULL


#: a ``results`` row: grp, case_id, figure, value, baseline, tolerance, status
ResultRow = tuple[str, str, str, float, float, float, str]
#: an ``updates`` row: grp, case_id, figure, old, new
UpdateRow = tuple[str, str, str, float, float]


def record_run(path: str | Path, run: Mapping[str, Any], results: Iterable[ResultRow],
               updates: Iterable[UpdateRow] = ()) -> int:
    """Append one run (dict of the ``runs`` columns) with its results and updates; returns its id.

    ``results``: rows (grp, case_id, figure, value, baseline, tolerance, status); ``updates``:
    rows (grp, case_id, figure, old, new). All in one transaction.
    """
    with closing(_connect(path)) as conn:
        conn.execute("BEGIN IMMEDIATE")
        try:
            cur = conn.execute(
                "INSERT INTO runs (time_utc, git_commit, versions, file_hashes, suite, suite_hash, exit_code, kind,"
                " reason) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (run["time_utc"], run.get("git_commit"), json.dumps(run["versions"], sort_keys=True),
                 json.dumps(run["file_hashes"], sort_keys=True), str(run["suite"]), run["suite_hash"],
                 int(run["exit_code"]), run["kind"], run.get("reason")))
            run_id = cur.lastrowid
            if run_id is None:
                raise RuntimeError(f"{path}: the runs table gave no id for the run just inserted")
            conn.executemany(
                "INSERT INTO results (run_id, grp, case_id, figure, value, baseline, tolerance, status)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                [(run_id, g, c, f, _real(v), _real(b), _real(t), s) for g, c, f, v, b, t, s in results])
            conn.executemany(
                "INSERT INTO baseline_updates (run_id, grp, case_id, figure, old, new, reason)"
                " VALUES (?, ?, ?, ?, ?, ?, ?)",
                [(run_id, g, c, f, _real(o), _real(n), run.get("reason") or "") for g, c, f, o, n in updates])
            conn.execute("COMMIT")
        except BaseException:
            conn.execute("ROLLBACK")
            raise
    return run_id


def glob_literal(text: str) -> str:
    """A GLOB pattern that matches ``text`` only: its *, ? and [ each in brackets."""
    return "".join(f"[{c}]" if c in "*?[" else c for c in text)


def runs(path: str | Path) -> pd.DataFrame:
    """The ``runs`` table as a DataFrame (empty when there is no history yet)."""
    if not Path(path).exists():
        return pd.DataFrame(columns=["id", "time_utc", "git_commit", "kind", "exit_code", "reason"])
    with closing(sqlite3.connect(path, timeout=LOCK_TIMEOUT_S)) as conn:
        return pd.read_sql_query("SELECT * FROM runs ORDER BY id", conn)


def series(path: str | Path, figure: str = "*", case: str = "*") -> pd.DataFrame:
    """Every stored value of the figures and cases matching the glob patterns, oldest first."""
    if not Path(path).exists():
        return pd.DataFrame(columns=["run_id", "time_utc", "git_commit", "grp", "case_id", "figure", "value"])
    with closing(sqlite3.connect(path, timeout=LOCK_TIMEOUT_S)) as conn:
        return pd.read_sql_query(
            "SELECT r.run_id, runs.time_utc, runs.git_commit, r.grp, r.case_id, r.figure, r.value, r.status "
            "FROM results r JOIN runs ON runs.id = r.run_id "
            "WHERE r.figure GLOB ? AND r.case_id GLOB ? AND runs.kind = 'nightly' ORDER BY r.run_id",
            conn, params=(figure, case))


def updates(path: str | Path) -> pd.DataFrame:
    """The ``baseline_updates`` table with each update's time."""
    if not Path(path).exists():
        return pd.DataFrame(columns=["run_id", "time_utc", "grp", "case_id", "figure", "old", "new", "reason"])
    with closing(sqlite3.connect(path, timeout=LOCK_TIMEOUT_S)) as conn:
        return pd.read_sql_query(
            "SELECT u.run_id, runs.time_utc, u.grp, u.case_id, u.figure, u.old, u.new, u.reason "
            "FROM baseline_updates u JOIN runs ON runs.id = u.run_id ORDER BY u.run_id", conn)
