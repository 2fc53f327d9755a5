"""Aircraft take-off profiles as data, any JSBSim aircraft found by name.

Sources: the profile files themselves (``aircraft/*/takeoff.toml``, ``profiles/*.toml``, each
number with its source in a comment), the model files (contact points, point masses, engines),
the measured senses that the project had typed by hand before (c172p: rudder -1, steering +1,
from a yaw-rate test at 16 kt), and statics (the wheels that carry weight at rest).
"""
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import clirun
import docs_site
import pytest

from harness.sim.model.aircraft import PACKAGE_ROOT, find_aircraft, get_profile, known_aircraft
from harness.sim.model.profiles import ProfileError, keys_markdown, read_profile

REPO = Path(__file__).resolve().parents[2]
PROJECT_PROFILES = sorted(REPO.glob("aircraft/*/takeoff.toml")) + sorted(REPO.glob("profiles/*.toml"))


def _cli(*args, timeout=300):
    got = clirun.run(args, timeout=timeout)
    return got.returncode, got.stdout, got.stderr


@pytest.mark.parametrize("path", PROJECT_PROFILES, ids=lambda p: p.parent.name + "/" + p.name)
def test_every_profile_of_the_project_reads(path):
    # read, and resolved to an aircraft whose model file exists, with a maximum take-off mass (where it gives one)
    # above the model's empty mass: a profile that names no flyable aircraft, or a mass it cannot carry, fails
    read_profile(path)
    name = path.parent.name if path.name == "takeoff.toml" else path.stem
    profile = get_profile(name)
    assert profile.profile_file == path and Path(profile.model_file).is_file()
    if profile.mtow_kg is not None and profile.empty_mass_kg is not None:
        assert profile.mtow_kg > profile.empty_mass_kg


def test_the_docs_list_the_profile_keys_from_the_code():
    # the profile page asks for the table by its marker; the site puts in the code's own (docs/hooks.py)
    assert "<!-- generated: profile-keys -->" in docs_site.source("commands/profile.md")
    assert keys_markdown() in docs_site.page("commands/profile.md")


def test_the_c172_profiles_keep_their_numbers():
    # the numbers the profiles held when they were Python (and the baseline holds with them)
    c172m, c172p, c172x = get_profile("c172m"), get_profile("c172p"), get_profile("c172x")
    assert c172m.mass_pointmasses == (4,) and c172m.signed_ballast and c172m.technique == "c172m"
    assert c172m.mtow_kg == pytest.approx(2300.0 * 0.45359237)
    assert c172p.mass_pointmasses == (1,) and c172p.flap_cmd_norm == pytest.approx(1.0 / 3.0)
    assert c172p.mtow_kg == pytest.approx(2400.0 * 0.45359237) and c172p.technique == "c172p"
    assert c172p.script_parameters["takeoff/pitch-kp-per-deg"] == 0.1
    assert c172x.mass_pointmasses == (5, 4, 3, 2)
    assert get_profile("c172_roll").initialize == "reset_runway"


def _bad(tmp_path, text):
    path = tmp_path / "takeoff.toml"
    path.write_text(text)
    with pytest.raises(ProfileError) as err:
        read_profile(path)
    assert str(path) in str(err.value)
    return str(err.value)


