"""The step loops: JSBSim stepped to the end of a take-off, its channels recorded on the way.

A ``Recorder`` binds once to a loaded FDM the channels a time history holds (``CHANNELS``, every
contact's weight-on-wheels, every engine's thrust, engine 0's rpm and power, and c172_roll's polar
channels) and flies either loop:

- ``fly_takeoff``: the harness's script, whose events latch themselves at their exact step
  (``LATCHED``); the loop records every ``rate_hz / RECORD_HZ`` steps, watches only the nose wheel
  in between, and ends the run at the harness's limits (``T_LIMIT_S``, ``S_LIMIT_M`` after brake
  release, ``climb_limit_s`` after lift-off);
- ``fly_script``: a user's script run to its own end, its events found here per step (it latches none).

The hot loop is what the harness costs over bare stepping (bench/bench_harness_run.py measures it as a ratio),
hence the bound getters and the flat record list.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from harness.sim import units
from harness.sim.conditions import S_LIMIT_M, T_LIMIT_S
from harness.sim.flight import userscript
from harness.sim.record.timehistory import CHANNELS, ENGINE_POWER, ENGINE_RPM, LATCHED, RECORD_HZ

if TYPE_CHECKING:
    import jsbsim

    from harness.sim.model.aircraft_xml import AircraftXml


def property_node(pm: jsbsim.FGPropertyManager, name: str) -> jsbsim.FGPropertyNode:
    """The property ``name`` of a loaded model; ValueError naming it where the model has none."""
    node = pm.get_node(name)
    if node is None:
        raise ValueError(f"property {name}: the loaded model has no such property")
    return node


def next_lean_step(lean: Iterator[int], step: int) -> int:
    """The step at which the leaning (``lean_for_max_rpm``'s generator) looks again after ``step``; -1 once
    it is done (the mixture set, the brakes released)."""
    try:
        return step + next(lean)
    except StopIteration:
        return -1


class Recorder:
    """The recorded channels of one loaded FDM, and the loops that fly it.

    Parameters
    ----------
    fdm : the loaded FDM (after its first ``run_ic``)
    xml : the model's contacts and engines (``harness.sim.model.aircraft_xml.read_xml``)
    document_aero : the model carries the document's polar (c172_roll): its channels are recorded
    rate_hz : the integration rate [Hz]
    """

    def __init__(self, fdm: jsbsim.FGFDMExec, xml: AircraftXml, document_aero: bool, rate_hz: float) -> None:
        self.fdm, self.rate_hz = fdm, rate_hz
        pm = fdm.get_property_manager()
        names = CHANNELS + [f"gear/unit[{w.unit}]/WOW" for w in xml.contacts]
        if document_aero:
            names = [*names, "aero/polar/alpha-wing-deg", "aero/h_b-mac-ft", "aero/polar/phi-ground"]
        # every engine's thrust; the rpm and power of engine 0 (a turbine: N1 [%], no shaft power)
        names += [f"propulsion/engine[{i}]/thrust-lbs" for i in range(max(len(xml.engines), 1))]
        engine_channels = {ENGINE_RPM: ("propulsion/engine/engine-rpm", "propulsion/engine/n1"),
                           ENGINE_POWER: ("propulsion/engine/power-hp",)}
        nose = f"gear/unit[{xml.contacts[xml.nose_index].unit}]/WOW"
        self.getters: list[Callable[[], float]] = [property_node(pm, n).get_double_value for n in names]
        for channel, candidates in engine_channels.items():
            node = next((pm.get_node(c) for c in candidates if pm.hasNode(c)), None)
            self.getters.append(node.get_double_value if node is not None else (lambda: float("nan")))
            names.append(channel)
        #: the record's columns, JSBSim's property names (and ENGINE_RPM, ENGINE_POWER)
        self.names: list[str] = names
        self.nose_getter: Callable[[], float] = property_node(pm, nose).get_double_value

    @property
    def every(self) -> int:
        """Steps between two records."""
        return max(1, round(self.rate_hz / RECORD_HZ))

    def fly_takeoff(self, lean: Iterator[int] | None, lean_at: int,
                    climb_limit_s: float) -> tuple[np.ndarray, np.ndarray, int]:
        """Fly the harness's script: the records (a row per record), the nose wheel's WOW per step, the steps.

        ``lean``: the leaning's generator (``lean_for_max_rpm``), checked at step ``lean_at``; None
        and -1 when the mixture stays full rich. The full record every ``every`` steps; every step only the
        nose wheel until it leaves the ground after brake release. The other events are latched by the script
        at their exact step (``LATCHED``).
        """
        full_rows: list[float] = []
        nose_on: list[bool] = []
        step, lean_at, released = self._fly_run_up(lean, lean_at, full_rows, nose_on)
        if released is not None:
            step = self._fly_roll_and_climb(step, released, lean, lean_at, climb_limit_s, full_rows, nose_on)
        # the records laid end to end (a flat list converts several times faster than a list of rows)
        return np.array(full_rows, dtype=float).reshape(-1, len(self.names)), np.array(nose_on), step

    def _fly_run_up(self, lean: Iterator[int] | None, lean_at: int, full_rows: list[float],
                    nose_on: list[bool]) -> tuple[int, int, tuple[int, float] | None]:
        """The steps on the brakes, the leaning driven at its steps, to the record that sees the brakes released:
        (the steps flown, the leaning's next step, (the release's step, its distance north [ft]) or None where the
        script ended first)."""
        full_get, nose_get = self.getters, self.nose_getter
        every = self.every
        record, nose_append = full_rows.extend, nose_on.append
        phase_i, n_i = CHANNELS.index("takeoff/phase"), CHANNELS.index("position/from-start-neu-n-ft")
        run = self.fdm.run
        step = 0
        while run():
            if step == lean_at and lean is not None:
                lean_at = next_lean_step(lean, step)
            # the nose wheel every step: it may hop while the aircraft settles onto its gear from a start with
            # the lowest wheel just touching
            nose_append(nose_get() > 0.5)
            if step % every == 0:
                row = [g() for g in full_get]
                record(row)
                if row[phase_i] >= 2:
                    return step + 1, lean_at, (step, row[n_i])
            step += 1
        return step, lean_at, None

    def _fly_roll_and_climb(self, step: int, released: tuple[int, float], lean: Iterator[int] | None, lean_at: int,
                            climb_limit_s: float, full_rows: list[float], nose_on: list[bool]) -> int:
        """From the step after brake release (``released``: its step and distance north [ft]) to the script's
        end or the harness's limits: ``T_LIMIT_S``, ``S_LIMIT_M`` without a lift-off, ``climb_limit_s`` after
        it. The nose wheel every step until it leaves the ground, and the leaning at its steps where the brakes
        were released before it ended; returns the steps flown in all."""
        full_get, nose_get = self.getters, self.nose_getter
        every = self.every
        record, nose_append = full_rows.extend, nose_on.append
        phase_i, n_i = CHANNELS.index("takeoff/phase"), CHANNELS.index("position/from-start-neu-n-ft")
        release_step, n_released = released
        s_limit_ft = S_LIMIT_M / units.FT_M
        steps_limit = int(T_LIMIT_S * self.rate_hz)
        climb_steps = int(climb_limit_s * self.rate_hz)
        run = self.fdm.run
        nose_down, liftoff_step = True, None
        while run():
            if step == lean_at and lean is not None:
                lean_at = next_lean_step(lean, step)
            if nose_down:
                nose_down = nose_get() > 0.5
                nose_append(nose_down)
            if step % every == 0:
                row = [g() for g in full_get]
                record(row)
                if liftoff_step is None:
                    if row[phase_i] >= 4:
                        liftoff_step = step
                    elif step - release_step > steps_limit or row[n_i] - n_released > s_limit_ft:
                        break
                elif step - liftoff_step > climb_steps:
                    break
            step += 1
        return step

    def fly_script(self, runway_heading_rad: float) -> tuple[np.ndarray, np.ndarray, int, dict[str, Any], float]:
        """Step a user's script to its end, latching here per step the events it does not latch.

        Returns the records, the nose wheel's WOW per step, the steps, the latched events (``LATCHED``
        plus ``"vcas at lift-off"`` [m/s] and, for a script that starts in the air, ``"airborne
        start"``: its height [m] and CAS [kt]), and the script's end time [s].
        """
        probes = _ScriptProbes.of(self.fdm, runway_heading_rad)
        rows: list[list[float]] = []
        nose_on: list[bool] = []
        latched: dict[str, Any] = {name: -1.0 for name in LATCHED}
        latched["takeoff/release-n-ft"] = latched["takeoff/liftoff-n-ft"] = latched["takeoff/rotation-n-ft"] = 0.0
        latched["vcas at lift-off"] = np.nan
        still = (probes.t(), probes.n())
        running = self.fdm.run()
        if running and probes.wow() < 0.5 and probes.h_agl() * units.FT_M > userscript.AIRBORNE_START_M:
            latched["airborne start"] = (probes.h_agl() * units.FT_M, probes.vc())
            rows.append([g() for g in self.getters])
            nose_on.append(False)
            return np.array(rows), np.array(nose_on), 0, latched, probes.t()
        step = self._fly_script_steps(running, probes, still, rows, nose_on, latched)
        return np.array(rows), np.array(nose_on), step, latched, probes.t()

    def _fly_script_steps(self, running: bool, probes: _ScriptProbes, still: tuple[float, float],
                          rows: list[list[float]], nose_on: list[bool], latched: dict[str, Any]) -> int:
        """The step loop of a user's script from its first step (flown, ``running`` its outcome) to its end:
        the records and the nose wheel's WOW appended, the events latched; returns the steps flown."""
        full_get, nose_get, run = self.getters, self.nose_getter, self.fdm.run
        every = self.every
        wow, vg, t_node, n_node, vc = probes.wow, probes.vg, probes.t, probes.n, probes.vc
        rolling, airborne, step, nose_down = False, False, 0, True
        rolling_fps, still_fps = userscript.ROLLING_MPS / units.FPS_MPS, userscript.STILL_MPS / units.FPS_MPS
        while running:
            if nose_down:
                nose_on.extend([False] * (step - len(nose_on)))   # steps not recorded: the nose was off
                on = nose_get() > 0.5
                nose_on.append(on)
                nose_down = on or not rolling
            if rolling and not airborne and vg() <= still_fps:
                # at rest again before lift-off (a script that starts moving, settles onto its gear and
                # stops, or that taxis before its take-off): the roll starts from this rest
                rolling, nose_down = False, True
                latched.update(dict.fromkeys(_RESTARTED, -1.0))
            if not rolling:
                speed = vg()
                if speed <= still_fps:
                    still = (t_node(), n_node())
                elif speed > rolling_fps:
                    rolling = True
                    latched["takeoff/release-time-sec"], latched["takeoff/release-n-ft"] = still
            elif wow() < 0.5 and not airborne:
                airborne = True
                latched["takeoff/liftoff-time-sec"], latched["takeoff/liftoff-n-ft"] = t_node(), n_node()
                latched["vcas at lift-off"] = vc() * units.KT_MPS
                first = latched["takeoff/first-liftoff-time-sec"]      # the first since the roll began
                latched["takeoff/first-liftoff-time-sec"] = t_node() if first < 0.0 else first
            elif wow() > 0.5 and airborne:
                airborne = False
                latched["takeoff/touch-time-sec"] = t_node()
            if step % every == 0:
                rows.append([g() for g in full_get])
            step += 1
            running = run()
        return step


