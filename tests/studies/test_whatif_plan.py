"""A what-if planned before anything flies: a grid given as values is checked as the command's text is, and
every rule of a sample refuses with the option named, no JSBSim.

Sources: the grid's and the sample's rules as docs/commands/whatif.md states them; the international foot
(0.3048 m, the unit's definition) for an axis in a manual's unit.
"""
import math

import numpy as np
import pandas as pd
import pytest

from harness.studies.grid import grid_axes, parse_grid
from harness.studies.sampling import parse_samples
from harness.studies.whatif_plan import failed_cases, plan_whatif

LIMITS = {"mass_kg": (700.0, 1600.0), "headwind_mps": (-25.0, 25.0), "v_lof_mps": (20.0, 40.0)}


def _no_limits():
    raise AssertionError("the aircraft's limits were asked for, with no mass, wind or rotation speed given")


@pytest.mark.parametrize("as_values, as_text", [
    ({"oat_c": [0, 20, 40]}, ["oat_c=0,20,40"]),
    ({"oat_c": "0:40:20"}, ["oat_c=0:40:20"]),
    ({"surface": ["concrete", "grass"], "mass_kg": [900.0, 1000.0]}, ["surface=concrete,grass",
                                                                       "mass_kg=900,1000"]),
    ({"pressure_altitude_ft": [0, 2000]}, ["pressure_altitude_ft=0,2000"]),
    ({"density_altitude_m": np.array([0.0, 1500.0])}, ["density_altitude_m=0,1500"]),
])
def test_a_grid_of_values_gives_the_axes_its_text_gives(as_values, as_text):
    assert grid_axes(as_values) == parse_grid(as_text)


def test_an_axis_in_feet_is_its_si_axis():
    assert grid_axes({"pressure_altitude_ft": [1000]}) == {"pressure_altitude_m": [pytest.approx(304.8)]}


@pytest.mark.parametrize("grid, message", [
    ({"oat_c": ["warm"]}, "--grid oat_c: values must be numbers"),
    ({"oat_c": [True, 20]}, "--grid oat_c: values must be numbers"),
    ({"oat_c": [math.nan]}, "--grid oat_c: values must be finite"),
    ({"oat_c": [20, 20]}, "--grid oat_c: 20 is given twice"),
    ({"oat_c": []}, "--grid oat_c: no values"),
    ({"mu": [1.5]}, "--grid mu: 1.5 lies outside the physical range 0..1"),
    ({"surface": ["tarmac"]}, "--grid surface: unknown surface(s) tarmac"),
    ({"wingspan_m": [10]}, "--grid wingspan_m: not a grid key"),
    ({"pressure_altitude_m": [0], "pressure_altitude_ft": [1000]}, "given twice (in two units)"),
    ({}, "--grid: give at least one axis"),
])
def test_a_bad_value_is_refused_naming_its_axis(grid, message):
    with pytest.raises(ValueError) as refused:
        grid_axes(grid)
    assert message in str(refused.value)


def test_a_grid_plans_its_cases_without_asking_the_aircraft_unless_a_bounded_key_is_given():
    plan = plan_whatif(grid_axes({"oat_c": [0, 40], "surface": ["concrete", "grass"]}), {"mass_kg": 1000.0},
                       lambda: LIMITS)
    assert len(plan.cases) == 4 and plan.label_keys == ["oat_c", "surface"] and plan.dists is None
    assert [keys["mass_kg"] for _, keys in plan.cases] == [1000.0] * 4
    plan = plan_whatif({"oat_c": [0.0]}, {}, _no_limits)
    assert plan.cases == [({"oat_c": 0.0}, {"oat_c": 0.0})]


@pytest.mark.parametrize("axes, fixed, message", [
    ({"mass_kg": [900.0, 2000.0]}, {}, "--grid mass_kg: 2000 lies outside the range this aircraft can fly"),
    ({"oat_c": [0.0]}, {"headwind_mps": 30.0}, "--set headwind_mps: 30 lies outside"),
])
def test_a_mass_or_wind_the_aircraft_cannot_fly_is_refused_before_anything_flies(axes, fixed, message):
    with pytest.raises(ValueError) as refused:
        plan_whatif(axes, fixed, lambda: LIMITS)
    assert message in str(refused.value)


def test_a_sample_is_drawn_on_every_cell_and_named_by_its_index():
    dists = parse_samples(["oat_c=uniform(0,40)"])
    plan = plan_whatif({"surface": ["concrete", "grass"]}, {}, lambda: LIMITS, dists=dists, samples=3, seed=1)
    assert len(plan.cases) == 6 and plan.samples == 3
    assert plan.label_keys == ["surface", "sample", "oat_c"]
    assert [given["sample"] for given, _ in plan.cases] == [0, 1, 2, 0, 1, 2]
    assert all(0.0 <= keys["oat_c"] <= 40.0 for _, keys in plan.cases)
    again = plan_whatif({"surface": ["concrete", "grass"]}, {}, lambda: LIMITS, dists=dists, samples=3, seed=1)
    assert again.cases == plan.cases                       # the same seed, the same samples


@pytest.mark.parametrize("axes, fixed, dists, samples, message", [
    ({}, {}, None, None, "--grid or --sample: give at least one axis"),
    ({}, {}, ["oat_c=uniform(0,40)"], None, "--samples: give the number of samples N"),
    ({"oat_c": [0.0]}, {}, ["oat_c=uniform(0,40)"], 4, "--sample oat_c: also given by --grid"),
    ({"density_altitude_m": [0.0]}, {}, ["oat_c=uniform(0,40)"], 4, "a density-altitude grid fixes"),
    ({}, {"surface": "grass"}, ["mu=uniform(0.02,0.1)"], 4, "mu and surface both given"),
    ({}, {}, ["oat_c=uniform(0,40)"], 0, "--samples: a whole number of at least 1"),
    ({}, {}, ["oat_c=uniform(0,40)"], 2.5, "--samples: a whole number of at least 1"),
    ({}, {}, ["oat_c=uniform(0,40)"], 200_000, "--samples: 200000 cases, more than 100000"),
    ({}, {}, ["mass_kg=uniform(500,900)"], 8, "--sample mass_kg: "),
])
def test_every_rule_of_a_sample_refuses_naming_the_option(axes, fixed, dists, samples, message):
    with pytest.raises(ValueError) as refused:
        plan_whatif(axes, fixed, lambda: LIMITS, dists=parse_samples(dists) if dists else None, samples=samples)
    assert message in str(refused.value)


def test_the_failed_cases_are_those_that_failed_or_did_not_lift_off():
    frame = pd.DataFrame({"oat_c": [0.0, 0.0, 40.0, 20.0], "method": ["jsbsim_liftoff", "eq5", "jsbsim_liftoff",
                                                                      "failed"],
                          "status": ["ok", "ok", "no lift-off in 60 s", "JSBSim crashed"]})
    assert failed_cases(frame, ["oat_c"]) == [("oat_c = 40.0", "no lift-off in 60 s"),
                                              ("oat_c = 20.0", "JSBSim crashed")]
