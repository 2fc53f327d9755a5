#!/usr/bin/env python3
"""The calibration of c172m: ``harness calibrate``'s recipe on c172m's own files, and its constants written into them.

Usage (from the repo root): ``python aircraft/c172m/calibrate.py`` prints the fit and the row's
residuals; ``--write`` also writes the constants into the model files. One recipe, not two:
the fit is ``harness.studies.recipe.calibrate`` (``harness calibrate --base c172m``) started from the
constants the files hold, where ``make calibrate``'s rerun (``results/calibrate_c172m/``) starts from
neutral ones; only the last step, writing the constants into the files, is c172m's own.

Data it fits: the sea-level row of the 172M flight manual's take-off chart,
``reference/poh_c172m_takeoff_sea_level.csv`` (the 172M POH's Section 5 chart): ground roll and total
over 50 ft at 0-40 C, 2300 lb, short field, flaps up; and the chart's lift-off speed, 52 KIAS, which the
manual's airspeed calibration puts at 56.4 KCAS. The manual's climb rate, its speed at 50 ft and the
static rpm are checks (``tests/aircraft/test_c172m.py``); the chart's other rows are not used, here or anywhere.

The constants (``harness.sim.model.calibration``):
1. ``k_T``, the installed thrust over the isolated blade-element propeller's (``<ct_factor>`` of
   ``engine/prop_DTM7553.xml``): the BEM neglects root losses and the blockage and scrubbing of the
   cowling and fuselage behind it.
2. ``v_R`` [kt CAS], the rotation speed (``ap/pilot/vr-kcas``): the manual gives the lift-off speed,
   not the speed at which the pilot starts to raise the nose.
3. ``q_R`` [deg/s], the pilot's pitch rate in the rotation (``ap/pilot/rotate-rate-degps``): the manual
   gives no figure for it.

The fit minimises the largest of the row's errors, each in units of its tolerance (ground roll 3 %, total
over 50 ft 5 %, lift-off speed 1 kt), by Nelder-Mead: a minimax (Chebyshev) fit, since the targets hold
in every cell. A least-squares fit of the same errors left the 0 C total at +5.02 % (measured).
"""
import argparse
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from harness.io.manual_chart import read_chart  # noqa: E402
from harness.sim import units  # noqa: E402
from harness.studies import calibrate as cal  # noqa: E402
from harness.studies.recipe import calibrate  # noqa: E402

ROW_FILE = REPO / "reference" / "poh_c172m_takeoff_sea_level.csv"
PROP = REPO / "engine" / "prop_DTM7553.xml"
MODEL = REPO / "aircraft" / "c172m" / "c172m.xml"
NAMES = cal.NAMES_BY_PILOT["own"]


def _number(pattern: str, text: str, where: Path) -> float:
    """The number ``pattern`` captures in ``text`` (ValueError naming the file where it does not)."""
    found = re.search(pattern, text)
    if found is None:
        raise ValueError(f"{where}: no {pattern!r} in it")
    return float(found.group(1))


def _start(x: np.ndarray) -> tuple[float, float, float]:
    """The fit's start, (k_T, v_R [kt CAS], q_R [deg/s]), from the constants as the files hold them."""
    k_t, v_r, rate = (float(v) for v in x)
    return k_t, v_r, rate


def current() -> np.ndarray:
    """The constants as the model files hold them now: k_T, v_R [kt CAS], q_R [deg/s]."""
    k_t = _number(r"<ct_factor>\s*([0-9.]+)\s*</ct_factor>", PROP.read_text(), PROP)
    model = MODEL.read_text()
    v_r = _number(r'<property value="([0-9.]+)">\s*ap/pilot/vr-kcas ', model, MODEL)
    rate = _number(r'<property value="([0-9.]+)">\s*ap/pilot/rotate-rate-degps ', model, MODEL)
    return np.array([k_t, v_r, rate])


def row_fit() -> cal.Fit:
    """The recipe's fit of c172m on its row (``harness.studies.calibrate.Fit``), the constants laid on c172m."""
    aircraft = REPO / "aircraft"
    technique, _ = cal.resolved("c172m", aircraft)
    row = cal.chart_row(read_chart(ROW_FILE), technique)
    return cal.Fit("c172m", row, aircraft, technique.liftoff_at(row.mass_kg), pilot="own")


def worst(x) -> float:
    """The row's largest error in units of its tolerance with the constants ``x``: <= 1 where every target is met."""
    return row_fit().worst(np.asarray(x, dtype=float))


def write(k_t: float, v_r_kcas: float, rate_degps: float) -> None:
    text = PROP.read_text()
    PROP.write_text(re.sub(r"<ct_factor>\s*[0-9.]+\s*</ct_factor>", f"<ct_factor> {k_t:.4f} </ct_factor>", text))
    model = MODEL.read_text()
    model = re.sub(r'<property value="[0-9.]+">(\s*ap/pilot/vr-kcas )', rf'<property value="{v_r_kcas:.2f}">\1', model)
    model = re.sub(r'<property value="[0-9.]+">(\s*ap/pilot/rotate-rate-degps )',
                   rf'<property value="{rate_degps:.2f}">\1', model)
    MODEL.write_text(model)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="write the constants into the model files")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="c172m-cal-") as tmp:
        record, _ = calibrate("c172m", ROW_FILE, "c172m_fit", out=tmp, airspeed_calibration="172M",
                              start=_start(current()), say=print)
    c = record["constants"]
    x = (c["ct_factor"], c["v_rotate_cas_mps"] / units.KT_MPS, c["rotate_rate_degps"])
    print(", ".join(f"{name} = {value:.4g}" for name, value in zip(NAMES, x, strict=True))
          + f"; worst error {record['fit']['worst']:.3f} of its tolerance")
    for r in record["residuals"]:
        print(f"  {r['oat_c']:4.0f} C: ground roll {r['ground_roll_error_pct']:+5.1f} %, over 50 ft "
              f"{r['total_error_pct']:+5.1f} %, lift-off {r['liftoff_kcas']:5.1f} kt CAS")
    if args.write:
        write(*x)
        print(f"written: {PROP.relative_to(REPO)}, {MODEL.relative_to(REPO)}")


if __name__ == "__main__":
    main()
