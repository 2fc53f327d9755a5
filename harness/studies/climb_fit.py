"""The manual's climb table as a second source of ``harness calibrate`` (``--climb``): the leaned gain y.

A climb table gives the steady rate of climb at full throttle and the climb speed over altitude and
temperature, flaps up: the excess power (T - D) v / W. Flown with the constants fitted on the take-off row
(k_T, v_R, theta_R or q_R) and the engine audit's lapse, the rows at and below the manual's leaning altitude
(3000 ft: full rich) and the rows above it (leaned for maximum rpm) see different engines, and the table tells
them apart where the model cannot: JSBSim's piston engine makes as much power at full rich as leaned up to about
3000 ft, a real one does not (``harness.sim.model.calibration``, constant 4). So the table determines one constant:

- **y, the leaned gain** (``leaned_gain``), from the rows flown leaned alone: the minimax of their rate-of-climb
  errors [%] over y, a bounded scalar minimisation (Brent's method, ``scipy.optimize.minimize_scalar``).

Nothing else is fitted on it. The full-rich rows respond to no constant of the climb fit; flown with the
constants of the take-off row they check what those give in the climb (k_T and the base's drag), and are
reported as such. The take-off row must be flown full rich (at or below the leaning altitude), so that y does not
move it: the two fits are then independent and neither is run again.

The rows are flown as ``harness validate --climb`` flies them (``harness.reconcile.climb_check``): each a climb
started in the air below its altitude, its rate against the table's at the height flown.
"""
from __future__ import annotations

import hashlib
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from scipy.optimize import minimize_scalar

from harness.reconcile import climb_check
from harness.sim import units
from harness.sim.model.calibration import Calibration
from harness.sim.model.technique import Technique
from harness.sim.record.climb import AIR_START_BELOW_FT, measure_climb_from_air

#: y's bounds [-]: from leaning costing a fifth of the power to its gaining 30 %, far beyond any engine's
BOUNDS = (-0.2, 0.3)
#: Brent's stop: y within this [-]
XATOL = 5e-4
MAX_EVALUATIONS = 40
#: the error a row counts with where its climb did not hold its speed: no climb at all [%]
FAILED_PCT = -100.0


def leaned_rows(rows: pd.DataFrame, lean_above_m: float) -> np.ndarray:
    """Which rows of a climb table are flown leaned: their climb starts above the manual's leaning altitude
    (``measure_climb_from_air`` starts ``AIR_START_BELOW_FT`` below the row and leans as on a runway there)."""
    start_m = rows["pressure_altitude_m"].to_numpy(float) - AIR_START_BELOW_FT * units.FT_M
    return start_m > lean_above_m


def fly_rows(name: str, aircraft_root: Path, cal: Calibration, rows: pd.DataFrame,
             flown: Sequence[climb_check.Payload], table: pd.DataFrame | None = None) -> pd.DataFrame:
    """Each row climbed with ``cal`` in one session: ``measured_at_ft``, ``table_roc_fpm``, ``jsbsim_roc_fpm`` and
    ``roc_error_pct`` as ``harness validate --climb`` gives them, and ``failed`` (why, or ""). A climb that does
    not hold its speed (too little power at a trial's constants) has no rate: NaN, its error ``FAILED_PCT``.
    ``table``: the whole table the rows are of, in which the rate at the height flown is taken (default ``rows``)."""
    from harness.sim.flight.session import Session
    table = rows if table is None else table
    out = []
    with Session(name, aircraft_root=aircraft_root, calibration=cal) as session:
        for r, (h_m, oat_c, v_mps, mass_kg, flaps) in zip(rows.itertuples(), flown, strict=True):
            base = {"weight_lb": r.weight_lb, "pressure_altitude_ft": r.pressure_altitude_ft, "oat_c": r.oat_c}
            try:
                m = measure_climb_from_air(session, h_m, oat_c, v_mps, mass_kg=mass_kg, flap_cmd_norm=flaps)
            except RuntimeError as exc:
                out.append({**base, "measured_at_ft": np.nan, "table_roc_fpm": r.rate_of_climb_mps * climb_check.FPM,
                            "jsbsim_roc_fpm": np.nan, "roc_error_pct": FAILED_PCT, "failed": str(exc)})
                continue
            at_ft = r.pressure_altitude_ft + m["h_mean_m"] / units.FT_M
            table_mps, _ = climb_check.table_rate_at(table, r, at_ft)
            out.append({**base, "measured_at_ft": at_ft, "table_roc_fpm": table_mps * climb_check.FPM,
                        "jsbsim_roc_fpm": m["roc_mps"] * climb_check.FPM,
                        "roc_error_pct": 100.0 * (m["roc_mps"] / table_mps - 1.0), "failed": ""})
    return pd.DataFrame(out)


