"""The nightly regression: fly a suite, turn it into figures, hold them to a baseline and to invariants.

A *figure* is one number of one case: every JSBSim event's distance and time
(``jsbsim_liftoff.s_m``, ...), every hand method's, (a) and (b) (``ode(jsbsim).s_m``), and
the static run-up on the brakes (``static_rpm``, ``static_thrust_n``). The figures of a run are
a long table (``group, case, aircraft, given, figure, value``): the baseline's ``cases.csv`` is
one such table. Three kinds of check come out of a run, each a ``Check``:

- ``baseline``: each figure within its tolerance of the baseline's (``tolerances.toml``), a
  figure that appeared or vanished included;
- ``invariant``: what needs no baseline: a valid take-off (the run checks, events in order),
  the matched ODE (b) within 1 % of JSBSim's v_LOF crossing (docs/accuracy.md), and the
  flight-manual bands of the suite;
- ``ran``: every case flew (a crash, a hang or no lift-off is that case's failure).

Every case flies through ``run_cases`` (the batch runner: a dead worker costs
only its case).
"""
from __future__ import annotations

import itertools
import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analytic import registry
from harness.io.history import ResultRow
from harness.io.reference import poh_c172m_sea_level
from harness.regression.suite import Band, Group, Tolerance, tolerance_for
from harness.runner.executor import CASE_TIMEOUT_S
from harness.studies.grid import GridCase
from harness.studies.whatif import run_cases
from harness.studies.whatif_rows import JSBSIM_EVENTS

FIGURE_COLUMNS = ["group", "case", "aircraft", "given", "figure", "value"]


def figure_names() -> tuple[str, ...]:
    """Every figure a flown case gives: JSBSim's events, each registered hand method (a) and (b), the run-up."""
    tags = [*JSBSIM_EVENTS, *(f"{m}({tm})" for m in registry.registry_ids() for tm in ("document", "jsbsim"))]
    return (*(f"{tag}.{q}" for tag in tags for q in ("s_m", "t_s")), "static_rpm", "static_thrust_n")


def added_method_of(figure: str) -> str | None:
    """The registered (not the document's) method a figure such as ``anderson(jsbsim).s_m`` belongs to."""
    method = figure.split("(", 1)[0]
    return method if "(" in figure and registry.is_added(method) else None


#: the matched ODE reproduces JSBSim's distance to the v_LOF crossing to 1 % (docs/accuracy.md, the bound the
#: tests hold c172_roll to)
MATCHED_ODE_BOUND = 0.01
EVENT_ORDER = ("jsbsim_v_lof_crossing", "jsbsim_liftoff", "jsbsim_screen_50ft")


@dataclass
class Check:
    kind: str           # baseline, invariant, ran
    group: str
    case: str
    name: str           # the figure, or what the invariant checks
    ok: bool
    message: str = ""
    skipped: str = ""   # a known failure: shown, not counted
    baseline: float = np.nan
    now: float = np.nan
    tolerance: float = np.nan


def case_id(aircraft: str, given: Mapping[str, Any]) -> str:
    """How reports, JUnit and the history name a case: the aircraft, then the keys the suite varies."""
    parts = [aircraft] + [f"{k} {v:g}" if isinstance(v, float) else f"{k} {v}" for k, v in given.items()]
    return ", ".join(parts)


