"""The hand methods from Python: one case by every method, your own methods beside the document's, frames in
the manual's units (``harness.hand``, ``harness.register_method``, ``harness.in_units``)."""
from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import pandas as pd

if TYPE_CHECKING:

    pass


# -- hand methods of your own ------------------------------------------------------------------------------------
def register_method(method: Callable[..., Any], *, id: str | None = None, label: str | None = None,
                    source: str | None = None, role: str = "hand", replace: bool = False) -> Any:
    """Add a hand method beside the document's: ``hand``, ``compare``, ``whatif``, ``validate``, ``limit``,
    ``write_report`` and the nightly list it from then on.

    Parameters
    ----------
    method
        ``method(case) -> GroundRoll | (s_m, t_s)``: a function of one ``analytic.Takeoff`` (every field SI,
        named with its unit) returning the distance [m] and time [s] from brake release to v_LOF; it may
        broadcast over a sweep of cases (fields that are arrays), else it is called case by case. Or an
        ``analytic.HandMethod``.
    id, label, source
        its name in every frame and file (letters, digits, ``_``), how tables name it, and where it is
        published; by default the function's name (its ``label`` and ``source`` attributes where it has them)
        and its docstring's first line
    role
        "hand" (default), "estimate" or "reference"
    replace
        replace a method of yours registered before under the same id

    Returns
    -------
    analytic.HandMethod
        what was registered. A method that raises, or answers NaN, a figure that is not positive or the
        wrong shape fails for that case only: its rows say "failed" with the reason, the others report.
    """
    from analytic import registry
    return registry.register(method, id=id, label=label, source=source, role=role, replace=replace)


def unregister_method(method_id: str) -> None:
    """Remove a method ``register_method`` added.

    Parameters
    ----------
    method_id
        its id [-] (the document's methods cannot be removed: ValueError)
    """
    from analytic import registry
    registry.unregister(method_id)


def _load_published_methods() -> None:
    import warnings

    from harness.reconcile.added_methods import load_entry_points
    for line in load_entry_points():
        warnings.warn(line, stacklevel=2)


_load_published_methods()


# -- one case by the hand methods -----------------------------------------------------------------------------
def hand(*, regulatory_wind: bool = False, units: str = "si", **case: Any) -> pd.DataFrame:
    """Every hand method of the reference document (and any registered) on one case: a DataFrame, one row per
    method.

    Parameters
    ----------
    regulatory_wind
        count 50 % of a headwind and 150 % of a tailwind (JAR-OPS 1.530(c)(6)) first
    units
        "si" (default) or "us": ``s_ft`` [ft] in place of ``s_m`` (``in_units``)
    **case
        the case keys of ``harness keys`` (``mass_kg``, ``pressure_altitude_m``, ``oat_c``, ``mu`` or
        ``surface``, ``headwind_mps``, ...); the m-file's C172 where a key is not given

    Returns
    -------
    DataFrame
        ``method`` (``analytic.METHODS``: Eq. (5) closed form, Eq. (15) estimate, Eq. (23) log formula,
        Table 3 Euler, the adaptive ODE like the m-file's ode23 and the DOP853 reference), ``label``, ``s_m``
        the ground roll to v_LOF [m] and ``t_s`` its time [s]. A case that cannot reach v_LOF raises ValueError;
        an added method that fails has NaN and a warning naming it.
    """
    import warnings

    from analytic import LABELS, registry
    from harness.io.case_units import to_si
    from harness.io.output_units import check_units
    from harness.io.output_units import in_units as convert
    from harness.reconcile.hand import hand_results
    check_units(units)             # an unknown system refused before anything runs
    _, results, _ = hand_results(to_si(case), regulatory_wind)
    for line in registry.take_failures():
        warnings.warn(line, stacklevel=2)
    rows = [{"method": m, "label": LABELS[m], "s_m": float(r.s_m), "t_s": float(r.t_s)} for m, r in results.items()]
    return convert(pd.DataFrame(rows), units)


def in_units(frame: pd.DataFrame, units: str = "us") -> pd.DataFrame:
    """Any frame the API returns (``Comparison.table``, ``WhatIf.frame``, ``Validation.cells``, ...) in ``units``:
    "us" renames each SI column with its US unit and converts it (``_m`` to ``_ft``, ``_kg`` to ``_lb``, ``_mps``
    to ``_kt``, ``_n`` to ``_lbf``; the international foot, pound and knot, standard gravity), "si" returns it.

    Parameters
    ----------
    frame
        columns named with their SI unit [m, kg, m/s, N]
    units
        "us" (default) or "si"
    """
    from harness.io.output_units import in_units as convert
    return convert(frame, units)
