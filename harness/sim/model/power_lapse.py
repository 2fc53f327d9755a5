"""A base piston engine's full-throttle power lapse held to Gagg-Ferrar: the correction and its system, no JSBSim.

Why: JSBSim's piston engine makes its indicated power from the *fuel* flow (FGPiston::doEnginePower, fuel flow /
ISFC x the mixture efficiency), and at a fixed mixture lever that fuel flow hardly changes with altitude: the
air mass falls with the ambient pressure, but the equivalence ratio the lever gives rises as 1 / p_amb
(FGPiston::doFuelFlow). So the power falls only as the mixture runs off the rich end of the efficiency table. How
far that is from a real engine depends on the engine file: measured on the jsbsim package's c172r (IO-360 file)
at full rich, the static torque at 3000 ft is 0.956 of sea level's, where Gagg-Ferrar gives 0.904; the project's
own O-320 file (c172m) gives 0.886.

The independent law: P / P_SL = 1.132 sigma - 0.132 (Gagg & Farrar, *Altitude performance of aircraft engines
equipped with gear-driven superchargers*, SAE paper 340096, 1934; as given by Gudmundsson, *General Aviation
Aircraft Design*, 2014, Eq. (7-16)), on the standard day at the pressure altitude, at constant rpm and best-power
mixture. The engine maker's charts agree: Lycoming's full-throttle curves of the O-360-A (180 hp) and IO-360-A
(200 hp), as digitised in K. Horton's AeroCalc (``aerocalc/engine/lycoming/o360a.py``, ``io360a.py``), are linear
in sigma with slopes 1.129 and 1.138 at 2700 rpm, within 0.2 % of the law to 10 000 ft. The
audit compares the *torque* of the full-throttle static run-up (power over rpm, so that the static rpm's own
change with density does not enter). The temperature at a pressure altitude is a separate effect, Lycoming's
sqrt(T_std / T) (``systems/o320_temperature.xml``), as the engine maker's charts separate them: pressure altitude
on the standard day first, then "approximately 1 % for each 10 F" of intake temperature (Lycoming O-540/IO-540
operator's manual, section 3, "using curve to find actual horsepower").

The correction: a factor k(h_p) on the engine's indicated power, written as ISFC / k each step by a system added
to the sandbox copy of the base's file (never to the base's files), a table on pressure altitude. The factors
are measured (``harness.studies.engine_audit``): the run-up torque ratio at best-power mixture (leaned for maximum
rpm at every altitude: the law's and the engine maker's charts' mixture), then k = law / measured, again with
the factors applied until the torque follows the law (the friction, not scaled, makes the brake torque move by
more than k). What the manual's technique then costs below 3000 ft, full rich instead of best power, is the base
engine's own mixture physics, measured and reported beside the literature, not corrected.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from analytic.atmosphere import density_kgm3
from analytic.thrust import power_ratio
from harness.sim import units

LAW = "gagg-ferrar"
LAW_SOURCE = ("Gagg & Farrar (SAE 340096, 1934), P/P_SL = 1.132 sigma - 0.132 at constant rpm on the standard "
              "day, as given by Gudmundsson, General Aviation Aircraft Design (2014), Eq. (7-16); Lycoming's O-360-A "
              "and IO-360-A full-throttle curves (as digitised in K. Horton's AeroCalc) lie within 0.2 % of it to "
              "10 000 ft")
#: the pressure altitudes of the audit and of the correction's table [ft], up to the highest a 172 manual prints
#: (12 000 ft); the table holds its end values beyond
AUDIT_ALTITUDES_FT = (0.0, 1000.0, 2000.0, 3000.0, 4000.0, 6000.0, 8000.0, 10000.0, 12000.0)
#: the property the base engine's ISFC (as loaded) is declared in, and the correction's factor
BASE_BSFC = "propulsion/lapse/bsfc-base-lbs_hphr"
FACTOR = "propulsion/lapse/power-factor"
#: a calibration's leaned gain y (``harness.sim.model.calibration``) and whether the technique has leaned the engine
#: (1) or flies it full rich (0): the session sets it before each flight
LEANED_GAIN = "propulsion/lapse/leaned-gain"
LEANED = "propulsion/lapse/leaned"
#: the table of a system that corrects no lapse, only the leaned gain [m]
NO_LAPSE = ((0.0, 1.0), (3657.6, 1.0))
ENGINE_BSFC = "propulsion/engine/bsfc-lbs_hphr"


def law_ratio(pressure_altitude_m: float | np.ndarray) -> float | np.ndarray:
    """Gagg-Ferrar's full-throttle power at ``pressure_altitude_m`` on the standard day over sea level's [-]."""
    return power_ratio(density_kgm3(pressure_altitude_m), LAW)


def next_factors(factors: Sequence[float], measured_ratio: Sequence[float],
                 target_ratio: Sequence[float]) -> tuple[float, ...]:
    """The correction's factors after a measurement flown with ``factors``: each times target / measured.

    ValueError where a measured ratio is not a positive number (an engine that did not run).
    """
    out = []
    for k, m, t in zip(factors, measured_ratio, target_ratio, strict=True):
        if not (np.isfinite(m) and m > 0.0):
            raise ValueError(f"engine audit: a measured torque ratio of {m!r}: the engine did not run")
        out.append(float(k * t / m))
    return tuple(out)


def check_table(altitudes_m: Sequence[float], factors: Sequence[float]) -> None:
    """ValueError unless the table's altitudes rise and every factor lies in [0.5, 2]."""
    if len(altitudes_m) != len(factors) or len(altitudes_m) < 2:
        raise ValueError("power lapse correction: give at least two altitudes, one factor each")
    if np.any(np.diff(np.asarray(altitudes_m, dtype=float)) <= 0.0):
        raise ValueError("power lapse correction: the pressure altitudes must rise")
    for f in factors:
        if not (np.isfinite(f) and 0.5 <= f <= 2.0):
            raise ValueError(f"power lapse correction: factor {f!r} lies outside [0.5, 2]")


