"""The registry of hand methods: the reference document's, and any an engineer adds.

Every table and figure of the harness reads the methods from here when it is built, not
when it is imported, so that a method registered before a run (``register``) is listed
wherever the document's are: ``harness hand``, ``compare`` (a) and (b), the report, the
what-if tables, ``validate``'s manual columns and the nightly.

A method is a function of one ``analytic.Takeoff`` (its fields are the inputs, SI, each named
with its unit) returning s_G [m] and t_LOF [s] to v_LOF, as a ``GroundRoll`` or an ``(s, t)``
pair. The document's methods broadcast over a sweep (a ``Takeoff`` whose fields are arrays);
an added method may too, and where it does not (it raises on the sweep, or answers the wrong
shape) it is called case by case. Its answer is checked (``call``): a method that raises, or
answers NaN, a figure that is not positive, or the wrong shape, fails with a
``MethodFailed`` that names it, for that case only; the other methods still report.
"""
from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from typing import Any, NamedTuple

import numpy as np

from analytic.case import Takeoff
from analytic.methods import (
    EULER_DT_S,
    MAX_EULER_STEPS,
    GroundRoll,
    eq5,
    eq15,
    eq23,
    euler,
    ode,
    ode_reference,
)

#: what a method's ``role`` may be: trends only, a hand calculation, or an adaptive ODE the others are judged by
ROLES = ("estimate", "hand", "reference")
#: the start of every ``MethodFailed`` message, so that a table's note tells a failed method from one that
#: cannot lift off under its own model
FAILED = "hand method "


class HandMethod(NamedTuple):
    """One hand method as every table, figure and report names it."""

    id: str           # the name in every frame and file: ``method`` columns, JSON keys
    label: str        # how a table or figure names it
    source: str       # where it is published (the document's equation, a textbook's)
    role: str         # ``ROLES``: "estimate", "hand" or "reference"
    function: Callable[..., Any]     # ``function(case) -> GroundRoll`` or ``(s_m, t_s)``
    builtin: bool = False            # one of the document's (checked by its own tests, not by ``call``)


class MethodFailed(ValueError):
    """An added method raised, or answered NaN, a figure that is not positive, or the wrong shape."""


#: The document's methods, in the order the report lists them.
BUILTIN = (
    HandMethod("eq15", "Eq. (15) estimate", "Eq. (15), v_LOF = 1.2 v_S", "estimate", eq15, True),
    HandMethod("eq5", "Eq. (5) mean forces", "Eq. (5), the forces at v_av = v_LOF / sqrt(2)", "hand", eq5, True),
    HandMethod("eq23", "Eq. (23) log formula", "Eq. (23)", "hand", eq23, True),
    HandMethod("euler", "Euler, Table 3", "Table 3, Euler steps of dt", "hand", euler, True),
    HandMethod("ode23", "ODE RK23 (ode23)", "the m-file's ode23 of Eq. (2)", "reference", ode, True),
    HandMethod("ode", "ODE DOP853 reference", "Eq. (2) to 1e-10, the converged solution", "reference",
               ode_reference, True),
)
#: the converged solution the others are judged by
REFERENCE = "ode"

#: ``method`` values the tables give rows that are not a hand method's (JSBSim's are ``jsbsim_*``)
RESERVED = ("failed", "compare")

_registered: dict[str, HandMethod] = {m.id: m for m in BUILTIN}


class _Live(Mapping[str, Any]):
    """A read-only view of the registry that follows every ``register``: {id: what ``pick`` takes of it}."""

    def __init__(self, pick: Callable[[HandMethod], Any]) -> None:
        self._pick = pick

    def __getitem__(self, key: str) -> Any:
        return self._pick(_registered[key])

    def __iter__(self) -> Iterator[str]:
        return iter(registry_ids())

    def __len__(self) -> int:
        return len(_registered)

    def __repr__(self) -> str:
        return repr(dict(self))


def all_methods() -> tuple[HandMethod, ...]:
    """Every method, in the order tables list them: the document's estimate and hand methods, then the added
    ones, then the references."""
    return tuple(sorted(_registered.values(), key=lambda m: (m.role == "reference", not m.builtin)))