#: the events a user's script at rest again before lift-off starts afresh (``Recorder.fly_script``)
_RESTARTED = ("takeoff/liftoff-time-sec", "takeoff/first-liftoff-time-sec", "takeoff/touch-time-sec")


@dataclass(frozen=True)
class _ScriptProbes:
    """The bound getters ``Recorder.fly_script`` reads a user's script's events with (JSBSim's units)."""

    wow: Callable[[], float]        # any wheel on the ground
    vg: Callable[[], float]         # ground speed [ft/s]
    t: Callable[[], float]          # simulation time [s]
    n: Callable[[], float]          # distance along the runway, the script's initial heading [ft]
    vc: Callable[[], float]         # calibrated airspeed [kt]
    h_agl: Callable[[], float]      # height above the ground [ft]

    @classmethod
    def of(cls, fdm: jsbsim.FGFDMExec, runway_heading_rad: float) -> _ScriptProbes:
        pm = fdm.get_property_manager()
        north = property_node(pm, "position/from-start-neu-n-ft").get_double_value
        east = property_node(pm, "position/from-start-neu-e-ft").get_double_value
        cos_h, sin_h = np.cos(runway_heading_rad), np.sin(runway_heading_rad)

        def along() -> float:
            return north() * cos_h + east() * sin_h
        return cls(property_node(pm, "gear/wow").get_double_value,
                   property_node(pm, "velocities/vg-fps").get_double_value,
                   property_node(pm, "simulation/sim-time-sec").get_double_value, along,
                   property_node(pm, "velocities/vc-kts").get_double_value,
                   property_node(pm, "position/h-agl-ft").get_double_value)
