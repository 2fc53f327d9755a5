"""The flight manual's take-off technique an aircraft flies: flaps, and speeds by weight.

A manual's take-off chart prints its technique's speeds (lift-off, speed at 50 ft) in KIAS at
a few weights; the pilot flies those. Here they become calibrated airspeeds through the same
manual's airspeed calibration (``reference/airspeed_calibration.csv``) and speeds at any mass
through the fixed-lift-coefficient law of ``analytic.technique``. The figures are read from
``reference/`` (one file per table, a source per number), never typed here.
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from analytic.technique import scaled_speed, speeds_for_weight
from harness.sim import units
from harness.sim.paths import JSBSIM_ROOT

FOLDER = JSBSIM_ROOT / "reference"


@lru_cache(maxsize=None)
def _calibration():
    return pd.read_csv(FOLDER / "airspeed_calibration.csv")


def kias_to_kcas(kias, manual="172M", flaps_deg=0.0):
    """A manual's airspeed calibration (normal static source), linear between its rows [kt].

    Raises a ValueError naming the speed where it lies outside the rows the manual prints.
    """
    df = _calibration()
    rows = df[(df["manual"] == manual) & (df["flaps_deg"] == float(flaps_deg))].sort_values("kias")
    if rows.empty:
        raise ValueError(f"airspeed calibration: the {manual} manual's table for flaps {flaps_deg:g} deg "
                         "is not in reference/airspeed_calibration.csv")
    kias = np.asarray(kias, dtype=float)
    lo, hi = rows["kias"].iloc[0], rows["kias"].iloc[-1]
    if np.any((kias < lo) | (kias > hi)):
        raise ValueError(f"airspeed calibration: {kias} KIAS lies outside the {manual} manual's rows, "
                         f"flaps {flaps_deg:g} deg ({lo:g}-{hi:g} KIAS)")
    out = np.interp(kias, rows["kias"].to_numpy(float), rows["kcas"].to_numpy(float))
    return float(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class Technique:
    """A manual's take-off technique in calibrated airspeeds, SI.

    Parameters
    ----------
    manual : which manual (a row key of ``reference/airspeed_calibration.csv``)
    flaps_deg : take-off flaps [deg]
    mass_kg : the weights the manual prints its speeds at [kg]
    liftoff_cas_mps, screen_cas_mps : its lift-off speed and speed at 50 ft there [m/s CAS]
    source : the file the speeds come from
    """

    manual: str
    flaps_deg: float
    mass_kg: tuple
    liftoff_cas_mps: tuple
    screen_cas_mps: tuple
    source: str

    def liftoff_at(self, mass_kg):
        """The manual's lift-off speed at ``mass_kg`` [m/s CAS]."""
        return float(speeds_for_weight(mass_kg, self.mass_kg, self.liftoff_cas_mps))

    def screen_at(self, mass_kg):
        """The manual's speed at 50 ft at ``mass_kg``, the climb-out speed [m/s CAS]."""
        return float(speeds_for_weight(mass_kg, self.mass_kg, self.screen_cas_mps))

    def rotation_at(self, mass_kg, v_r_mps, v_r_mass_kg):
        """A rotation speed known at one mass, at the same fraction of the lift-off speed at ``mass_kg`` [m/s CAS]."""
        return float(scaled_speed(mass_kg, v_r_mass_kg, v_r_mps, self.mass_kg, self.liftoff_cas_mps))


def _kcas_mps(kias, manual, flaps_deg):
    return tuple(float(v) * units.KT_MPS for v in np.atleast_1d(kias_to_kcas(kias, manual, flaps_deg)))


@lru_cache(maxsize=None)
def c172m():
    """The 172M manual's short-field technique: flaps up, speeds at 2300, 2100, 1900 lb."""
    df = pd.read_csv(FOLDER / "poh_c172m_speeds_by_weight.csv")
    return Technique("172M", 0.0, tuple(df["weight_lb"] * units.LB_KG),
                     _kcas_mps(df["liftoff_kias"].to_numpy(float), "172M", 0.0),
                     _kcas_mps(df["speed_50ft_kias"].to_numpy(float), "172M", 0.0),
                     "reference/poh_c172m_speeds_by_weight.csv")


@lru_cache(maxsize=None)
def c172p():
    """The 172P manual's short-field technique: flaps 10 deg, its speeds at 2400 lb."""
    f = dict(pd.read_csv(FOLDER / "poh_c172p_figures.csv")[["name", "value"]].itertuples(index=False))
    flaps = float(f["flaps_deg"])
    return Technique("172P", flaps, (float(f["weight_lb"]) * units.LB_KG,),
                     _kcas_mps(float(f["liftoff_kias"]), "172P", flaps),
                     _kcas_mps(float(f["speed_50ft_kias"]), "172P", flaps),
                     "reference/poh_c172p_figures.csv")


TECHNIQUES = {"c172m": c172m, "c172p": c172p}
