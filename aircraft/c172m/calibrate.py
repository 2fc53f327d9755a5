#!/usr/bin/env python3
"""The calibration of c172m: three global constants, fitted on the sea-level row and its lift-off speed.

Usage (from the repo root): ``python aircraft/c172m/calibrate.py`` prints the fit, the
residuals and the figures that were not fitted; ``--write`` also writes the constants into
the model files.

Data it fits (issue 7): the sea-level row of the 172M flight manual's take-off chart,
``reference/poh_c172m_takeoff_sea_level.csv`` (from ``shared/POH-C172M-SL.md``): ground roll
and total over 50 ft at 0-40 C, 2300 lb, short field, flaps up; and that chart's lift-off
speed (``reference/poh_c172m_figures.csv``: 52 KIAS, which the manual's airspeed calibration,
flaps up 50 KIAS = 55 KCAS and 60 KIAS = 62 KCAS, puts at 56.4 KCAS), because the issue asks
for the manual's technique and the manual gives the lift-off speed, not the rotation. The
manual's climb rate, its speed at 50 ft and the static rpm are checks
(``tests/test_c172m.py``); the chart's other rows are not used, here or anywhere.

The constants:
1. ``v_R`` [kt CAS], the rotation speed (``ap/pilot/vr-kcas``): the manual gives the
   lift-off speed, not the speed at which the pilot starts to raise the nose.
2. ``k_T``, the installed thrust over the isolated blade-element propeller's
   (``<ct_factor>`` of ``engine/prop_DTM7553.xml``): the BEM neglects root losses and the
   blockage and scrubbing of the cowling and fuselage behind it.
3. ``q_R`` [deg/s], the pilot's pitch rate in the rotation (``ap/pilot/rotate-rate-degps``):
   the manual gives no figure for it.

The fit minimises the largest of the row's ten relative errors and its five lift-off speed
errors, each in units of its tolerance (ground roll 3 % and total over 50 ft 5 %, the issue's
targets; lift-off speed 1 kt, the weight it is given), because the targets hold in every
cell: a minimax (Chebyshev) fit, by Nelder-Mead (``scipy.optimize.minimize``) from the
constants in the files, within the bounds ``LOWER``/``UPPER``. A least-squares fit of the
same errors left the 0 C total at +5.02 % (measured). Without the lift-off speed the fit lifts
off 1.4-1.9 kt fast (measured with least squares).
"""
import argparse
import re
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from harness.io.reference import kias_to_kcas, poh_c172m_figures, poh_c172m_sea_level  # noqa: E402
from harness.sim import units  # noqa: E402
from harness.sim.session import Session  # noqa: E402

ROW = poh_c172m_sea_level()                                    # reference/poh_c172m_takeoff_sea_level.csv
LIFTOFF_KCAS = kias_to_kcas(poh_c172m_figures()["liftoff_kias"])   # 52 KIAS -> 56.4 KCAS
PROP = REPO / "engine" / "prop_DTM7553.xml"
MODEL = REPO / "aircraft" / "c172m" / "c172m.xml"


TOLERANCE_GROUND, TOLERANCE_TOTAL = 0.03, 0.05        # issue 7's targets on the row
TOLERANCE_LIFTOFF_KT = 1.0                             # the weight given to the lift-off speed [kt]
NAMES = ("k_T", "v_R [kt CAS]", "q_R [deg/s]")
# the first simplex's steps, coarse enough for a distance that moves in steps of dt (1/120 s)
STEPS = np.array([0.005, 0.5, 2.0])
LOWER, UPPER = np.array([0.5, 35.0, 1.0]), np.array([1.2, 60.0, 20.0])


def _set_ct_factor(path, k_t, digits):
    text = path.read_text()
    new = re.sub(r"<ct_factor>\s*[0-9.]+\s*</ct_factor>", f"<ct_factor> {k_t:.{digits}f} </ct_factor>", text)
    path.write_text(new)


