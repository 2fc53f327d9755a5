"""The benchmarks' history: each bench's headline figures, one row each, appended with ``--record``.

``bench/history.csv`` holds a row per figure measured: ``date`` (UTC) and ``commit`` (the checkout the bench
started at, ``+changes`` where files differed from it, as ``git describe --dirty`` says), ``bench``,
``measure`` (what the figure is), ``value`` and ``unit``, ``goal`` (the requirement's, where one was set) and
``source`` (the command that recorded it). The docs' benchmarks page renders it (``docs/hooks.py``); nothing
is typed into a page. A bench run without ``--record`` changes nothing: this machine is shared and its speed
drifts, so a measurement is kept only when asked for.
"""
import csv
import datetime as dt
import subprocess
from pathlib import Path

HISTORY = Path(__file__).resolve().with_name("history.csv")
COLUMNS = ["date", "commit", "bench", "measure", "value", "unit", "goal", "source"]


def _commit():
    """The checkout's commit, and whether files differ from it (as ``git describe --dirty`` says)."""
    got = subprocess.run(["git", "describe", "--always", "--dirty=+changes", "--abbrev=7"], cwd=HISTORY.parent,
                         capture_output=True, text=True)
    return got.stdout.strip() or "unknown"


#: the commit the bench measures: read when it starts (a bench of half an hour outlives many commits)
COMMIT = _commit()


def record(bench, figures, command=None, history=HISTORY):
    """Append ``figures`` of ``bench`` to the history: ``[(measure, value, unit, goal), ...]``, ``value`` as text
    (formatted as the bench prints it). ``command``: what measured them, if not ``python bench/BENCH.py --record``."""
    command = command or f"python bench/{bench}.py --record"
    today = dt.datetime.now(dt.timezone.utc).date().isoformat()
    new = not history.exists()
    with history.open("a", newline="") as f:
        writer = csv.DictWriter(f, COLUMNS, lineterminator="\n")
        if new:
            writer.writeheader()
        for measure, value, unit, goal in figures:
            writer.writerow(dict(date=today, commit=COMMIT, bench=bench, measure=measure, value=value, unit=unit,
                                 goal=goal, source=command))
    print(f"recorded {len(figures)} figures in {history}")
