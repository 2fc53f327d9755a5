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
from harness.reconcile.cases import matched_case
from harness.runner.batch import CaseOutcome, run_batch
from harness.runner.executor import CASE_TIMEOUT_S

if TYPE_CHECKING:
    from analytic import Takeoff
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
        if result.model.max_mass_kg is None:
            raise ValueError(f"--solve mass_kg: {result.aircraft}'s profile gives no MTOW (mtow_kg or mtow_lb), "
                             "the top of the mass range searched (1.5 x MTOW)")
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
    """The distance to ``event`` [m]; infinite where the case is not a valid take-off reaching it."""
    result = outcome.result
    if not outcome.ok or result is None or result.status != "ok":
        return np.inf
    reached = result.events.get(event)
    return np.inf if reached is None else reached["s_m"]


def _flown(outcome: CaseOutcome) -> RunResult:
    """The run of a case that flew (RuntimeError naming the case where it holds none)."""
    if outcome.result is None:
        raise RuntimeError(f"case {outcome.index} ({outcome.keys}): no run to answer from ({outcome.error})")
    return outcome.result


def _question(key: str, available_m: float, distance: str, factor: float,
              fixed: Mapping[str, Any] | None) -> dict[str, Any]:
    """The fixed keys of a question that can be asked (ValueError naming the option otherwise)."""
    if key not in SOLVABLE:
        raise ValueError(f"--solve: {key!r} is not solvable; choose one of {', '.join(SOLVABLE)}")
    if distance not in EVENTS:
        raise ValueError(f"--distance: {distance!r}; choose liftoff or 50ft")
    if not (np.isfinite(available_m) and available_m > 0):
        raise ValueError(f"--available-m: must be > 0, got {available_m}")
    if not (np.isfinite(factor) and factor >= 1.0):
        raise ValueError(f"--factor: must be >= 1 (a margin), got {factor}")
    out = dict(fixed or {})
    if key in out:
        raise ValueError(f"--set {key}: it is the key being solved for")
    return out


#: a JSBSim answer: (the key's value, the factored distance [m], the case flown there)
_Answer = tuple[float, float, CaseOutcome]


def _bisect(needed: Callable[[float], tuple[float, CaseOutcome]], good: float, bad: float,
            available_m: float) -> _Answer:
    """The last value of the key that fits between ``good`` (fits) and ``bad`` (does not), bisected until its
    distance is within ``TOLERANCE`` of the runway or the bracket closes."""
    best: _Answer | None = None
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
    return best


def solve(aircraft: str, key: str, available_m: float, distance: str = "liftoff", factor: float = 1.0,
          fixed: Mapping[str, Any] | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
          aircraft_root: str | Path | None = None) -> dict[str, Any]:
    """JSBSim's answer and each hand method's. Returns a dict as ``harness limit --json`` prints it."""
    fixed = _question(key, available_m, distance, factor, fixed)
    event, runs = EVENTS[distance], []

    def needed(x: float) -> tuple[float, CaseOutcome]:
        [o] = run_batch(aircraft, [dict(fixed, **{key: float(x)})], processes=1, case_timeout_s=case_timeout_s,
                        aircraft_root=aircraft_root)
        s = _distance(o, event)
        runs.append({key: float(x), "s_m": None if np.isinf(s) else s,
                     "status": o.result.status if o.ok and o.result is not None else o.error})
        return factor * s, o

    [first] = run_batch(aircraft, [fixed], processes=1, case_timeout_s=case_timeout_s,   # the model's own figures
                        aircraft_root=aircraft_root)
    if not first.ok:
        raise (ValueError if first.kind == "input" else RuntimeError)(first.error)
    lo, hi = search_range(key, _flown(first))
    grows = key != "headwind_mps"          # distance rises with x, except for the headwind
    easy, hard = (lo, hi) if grows else (hi, lo)
    s_easy, _ = needed(easy)
    if s_easy > available_m:
        raise NoAnswer(f"nothing fits: even at {key} = {easy:g} the {distance} distance x {factor:g} is "
                       f"{s_easy:.1f} m, over the {available_m:g} m available")
    s_hard, _o_hard = needed(hard)
    if s_hard <= available_m:
        raise NoAnswer(f"everything fits: even at {key} = {hard:g} (the end of its range) the {distance} "
                       f"distance x {factor:g} is {s_hard:.1f} m, within the {available_m:g} m available")
    value, s_fact, outcome = _bisect(needed, easy, hard, available_m)
    result = _flown(outcome)
    return {"solve": key, "value": value, "s_m": s_fact / factor, "distance": distance,
            "available_m": available_m, "factor": factor, "runs": runs,
            "envelope": envelope(key, value, result),
            "methods": hand_answers(result, key, available_m / factor, lo, hi) if distance == "liftoff"
            else {"note": "the hand methods give a ground roll only: no answer for the distance to 50 ft"}}


def _with(case_keys: Mapping[str, Any], key: str, x: float) -> dict[str, Any]:
    keys = dict(case_keys)
    keys[key] = x
    return keys


def _liftoff_cas_mps(result: RunResult) -> float:
    """The calibrated airspeed of the run at its lift-off [m/s] (ValueError where it did not lift off)."""
    liftoff = result.events.get("liftoff")
    if liftoff is None:
        raise ValueError(f"{result.aircraft}: the run did not lift off ({result.status}): no lift-off speed to end at")
    df = result.timehistory
    k = int(np.searchsorted(df["t_s"].to_numpy(), liftoff["t_s"]))
    return float(df["vcas_mps"].iloc[k])


def hand_answers(result: RunResult, key: str, s_target_m: float, lo: float,
                 hi: float) -> dict[str, dict[str, float | None]]:
    """Each hand method's own answer to the same question, (a) and (b), ending at JSBSim's lift-off speed."""
    v_lof = _liftoff_cas_mps(result)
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

    out: dict[str, dict[str, float | None]] = {}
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
