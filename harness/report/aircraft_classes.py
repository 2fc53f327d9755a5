"""How far each hand method can be trusted, per aircraft class (``harness report --aircraft a,b,c``)."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic import LABELS, registry_ids
from harness.presentation import figures
from harness.reconcile import classes
from harness.report.bands import band

if TYPE_CHECKING:
    from harness.report.core import Report

CLASS_AIRCRAFT = ("c172_roll", "c172m", "c172p")
CLASS_TITLE = "How far each hand method can be trusted, per aircraft class: error bands against JSBSim's v_LOF crossing"


def add(rep: Report, aircraft: Sequence[str], processes: int | None, case_timeout_s: float,
        aircraft_root: str | Path | None) -> None:
    table, info, failed = classes.build(aircraft, processes, case_timeout_s, aircraft_root)
    rep.failed += failed
    if table.empty:
        return
    rep.tables[CLASS_TITLE] = shown(table)
    rep.notes[CLASS_TITLE] = (
        "Each aircraft at its take-off mass and speeds (" + "; ".join(
            f"{a}: {v['mass_kg']:.0f} kg, {v['mass_is']}, {v['speeds']}" for a, v in info.items())
        + ") on concrete and grass, no wind and a 10 kt headwind. The band is the smallest and largest error of "
        "the method's distance (and time) to v_LOF against JSBSim's over those cases: (b) with the run's own thrust, "
        "aerodynamics and friction, which isolates the method; (a) with the document's m-file propeller, which "
        "shows what a hand calculation without the aircraft's thrust data gives. (a) does not apply to a jet. "
        "The class is the model files' (engines, propeller or jet, its pitch) and the profile's wing.")
    rep.manual += class_paragraphs(table, info)
    rep.figures["class_bands"] = ("Each hand method's error band against JSBSim per aircraft: (b) thick, (a) thin.",
                                  figures.class_bands(table, LABELS))


def shown(table: pd.DataFrame) -> pd.DataFrame:
    """``classes.bands``'s table as printed: the method by its label, each band as text under its header."""
    out = pd.DataFrame({"aircraft": table["aircraft"], "class": table["class"],
                        # Python's round of the float, as the table always printed it
                        "mass [kg]": [round(float(m), 1) for m in table["mass_kg"]],
                        "method": table["method"].map(LABELS)})
    for tag in ("b", "a"):
        for quantity, what in (("ds", "distance"), ("dt", "time")):
            out[f"({tag}) {what} [%]"] = [band(lo, hi, missing="does not apply") for lo, hi in
                                          zip(table[f"{tag}_{quantity}_min_pct"], table[f"{tag}_{quantity}_max_pct"],
                                              strict=True)]
    return out


def class_paragraphs(table: pd.DataFrame, info: Mapping[str, Mapping[str, Any]]) -> list[str]:
    """One plain sentence per method: its band over every aircraft flown, (b) and (a)."""
    out: list[str] = []
    if table.empty:
        return out
    for method in registry_ids():
        mine = table[table.method == method]
        b = mine[["b_ds_min_pct", "b_ds_max_pct"]].to_numpy(dtype=float)
        a = mine[["a_ds_min_pct", "a_ds_max_pct"]].to_numpy(dtype=float)
        text = (f"{LABELS[method]}: with the run's thrust (b), {np.nanmin(b):+.1f} to {np.nanmax(b):+.1f} % from "
                f"JSBSim's distance to v_LOF over {len(mine)} aircraft")
        if np.isfinite(a).any():
            text += (f"; with the document's propeller model (a), {np.nanmin(a):+.1f} to {np.nanmax(a):+.1f} % "
                     f"(propeller aircraft only)")
        out.append(text + ".")
    return out
