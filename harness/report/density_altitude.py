"""Density altitude: c172m from sea level to 8000 ft at ISA and ISA+20, JSBSim and the hand methods."""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from analytic import LABELS, atmosphere
from harness.presentation import figures
from harness.report.core import series_column, series_header
from harness.sim import units
from harness.studies import whatif
from harness.studies.grid import GridCase

if TYPE_CHECKING:
    from harness.report.core import Report
    from harness.runner.worker import Flight

DENSITY_ALTITUDE = "Density altitude: c172m from sea level to 8000 ft at ISA and ISA+20, JSBSim and the hand methods"
AIRCRAFT = "c172m"
DA_PRESSURE_ALTITUDES_FT = (0, 2000, 4000, 6000, 8000)
DA_ISA_OFFSETS_K = (0.0, 20.0)
DENSITY_ALTITUDE_TIME = "Density altitude: the time to v_LOF and to lift-off, c172m, JSBSim and the hand methods"
INDEX = ["isa_offset_k", "pressure_altitude_ft", "density_altitude_m"]
#: the distance table's series (``core.series_column``): JSBSim's events, the hand methods (b) and (a)
DISTANCE_SERIES = (("jsbsim_liftoff", None), ("jsbsim_screen_50ft", None), ("jsbsim_v_lof_crossing", None),
                   ("ode", "b"), ("euler", "b"), ("eq23", "b"), ("eq5", "b"), ("ode", "a"), ("eq23", "a"), ("eq5", "a"))
#: the time table's series
TIME_SERIES = (("jsbsim_liftoff", None), ("jsbsim_v_lof_crossing", None), ("ode", "b"), ("euler", "b"), ("eq23", "b"),
               ("eq5", "b"), ("ode", "a"), ("euler", "a"), ("eq23", "a"), ("eq5", "a"))


def headers(series: Sequence[tuple[str, str | None]], quantity: str) -> dict[str, str]:
    """``_pivot``'s columns as printed: ``INDEX`` as they are, each series by its name and unit (``ode (b) [m]``;
    the quantity is in the title)."""
    unit = "[m]" if quantity == "s_m" else "[s]"
    return {**{c: c for c in INDEX},
            **{series_column(m, tag, quantity): f"{series_header(m, tag)} {unit}" for m, tag in series}}


def _pivot(frame: pd.DataFrame, quantity: str, series: Sequence[tuple[str, str | None]]) -> pd.DataFrame:
    """One row per point flown, one column per JSBSim event and hand method (b), (a): ``quantity`` s_m or t_s.

    Columns: ``INDEX``, then ``series_column(method, tag, quantity)`` of each series flown (``headers``).
    """
    jsbsim = [m for m, tag in series if tag is None]
    keep = frame[frame.method.isin([*jsbsim, "eq5", "eq23", "euler", "ode"])]
    method = keep.method.astype(str)         # a what-if's words are categories, which do not add
    keep = keep.assign(column=np.where(method.str.startswith("jsbsim"), method + f"_{quantity}",
                                       method + np.where(keep.thrust_model == "jsbsim", "_b", "_a") + f"_{quantity}"))
    table = keep.pivot_table(index=INDEX, columns="column", values=quantity, sort=False).reset_index()
    table["density_altitude_m"] = table["density_altitude_m"].round(1) + 0.0     # no negative zero at sea level
    return table[[c for c in headers(series, quantity) if c in table.columns]]


def _cases() -> list[GridCase]:
    """(given, run keys) per point: ISA and ISA+20 K at each pressure altitude."""
    out = []
    for offset in DA_ISA_OFFSETS_K:
        for pa_ft in DA_PRESSURE_ALTITUDES_FT:
            pa = pa_ft * units.FT_M
            keys = {"pressure_altitude_m": pa, "oat_c": float(atmosphere.isa_temperature_c(pa)) + offset}
            out.append(({"isa_offset_k": offset, "pressure_altitude_ft": pa_ft}, keys))
    return out


def flights(aircraft_root: str | Path | None = None) -> list[Flight]:
    """What ``add`` flies, for a flight plan."""
    return whatif.flights(AIRCRAFT, _cases(), aircraft_root=aircraft_root)


def add(rep: Report, processes: int | None, case_timeout_s: float, aircraft_root: str | Path | None) -> None:
    """c172m (the real aeroplane) over pressure altitude at ISA and ISA+20 K: the trend, in the main report."""
    frame = whatif.run_cases(AIRCRAFT, _cases(), processes=processes, case_timeout_s=case_timeout_s,
                             aircraft_root=aircraft_root)
    for _, row in frame[frame.method == "failed"].iterrows():
        rep.failed.append((f"c172m PA {row.pressure_altitude_ft} ft ISA{row.isa_offset_k:+g}", row.status))
    rep.frames["density_altitude"] = (frame, ["isa_offset_k", "pressure_altitude_ft"])
    rep.tables[DENSITY_ALTITUDE] = _pivot(frame, "s_m", DISTANCE_SERIES)
    rep.headers[DENSITY_ALTITUDE] = headers(DISTANCE_SERIES, "s_m")
    rep.notes[DENSITY_ALTITUDE] = (
        "The hand methods end at c172m's v_R (the matched thrust (b) is each run's own), so they "
        "compare with JSBSim's v_LOF crossing; JSBSim's lift-off and 50 ft are the flight-manual figures. Above "
        "3000 ft each run leans for maximum rpm. c172m was fitted on the chart's sea-level row alone; its rows "
        "above sea level, which nothing was fitted to, check this trend in the sheet section.")
    rep.tables[DENSITY_ALTITUDE_TIME] = _pivot(frame, "t_s", TIME_SERIES)
    rep.headers[DENSITY_ALTITUDE_TIME] = headers(TIME_SERIES, "t_s")
    rep.notes[DENSITY_ALTITUDE_TIME] = (
        "Seconds from brake release, the same runs: JSBSim's to its v_LOF crossing and to lift-off, each hand "
        "method's to v_LOF.")
    rep.figures["density_altitude"] = (
        "Distance against density altitude, c172m at ISA and ISA+20 K: JSBSim and the hand methods, "
        "(b) matched thrust solid, (a) the document's dotted.",
        figures.distance_vs_density_altitude(frame, "c172m, 1043 kg, concrete, no wind", labels=LABELS,
                                             system=rep.units))