def fit_leaned_gain(name: str, aircraft_root: Path, cal: Calibration, tables: Sequence[str | Path],
                    technique: Technique | None, lean_above_m: float,
                    progress: Callable[[str], None] | None = None,
                    max_evaluations: int = MAX_EVALUATIONS) -> tuple[float, dict[str, Any]]:
    """y fitted on the leaned rows of the climb ``tables`` with the take-off constants ``cal``; (y, the record's
    ``climb`` section). ValueError where no row is flown leaned (the table then determines nothing)."""
    rows = climb_check.read_tables(tables)
    flown, notes = climb_check.payloads(name, rows, technique, aircraft_root)
    leaned = leaned_rows(rows, lean_above_m)
    if not leaned.any():
        raise ValueError(f"--climb: no row of {', '.join(map(str, tables))} starts its climb above "
                         f"{lean_above_m / units.FT_M:.0f} ft, where the manual leans: the table determines no "
                         "constant")
    history: list[tuple[float, float]] = []
    # a trial flies the leaned rows alone: y does not act on the others (the final flight below flies them all);
    # the table's rate at the height flown is interpolated in the whole table
    fitting = [p for p, on in zip(flown, leaned, strict=True) if on]

    def worst(y: float) -> float:
        got = fly_rows(name, aircraft_root, replace(cal, leaned_gain=float(y)), rows[leaned], fitting, rows)
        value = float(np.max(np.abs(got["roc_error_pct"].to_numpy())))
        history.append((float(y), value))
        if progress:
            progress(f"  climb {len(history):3d}: y {y:+.4f} -> worst leaned row {value:.2f} %")
        return value

    result = minimize_scalar(worst, bounds=BOUNDS, method="bounded",
                             options={"xatol": XATOL, "maxiter": max_evaluations})
    y = float(result.x)
    got = fly_rows(name, aircraft_root, replace(cal, leaned_gain=y), rows, flown)
    failed = got[got["failed"] != ""]
    if len(failed):
        r = failed.iloc[0]
        raise RuntimeError(f"the climb fit's best y {y:+.4f} leaves {len(failed)} row(s) without a steady climb "
                           f"({r['pressure_altitude_ft']:g} ft, {r['oat_c']:g} C: {r['failed']})")
    got = got.drop(columns=["failed"])
    got["fitted"] = leaned
    got["note"] = notes
    errors = got["roc_error_pct"].to_numpy()
    section = {
        "tables": [{"file": str(t), "sha256": hashlib.sha256(Path(t).read_bytes()).hexdigest()} for t in tables],
        "sources": sorted(set(rows["source"])),
        "fitted": ["leaned_gain"],
        "leaned_gain": y,
        "what_it_is": "y: the power leaning for maximum rpm gains over full rich, on the indicated power of an "
                      "engine the manual's technique has leaned (1 + y); JSBSim's mixture table gives none below "
                      "about 3000 ft",
        "method": "minimax of the leaned rows' rate-of-climb errors [%] over y, Brent's bounded method "
                  "(scipy.optimize.minimize_scalar); each row a climb from the air as harness validate --climb "
                  "flies it",
        "lean_above_ft": lean_above_m / units.FT_M,
        "bounds": list(BOUNDS), "xatol": XATOL, "evaluations": len(history), "converged": bool(result.success),
        "worst_fitted_pct": float(np.max(np.abs(errors[leaned]))),
        "worst_not_fitted_pct": float(np.max(np.abs(errors[~leaned]))) if (~leaned).any() else None,
        "not_fitted": "the rows flown full rich respond to no constant of the climb fit: they check what the "
                      "take-off row's constants give in the climb",
        "rows": [{k: (bool(v) if k == "fitted" else v) for k, v in r.items()}
                 for r in got.to_dict(orient="records")],
    }
    return y, section