@pytest.mark.parametrize("text, message", [
    ('[aircraft]\npilot = "generic"\nmtow_stone = 3\n', "[aircraft] mtow_stone: wrong unit 'stone' for mtow"),
    ('[aircraft]\npilot = "generic"\nmtow = 1000\n', "[aircraft] mtow: a unit is missing (give mtow_kg or mtow_lb)"),
    ('[aircraft]\npilot = "generic"\nwingspan_m = 11\n', "[aircraft] wingspan_m: unknown key"),
    ('[aircraft]\npilot = "robot"\n', "[aircraft] pilot: expected one of own, generic"),
    ('[aircraft]\npilot = "generic"\nmtow_kg = -5\n', "[aircraft] mtow: must be > 0"),
    ('[aircraft]\npilot = "generic"\nmass_pointmasses = [1.5]\n', "[aircraft] mass_pointmasses: expected a list"),
    ('[aircraft]\npilot = "generic"\n[technique]\nliftoff_kias = 50\n', "[technique] at_50ft: missing"),
    ('[aircraft]\npilot = "generic"\n[technique]\nflaps_cmd_norm = 2\n',
     "[technique] flaps_cmd_norm: must lie in [0, 1]"),
    ('[aircraft]\npilot = "generic"\n[pilot]\nrudder_sense = 2\n', "[pilot] rudder_sense: expected +1 or -1"),
    ('[aircraft]\npilot = "generic"\n[engine]\nx = 1\n', "unknown section(s) [engine]"),
    ('[aircraft]\npilot = "generic"\n[set]\n"takeoff/vr-kcas" = 1\n', "[set] takeoff/vr-kcas: not a model property"),
    ('[aircraft\n', "not valid TOML"),
    ('[aircraft]\npilot = "generic"\n[technique]\nstall_ratios = [1.3, 1.1]\n', "[technique] stall_ratios: expected "),
    ('[aircraft]\npilot = "generic"\n[technique]\nstall_ratios = "regulation"\n',
     "[technique] stall_ratios: expected "),
    ('[aircraft]\npilot = "generic"\n[technique]\nstall_ratios = "document"\nmanual = "c172m"\n',
     "[technique] stall_ratios: give one of manual, the speeds, or stall_ratios"),
])
def test_a_bad_profile_names_the_key_and_the_file(tmp_path, text, message):
    assert message in _bad(tmp_path, text)


def test_an_unknown_aircraft_lists_those_found():
    with pytest.raises(ValueError, match=r"unknown aircraft 'b747'; found: .*c172_roll, c172m.*c182.*pa28"):
        find_aircraft("b747")
    found = known_aircraft()
    assert found[:2] == ["c172_roll", "c172m"]           # the project's first, then the package's
    assert {"c172p", "c172r", "c182", "pa28", "c310", "737", "global5000"} <= set(found)
    # the package's non-aircraft (a ball, a bomb, a balloon: no engine or no gear) are not listed
    assert not {"ball", "mk82", "weather-balloon"} & set(found)
    with pytest.raises(ValueError, match=r"aircraft ball .*has no engine"):
        get_profile("ball")


def test_help_lists_the_aircraft_and_one_default():
    from harness.cli import DEFAULT_AIRCRAFT, build_parser
    assert DEFAULT_AIRCRAFT == "c172m"
    parser = build_parser()
    sub = next(a for a in parser._actions if hasattr(a, "choices") and isinstance(a.choices, dict))
    for name in ("run", "compare", "whatif", "limit"):
        action = next(a for a in sub.choices[name]._actions if "--aircraft" in a.option_strings)
        # None on the parser: with --script the script names the aircraft; else each command takes c172m
        assert action.default is None and "(default c172m)" in action.help, name
        assert "c182" in action.help and "c172_roll" in action.help, name


def _own_folder(tmp_path, drop):
    """A copy of c172p's folder under another name, with one section of its file removed."""
    root = tmp_path / "mine"
    shutil.copytree(PACKAGE_ROOT / "aircraft" / "c172p", root / "my172")
    (root / "my172" / "c172p.xml").rename(root / "my172" / "my172.xml")
    tree = ET.parse(root / "my172" / "my172.xml")
    for element in tree.getroot().findall(drop):
        tree.getroot().remove(element)
    tree.write(root / "my172" / "my172.xml")
    return root


@pytest.mark.parametrize("drop, missing", [("propulsion", "has no engine (no <propulsion>)"),
                                           ("ground_reactions", "has no landing gear (no <ground_reactions>)")])
def test_an_aircraft_folder_without_engine_or_gear_exits_2_naming_it(tmp_path, drop, missing):
    root = _own_folder(tmp_path, drop)
    code, _out, err = _cli("profile", "my172", "--aircraft-root", str(root))
    assert code == 2 and missing in err and "my172" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_a_bad_profile_beside_the_aircraft_exits_2_naming_key_and_file(tmp_path):
    root = _own_folder(tmp_path, "nothing")
    (root / "my172" / "takeoff.toml").write_text('[aircraft]\npilot = "generic"\nmtow_kts = 3\n')
    code, _out, err = _cli("run", "--aircraft", "my172", "--aircraft-root", str(root), "--out", str(tmp_path / "o"))
    assert code == 2 and "mtow_kts: wrong unit 'kts'" in err and str(root / "my172" / "takeoff.toml") in err
    assert "Traceback" not in err


