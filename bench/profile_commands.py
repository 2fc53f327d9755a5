"""Where a what-if's and a report's time goes: the parent process profiled, its own time by area.

Runs in this process, under ``cProfile``: ``harness whatif`` on the 200-case grid of ``bench_whatif`` on one
worker without the cache, then ``harness report`` on a fresh cache on two workers, as ``make report`` runs it.
For each it prints the wall time, the parent's CPU time and the workers' (``RUSAGE_CHILDREN``), and the
parent's profiled time by area: every function's own time (``tottime``) summed by the file it is in, the
files grouped by what they do (waiting for the workers, the hand methods, figures, tables, each floor of
``harness/``), with the functions that cost most. The profiler's own overhead inflates the Python-heavy areas,
so the shares read as where to look, not as a timing. ``--record`` writes the tables into
``docs/benchmarks.md`` (between its profile markers) with the date and the commit measured.
"""
import argparse
import contextlib
import cProfile
import io
import os
import pstats
import re
import resource
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_whatif import COMMAND_GRID
from history import COMMIT

from harness.cli import main as harness

DOCS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks.md"
BEGIN, END = "<!-- profile: begin -->", "<!-- profile: end -->"
#: (area, what a file's path holds), the first that matches: what the parent's time is spent on
AREAS = [
    ("waiting for the workers", re.compile(r"[<{]method 'acquire'|[<{]method 'poll'|[<{]built-in method select|"
                                           r"selectors\.py|[<{]method 'recv|connection\.py|"
                                           r"[<{]built-in method time\.sleep")),
    ("figures (matplotlib)", re.compile(r"matplotlib|PIL|ImagingEncoder|ft2font|harness/presentation/figures|"
                                        r"presentation/canvas|presentation/chart_page")),
    ("hand methods (analytic/, scipy)", re.compile(r"/analytic/|scipy")),
    ("tables (pandas)", re.compile(r"pandas")),
    ("numpy", re.compile(r"numpy")),
    ("pickle, JSON, files", re.compile(r"pickle|json|[<{]built-in method (io|posix)|[<{]method 'write'|"
                                       r"[<{]method 'read'|hashlib|_io\.|ElementTree")),
    ("imports", re.compile(r"<frozen importlib|marshal\.loads|[<{]built-in method builtins\.exec")),
]
FLOOR = re.compile(r"/harness/(\w+)/")


def _area(filename):
    for name, pattern in AREAS:
        if pattern.search(filename):
            return name
    floor = FLOOR.search(filename)
    if floor:
        return f"harness/{floor.group(1)}/"
    return "other (imports, the interpreter)"


def profiled(args):
    """Run ``harness ARGS`` under cProfile: (exit code, wall [s], parent CPU [s], workers' CPU [s], stats)."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu0, start = time.process_time(), time.perf_counter()
    profiler = cProfile.Profile()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        code = profiler.runcall(harness, args)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    workers = (after.ru_utime + after.ru_stime) - (children.ru_utime + children.ru_stime)
    return code, wall, cpu, workers, pstats.Stats(profiler)


def by_area(stats):
    """{area: own time [s]} and the costliest functions [(own time [s], function)]."""
    areas, functions = defaultdict(float), []
    for (filename, line, name), (_, _, tottime, _, _) in stats.stats.items():
        where = f"{filename}:{line}({name})" if filename != "~" else name
        areas[_area(where)] += tottime
        functions.append((tottime, where.replace(str(Path.cwd()) + "/", "")))
    return dict(sorted(areas.items(), key=lambda kv: -kv[1])), sorted(functions, reverse=True)[:8]


def table(title, code, wall, cpu, workers, stats):
    areas, top = by_area(stats)
    total = sum(areas.values())
    lines = [f"#### {title}", "", f"exit {code}; wall {wall:.1f} s, the parent's CPU {cpu:.1f} s, the workers' "
             f"CPU {workers:.1f} s; profiled parent time {total:.1f} s", "",
             "| the parent's own time in | s | share |", "|---|---:|---:|"]
    lines += [f"| {area} | {t:.2f} | {100 * t / total:.0f} % |" for area, t in areas.items() if t >= 0.005 * total]
    lines += ["", "| costliest functions (own time) | s |", "|---|---:|"]
    lines += [f"| `{name}` | {t:.2f} |" for t, name in top]
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--record", action="store_true", help="write the tables into docs/benchmarks.md")
    args = parser.parse_args(argv)
    sections = []
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["TAKEOFF_HARNESS_CACHE"] = str(Path(tmp) / "cache")
        whatif = ["whatif", "--aircraft", "c172m", "--no-cache", "--processes", "1", "--out", f"{tmp}/w",
                  *COMMAND_GRID]
        sections.append(table("`harness whatif`, the 200-case c172m grid, one worker, no cache", *profiled(whatif)))
        report = ["report", "--out", f"{tmp}/r", "--processes", "2"]
        sections.append(table("`harness report`, a fresh cache, two workers", *profiled(report)))
    text = "\n\n".join(sections)
    print(text)
    if args.record:
        page = DOCS.read_text()
        if BEGIN not in page or END not in page:
            raise SystemExit(f"{DOCS}: no {BEGIN} ... {END} markers to write between")
        stamp = f"Measured {time.strftime('%Y-%m-%d', time.gmtime())} on commit {COMMIT} (`python " \
                "bench/profile_commands.py --record`)."
        head, rest = page.split(BEGIN, 1)
        DOCS.write_text(f"{head}{BEGIN}\n{stamp}\n\n{text}\n{END}{rest.split(END, 1)[1]}")
        print(f"written: {DOCS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
