"""The flight manual's take-off technique an aircraft flies: flaps, and speeds by weight.

A manual's take-off chart prints its technique's speeds (lift-off, speed at 50 ft) in KIAS at
a few weights; the pilot flies those. Here they become calibrated airspeeds through the same
manual's airspeed calibration (``reference/airspeed_calibration.csv``) and speeds at any mass
through the fixed-lift-coefficient law of ``analytic.technique``. The figures are read from
``reference/`` (one file per table, a source per number), never typed here.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from analytic.aero import stall_speed_mps
from analytic.atmosphere import G0_MPS2, RHO_SL_KGM3
from analytic.technique import scaled_speed, speeds_for_weight
from harness.sim import units
from harness.sim.paths import JSBSIM_ROOT

if TYPE_CHECKING:
    import pandas as pd

FOLDER = JSBSIM_ROOT / "reference"


def _read_csv(path: Path) -> pd.DataFrame:
    # pandas imported where a table is first read: every command's start-up imports this module (through
    # harness.sim.model.aircraft), and most never read one
    import pandas as pd
    return pd.read_csv(path)


@lru_cache(maxsize=None)
def _calibration() -> pd.DataFrame:
    return _read_csv(FOLDER / "airspeed_calibration.csv")


@lru_cache(maxsize=None)
def _table(manual: str, flaps_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """One manual's calibration at one flap setting: (KIAS, KCAS), by KIAS; read once (a chart asks per cell)."""
    df = _calibration()
    rows = df[(df["manual"] == manual) & (df["flaps_deg"] == flaps_deg)].sort_values("kias")
    if rows.empty:
        raise ValueError(f"airspeed calibration: the {manual} manual's table for flaps {flaps_deg:g} deg "
                         "is not in reference/airspeed_calibration.csv")
    kias, kcas = rows["kias"].to_numpy(float), rows["kcas"].to_numpy(float)
    kias.setflags(write=False)      # shared by every caller: read-only
    kcas.setflags(write=False)
    return kias, kcas


def kias_to_kcas(kias: ArrayLike, manual: str = "172M", flaps_deg: float = 0.0) -> float | np.ndarray:
    """A manual's airspeed calibration (normal static source), linear between its rows [kt].

    Raises a ValueError naming the speed where it lies outside the rows the manual prints.
    """
    table_kias, table_kcas = _table(manual, float(flaps_deg))
    kias = np.asarray(kias, dtype=float)
    lo, hi = table_kias[0], table_kias[-1]
    if np.any((kias < lo) | (kias > hi)):
        raise ValueError(f"airspeed calibration: {kias} KIAS lies outside the {manual} manual's rows, "
                         f"flaps {flaps_deg:g} deg ({lo:g}-{hi:g} KIAS)")
    out = np.interp(kias, table_kias, table_kcas)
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
    mass_kg: tuple[float, ...]
    liftoff_cas_mps: tuple[float, ...]
    screen_cas_mps: tuple[float, ...]
    source: str

    def liftoff_at(self, mass_kg: float) -> float:
        """The manual's lift-off speed at ``mass_kg`` [m/s CAS]."""
        return float(speeds_for_weight(mass_kg, self.mass_kg, self.liftoff_cas_mps))

    def screen_at(self, mass_kg: float) -> float:
        """The manual's speed at 50 ft at ``mass_kg``, the climb-out speed [m/s CAS]."""
        return float(speeds_for_weight(mass_kg, self.mass_kg, self.screen_cas_mps))

    def rotation_at(self, mass_kg: float, v_r_mps: float, v_r_mass_kg: float) -> float:
        """A rotation speed known at one mass, at the same fraction of the lift-off speed at ``mass_kg`` [m/s CAS]."""
        return float(scaled_speed(mass_kg, v_r_mass_kg, v_r_mps, self.mass_kg, self.liftoff_cas_mps))


