"""Hand methods for the take-off ground roll, after the reference document.

The reference document is "Berechnung der Rollstrecke beim Start konventioneller
Flugzeuge" (German lecture notes; ``docs/hand-methods.md`` lists what each equation is). Equation
numbers in this package are that document's.

Everything here is a pure function of SI inputs (names carry their unit where it
is not SI) and broadcasts over numpy arrays. No I/O, no jsbsim, no matplotlib: a
test (``tests/test_purity.py``) enforces it.
"""
from analytic.case import Takeoff
from analytic.inputs import KEYS, build_case, builtin_case
from analytic.methods import (
    GroundRoll,
    eq4_quadrature,
    eq5,
    eq15,
    eq23,
    euler,
    euler_table,
    ode,
    ode_reference,
)
from analytic.registry import (
    LABELS,
    METHODS,
    REFERENCE,
    HandMethod,
    MethodFailed,
    all_methods,
    hand_ids,
    register,
    registry_ids,
    run_all,
    unregister,
)

__all__ = [
    "KEYS",
    "LABELS",
    "METHODS",
    "REFERENCE",
    "GroundRoll",
    "HandMethod",
    "MethodFailed",
    "Takeoff",
    "all_methods",
    "build_case",
    "builtin_case",
    "eq4_quadrature",
    "eq5",
    "eq15",
    "eq23",
    "euler",
    "euler_table",
    "hand_ids",
    "ode",
    "ode_reference",
    "register",
    "registry_ids",
    "run_all",
    "unregister",
]
