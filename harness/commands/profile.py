"""``harness profile NAME``: an aircraft's take-off profile as the harness resolves it, with sources.

Each value says where it came from: the profile file (``takeoff.toml`` beside the aircraft or the
project's ``profiles/NAME.toml``), the model files, a measurement on the loaded model (the
wheels' start height, the senses of rudder and steering, the scaled pitch gains), or a default.
"""
from __future__ import annotations

import argparse
import json
from typing import Any

from harness.sim import units
from harness.sim.flight.session import Session
from harness.sim.model.technique import Technique

#: one row of ``harness profile``: (key, value, unit, source); a source the profile does not know is None
ProfileRow = tuple[str, Any, str, str | None]


def technique_text(technique: Any) -> str:
    """A profile's technique as a reader reads it: a manual's name, its speeds by weight, or its stall ratios."""
    from harness.sim.model.technique import StallRatios
    if technique is None:
        return "none: the model's own rotation speed"
    if isinstance(technique, StallRatios):
        return f"lift-off at {technique.liftoff:g} and 50 ft at {technique.screen:g} x the stall speed"
    if isinstance(technique, Technique):
        speeds = ", ".join(f"{m / units.LB_KG:.0f} lb {v / units.KT_MPS:.1f}/{s / units.KT_MPS:.1f} kt CAS"
                           for m, v, s in zip(technique.mass_kg, technique.liftoff_cas_mps, technique.screen_cas_mps,
                                              strict=True))
        return f"the {technique.manual} manual's speeds (lift-off/50 ft), flaps {technique.flaps_deg:g} deg: {speeds}"
    return str(technique)


def rows(session: Session, system: str = "si") -> list[ProfileRow]:
    """``[(key, value, unit, source)]`` of a loaded session's profile and measurements; ``system`` "us": the
    masses, lengths and areas in lb, ft and ft^2 (``US_ROWS``), converted before they are rounded."""
    p, m, src = session.profile, session.model, session.profile.sources

    def q(value: float, unit: str, digits: int = 2) -> tuple[float, str]:
        new, factor = US_ROWS[unit] if system == "us" else (unit, 1.0)
        return round(value * factor, digits), new

    mtow: tuple[Any, str] = ("not given", "") if p.mtow_kg is None else q(p.mtow_kg, "kg")
    found = "found: " + ("the jsbsim package" if p.from_package else "the project or --aircraft-root")
    out: list[ProfileRow] = [
           ("aircraft folder", str(p.aircraft_dir), "", found),
           ("profile file", str(p.profile_file or "none"), "", "searched beside the aircraft, then profiles/"),
           ("pilot", p.pilot, "", src["pilot"]),
           ("document_aero", p.document_aero, "", src["document_aero"]),
           ("initialize", p.initialize or "scripts/runway.xml", "", src["initialize"]),
           ("mtow", *mtow, src["mtow"]),
           ("loaded mass", *q(m.mass_kg, "kg"), "model files (inertia/mass-slugs)"),
           ("minimum mass (empty + pilot)", *q(m.min_mass_kg, "kg"), f"{src['empty_mass']} + 190 lb pilot"),
           ("mass_pointmasses", list(p.mass_pointmasses), "", src["mass_pointmasses"]),
           ("signed_ballast", p.signed_ballast, "", src["signed_ballast"]),
           ("technique", technique_text(p.technique), "", src["manual"]),
           ("flaps_cmd_norm", p.flap_cmd_norm, "", src["flaps_cmd_norm"]),
           ("runup_throttle", p.runup_throttle if p.runup_throttle is not None else "full (idle if the brakes slip)",
            "", src["runup_throttle"]),
           ("wing area", *q(m.wing_area_m2, "m^2", 3), "model files (metrics/Sw-sqft)"),
           ("span", *q(m.span_m, "m", 3), "model files (metrics/bw-ft)"),
           ("rolling friction mu", m.mu, "", "model files (gear rolling_friction_coeff)")]
    t = session.technique
    if isinstance(t, Technique):      # once the model is loaded, stall ratios are a Technique measured on it
        out.append(("lift-off speed at the loaded mass", round(t.liftoff_at(m.mass_kg) / units.KT_MPS, 2), "kt CAS",
                    t.source))
        out.append(("speed at 50 ft at the loaded mass", round(t.screen_at(m.mass_kg) / units.KT_MPS, 2), "kt CAS",
                    t.source))
    for key, (value, how) in session.measured.items():
        if key == "start_height_ft":
            out.append(("wheels' start height (CG above ground)", *q(value * units.FT_M, "m", 3), how))
        elif key == "cl_max":
            out.append(("C_L,max at the take-off flaps", round(value, 4), "", how))
        elif key == "wheels":
            out.append(("wheels", ", ".join(value), "", how))
        elif key == "gear":
            out.append(("gear", value, "", how))
    for key, value in session.pilot_parameters.items():
        how = src.get(key) or session.measured.get(key, (None, "default"))[1]
        out.append((key, round(value, 6), "", how))
    if "power_lapse" in session.measured:
        table, how = session.measured["power_lapse"]
        factors = [k for _, k in table]
        out.append(("engine power lapse correction", f"k {min(factors):.3f} .. {max(factors):.3f}", "",
                    f"{how}: {len(table)} altitudes to {table[-1][0] / units.FT_M:.0f} ft"))
    return out


def engine_rows(session: Session) -> list[ProfileRow]:
    """The engine's full-throttle torque over sea level's at each audit altitude against Gagg-Ferrar, measured."""
    from harness.studies.engine_audit import lapse_table
    df = lapse_table(session.profile.name, session.aircraft_root, session.calibration, lean_above_m=-float("inf"))
    how = ("measured: full-throttle static run-up, best-power mixture, standard day; against Gagg-Ferrar "
           "1.132 sigma - 0.132")
    return [(f"torque ratio at {r.pressure_altitude_ft:.0f} ft", f"{r.torque_ratio:.4f} ({r.law:.4f})",
             f"{100 * r.departure:+.1f} %", how) for r in df.itertuples()]


#: a row's SI unit -> (the US unit, the factor into it): the international pound and foot
US_ROWS = {"kg": ("lb", 1.0 / units.LB_KG), "m": ("ft", 1.0 / units.FT_M), "m^2": ("ft^2", 1.0 / units.FT_M ** 2)}


def main(args: argparse.Namespace) -> int:
    session = Session(args.name, aircraft_root=args.aircraft_root)
    try:
        table = rows(session, args.units)
        if args.engine:
            table += engine_rows(session)
    finally:
        session.close()
    if args.json:
        print(json.dumps([dict(key=k, value=v, unit=u, source=s) for k, v, u, s in table], indent=2, default=str))
        return 0
    print(f"{args.name}: take-off profile as resolved")
    width = max(len(k) for k, *_ in table)
    for k, v, u, s in table:
        print(f"  {k:<{width}}  {str(v) + (' ' + u if u else ''):<22}  {s}")
    return 0
