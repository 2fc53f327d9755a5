"""The jsbsim package sweep: what it flies, how it judges, its committed table.

The table (``results/package_sweep.csv``) is measured by ``make package-sweep`` and rendered on the docs'
aircraft page when the site is built (``docs/hooks.py``); these tests hold it to the package's files and
the page to the renderer, judge the verdict logic on made-up runs, and fly one aircraft of each class
through the same runner.
"""
import json
import math

import docs_site
import pytest

from harness.sim.model.gear import resting_contacts
from harness.survey import package_sweep as ps

IDENTITY = ["kind", "name", "aircraft", "class", "engines"]


# ------------------------------------------------------------------ the committed table against the files

def test_the_committed_table_lists_what_the_package_files_say():
    """Every aircraft and take-off script the files name, with the class the files give, and nothing else:
    the table cannot drop an aircraft or keep a class the files no longer say."""
    todo, _, _ = ps.flights()
    committed = ps.read_table()
    from_files = [[f.kind, f.name, f.aircraft, f.aircraft_class, f.engines] for f in todo]
    assert committed[IDENTITY].values.tolist() == from_files


def test_no_committed_run_ended_in_a_traceback():
    committed = ps.read_table()
    assert ps.TRACEBACK not in set(committed["verdict"])
    # every verdict is one line, and every run that reconciles exited 0 within the tolerance
    assert not any("\n" in v for v in committed["verdict"])
    good = committed[committed["verdict"].str.startswith("reconciles")]
    assert (good["exit_code"] == 0).all() and (good["ds_b_pct"].abs() <= ps.TOLERANCE_PCT).all()


def test_the_docs_table_is_the_rendering_of_the_committed_table():
    # the aircraft page asks for it by its marker; the site renders results/package_sweep.csv, stamped
    assert "<!-- generated: package-sweep -->" in docs_site.source("aircraft.md")
    page = docs_site.page("aircraft.md")
    assert "From `results/package_sweep.csv`, written by `make package-sweep`" in page
    _, no_aircraft, no_scripts = ps.flights()
    assert ps.render(ps.read_table(), no_aircraft, no_scripts) in page


# ------------------------------------------------------------------------ classes from small made-up files

ENGINES = {"piston": "<piston_engine name='p'/>", "turbine": "<turbine_engine name='t'/>",
           "turboprop": "<turboprop_engine name='tp'/>"}
THRUSTERS = {"prop": "<propeller name='prop'><minpitch>15</minpitch><maxpitch>15</maxpitch></propeller>",
             "direct": "<direct name='direct'/>"}


def _contact(name, x, y, z, kind="BOGEY"):
    return (f"<contact type='{kind}' name='{name}'><location unit='IN'><x>{x}</x><y>{y}</y><z>{z}</z>"
            "</location></contact>")


def _aircraft(root, name, engines, contacts, cg_x_in):
    """An aircraft folder: ``engines`` as (engine file, thruster file) names, ``contacts`` as <contact> text."""
    folder = root / "aircraft" / name
    folder.mkdir(parents=True)
    propulsion = "".join(f"<engine file='{e}'><thruster file='{t}'/></engine>" for e, t in engines)
    (folder / f"{name}.xml").write_text(
        f"<fdm_config name='{name}'><mass_balance><location name='CG' unit='IN'><x>{cg_x_in}</x><y>0</y>"
        f"<z>0</z></location></mass_balance><ground_reactions>{''.join(contacts)}</ground_reactions>"
        f"<propulsion>{propulsion}</propulsion></fdm_config>")


