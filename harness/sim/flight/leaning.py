"""Leaning for maximum rpm in a full-throttle static run-up, as the 172M flight manual asks.

The manual's take-off chart (Cessna 172M POH, 1976, section 5, take-off distance, note 1) and its short-field
procedure lean the mixture "to give maximum RPM in a full-throttle static run-up" before
a take-off from fields above 3000 ft, and keep it full rich below. The harness does that
for every aircraft it flies, on the brakes, before brake release, case by case.

How the maximum is found: with the throttle fixed, a fixed-pitch propeller turns faster
exactly when the engine gives more torque at the same rpm, and JSBSim's piston engine
answers a mixture change within the step (its fuel flow follows the mixture lever; only
the rpm lags, by seconds, behind the propeller's inertia). So the search sweeps the
mixture from full rich towards lean in steps of ``MIXTURE_STEP``, holds each for two
steps, and compares the torque (power over rpm); it stops once the torque has fallen
``STOP_DROP`` below the best seen (past the peak, long before the engine could stall),
takes the best (the richest of equals), and then lets the rpm settle before the brakes
are released. Comparing torque, not the lagging rpm, is what makes a fine sweep cheap and
unbiased; ``tests/aircraft/test_engine.py`` checks that a slow, fully settled sweep finds no
higher rpm.

Where the field is so high that full rich would drown the engine, the sweep starts from the
richest mixture that still runs (``richest_running_mixture``), as a pilot at such a field leans
for smooth running before the run-up: JSBSim's piston engine makes its equivalence ratio
1.3 x mixture x 101325 Pa / p_amb (FGPiston::doFuelFlow), so full rich at 10 000 ft is
phi = 1.89, past the end of its mixture-efficiency table (fuel/air 0.125, phi 1.84), and the
engine stops before the search could begin (the take-off then "levels off at 1.3 kt").
"""
from __future__ import annotations

from collections.abc import Generator, Iterator
from typing import TYPE_CHECKING, Any

import numpy as np

from harness.sim import units

if TYPE_CHECKING:
    import jsbsim

#: pressure altitude above which the manual leans (its "fields above 3000 ft elevation") [m]
LEAN_ABOVE_M = 3000.0 * units.FT_M
MIXTURE_STEP = 0.01
STOP_DROP = 0.03
FULL_THROTTLE_SETTLE_S = 3.0     # full throttle on the brakes (script phase 1) before the search starts
SETTLE_CHECK_S = 0.5             # after the search: rpm settled when it moves < SETTLED_RPM in this time
SETTLED_RPM = 0.2
SETTLE_LIMIT_S = 30.0
#: JSBSim's piston engine: equivalence ratio = PHI_PER_MIXTURE x mixture x P_SL_PA / p_amb (FGPiston.cpp,
#: doFuelFlow). Its default mixture-efficiency table ends at fuel/air 0.125 (phi 1.84): where full rich is richer
#: than PHI_FULL_RICH_RUNS (fuel/air 0.121, efficiency 0.46) the sweep starts at PHI_RUNNING (fuel/air 0.115,
#: efficiency 0.72) instead; below about 8500 ft full rich runs and the sweep starts there, as it always did
PHI_PER_MIXTURE = 1.3
P_SL_PA = 101325.0
PHI_FULL_RICH_RUNS = 1.78
PHI_RUNNING = 1.69


def richest_running_mixture(p_amb_pa: float) -> float:
    """Full rich (1) where JSBSim's piston engine runs on it at ``p_amb_pa``, else the mixture of ``PHI_RUNNING``."""
    delta = p_amb_pa / P_SL_PA
    if PHI_PER_MIXTURE / delta <= PHI_FULL_RICH_RUNS:
        return 1.0
    return float(PHI_RUNNING / PHI_PER_MIXTURE * delta)


def needs_leaning(pressure_altitude_m: float) -> bool:
    """True above 3000 ft pressure altitude (172M flight manual, take-off chart note 1)."""
    return pressure_altitude_m > LEAN_ABOVE_M


def _sweep_mixtures(fdm: jsbsim.FGFDMExec, levers: list[str],
                    richest: float) -> Generator[int, None, tuple[float, int]]:
    """The sweep from ``richest`` towards lean, two steps a mixture, stopped once the torque has fallen
    ``STOP_DROP`` below the best: returns (the best mixture, the mixtures tried)."""
    best_torque, best_mixture, tried = -np.inf, richest, 0
    for mixture in np.arange(richest, 0.3, -MIXTURE_STEP):
        for lever in levers:
            fdm[lever] = float(mixture)
        yield 2
        tried += 1
        torque = fdm["propulsion/engine/power-hp"] / max(fdm["propulsion/engine/engine-rpm"], 1.0)
        if torque > best_torque * (1.0 + 1e-9):
            best_torque, best_mixture = torque, float(mixture)
        elif torque < best_torque * (1.0 - STOP_DROP):
            break
    return best_mixture, tried


def _settle_rpm(fdm: jsbsim.FGFDMExec, rate_hz: float) -> Generator[int, None, float]:
    """Wait ``SETTLE_CHECK_S`` at a time, at most ``SETTLE_LIMIT_S``, until the rpm moves less than
    ``SETTLED_RPM``: returns the rpm."""
    wait = max(1, round(SETTLE_CHECK_S * rate_hz))
    rpm = fdm["propulsion/engine/engine-rpm"]
    for _ in range(int(SETTLE_LIMIT_S / SETTLE_CHECK_S)):
        yield wait
        rpm, before = fdm["propulsion/engine/engine-rpm"], rpm
        if abs(rpm - before) < SETTLED_RPM:
            break
    return float(rpm)


def lean_for_max_rpm(fdm: jsbsim.FGFDMExec, rate_hz: float, outcome: dict[str, Any],
                     n_engines: int = 1) -> Iterator[int]:
    """A generator the run loop drives: each ``next`` does one stage and yields the steps to wait.

    Ends by moving the script's brake release (``takeoff/release-at-sec``) to now, once the rpm
    has settled on the best mixture. ``outcome`` (a dict) receives ``mixture``, ``rpm`` and
    the number of mixtures tried. A twin's engines get the same mixture (engine 0 is the one read).
    """
    levers = ["fcs/mixture-cmd-norm"] + [f"fcs/mixture-cmd-norm[{i}]" for i in range(1, n_engines)]
    richest = richest_running_mixture(fdm["atmosphere/P-psf"] * units.PSF_PA)
    while fdm["takeoff/phase"] < 1:          # the script's run-up: full throttle on the brakes
        if richest < 1.0:                    # the script's set-up sets full rich: leaned for smooth running
            for lever in levers:
                fdm[lever] = richest
        yield 1
    yield max(1, round(FULL_THROTTLE_SETTLE_S * rate_hz))
    best_mixture, tried = yield from _sweep_mixtures(fdm, levers, richest)
    for lever in levers:
        fdm[lever] = best_mixture
    rpm = yield from _settle_rpm(fdm, rate_hz)
    outcome.update(mixture=best_mixture, rpm=rpm, mixtures_tried=tried)
    fdm["takeoff/release-at-sec"] = fdm["simulation/sim-time-sec"]
