"""The reconciliation report from Python (``harness.write_report``; ``harness.report`` is the package of its
sections)."""
from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from harness.runner.executor import CASE_TIMEOUT_S

if TYPE_CHECKING:

    from harness.report.core import Report


# -- the report ------------------------------------------------------------------------------------------------
def write_report(out: str | Path, *, aircraft: Iterable[str] | None = None, processes: int | None = None,
           case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
           use_cache: bool = True, units: str = "si") -> Report:
    """Build the reconciliation report of the default case matrix and write it to ``out`` (``make report``).

    Writes ``out/report.html``, ``report.md`` and ``cases.csv``; returns the ``Report`` (its ``results``, the
    flights of the matrix; ``answer``, the table the page opens with; ``failed``; ``explanation``).

    Parameters
    ----------
    out
        the folder written
    aircraft
        the stock aircraft of the class section (default: the report's own list)
    processes
        worker processes (default: all cores)
    case_timeout_s
        wall-clock limit of one case [s]
    use_cache
        read a flight flown before with the same files, case and code from the cache
    units
        "si" or "us": the page's tables and figures and the CSV files' distances, speeds, masses and forces
        (``harness.io.output_units``)
    """
    from harness.report.aircraft_classes import CLASS_AIRCRAFT
    from harness.report.build import build_report
    from harness.report.render import write_report
    from harness.sim.model.aircraft import get_profile
    names = tuple(aircraft) if aircraft is not None else CLASS_AIRCRAFT
    if aircraft is not None and not names:
        raise ValueError("aircraft: give one or more aircraft names")
    for a in names:
        get_profile(a, aircraft_root)
    rep = build_report(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root,
                       class_aircraft=names, use_cache=use_cache, units=units)
    write_report(rep, out, units, keep_rendered=True)      # written as built: its rendered files may be kept
    return rep
