"""The fit behind ``harness calibrate``: three constants of a base JSBSim aircraft on one row of a manual's chart.

The recipe of c172m, for any aircraft with a propeller: its base model flies the row's cells (one
weight, one pressure altitude, the chart's temperatures) with the manual's technique, and three constants
are fitted on the row alone (``harness.sim.model.calibration``):

1. k_T (``ct_factor``), the installed thrust over the isolated propeller's: a blade-element or table
   propeller neglects the blockage and scrubbing of the cowling and fuselage behind it;
2. v_R, the rotation speed: the manual gives the lift-off speed, not the speed at which the pilot starts
   to raise the nose;
3. q_R, the pilot's pitch rate in the rotation: the manual gives no figure for it.

The fit minimises the largest of the row's errors, each in units of its tolerance (ground roll 3 %, total
over 50 ft 5 %, and, where the chart prints it, the lift-off speed 1 kt): a minimax (Chebyshev) fit, because
the targets hold in every cell, by Nelder-Mead (``scipy.optimize.minimize``) from the neutral constants
(k_T 1, v_R the manual's lift-off speed, q_R 5 deg/s, about the generic pilot's ramp to 8 deg in 1.5 s)
within ``bounds``. These tolerances and the method are c172m's, so that the command run on c172m's
base reproduces c172m's constants: one recipe. A fit that does not converge within its evaluations raises
``FitFailed`` and nothing is written; a converged fit whose best point misses a tolerance is written, and
its record says so (``fit.within_tolerances``): it is what the base can do with three constants.

The record of a fit is ``harness.studies.calibration_record``'s; the folder the command writes is
``harness.studies.calibration_folder``'s.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import minimize

from analytic.aero import stall_speed_mps
from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
from harness.io.manual_chart import ManualChart
from harness.reconcile.validate import chart_kcas, model_stall
from harness.sim import units
from harness.sim.flight.session import Session
from harness.sim.model.aircraft import AircraftProfile, get_profile
from harness.sim.model.calibration import Calibration
from harness.sim.model.technique import Technique

#: the fit's tolerances: c172m's (its targets on the 172M chart's row, docs/accuracy.md), the weights of the minimax
TOLERANCE_GROUND, TOLERANCE_TOTAL, TOLERANCE_LIFTOFF_KT = 0.03, 0.05, 1.0
#: the neutral pitch rate [deg/s]: the generic pilot's ramp of 8 deg in 1.5 s, rounded
NEUTRAL_RATE_DEGPS = 5.0
#: the first simplex's steps from the start: k_T, v_R as a fraction of the lift-off speed, and the third
#: constant: q_R [deg/s] (the project's pilot) or theta_R [deg] (the generic pilot), by pilot kind
STEPS = (0.05, 0.05, 4.0)
STEPS_BY_PILOT = {"own": STEPS, "generic": (0.05, 0.05, 1.5)}
#: bounds: k_T; v_R as fractions of the manual's lift-off speed; q_R [deg/s] or theta_R [deg]
BOUNDS = ((0.5, 1.5), (0.7, 1.05), (1.0, 30.0))
BOUNDS_BY_PILOT = {"own": BOUNDS, "generic": (BOUNDS[0], BOUNDS[1], (2.0, 20.0))}
MAX_EVALUATIONS = 300
#: Nelder-Mead restarted from its best point at most this many times (``fit``)
MAX_RESTARTS = 3
#: Nelder-Mead's stop: the simplex within this of its best point, in the constants and in the worst error
XATOL, FATOL = 1e-3, 1e-3
NAMES = ("k_T", "v_R [kt CAS]", "q_R [deg/s]")
NAMES_BY_PILOT = {"own": NAMES, "generic": ("k_T", "v_R [kt CAS]", "theta_R [deg]")}


class FitFailed(RuntimeError):
    """The fit did not converge within its evaluations: one line saying so (exit 1, nothing written)."""


@dataclass(frozen=True)
class Row:
    """The chart row a calibration fits, SI, with the manual's lift-off speed in CAS where it prints one."""

    chart: ManualChart
    mass_kg: float
    pressure_altitude_m: float
    oat_c: np.ndarray
    ground_roll_m: np.ndarray
    total_50ft_m: np.ndarray
    liftoff_cas_mps: float | None
    how_liftoff: str


def chart_row(chart: ManualChart, technique: Technique) -> Row:
    """The chart as the one row a calibration fits: one weight, one pressure altitude (ValueError otherwise)."""
    cells = chart.cells
    for column, what in (("mass_kg", "weight"), ("pressure_altitude_m", "pressure altitude")):
        values = np.unique(cells[column].to_numpy(float))
        if values.size != 1:
            raise ValueError(f"{chart.path}: calibrate fits one row of a chart (one weight and one pressure "
                             f"altitude); it has {values.size} values of {what}")
    mass = float(cells["mass_kg"].iloc[0])
    liftoff, how = None, "the chart prints no lift-off speed: the fit has only the distances"
    if "liftoff_mps" in cells:
        v_kt = float(cells["liftoff_mps"].iloc[0]) / units.KT_MPS
        unit = "kias" if chart.speeds_kias else "kcas"
        # the technique's manual's airspeed calibration, as harness validate converts a chart's speeds
        kcas, taken = chart_kcas(v_kt, unit, technique, technique.flaps_deg)
        liftoff = kcas * units.KT_MPS
        how = taken or (f"{v_kt:g} KIAS = {kcas:.1f} KCAS through the {technique.manual} manual's airspeed "
                        f"calibration, flaps {technique.flaps_deg:g} deg" if unit == "kias" else f"{v_kt:g} KCAS")
    return Row(chart, mass, float(cells["pressure_altitude_m"].iloc[0]), cells["oat_c"].to_numpy(float),
               cells["ground_roll_m"].to_numpy(float), cells["total_50ft_m"].to_numpy(float), liftoff, how)



