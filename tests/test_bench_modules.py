"""The benches still find what they measure: each module under ``bench/`` imports, what ``bench_report`` wraps and
patches is where it looks for it (a function that moved made the bench fail only when run), and the yardstick
flown in a fresh process gives a time."""
import importlib
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[1] / "bench"


@pytest.fixture(scope="module")
def benches():
    sys.path.insert(0, str(BENCH))
    try:
        yield {path.stem: importlib.import_module(path.stem) for path in sorted(BENCH.glob("*.py"))}
    finally:
        sys.path.remove(str(BENCH))


def test_every_bench_imports_and_has_a_main(benches):
    assert {"bench_whatif", "bench_report", "bench_whatif_memory", "yardstick", "bare_runs"} <= set(benches)
    for name, module in benches.items():
        if name.startswith("bench_"):
            assert callable(getattr(module, "main", None)), name


def test_what_bench_report_wraps_and_patches_is_there(benches):
    bench_report = benches["bench_report"]
    for module, name in bench_report.SECTIONS:
        assert callable(getattr(module, name, None)), f"{module.__name__}.{name}"
    # harness.write_report builds through this module's function, looked up when called: the bench replaces it
    assert callable(bench_report.report_build.build_report)
    import inspect

    from harness.api import reporting
    assert "from harness.report.build import build_report" in inspect.getsource(reporting.write_report)


def test_the_whatif_bench_records_through_bare_runs(benches):
    bare_runs = benches["bare_runs"]
    assert callable(bare_runs.record_runs) and callable(bare_runs.recorded_runs)
    assert "bare_runs.record_runs(" in benches["bench_whatif"].RECORDING_CHILD


@pytest.mark.jsbsim
def test_the_yardstick_in_a_fresh_process_gives_a_time():
    got = subprocess.run([sys.executable, str(BENCH / "yardstick.py"), "1"], capture_output=True, text=True,
                         timeout=120)
    assert got.returncode == 0, got.stderr
    assert 0.0 < float(got.stdout.strip()) < 60.0      # 6000 steps: a few hundredths of a second here


@pytest.mark.jsbsim
def test_the_whatif_costs_bench_times_the_phases_of_a_whatif(benches, tmp_path):
    # the phased command on a two-case grid: the flights timed (their wrapper was called), inside the whole
    costs = benches["bench_whatif_costs"]
    got = subprocess.run([sys.executable, "-c", costs.PHASED_CHILD, "whatif", "--aircraft", "c172_roll", "--no-cache",
                          "--processes", "1", "--out", str(tmp_path), "--grid", "mass_kg=1000,1043"],
                         capture_output=True, text=True, timeout=300, cwd=BENCH)
    assert got.returncode == 0, got.stderr
    import json
    phases = json.loads(got.stdout.strip().splitlines()[-1])
    assert phases["code"] == 0 and 0.0 < phases["start"] < phases["end"] < phases["total"]
    assert (tmp_path / "whatif.csv").is_file()


@pytest.mark.jsbsim
def test_the_worker_split_flies_and_times_each_part(benches):
    costs = benches["bench_whatif_costs"]
    got = subprocess.run([sys.executable, "-c", costs.WORKER_CHILD, "2", *costs.GRID_SPECS], capture_output=True,
                         text=True,
                         timeout=300, cwd=BENCH)
    assert got.returncode == 0, got.stderr
    import json
    parts = json.loads(got.stdout.strip().splitlines()[-1])
    assert parts["n"] == 2 and parts["steps"] > 2 * 1000          # two take-offs, each thousands of steps
    # every part was timed (the patched functions were called), and the parts lie within the case's own time
    for part in ("bare", "loop", "load", "prepare", "timehistory", "answer"):
        assert parts[part] > 0.0, part
    assert parts["load"] < parts["prepare"]
    assert parts["loop"] + parts["prepare"] + parts["timehistory"] + parts["answer"] < parts["case"]
