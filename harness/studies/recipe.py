"""The whole calibration recipe of ``harness calibrate`` and ``harness.calibrate``: derive, fit, settle, write.

From a base aircraft and one row of its manual's take-off chart to a project aircraft folder
(``harness.studies.calibrate`` fits the three constants, ``harness.studies.calibration_folder`` writes the
folder): the trial folder, the row's stall check, the generic pilot's derived rotation start and climb-out
attitude, the engine audit, the fit (again at the measured climb attitude until it settles), where the
manual's climb table is given the leaned gain fitted on it (``harness.studies.climb_fit``), the record, and
the folder written all or nothing.
"""
from __future__ import annotations

import shlex
import shutil
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3, isa_temperature_c
from harness.io.manual_chart import ManualChart
from harness.sim import units
from harness.sim.flight.leaning import LEAN_ABOVE_M
from harness.sim.model.calibration import Calibration
from harness.sim.model.technique import Technique
from harness.studies import calibrate as cal
from harness.studies import calibration_folder, calibration_record, engine_audit

SPEED_COLUMNS = ("weight_lb", "liftoff_kias", "speed_50ft_kias", "source")
#: the climb attitude is measured again at the fitted constants, and the fit run again from them, while it
#: moves by more than this [deg]
CLIMB_ATTITUDE_SETTLED_DEG = 0.2


def read_speeds(path: str | Path) -> pd.DataFrame:
    """A manual's technique by weight (``reference/poh_*_speeds_by_weight.csv``); ValueError naming the column."""
    from harness.io.manual_chart import bundled
    try:
        df = pd.read_csv(bundled(path))
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
        raise ValueError(f"--speeds: {path} cannot be read ({exc})") from None
    missing = [c for c in SPEED_COLUMNS if c not in df]
    if missing:
        raise ValueError(f"--speeds: {path}: missing column {missing[0]} (expected {', '.join(SPEED_COLUMNS)})")
    for c in SPEED_COLUMNS[:3]:
        values = pd.to_numeric(df[c], errors="coerce")
        if values.isna().any() or (values <= 0).any():
            raise ValueError(f"--speeds: {path}: {c}: every value must be a number > 0")
    return df




#: the generic pilot's pitch integral time in a calibrated folder ([pilot] pitch_integral_time_s) [s]: with it the
#: pilot holds its commanded rotation attitude on the main wheels (proportional only, the package's c172r lifted
#: off 2.9 deg below theta_R, measured), so that the attitude of the lift curve is the one it lifts off at
PITCH_INTEGRAL_TIME_S = 1.0


def rotation_attitudes_deg(name: str, root: Path, masses_kg: list[float],
                           v_liftoff_cas_mps: list[float]) -> list[float]:
    """The attitudes at which the model's lift carries each mass at the manual's lift-off speed there [deg].

    The generic pilot rotates to a commanded attitude, which sets its lift-off speed more than v_R or q_R can.
    Derived here from the model's own lift curve (measured in the air at the take-off flaps) and the manual's
    lift-off speed, C_L = 2 m g / (rho_0 S v^2), Eq. (14): at the row's weight the fit's start for theta_R, which
    the fit then moves; between the manual's weights, the shift of theta_R by weight (not fitted).
    """
    from harness.sim.flight.probe import alpha_for_cl
    from harness.sim.flight.session import Session
    with Session(name, aircraft_root=root) as session:
        alpha, cl, _ = session.lift_curve()
        wing_area_m2 = session.model.wing_area_m2
    return [alpha_for_cl(alpha, cl, 2.0 * m * G0_MPS2 / (RHO_SL_KGM3 * wing_area_m2 * v ** 2))
            for m, v in zip(masses_kg, v_liftoff_cas_mps, strict=True)]


def climb_attitude_deg(name: str, root: Path, mass_kg: float, v_screen_cas_mps: float, pressure_altitude_m: float,
                       calibration: Calibration) -> float:
    """The model's attitude in the steady climb at the manual's speed at 50 ft, take-off flaps [deg].

    The generic pilot climbs out at a fixed attitude (8 deg by default) and trims the speed by a slow
    speed hold: at a climb attitude the model cannot hold at the 50 ft speed, it reaches the screen some
    knots fast and spends the energy of those knots on the way (c172r: 64 KCAS at 50 ft for the manual's
    60.6). The pilot of a manual's short-field take-off flies the attitude of that speed: measured here as
    the mean attitude of the model's own steady climb at it (``harness.sim.record.climb.measure_climb``, 100 to
    650 ft), at the row's weight and pressure altitude, standard temperature, with ``calibration``. Not fitted.
    """
    from harness.sim.flight.session import Session
    from harness.sim.record.climb import measure_climb
    with Session(name, aircraft_root=root, calibration=calibration) as session:
        m = measure_climb(session, pressure_altitude_m, float(isa_temperature_c(pressure_altitude_m)),
                          v_screen_cas_mps, mass_kg=mass_kg)
    return float(m["theta_deg"])


