"""A what-if's cases as rows: what a worker sends back of a flown case (``FlownCase``: JSBSim's events and the
inputs of the hand methods (a), the document's thrust, and (b), the run's), and the rows the parent makes of
them, every hand method run on a chunk of cases at once (``analytic.sweep``), with the answers ``compare``
gives one by one (``ChunkedRows``, ``reconcile``).

The rows carry the grid keys as given, the resolved ``pressure_altitude_m, oat_c,
density_altitude_m, mass_kg``, and ``method, thrust_model, s_m, t_s, status``, where the JSBSim
rows are the run's events ``jsbsim_v_lof_crossing``, ``jsbsim_rotation``, ``jsbsim_nose_off``,
``jsbsim_liftoff`` and ``jsbsim_screen_50ft``; every row of a flown case also carries the static
run-up on the brakes, ``static_rpm`` and ``static_thrust_n``, and the JSBSim steps it took,
``jsbsim_steps`` (the run-up included).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
import pandas as pd
from pandas.api.types import union_categoricals

from analytic import atmosphere, build_case, registry
from analytic.sweep import run_many, stack_cases
from analytic.thrust import TabulatedThrust, TabulatedThrusts
from harness.io import cache
from harness.reconcile.cases import MatchedInputs, document_inputs, matched_case, matched_inputs
from harness.studies.grid import GridCase

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.sim.record.timehistory import RunResult

#: cases reconciled at once: the hand methods' fixed cost of a call (~0.1 s) spread thin enough (0.8 ms a
#: case, measured), while a chunk's flown cases and sweeps (~36 kB a case while reconciled) stay a few MB
RECONCILE_CHUNK = 500
JSBSIM_EVENTS = {"jsbsim_v_lof_crossing": "v_lof_crossing", "jsbsim_rotation": "rotation",
                 "jsbsim_nose_off": "nose_off", "jsbsim_liftoff": "liftoff", "jsbsim_screen_50ft": "screen_50ft"}


def _resolved(result: RunResult | None, keys: Mapping[str, Any]) -> dict[str, Any]:
    if result is not None:
        c = result.conditions
        pa, oat, mass = c.pressure_altitude_m, c.oat_c, c.mass_kg
    else:     # a case that did not fly: what it asked for, where it can be said
        pa = float(keys.get("pressure_altitude_m", 0.0))
        given_oat = keys.get("oat_c")
        oat = float(atmosphere.isa_temperature_c(pa)) if given_oat is None else float(given_oat)
        mass = keys.get("mass_kg", np.nan)
    try:
        # to the millimetre: the round trip through the density leaves 1e-4 m of noise at sea level
        da = round(float(atmosphere.density_altitude_m(atmosphere.density_kgm3(pa, oat))), 3) + 0.0
    except ValueError:
        da = np.nan
    return {"pressure_altitude_m": pa, "oat_c": oat, "density_altitude_m": da, "mass_kg": mass}


def failed_rows(given: Mapping[str, Any], keys: Mapping[str, Any], error: str) -> list[dict[str, Any]]:
    return [dict(given, **_resolved(None, keys), method="failed", thrust_model="", s_m=np.nan, t_s=np.nan,
                 status=error)]


class Reached(NamedTuple):
    """Where and when a run reached one of its events, from brake release."""

    s_m: float
    t_s: float


@dataclass(frozen=True, eq=False, slots=True)      # eq=False: MatchedInputs' arrays have no single truth value
class HandInputs:
    """What one flown case's hand methods are made of.

    Parameters
    ----------
    document : dict of str to float, or None
        The ``build_case`` keys of case (a), the document's aircraft under the run's conditions
        (``cases.document_inputs``); None for a jet, which has no propeller for the m-file's thrust.
    jsbsim : MatchedInputs
        Case (b), the run's own thrust, aerodynamics and friction (``cases.matched_inputs``).
    """

    document: dict[str, float] | None
    jsbsim: MatchedInputs


@dataclass(frozen=True, eq=False, slots=True)
class FlownCase:
    """A worker's answer for one what-if case (``flown_case``), or why the case has none (``failed``).

    A few kB, most of it the matched thrust table; the parent keeps it only until its chunk of
    ``RECONCILE_CHUNK`` cases is reconciled (``ChunkedRows``), and the cache stores it as JSON
    (``as_json``).

    Parameters
    ----------
    base : dict of str to Any
        The columns every row of the case carries: the grid keys as given, the resolved conditions, the
        static run-up and the JSBSim steps.
    status : str
        The run's status: "ok", or why it stopped.
    events : dict of str to Reached or None
        JSBSim's rows by their method (``JSBSIM_EVENTS``' keys): where the run reached the event, or None.
    inputs : HandInputs or None
        The hand methods' inputs; None where the run did not reach v_LOF or the comparison failed.
    comparison_error : str
        Why the hand methods' inputs could not be made ("comparison failed: ..."), else "".
    failure : str
        Why the case did not fly (its worker's error, a time-out, a cache that lost it), else "": a failed
        case has no other field.
    """

    base: dict[str, Any] = field(default_factory=dict)
    status: str = ""
    events: dict[str, Reached | None] = field(default_factory=dict)
    inputs: HandInputs | None = None
    comparison_error: str = ""
    failure: str = ""

    @classmethod
    def failed(cls, reason: str) -> FlownCase:
        """A case that did not fly, and why."""
        return cls(failure=reason)

    @property
    def flew(self) -> bool:
        return not self.failure

    def as_json(self) -> dict[str, Any]:
        """The case as a dict that ``json`` writes (the what-if cache): ``MatchedInputs`` as its own dict."""
        inputs = None if self.inputs is None else {"document": self.inputs.document,
                                                   "jsbsim": self.inputs.jsbsim.as_json()}
        return {"base": self.base, "status": self.status,
                "events": {k: None if e is None else list(e) for k, e in self.events.items()},
                "inputs": inputs, "comparison_error": self.comparison_error, "failure": self.failure}

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> FlownCase:
        """``as_json``'s dict as read back: the events and the thrust table typed again (JSON gives lists)."""
        inputs = data["inputs"]
        return cls(base=dict(data["base"]), status=str(data["status"]),
                   events={k: None if e is None else Reached(float(e[0]), float(e[1]))
                           for k, e in data["events"].items()},
                   inputs=None if inputs is None else HandInputs(
                       None if inputs["document"] is None else {k: float(v) for k, v in inputs["document"].items()},
                       MatchedInputs.from_json(inputs["jsbsim"])),
                   comparison_error=str(data["comparison_error"]), failure=str(data["failure"]))


def flown_case(given: Mapping[str, Any], keys: Mapping[str, Any], result: RunResult) -> FlownCase:
    """What a worker sends back for one flown case: JSBSim's rows and the inputs of (a) and (b).

    Pickled to the parent and stored in the cache as JSON (``FlownCase.as_json``); the hand methods
    run on all cases at once in the parent (``reconcile``).
    """
    base = dict(given, **_resolved(result, keys))
    df = result.timehistory
    release = int(np.searchsorted(df["t_s"].to_numpy(), 0.0))     # the row at brake release
    base["rho_kgm3"] = float(df["rho_kgm3"].iloc[release])
    # the static run-up on the brakes: what a pilot reads before releasing them
    base["static_rpm"] = float(df["rpm"].iloc[release])
    base["static_thrust_n"] = float(df["thrust_n"].iloc[release])
    base["jsbsim_steps"] = int(result.n_steps)     # what the flight cost: a bench sets it against bare stepping
    events: dict[str, Reached | None] = {}
    for method, event in JSBSIM_EVENTS.items():
        e = result.events.get(event)
        events[method] = Reached(float(e["s_m"]), float(e["t_s"])) if e else None
    flown = FlownCase(base, result.status, events)
    if result.status != "ok" or result.events.get("v_lof_crossing") is None:
        return flown
    try:
        # a jet has no propeller for the document's thrust model (a): its cases get (b) only
        inputs = HandInputs({k: float(v) for k, v in document_inputs(result).items()}
                            if result.model.propeller_driven else None, matched_inputs(result))
    except ValueError as exc:
        return replace(flown, comparison_error=f"comparison failed: {exc}")
    return replace(flown, inputs=inputs)


def _jsbsim_rows(p: FlownCase) -> list[dict[str, Any]]:
    rows = []
    for method, e in p.events.items():
        rows.append(dict(p.base, method=method, thrust_model="jsbsim", s_m=e.s_m if e else np.nan,
                         t_s=e.t_s if e else np.nan, status=p.status if e else f"not reached; {p.status}"))
    return rows


def _method_rows(flown_cases: Sequence[FlownCase], thrust_model: str, sweep: Takeoff) -> list[list[dict[str, Any]]]:
    """Every hand method on one sweep of one thrust model (a case per flown case): rows per index."""
    results = run_many(sweep)
    rows: list[list[dict[str, Any]]] = [[] for _ in flown_cases]
    for i, p in enumerate(flown_cases):
        for method, (s, t, errors) in results.items():
            rows[i].append(dict(p.base, method=method, thrust_model=thrust_model, s_m=float(s[i]),
                                t_s=float(t[i]), status=_status(errors[i])))
    return rows


def _status(error: str) -> str:
    if not error:
        return "ok"
    return f"failed: {error}" if error.startswith(registry.FAILED) else f"no lift-off: {error}"


def _column(values: Sequence[Any]) -> Any:
    return values[0] if isinstance(values[0], str) else np.array(values, dtype=float)


def _sweeps(inputs: Sequence[HandInputs]) -> tuple[Takeoff | None, Takeoff]:
    """The (a) and (b) sweeps of many cases' inputs, each built by one ``build_case`` over arrays.

    One validation for all cases instead of one per case: at 10 000 cases, building them one by
    one and stacking cost as much as the methods. ValueError if any case's inputs do not build
    (then ``reconcile`` builds them one by one, to tell which).
    """
    documents = [d.document for d in inputs if d.document is not None]
    document = (build_case(**{k: _column([d[k] for d in documents]) for k in documents[0]}).case
                if documents else None)
    matched = [d.jsbsim for d in inputs]
    first = matched[0]
    if any(m.keys.keys() != first.keys.keys() or m.ground_effect != first.ground_effect for m in matched):
        raise ValueError("the matched cases differ in their keys or ground-effect law")
    base = build_case(**{k: _column([m.keys[k] for m in matched]) for k in first.keys},
                      ground_effect=first.ground_effect).case
    tables = TabulatedThrusts([TabulatedThrust(m.airspeed_mps, m.thrust_n) for m in matched])
    return document, replace(base, thrust=tables, g_mps2=np.array([m.g_mps2 for m in matched]))


def reconcile(flown_cases: Sequence[FlownCase]) -> list[list[dict[str, Any]]]:
    """The rows of flown cases: JSBSim's, then each hand method (a) and (b), vectorised over all.

    A case whose inputs cannot be built keeps JSBSim's rows and a ``compare`` row with the reason,
    as ``compare`` would fail for it alone.
    """
    out = [_jsbsim_rows(p) for p in flown_cases]
    inputs: dict[int, HandInputs] = {}
    for i, p in enumerate(flown_cases):
        if p.comparison_error:
            out[i].append(dict(p.base, method="compare", thrust_model="", s_m=np.nan, t_s=np.nan,
                               status=p.comparison_error))
        elif p.inputs is not None:
            inputs[i] = p.inputs
    if not inputs:
        return out
    try:
        ready, (document, matched) = list(inputs), _sweeps(list(inputs.values()))
    except ValueError:
        built = _sweeps_one_by_one(flown_cases, inputs, out)
        if built is None:
            return out
        ready, document, matched = built
    with_document = [i for i in ready if inputs[i].document is not None]
    if with_document:
        if document is None:
            raise RuntimeError("reconcile: cases with the document's inputs but no (a) sweep of them")
        _add_method_rows(out, flown_cases, with_document, "document", document)
    if ready:
        _add_method_rows(out, flown_cases, ready, "jsbsim", matched)
    return out


def _sweeps_one_by_one(flown_cases: Sequence[FlownCase], inputs: Mapping[int, HandInputs],
                       out: list[list[dict[str, Any]]]) -> tuple[list[int], Takeoff | None, Takeoff] | None:
    """``_sweeps`` a case at a time, each case that does not build saying why in ``out``: ``(the cases built,
    their (a) sweep where they have one, their (b) sweep)``, None where no case built."""
    ready: list[int] = []
    built: list[tuple[Takeoff | None, Takeoff]] = []
    for i, hand in inputs.items():
        try:
            document = (None if hand.document is None     # the run's wind as flown, as cases.document_case
                        else build_case(regulatory_wind=False, **hand.document).case)
            built.append((document, matched_case(hand.jsbsim)))
            ready.append(i)
        except ValueError as exc:
            out[i].append(dict(flown_cases[i].base, method="compare", thrust_model="", s_m=np.nan, t_s=np.nan,
                               status=f"comparison failed: {exc}"))
    if not ready:
        return None
    documents = [c[0] for c in built if c[0] is not None]
    document = stack_cases(documents) if documents else None
    return ready, document, stack_cases([c[1] for c in built])


def _add_method_rows(out: list[list[dict[str, Any]]], flown_cases: Sequence[FlownCase], mine: Sequence[int],
                     thrust_model: str, sweep: Takeoff) -> None:
    """Each hand method's rows on the sweep of the cases ``mine``, added to theirs in ``out``."""
    rows = _method_rows([flown_cases[i] for i in mine], thrust_model, sweep)
    for j, i in enumerate(mine):
        out[i] += rows[j]


class ChunkedRows:
    """The rows of a what-if, made a chunk of ``RECONCILE_CHUNK`` cases at a time in grid order as its cases land.

    A landed case is its worker's ``FlownCase``, or ``FlownCase.failed`` with the worker's error; a case the
    cache holds is read when its chunk is made. Once a chunk's rows are made its cases are let go.
    """

    def __init__(self, cases: Sequence[GridCase], cached: set[int], keys_of: Sequence[str | None],
                 cache_folder: str | Path | None) -> None:
        self.cases, self.cached, self.keys_of, self.cache_folder = cases, cached, keys_of, cache_folder
        self.landed: dict[int, FlownCase] = {}
        self.frames: list[dict[str, pd.Series]] = []
        self.first = 0                 # the first case of the chunk to be made next

    def land(self, i: int, flown: FlownCase) -> None:
        self.landed[i] = flown
        self.advance()

    def advance(self) -> None:
        while self.first < len(self.cases):
            chunk = range(self.first, min(self.first + RECONCILE_CHUNK, len(self.cases)))
            if not all(i in self.landed or i in self.cached for i in chunk):
                return
            self.frames.append(self._rows(chunk))
            for i in chunk:
                self.landed.pop(i, None)
            self.first = chunk.stop

    def _flown(self, i: int) -> FlownCase:
        if i in self.landed:
            return self.landed[i]
        key = self.keys_of[i]
        if key is None:
            raise RuntimeError(f"what-if case {i}: neither landed nor in the cache (no cache key)")
        kept = cache.load(key, self.cache_folder)
        try:
            return FlownCase.from_json(kept)
        except (KeyError, TypeError, ValueError, IndexError, AttributeError):   # lost or damaged after the check
            return FlownCase.failed("the cache lost this case while the grid flew: run the what-if again")

    def _rows(self, chunk: range) -> dict[str, pd.Series]:
        """The chunk's rows as columns (name -> Series), which ``frame`` joins a column at a time."""
        flown_of = {i: self._flown(i) for i in chunk}
        ok = [i for i in chunk if flown_of[i].flew]
        rows_of = dict(zip(ok, reconcile([flown_of[i] for i in ok]), strict=True))
        rows = pd.DataFrame([row for i in chunk for row in
                             (rows_of[i] if i in rows_of else failed_rows(*self.cases[i], flown_of[i].failure))])
        # a word per row (the method, its thrust model, the surface, the status) is a Python string of some
        # 60 bytes, 17 rows a case: as categories it is a byte (the parent's memory per case,
        # bench/bench_whatif_memory.py)
        return {name: (rows[name] if pd.api.types.is_numeric_dtype(rows[name]) else rows[name].astype("category"))
                .reset_index(drop=True) for name in rows.columns}

    def frame(self) -> pd.DataFrame:
        """The chunks' rows as one frame, the words still categories (``pd.concat`` would make them strings).

        Joined a column at a time, each chunk's part let go as its column is made, so that the rows are
        never held twice (bench/bench_whatif_memory.py).
        """
        if not self.frames:
            return pd.DataFrame()
        chunks, self.frames = self.frames, []
        lengths = [len(next(iter(c.values()))) if c else 0 for c in chunks]
        names = list(dict.fromkeys(name for c in chunks for name in c))
        columns = {}
        for name in names:
            words = any(isinstance(c[name].dtype, pd.CategoricalDtype) for c in chunks if name in c)
            parts = [c.pop(name) if name in c else
                     pd.Series(pd.Categorical([None] * n) if words else np.full(n, np.nan))
                     for c, n in zip(chunks, lengths, strict=True)]
            columns[name] = (pd.Series(union_categoricals(parts, ignore_order=True)) if words
                             else pd.concat(parts, ignore_index=True))
            del parts
        return pd.DataFrame(columns, copy=False)
