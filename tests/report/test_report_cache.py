"""The report's cache: a change to one aircraft's files or profile flies that aircraft again and nothing else
; what a flight gives every time is kept, a worker's death is not.

The aircraft are a user's copy of the project's (``--aircraft-root``), changed the way a user changes
them (a comment in a file: the bytes differ, the flight does not). c172m includes c172_roll's airframe
files (``aircraft/c172m/c172m.xml``), so a change to those flies both; c172p is the jsbsim package's.
"""
import shutil
from types import SimpleNamespace

import pytest

from harness.io import cache
from harness.reconcile.matrix import Case
from harness.report.build import build_report
from harness.runner.flightcache import FlightCache
from harness.runner.worker import Spec
from harness.sim.model.aircraft import JSBSIM_ROOT

#: a case of each aircraft; c172_roll's on grass, not the built-in case (concrete, no wind), whose figures and
#: analysis these tests do not read and which cost each report most of its time
CASES = [Case("c172_roll", "grass", 0.0), *(Case(a, "concrete", 0.0) for a in ("c172m", "c172p"))]


def _report(aircraft_root, folder):
    return build_report(CASES, processes=2, with_manual=False, class_aircraft=(), aircraft_root=aircraft_root,
                        use_cache=True, cache_folder=folder)


def _touch(path):
    """A change of the file's bytes that changes nothing a run reads (an XML or TOML comment)."""
    comment = "\n<!-- changed -->\n" if path.suffix == ".xml" else "\n# changed\n"
    path.write_text(path.read_text() + comment)


@pytest.mark.jsbsim
def test_a_changed_aircraft_file_or_profile_flies_that_aircraft_again_and_nothing_else(tmp_path):
    root = tmp_path / "aircraft"
    for name in ("c172_roll", "c172m"):
        shutil.copytree(JSBSIM_ROOT / "aircraft" / name, root / name)
    folder = tmp_path / "cache"
    first = _report(root, folder)
    assert (first.flown, first.read) == ({"c172_roll": 1, "c172m": 1, "c172p": 1}, 0)
    assert _report(root, folder).from_cache

    _touch(root / "c172m" / "c172m.xml")                   # c172m's own file
    again = _report(root, folder)
    assert (again.flown, again.read, again.from_cache) == ({"c172m": 1}, 2, False)

    _touch(root / "c172m" / "takeoff.toml")                # c172m's profile
    assert _report(root, folder).flown == {"c172m": 1}

    _touch(root / "c172_roll" / "gear.xml")                # c172_roll's gear, which c172m's file includes
    assert _report(root, folder).flown == {"c172_roll": 1, "c172m": 1}

    # and what was flown is what a report without the cache flies
    fresh = build_report(CASES, processes=2, with_manual=False, class_aircraft=(), aircraft_root=root)
    assert fresh.cases.equals(_report(root, folder).cases)


def test_the_key_of_a_flight_names_its_aircraft_files_case_and_code(tmp_path):
    # the same flight twice: one key; another case, rate or aircraft: another key
    flights = FlightCache(tmp_path)

    def fly(session, payload):
        return payload

    one = flights.key(Spec("c172_roll"), fly, ({"mass_kg": 1000.0}, False))
    assert one == flights.key(Spec("c172_roll"), fly, ({"mass_kg": 1000.0}, False))
    others = [flights.key(Spec("c172_roll"), fly, ({"mass_kg": 1000.5}, False)),
              flights.key(Spec("c172_roll"), fly, ({"mass_kg": 1000}, False)),      # an int is not the float
              flights.key(Spec("c172_roll", rate_hz=240.0), fly, ({"mass_kg": 1000.0}, False)),
              flights.key(Spec("c172m"), fly, ({"mass_kg": 1000.0}, False))]
    assert len({one, *others}) == 5
    assert flights.key(Spec("c172_roll", script="own.xml"), fly, None) is None     # a user's script: not kept


def test_errors_of_the_case_are_kept_a_workers_death_is_not(tmp_path):
    flights = FlightCache(tmp_path)
    flights.store("input", None, "mass_kg: must be > 0", "input")
    flights.store("run", None, "no lift-off within 90 s", "run")
    flights.store("died", None, "worker died: signal 9 (SIGKILL)", "worker")
    flights.store("value", {"s_m": 300.0}, None, "")
    assert flights.load("input") == (None, "mass_kg: must be > 0", "input")
    assert flights.load("run")[1] == "no lift-off within 90 s"
    assert flights.load("died") is None                    # may not die again: flown next time
    assert flights.load("value") == ({"s_m": 300.0}, None, "")
    assert flights.read == 3


def test_a_cut_short_or_foreign_entry_is_flown_again(tmp_path):
    cache.store_pickle("whole", [1.0, 2.0], tmp_path)
    data = (tmp_path / "whole.pickle").read_bytes()
    (tmp_path / "cut.pickle").write_bytes(data[: len(data) // 2])
    (tmp_path / "foreign.pickle").write_bytes(b"\x80\x05\x95" + b"not a pickle")
    assert cache.load_pickle("whole", tmp_path) == [1.0, 2.0]
    assert cache.load_pickle("cut", tmp_path) is None
    assert cache.load_pickle("foreign", tmp_path) is None
    assert cache.load_pickle("absent", tmp_path) is None


def test_the_aircraft_hash_reads_the_aircraft_its_includes_and_nothing_else(tmp_path):
    # c172m.xml includes ../c172_roll/*: both folders are c172m's; c172_roll includes no other folder
    root = tmp_path / "root"
    shutil.copytree(JSBSIM_ROOT / "aircraft", root / "aircraft")
    for shared in cache.SHARED:
        shutil.copytree(JSBSIM_ROOT / shared, root / shared)

    def hashes():
        return {a: cache.aircraft_hash(root / "aircraft" / a, root / "aircraft" / a / "takeoff.toml", root)
                for a in ("c172_roll", "c172m")}
    before = hashes()
    _touch(root / "aircraft" / "c172m" / "c172m.xml")
    after = hashes()
    assert after["c172_roll"] == before["c172_roll"] and after["c172m"] != before["c172m"]
    _touch(root / "aircraft" / "c172_roll" / "polar.xml")
    again = hashes()
    assert again["c172_roll"] != after["c172_roll"] and again["c172m"] != after["c172m"]
    (root / "reference" / "poh_c172m_takeoff_2300lb.csv").write_text("changed\n")    # a figure both read
    last = hashes()
    assert last["c172_roll"] != again["c172_roll"] and last["c172m"] != again["c172m"]


@pytest.mark.parametrize("args, use_cache", [([], True), (["--no-cache"], False)])
def test_harness_report_keeps_its_flights_unless_told_not_to(args, use_cache, monkeypatch, tmp_path, capsys):
    from harness.cli import main
    from harness.report import build, render
    asked = {}

    def built():
        return SimpleNamespace(provenance={"cases": 0, "run time [s]": 0.0, "flights": "0 flown"}, failed=[],
                               explanation=[], regression="")

    def build_stub(**options):
        asked.update(options)
        return built()
    monkeypatch.setattr(build, "build_report", build_stub)
    monkeypatch.setattr(render, "write_report", lambda rep, out, units="si", keep_rendered=False: None)
    assert main(["report", "--out", str(tmp_path), *args]) == 0
    assert asked["use_cache"] is use_cache
    assert "flights: 0 flown" in capsys.readouterr().out