def registry_ids() -> tuple[str, ...]:
    return tuple(m.id for m in all_methods())


def hand_ids() -> tuple[str, ...]:
    """The hand methods proper, the document's and the added ones (the ODEs are references)."""
    return tuple(m.id for m in all_methods() if m.role != "reference")


def judged_ids() -> tuple[str, ...]:
    """The hand methods proper and the converged ODE they are judged by (``REFERENCE``)."""
    return (*hand_ids(), REFERENCE)


def added() -> tuple[HandMethod, ...]:
    """The methods registered beside the document's."""
    return tuple(m for m in all_methods() if not m.builtin)


def is_added(method_id: str) -> bool:
    m = _registered.get(method_id)
    return m is not None and not m.builtin


#: {id: function}, {id: label}: live views, so that a table built after a ``register`` lists the new method
METHODS: Mapping[str, Callable[..., Any]] = _Live(lambda m: m.function)
LABELS: Mapping[str, str] = _Live(lambda m: m.label)


def register(method: HandMethod | Callable[..., Any], *, id: str | None = None, label: str | None = None,
             source: str | None = None, role: str = "hand", replace: bool = False) -> HandMethod:
    """Add a hand method to every table and figure; returns what was registered.

    Parameters
    ----------
    method : HandMethod or callable
        A ``HandMethod``, or ``function(case: Takeoff) -> GroundRoll | (s_m, t_s)``.
    id : str, optional
        Its name in frames and files (a ``method`` column, a JSON key, a nightly figure); the function's
        name by default. Letters, digits and ``_`` only, not one of the document's.
    label, source : str, optional
        How tables name it, and where it is published; by default the function's own ``label`` and
        ``source`` attributes where it has them, else its name and its docstring's first line.
    role : {"hand", "estimate", "reference"}
    replace : bool
        Replace a method added before under the same id (never one of the document's).

    Raises
    ------
    ValueError
        A field that is not what it must be (named), or an id taken.
    """
    if not isinstance(method, HandMethod):
        if not callable(method):
            raise ValueError(f"register: method: {method!r} is not callable")
        # a function may name itself: its own method_id, label, source and role attributes
        doc = (getattr(method, "__doc__", None) or "").strip().splitlines()
        name = str(id or getattr(method, "method_id", getattr(method, "__name__", "")))
        method = HandMethod(name, str(label or getattr(method, "label", name)),
                            str(source or getattr(method, "source", doc[0] if doc else name)),
                            str(getattr(method, "role", role)), method)
    else:
        method = method._replace(id=id or method.id, label=label or method.label, source=source or method.source)
    method = method._replace(builtin=False)
    if not method.id or not method.id.replace("_", "a").isalnum() or not method.id[0].isalpha():
        raise ValueError(f"register: id: {method.id!r} must start with a letter and hold only letters, digits "
                         "and '_' (it names columns and files)")
    if method.id in RESERVED or method.id.startswith("jsbsim"):
        raise ValueError(f"register: id: {method.id!r} names JSBSim's rows or a failed case in the tables; "
                         "choose another")
    if not callable(method.function):
        raise ValueError(f"register: function of {method.id!r}: {method.function!r} is not callable")
    if method.role not in ROLES:
        raise ValueError(f"register: role of {method.id!r}: {method.role!r} is not one of {', '.join(ROLES)}")
    for field in ("label", "source"):
        if not isinstance(getattr(method, field), str) or not getattr(method, field).strip():
            raise ValueError(f"register: {field} of {method.id!r}: give a non-empty text")
    old = _registered.get(method.id)
    if old is not None and (old.builtin or not replace):
        raise ValueError(f"register: id: {method.id!r} is taken by "
                         f"{'the document' if old.builtin else 'a method registered before'} ({old.label})"
                         + ("" if old.builtin else "; give replace=True to replace it"))
    _registered[method.id] = method
    return method


