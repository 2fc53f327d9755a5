"""A what-if grid flown and reconciled: one row per case x method, failed cases kept with their reason.

Each case flies in a worker (``run_batch``: a dead or hung worker costs only its case), which
sends back JSBSim's events and the inputs of the hand methods (a), the document's thrust, and
(b), the run's (``compare``). The parent then runs every hand method on all cases at once
(``analytic.sweep``), with the answers ``compare`` gives one by one.
The rows carry the grid keys as given, the resolved ``pressure_altitude_m, oat_c,
density_altitude_m, mass_kg``, and ``method, thrust_model, s_m, t_s, status``, where the JSBSim
rows are the run's events ``jsbsim_v_lof_crossing``, ``jsbsim_rotation``, ``jsbsim_nose_off``,
``jsbsim_liftoff`` and ``jsbsim_screen_50ft``; every row of a flown case also carries the static
run-up on the brakes, ``static_rpm`` and ``static_thrust_n``, and the JSBSim steps it took,
``jsbsim_steps`` (the run-up included).
"""
from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
import pandas as pd
from pandas.api.types import union_categoricals
from tqdm import tqdm  # type: ignore[import-untyped]  # tqdm ships no annotations (types-tqdm not installed)

from analytic import atmosphere, build_case, registry
from analytic.sweep import run_many, stack_cases
from analytic.thrust import TabulatedThrust, TabulatedThrusts
from harness.io import cache, output
from harness.reconcile.cases import MatchedInputs, document_inputs, matched_case, matched_inputs
from harness.runner.batch import executor_for
from harness.runner.executor import CASE_TIMEOUT_S, Outcome
from harness.runner.worker import Flight, Spec
from harness.sim.conditions import V_ROTATE_DOCUMENT_MPS
from harness.sim.model.aircraft import JSBSIM_ROOT, get_profile
from harness.studies.grid import GridCase, grid_cases

if TYPE_CHECKING:
    from analytic import Takeoff
    from harness.sim.flight.session import Session
    from harness.sim.record.timehistory import RunResult

PROGRESS_AFTER_S = 3.0   # the bar shows only once a grid has run this long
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
    ``RECONCILE_CHUNK`` cases is reconciled (``_ChunkedRows``), and the cache stores it as JSON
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


def fly_and_reconcile(session: Session, payload: tuple[Any, ...]) -> FlownCase:
    """A worker's case: fly, and send back only what the tables need (and write the run if asked).

    The time history stays in the worker: what crosses back is a few kB per case, so memory
    does not grow with the grid by more than that.
    """
    given, keys, regulatory_wind, keep_dir, cache_key, cache_folder = payload
    result = session.run(keys, regulatory_wind=regulatory_wind)
    if keep_dir is not None:
        output.write_run(result, keep_dir)
    flown = flown_case(given, keys, result)
    if cache_key is not None:      # at once, by the worker: an interrupted grid keeps what it flew
        cache.store(cache_key, flown.as_json(), cache_folder)
    return flown


def run_grid(aircraft: str, axes: Mapping[str, Sequence[Any]], fixed: Mapping[str, Any],
             **options: Any) -> pd.DataFrame:
    """Fly the grid; the DataFrame of every case's rows in grid order, failed cases included.

    ``options`` are those of ``run_cases``.
    """
    frame = run_cases(aircraft, grid_cases(axes, fixed), **options)
    frame.attrs.update(axes=list(axes))
    return frame


def model_limits(session: Session, _payload: Any) -> dict[str, float | None]:
    """A worker's answer: the loaded aircraft's mass limits and rotation speed."""
    m = session.model
    return {"min_mass_kg": m.min_mass_kg, "max_mass_kg": m.max_mass_kg, "v_rotate_cas_mps": m.v_rotate_cas_mps}


def aircraft_limits(aircraft: str, aircraft_root: str | Path | None = None,
                    script: str | Path | None = None) -> dict[str, tuple[float, float]]:
    """The physical ranges a sampled key must keep on this aircraft (asked of a worker, not loaded here):
    mass from the empty aircraft with a pilot to 1.5 x MTOW (the run checks' bounds), wind within
    0.95 of the rotation speed either way, a rotation speed within -20/+50 % of the aircraft's."""
    outcome = executor_for(aircraft, 1, model_limits, 1, aircraft_root=aircraft_root, script=script).map([None])[0]
    if not outcome.ok:
        raise ValueError(f"{aircraft}: could not read the aircraft's limits ({outcome.error})")
    m = outcome.value
    v_r = m["v_rotate_cas_mps"] or V_ROTATE_DOCUMENT_MPS
    return {"mass_kg": (m["min_mass_kg"], 1.5 * (m["max_mass_kg"] or m["min_mass_kg"] * 3.0)),
            "headwind_mps": (-0.95 * v_r, 0.95 * v_r), "v_lof_mps": (0.8 * v_r, 1.5 * v_r)}