def system_element(altitudes_m: Sequence[float], factors: Sequence[float], output: str,
                   leaned_gain: bool = False) -> ET.Element:
    """The ``<system>`` that writes ISFC_base / k(h_p) into ``output`` each step.

    ``output``: the engine's ``propulsion/engine/bsfc-lbs_hphr``, or, where the temperature correction is
    added after it, that system's standard-day BSFC, which it then multiplies by its own factor.
    ``leaned_gain``: k(h_p) times 1 + y ``LEANED``, y the property ``LEANED_GAIN`` (both declared by the
    caller), so that a leaned engine makes y more power than at full rich.
    """
    check_table(altitudes_m, factors)
    system = ET.Element("system", name="power_lapse_correction")
    channel = ET.SubElement(system, "channel", name="Full-throttle power lapse to Gagg-Ferrar")
    factor = ET.SubElement(channel, "fcs_function", name=FACTOR)
    ET.SubElement(factor, "description").text = (
        "k(h_p): the base engine's measured lapse corrected to " + LAW_SOURCE)
    function = ET.SubElement(factor, "function")
    if leaned_gain:
        function = ET.SubElement(function, "product")
        gain = ET.SubElement(function, "sum")
        ET.SubElement(gain, "value").text = "1"
        on = ET.SubElement(gain, "product")
        ET.SubElement(on, "property").text = LEANED_GAIN
        ET.SubElement(on, "property").text = LEANED
    table = ET.SubElement(function, "table")
    ET.SubElement(table, "independentVar", lookup="row").text = "atmosphere/pressure-altitude"
    rows = "\n".join(f"{h / units.FT_M:.1f} {k:.6f}" for h, k in zip(altitudes_m, factors, strict=True))
    ET.SubElement(table, "tableData").text = "\n" + rows + "\n"
    bsfc = ET.SubElement(channel, "fcs_function", name="propulsion/lapse/bsfc-lbs_hphr")
    quotient = ET.SubElement(ET.SubElement(bsfc, "function"), "quotient")
    ET.SubElement(quotient, "property").text = BASE_BSFC
    ET.SubElement(quotient, "property").text = FACTOR
    ET.SubElement(bsfc, "output").text = output
    return system


def write_system(path: Path, altitudes_m: Sequence[float], factors: Sequence[float], output: str,
                 leaned_gain: bool = False) -> Path:
    """``system_element`` written to ``path`` (the session's sandbox), for ``xmlprep.add_system``."""
    ET.ElementTree(system_element(altitudes_m, factors, output, leaned_gain)).write(path)
    return path