def _kcas_mps(kias: ArrayLike, manual: str, flaps_deg: float) -> tuple[float, ...]:
    return tuple(float(v) * units.KT_MPS for v in np.atleast_1d(kias_to_kcas(kias, manual, flaps_deg)))


@lru_cache(maxsize=None)
def c172m() -> Technique:
    """The 172M manual's short-field technique: flaps up, speeds at 2300, 2100, 1900 lb."""
    df = _read_csv(FOLDER / "poh_c172m_speeds_by_weight.csv")
    return Technique("172M", 0.0, tuple(df["weight_lb"] * units.LB_KG),
                     _kcas_mps(df["liftoff_kias"].to_numpy(float), "172M", 0.0),
                     _kcas_mps(df["speed_50ft_kias"].to_numpy(float), "172M", 0.0),
                     "reference/poh_c172m_speeds_by_weight.csv")


@lru_cache(maxsize=None)
def c172p() -> Technique:
    """The 172P manual's short-field technique: flaps 10 deg, its speeds at 2400 lb."""
    f = dict(_read_csv(FOLDER / "poh_c172p_figures.csv")[["name", "value"]].itertuples(index=False))
    flaps = float(f["flaps_deg"])
    return Technique("172P", flaps, (float(f["weight_lb"]) * units.LB_KG,),
                     _kcas_mps(float(f["liftoff_kias"]), "172P", flaps),
                     _kcas_mps(float(f["speed_50ft_kias"]), "172P", flaps),
                     "reference/poh_c172p_figures.csv")


@lru_cache(maxsize=None)
def document_stall_ratios() -> tuple[float, float, str]:
    """The document's take-off speeds over its stall speed: ``(v_LOF / v_S, v_2 / v_S, source)``.

    The appendix m-file's input comments print them (1.12 and 1.23, from v_R = 28.6, v_2 = 31.3,
    v_S = 25.5 m/s CAS); 14 CFR 23.51 asks for v_R >= v_S1 and 1.2 v_S1 at 50 ft.
    """
    df = _read_csv(JSBSIM_ROOT / "reference" / "document_figures.csv").set_index("name")
    return (float(df.loc["speed_over_stall_liftoff", "value"]), float(df.loc["speed_over_stall_50ft", "value"]),
            "the document's v_LOF = 1.12 v_S, v_2 = 1.23 v_S (appendix m-file; reference/document_figures.csv)")


@dataclass(frozen=True)
class StallRatios:
    """Take-off speeds as multiples of the model's own stall speed (a profile's ``stall_ratios``).

    For a model whose manual's speeds it cannot fly (its C_L,max is below the real aircraft's)
    or that has no manual: the lift-off and 50 ft speeds are ``liftoff`` and ``screen`` times
    the stall speed of Eq. (14) at the take-off mass, with the model's C_L,max at the take-off
    flaps (``harness.sim.flight.probe.measure_cl_max``) and sea-level density (a calibrated airspeed).
    """

    liftoff: float
    screen: float
    source: str
    #: the harness's default for a model without a manual's speeds (not asked for by a profile): where its
    #: C_L,max cannot be measured, the run falls back on the document's v_R and says so
    default: bool = False

    def technique(self, cl_max: float, wing_area_m2: float, flaps_deg: float, mass_kg: float, how: str) -> Technique:
        """The ``Technique`` these ratios give a model of ``cl_max`` and wing area [m^2], at ``mass_kg``."""
        v_s = float(stall_speed_mps(mass_kg, wing_area_m2, RHO_SL_KGM3, cl_max, G0_MPS2))
        return Technique("stall", float(flaps_deg), (float(mass_kg),), (self.liftoff * v_s,), (self.screen * v_s,),
                         f"{self.liftoff:g} and {self.screen:g} x the stall speed, {self.source}; {how}")


TECHNIQUES: dict[str, Callable[[], Technique]] = {"c172m": c172m, "c172p": c172p}