# -- flying the row --------------------------------------------------------------------------------------------
@dataclass
class Fit:
    """A calibration's fit: the row, the folder it flies as, and every evaluation."""

    name: str
    row: Row
    aircraft_root: Path
    liftoff_at_row_mps: float
    history: list[tuple[np.ndarray, float]] = field(default_factory=list)
    #: the pilot kind ([aircraft] pilot): which third constant is fitted (``harness.sim.model.calibration``)
    pilot: str = "own"
    #: the base engine's power-lapse correction, measured before the fit and flown by every trial
    power_lapse: tuple[tuple[float, float], ...] = ()
    #: the generic pilot's rotation attitude by weight (derived from the lift curve, not fitted)
    theta_rotate_shift: tuple[tuple[float, float], ...] = ()

    @property
    def names(self) -> tuple[str, str, str]:
        return NAMES_BY_PILOT[self.pilot]

    def constants(self, x: np.ndarray) -> Calibration:
        low, high = np.array(self.bounds()).T
        k_t, v_r_kt, third = (float(v) for v in np.clip(x, low, high))
        if self.pilot == "generic":         # theta_R fitted, q_R at its neutral value
            return Calibration(k_t, v_r_kt * units.KT_MPS, self.row.mass_kg, NEUTRAL_RATE_DEGPS, theta_rotate_deg=third,
                               theta_rotate_shift=self.theta_rotate_shift, power_lapse=self.power_lapse)
        return Calibration(k_t, v_r_kt * units.KT_MPS, self.row.mass_kg, third, power_lapse=self.power_lapse)

    def bounds(self) -> tuple[tuple[float, float], ...]:
        v_kt = self.liftoff_at_row_mps / units.KT_MPS
        b = BOUNDS_BY_PILOT[self.pilot]
        return b[0], (b[1][0] * v_kt, b[1][1] * v_kt), b[2]

    def fly(self, cal: Calibration) -> np.ndarray:
        """Each cell of the row with ``cal``: (ground roll m, total over 50 ft m, lift-off CAS kt) per cell."""
        return fly_row(self.name, self.aircraft_root, cal, self.row)

    def errors(self, flown: np.ndarray) -> np.ndarray:
        """The row's errors in units of their tolerances: ground rolls, totals, lift-off speeds (if printed)."""
        ground = flown[:, 0] / self.row.ground_roll_m - 1.0
        total = flown[:, 1] / self.row.total_50ft_m - 1.0
        out = [ground / TOLERANCE_GROUND, total / TOLERANCE_TOTAL]
        if self.row.liftoff_cas_mps is not None:
            out.append((flown[:, 2] - self.row.liftoff_cas_mps / units.KT_MPS) / TOLERANCE_LIFTOFF_KT)
        return np.concatenate(out)

    def worst(self, x: np.ndarray) -> float:
        value = float(np.max(np.abs(self.errors(self.fly(self.constants(x))))))
        self.history.append((np.asarray(x, dtype=float).copy(), value))
        return value


def fly_row(name: str, aircraft_root: str | Path, cal: Calibration, row: Row) -> np.ndarray:
    """The row's cells flown by aircraft ``name`` with the constants ``cal`` (RuntimeError if one does not fly)."""
    out = []
    with Session(name, aircraft_root=aircraft_root, calibration=cal) as session:
        for oat_c in row.oat_c:
            r = session.run({"oat_c": float(oat_c), "pressure_altitude_m": row.pressure_altitude_m,
                             "mass_kg": row.mass_kg})
            liftoff, screen = r.events.get("liftoff"), r.events.get("screen_50ft")
            if not liftoff or not screen:
                raise RuntimeError(f"{name}: the cell at {oat_c:g} C did not reach 50 ft with {cal}")
            df = r.timehistory
            k = int(np.searchsorted(df["t_s"].to_numpy(), liftoff["t_s"]))
            out.append((liftoff["s_m"], screen["s_m"], df["vcas_mps"].iloc[k] / units.KT_MPS))
    return np.array(out)