@dataclass(frozen=True)
class _Trial:
    """What the fit's steps share: the trial folder ``root/name``, its row, its technique, and who hears them."""

    name: str
    root: Path
    row: cal.Row
    technique: Technique
    say: Callable[[str], None]
    progress: Callable[[str], None] | None


def _command_line(base: str, chart_path: str | Path, name: str, speeds_path: str | Path | None,
                  airspeed_calibration: str | None, flaps_cmd_norm: float | None, mtow_lb: float | None,
                  temperature_correction: str | None, climb: Sequence[str | Path]) -> str:
    """The ``harness calibrate`` command that writes this calibration, as its record and README quote it."""
    return (f"harness calibrate --base {base} --chart {shlex.quote(str(chart_path))} --name {name}"
            + (f" --speeds {shlex.quote(str(speeds_path))}" if speeds_path else "")
            + (f" --airspeed-calibration {airspeed_calibration}" if airspeed_calibration else "")
            + (f" --flaps-cmd-norm {flaps_cmd_norm:g}" if flaps_cmd_norm is not None else "")
            + (f" --mtow-lb {mtow_lb:g}" if mtow_lb is not None else "")
            + (f" --temperature-correction {temperature_correction}" if temperature_correction else "")
            + "".join(f" --climb {shlex.quote(str(t))}" for t in climb))


def _check_climb_tables(climb: Sequence[str | Path], chart: ManualChart) -> None:
    """The climb tables readable and the take-off row flown full rich (ValueError otherwise), before anything flies."""
    from harness.reconcile.climb_check import read_tables
    read_tables(climb)          # a malformed table refused before anything flies
    row_m = float(chart.cells["pressure_altitude_m"].max())
    if row_m > LEAN_ABOVE_M:
        raise ValueError(f"--climb: the take-off row at {row_m / units.FT_M:.0f} ft is flown leaned (above "
                         f"{LEAN_ABOVE_M / units.FT_M:.0f} ft), where the climb table's constant acts: calibrate "
                         "on a row at or below it")


def _pitch_integral(profile: dict[str, dict[str, Any]]) -> dict[str, str]:
    """The generic pilot's pitch integral time set in ``profile`` where it flies one; the record's note of it."""
    if profile.get("aircraft", {}).get("pilot", "generic") != "generic":
        return {}
    ti = profile.setdefault("pilot", {}).setdefault("pitch_integral_time_s", PITCH_INTEGRAL_TIME_S)
    return {"pitch_integral_time_s": (f"[pilot] pitch_integral_time_s {ti:g} s: the generic pilot's pitch "
                                      "loop with an integral, so that it holds its commanded rotation "
                                      "attitude on the main wheels")}


def _rotation_start(trial: _Trial, derived: dict[str, str]) -> tuple[float, tuple[tuple[float, float], ...]]:
    """The generic pilot's derived rotation: theta_R's start [deg] at the row's weight and its shift by weight
    [(kg, deg)], each said and noted in ``derived``."""
    row, technique = trial.row, trial.technique
    v_lof = row.liftoff_cas_mps or technique.liftoff_at(row.mass_kg)
    masses = sorted(set(technique.mass_kg) - {row.mass_kg})
    attitudes = rotation_attitudes_deg(trial.name, trial.root, [row.mass_kg, *masses],
                                       [v_lof, *(technique.liftoff_at(m) for m in masses)])
    theta_start = round(attitudes[0], 2)
    derived["theta_rotate_deg"] = (f"the fit's start for theta_R, {theta_start:g} deg: the attitude at "
                                   f"which the model's lift curve (in the air, take-off flaps) carries "
                                   f"{row.mass_kg / units.LB_KG:.0f} lb at {v_lof / units.KT_MPS:.1f} kt "
                                   "CAS, the manual's lift-off speed")
    trial.say(f"  {derived['theta_rotate_deg']}")
    theta_shift: tuple[tuple[float, float], ...] = ()
    if masses:
        theta_shift = tuple(sorted([(row.mass_kg, 0.0)] + [(m, a - attitudes[0]) for m, a in
                                                           zip(masses, attitudes[1:], strict=True)]))
        derived["theta_rotate_shift"] = (
            "theta_R by weight, added to the fitted theta_R: the lift curve's attitude at the manual's "
            "lift-off speed at each of its weights over the row's, " + ", ".join(
                f"{m / units.LB_KG:.0f} lb {d:+.2f} deg" for m, d in theta_shift))
        trial.say(f"  {derived['theta_rotate_shift']}")
    return theta_start, theta_shift


