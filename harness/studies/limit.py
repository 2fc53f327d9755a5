"""The limit a runway sets (the document's section 8 question): how heavy, how high, how hot, how
much tailwind, for the lift-off distance or the distance to 50 ft, times a factor, to fit.

JSBSim: the distance grows monotonically with mass, pressure altitude and OAT, and as the
headwind falls (a tailwind is a negative headwind); the answer is bracketed by the key's
physical range and found by bisection on JSBSim runs until the distance is within 0.1 % of
the runway. A run that is not a valid take-off counts as not fitting.

The hand methods: each solves the same question directly on its own model (Brent's method on
the method's closed form or integration), (a) with the document's aeroplane and thrust and
(b) with the thrust, polar and conditions of the JSBSim run at JSBSim's answer, ending at the
lift-off speed that run had. They give a ground roll only, so they answer the lift-off
distance, not the distance to 50 ft.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.optimize import brentq

from analytic import atmosphere, build_case, registry
from harness.reconcile.compare import matched_case
from harness.runner.batch import run_batch
from harness.runner.executor import CASE_TIMEOUT_S

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.runner.batch import CaseOutcome
    from harness.sim.record.timehistory import RunResult

TOLERANCE = 1e-3          # of the available distance
EVENTS = {"liftoff": "liftoff", "50ft": "screen_50ft"}
#: the physical range searched for each key, and which way the distance grows
SOLVABLE = ("mass_kg", "pressure_altitude_m", "oat_c", "headwind_mps")


class NoAnswer(Exception):
    """Nothing fits, or everything fits, within the key's range (exit 1)."""


def search_range(key: str, result: RunResult) -> tuple[float, float]:
    """``(lo, hi)`` of the key, its physical range: the empty aircraft with a pilot to 1.5 x MTOW
    (the run checks' bounds), sea level to 3000 m, -60 to +60 C (the input range), and a
    tailwind up to 0.95 v_R to calm (v_R as that aircraft's run had it; stock models carry none)."""
    if key == "mass_kg":
        return result.model.min_mass_kg, 1.5 * result.model.max_mass_kg
    if key == "pressure_altitude_m":
        return 0.0, 3000.0
    if key == "oat_c":
        return -60.0, 60.0
    return -0.95 * result.conditions.v_lof_cas_mps, 0.0


def envelope(key: str, value: float, result: RunResult) -> dict[str, Any] | None:
    """The runway's answer against the aircraft's certified envelope: for the mass, its MTOW (the profile's).

    ``{"mtow_kg", "within", "allowed", "limited_by"}``: ``allowed`` the mass the aircraft may take off with, the
    smaller of the runway's answer and the MTOW, and what limits it ("runway" or "MTOW"); None for another key
    or a model without an MTOW.
    """
    mtow = result.model.max_mass_kg if key == "mass_kg" else None
    if not mtow:
        return None
    within = value <= mtow
    return {"mtow_kg": float(mtow), "within": bool(within), "allowed": float(min(value, mtow)),
            "limited_by": "runway" if within else "MTOW"}


def _distance(outcome: CaseOutcome, event: str) -> float:
    if not outcome.ok or outcome.result.status != "ok" or outcome.result.events.get(event) is None:
        return np.inf
    return outcome.result.events[event]["s_m"]


