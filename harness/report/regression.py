"""The matrix against the committed nightly baseline: the rows that moved beyond its tolerances."""
from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from analytic import registry
from analytic.registry import registry_ids
from harness.sim.model.aircraft import REPO_ROOT

if TYPE_CHECKING:
    from harness.report.core import Report

BASELINE = REPO_ROOT / "results" / "baseline" / "cases.csv"
TITLE = "Regression against the committed baseline (results/baseline/cases.csv)"
KEY_COLUMNS = ["aircraft", "surface", "headwind_kt", "method", "thrust_model"]


def report_methods() -> tuple[str, ...]:
    """JSBSim's two events and every registered method: the rows the regression holds to the baseline."""
    return ("jsbsim_v_lof_crossing", "jsbsim_liftoff", *registry_ids())


def baseline_matrix(baseline_path: str | Path) -> pd.DataFrame:
    """The matrix group of the nightly baseline (long: one row per case x figure) as report rows,
    with each row's tolerance on s and t from the baseline's ``tolerances.toml``."""
    from harness.regression.suite import load_tolerances, tolerance_for
    path = Path(baseline_path)
    base = pd.read_csv(path)
    if "figure" not in base.columns:
        raise ValueError(f"{path}: not a nightly baseline (no column 'figure')")
    tolerances = load_tolerances(path.parent / "tolerances.toml")
    m = base[base.group == "matrix"].copy()
    given = m["given"].map(json.loads)
    m["surface"] = given.map(lambda g: g.get("surface"))
    m["headwind_kt"] = given.map(lambda g: float(g.get("headwind_kt", 0.0)))
    name = m["figure"].str.rsplit(".", n=1).str[0]
    m["quantity"] = m["figure"].str.rsplit(".", n=1).str[1]
    m["method"] = name.str.replace(r"\(.*\)$", "", regex=True)
    m["thrust_model"] = np.where(name.str.contains("(", regex=False), name.str.extract(r"\((.*)\)$")[0], "jsbsim")
    m = m[m.quantity.isin(["s_m", "t_s"])]
    m["tol"] = [tolerance_for(tolerances, "matrix", f, path.parent / "tolerances.toml").width(v)
                for f, v in zip(m["figure"], m["value"], strict=True)]
    wide = m.pivot_table(index=KEY_COLUMNS, columns="quantity", values=["value", "tol"], sort=False)
    wide.columns = [q if kind == "value" else f"tol_{q}" for kind, q in wide.columns]
    return wide.reset_index()


def regression_table(cases: pd.DataFrame, baseline_path: str | Path) -> tuple[pd.DataFrame | None, str]:
    """Differences of s_m and t_s against the nightly baseline's matrix group beyond its tolerances.

    Returns (DataFrame of the rows that moved, appeared or vanished, a sentence), or
    (None, sentence) when there is no baseline.
    """
    if not Path(baseline_path).exists():
        return None, (f"No baseline at {baseline_path}; `harness nightly --update-baseline --reason TEXT` "
                      "writes one.")
    base = baseline_matrix(baseline_path)
    # what the report computes (the nightly has more events), for the cases this report flew
    base = base[base.method.isin(report_methods())]
    flown = cases[["aircraft", "surface", "headwind_kt"]].drop_duplicates()
    base = base.merge(flown, on=["aircraft", "surface", "headwind_kt"])
    mine = cases[cases.method != "failed"]
    merged = mine.merge(base, on=KEY_COLUMNS, how="outer", suffixes=("", "_baseline"), indicator=True)
    merged["ds_m"] = merged["s_m"] - merged["s_m_baseline"]
    merged["dt_s"] = merged["t_s"] - merged["t_s_baseline"]
    # a method added since the baseline was written has no rows in it yet: said, not counted (as the nightly does)
    unbaselined = (merged["_merge"] == "left_only") & merged["method"].map(registry.is_added).astype(bool)
    moved = merged[~unbaselined & ((merged["_merge"] != "both") | (merged["ds_m"].abs() > merged["tol_s_m"])
                                   | (merged["dt_s"].abs() > merged["tol_t_s"]))]
    merged = merged[~unbaselined]
    added = sorted(set(mine.loc[mine.method.map(registry.is_added).astype(bool), "method"]))
    later = (f" The rows of {', '.join(added)} (a method added beside the document's) are not in the baseline yet: "
             "`harness nightly --update-baseline` takes them in." if added else "")
    table = moved[[*KEY_COLUMNS, "s_m_baseline", "s_m", "ds_m", "t_s_baseline", "t_s", "dt_s"]].copy()
    table.insert(len(KEY_COLUMNS), "change", moved["_merge"].map(
        {"both": "moved", "left_only": "new", "right_only": "gone"}).astype(str))
    if len(table) == 0:
        return table, (f"All {len(merged)} rows agree with the committed baseline (`harness nightly`'s) within "
                       "its tolerances (results/baseline/tolerances.toml)." + later)
    return table, (f"{len(table)} of {len(merged)} rows differ from the committed baseline by more than its "
                   "tolerances (results/baseline/tolerances.toml)." + later)



def add(rep: Report, frame: pd.DataFrame, baseline: str | Path) -> None:
    regression, sentence = regression_table(frame, baseline)
    rep.tables[TITLE] = regression if regression is not None else pd.DataFrame()
    rep.notes[TITLE] = sentence
    rep.regression = sentence