def _fit_until_settled(trial: _Trial, profile: dict[str, dict[str, Any]], constants: Calibration, generic: bool,
                       start: tuple[float, float, float] | None, max_evaluations: int, theta_start: float | None,
                       theta_shift: tuple[tuple[float, float], ...]
                       ) -> tuple[cal.Fit, Any, float | None, list[dict[str, float | None]]]:
    """The fit, for the generic pilot at the climb attitude measured at its constants, again until that attitude
    settles; ``(fit, scipy result, the climb attitude [deg] or None where not measured, each pass)``."""
    name, root, row, technique = trial.name, trial.root, trial.row, trial.technique
    measure = generic and "theta_climb_deg" not in profile.get("pilot", {})
    theta_climb = None
    passes: list[dict[str, float | None]] = []
    for _ in range(3):         # the climb attitude at the constants, the fit at that attitude, until settled
        if measure:
            measured = round(climb_attitude_deg(name, root, row.mass_kg, technique.screen_at(row.mass_kg),
                                                row.pressure_altitude_m, constants), 2)
            if theta_climb is not None and abs(measured - theta_climb) <= CLIMB_ATTITUDE_SETTLED_DEG:
                break
            theta_climb = measured
            trial.say(f"  [pilot] theta_climb_deg {theta_climb:g} deg: the model's steady climb at the manual's "
                      f"{technique.screen_at(row.mass_kg) / units.KT_MPS:.1f} kt CAS at 50 ft ({constants})")
            trial_profile = {**profile, "pilot": {**profile.get("pilot", {}), "theta_climb_deg": theta_climb}}
            shutil.rmtree(root / name)
            calibration_folder.trial_folder(root, name, trial_profile)
        fit, result = cal.fit(name, root, row, start, max_evaluations, progress=trial.progress,
                              theta_start_deg=theta_start, power_lapse=constants.power_lapse,
                              theta_rotate_shift=theta_shift)
        constants = fit.constants(result.x)
        passes.append({"theta_climb_deg": theta_climb, "evaluations": len(fit.history),
                       "worst": float(result.fun)})
        if theta_climb is None:
            break
        k_t, v_r_kt, third = (float(v) for v in result.x)
        start = (k_t, v_r_kt, third)
    return fit, result, theta_climb, passes


def _climb_attitude_note(theta_climb: float, trial: _Trial) -> str:
    """The record's note of the measured climb attitude [deg]."""
    row = trial.row
    return (f"[pilot] theta_climb_deg {theta_climb:g} deg, the model's mean attitude in its steady climb at "
            f"the manual's {trial.technique.screen_at(row.mass_kg) / units.KT_MPS:.1f} kt CAS at 50 ft, take-off "
            "flaps, "
            f"{row.mass_kg / units.LB_KG:.0f} lb, standard temperature, 100-650 ft, with the fitted constants "
            "(measured again after each fit until it moved less than "
            f"{CLIMB_ATTITUDE_SETTLED_DEG:g} deg)")


def _add_leaned_gain(rec: dict[str, Any], trial: _Trial, constants: Calibration,
                     climb: Sequence[str | Path]) -> None:
    """The leaned gain y fitted on the climb tables with the take-off constants, added to the record."""
    from harness.studies.climb_fit import fit_leaned_gain
    trial.say(f"  the climb table{'s' if len(climb) > 1 else ''} {', '.join(map(str, climb))}: the leaned gain y "
              "on the rows flown leaned")
    gain, rec["climb"] = fit_leaned_gain(trial.name, trial.root, constants, climb, trial.technique,
                                         LEAN_ABOVE_M, progress=trial.progress)
    rec["constants"]["leaned_gain"] = gain
    rec["fitted"].append("leaned_gain")
    rec["what_they_are"]["leaned_gain"] = rec["climb"]["what_it_is"]
    trial.say(f"  y {gain:+.4f}: the leaned rows within {rec['climb']['worst_fitted_pct']:.1f} %, the full-rich "
              f"rows (not fitted) within {rec['climb']['worst_not_fitted_pct'] or 0.0:.1f} %")