def solve(aircraft: str, key: str, available_m: float, distance: str = "liftoff", factor: float = 1.0,
          fixed: Mapping[str, Any] | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
          aircraft_root: str | Path | None = None) -> dict[str, Any]:
    """JSBSim's answer and each hand method's. Returns a dict as ``harness limit --json`` prints it."""
    if key not in SOLVABLE:
        raise ValueError(f"--solve: {key!r} is not solvable; choose one of {', '.join(SOLVABLE)}")
    if distance not in EVENTS:
        raise ValueError(f"--distance: {distance!r}; choose liftoff or 50ft")
    if not (np.isfinite(available_m) and available_m > 0):
        raise ValueError(f"--available-m: must be > 0, got {available_m}")
    if not (np.isfinite(factor) and factor >= 1.0):
        raise ValueError(f"--factor: must be >= 1 (a margin), got {factor}")
    fixed = dict(fixed or {})
    if key in fixed:
        raise ValueError(f"--set {key}: it is the key being solved for")
    event, runs = EVENTS[distance], []

    def needed(x: float) -> tuple[float, CaseOutcome]:
        [o] = run_batch(aircraft, [dict(fixed, **{key: float(x)})], processes=1, case_timeout_s=case_timeout_s,
                        aircraft_root=aircraft_root)
        s = _distance(o, event)
        runs.append({key: float(x), "s_m": None if np.isinf(s) else s,
                     "status": o.result.status if o.ok else o.error})
        return factor * s, o

    [first] = run_batch(aircraft, [fixed], processes=1, case_timeout_s=case_timeout_s,   # the model's own figures
                        aircraft_root=aircraft_root)
    if not first.ok:
        raise (ValueError if first.kind == "input" else RuntimeError)(first.error)
    lo, hi = search_range(key, first.result)
    grows = key != "headwind_mps"          # distance rises with x, except for the headwind
    easy, hard = (lo, hi) if grows else (hi, lo)
    s_easy, _ = needed(easy)
    if s_easy > available_m:
        raise NoAnswer(f"nothing fits: even at {key} = {easy:g} the {distance} distance x {factor:g} is "
                       f"{s_easy:.1f} m, over the {available_m:g} m available")
    s_hard, o_hard = needed(hard)
    if s_hard <= available_m:
        raise NoAnswer(f"everything fits: even at {key} = {hard:g} (the end of its range) the {distance} "
                       f"distance x {factor:g} is {s_hard:.1f} m, within the {available_m:g} m available")
    good, bad, best = easy, hard, None
    for _ in range(60):
        mid = 0.5 * (good + bad)
        s_mid, o_mid = needed(mid)
        if s_mid <= available_m:
            good, best = mid, (mid, s_mid, o_mid)
            if available_m - s_mid <= TOLERANCE * available_m:
                break
        else:
            bad = mid
        if abs(bad - good) < 1e-6 * max(1.0, abs(good)):
            break
    if best is None:
        s_good, o_good = needed(good)
        best = (good, s_good, o_good)
    value, s_fact, outcome = best
    return {"solve": key, "value": value, "s_m": s_fact / factor, "distance": distance,
            "available_m": available_m, "factor": factor, "runs": runs,
            "envelope": envelope(key, value, outcome.result),
            "methods": hand_answers(outcome.result, key, available_m / factor, lo, hi) if distance == "liftoff"
            else {"note": "the hand methods give a ground roll only: no answer for the distance to 50 ft"}}


def _with(case_keys: Mapping[str, Any], key: str, x: float) -> dict[str, Any]:
    keys = dict(case_keys)
    keys[key] = x
    return keys


def hand_answers(result: RunResult, key: str, s_target_m: float, lo: float,
                 hi: float) -> dict[str, dict[str, float | None]]:
    """Each hand method's own answer to the same question, (a) and (b), ending at JSBSim's lift-off speed."""
    df = result.timehistory
    k = int(np.searchsorted(df["t_s"].to_numpy(), result.events["liftoff"]["t_s"]))
    v_lof = float(df["vcas_mps"].iloc[k])
    c = result.conditions
    doc_keys = dict(mass_kg=c.mass_kg, mu=c.mu, headwind_mps=c.headwind_mps, pressure_altitude_m=c.pressure_altitude_m,
                    oat_c=c.oat_c, slope_deg=float(np.degrees(c.slope_rad)), v_lof_mps=v_lof)
    matched = matched_case(result, v_lof)

    def case_a(x: float) -> Takeoff:
        return build_case(**_with(doc_keys, key, x)).case

    def case_b(x: float) -> Takeoff:
        if key == "mass_kg":
            return replace(matched, mass_kg=x)
        if key == "headwind_mps":
            return replace(matched, headwind_mps=x)
        pa = x if key == "pressure_altitude_m" else c.pressure_altitude_m
        oat = x if key == "oat_c" else c.oat_c
        return replace(matched, rho_kgm3=float(atmosphere.density_kgm3(pa, oat)))

    out = {}
    for m in registry.registry_ids():
        out[m] = {}
        for tag, case_of in (("document", case_a), ("jsbsim", case_b)):
            def gap(x: float, m: str = m, case_of: Callable[[float], Takeoff] = case_of) -> float:
                try:
                    return float(registry.call(m, case_of(x)).s_m) - s_target_m
                except ValueError:
                    return 1e9               # cannot lift off there: does not fit
            try:
                a, b = gap(lo), gap(hi)
                out[m][tag] = (float(brentq(gap, lo, hi, xtol=1e-6 * max(1.0, abs(hi - lo))))
                               if np.sign(a) != np.sign(b) else None)
            except ValueError:
                out[m][tag] = None
    return out
