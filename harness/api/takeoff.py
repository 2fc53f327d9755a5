"""One JSBSim take-off from Python, and that take-off against every hand method (``harness.fly``,
``harness.compare``): a ``Run`` and a ``Comparison``."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pandas as pd

from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from harness.sim.record.timehistory import RunResult


# -- one JSBSim take-off --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Run:
    """One JSBSim take-off (``fly``).

    Attributes
    ----------
    result
        the harness's record of the run (``harness.sim.record.timehistory.RunResult``): what was flown
        (``conditions``, SI), the model's parameters (``model``), the rate and steps
    """

    result: RunResult = field(repr=False)

    @property
    def aircraft(self) -> str:
        return self.result.aircraft

    @property
    def status(self) -> str:
        """"ok", "no lift-off: <why>" or "not a take-off: <why>" (a run check broken)."""
        return self.result.status

    @property
    def events(self) -> dict[str, dict[str, float] | None]:
        """Event name -> ``{"t_s", "s_m"}`` from brake release (None where not reached): ``brake_release``,
        ``v_lof_crossing`` (the airspeed crossing v_LOF, the document's end of the ground roll), ``rotation``,
        ``nose_off``, ``liftoff`` (the wheels leave the runway for good), ``screen_50ft``."""
        return dict(self.result.events)

    @property
    def checks(self) -> dict[str, Any]:
        """The run checks (``harness.sim.record.timehistory.run_checks``): the measures and what broke."""
        return dict(self.result.checks)

    @property
    def timehistory(self) -> pd.DataFrame:
        """The time history, SI, one row per recorded step: ``t_s``, ``vcas_mps``, ``vtas_mps``, ``vg_mps``,
        ``s_m``, ``h_agl_m``, ``thrust_n``, ``drag_n``, ``lift_n``, ``gear_fx_n``, ``alpha_deg``,
        ``theta_deg``, ``rpm``, ``power_w``, ``rho_kgm3``, ``wow`` and the rest of ``harness.sim.flight.recorder``."""
        return self.result.timehistory

    def _event(self, name: str, key: str) -> float:
        e = self.result.events.get(name)
        return float(e[key]) if e else float("nan")

    @property
    def ground_roll_m(self) -> float:
        """Brake release to lift-off [m]; NaN without a lift-off."""
        return self._event("liftoff", "s_m")

    @property
    def liftoff_s(self) -> float:
        """Time from brake release to lift-off [s]; NaN without a lift-off."""
        return self._event("liftoff", "t_s")

    @property
    def total_50ft_m(self) -> float:
        """Brake release to 50 ft above the runway [m] (CS/FAR 23's screen height); NaN where not reached."""
        return self._event("screen_50ft", "s_m")

    def summary(self) -> str:
        """The run in a few lines, as ``harness run`` prints it."""
        return self.result.summary()

    def plot(self) -> Figure:
        """Airspeed and height against the distance from brake release, the events marked: a matplotlib Figure
        (``harness.presentation.figures.run_figure``; a notebook shows it as the cell's value)."""
        from harness.presentation import figures
        return figures.run_figure(self.result, f"{self.aircraft}: {self.status}")

    def __str__(self) -> str:
        return self.summary()

    def __repr__(self) -> str:
        c = self.result.conditions
        return (f"Run({self.aircraft!r}, mass_kg={c.mass_kg:.1f}, pressure_altitude_m={c.pressure_altitude_m:g}, "
                f"oat_c={c.oat_c:g}, status={self.status!r}, ground_roll_m={self.ground_roll_m:.1f}, "
                f"total_50ft_m={self.total_50ft_m:.1f})")


def fly(aircraft: str | None = DEFAULT_AIRCRAFT, *, case_file: str | Path | None = None, regulatory_wind: bool = False,
        rate_hz: float = 120.0, aircraft_root: str | Path | None = None, script: str | Path | None = None,
        case_timeout_s: float = CASE_TIMEOUT_S, root: str | Path | None = None, **case: Any) -> Run:
    """One JSBSim take-off of ``aircraft``, flown in a worker process (a JSBSim crash comes back as an error).

    Parameters
    ----------
    aircraft
        a project aircraft (``c172_roll``, ``c172m``, ``c172s``), a jsbsim package aircraft, or one in
        ``aircraft_root``; None with ``script``: the script's own
    case_file
        a case file (TOML, the keys of ``harness keys``); ``case`` overrides it key by key
    regulatory_wind
        count 50 % of a headwind and 150 % of a tailwind (JAR-OPS 1.530(c)(6))
    rate_hz
        JSBSim's integration rate [Hz]
    aircraft_root
        a folder of your own aircraft (DIR/NAME/NAME.xml, its takeoff.toml), searched first
    script
        your own JSBSim take-off script, flown as written under the harness's recorder and checks
    case_timeout_s
        wall-clock limit of the run [s]
    root
        another JSBSim root than the project's (its aircraft/, engine/, systems/, scripts/)
    **case
        the case keys (``mass_kg``, ``pressure_altitude_m``, ``oat_c``, ``surface``, ``headwind_mps``, ...)

    Returns
    -------
    Run
    """
    from harness.io.case_units import to_si
    from harness.io.caseio import read_case_file
    from harness.runner.batch import run_batch
    keys = dict(read_case_file(case_file)) if case_file else {}
    keys.update(case)
    keys = to_si(keys)
    [outcome] = run_batch(aircraft, [keys],
                          regulatory_wind=regulatory_wind, processes=1, rate_hz=rate_hz, root=root,
                          aircraft_root=aircraft_root, case_timeout_s=case_timeout_s, script=script)
    if outcome.ok and outcome.result is not None:
        return Run(outcome.result)
    raise (ValueError if outcome.kind == "input" else RuntimeError)(outcome.error)


# -- the run against the hand methods -------------------------------------------------------------------------
@dataclass(frozen=True)
class Comparison:
    """A JSBSim take-off against every hand method (``compare``).

    Attributes
    ----------
    table
        one row per method x thrust model: ``method``, ``thrust_model`` ("document": (a), the m-file's
        aeroplane and propeller under the run's conditions; "jsbsim": (b), matched to the run's own
        propeller, aerodynamics and friction), ``status`` ("ok", "no_liftoff", "not_applicable"), ``s_m`` [m],
        ``t_s`` [s], ``note`` (why, where not "ok"), ``ds_vs_crossing_pct``, ``dt_vs_crossing_pct`` (against
        JSBSim's v_LOF crossing), ``ds_vs_liftoff_pct``, ``dt_vs_liftoff_pct`` (against its lift-off) [%]
    reasons
        thrust model -> why its case could not be built ({} where both were)
    notes
        how (b) was read from the run where it is not plain
    gap_budget
        the gap between the matched ODE (b) and JSBSim at the v_LOF crossing split into its causes
        [m] (``harness.reconcile.compare.gap_budget``), or None with ``gap_budget_why``
    """

    run: Run = field(repr=False)
    table: pd.DataFrame
    reasons: dict[str, str]
    notes: tuple[str, ...]
    gap_budget: dict[str, float] | None
    gap_budget_why: str = ""

    def methods(self, thrust_model: str = "jsbsim") -> pd.DataFrame:
        """The rows of one thrust model ("document" or "jsbsim"), indexed by method."""
        return self.table[self.table["thrust_model"] == thrust_model].set_index("method")


def compare(run: Run) -> Comparison:
    """``run`` against every hand method of the document, (a) and (b).

    Each method (Eq. (5), Eq. (15), Eq. (23), Table 3's Euler, the ODEs) is solved twice: (a) for the m-file's
    aeroplane and propeller under the run's conditions, (b) matched to the run (its propeller's thrust
    against speed, its aerodynamics and friction as JSBSim flew them); each distance [m] and time [s] is set
    against JSBSim's v_LOF crossing and its lift-off [%].

    Parameters
    ----------
    run
        a ``Run`` of ``fly``

    Returns
    -------
    Comparison

    Raises
    ------
    ValueError
        where the run never crossed v_LOF or broke a run check: there is nothing to compare
    """
    from harness.reconcile.compare import compare_many, gap_budget, matched_ode_m
    result = run.result
    if result.events.get("v_lof_crossing") is None or result.checks.get("broken"):
        raise ValueError(f"{result.aircraft}: nothing to compare: {result.status}")
    [got] = compare_many([result])
    if got.table is None:
        raise ValueError(got.error or "no hand-method case could be built for this run")
    budget: dict[str, float] | None = None
    why = got.reasons.get("jsbsim", "")
    if got.matched is not None:
        try:
            budget = gap_budget(result, got.matched, s_model_m=matched_ode_m(got.table))
        except (ValueError, RuntimeError) as exc:
            why = str(exc)
    return Comparison(run, got.table, dict(got.reasons), tuple(got.notes), budget, why)