def calibrate(base: str, chart_path: str | Path, name: str, *, out: str | Path | None = None,
              speeds_path: str | Path | None = None, airspeed_calibration: str | None = None,
              flaps_cmd_norm: float | None = None, mtow_lb: float | None = None,
              temperature_correction: str | None = None, start: tuple[float, float, float] | None = None,
              max_evaluations: int | None = None, aircraft_root: str | Path | None = None, replace: bool = False,
              climb: Sequence[str | Path] = (), say: Callable[[str], None] = lambda line: None,
              progress: Callable[[str], None] | None = None) -> tuple[dict[str, Any], Path]:
    """Calibrate ``base`` on the chart row in ``chart_path`` and write the folder ``out/name``.

    ``climb``: the manual's climb tables, on which the leaned gain y is fitted after the take-off row's
    constants (``harness.studies.climb_fit``); the take-off row must then be flown full rich.

    Returns ``(record, folder)``. Raises ValueError for bad input (nothing written) and ``cal.FitFailed`` for
    a fit that does not converge within ``max_evaluations`` (nothing written). ``say`` hears what the
    command prints as it goes (the row, the derived attitudes); ``progress`` every evaluation of the fit.
    """
    from harness.io.manual_chart import read_chart
    from harness.sim.model.aircraft import check_name, find_aircraft, get_profile
    from harness.sim.paths import JSBSIM_ROOT
    check_name(name, "--name")
    find_aircraft(base, aircraft_root, field="--base")
    if max_evaluations is not None and max_evaluations < 1:
        raise ValueError(f"--max-evaluations: must be at least 1, got {max_evaluations}")
    chart = read_chart(chart_path)
    speeds = read_speeds(speeds_path) if speeds_path else None
    base_profile = get_profile(base, aircraft_root)
    if base_profile.base is not None:
        raise ValueError(f"--base: {base} is itself calibrated on {base_profile.base}: calibrate on the model it "
                         "flies")
    folder = Path(out) if out else JSBSIM_ROOT / "aircraft"
    target = folder / name
    if target.exists() and not replace:
        raise ValueError(f"--name: {target} exists (give --replace to write the calibration over it)")
    profile = calibration_folder.folder_profile(base, chart, speeds, airspeed_calibration, aircraft_root,
                                                flaps_cmd_norm, mtow_lb, temperature_correction)
    command = _command_line(base, chart_path, name, speeds_path, airspeed_calibration, flaps_cmd_norm, mtow_lb,
                            temperature_correction, climb)
    if climb:
        _check_climb_tables(climb, chart)
    integral = _pitch_integral(profile)
    trials = Path(tempfile.mkdtemp(prefix="harness-calibrate-"))
    try:
        calibration_folder.trial_folder(trials, name, profile)
        technique, resolved = cal.resolved(name, trials)
        row = cal.chart_row(chart, technique)
        v_stall = cal.check_above_stall(name, trials, row, technique)
        trial = _Trial(name, trials, row, technique, say, progress)
        derived: dict[str, str] = dict(integral)
        say(f"harness calibrate: {name} on {base}: {len(row.oat_c)} cells of {chart.path} "
            f"({row.mass_kg / units.LB_KG:.0f} lb, {row.pressure_altitude_m / units.FT_M:.0f} ft); lift-off "
            f"speed {row.how_liftoff}; stall speed {v_stall / units.KT_MPS:.1f} kt CAS (measured)")
        theta_start: float | None = None
        theta_shift: tuple[tuple[float, float], ...] = ()
        generic = resolved.pilot == "generic"
        if generic:
            theta_start, theta_shift = _rotation_start(trial, derived)
        max_evaluations = max_evaluations or cal.MAX_EVALUATIONS
        constants = Calibration(1.0, technique.liftoff_at(row.mass_kg), row.mass_kg, cal.NEUTRAL_RATE_DEGPS,
                                theta_rotate_deg=theta_start, theta_rotate_shift=theta_shift)
        # the engine's physics before the fit: three constants on one row cannot correct a lapse with altitude
        constants, engine = engine_audit.audit(name, trials, constants, bool(resolved.temperature_correction), say)
        fit, result, theta_climb, passes = _fit_until_settled(trial, profile, constants, generic, start,
                                                              max_evaluations, theta_start, theta_shift)
        if theta_climb is not None:
            profile.setdefault("pilot", {})["theta_climb_deg"] = theta_climb
            derived["theta_climb_deg"] = _climb_attitude_note(theta_climb, trial)
        flown = fit.fly(fit.constants(result.x))
        rec = calibration_record.record(fit, result, flown, base_profile.base or base, base_profile.model_file,
                                        base_profile.from_package, command, v_stall)
        if climb:
            _add_leaned_gain(rec, trial, fit.constants(result.x), climb)
        rec["derived"] = derived
        rec["engine"] = engine
        if theta_shift:
            rec["technique_by_weight"] = {"theta_rotate_shift": {"mass_kg": [m for m, _ in theta_shift],
                                                                 "shift_deg": [d for _, d in theta_shift]}}
        rec["fit"]["passes"] = passes
        calibration_folder.write_folder(target, profile, rec, replace=replace)
    finally:
        shutil.rmtree(trials, ignore_errors=True)
    return rec, target
