"""The nightly's page: nightly.md and nightly.html from its checks, in SI or US units, with the headline trend."""
from __future__ import annotations

import base64
import dataclasses
import html
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from harness.io import history
from harness.io.output_units import name_in_units
from harness.presentation import figures as plots
from harness.presentation.tables import CSS, html_table, markdown_table
from harness.regression.nightly import Check, case_id, change_pct
from harness.regression.suite import Group

#: the figures whose trend the page plots, for the first case of each group
HEADLINE = ("jsbsim_liftoff.s_m", "ode(jsbsim).s_m", "jsbsim_screen_50ft.s_m", "static_rpm")
#: the exit code of a nightly where a figure moved or an invariant broke
EXIT_MOVED = 1


def _in_units(check: Check, units: str) -> Check:
    name, k = name_in_units(check.name, units)
    return dataclasses.replace(check, name=name, baseline=check.baseline * k, now=check.now * k,
                               tolerance=check.tolerance * k) if k != 1.0 else check



def _checks_frame(checks: Iterable[Check]) -> pd.DataFrame:
    return pd.DataFrame([dict(kind=c.kind, group=c.group, case=c.case, check=c.name, baseline=c.baseline,
                              now=c.now, tolerance=c.tolerance, message=c.message, known=c.skipped)
                         for c in checks])



def _tables(moved: Sequence[Check], broken: Sequence[Check], known: Sequence[Check]) -> list[tuple[str, pd.DataFrame]]:
    """The page's tables by title: what moved (against the baseline), what broke, the known failures."""
    tables = []
    if moved:
        df = pd.DataFrame([dict(group=c.group, case=c.case, figure=c.name, baseline=c.baseline, now=c.now,
                                difference=c.now - c.baseline,
                                **{"difference [%]": change_pct(c.now, c.baseline)},
                                tolerance=c.tolerance, message=c.message) for c in moved])
        tables.append(("What moved", df))
    if broken:
        tables.append(("Invariants broken and cases that did not fly", _checks_frame(broken)[
            ["kind", "group", "case", "check", "message"]]))
    if known:
        tables.append(("Known failures (shown, not counted)", _checks_frame(known)[
            ["group", "case", "check", "baseline", "now", "message", "known"]]))
    return tables


def _why_moved(changes: Sequence[str]) -> list[str]:
    """The Markdown's section on why the figures moved: the changes since the baseline's run, or none."""
    if changes:
        return ["## Why it moved", "", "Between the baseline's run and this one:", "", *[f"- {c}" for c in changes],
                ""]
    return ["## Why it moved", "", "Nothing in the hashed files, packages or commit changed: the machine or "
            "JSBSim's own nondeterminism moved it.", ""]


def _trend_figure(trend_png: bytes) -> tuple[list[str], str]:
    """The headline trend: (Markdown lines naming ``nightly_trend.png``, the HTML figure inlined)."""
    data = base64.b64encode(trend_png).decode("ascii")
    return (["## Trend of the headline figures", "", "- figure `nightly_trend.png`", ""],
            "<h2>Trend of the headline figures</h2>"
            f"<figure><img alt='trend of the headline figures' src='data:image/png;base64,{data}'>"
            "<figcaption>Each headline figure of the first case of each group over the nightly "
            "history.</figcaption></figure>")


def render(checks: Sequence[Check], changes: Sequence[str], trend_png: bytes | None, prov: Mapping[str, Any],
           exit_code: int, update_reason: str | None = None, units: str = "si") -> tuple[str, str]:
    """nightly.md and nightly.html; ``units`` "us": the tables' figures in ft and lbf (``name_in_units``), the
    messages, the baseline and the history in SI as they are stored."""
    checks = [_in_units(c, units) for c in checks]
    failed = [c for c in checks if not c.ok and not c.skipped]
    known = [c for c in checks if not c.ok and c.skipped]
    moved = [c for c in failed if c.kind == "baseline"]
    broken = [c for c in failed if c.kind != "baseline"]
    verdict = {0: "all within tolerance", EXIT_MOVED: "something moved or broke"}[exit_code]
    md = ["# Nightly regression", "",
          f"{prov['time_utc']}, commit {prov['git_commit']}, jsbsim {prov['versions'].get('jsbsim')}: "
          f"**{verdict}** ({len(checks)} checks: {len(moved)} figures moved, {len(broken)} invariants or cases "
          f"failed, {len(known)} known failures).", ""]
    if update_reason:
        md += [f"The baseline was rewritten with these numbers: {update_reason}", ""]
    tables = _tables(moved, broken, known)
    if moved:
        md += _why_moved(changes)
    # the status as HTML, not the markdown's asterisks
    status = "ok" if exit_code == 0 else "failed"
    head = (html.escape(f"{prov['time_utc']}, commit {prov['git_commit']}, jsbsim {prov['versions'].get('jsbsim')}: ")
            + f"<strong class='{status}'>{html.escape(verdict)}</strong> " + html.escape(
                f"({len(checks)} checks: {len(moved)} figures moved, {len(broken)} invariants or cases failed, "
                f"{len(known)} known failures)."))
    page = ["<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>Nightly regression</title>",
            f"<style>{CSS}</style></head><body>", "<h1>Nightly regression</h1>", f"<p>{head}</p>"]
    if update_reason:
        page.append(f"<p>{html.escape(md[4])}</p>")
    if moved:
        page.append("<h2>Why it moved</h2><ul>" + "".join(f"<li>{html.escape(c)}</li>" for c in changes or
                    ["nothing in the hashed files, packages or commit changed"]) + "</ul>")
    for title, df in tables:
        md += [f"## {title}", "", markdown_table(df), ""]
        page.append(f"<h2>{html.escape(title)}</h2>" + html_table(df))
    if trend_png:
        md_trend, page_trend = _trend_figure(trend_png)
        md += md_trend
        page.append(page_trend)
    page.append("</body></html>")
    return "\n".join(md), "\n".join(page)



def trend(history_path: str | Path, groups: Iterable[Group], this_run: Sequence[tuple[str, str, str, float]] = (),
           time_utc: str = "") -> bytes | None:
    """The headline figures over the stored nightlies and ``this_run`` (group, case, figure, value), not yet
    stored: the history is written last, once the run's files are."""
    firsts = {g.name: g.cases[0] for g in groups if g.cases}
    frames = []
    for name, (aircraft, given, _) in firsts.items():
        cid = case_id(aircraft, given)
        for figure in HEADLINE:
            s = history.series(history_path, figure=figure, case=history.glob_literal(cid))
            now = [v for g, c, f, v in this_run if (g, c, f) == (name, cid, figure)]
            if now:
                following = int(s["run_id"].max()) + 1 if len(s) else 1
                s = pd.concat([s, pd.DataFrame([{"run_id": following, "time_utc": time_utc, "grp": name,
                                                 "case_id": cid, "figure": figure, "value": now[0]}])],
                              ignore_index=True).astype({"run_id": int, "value": float})
            frames.append(s[s.grp == name])
    frame = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    return plots.nightly_trends(frame, "headline figures, nightly history") if len(frame) else None
