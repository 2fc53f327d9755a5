"""``harness calibrate``: a project aircraft folder calibrated on one row of a manual's take-off chart."""
from __future__ import annotations

import argparse
import shlex
import shutil
import sys
import tempfile
from pathlib import Path

import pandas as pd

from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
from harness.sim import units
from harness.sim.calibration import Calibration

SPEED_COLUMNS = ("weight_lb", "liftoff_kias", "speed_50ft_kias", "source")


def read_speeds(path: str) -> pd.DataFrame:
    """A manual's technique by weight (``reference/poh_*_speeds_by_weight.csv``); ValueError naming the column."""
    try:
        df = pd.read_csv(path)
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


def rotation_attitude_deg(name: str, root: Path, mass_kg: float, v_liftoff_cas_mps: float) -> float:
    """The attitude at which the model's lift carries ``mass_kg`` at the manual's lift-off speed [deg].

    The generic pilot rotates to a fixed attitude (8 deg by default), which sets the lift-off speed more than
    v_R or q_R can: the attitude is the technique's, derived here from the model's own lift curve (measured in
    the air at the take-off flaps) and the manual's lift-off speed, C_L = 2 m g / (rho_0 S v^2), and not fitted.
    """
    from harness.sim.probe import alpha_for_cl
    from harness.sim.session import Session
    with Session(name, aircraft_root=root) as session:
        alpha, cl, _ = session.lift_curve()
        wing_area_m2 = session.model.wing_area_m2
    cl_liftoff = 2.0 * mass_kg * G0_MPS2 / (RHO_SL_KGM3 * wing_area_m2 * v_liftoff_cas_mps ** 2)
    return alpha_for_cl(alpha, cl, cl_liftoff)


def climb_attitude_deg(name: str, root: Path, mass_kg: float, v_screen_cas_mps: float, pressure_altitude_m: float,
                       calibration: Calibration) -> float:
    """The model's attitude in the steady climb at the manual's speed at 50 ft, take-off flaps [deg].

    The generic pilot climbs out at a fixed attitude (8 deg by default) and trims the speed by a slow
    speed hold: at a climb attitude the model cannot hold at the 50 ft speed, it reaches the screen some
    knots fast and spends the energy of those knots on the way (c172r: 64 KCAS at 50 ft for the manual's
    60.6). The pilot of a manual's short-field take-off flies the attitude of that speed: measured here as
    the mean attitude of the model's own steady climb at it (``harness.sim.climb.measure_climb``, 100 to
    650 ft), at the row's weight and pressure altitude, standard temperature, with ``calibration``. Not fitted.
    """
    from analytic.atmosphere import isa_temperature_c
    from harness.sim.climb import measure_climb
    from harness.sim.session import Session
    with Session(name, aircraft_root=root, calibration=calibration) as session:
        m = measure_climb(session, pressure_altitude_m, float(isa_temperature_c(pressure_altitude_m)),
                          v_screen_cas_mps, mass_kg=mass_kg)
    return float(m["theta_deg"])


#: the climb attitude is measured again at the fitted constants, and the fit run again from them, while it
#: moves by more than this [deg]
CLIMB_ATTITUDE_SETTLED_DEG = 0.2