def check_above_stall(name: str, aircraft_root: Path, row: Row, technique: Technique) -> float:
    """The model's stall speed at the row's mass and take-off flaps [m/s CAS]; ValueError where a speed is below it.

    Eq. (14) of the document with the C_L,max measured on the model (``harness.sim.flight.probe.measure_cl_max``) at
    sea-level density (a calibrated airspeed).
    """
    cl_max, flaps, wing_area_m2 = model_stall(name, aircraft_root)       # harness validate's measure
    v_s = float(stall_speed_mps(row.mass_kg, wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2))
    for what, v in (("lift-off speed", row.liftoff_cas_mps), ("technique's lift-off speed",
                                                              technique.liftoff_at(row.mass_kg))):
        if v is not None and v < v_s:
            raise ValueError(f"{row.chart.path}: liftoff: the {what} {v / units.KT_MPS:.1f} kt CAS at "
                             f"{row.mass_kg / units.LB_KG:.0f} lb is below {name}'s stall speed "
                             f"{v_s / units.KT_MPS:.1f} kt CAS (C_L,max {cl_max:.3f} measured at flaps {flaps:g} deg)")
    return v_s


def fit(name: str, aircraft_root: Path, row: Row, start: tuple[float, float, float] | None = None,
        max_evaluations: int = MAX_EVALUATIONS, progress: Callable[[str], None] | None = None,
        theta_start_deg: float | None = None,
        power_lapse: tuple[tuple[float, float], ...] = (),
        theta_rotate_shift: tuple[tuple[float, float], ...] = ()) -> tuple[Fit, Any]:
    """The minimax fit of the three constants on ``row`` (``FitFailed`` if it fails); ``(fit, scipy result)``.

    The neutral start: k_T 1, v_R the manual's lift-off speed, and q_R 5 deg/s (the project's pilot) or
    theta_R ``theta_start_deg`` (the generic pilot: the attitude of the model's lift curve at the lift-off
    speed, ``harness.studies.recipe.rotation_attitude_deg``). ``power_lapse``: the base engine's correction
    (``harness.studies.engine_audit``), flown by every trial, not fitted. ``theta_rotate_shift``: theta_R by
    weight, derived.
    """
    technique, profile = resolved(name, aircraft_root)
    pilot = "generic" if profile.pilot == "generic" else "own"
    f = Fit(name, row, aircraft_root, technique.liftoff_at(row.mass_kg), pilot=pilot, power_lapse=power_lapse,
            theta_rotate_shift=theta_rotate_shift)
    if pilot == "generic" and start is None and theta_start_deg is None:
        raise ValueError(f"{name}: the generic pilot's fit starts from a rotation attitude (theta_start_deg)")
    third = NEUTRAL_RATE_DEGPS if pilot == "own" else theta_start_deg
    x0 = np.array(start if start is not None else (1.0, f.liftoff_at_row_mps / units.KT_MPS, third), dtype=float)
    first = STEPS_BY_PILOT[pilot]
    steps = np.array([first[0], first[1] * f.liftoff_at_row_mps / units.KT_MPS, first[2]])

    def objective(x: np.ndarray) -> float:
        value = f.worst(x)
        if progress:
            progress(f"  {len(f.history):3d}: " + ", ".join(f"{n} {v:.4g}" for n, v in zip(f.names, x, strict=True))
                     + f" -> worst {value:.3f}")
        return value

    # Nelder-Mead shrinks its simplex onto a kink of a minimax objective and stops short of the minimum:
    # from neutral constants c172m's row stopped at 0.940 of its tolerance where c172m's own constants give
    # 0.689. Restarted with a fresh simplex of the first steps from its best point, it goes on (0.684), so it
    # is restarted until a restart improves the worst error by less than FATOL (at most MAX_RESTARTS times)
    best, restarts = None, 0
    while True:
        simplex = np.array([x0, x0 + np.array([steps[0], 0, 0]), x0 - np.array([0, steps[1], 0]),
                            x0 + np.array([0, 0, steps[2]])])
        result = minimize(objective, x0, method="Nelder-Mead", bounds=f.bounds(),
                          options={"initial_simplex": simplex, "xatol": XATOL, "fatol": FATOL,
                                   "maxfev": max_evaluations})
        if not result.success:
            raise FitFailed(f"the fit did not converge within {max_evaluations} evaluations (best worst error "
                            f"{result.fun:.3f} of its tolerance at " + ", ".join(
                                f"{n} {v:.4g}" for n, v in zip(f.names, result.x, strict=True)) + ")")
        improved = best is None or best.fun - result.fun > FATOL
        if best is None or result.fun < best.fun:
            best = result
        if not improved or restarts == MAX_RESTARTS:
            break
        restarts += 1
        x0 = np.asarray(result.x, dtype=float)
    best["restarts"] = restarts
    # a converged fit whose best point misses a tolerance is a result (what the base can do with three
    # constants), written and said: the record's fit.within_tolerances
    return f, best


def resolved(name: str, aircraft_root: Path) -> tuple[Technique, AircraftProfile]:
    """The trial folder's technique and profile as a session resolves them."""
    profile = get_profile(name, aircraft_root)
    t = profile.technique
    if not isinstance(t, Technique):
        from harness.sim.model.technique import TECHNIQUES
        if isinstance(t, str):
            return TECHNIQUES[t](), profile
        raise ValueError(f"{name}: calibrate needs the manual's speeds ([technique] of its profile)")
    return t, profile
