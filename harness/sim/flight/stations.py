"""The mass stations a case's mass goes to: the profile's point masses, then its fuel tanks.

A case asks for a take-off mass; JSBSim's model has its own loaded mass. The difference is spread
over the stations the profile names, in order: an increase fills each up to its capacity (a tank
its capacity, a point mass without limit), a decrease empties them in the same order, and a
profile with a signed ballast puts a decrease on its first point mass, which may go negative.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from harness.sim import units

if TYPE_CHECKING:
    import jsbsim

    from harness.sim.model.aircraft import AircraftProfile

#: [lb]: a mass given to the gram may round past the last station's capacity
ROUNDING_LBS = 0.01


@dataclass(frozen=True)
class MassStations:
    """The profile's mass stations on one loaded model, as loaded.

    Parameters
    ----------
    aircraft : the aircraft's name, for messages
    props : the JSBSim properties of the stations, in the order a change of mass fills them
    loaded_lbs : each station's weight as loaded [lb]
    capacity_lbs : the most each holds [lb] (inf: a point mass)
    signed_ballast : a decrease goes to the first station, which may go negative
    where : where the stations are named (the profile's file), for messages
    """

    aircraft: str
    props: tuple[str, ...]
    loaded_lbs: tuple[float, ...]
    capacity_lbs: tuple[float, ...]
    signed_ballast: bool = False
    where: str = "a profile (takeoff.toml beside the aircraft)"

    @classmethod
    def of(cls, fdm: jsbsim.FGFDMExec, profile: AircraftProfile) -> MassStations:
        """The stations ``profile`` names, read from the loaded ``fdm``."""
        props = tuple([f"inertia/pointmass-weight-lbs[{i}]" for i in profile.mass_pointmasses]
                      + [f"propulsion/tank[{i}]/contents-lbs" for i in profile.mass_tanks])
        return cls(profile.name, props, tuple(float(fdm[p]) for p in props),
                   tuple(station_capacity_lbs(fdm, p) for p in props), bool(profile.signed_ballast),
                   str(profile.profile_file or cls.where))

    @property
    def room_lbs(self) -> float:
        """What the stations take on top of the loaded model [lb] (inf with a point mass among them)."""
        return float(sum(c - w for c, w in zip(self.capacity_lbs, self.loaded_lbs, strict=True)))

    def weights_lbs(self, mass_kg: float, loaded_mass_kg: float) -> list[float]:
        """The stations' weights [lb] that make the model of ``loaded_mass_kg`` [kg] weigh ``mass_kg`` [kg]."""
        change = (mass_kg - loaded_mass_kg) / units.LB_KG
        if not self.props and abs(change) > ROUNDING_LBS:
            raise ValueError(f"mass_kg: {self.aircraft}'s profile names no point masses or tanks to take a change "
                             f"of mass (it flies at its loaded {loaded_mass_kg:.1f} kg); give [aircraft] "
                             f"mass_pointmasses or mass_tanks in {self.where}")
        if not self.props:
            return []
        weights = list(self.loaded_lbs)
        if change < 0.0 and self.signed_ballast:
            weights[0] += change
            return weights
        if change >= 0.0:
            for i in range(len(weights)):
                add = min(self.capacity_lbs[i] - weights[i], change)
                weights[i] += add
                change -= add
            if change > ROUNDING_LBS:
                raise ValueError(f"mass_kg: {mass_kg:.1f} kg is above what {self.aircraft} holds with its "
                                 f"mass stations full ({', '.join(self.props)})")
            return weights
        for i, w in enumerate(weights):
            take = min(w, -change)
            weights[i] -= take
            change += take
        if change < -1e-9:
            raise ValueError(f"mass_kg: {mass_kg:.1f} kg is below what {self.aircraft} weighs "
                             f"with its mass stations empty ({', '.join(self.props)})")
        return weights

    def apply(self, fdm: jsbsim.FGFDMExec, mass_kg: float, loaded_mass_kg: float) -> None:
        """Set the stations of ``fdm`` so that the model weighs ``mass_kg`` [kg]."""
        for prop, weight in zip(self.props, self.weights_lbs(mass_kg, loaded_mass_kg), strict=True):
            fdm[prop] = weight


def station_capacity_lbs(fdm: jsbsim.FGFDMExec, prop: str) -> float:
    """The most a station holds [lb]: a tank its contents over its fraction full; a point mass has no limit."""
    if not prop.startswith("propulsion/tank["):
        return float(np.inf)
    tank = prop.rsplit("/", 1)[0]
    full = fdm[f"{tank}/pct-full"] / 100.0
    return float(fdm[prop] / full) if full > 0.0 else float(np.inf)