def _payload(given: Mapping[str, Any], keys: Mapping[str, Any], regulatory_wind: bool, keep_dir: Path | None = None,
             cache_key: str | None = None, cache_folder: str | Path | None = None) -> tuple[Any, ...]:
    """A worker's case (``fly_and_reconcile``)."""
    return given, keys, regulatory_wind, keep_dir, cache_key, cache_folder


def flights(aircraft: str, cases: Iterable[GridCase], regulatory_wind: bool = False,
            aircraft_root: str | Path | None = None) -> list[Flight]:
    """``run_cases``'s flights without the cache or kept time histories, for a flight plan."""
    spec = Spec(aircraft, aircraft_root=aircraft_root)
    return [Flight(spec, fly_and_reconcile, _payload(given, keys, regulatory_wind)) for given, keys in cases]


def run_cases(aircraft: str, cases: Sequence[GridCase], regulatory_wind: bool = False, processes: int | None = None,
              case_timeout_s: float = CASE_TIMEOUT_S, aircraft_root: str | Path | None = None,
              keep_timehistories: str | Path | None = None, use_cache: bool = False,
              cache_folder: str | Path | None = None, executor: str = "local", scheduler: str | None = None,
              script: str | Path | None = None, once_flying: Callable[[], object] | None = None) -> pd.DataFrame:
    """Fly a list of ``(given, run_keys)`` cases (``grid_cases``) and reconcile them: the rows.

    ``keep_timehistories``: a folder; each case's run is written to ``caseNNNNN/`` in it (those
    cases are flown, not taken from the cache). ``use_cache``: take the cases the cache holds
    (``harness.io.cache``) and store the others as they finish. ``frame.attrs["n_flown"]`` says
    how many were flown. ``once_flying()`` is called as the first flown case lands, the workers forked by
    then (what the caller does meanwhile: ``harness.runner.ahead``).

    The cases are reconciled ``RECONCILE_CHUNK`` at a time as they land, in grid order, and what a
    worker sent back is let go once its chunk's rows are made: the parent holds the rows, a few kB
    a case, not every case's ``FlownCase`` until the last has flown (bench/bench_whatif_memory.py).
    """
    profile = get_profile(aircraft, aircraft_root)
    keep = Path(keep_timehistories) if keep_timehistories else None
    if script is not None:
        use_cache = False         # a user's script is not in the cache's model hash
    keys_of: list[str | None] = [None] * len(cases)
    todo = list(range(len(cases)))
    if use_cache and keep is None:
        context = {"aircraft": aircraft, "rate_hz": 120.0, "regulatory_wind": bool(regulatory_wind),
                   "model": cache.aircraft_hash(profile.aircraft_dir, profile.profile_file, JSBSIM_ROOT),
                   "code": cache.code_hash(), "versions": cache.versions()}
        keys_of = [cache.case_key(context, {"given": given, "keys": keys}) for given, keys in cases]
        todo = [i for i in todo if not _cached(keys_of[i], cache_folder)]
    rows = _ChunkedRows(cases, {i for i in range(len(cases))} - set(todo), keys_of, cache_folder)
    rows.advance()                 # the chunks the cache holds whole, at once
    if todo:
        not_yet = once_flying

        def landed(i: int, flown: FlownCase) -> None:
            nonlocal not_yet
            if not_yet is not None:
                call, not_yet = not_yet, None
                call()
            rows.land(i, flown)
        runner = executor_for(aircraft, len(todo), fly_and_reconcile, processes, aircraft_root=aircraft_root,
                              script=script, case_timeout_s=case_timeout_s, executor=executor, scheduler=scheduler)
        # a progress bar on stderr for grids that take more than a few seconds; silent off a terminal
        with tqdm(total=len(todo), desc=f"{aircraft} what-if", unit="case", delay=PROGRESS_AFTER_S,
                  disable=not sys.stderr.isatty(), file=sys.stderr) as bar:
            runner.map([_payload(*cases[i], regulatory_wind, keep / f"case{i:05d}" if keep else None,
                                 keys_of[i], cache_folder) for i in todo], progress=bar.update,
                       done=lambda outcome: landed(todo[outcome.index], _landed(outcome)))
    frame = rows.frame()
    frame.attrs.update(axes=sorted({k for given, _ in cases for k in given}), n_cases=len(cases),
                       n_flown=len(todo))
    return frame


def _landed(outcome: Outcome) -> FlownCase:
    """A worker's outcome as the case it flew, or the case failed with the worker's error."""
    return outcome.value if outcome.error is None else FlownCase.failed(outcome.error)


def _cached(key: str | None, folder: str | Path | None) -> bool:
    """Whether the cache holds a case as this code reads it; a damaged entry (cut short, empty, not a case) is
    discarded, so that the case flies again and the cache heals, instead of failing on every rerun."""
    if key is None:
        return False
    try:
        FlownCase.from_json(cache.load(key, folder))
    except (KeyError, TypeError, ValueError, IndexError, AttributeError):
        cache.discard(key, folder)
        return False
    return True


class _ChunkedRows:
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