def main(args: argparse.Namespace) -> int:
    from harness.io.manual_chart import read_chart
    from harness.sim.aircraft import get_profile
    from harness.sim.paths import JSBSIM_ROOT
    from harness.studies import calibrate as cal
    chart = read_chart(args.chart)
    speeds = read_speeds(args.speeds) if args.speeds else None
    base = get_profile(args.base, args.aircraft_root)
    if base.base is not None:
        raise ValueError(f"--base: {args.base} is itself calibrated on {base.base}: calibrate on the model it flies")
    out = Path(args.out) if args.out else JSBSIM_ROOT / "aircraft"
    target = out / args.name
    if target.exists() and not args.replace:
        raise ValueError(f"--name: {target} exists (give --replace to write the calibration over it)")
    profile = cal.folder_profile(args.base, chart, speeds, args.airspeed_calibration, args.aircraft_root,
                                 args.flaps_cmd_norm, args.mtow_lb, args.temperature_correction)
    command = (f"harness calibrate --base {args.base} --chart {shlex.quote(str(args.chart))} --name {args.name}"
               + (f" --speeds {shlex.quote(args.speeds)}" if args.speeds else "")
               + (f" --airspeed-calibration {args.airspeed_calibration}" if args.airspeed_calibration else "")
               + (f" --flaps-cmd-norm {args.flaps_cmd_norm:g}" if args.flaps_cmd_norm is not None else "")
               + (f" --mtow-lb {args.mtow_lb:g}" if args.mtow_lb is not None else "")
               + (f" --temperature-correction {args.temperature_correction}" if args.temperature_correction else ""))
    trials = Path(tempfile.mkdtemp(prefix="harness-calibrate-"))
    try:
        cal.trial_folder(trials, args.name, profile)
        technique, resolved = cal.resolved(args.name, trials)
        row = cal.chart_row(chart, technique)
        v_stall = cal.check_above_stall(args.name, trials, row, technique)
        derived: dict[str, str] = {}
        print(f"harness calibrate: {args.name} on {args.base}: {len(row.oat_c)} cells of {chart.path} "
              f"({row.mass_kg / units.LB_KG:.0f} lb, {row.pressure_altitude_m / units.FT_M:.0f} ft); lift-off "
              f"speed {row.how_liftoff}; stall speed {v_stall / units.KT_MPS:.1f} kt CAS (measured)", flush=True)
        start = tuple(float(v) for v in args.start.split(",")) if args.start else None
        theta_start = None
        generic = resolved.pilot == "generic"
        if generic:
            v_lof = row.liftoff_cas_mps or technique.liftoff_at(row.mass_kg)
            theta_start = round(rotation_attitude_deg(args.name, trials, row.mass_kg, v_lof), 2)
            derived["theta_rotate_deg"] = (f"the fit's start for theta_R, {theta_start:g} deg: the attitude at "
                                           f"which the model's lift curve (in the air, take-off flaps) carries "
                                           f"{row.mass_kg / units.LB_KG:.0f} lb at {v_lof / units.KT_MPS:.1f} kt "
                                           "CAS, the manual's lift-off speed")
            print(f"  {derived['theta_rotate_deg']}", flush=True)
        progress = (lambda s: print(s, flush=True)) if args.verbose else None
        max_evaluations = args.max_evaluations or cal.MAX_EVALUATIONS
        constants = Calibration(1.0, technique.liftoff_at(row.mass_kg), row.mass_kg, cal.NEUTRAL_RATE_DEGPS,
                                theta_rotate_deg=theta_start)
        theta_climb = None
        passes: list[dict[str, float | None]] = []
        for _ in range(3):         # the climb attitude at the constants, the fit at that attitude, until settled
            if generic and "theta_climb_deg" not in profile.get("pilot", {}):
                measured = round(climb_attitude_deg(args.name, trials, row.mass_kg,
                                                    technique.screen_at(row.mass_kg), row.pressure_altitude_m,
                                                    constants), 2)
                if theta_climb is not None and abs(measured - theta_climb) <= CLIMB_ATTITUDE_SETTLED_DEG:
                    break
                theta_climb = measured
                print(f"  [pilot] theta_climb_deg {theta_climb:g} deg: the model's steady climb at the manual's "
                      f"{technique.screen_at(row.mass_kg) / units.KT_MPS:.1f} kt CAS at 50 ft ({constants})",
                      flush=True)
                trial_profile = {**profile, "pilot": {**profile.get("pilot", {}), "theta_climb_deg": theta_climb}}
                shutil.rmtree(trials / args.name)
                cal.trial_folder(trials, args.name, trial_profile)
            fit, result = cal.fit(args.name, trials, row, start, max_evaluations, progress=progress,
                                  theta_start_deg=theta_start)
            constants = fit.constants(result.x)
            passes.append({"theta_climb_deg": theta_climb, "evaluations": len(fit.history),
                           "worst": float(result.fun)})
            if theta_climb is None:
                break
            start = tuple(float(v) for v in result.x)
        if theta_climb is not None:
            profile.setdefault("pilot", {})["theta_climb_deg"] = theta_climb
            derived["theta_climb_deg"] = (
                f"[pilot] theta_climb_deg {theta_climb:g} deg, the model's mean attitude in its steady climb at "
                f"the manual's {technique.screen_at(row.mass_kg) / units.KT_MPS:.1f} kt CAS at 50 ft, take-off flaps, "
                f"{row.mass_kg / units.LB_KG:.0f} lb, standard temperature, 100-650 ft, with the fitted constants "
                "(measured again after each fit until it moved less than "
                f"{CLIMB_ATTITUDE_SETTLED_DEG:g} deg)")
        flown = fit.fly(fit.constants(result.x))
        rec = cal.record(fit, result, flown, base.base or args.base, base.model_file, base.from_package,
                         command, v_stall)
        rec["derived"] = derived
        rec["fit"]["passes"] = passes
        cal.write_folder(target, profile, rec, replace=args.replace)
    except cal.FitFailed as exc:
        print(f"harness calibrate: failed: {exc}; nothing written", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(trials, ignore_errors=True)
    c = rec["constants"]
    third = (f"theta_R {c['theta_rotate_deg']:.2f} deg (q_R {c['rotate_rate_degps']:g} deg/s, not fitted)"
             if c.get("theta_rotate_deg") is not None else f"q_R {c['rotate_rate_degps']:.2f} deg/s")
    print(f"  k_T {c['ct_factor']:.4f}, v_R {c['v_rotate_kcas']:.2f} kt CAS, {third}; "
          f"worst error {rec['fit']['worst']:.3f} of its tolerance ({rec['fit']['evaluations']} evaluations)")
    for r in rec["residuals"]:
        print(f"  {r['oat_c']:4.0f} C: ground roll {r['ground_roll_error_pct']:+5.1f} %, over 50 ft "
              f"{r['total_error_pct']:+5.1f} %, lift-off {r['liftoff_kcas']:5.1f} kt CAS")
    if not rec["fit"]["within_tolerances"]:
        print(f"  the fit misses a tolerance (worst {rec['fit']['worst']:.3f} > 1): written as measured, the record "
              "says so (fit.within_tolerances)")
    print(f"written: {target}/ (takeoff.toml, {cal.RECORD_NAME}, README.md)")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("calibrate", help="fit k_T, v_R and q_R (theta_R for the generic pilot) of a base aircraft "
                                         "on one row of a manual's chart and write a project aircraft folder")
    p.add_argument("--base", required=True, metavar="NAME", help="the JSBSim aircraft to calibrate (a package or "
                                                                 "project model; its files are never copied)")
    p.add_argument("--chart", required=True, metavar="FILE.csv",
                   help="one row of the manual's take-off chart (harness/io/manual_chart.py: one weight, one "
                        "pressure altitude, its temperatures, a source per row)")
    p.add_argument("--name", required=True, metavar="NAME", help="the new aircraft's name (its folder)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="where NAME/ is written (default the project's aircraft/)")
    p.add_argument("--speeds", default=None, metavar="FILE.csv",
                   help="the manual's technique by weight: weight_lb, liftoff_kias, speed_50ft_kias, source")
    p.add_argument("--airspeed-calibration", default=None, metavar="MANUAL",
                   help="the manual whose airspeed calibration (reference/airspeed_calibration.csv) turns KIAS into "
                        "KCAS (default: KIAS taken as KCAS, said in the record)")
    p.add_argument("--flaps-cmd-norm", type=float, default=None, metavar="X",
                   help="the model's fcs/flap-cmd-norm for the chart's flaps (default the base profile's)")
    p.add_argument("--mtow-lb", type=float, default=None, metavar="LB",
                   help="the aircraft's maximum take-off weight [lb] (default the base profile's, or the chart's)")
    p.add_argument("--temperature-correction", choices=("lycoming",), default=None,
                   help="add Lycoming's correction of the engine's power for temperature to the base (the profile "
                        "key [aircraft] temperature_correction; c172m's engine carries it)")
    p.add_argument("--start", default=None, metavar="K_T,V_R_KCAS,THIRD",
                   help="the fit's start (default neutral: 1, the manual's lift-off speed, and q_R 5 deg/s for "
                        "the project's pilot or, for the generic pilot, theta_R from the model's lift curve)")
    p.add_argument("--max-evaluations", type=int, default=None, metavar="N",
                   help="the fit's limit of row flights (default harness.studies.calibrate.MAX_EVALUATIONS)")
    p.add_argument("--aircraft-root", default=None, metavar="DIR", help="a folder of your own aircraft, searched first")
    p.add_argument("--replace", action="store_true", help="write over an existing folder NAME/")
    p.add_argument("--verbose", action="store_true", help="print every evaluation of the fit")
