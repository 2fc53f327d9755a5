"""The document's own example against this project: section 11's ground rolls, Bild 7's wind and grass,
Table 3's Euler layout (the built-in case, c172_roll on concrete without wind)."""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from analytic import euler_table
from analytic.wind import eq12_wind_ratio, regulatory_wind_mps
from harness.io.reference import document_table, document_value
from harness.reconcile.matrix import DOCUMENT_CLOSED_FORM_M, DOCUMENT_NUMERICAL_M, HEADWINDS_KT, POH_M
from harness.report.core import BUILTIN, find_case, jsbsim_s, jsbsim_t, method_s, method_t
from harness.sim import units

if TYPE_CHECKING:
    from harness.reconcile.matrix import CaseResult
    from harness.report.core import Report

EULER_DT_S = 0.05
EULER_STEPS_S = (0.4, 0.2, 0.1, 0.05, 0.025, 0.0125)
#: Bild 7 of the document: its ratios to no wind and Eq. (12) as printed (reference/document_figures.csv)
DOC_RATIO = {w: v for (_, w), v in document_table("wind_ratio", "numerical").items()}
DOC_EQ12 = {w: v for (_, w), v in document_table("wind_ratio", "eq12").items()}
POH_RATIO = {w: v for (_, w), v in document_table("wind_ratio", "poh").items()}
DOC_GRASS_ADD = {w: v for (_, w), v in document_table("grass_add_pct", "numerical").items()}


def section11_table(results: Sequence[CaseResult]) -> pd.DataFrame:
    """The document's printed ground rolls beside this project's, and each method's time to v_LOF [s].

    The document prints no times; the times here are this project's, (a) and (b), and JSBSim's.
    """
    r = find_case(results, *BUILTIN)
    rows = []
    for method, label in (("eq15", "Eq. (15) estimate"), ("eq5", "Eq. (5)"), ("eq23", "Eq. (23)"),
                          ("euler", "Euler, Table 3"), ("ode", "numerical integration (ODE)")):
        doc = DOCUMENT_CLOSED_FORM_M.get(method, DOCUMENT_NUMERICAL_M[("concrete", 0.0)] if method == "ode" else np.nan)
        a = method_s(r, method, "document")
        rows.append({"method": label, "document [m]": doc, "this project, m-file model (a) [m]": a,
                     "(a) - document [m]": a - doc, "(a) t [s]": method_t(r, method, "document"),
                     "matched to JSBSim c172_roll (b) [m]": method_s(r, method, "jsbsim"),
                     "(b) t [s]": method_t(r, method, "jsbsim")})
    rows.append({"method": "flight manual (POH)", "document [m]": POH_M[("concrete", 0.0)]})
    rows.append({"method": "JSBSim c172_roll, to the v_LOF crossing",
                 "matched to JSBSim c172_roll (b) [m]": jsbsim_s(r), "(b) t [s]": jsbsim_t(r)})
    rows.append({"method": "JSBSim c172_roll, to lift-off",
                 "matched to JSBSim c172_roll (b) [m]": jsbsim_s(r, "liftoff"), "(b) t [s]": jsbsim_t(r, "liftoff")})
    return pd.DataFrame(rows)


def bild7_tables(results: Sequence[CaseResult]) -> tuple[pd.DataFrame, pd.DataFrame]:
    dist, ratio = [], []
    for w in HEADWINDS_KT:
        row = {"headwind [kt] (50 % counted)": w}
        for surface in ("concrete", "grass"):
            row[f"{surface}: document [m]"] = DOCUMENT_NUMERICAL_M[(surface, w)]
            row[f"{surface}: project ODE (a) [m]"] = method_s(find_case(results, "c172_roll", surface, w), "ode",
                                                              "document")
            row[f"{surface}: JSBSim c172_roll [m]"] = jsbsim_s(find_case(results, "c172_roll", surface, w))
            row[f"{surface}: JSBSim c172p [m]"] = jsbsim_s(find_case(results, "c172p", surface, w))
            row[f"{surface}: POH [m]"] = POH_M[(surface, w)]
        dist.append(row)
    for w in HEADWINDS_KT:
        row = {"headwind [kt] (50 % counted)": w, "grass add-on: document [%]": DOC_GRASS_ADD[w]}
        for tag, get in (("project (a)",
                          lambda s, w_: method_s(find_case(results, "c172_roll", s, w_), "ode", "document")),
                         ("JSBSim c172_roll", lambda s, w_: jsbsim_s(find_case(results, "c172_roll", s, w_)))):
            row[f"grass add-on: {tag} [%]"] = 100.0 * (get("grass", w) / get("concrete", w) - 1.0)
        row["grass add-on: POH [%]"] = 100.0 * (POH_M[("grass", w)] / POH_M[("concrete", w)] - 1.0)
        if w > 0:
            row["ratio to no wind: document"] = DOC_RATIO[w]
            row["ratio: project (a)"] = (method_s(find_case(results, "c172_roll", "concrete", w), "ode", "document")
                                         / method_s(find_case(results, "c172_roll", "concrete", 0.0), "ode",
                                                    "document"))
            row["ratio: JSBSim c172_roll"] = (jsbsim_s(find_case(results, "c172_roll", "concrete", w))
                                              / jsbsim_s(find_case(results, "c172_roll", "concrete", 0.0)))
            row["ratio: POH"] = POH_RATIO[w]
            row["Eq. (12): document"] = DOC_EQ12[w]
            row["Eq. (12): evaluated"] = float(eq12_wind_ratio(regulatory_wind_mps(w * units.KT_MPS), 28.6))
        ratio.append(row)
    return pd.DataFrame(dist), pd.DataFrame(ratio)



