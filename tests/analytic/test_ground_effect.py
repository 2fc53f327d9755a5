"""The ground-effect laws: the document's Eq. (10) and the lifting-line law c172m flies.

Sources: Wieselsberger's fit of Prandtl's biplane interference factor (NACA TM 77, 1922;
Roskam, Airplane Design VI, Eq. 10.13), an independent published form of the same theory;
the far-field limit of the Trefftz-plane integral (a closed form, derived in the test);
Eq. (10) of the reference document; and the model files, which must carry the law's table.
"""
import re
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from analytic import aero
from analytic.inputs import build_case

REPO = Path(__file__).resolve().parents[2]


def wieselsberger_phi(hb):
    # NACA TM 77 / Roskam Eq. (10.13): sigma = (1 - 1.32 h/b) / (1.05 + 7.4 h/b), 0.033 <= h/b <= 0.25
    return 1.0 - (1.0 - 1.32 * hb) / (1.05 + 7.4 * hb)


def test_lifting_line_law_is_wieselsberger_fit_of_prandtls_factor_over_its_range():
    hb = np.linspace(0.033, 0.25, 40)
    diff = aero.ground_effect_factor_lifting_line(hb, 1.0) - wieselsberger_phi(hb)
    assert np.max(np.abs(diff)) < 1.5e-3     # a two-constant fit: 0.0013 at most


def test_lifting_line_law_has_converged_at_its_default_nodes():
    hb = np.geomspace(0.02, 20.0, 25)
    assert np.max(np.abs(aero.ground_effect_factor_lifting_line(hb, 1.0)
                         - aero.ground_effect_factor_lifting_line(hb, 1.0, nodes=400))) < 1.0e-5


def test_lifting_line_far_field_is_the_image_doublets():
    # far from the ground the mutual term is (1/g^2) int Gamma dy int -eta Gamma' d eta = (pi/4)^2 / (2h/b)^2
    # against D_self = pi^2/2: 1 - phi -> (b/h)^2 / 32
    for hb in (20.0, 50.0):
        assert 1.0 - aero.ground_effect_factor_lifting_line(hb, 1.0) == pytest.approx(1.0 / (32.0 * hb ** 2), rel=0.01)


@settings(max_examples=50, deadline=None)
@given(st.floats(0.02, 10.0), st.floats(1.0001, 3.0))
def test_phi_rises_with_height_towards_one_and_lifting_line_is_stronger_than_eq10(hb, factor):
    # a wing further from the ground feels less of it; the lifting-line law reduces the induced
    # drag more than Eq. (10) at every height above h/b = 0.05 (at 0.02 Eq. 10 is the stronger)
    low, high = aero.ground_effect_factor_lifting_line(np.array([hb, hb * factor]), 1.0)
    assert 0.0 < low < high < 1.0
    if hb >= 0.05:
        assert low < aero.ground_effect_factor(hb, 1.0)


def test_c172_wing_height_gets_a_third_of_the_ground_effect_from_eq10():
    # the airframe's AERORP stands 1.8 m above the ground on a span of 10.97 m (metrics.xml, fsG.m):
    # h/b = 0.164; Eq. (10): 1 - phi = 0.127; lifting line (= Wieselsberger here): 0.345
    eq10 = aero.ground_effect_factor(1.8, 10.97)
    lifting = aero.ground_effect_factor_lifting_line(1.8, 10.97)
    assert 1.0 - eq10 == pytest.approx(0.127, abs=0.002)
    assert 1.0 - lifting == pytest.approx(1.0 - wieselsberger_phi(1.8 / 10.97), abs=0.001)
    assert (1.0 - eq10) / (1.0 - lifting) == pytest.approx(0.37, abs=0.02)


def test_a_case_names_its_law_and_an_unknown_one_is_refused_by_name():
    doc = build_case().case
    assert doc.ground_effect == "eq10"
    assert doc.phi == pytest.approx(aero.ground_effect_factor(1.8, 10.97))
    ll = build_case(ground_effect="lifting-line").case
    assert ll.phi == pytest.approx(aero.ground_effect_factor_lifting_line(1.8, 10.97))
    with pytest.raises(ValueError, match="ground_effect: unknown law 'image'"):
        build_case(ground_effect="image")
    with pytest.raises(ValueError, match="ground_effect: expected a name"):
        build_case(ground_effect=1.0)


def _polar_table():
    xml = (REPO / "aircraft" / "c172_roll" / "polar.xml").read_text()
    body = re.search(r"<!-- lifting-line table: begin -->(.*?)<!-- lifting-line table: end -->", xml, re.S).group(1)
    return np.array([[float(x) for x in line.split()] for line in body.strip().splitlines()])


def test_the_model_files_table_is_the_law_and_jsbsims_interpolation_of_it_holds():
    sys.path.insert(0, str(REPO / "aircraft" / "c172_roll"))
    try:
        from ground_effect_table import table_rows
    finally:
        sys.path.pop(0)
    table = _polar_table()
    assert np.allclose(table, np.array(table_rows()), atol=1.0e-6), \
        "rerun aircraft/c172_roll/ground_effect_table.py --write"
    # JSBSim interpolates the rows linearly; between them it stays within 0.001 of the law
    fine = np.geomspace(table[0, 0], table[-1, 0], 2000)
    assert np.max(np.abs(np.interp(fine, table[:, 0], table[:, 1])
                         - aero.ground_effect_factor_lifting_line(fine, 1.0))) < 1.0e-3


@pytest.mark.jsbsim
@pytest.mark.parametrize("aircraft, law", [("c172_roll", "eq10"), ("c172m", "lifting-line")])
def test_each_model_flies_its_law_on_the_runway_and_in_the_climb(aircraft, law):
    # c172_roll is the document's aeroplane (Eq. 10), c172m the real one (lifting line): the
    # phi each run records is its law's at the wing height it had, within the table's 0.001
    from harness.sim.flight.session import Session
    session = Session(aircraft)
    df = session.run({}).timehistory
    assert session.model.polar.ground_effect == law
    expected = aero.ground_effect(law, df["h_wing_m"].to_numpy(), session.model.span_m)
    assert np.max(np.abs(df["phi_ground"].to_numpy() - expected)) < 1.0e-3
    assert df["h_wing_m"].max() / session.model.span_m > 1.0      # the record reaches beyond ground effect
    session.close()
