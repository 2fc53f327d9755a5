"""The engine audit of ``harness calibrate``: a base piston engine's full-throttle lapse and mixture, measured.

Three measurements on the base, each a full-throttle static run-up on the brakes at the standard day of a
pressure altitude (the last step before brake release, once the rpm has settled), and what the recipe does
with them (``harness.sim.model.power_lapse`` says why the lapse needs it):

1. **Power lapse** at best-power mixture (leaned for maximum rpm at every altitude, the mixture of the law and
   of the engine maker's charts): the torque ratio to sea level's against Gagg-Ferrar. Where it departs by
   more than ``LAPSE_TOLERANCE`` anywhere, the recipe corrects it: factors k(h_p) on the indicated power,
   measured again with them applied until every altitude is within ``CONVERGED`` of the law.
2. **What full rich costs**: at each altitude the torque at full rich over the torque leaned for maximum rpm,
   beside the richening a fixed lever gives a real engine's mixture (fuel/air ~ 1/sqrt(sigma) for a float
   carburettor or an unaltitude-compensated injector) and JSBSim's (~ 1/p). Measured and reported, not
   corrected: the manual's technique flies full rich up to 3000 ft, where it costs the base what its mixture
   physics says.
3. **Temperature**: the torque at ISA + 20 K over ISA at sea level, against Lycoming's sqrt(T_std/T) where the
   profile adds that correction (else against JSBSim's own 1/T air mass).
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analytic.atmosphere import density_kgm3, isa_temperature_c, pressure_pa
from harness.sim import units
from harness.sim.model import power_lapse
from harness.sim.model.calibration import Calibration

#: the base's lapse is corrected where its torque ratio departs from the law by more than this anywhere [-]
LAPSE_TOLERANCE = 0.01
#: the correction is measured again until every altitude is within this of the law [-]
CONVERGED = 0.002
MAX_PASSES = 5
#: the temperature check: sea level, ISA + this [K]
HOT_DAY_K = 20.0


def runup(session: Any, pressure_altitude_m: float, oat_c: float | None = None) -> dict[str, float]:
    """The full-throttle static run-up of one case: rpm, brake power [W], torque [N m], mixture, leaned."""
    keys: dict[str, float] = {"pressure_altitude_m": float(pressure_altitude_m)}
    if oat_c is not None:
        keys["oat_c"] = float(oat_c)
    result = session.run(keys)
    df = result.timehistory
    before = df.iloc[int(np.searchsorted(df["t_s"].to_numpy(), 0.0)) - 1]
    rpm, power = float(before["rpm"]), float(before["power_w"])
    return {"rpm": rpm, "power_w": power, "torque_nm": power / (rpm * 2.0 * np.pi / 60.0) if rpm > 0 else np.nan,
            "mixture": float(before["mixture"]), "leaned": bool(result.engine.get("leaned", False))}


def _session(name: str, aircraft_root: str | Path | None, calibration: Calibration | None,
             lean_above_m: float | None = None) -> Any:
    from harness.sim.flight.session import Session
    session = Session(name, aircraft_root=aircraft_root, calibration=calibration)
    if lean_above_m is not None:
        session.lean_above_m = lean_above_m
    return session


def lapse_table(name: str, aircraft_root: str | Path | None, calibration: Calibration | None,
                altitudes_ft: tuple[float, ...] = power_lapse.AUDIT_ALTITUDES_FT,
                lean_above_m: float | None = None) -> pd.DataFrame:
    """The run-up at each pressure altitude of the standard day, with ``calibration`` (its lapse correction too).

    Columns: ``pressure_altitude_ft``, ``pressure_altitude_m``, ``sigma``, ``rpm``, ``power_w``, ``torque_nm``,
    ``mixture``, ``leaned``, ``torque_ratio`` (to the first altitude's, sea level), ``law`` (Gagg-Ferrar) and
    ``departure`` (torque_ratio / law - 1). ``lean_above_m``: None, the manual's technique; -inf, leaned for
    maximum rpm everywhere; +inf, full rich everywhere.
    """
    rows = []
    with _session(name, aircraft_root, calibration, lean_above_m) as session:
        for h_ft in altitudes_ft:
            h_m = h_ft * units.FT_M
            rows.append({"pressure_altitude_ft": h_ft, "pressure_altitude_m": h_m,
                         "sigma": float(density_kgm3(h_m) / density_kgm3(0.0)), **runup(session, h_m)})
    df = pd.DataFrame(rows)
    df["torque_ratio"] = df["torque_nm"] / df["torque_nm"].iloc[0]
    df["law"] = np.asarray(power_lapse.law_ratio(df["pressure_altitude_m"].to_numpy()), dtype=float)
    df["departure"] = df["torque_ratio"] / df["law"] - 1.0
    return df


def correct_lapse(name: str, aircraft_root: str | Path, calibration: Calibration,
                  say: Any = lambda line: None) -> tuple[Calibration, dict[str, Any]]:
    """The base's lapse measured and, where it departs from Gagg-Ferrar, corrected: (calibration, audit record).

    The calibration returned carries the correction (``power_lapse``), or none where the base holds the law
    within ``LAPSE_TOLERANCE``. The record: the law and its source, the base's table as measured, the
    corrected table and the factors, the passes it took.
    """
    base = lapse_table(name, aircraft_root, replace(calibration, power_lapse=()), lean_above_m=-np.inf)
    at = int(base["departure"].abs().to_numpy().argmax())
    worst = abs(float(base["departure"].iloc[at]))
    audit: dict[str, Any] = {"law": power_lapse.LAW_SOURCE, "measured_on": "full-throttle static run-up on the "
                             "brakes, standard day, best-power mixture (leaned for maximum rpm at every altitude); "
                             "torque = brake power / rpm, over sea level's",
                             "tolerance": LAPSE_TOLERANCE, "base": _columns(base), "base_worst_departure": worst}
    if worst <= LAPSE_TOLERANCE:
        audit["corrected"] = False
        say(f"  engine lapse: the base holds Gagg-Ferrar within {100 * worst:.1f} % (tolerance "
            f"{100 * LAPSE_TOLERANCE:g} %): not corrected")
        return replace(calibration, power_lapse=()), audit
    altitudes = tuple(float(h) for h in base["pressure_altitude_m"])
    factors = power_lapse.next_factors([1.0] * len(altitudes), base["torque_ratio"], base["law"])
    passes = 0
    while passes < MAX_PASSES:
        passes += 1
        trial = replace(calibration, power_lapse=tuple(zip(altitudes, factors, strict=True)))
        table = lapse_table(name, aircraft_root, trial, lean_above_m=-np.inf)
        if float(table["departure"].abs().max()) <= CONVERGED:
            break
        factors = power_lapse.next_factors(factors, table["torque_ratio"], table["law"])
    corrected = replace(calibration, power_lapse=tuple(zip(altitudes, factors, strict=True)))
    audit.update(corrected=True, passes=passes, result=_columns(table),
                 result_worst_departure=float(table["departure"].abs().max()),
                 correction={"pressure_altitude_m": list(altitudes), "factor": list(factors)})
    say(f"  engine lapse: the base departs from Gagg-Ferrar by up to {100 * base['departure'].iloc[at]:+.1f} % "
        f"({_worst_at(base, at)}); corrected by k(h_p) = {min(factors):.3f} .. {max(factors):.3f}, within "
        f"{100 * audit['result_worst_departure']:.2f} % after {passes} pass(es)")
    return corrected, audit


def mixture_cost(name: str, aircraft_root: str | Path, calibration: Calibration,
                 altitudes_ft: tuple[float, ...] = (0.0, 2000.0, 2999.0, 4000.0, 6000.0, 8000.0)) -> dict[str, Any]:
    """What full rich costs on the base: torque at full rich over torque leaned for maximum rpm, by altitude.

    Beside each, the factor by which a fixed lever richens the mixture from sea level: a real engine's
    1/sqrt(sigma) (a float carburettor's or an injector's fuel flow goes with the square root of a pressure
    difference, the air mass with the density), and JSBSim's 101325 Pa / p_amb (FGPiston::doFuelFlow).
    """
    rich = lapse_table(name, aircraft_root, calibration, altitudes_ft, lean_above_m=np.inf)
    best = lapse_table(name, aircraft_root, calibration, altitudes_ft, lean_above_m=-np.inf)
    h_m = rich["pressure_altitude_m"].to_numpy()
    cost = rich["torque_nm"].to_numpy() / best["torque_nm"].to_numpy()
    return {"pressure_altitude_ft": [float(h) for h in rich["pressure_altitude_ft"]],
            "full_rich_over_best": [float(c) for c in cost],
            "best_mixture": [float(m) for m in best["mixture"]],
            "richening_real_engine": [float(v) for v in 1.0 / np.sqrt(rich["sigma"].to_numpy())],
            "richening_jsbsim": [float(v) for v in np.asarray(pressure_pa(0.0)) / np.asarray(pressure_pa(h_m))],
            "how": "full-throttle static run-up, standard day: torque at full rich over torque at the mixture of "
                   "maximum rpm (the leaning sweep of harness.sim.flight.leaning at every altitude)"}


def temperature_check(name: str, aircraft_root: str | Path, calibration: Calibration,
                      lycoming: bool) -> dict[str, Any]:
    """The torque at sea level, ISA + ``HOT_DAY_K``, over the standard day's, against the law the profile flies."""
    with _session(name, aircraft_root, calibration) as session:
        std = runup(session, 0.0, float(isa_temperature_c(0.0)))
        hot = runup(session, 0.0, float(isa_temperature_c(0.0)) + HOT_DAY_K)
    t_std = float(isa_temperature_c(0.0)) + 273.15
    law = np.sqrt(t_std / (t_std + HOT_DAY_K)) if lycoming else t_std / (t_std + HOT_DAY_K)
    return {"torque_ratio": hot["torque_nm"] / std["torque_nm"], "law": float(law),
            "law_name": ("Lycoming's sqrt(T_std/T) (systems/o320_temperature.xml)" if lycoming
                         else "JSBSim's own air mass, 1/T (no correction in the profile)"),
            "hot_day_k": HOT_DAY_K}


def audit(name: str, aircraft_root: str | Path, calibration: Calibration, lycoming: bool,
          say: Any = lambda line: None) -> tuple[Calibration, dict[str, Any]]:
    """The whole engine audit of a base: (calibration with its lapse correction, the record's ``engine`` section).

    A base that is not a single piston engine is audited for nothing (the correction acts on one engine's
    ISFC): the record says so.
    """
    with _session(name, aircraft_root, replace(calibration, power_lapse=())) as session:
        kinds = [kind for kind, *_ in session.xml.engines]
        # the project's Lycoming correction, added by the profile or in the model's own file (c172m's)
        lycoming = lycoming or session.fdm.get_property_manager().hasNode("propulsion/o320/temperature-factor")
    if kinds != ["piston_engine"]:
        say(f"  engine audit: none ({len(kinds)} engine(s): {', '.join(kinds) or 'none'}; the audit is of one "
            "piston engine)")
        return replace(calibration, power_lapse=()), {"audited": False, "why": f"engines: {kinds}"}
    corrected, lapse = correct_lapse(name, aircraft_root, calibration, say)
    mixture = mixture_cost(name, aircraft_root, corrected)
    temperature = temperature_check(name, aircraft_root, corrected, lycoming)
    say("  full rich over best power (measured, corrected engine): "
        + ", ".join(f"{h:.0f} ft {c:.3f}" for h, c in zip(mixture["pressure_altitude_ft"],
                                                           mixture["full_rich_over_best"], strict=True)))
    say(f"  temperature: torque at ISA+{HOT_DAY_K:g} K over ISA {temperature['torque_ratio']:.3f}, "
        f"{temperature['law_name']} {temperature['law']:.3f}")
    return corrected, {"audited": True, "power_lapse": lapse, "mixture": mixture, "temperature": temperature}


def audit_lines(rec: dict[str, Any]) -> list[str]:
    """The calibration README's audit: per physical effect, what was measured on the base, what was done, why."""
    engine, derived = rec.get("engine"), rec.get("derived", {})
    if not engine:
        return []
    lines = ["## The physics audited on the base",
             "",
             "Three constants fitted on one row cannot correct what makes a base lose too little or too much with "
             "altitude, temperature or weight: that is measured on the base before the fit (`harness.studies."
             "engine_audit`), and corrected on top of it where it departs from an independent law.",
             "", "| effect | measured on the base | done | source |", "|---|---|---|---|"]
    if not engine.get("audited"):
        lines.append(f"| engine | not audited ({engine.get('why', '')}) | nothing | |")
    else:
        lapse, mixture, temperature = engine["power_lapse"], engine["mixture"], engine["temperature"]
        base = lapse["base"]
        i = int(np.argmax(np.abs(base["departure"])))
        measured = (f"full-throttle static torque over sea level's departs from the law by up to "
                    f"{100 * base['departure'][i]:+.1f} % (at {base['pressure_altitude_ft'][i]:.0f} ft: "
                    f"{base['torque_ratio'][i]:.3f} for {base['law'][i]:.3f})")
        if lapse.get("corrected"):
            k = lapse["correction"]["factor"]
            done = (f"corrected: k(h_p) {min(k):.3f} to {max(k):.3f} on the indicated power "
                    f"(`harness.sim.model.power_lapse`); then within {100 * lapse['result_worst_departure']:.2f} % "
                    f"from sea level to {max(base['pressure_altitude_ft']):.0f} ft")
        else:
            done = f"none: within the {100 * lapse['tolerance']:g} % tolerance"
        lines.append(f"| power lapse with altitude | {measured} | {done} | {lapse['law']} |")
        cells = ", ".join(f"{h:.0f} ft {c:.3f}" for h, c in zip(mixture["pressure_altitude_ft"],
                                                               mixture["full_rich_over_best"], strict=True))
        h = mixture["pressure_altitude_ft"]
        at = int(np.argmin(np.abs(np.asarray(h) - 3000.0)))
        climb = rec.get("climb")
        gain = (f"; y {climb['leaned_gain']:+.4f} on a leaned engine's indicated power, fitted on the climb table "
                "(above): what leaning gains over full rich, which the base's mixture table gives as nothing below "
                "3000 ft" if climb else "")
        lines.append(
            f"| mixture | full rich over leaned for maximum rpm: {cells} | the manual's technique: full rich up to "
            "3000 ft, leaned for maximum rpm above, on the brakes before the roll and in a climb "
            "(`harness.sim.flight.leaning`); above about 8500 ft the sweep starts at the richest mixture the engine "
            f"runs on{gain} | the manual's chart note 1; a fixed lever richens a real engine's mixture as "
            f"1/sqrt(sigma), {100 * (mixture['richening_real_engine'][at] - 1):.1f} % at {h[at]:.0f} ft, "
            f"JSBSim's as 1/p, {100 * (mixture['richening_jsbsim'][at] - 1):.1f} % (FGPiston::doFuelFlow); "
            "best power lies 100-150 F rich of peak EGT (Lycoming O-320 operator's manual); full rich lies "
            "richer still, and what it costs is printed nowhere but in the manual's climb table |")
        lines.append(
            f"| temperature | torque at ISA+{temperature['hot_day_k']:g} K over ISA at sea level "
            f"{temperature['torque_ratio']:.3f} | law {temperature['law']:.3f} on the indicated power: "
            f"{temperature['law_name']} | \"1 % for each 10 F\" (Lycoming O-540/IO-540 operator's manual, "
            "section 3) |")
    technique = [v for k, v in derived.items() if k in ("theta_rotate_shift", "pitch_integral_time_s",
                                                          "theta_climb_deg")]
    if technique:
        lines.append(f"| technique by weight | the pilot flies the manual's speeds by weight | {'; '.join(technique)} "
                     "| the manual's speeds by weight (the row's technique) |")
    return [*lines, ""]


def _columns(df: pd.DataFrame) -> dict[str, list[float]]:
    keep = ("pressure_altitude_ft", "rpm", "power_w", "mixture", "torque_ratio", "law", "departure")
    return {c: [float(v) for v in df[c]] for c in keep}


def _worst_at(df: pd.DataFrame, i: int) -> str:
    return (f"at {df['pressure_altitude_ft'].iloc[i]:.0f} ft, torque ratio {df['torque_ratio'].iloc[i]:.3f} "
            f"for {df['law'].iloc[i]:.3f}")