@pytest.fixture
def made_up_root(tmp_path):
    (tmp_path / "engine").mkdir()
    for name, text in {**ENGINES, **THRUSTERS}.items():
        (tmp_path / "engine" / f"{name}.xml").write_text(text)
    (tmp_path / "scripts").mkdir()
    # tricycle: nose wheel at x = -7 in, ahead of the CG at 41 in; main wheels at 58 in, aft of it;
    # a tail skid (a BOGEY contact too) at 188 in and 8 in up does not make it a tail-dragger
    tricycle = [_contact("nose", -7, 0, -20), _contact("left", 58, -43, -16), _contact("right", 58, 43, -16),
                _contact("skid", 188, 0, 8)]
    _aircraft(tmp_path, "single", [("piston", "prop")], tricycle, 41)
    _aircraft(tmp_path, "twin", [("piston", "prop")] * 2, tricycle, 41)
    _aircraft(tmp_path, "jet", [("turbine", "direct")] * 2, tricycle, 41)
    _aircraft(tmp_path, "turboprop", [("turbine", "prop")] * 4, tricycle, 41)
    # tail-dragger: main wheels at x = -13 in, 77 in down, ahead of the CG at -4 in; the tail wheel on
    # the centre line at 189 in, aft of it (and higher: 34 in down, the aircraft sits tail-down)
    _aircraft(tmp_path, "taildragger", [("piston", "prop")],
              [_contact("tail", 189, 0, -34), _contact("left", -13, -36, -77), _contact("right", -13, 36, -77)], -4)
    # no BOGEY contact (a structure contact only), and no engine
    _aircraft(tmp_path, "nogear", [("piston", "prop")], [_contact("belly", 0, 0, -10, "STRUCTURE")], 0)
    _aircraft(tmp_path, "noengine", [], tricycle, 41)
    return tmp_path


def test_classes_from_the_files(made_up_root):
    flown, skipped = ps.package_aircraft(made_up_root)
    assert {f.name: f.aircraft_class for f in flown} == {
        "jet": "jet", "single": "piston single", "taildragger": "tail-dragger", "turboprop": "turboprop",
        "twin": "piston twin"}
    assert {f.name: f.engines for f in flown}["twin"] == "2 piston_engine"
    assert {s.name: s.reason for s in skipped} == {
        "noengine": "no `<engine file>` in its `<propulsion>`",
        "nogear": "no BOGEY contact in its `<ground_reactions>`"}


def _script(root, name, aircraft, ic_text, throttle):
    (root / "aircraft" / aircraft / "ic.xml").write_text(ic_text)
    (root / "scripts" / f"{name}.xml").write_text(
        f"<runscript><use aircraft='{aircraft}' initialize='ic'/><run start='0' end='30' dt='0.01'>"
        f"<event name='go'><condition>simulation/sim-time-sec ge 1</condition>"
        f"<set name='fcs/throttle-cmd-norm[0]' value='{throttle}'/></event></run></runscript>")


def test_take_off_scripts_from_the_files(made_up_root):
    # v1: "altitude" is the height above the terrain (4 ft: on the ground; 4000 ft: in the air)
    _script(made_up_root, "ground", "single", "<initialize><altitude unit='FT'>4</altitude></initialize>", 1.0)
    _script(made_up_root, "air", "twin", "<initialize><altitude unit='FT'>4000</altitude></initialize>", 1.0)
    # v2: <position><altitudeAGL>; 29.5 ft = 9.0 m, below the harness's 15 m bound of an air start
    _script(made_up_root, "v2", "jet", "<initialize version='2'><position><altitudeAGL unit='FT'>29.5"
            "</altitudeAGL></position></initialize>", 0.5)
    _script(made_up_root, "idle", "turboprop", "<initialize><altitude unit='FT'>4</altitude></initialize>", 0.0)
    _script(made_up_root, "nogear", "nogear", "<initialize><altitude unit='FT'>4</altitude></initialize>", 1.0)
    todo, _, skipped = ps.flights(made_up_root)
    scripts = [(f.name, f.aircraft, f.aircraft_class) for f in todo if f.kind == "script"]
    assert scripts == [("ground", "single", "piston single"), ("v2", "jet", "jet")]
    assert {s.name: s.reason for s in skipped} == {
        "air": "starts in the air", "idle": "gives no throttle", "nogear": "its aircraft nogear is not flown"}
    assert {s.name: s.detail for s in skipped}["air"] == "1219 m up"       # 4000 ft x 0.3048


# ------------------------------------------------------------------------------ verdicts on made-up runs