def wind_paragraph(ratio: pd.DataFrame) -> str | None:
    """Wind: the document's, this project's, JSBSim's and the POH's ratios to no wind, against Eq. (12)."""
    rows = ratio[ratio["headwind [kt] (50 % counted)"] > 0]
    if rows.empty or rows["ratio: JSBSim c172_roll"].isna().any():
        return None

    def series(column: str) -> str:
        return "/".join(f"{v:.2f}" for v in rows[column])

    winds = "/".join(f"{w:g}" for w in rows["headwind [kt] (50 % counted)"])
    jsb, eq12, proj = rows["ratio: JSBSim c172_roll"], rows["Eq. (12): evaluated"], rows["ratio: project (a)"]
    m_file = "more" if (proj < eq12).all() else "less" if (proj > eq12).all() else "about as much"
    jsbsim = "more" if (jsb < eq12).all() else "less" if (jsb > eq12).all() else "about as much"
    return (f"Wind ({winds} kt, half counted): the ground roll falls to {series('ratio to no wind: document')} of its "
            f"no-wind value in the document, {series('ratio: project (a)')} with this project's m-file model, "
            f"{series('ratio: JSBSim c172_roll')} in JSBSim c172_roll and {series('ratio: POH')} in the POH; Eq. (12), "
            f"which keeps the excess thrust unchanged, gives {series('Eq. (12): evaluated')} (the document prints "
            f"{series('Eq. (12): document')}). The m-file model gains {m_file} from wind than Eq. (12): its efficiency "
            f"rises with the airspeed in J while its denominator holds the ground speed. JSBSim's propeller, which "
            f"sees only airspeed, gains {jsbsim} than Eq. (12).")



SECTION11 = "Section 11: the document's example against this project"
BILD7_DISTANCES = "Bild 7: ground roll with wind (50 % counted) on concrete and grass"
BILD7_RATIOS = "Bild 7: grass add-on and ratios to no wind"
TABLE3 = "Table 3: Euler layout, built-in case (a), first and last rows"


def add_tables(rep: Report, results: Sequence[CaseResult]) -> None:
    """Section 11 and Bild 7, from the matrix's c172_roll and c172p cases."""
    rep.tables[SECTION11] = section11_table(results)
    dist, ratio = bild7_tables(results)
    rep.tables[BILD7_DISTANCES] = dist
    rep.tables[BILD7_RATIOS] = ratio


def add_builtin_notes(rep: Report, builtin: CaseResult) -> None:
    """Section 11's mean airspeed and thrust, and Table 3, for the built-in case."""
    mean_a = builtin.document.forces(builtin.document.v_mean_air_mps - builtin.document.headwind_mps)
    mean_b = builtin.matched.forces(builtin.matched.v_mean_air_mps - builtin.matched.headwind_mps)
    rep.notes[SECTION11] = (
        f"Mean airspeed of Eq. (7): document {document_value('mean_airspeed', 'eq7'):g} m/s, this project "
        f"{float(builtin.document.v_mean_air_mps):.2f} m/s. "
        f"Mean thrust at v_av: document {document_value('mean_thrust', 'mfile'):g} N, "
        f"m-file model {float(mean_a.thrust_n):.0f} N, JSBSim's propeller "
        f"{float(mean_b.thrust_n):.0f} N. The ground roll s_G ends at v_LOF (document section 3); JSBSim "
        f"lifts off later, after rotating at v_R = v_LOF.")
    table3 = euler_table(builtin.document, dt_s=EULER_DT_S)
    rep.tables[TABLE3] = pd.concat([table3.head(5), table3.tail(3)])
    rep.notes[TABLE3] = (
        f"dt = {EULER_DT_S} s, {len(table3) - 1} steps; interpolated s_G = {table3.attrs['s_G_m']:.2f} m, "
        f"t_LOF = {table3.attrs['t_LOF_s']:.2f} s.")
