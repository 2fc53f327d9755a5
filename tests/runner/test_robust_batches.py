"""Batches that survive their workers, models that fail fast, JSBSim crashes as messages.

Each test provokes the failure for real: a SIGKILL sent by the test to a worker, a worker that
sleeps (the executor's test hook), a malformed model file or a crashing script element in a
temporary JSBSim root, a SIGINT to a running report.
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from aircraft_copy import with_c172m_cd0

from harness.runner.batch import run_batch
from harness.runner.executor import HANG_HOOK, LocalExecutor, ModelLoadError
from harness.runner.worker import describe, fly_case, load_session
from harness.sim.model.aircraft import REPO_ROOT

pytestmark = pytest.mark.jsbsim
CLI = [sys.executable, "-m", "harness.cli"]


def _root(tmp_path):
    root = tmp_path / "root"
    for folder in ("aircraft", "engine", "systems", "scripts"):
        shutil.copytree(REPO_ROOT / folder, root / folder)
    return root


def test_a_killed_worker_costs_only_its_case():
    # the kill lands half a second after both workers started: the cases left for after it keep both busy
    cases = [({"mass_kg": 900.0 + 1.0 * i}, False) for i in range(48)]
    executor = LocalExecutor(load_session, ("c172m", 120.0, None, None), fly_case, describe("c172m"), processes=2)
    killed = []

    def kill_one():
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and len(executor.worker_pids) < 2:
            time.sleep(0.05)
        time.sleep(0.5)
        pid = executor.worker_pids[0]
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    thread = threading.Thread(target=kill_one)
    thread.start()
    outcomes = executor.map(cases)
    thread.join()
    assert killed and len(outcomes) == len(cases)
    died = [o for o in outcomes if not o.ok]
    assert len(died) == 1 and died[0].error.startswith("worker died: signal 9 (SIGKILL)")
    assert died[0].kind == "worker"
    assert all(o.value.status == "ok" for o in outcomes if o.ok)
    assert executor.workers == []                          # nothing left running


def test_a_hanging_case_is_stopped_and_the_rest_go_on(monkeypatch):
    monkeypatch.setenv(HANG_HOOK, "2")
    started = time.monotonic()
    outcomes = run_batch("c172_roll", [{"mass_kg": 1000.0 + i} for i in range(5)], processes=2, case_timeout_s=3.0)
    assert time.monotonic() - started < 30.0
    assert [o.ok for o in outcomes] == [True, True, False, True, True]
    assert outcomes[2].error.startswith("timed out after 3 s")


@pytest.mark.parametrize("command", [["run", "--aircraft", "c172_roll", "--out", "{tmp}/out"],
                                     ["compare", "--aircraft", "c172_roll"]])
@pytest.mark.parametrize("name", ["c172_roll.xml", "gear.xml"])
def test_a_malformed_model_ends_the_command_at_once(tmp_path, command, name):
    root = _root(tmp_path)
    xml = root / "aircraft" / "c172_roll" / name
    xml.write_text(xml.read_text()[:-40])               # cut off: malformed XML
    started = time.monotonic()
    got = subprocess.run(CLI + [a.format(tmp=tmp_path) for a in command] + ["--root", str(root)],
                         capture_output=True, text=True, timeout=60)
    assert time.monotonic() - started < 30.0
    assert got.returncode == 2, got.stderr
    lines = got.stderr.strip().splitlines()
    assert len(lines) == 1 and name in lines[0] and "malformed XML" in lines[0]


def test_a_malformed_model_ends_the_report_at_once(tmp_path):
    aircraft = tmp_path / "aircraft"
    shutil.copytree(REPO_ROOT / "aircraft", aircraft)
    xml = aircraft / "c172_roll" / "c172_roll.xml"
    xml.write_text(xml.read_text().replace("</fdm_config>", "</fdm_confi>"))
    started = time.monotonic()
    got = subprocess.run([*CLI, "report", "--out", str(tmp_path / "rep"), "--processes", "2",
                          "--aircraft-root", str(aircraft)], capture_output=True, text=True, timeout=120)
    assert time.monotonic() - started < 30.0
    assert got.returncode == 2, got.stderr
    lines = got.stderr.strip().splitlines()
    assert len(lines) == 1 and "c172_roll.xml" in lines[0] and "Traceback" not in got.stderr
    assert not (tmp_path / "rep" / "report.html").exists()


def test_jsbsim_crashing_is_one_line_not_a_dead_command(tmp_path):
    # JSBSim dies with SIGSEGV on a <set> element with an attribute it does not know (JSBSIM-NOTES)
    root = _root(tmp_path)
    script = root / "scripts" / "takeoff.xml"
    script.write_text(script.read_text().replace(
        '<set name="fcs/mixture-cmd-norm" value="1.0"/>',
        '<set name="fcs/mixture-cmd-norm" property="takeoff/mixture-cmd"/>', 1))
    # reading past the element is undefined behaviour: on a loaded machine JSBSim has read it without
    # crashing; up to three tries, each a fresh process
    for attempt in range(3):
        got = subprocess.run([*CLI, "run", "--aircraft", "c172_roll", "--out", str(tmp_path / f"out{attempt}"),
                              "--root", str(root)], capture_output=True, text=True, timeout=60)
        if got.returncode != 0:
            break
        shutil.rmtree(tmp_path / f"out{attempt}", ignore_errors=True)
    else:
        pytest.skip("JSBSim read the malformed <set> three times without crashing (undefined behaviour)")
    assert got.returncode in (1, 2), (got.returncode, got.stderr)     # 2 while loading, 1 in the run
    lines = got.stderr.strip().splitlines()
    # SIGSEGV here; memory corruption may surface as another signal: the line names it either way
    assert len(lines) == 1 and re.search(r"signal \d+ \(SIG\w+\)", lines[0]), lines
    assert "c172_roll" in lines[0] and "takeoff.xml" in lines[0]
    assert not (tmp_path / f"out{attempt}" / "run.json").exists()


def test_ctrl_c_leaves_no_child_processes(tmp_path):
    # one case hangs in its worker, so the report is surely still flying when Ctrl-C comes. The
    # child gets SIGINT's default disposition back: under `make test &` (a background job of a
    # non-interactive shell) SIGINT is ignored, and a child would inherit that and never see Ctrl-C.
    # A cache of its own: with the suite's, a report another test of this worker built is read whole, no
    # case flies, nothing hangs, and the report ends 0 before Ctrl-C comes
    env = dict(os.environ, TAKEOFF_HARNESS_TEST_HANG_CASE="1", TAKEOFF_HARNESS_CACHE=str(tmp_path / "cache"))
    proc = subprocess.Popen([*CLI, "report", "--out", str(tmp_path / "rep"), "--processes", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True, env=env,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    time.sleep(6.0)                                       # the workers are flying by now
    os.killpg(proc.pid, signal.SIGINT)                    # what Ctrl-C in a terminal sends
    _, err = proc.communicate(timeout=60)
    time.sleep(0.5)
    assert _group(proc.pid) == []
    assert proc.returncode == 130 and "interrupted" in err.decode() and b"Traceback" not in err
    assert not (tmp_path / "rep" / "report.html").exists()


def _group(pgid):
    """The processes of process group ``pgid`` still alive (zombies are gone: they hold nothing)."""
    left = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            state, _, group = stat.read_text().rsplit(")", 1)[1].split()[:3]
        except OSError:
            continue
        if int(group) == pgid and state != "Z":
            left.append(stat.parent.name)
    return left


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGKILL])
def test_workers_do_not_outlive_a_what_if_killed_by_its_parent(tmp_path, signum):
    """SIGTERM (timeout, kill, a cancelled CI job) or SIGKILL to the command alone, not its process group: its
    workers go with it (SIGTERM: the command kills them and exits 143 with one line; SIGKILL: each worker is
    told by the kernel that its parent died, and leaves), one of them in a case that hangs."""
    env = dict(os.environ, TAKEOFF_HARNESS_TEST_HANG_CASE="1", TAKEOFF_HARNESS_CACHE=str(tmp_path / "cache"))
    proc = subprocess.Popen([*CLI, "whatif", "--grid", "mass_kg=900:1040:20", "--processes", "2",
                             "--out", str(tmp_path / "w")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True, env=env)
    deadline = time.monotonic() + 30.0
    while len(_group(proc.pid)) < 3 and time.monotonic() < deadline:     # the command and its two workers
        time.sleep(0.2)
    time.sleep(1.0)
    os.kill(proc.pid, signum)
    _, err = proc.communicate(timeout=60)
    deadline = time.monotonic() + 10.0
    while _group(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert _group(proc.pid) == []
    if signum == signal.SIGTERM:
        lines = err.decode().strip().splitlines()
        assert proc.returncode == 143 and len(lines) == 1 and "terminated (SIGTERM)" in lines[0], err
    else:
        assert proc.returncode == -signal.SIGKILL
    assert not (tmp_path / "w" / "whatif.csv").exists()


def test_a_model_that_does_not_load_is_exit_2_in_one_line(monkeypatch, capsys):
    # whichever command meets it (a worker's load, a session's): the CLI's bad-input exit, one line, no traceback
    from harness import cli
    from harness.commands import hand

    def load_fails(args):
        raise ModelLoadError("c172_roll.xml: malformed XML")
    monkeypatch.setattr(hand, "main", load_fails)
    assert cli.main(["hand"]) == 2
    assert capsys.readouterr().err.strip().splitlines() == ["harness hand: error: c172_roll.xml: malformed XML"]


def test_a_malformed_script_ends_the_command_at_once(tmp_path):
    root = _root(tmp_path)
    script = root / "scripts" / "takeoff.xml"
    script.write_text(script.read_text().replace("</runscript>", "</runscrip>"))
    got = subprocess.run([*CLI, "run", "--out", str(tmp_path / "out"), "--root", str(root)],
                         capture_output=True, text=True, timeout=60)
    assert got.returncode == 2
    lines = got.stderr.strip().splitlines()
    assert len(lines) == 1 and "takeoff.xml" in lines[0] and "malformed XML" in lines[0]


def test_aircraft_root_flies_a_users_modified_copy(tmp_path):
    # a user's own copy of the aircraft folders with c172m's C_D0 raised: the same checks, a longer roll
    aircraft = with_c172m_cd0(tmp_path / "aircraft", 0.062)
    import json
    for name, extra in (("stock", []), ("mine", ["--aircraft-root", str(aircraft)])):
        got = subprocess.run([*CLI, "run", "--aircraft", "c172m", "--out", str(tmp_path / name), *extra],
                             capture_output=True, text=True, timeout=60)
        assert got.returncode == 0, got.stderr
    runs = {n: json.loads((tmp_path / n / "run.json").read_text()) for n in ("stock", "mine")}
    assert runs["mine"]["model"]["cd0"] == 0.062 and runs["stock"]["model"]["cd0"] == 0.031
    events = {n: json.loads((tmp_path / n / "events.json").read_text()) for n in ("stock", "mine")}
    assert events["mine"]["liftoff"]["s_m"] > events["stock"]["liftoff"]["s_m"] + 5.0
    bad = subprocess.run([*CLI, "run", "--aircraft", "c172m", "--out", str(tmp_path / "x"),
                          "--aircraft-root", str(tmp_path / "nowhere")], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and "--aircraft-root" in bad.stderr


def _counted_load(counter_path, loads_that_work):
    """A stand-in for a model load: the first ``loads_that_work`` loads succeed, every later one fails."""
    with open(counter_path, "a") as f:
        f.write("x")
    n = len(Path(counter_path).read_text())
    if n > loads_that_work:
        raise ValueError(f"load {n} failed")
    return n


def _case_that_kills_on_3(_state, payload):
    time.sleep(0.02)
    if payload == 3:
        os._exit(9)
    return payload


def test_a_lost_worker_whose_replacement_does_not_load_costs_only_its_case(tmp_path):
    """Two workers; the one holding case 3 dies, and no worker loads after the first two: the batch
    ends on the worker left, with case 3 the only failure (one failed case, the others go on)."""
    counter = tmp_path / "loads"
    executor = LocalExecutor(_counted_load, (str(counter), 2), _case_that_kills_on_3, "fake model", processes=2,
                             case_timeout_s=30.0)
    outcomes = executor.map(list(range(12)))
    assert [o.index for o in outcomes if not o.ok] == [3]
    assert outcomes[3].error.startswith("worker died: signal 9") or "exit code 9" in outcomes[3].error
    assert [o.value for o in outcomes if o.ok] == [i for i in range(12) if i != 3]


def test_workers_beyond_the_cases_are_not_started(tmp_path):
    counter = tmp_path / "loads"
    outcomes = LocalExecutor(_counted_load, (str(counter), 5), _case_that_kills_on_3, "fake model",
                             processes=4).map([0, 1])
    assert [o.value for o in outcomes] == [0, 1]
    assert len(counter.read_text()) == 2


def _children(pid):
    """The live child processes of ``pid``."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            state, parent = stat.read_text().rsplit(")", 1)[1].split()[:2]
        except OSError:
            continue
        if int(parent) == pid and state != "Z":
            out.append(int(stat.parent.name))
    return out


def test_a_crash_during_calibrate_is_one_line_and_writes_nothing(tmp_path):
    """calibrate runs its recipe in a worker, as every command flies JSBSim: the worker killed by SIGSEGV (what a
    JSBSim crash is) mid-fit ends the command with one line naming the signal, exit 1, and no folder."""
    env = dict(os.environ, TAKEOFF_HARNESS_CACHE=str(tmp_path / "cache"))
    args = ["calibrate", "--base", "c172m", "--chart", "reference/poh_c172m_takeoff_sea_level.csv", "--name", "crashed",
            "--airspeed-calibration", "172M", "--out", str(tmp_path / "out")]
    proc = subprocess.Popen(CLI + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, cwd=REPO_ROOT)
    deadline = time.monotonic() + 30.0
    while not _children(proc.pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    time.sleep(2.0)                                        # the worker is flying the engine audit or the fit
    for child in _children(proc.pid):
        os.kill(child, signal.SIGSEGV)
    _, err = proc.communicate(timeout=60)
    lines = err.decode().strip().splitlines()
    assert proc.returncode == 1 and len(lines) == 1 and "signal 11 (SIGSEGV)" in lines[0], err
    assert "nothing written" in lines[0] and not (tmp_path / "out" / "crashed").exists()
