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
from harness.report.core import (
    BUILTIN,
    document_of,
    find_case,
    jsbsim_s,
    jsbsim_t,
    matched_of,
    method_s,
    method_t,
)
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


#: ``section11_table``'s columns as printed
SECTION11_HEADERS = {"method": "method", "document_s_m": "document [m]", "a_s_m": "this project, m-file model (a) [m]",
                     "a_minus_document_m": "(a) - document [m]", "a_t_s": "(a) t [s]",
                     "b_s_m": "matched to JSBSim c172_roll (b) [m]", "b_t_s": "(b) t [s]"}


def section11_table(results: Sequence[CaseResult]) -> pd.DataFrame:
    """The document's printed ground rolls beside this project's, and each method's time to v_LOF [s].

    The document prints no times; the times here are this project's, (a) and (b), and JSBSim's.
    Columns (``SECTION11_HEADERS``): ``method`` (the row as printed), ``document_s_m``, ``a_s_m`` and
    ``a_t_s`` (the m-file model), ``a_minus_document_m``, ``b_s_m`` and ``b_t_s`` (matched to JSBSim).
    """
    r = find_case(results, *BUILTIN)
    rows = []
    for method, label in (("eq15", "Eq. (15) estimate"), ("eq5", "Eq. (5)"), ("eq23", "Eq. (23)"),
                          ("euler", "Euler, Table 3"), ("ode", "numerical integration (ODE)")):
        doc = DOCUMENT_CLOSED_FORM_M.get(method, DOCUMENT_NUMERICAL_M[("concrete", 0.0)] if method == "ode" else np.nan)
        a = method_s(r, method, "document")
        rows.append({"method": label, "document_s_m": doc, "a_s_m": a, "a_minus_document_m": a - doc,
                     "a_t_s": method_t(r, method, "document"), "b_s_m": method_s(r, method, "jsbsim"),
                     "b_t_s": method_t(r, method, "jsbsim")})
    rows.append({"method": "flight manual (POH)", "document_s_m": POH_M[("concrete", 0.0)]})
    rows.append({"method": "JSBSim c172_roll, to the v_LOF crossing", "b_s_m": jsbsim_s(r), "b_t_s": jsbsim_t(r)})
    rows.append({"method": "JSBSim c172_roll, to lift-off", "b_s_m": jsbsim_s(r, "liftoff"),
                 "b_t_s": jsbsim_t(r, "liftoff")})
    return pd.DataFrame(rows, columns=list(SECTION11_HEADERS))


#: the sources of Bild 7's distances: (column, header)
BILD7_SOURCES = (("document", "document"), ("ode_a", "project ODE (a)"), ("jsbsim_c172_roll", "JSBSim c172_roll"),
                 ("jsbsim_c172p", "JSBSim c172p"), ("poh", "POH"))
#: ``bild7_tables``'s distances as printed
BILD7_DISTANCE_HEADERS = {"headwind_kt": "headwind [kt] (50 % counted)",
                          **{f"{surface}_{source}_s_m": f"{surface}: {header} [m]" for surface in ("concrete", "grass")
                             for source, header in BILD7_SOURCES}}
#: ``bild7_tables``'s grass add-on and ratios as printed
BILD7_RATIO_HEADERS = {"headwind_kt": "headwind [kt] (50 % counted)",
                       "grass_add_document_pct": "grass add-on: document [%]",
                       "grass_add_ode_a_pct": "grass add-on: project (a) [%]",
                       "grass_add_jsbsim_c172_roll_pct": "grass add-on: JSBSim c172_roll [%]",
                       "grass_add_poh_pct": "grass add-on: POH [%]",
                       "ratio_document": "ratio to no wind: document", "ratio_ode_a": "ratio: project (a)",
                       "ratio_jsbsim_c172_roll": "ratio: JSBSim c172_roll", "ratio_poh": "ratio: POH",
                       "eq12_document": "Eq. (12): document", "eq12_evaluated": "Eq. (12): evaluated"}