@pytest.mark.jsbsim
def test_profile_prints_each_value_with_its_source():
    code, out, err = _cli("profile", "c172p")
    assert code == 0, err
    lines = {line.split()[0]: line for line in out.splitlines()[1:] if line.strip()}
    assert "file " in lines["mtow"] and str(REPO / "profiles" / "c172p.toml") in lines["mtow"]
    assert "measured:" in lines["takeoff/rudder-sense"] and "-1.0" in lines["takeoff/rudder-sense"]
    assert "measured:" in lines["takeoff/steer-sense"] and "1.0" in lines["takeoff/steer-sense"]
    assert "default" in lines["signed_ballast"]
    assert "model files" in out and "measured: the loaded CG" in out


def test_profile_in_the_manuals_units():
    # c172m's profile gives its MTOW as 2300 lb (the 172M POH): in lb it is that again, the international
    # pound (0.45359237 kg) there and back; lengths and areas by the international foot (0.3048 m)
    code, si, err = _cli("profile", "c172m")
    assert code == 0, err
    code, us, err = _cli("profile", "c172m", "--units", "us")
    assert code == 0, err
    row = {s: {line.split("  ")[1].strip(): line for line in text.splitlines()[1:]} for s, text in (("si", si),
                                                                                                   ("us", us))}
    assert "2300.0 lb" in row["us"]["mtow"] and "1043.26 kg" in row["si"]["mtow"]
    span_m = float(row["si"]["span"].split()[1])
    assert float(row["us"]["span"].split()[1]) == pytest.approx(span_m / 0.3048, abs=1e-3)
    assert "ft^2" in row["us"]["wing area"] and "kt CAS" in row["us"]["lift-off speed at the loaded mass"]


@pytest.mark.jsbsim
def test_profile_prints_the_measured_stall_for_stall_ratio_speeds():
    # profiles/global5000.toml: no manual speeds; the document's multiples of the model's stall speed
    code, out, err = _cli("profile", "global5000")
    assert code == 0, err
    assert "C_L,max at the take-off flaps" in out and "measured: C_L,max" in out and "flaps 15 deg" in out
    assert "1.12 and 1.23 x the stall speed, the document's" in out


@pytest.mark.jsbsim
def test_the_probe_finds_the_senses_that_were_typed_by_hand():
    # measured on c172p at 16 kt when they were typed: +0.3 rudder -2.2 deg/s of yaw, +0.3 steering +7.9 deg/s;
    # c172x's rudder also turns the nose left for a positive input
    from harness.sim.flight.session import Session
    for name, rudder, steer in (("c172p", -1.0, 1.0), ("c172x", -1.0, None)):
        session = Session(name)
        assert session.pilot_parameters["takeoff/rudder-sense"] == rudder
        if steer is not None:
            assert session.pilot_parameters["takeoff/steer-sense"] == steer
        session.close()


@pytest.mark.jsbsim
def test_the_start_height_is_the_lowest_wheel_touching():
    # statics of a level attitude: the CG stands above the ground by its height over the lowest contact
    # point, read here from the model file's <location> (inches) and the loaded CG
    from harness.sim.flight.session import Session
    session = Session("c172p")
    z = []
    for contact in ET.parse(PACKAGE_ROOT / "aircraft" / "c172p" / "c172p.xml").getroot().iter("contact"):
        if contact.get("type") == "BOGEY":
            z.append(float(contact.find("location/z").text))
    cg_z = session.fdm["inertia/cg-z-in"]
    assert session.measured["start_height_ft"][0] == pytest.approx((cg_z - min(z)) / 12.0, abs=1e-3)
    session.close()


@pytest.mark.jsbsim
def test_skids_and_wing_tips_are_not_wheels():
    # c182 has six BOGEY contacts: its three wheels carry the weight at rest, the tail skid and the
    # wing tips carry nothing
    from harness.sim.flight.session import Session
    session = Session("c182")
    assert [c.name for c in session.xml.contacts] == ["NOSE", "LEFT_MAIN", "RIGHT_MAIN"]
    assert session.model.mu == pytest.approx(0.02)
    session.close()