def test_verdicts():
    assert ps.verdict(0, "", 0.5) == "reconciles ((b) ODE +0.50 %)"
    assert ps.verdict(0, "", -1.0) == "reconciles ((b) ODE -1.00 %)"      # the bound itself is within
    beyond = ps.verdict(0, "", 1.5)
    assert not beyond.startswith("reconciles") and "+1.50 %" in beyond and "beyond 1 %" in beyond
    assert "no (b) reference ODE" in ps.verdict(0, "", math.nan)
    reason = "harness compare: not a take-off: 61.2 m off the centre line before lift-off"
    assert ps.verdict(1, f"JSBSim says hello\n{reason}\n", math.nan) == reason.removeprefix("harness compare: ")
    assert ps.verdict(1, "", math.nan) == "exit 1 with nothing on stderr"
    crash = 'Traceback (most recent call last):\n  File "x.py", line 1\nKeyError: \'liftoff\'\n'
    assert ps.verdict(1, crash, math.nan) == ps.TRACEBACK
    assert ps.verdict(0, crash, 0.1) == ps.TRACEBACK                    # a traceback is refused even at exit 0
    assert "wall-clock limit of 300 s" in ps.verdict(None, "", math.nan, timeout_s=300)


def test_read_back_takes_the_b_reference_ode(tmp_path):
    rows = [{"method": "ode", "thrust_model": "document", "ds_vs_crossing_pct": 5.4},
            {"method": "euler", "thrust_model": "jsbsim", "ds_vs_crossing_pct": -0.45},
            {"method": "ode", "thrust_model": "jsbsim", "ds_vs_crossing_pct": -0.026}]
    (tmp_path / "compare.json").write_text(json.dumps({"methods": rows}))
    (tmp_path / "events.json").write_text(json.dumps({"liftoff": {"t_s": 14.24, "s_m": 212.5}}))
    assert ps.read_back(tmp_path) == (-0.026, 212.5, 14.24)
    ds, s, t = ps.read_back(tmp_path / "nothing")     # a run that wrote nothing
    assert math.isnan(ds) and math.isnan(s) and math.isnan(t)


def test_a_run_beyond_its_wall_clock_limit_is_stopped(tmp_path):
    """The process is killed at the limit (0.05 s: before Python has imported the harness) and says so."""
    c172p = ps.Flight("aircraft", "c172p", "c172p", "piston single", "1 piston_engine")
    got = ps.fly(c172p, tmp_path, timeout_s=0.05)
    assert got.exit_code is None and got.verdict == "no answer within the wall-clock limit of 0.05 s"


# --------------------------------------------------------------------------- one flight of each class

#: one aircraft per class, flown through the runner the sweep uses (about 2 s each, 2 at a time)
SAMPLE = {"c172p": "piston single", "c310": "piston twin", "pc7": "turboprop", "T38": "jet",
          "J3Cub": "tail-dragger"}


@pytest.fixture(scope="module")
def sample_runs(tmp_path_factory):
    todo, _, _ = ps.flights()
    chosen = [f for f in todo if f.kind == "aircraft" and f.name in SAMPLE]
    out = tmp_path_factory.mktemp("package-sweep")
    return {o.flight.name: o for o in ps.sweep(chosen, out)}, out


@pytest.mark.jsbsim
@pytest.mark.parametrize("name", ["c172p", "c310", "pc7", "T38", "J3Cub"])
def test_one_aircraft_of_each_class_reconciles(sample_runs, name):
    runs, _ = sample_runs
    got = runs[name]
    assert got.flight.aircraft_class == SAMPLE[name]
    assert got.exit_code == 0, got.verdict
    assert got.verdict.startswith("reconciles") and abs(got.ds_b_pct) <= ps.TOLERANCE_PCT
    assert got.liftoff_s_m > 0 and got.liftoff_t_s > 0


def test_resting_contacts_leave_out_what_cannot_touch_first():
    """Camel's file lists its wing tips, canopy and tail top as BOGEY contacts too; the lower convex hull of
    its side view keeps the mains (x 30, z -65 in) and the tail skid (239, -18) and drops e.g. WING_TOP
    (30, +36), which lies 101 in above the mains at the same x."""
    from harness.sim.model.aircraft_xml import read_xml
    camel = ps.PACKAGE_ROOT / "aircraft" / "Camel" / "Camel.xml"
    names = {c.name for c in resting_contacts(read_xml(camel, ps.PACKAGE_ROOT).contacts)}
    assert {"LEFT_MAIN", "RIGHT_MAIN", "TAIL"} <= names
    assert not names & {"WING_TOP", "TAIL_TOP", "MIDDLE_UPPER", "RIGHT_WING_OUTER_TOP"}