def fly_suite(groups: Iterable[Group], processes: int | None = None, case_timeout_s: float = CASE_TIMEOUT_S,
              aircraft_root: str | Path | None = None) -> dict[str, list[tuple[str, list[GridCase], pd.DataFrame]]]:
    """Every case of every group flown and reconciled: {group name: [(aircraft, given, rows frame)]}."""
    out: dict[str, list[tuple[str, list[GridCase], pd.DataFrame]]] = {}
    for group in groups:
        out[group.name] = []
        for aircraft in group.aircraft:
            mine = [(given, keys) for a, given, keys in group.cases if a == aircraft]
            frame = run_cases(aircraft, mine, regulatory_wind=group.regulatory_wind, processes=processes,
                              case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
            out[group.name].append((aircraft, mine, frame))
    return out


def _rows_of_case(frame: pd.DataFrame, given: Mapping[str, Any]) -> pd.DataFrame:
    mask = np.ones(len(frame), dtype=bool)
    for k, v in given.items():
        mask &= (frame[k] == v).to_numpy()
    return frame[mask]


def figures_and_status(flown: Mapping[str, Iterable[tuple[str, Sequence[GridCase], pd.DataFrame]]]
                       ) -> tuple[pd.DataFrame, dict[tuple[str, str], str]]:
    """The figures of a flown suite (a long DataFrame) and each case's status."""
    rows, status = [], {}
    for group, parts in flown.items():
        for aircraft, cases, frame in parts:
            for given, _ in cases:
                cid = case_id(aircraft, given)
                mine = _rows_of_case(frame, given)
                given_json = json.dumps(given, sort_keys=True)
                failed = mine[mine.method == "failed"]
                lift = mine[mine.method == "jsbsim_liftoff"]
                if len(failed):
                    status[(group, cid)] = failed.status.iloc[0]
                    continue
                status[(group, cid)] = lift.status.iloc[0] if len(lift) else "no JSBSim rows"
                for r in mine.itertuples():
                    if r.method == "compare":
                        continue
                    tag = r.method if r.method.startswith("jsbsim") else f"{r.method}({r.thrust_model})"
                    rows.append((group, cid, aircraft, given_json, f"{tag}.s_m", r.s_m))
                    rows.append((group, cid, aircraft, given_json, f"{tag}.t_s", r.t_s))
                first = mine.iloc[0]
                rows.append((group, cid, aircraft, given_json, "static_rpm", first.static_rpm))
                rows.append((group, cid, aircraft, given_json, "static_thrust_n", first.static_thrust_n))
    return pd.DataFrame(rows, columns=FIGURE_COLUMNS), status


def change_pct(now: float, baseline: float) -> float:
    """Relative change of a figure against its baseline [%]; NaN from a baseline of zero."""
    return 100.0 * (now / baseline - 1.0) if baseline else float("nan")


def _percent(now: float, baseline: float) -> str:
    return f"{change_pct(now, baseline):+.3f} %" if baseline else "from zero"


def baseline_checks(now: pd.DataFrame, base: pd.DataFrame, tolerances: Sequence[Tolerance],
                    tolerance_path: str | Path) -> list[Check]:
    """Each figure against the baseline's; figures new or gone are failures too."""
    merged = now.merge(base[["group", "case", "figure", "value"]], on=["group", "case", "figure"], how="outer",
                       suffixes=("", "_baseline"), indicator="presence")
    checks = []
    for r in merged.itertuples():
        tol = tolerance_for(tolerances, r.group, r.figure, tolerance_path)
        if r.presence == "left_only":
            added = added_method_of(r.figure)
            # a method an engineer has just registered has no baseline yet: shown, not failed, until
            # --update-baseline takes it in; from then on it is guarded as the document's are
            checks.append(Check("baseline", r.group, r.case, r.figure, False, "new: not in the baseline",
                                skipped=f"method {added!r} added: not baselined yet" if added else "",
                                now=r.value))
            continue
        if r.presence == "right_only":
            checks.append(Check("baseline", r.group, r.case, r.figure, False, "gone: in the baseline, not in this run",
                                baseline=r.value_baseline))
            continue
        ok = tol.allows(r.value_baseline, r.value)
        message = "" if ok else (
            f"baseline {r.value_baseline:.6g}, now {r.value:.6g}, difference {r.value - r.value_baseline:+.4g} "
            f"({_percent(r.value, r.value_baseline)}); tolerance {tol.width(r.value_baseline):.4g} "
            f"({tol.reason})")
        checks.append(Check("baseline", r.group, r.case, r.figure, ok, message, baseline=r.value_baseline,
                            now=r.value, tolerance=tol.width(r.value_baseline)))
    return checks


def _value(figs: pd.DataFrame, figure: str) -> float:
    hit = figs[figs.figure == figure]
    return float(hit.value.iloc[0]) if len(hit) else np.nan


def invariant_checks(figures: pd.DataFrame, status: Mapping[tuple[str, str], str],
                     groups: Sequence[Group]) -> list[Check]:
    """What holds without a baseline: every case ran and is a valid take-off, events in order,
    the matched ODE within 1 % of JSBSim, and the suite's flight-manual bands."""
    checks = []
    bands = {g.name: g.bands for g in groups}
    fixed = {g.name: g.fixed for g in groups}
    by_case = {key: f for key, f in figures.groupby(["group", "case"], sort=False)}
    for (group, cid), why in status.items():
        ran = (group, cid) in by_case
        checks.append(Check("ran", group, cid, "flew", ran, "" if ran else f"did not fly: {why}"))
        if not ran:
            continue
        checks.append(Check("invariant", group, cid, "valid take-off (run checks)", why == "ok",
                            "" if why == "ok" else why))
        figs = by_case[(group, cid)]
        events = [(e, _value(figs, f"{e}.t_s"), _value(figs, f"{e}.s_m")) for e in EVENT_ORDER]
        reached = [e for e in events if e[1] == e[1]]
        bad = [f"{b[0]} before {a[0]}" for a, b in itertools.pairwise(reached) if b[1] < a[1] or b[2] < a[2]]
        checks.append(Check("invariant", group, cid, "events in order", not bad, "; ".join(bad)))
        s_ode, s_cross = _value(figs, "ode(jsbsim).s_m"), _value(figs, "jsbsim_v_lof_crossing.s_m")
        if s_cross == s_cross:
            err = s_ode / s_cross - 1.0
            ok = bool(abs(err) <= MATCHED_ODE_BOUND)
            checks.append(Check("invariant", group, cid, "matched ODE (b) within 1 % of JSBSim", ok,
                                "" if ok else f"ODE (b) {s_ode:.2f} m against JSBSim's v_LOF crossing "
                                              f"{s_cross:.2f} m: {100 * err:+.2f} % (bound 1 %)",
                                baseline=s_cross, now=s_ode))
        for band in bands.get(group, ()):
            checks.append(_band_check(band, group, cid, figs, fixed.get(group, {})))
    return checks


def _band_check(band: Band, group: str, cid: str, figs: pd.DataFrame, fixed: Mapping[str, Any]) -> Check:
    given = dict(fixed, **json.loads(figs.given.iloc[0]))
    chart = poh_c172m_sea_level().set_index("oat_c")
    oat = given.get("oat_c")
    name = f"flight manual: {band.figure} within {band.within_pct:g} %"
    if oat not in chart.index:
        return Check("invariant", group, cid, name, False, f"the chart has no row at oat_c = {oat}")
    want = float(chart.loc[oat, band.chart])
    got = _value(figs, band.figure)
    err = 100.0 * (got / want - 1.0)
    ok = bool(abs(err) <= band.within_pct)
    message = "" if ok else f"{got:.1f} m against the chart's {want:.1f} m: {err:+.1f} % ({band.reason})"
    return Check("invariant", group, cid, name, ok, message, skipped=band.known if not ok else "",
                 baseline=want, now=got, tolerance=band.within_pct)


def what_changed(before: Mapping[str, Any], now: Mapping[str, Any]) -> list[str]:
    """Sentences on what differs between the baseline's provenance and this run's."""
    lines = []
    if before.get("git_commit") != now.get("git_commit"):
        lines.append(f"commit {before.get('git_commit') or '?'} -> {now.get('git_commit') or '?'}")
    bv, nv = before.get("versions", {}), now.get("versions", {})
    for k in sorted(set(bv) | set(nv)):
        if bv.get(k) != nv.get(k):
            lines.append(f"package {k} {bv.get(k, 'absent')} -> {nv.get(k, 'absent')}")
    bh, nh = before.get("file_hashes", {}), now.get("file_hashes", {})
    for k in sorted(set(bh) | set(nh)):
        if bh.get(k) != nh.get(k):
            change = "new" if k not in bh else "removed" if k not in nh else f"{bh[k]} -> {nh[k]}"
            lines.append(f"file {k} changed ({change})")
    return lines


def history_rows(checks: Sequence[Check], figures: pd.DataFrame, against_baseline: bool) -> list[ResultRow]:
    """The history's results of a run: each figure against the baseline, or (``against_baseline`` False, an
    update) this run's figures, marked "baseline"."""
    if not against_baseline:
        return [(r.group, r.case, r.figure, r.value, float("nan"), float("nan"), "baseline")
                for r in figures.itertuples()]
    return [(c.group, c.case, c.name, c.now, c.baseline, c.tolerance,
             "ok" if c.ok else ("known" if c.skipped else "failed")) for c in checks if c.kind == "baseline"]