def bild7_tables(results: Sequence[CaseResult]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Bild 7 per headwind: the distances (``BILD7_DISTANCE_HEADERS``), and the grass add-on and the ratios to no
    wind (``BILD7_RATIO_HEADERS``: the ratios and Eq. (12) on the rows with wind)."""
    def ode_a(surface: str, w: float) -> float:
        return method_s(find_case(results, "c172_roll", surface, w), "ode", "document")

    def jsbsim(surface: str, w: float) -> float:
        return jsbsim_s(find_case(results, "c172_roll", surface, w))

    dist, ratio = [], []
    for w in HEADWINDS_KT:
        row = {"headwind_kt": w}
        for surface in ("concrete", "grass"):
            row[f"{surface}_document_s_m"] = DOCUMENT_NUMERICAL_M[(surface, w)]
            row[f"{surface}_ode_a_s_m"] = ode_a(surface, w)
            row[f"{surface}_jsbsim_c172_roll_s_m"] = jsbsim(surface, w)
            row[f"{surface}_jsbsim_c172p_s_m"] = jsbsim_s(find_case(results, "c172p", surface, w))
            row[f"{surface}_poh_s_m"] = POH_M[(surface, w)]
        dist.append(row)
    for w in HEADWINDS_KT:
        row = {"headwind_kt": w, "grass_add_document_pct": DOC_GRASS_ADD[w]}
        for source, get in (("ode_a", ode_a), ("jsbsim_c172_roll", jsbsim)):
            row[f"grass_add_{source}_pct"] = 100.0 * (get("grass", w) / get("concrete", w) - 1.0)
        row["grass_add_poh_pct"] = 100.0 * (POH_M[("grass", w)] / POH_M[("concrete", w)] - 1.0)
        if w > 0:
            row["ratio_document"] = DOC_RATIO[w]
            row["ratio_ode_a"] = ode_a("concrete", w) / ode_a("concrete", 0.0)
            row["ratio_jsbsim_c172_roll"] = jsbsim("concrete", w) / jsbsim("concrete", 0.0)
            row["ratio_poh"] = POH_RATIO[w]
            row["eq12_document"] = DOC_EQ12[w]
            row["eq12_evaluated"] = float(eq12_wind_ratio(regulatory_wind_mps(w * units.KT_MPS), 28.6))
        ratio.append(row)
    return (pd.DataFrame(dist, columns=list(BILD7_DISTANCE_HEADERS)),
            pd.DataFrame(ratio, columns=list(BILD7_RATIO_HEADERS)))



def wind_paragraph(ratio: pd.DataFrame) -> str | None:
    """Wind: the document's, this project's, JSBSim's and the POH's ratios to no wind, against Eq. (12)."""
    rows = ratio[ratio["headwind_kt"] > 0]
    if rows.empty or rows["ratio_jsbsim_c172_roll"].isna().any():
        return None

    def series(column: str) -> str:
        return "/".join(f"{v:.2f}" for v in rows[column])

    winds = "/".join(f"{w:g}" for w in rows["headwind_kt"])
    jsb, eq12, proj = rows["ratio_jsbsim_c172_roll"], rows["eq12_evaluated"], rows["ratio_ode_a"]
    m_file = "more" if (proj < eq12).all() else "less" if (proj > eq12).all() else "about as much"
    jsbsim = "more" if (jsb < eq12).all() else "less" if (jsb > eq12).all() else "about as much"
    return (f"Wind ({winds} kt, half counted): the ground roll falls to {series('ratio_document')} of its "
            f"no-wind value in the document, {series('ratio_ode_a')} with this project's m-file model, "
            f"{series('ratio_jsbsim_c172_roll')} in JSBSim c172_roll and {series('ratio_poh')} in the POH; Eq. (12), "
            f"which keeps the excess thrust unchanged, gives {series('eq12_evaluated')} (the document prints "
            f"{series('eq12_document')}). The m-file model gains {m_file} from wind than Eq. (12): its efficiency "
            f"rises with the airspeed in J while its denominator holds the ground speed. JSBSim's propeller, which "
            f"sees only airspeed, gains {jsbsim} than Eq. (12).")



SECTION11 = "Section 11: the document's example against this project"
BILD7_DISTANCES = "Bild 7: ground roll with wind (50 % counted) on concrete and grass"
BILD7_RATIOS = "Bild 7: grass add-on and ratios to no wind"
TABLE3 = "Table 3: Euler layout, built-in case (a), first and last rows"


def add_tables(rep: Report, results: Sequence[CaseResult]) -> None:
    """Section 11 and Bild 7, from the matrix's c172_roll and c172p cases."""
    rep.tables[SECTION11] = section11_table(results)
    rep.headers[SECTION11] = SECTION11_HEADERS
    dist, ratio = bild7_tables(results)
    rep.tables[BILD7_DISTANCES] = dist
    rep.headers[BILD7_DISTANCES] = BILD7_DISTANCE_HEADERS
    rep.tables[BILD7_RATIOS] = ratio
    rep.headers[BILD7_RATIOS] = BILD7_RATIO_HEADERS


def add_builtin_notes(rep: Report, builtin: CaseResult) -> None:
    """Section 11's mean airspeed and thrust, and Table 3, for the built-in case."""
    document, matched = document_of(builtin), matched_of(builtin)
    mean_a = document.forces(document.v_mean_air_mps - document.headwind_mps)
    mean_b = matched.forces(matched.v_mean_air_mps - matched.headwind_mps)
    rep.notes[SECTION11] = (
        f"Mean airspeed of Eq. (7): document {document_value('mean_airspeed', 'eq7'):g} m/s, this project "
        f"{float(document.v_mean_air_mps):.2f} m/s. "
        f"Mean thrust at v_av: document {document_value('mean_thrust', 'mfile'):g} N, "
        f"m-file model {float(mean_a.thrust_n):.0f} N, JSBSim's propeller "
        f"{float(mean_b.thrust_n):.0f} N. The ground roll s_G ends at v_LOF (document section 3); JSBSim "
        f"lifts off later, after rotating at v_R = v_LOF.")
    table3 = euler_table(document, dt_s=EULER_DT_S)
    rep.tables[TABLE3] = pd.concat([table3.head(5), table3.tail(3)])
    rep.notes[TABLE3] = (
        f"dt = {EULER_DT_S} s, {len(table3) - 1} steps; interpolated s_G = {table3.attrs['s_G_m']:.2f} m, "
        f"t_LOF = {table3.attrs['t_LOF_s']:.2f} s.")