def fly_row(k_t, v_r_kcas, rate_degps):
    """Fly the sea-level row with the constants; per cell (lift-off m, over 50 ft m, lift-off kt CAS)."""
    with tempfile.TemporaryDirectory(prefix="c172m-cal-") as tmp:
        root = Path(tmp)
        for folder in ("aircraft", "engine", "systems", "scripts"):
            shutil.copytree(REPO / folder, root / folder)
        _set_ct_factor(root / "engine" / PROP.name, k_t, 6)
        session = Session("c172m", root=root, properties={"ap/pilot/rotate-rate-degps": rate_degps})
        rows = []
        for oat_c in ROW["oat_c"]:
            r = session.run({"oat_c": oat_c, "v_lof_mps": v_r_kcas * units.KT_MPS})
            df = r.timehistory
            k = int(np.searchsorted(df["t_s"].to_numpy(), r.events["liftoff"]["t_s"]))
            rows.append((r.events["liftoff"]["s_m"], r.events["screen_50ft"]["s_m"],
                         df["vcas_mps"].iloc[k] / units.KT_MPS))
        session.close()
    return np.array(rows)


def residuals(rows):
    """Relative errors of the row's ground rolls and totals, and the lift-off speeds' errors [kt]."""
    return (rows[:, 0] / ROW["ground_roll_m"].to_numpy() - 1.0, rows[:, 1] / ROW["total_50ft_m"].to_numpy() - 1.0,
            rows[:, 2] - LIFTOFF_KCAS)


def objective(x):
    """The errors of the row and its lift-off speeds, each in units of its tolerance."""
    ground, total, speed = residuals(fly_row(*np.clip(x, LOWER, UPPER)))
    return np.concatenate([ground / TOLERANCE_GROUND, total / TOLERANCE_TOTAL, speed / TOLERANCE_LIFTOFF_KT])


def worst(x):
    """The largest error in units of its tolerance: <= 1 where every target is met."""
    return float(np.max(np.abs(objective(x))))


def current():
    """The constants as the model files hold them now."""
    k_t = float(re.search(r"<ct_factor>\s*([0-9.]+)\s*</ct_factor>", PROP.read_text()).group(1))
    model = MODEL.read_text()
    v_r = float(re.search(r'<property value="([0-9.]+)">\s*ap/pilot/vr-kcas ', model).group(1))
    rate = float(re.search(r'<property value="([0-9.]+)">\s*ap/pilot/rotate-rate-degps ', model).group(1))
    return np.array([k_t, v_r, rate])


def fit(x0=None):
    """The constants that minimise ``worst``, from ``x0`` (default: the files')."""
    x0 = current() if x0 is None else np.asarray(x0, dtype=float)
    simplex = np.array([x0, x0 + [STEPS[0], 0, 0], x0 + [0, STEPS[1], 0], x0 - [0, 0, STEPS[2]]])
    solution = minimize(worst, x0, method="Nelder-Mead",
                        options={"initial_simplex": simplex, "xatol": 1e-3, "fatol": 1e-3, "maxfev": 150})
    return np.clip(solution.x, LOWER, UPPER)


def write(k_t, v_r_kcas, rate_degps):
    _set_ct_factor(PROP, k_t, 4)
    model = MODEL.read_text()
    model = re.sub(r'<property value="[0-9.]+">(\s*ap/pilot/vr-kcas )', rf'<property value="{v_r_kcas:.2f}">\1', model)
    model = re.sub(r'<property value="[0-9.]+">(\s*ap/pilot/rotate-rate-degps )',
                   rf'<property value="{rate_degps:.2f}">\1', model)
    MODEL.write_text(model)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="write the constants into the model files")
    args = parser.parse_args()
    x = fit()
    ground, total, speed = residuals(fly_row(*x))
    print(", ".join(f"{name} = {value:.4g}" for name, value in zip(NAMES, x))
          + f"; worst error {worst(x):.3f} of its tolerance")
    for oat, g, t, v in zip(ROW["oat_c"], ground, total, speed):
        print(f"  {oat:4.0f} C: ground roll {100 * g:+5.1f} %, over 50 ft {100 * t:+5.1f} %, "
              f"lift-off {v + LIFTOFF_KCAS:5.1f} kt CAS (chart {LIFTOFF_KCAS:.1f})")
    if args.write:
        write(*x)
        print(f"written: {PROP.relative_to(REPO)}, {MODEL.relative_to(REPO)}")


if __name__ == "__main__":
    main()
