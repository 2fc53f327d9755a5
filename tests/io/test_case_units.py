"""A case in the manual's units (``harness.io.case_units``): each key taken into its SI key where it is given.

Sources: the international foot (0.3048 m) and avoirdupois pound (0.453 592 37 kg), the international knot
(1852 m/h), F = 9/5 C + 32, 1 inHg = 3386.389 Pa; QNH as ICAO Doc 8168 defines the altimeter setting (the
standard setting, 1013.25 hPa, makes the pressure altitude the elevation), checked against the ISA pressure law
inverted numerically here.
"""
import json

import clirun
import pytest
from scipy.optimize import brentq

from analytic.atmosphere import pressure_pa
from harness.io.case_units import to_si
from harness.studies.grid import parse_grid


def test_each_key_in_a_manuals_unit_gives_its_si_key():
    si = to_si({"mass_lb": 2300.0, "headwind_kt": 10.0, "oat_f": 59.0, "pressure_altitude_ft": 1000.0,
                "surface": "grass"})
    assert si == {"mass_kg": pytest.approx(2300 * 0.45359237), "headwind_mps": pytest.approx(10 * 1852 / 3600),
                  "oat_c": pytest.approx(15.0), "pressure_altitude_m": pytest.approx(304.8), "surface": "grass"}


def test_the_field_elevation_and_qnh_give_the_pressure_altitude():
    # the standard setting: the pressure altitude is the elevation
    assert to_si({"field_elevation_ft": 5000.0, "qnh_hpa": 1013.25})["pressure_altitude_m"] == pytest.approx(1524.0)
    # 10 hPa below standard at a sea-level field: the ISA altitude of 1003.25 hPa, found by inverting the ISA law
    expected = brentq(lambda h: float(pressure_pa(h)) - 100_325.0, 0.0, 500.0, xtol=1e-9)
    got = to_si({"field_elevation_m": 0.0, "qnh_hpa": 1003.25})["pressure_altitude_m"]
    assert got == pytest.approx(expected, abs=1e-6) and 80.0 < got < 85.0      # about 27 ft per hPa
    # 29.92 inHg is 1013.2 hPa: within 2 ft of the elevation
    assert to_si({"field_elevation_ft": 5000.0, "qnh_inhg": 29.92})["pressure_altitude_m"] == pytest.approx(
        1524.0, abs=0.6)


@pytest.mark.parametrize("keys, why", [
    ({"mass_lb": 2300.0, "mass_kg": 1000.0}, "mass_lb: also given as mass_kg"),
    ({"field_elevation_ft": 5000.0}, "field_elevation_ft: give qnh_hpa or qnh_inhg with it"),
    ({"qnh_hpa": 1013.0}, "qnh_hpa: give field_elevation_ft with it"),
    ({"field_elevation_ft": 0.0, "qnh_hpa": 10.0}, "qnh_pa: must lie in"),
    ({"field_elevation_ft": 0.0, "qnh_hpa": 1013.0, "pressure_altitude_m": 0.0}, "not both"),
    ({"headwind_kt": "10"}, "headwind_kt: must be a number"),
])
def test_a_key_given_twice_or_alone_is_refused_by_name(keys, why):
    with pytest.raises(ValueError, match=why):
        to_si(keys)


def test_a_grid_in_a_manuals_unit_is_its_si_axis():
    axes = parse_grid(["headwind_kt=0,10", "pressure_altitude_ft=0:4000:2000"])
    assert axes == {"headwind_mps": [0.0, pytest.approx(10 * 1852 / 3600)],
                    "pressure_altitude_m": [0.0, pytest.approx(609.6), pytest.approx(1219.2)]}
    with pytest.raises(ValueError, match=r"--grid oat_f: 200 .* lies outside the physical range"):
        parse_grid(["oat_f=200"])
    with pytest.raises(ValueError, match="headwind_mps is given twice"):
        parse_grid(["headwind_kt=0", "headwind_mps=1"])


def test_hand_takes_the_manuals_units_from_set_a_case_file_and_python(tmp_path):
    """The same case three ways, in kt, lb and ft through --set, a case file and harness.hand, against SI."""
    import harness
    si = ["--set", f"headwind_mps={10 * 1852 / 3600!r}", "--set", f"mass_kg={2300 * 0.45359237!r}",
          "--set", f"pressure_altitude_m={1500 * 0.3048!r}"]
    want = json.loads(clirun.run(["hand", *si, "--json"]).stdout)["methods"]
    us = ["--set", "headwind_kt=10", "--set", "mass_lb=2300", "--set", "pressure_altitude_ft=1500"]
    assert json.loads(clirun.run(["hand", *us, "--json"]).stdout)["methods"] == want
    case = tmp_path / "case.toml"
    case.write_text("headwind_kt = 10\nmass_lb = 2300\npressure_altitude_ft = 1500\n")
    assert json.loads(clirun.run(["hand", "--case", str(case), "--json"]).stdout)["methods"] == want
    frame = harness.hand(headwind_kt=10, mass_lb=2300, pressure_altitude_ft=1500)
    assert list(frame["s_m"]) == pytest.approx([want[m]["s_m"] for m in frame["method"]])