def unregister(method_id: str) -> None:
    """Remove an added method (the document's stay)."""
    m = _registered.get(method_id)
    if m is None or m.builtin:
        raise ValueError(f"unregister: {method_id!r} is not an added method")
    del _registered[method_id]


def _answer(method: HandMethod, got: Any, shape: tuple[int, ...]) -> GroundRoll:
    """The (s, t) of an added method's answer, or MethodFailed saying what is wrong with it."""
    what = f"{FAILED}{method.id!r} ({method.label})"
    if isinstance(got, Mapping) and {"s_m", "t_s"} <= got.keys():
        got = (got["s_m"], got["t_s"])
    try:
        s, t = got
        s, t = np.asarray(s, dtype=float), np.asarray(t, dtype=float)
    except (TypeError, ValueError):
        raise MethodFailed(f"{what}: answered {type(got).__name__}, not (s_m, t_s)") from None
    for name, value in (("s_m", s), ("t_s", t)):
        if value.shape != shape and not (value.size == 1 and shape == ()):
            raise MethodFailed(f"{what}: {name} has shape {value.shape}, the case {shape}")
        bad = ~(np.isfinite(value) & (value > 0))
        if bad.any():
            raise MethodFailed(f"{what}: {name} is {float(value.reshape(-1)[np.argmax(bad.reshape(-1))])!r}"
                               f"{'' if shape == () else f' in {int(bad.sum())} of {value.size} cases'}; a "
                               "distance and a time to lift-off are finite and positive")
    return GroundRoll(s.reshape(shape)[()], t.reshape(shape)[()])


def call(method_id: str, case: Takeoff, euler_dt_s: float = EULER_DT_S,
         euler_max_steps: int | None = MAX_EULER_STEPS) -> GroundRoll:
    """One method on a case (or a sweep). The document's raise ValueError where the case cannot lift off under
    their model; an added method's every failure is a ``MethodFailed`` that names it."""
    method = _registered[method_id]
    if method.builtin:
        if method_id == "euler":
            return euler(case, dt_s=euler_dt_s, max_steps=euler_max_steps)
        return GroundRoll(*method.function(case))
    try:
        got = method.function(case)
    except MethodFailed:
        raise
    except Exception as exc:        # whatever an engineer's code raises is that method's failure, not the run's
        raise MethodFailed(f"{FAILED}{method.id!r} ({method.label}): raised {type(exc).__name__}: {exc}") from exc
    return _answer(method, got, case.shape)


def run_all(case: Takeoff, euler_dt_s: float = EULER_DT_S,
            euler_max_steps: int | None = MAX_EULER_STEPS) -> dict[str, GroundRoll]:
    """Every method on one case (or sweep): {id: GroundRoll}; ``euler_max_steps`` Euler's size guard (None: none).

    The document's methods raise where the case cannot lift off; an added method that fails answers NaN here,
    its reason counted for the command's one line (``take_failures``)."""
    out: dict[str, GroundRoll] = {}
    for method_id in registry_ids():
        try:
            out[method_id] = call(method_id, case, euler_dt_s, euler_max_steps)
        except MethodFailed as exc:
            out[method_id] = GroundRoll(np.full(case.shape, np.nan)[()], np.full(case.shape, np.nan)[()])
            note_failures(method_id, int(np.prod(case.shape)), int(np.prod(case.shape)), str(exc))
    return out


#: {id: [cases failed, cases run, the first reason]} since the last ``take_failures``: what a command prints
_failures: dict[str, list[Any]] = {}


def note_failures(method_id: str, failed: int, cases: int, first: str) -> None:
    """Count an added method's failed cases (``run_all`` and ``analytic.sweep.run_many`` do)."""
    seen = _failures.setdefault(method_id, [0, 0, first])
    seen[0] += failed
    seen[1] += cases


def take_failures() -> list[str]:
    """One line per added method that failed since the last call, naming it; the count is cleared."""
    lines = [f"{why} (in {n} of {total} case{'s' if total != 1 else ''}); the other methods are reported"
             for n, total, why in _failures.values()]
    _failures.clear()
    return lines
