"""An aircraft against its flight manual from Python, and one calibrated on it (``harness.validate``,
``harness.calibrate``): a ``Validation`` and a ``Calibrated`` folder."""
from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.runner.executor import CASE_TIMEOUT_S
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT
from harness.studies.validation import Validation

if TYPE_CHECKING:

    pass


# -- against the flight manual -----------------------------------------------------------------------------------
def validate(aircraft: str = DEFAULT_AIRCRAFT, *, charts: Sequence[str | Path] = (),
             climbs: Sequence[str | Path] = (), processes: int | None = None,
             case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
             use_cache: bool = True, large: bool = False) -> Validation:
    """Fly ``aircraft`` over every cell of ``charts`` and every row of ``climbs`` (``harness validate``).

    Every file is read and every speed checked before anything flies (a ValueError names the file, the
    column or row and the reason). A chart is a CSV in ``harness.io.manual_chart``'s format; a climb table
    the same with ``climb_speed_kias`` and ``rate_of_climb_fpm``.

    Parameters
    ----------
    aircraft
        as for ``fly``
    charts
        take-off charts: pressure altitude [ft or m], OAT [C], weight [lb or kg], ground roll and
        total over 50 ft [ft or m], optionally the technique's speeds [KIAS or KCAS] and flaps [deg], a source
    climbs
        climb tables: the same position columns, the climb speed [KIAS or KCAS] and the rate of climb
        [ft/min or m/s]
    processes
        worker processes (default: all cores)
    use_cache
        read a cell flown before with the same files, case and code from the cache
    large
        fly more than ``harness.reconcile.validate.MAX_CELLS`` chart cells and climb rows; refused otherwise

    Returns
    -------
    Validation
    """
    from harness.presentation import figures
    from harness.studies.validation import validate_aircraft
    got = validate_aircraft(aircraft, charts, climbs, processes=processes, case_timeout_s=case_timeout_s,
                            aircraft_root=aircraft_root, use_cache=use_cache, large=large)
    if got.cells is None:
        return got
    names = ", ".join(Path(c).name for c in dict.fromkeys(str(c) for c in charts))
    return replace(got, figure=figures.chart_error_maps(got.cells, f"{aircraft} against {names} [%]"))


@dataclass(frozen=True)
class Calibrated:
    """A project aircraft folder written by ``calibrate``.

    Attributes
    ----------
    folder
        the folder written (``takeoff.toml``, ``calibration.json``, ``README.md``)
    record
        the calibration record: ``constants`` (k_T [-], v_R [m/s CAS and kt CAS] at its mass [kg], q_R
        [deg/s], theta_R [deg] for the generic pilot), ``fitted``, ``residuals`` (the row's errors [%], the
        lift-off speed [kt CAS]), ``fit`` (tolerances, evaluations, restarts, the worst error in units of its
        tolerance, ``within_tolerances``), ``row`` and ``base`` (files, hashes, sources), ``derived``
    """

    folder: Path
    record: dict[str, Any] = field(repr=False)

    @property
    def within_tolerances(self) -> bool:
        """The fit met the row's tolerances (ground roll 3 %, total 5 %, lift-off speed 1 kt)."""
        return bool(self.record["fit"]["within_tolerances"])


def calibrate(base: str, chart: str | Path, name: str, *, out: str | Path | None = None,
              speeds: str | Path | None = None, airspeed_calibration: str | None = None,
              flaps_cmd_norm: float | None = None, mtow_lb: float | None = None,
              temperature_correction: str | None = None, start: tuple[float, float, float] | None = None,
              max_evaluations: int | None = None, aircraft_root: str | Path | None = None, replace: bool = False,
              climb: Iterable[str | Path] = (), say: Callable[[str], None] | None = None,
              progress: Callable[[str], None] | None = None) -> Calibrated:
    """Calibrate ``base`` on one row of its manual's take-off chart and write the aircraft folder ``name``.

    Three constants are fitted on the row alone (``harness.sim.model.calibration``): k_T, the propellers' thrust
    factor; v_R, the rotation speed; and q_R, the pilot's pitch rate (the project's pilot) or theta_R, the
    commanded rotation attitude (the generic pilot, whose climb-out attitude is measured on the model). Given the
    manual's climb table, a fourth is fitted on it alone: y, the power leaning gains over full rich
    (``harness.studies.climb_fit``).

    Parameters
    ----------
    base
        the JSBSim aircraft calibrated (a jsbsim package model or one of the project's; never copied)
    chart
        one row of the manual's take-off chart (``harness.io.manual_chart``'s CSV: one weight [lb or kg], one
        pressure altitude [ft or m], its temperatures [C], a source per row)
    name
        the new aircraft's folder name
    out
        where the folder is written (default the project's ``aircraft/``)
    speeds
        the technique by weight, CSV ``weight_lb, liftoff_kias, speed_50ft_kias, source``
    airspeed_calibration
        the manual whose KIAS-to-KCAS table (``reference/airspeed_calibration.csv``) applies
    flaps_cmd_norm
        the model's flap command for the chart's flaps [0..1]
    mtow_lb
        the maximum take-off weight [lb]
    temperature_correction
        "lycoming", to add Lycoming's power correction for temperature
    start
        the fit's start (k_T, v_R [kt CAS], q_R [deg/s] or theta_R [deg])
    max_evaluations
        the limit of row flights of each Nelder-Mead run (the first and each restart)
    aircraft_root
        a folder of your own aircraft, searched first
    replace
        write over an existing folder
    climb
        the manual's climb tables (``harness validate --climb``'s CSV): the leaned gain y is fitted on the rows
        flown leaned; the take-off row must be at or below the leaning altitude (3000 ft)
    say, progress
        callables that hear each line of what the command prints, and each evaluation of the fit

    Returns
    -------
    Calibrated
        the folder and its record

    Raises
    ------
    ValueError
        bad input; nothing written
    harness.studies.calibrate.FitFailed
        the fit did not converge; nothing written
    """
    from harness.studies.recipe import calibrate as recipe
    record, folder = recipe(base, chart, name, out=out, speeds_path=speeds,
                            airspeed_calibration=airspeed_calibration, flaps_cmd_norm=flaps_cmd_norm, mtow_lb=mtow_lb,
                            temperature_correction=temperature_correction, start=start,
                            max_evaluations=max_evaluations, aircraft_root=aircraft_root, replace=replace,
                            climb=tuple(climb), say=say or (lambda line: None), progress=progress)
    return Calibrated(folder, record)
