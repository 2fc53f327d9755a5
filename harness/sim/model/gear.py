"""The layout of a model's landing gear, read from its contact points: is it a tail-dragger, which can it stand on?

A tail-dragger stands on two main wheels ahead of its centre of gravity and a tail wheel (or
skid) aft of it; a tricycle on a nose wheel ahead and its mains aft. Which one a model has is
read from the wheels' locations in the structural frame (``harness.sim.model.aircraft_xml.Contact``: x aft,
y right, z up, inches) and the loaded CG's x, never typed per aircraft.

The three-point attitude is the pitch at which the mains and the tail wheel touch together: a
point ``dx`` aft of the main axle and ``dz`` above it comes down to the main wheels' ground at
a nose-up pitch ``theta`` with ``dz cos(theta) = dx sin(theta)``, so ``theta = atan2(dz, dx)``
(the tyres' and struts' compression under load is left out: it moves the answer by a few
tenths of a degree on the jsbsim package's J3Cub, 12.1 deg from its file, 11.7 deg at rest).
"""
from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from harness.sim.model.aircraft_xml import Contact

#: the attitude a tail-dragger's pilot raises the tail to in the roll [deg]: the structural frame's x axis
#: (the fuselage datum, in which JSBSim's body axes and the contact points are given) level
THETA_TAIL_UP_DEG = 0.0


@dataclass(frozen=True)
class TailDragger:
    """A tail-dragger's gear: its main wheels, its tail wheel, and its three-point attitude [deg]."""

    mains: tuple[Contact, ...]
    tail: Contact
    three_point_deg: float

    def describe(self) -> str:
        """One line: which wheels, where, and the attitude they give."""
        mains = ", ".join(m.name for m in self.mains)
        return (f"main wheels {mains} ahead of the CG, tail wheel {self.tail.name} aft of it: "
                f"three-point attitude {self.three_point_deg:.1f} deg from the contact points")


def three_point_deg(mains: Sequence[Contact], tail: Contact) -> float:
    """The nose-up pitch at which ``tail`` touches the ground the ``mains`` stand on [deg]."""
    x_main = float(np.mean([m.x_in for m in mains]))
    z_main = float(np.mean([m.z_in for m in mains]))
    return float(np.degrees(np.arctan2(tail.z_in - z_main, tail.x_in - x_main)))


def tail_dragger(wheels: Sequence[Contact], cg_x_in: float) -> TailDragger | None:
    """The gear of ``wheels`` as a tail-dragger's, or None where it is not one.

    Parameters
    ----------
    wheels : the contacts the aircraft stands on (its wheels and skids that carry weight at rest)
    cg_x_in : the loaded CG's x in the same structural frame [in, aft positive]

    A tail-dragger: exactly one wheel aft of the CG (the tail wheel) and at least two ahead of it
    on either side of the centre line (the mains). A tricycle (one wheel ahead), a gear with every
    wheel ahead of the CG (the Wright Flyer's skids) or on the centre line (a bicycle) is not one.
    """
    ahead = [w for w in wheels if w.x_in < cg_x_in]
    aft = [w for w in wheels if w.x_in > cg_x_in]
    if len(aft) != 1 or len(ahead) < 2 or len(ahead) + len(aft) != len(wheels):
        return None
    if not (min(w.y_in for w in ahead) < 0.0 < max(w.y_in for w in ahead)):
        return None
    tail = aft[0]
    return TailDragger(tuple(ahead), tail, three_point_deg(ahead, tail))


def resting_contacts(contacts: Sequence[Contact], tolerance_in: float = 0.5) -> list[Contact]:
    """The BOGEY contacts an aircraft can stand on, from the file alone: those on the lower convex hull of
    the side view (x aft, z up) [in], within ``tolerance_in`` of it.

    A run finds its wheels as the contacts that carry weight at rest (``harness.sim.flight.session``); the files
    alone cannot say that, but a contact above the line between two others (a wing tip, a canopy, the top
    of the tail, as Camel's file has them, all of type BOGEY) can never touch the runway first.
    """
    points = sorted({(c.x_in, c.z_in) for c in contacts})
    hull: list[tuple[float, float]] = []
    for p in points:                       # Andrew's monotone chain, the lower half
        while len(hull) >= 2 and ((hull[-1][0] - hull[-2][0]) * (p[1] - hull[-2][1])
                                  - (hull[-1][1] - hull[-2][1]) * (p[0] - hull[-2][0])) <= 0.0:
            hull.pop()
        hull.append(p)

    def below_or_on(c: Contact) -> bool:
        for (x0, z0), (x1, z1) in itertools.pairwise(hull):
            if x0 <= c.x_in <= x1:
                z_line = z0 + (z1 - z0) * ((c.x_in - x0) / (x1 - x0) if x1 > x0 else 0.0)
                return c.z_in <= z_line + tolerance_in
        return len(hull) == 1
    return [c for c in contacts if below_or_on(c)]
