"""A what-if's tables, figures and page: the flight manual's tables, the hand methods' errors, the spread.

What ``harness whatif`` and ``harness.whatif`` show of a grid or a sample of take-offs
(``harness.studies.whatif``'s frame): flight-manual tables (rows pressure altitude, columns OAT) of
JSBSim's ground roll and total over 50 ft when both are on the grid, each hand method's error against
JSBSim over the grid, the sensitivities and rules of thumb, a sample's spread, and the page itself.
"""
from __future__ import annotations

import argparse
import base64
import html
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from analytic import LABELS, registry
from harness.io.output_units import axis_unit
from harness.presentation import figures
from harness.presentation.tables import CSS, html_table, markdown_table
from harness.report import answer
from harness.runner.forked import Forked
from harness.sim import units
from harness.studies import spread

if TYPE_CHECKING:
    from harness.studies.sampling import Dist



def _given(key: str, value: Any, unit: str) -> str:
    """A held grid key as a table's title states it: in "us" a mass, length or speed in lb, ft or kt, as the
    manual prints it (``mass_lb = 2300``)."""
    from harness.io.output_units import name_in_units
    name, factor = name_in_units(key, unit)
    if factor != 1.0 and isinstance(value, (int, float)):
        return f"{name} = {value * factor:.6g}"
    return f"{key} = {value}"


def manual_tables(frame: pd.DataFrame, unit: str = "si") -> dict[str, pd.DataFrame]:
    """Rows pressure altitude, columns OAT: JSBSim's lift-off and 50 ft distances, if both are axes.

    Other axes (mass, wind, surface) give one table per combination. Empty where the grid has no
    pressure altitude and OAT axes.
    """
    factor, name = axis_unit("_m", unit)
    if not {"pressure_altitude_m", "oat_c"} <= set(frame.attrs.get("axes", ())):
        return {}
    others = [k for k in frame.attrs["axes"] if k not in ("pressure_altitude_m", "oat_c")]
    tables = {}
    for method, what in (("jsbsim_liftoff", "ground roll (lift-off)"), ("jsbsim_screen_50ft", "total over 50 ft")):
        rows = frame[frame.method == method]
        groups = rows.groupby(others, sort=False, observed=True) if others else [((), rows)]
        for label, group in groups:
            label = label if isinstance(label, tuple) else (label,)
            pa_label = f"pressure altitude [{name}]"
            pivot = group.assign(**{pa_label: group.pressure_altitude_m * factor})
            pivot = pivot.pivot_table(index=pa_label, columns="oat_c", values="s_m", aggfunc="first", sort=False)
            pivot = (pivot * factor).reset_index()
            pivot.columns = [pa_label] + [f"{c:g} C [{name}]" for c in pivot.columns[1:]]
            title = f"JSBSim {what} [{name}]" + "".join(f", {_given(k, v, unit)}"
                                                        for k, v in zip(others, label, strict=True))
            tables[title] = pivot
    return tables


def method_errors(frame: pd.DataFrame) -> pd.DataFrame:
    """Each hand method's error against JSBSim's v_LOF crossing over the grid: distance and time [%]."""
    axes = list(frame.attrs.get("axes", ()))
    # the columns it reads, not every column of every row: a copy of the rows is a copy per case
    ok = frame.loc[frame.status == "ok", list(dict.fromkeys([*axes, "method", "thrust_model", "s_m", "t_s"]))]
    cross = ok[ok.method == "jsbsim_v_lof_crossing"].set_index(axes)[["s_m", "t_s"]]
    hand = ok[ok.method.isin(LABELS)].copy()
    if hand.empty or cross.empty:
        return pd.DataFrame()
    at = cross.reindex(hand.set_index(axes).index)
    out = {}
    for quantity, what in (("s_m", "distance"), ("t_s", "time")):
        hand[what] = 100.0 * (hand[quantity].to_numpy() / at[quantity].to_numpy() - 1.0)
        g = hand.groupby(["method", "thrust_model"], sort=False, observed=True)[what]
        out[f"{what} min [%]"] = g.min()
        out[f"{what} max [%]"] = g.max()
        out[f"{what} mean |error| [%]"] = g.apply(lambda x: x.abs().mean())
    out = pd.DataFrame(out).reset_index()
    out["method"] = out["method"].map(LABELS)
    return out


def answer_section(frame: pd.DataFrame, case_columns: Iterable[str]) -> tuple[pd.DataFrame, list[str], str] | None:
    """The table the what-if page opens with (``harness.report.answer``), over the what-if's own cases."""
    columns = [c for c in case_columns if c in frame.columns]
    if not columns or not (frame["method"] == answer.CROSSING).any():
        return None
    jsbsim = answer.errors(frame.loc[frame["status"] == "ok", answer.columns_read(columns)], columns)
    table = answer.table(jsbsim)
    n_cases = int((frame["method"] == answer.CROSSING).sum())
    note = (f"Over the {n_cases} cases of this what-if: each hand method's distance and time to v_LOF against "
            "JSBSim's v_LOF crossing, (b) with each run's own thrust, aerodynamics and friction, (a) with the "
            "document's m-file propeller. The flight-manual comparison is the report's (harness report).")
    return answer.shown(table), answer.sentences(table, n_cases), note


#: per what unit each axis's sensitivity is given [SI per unit]
SENSITIVITY_UNITS = {"density_altitude_m": (1000.0 * units.FT_M, "per 1000 ft of density altitude"),
                     "pressure_altitude_m": (1000.0 * units.FT_M, "per 1000 ft of pressure altitude"),
                     "mass_kg": (100.0, "per 100 kg"), "headwind_mps": (units.KT_MPS, "per kt of headwind"),
                     "slope_deg": (1.0, "per degree of uphill slope"), "oat_c": (10.0, "per 10 C")}


def _rule_of_thumb(axis: str, frame: pd.DataFrame) -> str:
    """The document's section 8 trends (s ~ m^2, s ~ 1/rho^2) and Eq. (12) for wind, at the grid's middle."""
    from analytic import atmosphere
    ok = frame[(frame.method == "jsbsim_liftoff") & (frame.status == "ok")]
    if ok.empty:
        return ""
    if axis == "mass_kg":
        m = float(ok.mass_kg.median())
        return f"{100.0 * ((m + 100.0) / m) ** 2 - 100.0:+.1f} % (s ~ m^2, section 8)"
    if axis in ("density_altitude_m", "pressure_altitude_m"):
        da = float(ok.density_altitude_m.median())
        ratio = atmosphere.isa_density_kgm3(da) / atmosphere.isa_density_kgm3(da + 1000.0 * units.FT_M)
        return f"{100.0 * float(ratio) ** 2 - 100.0:+.1f} % (s ~ 1/rho^2, section 8)"
    if axis == "headwind_mps":
        return "Eq. (12): (1 - v_W/v_LOF)^2; the 172M manual: -10 % per 9 kt, +10 % per 2 kt of tailwind"
    return ""


def _mean_slope(rows: pd.DataFrame, axis: str, others: Sequence[str]) -> float:
    """The least-squares slope of ln s against ``axis`` in each group of the ``others`` held, over the groups
    where ``axis`` takes two values or more, averaged; NaN where there is none.

    Each group's slope is ``sum(dx dy) / sum(dx^2)`` about its own means, the straight line ``np.polyfit`` fits,
    for all groups at once: a fit per group cost most of a second on a 200-case grid.
    """
    if rows.empty:
        return float("nan")
    x = rows[axis].to_numpy(dtype=float)
    y = np.log(rows["s_m"].to_numpy(dtype=float))
    if others:
        grouped = rows.groupby(list(others), sort=False, observed=True)
        # a row whose held keys are missing is in no group (-1 or NaN here), as groupby leaves it out
        group = grouped.ngroup().to_numpy(dtype=float)
        kept = np.isfinite(group) & (group >= 0)
        x, y, ids = x[kept], y[kept], group[kept].astype(int)
        varied = grouped[axis].nunique().to_numpy() >= 2
    else:
        ids, varied = np.zeros(len(rows), dtype=int), np.array([rows[axis].nunique() >= 2])
    n = np.bincount(ids)
    dx = x - (np.bincount(ids, x) / n)[ids]
    dy = y - (np.bincount(ids, y) / n)[ids]
    sxx, sxy = np.bincount(ids, dx * dx), np.bincount(ids, dx * dy)
    return float(np.mean(sxy[varied] / sxx[varied])) if varied.any() else float("nan")


def sensitivities(frame: pd.DataFrame) -> pd.DataFrame:
    """How much JSBSim's lift-off distance and the methods' s_G change per unit of each numeric axis.

    The hand methods end at the run's v_R (a fixed calibrated speed), so they compare with JSBSim's
    distance to v_R; JSBSim's lift-off comes later on a heavier aeroplane (it needs more lift).

    The slope of ln s against the axis, fitted along that axis with the other axes held (the mean
    over their combinations), as a relative change per unit (``SENSITIVITY_UNITS``).
    """
    axes = [a for a in frame.attrs.get("axes", ()) if a in SENSITIVITY_UNITS]
    ok = frame[frame.status == "ok"]
    rows = []
    for axis in axes:
        unit, text = SENSITIVITY_UNITS[axis]
        others = [a for a in frame.attrs["axes"] if a != axis]
        line: dict[str, str | float] = {"axis": text}
        series = [("jsbsim_liftoff", "jsbsim", "JSBSim lift-off [%]"),
                  ("jsbsim_v_lof_crossing", "jsbsim", "JSBSim to v_R [%]"),
                  ("ode", "jsbsim", "ODE (b) [%]"), ("eq23", "jsbsim", "Eq. (23) (b) [%]"),
                  ("eq23", "document", "Eq. (23) (a) [%]")]
        # a method of one's own: beside the document's, (b) with the run's own thrust
        series += [(m.id, "jsbsim", f"{m.label} (b) [%]") for m in registry.added()]
        for method, tm, name in series:
            slope = _mean_slope(ok[(ok.method == method) & (ok.thrust_model == tm)], axis, others)
            line[name] = 100.0 * (np.exp(slope * unit) - 1.0)
        line["rule of thumb"] = _rule_of_thumb(axis, frame)
        rows.append(line)
    return pd.DataFrame(rows)


#: what drawing the figures imports (matplotlib): a what-if imports it while its workers fly
#: (``harness.runner.ahead``), not after its last case
FIGURE_MODULES = ["harness.presentation.figures.whatif"]

#: the what-if's figures by caption, in the page's order
DISTANCE_LINES = ("distance against density altitude: a panel per series, a line per combination of the other "
                  "axes")
MANUAL_CHART = ("flight-manual style: JSBSim's ground roll and total over 50 ft against OAT, a line per pressure "
                "altitude, a panel per mass")
ERROR_MAP = "each method's error against JSBSim's distance to v_R over the grid"


def start_whatif_figures(frame: pd.DataFrame, unit: str = "si", processes: int = 1) -> Forked:
    """The distance against density altitude (small multiples), the flight-manual style chart, and each
    method's error map over the grid, drawn on up to ``processes`` forked children while the caller goes on
    (``harness.runner.forked``); ``whatif_figures`` takes the started drawing's PNGs. ``unit`` "us": their
    distance axes in ft."""
    axes = list(frame.attrs.get("axes", ()))
    if (frame["status"] == "ok").sum() == 0:
        return Forked([], processes)
    return Forked([lambda: figures.whatif_distance_lines(frame, axes, LABELS, unit),
                   lambda: figures.whatif_manual_chart(frame, axes, unit),
                   lambda: figures.whatif_error_map(frame, axes, LABELS)], processes)


def whatif_figures(drawing: Forked | pd.DataFrame, unit: str = "si") -> dict[str, bytes]:
    """PNG bytes by caption of the figures ``start_whatif_figures`` started (or of a frame, drawn here): those
    drawn, the flight-manual chart only where the grid has pressure altitude and OAT axes."""
    if isinstance(drawing, pd.DataFrame):
        drawing = start_whatif_figures(drawing, unit)
    drawn = drawing.results()
    return {caption: png for caption, png in zip((DISTANCE_LINES, MANUAL_CHART, ERROR_MAP), drawn, strict=False)
            if png is not None}


def _over(frame: pd.DataFrame, dists: Mapping[str, Dist] | None, args: argparse.Namespace | None) -> str:
    """What the cases span, as the page's first line says it: the grid's axes, and a sample's distributions."""
    over = ", ".join(frame.attrs["axes"]) or "no grid axis"
    if dists:
        if args is None:
            raise ValueError("args: a sampled what-if's page names its sampler, samples and seed: give them")
        over += (f"; {args.samples} {args.sampler} samples (seed {args.seed}) of "
                 + ", ".join(f"{k} ~ {d.kind}{d.params}" for k, d in dists.items()))
    return over


def _opening(opening: tuple[pd.DataFrame, list[str], str]) -> tuple[list[str], list[str]]:
    """The answer table the page opens with, its sentences and note: (Markdown lines, HTML parts)."""
    table, said, note = opening
    md = [f"## {answer.TITLE}", "", markdown_table(table), "", *[f"- {p}" for p in said], "", note, ""]
    page = [f"<h2>{html.escape(answer.TITLE)}</h2>" + html_table(table),
            "<ul>" + "".join(f"<li>{html.escape(p)}</li>" for p in said) + "</ul>", f"<p>{html.escape(note)}</p>"]
    return md, page


def _sections(frame: pd.DataFrame, tables: Mapping[str, pd.DataFrame], errors: pd.DataFrame,
              dists: Mapping[str, Dist] | None) -> dict[str, pd.DataFrame]:
    """The page's tables by title: the given ones, the grid's sensitivities (not a sample's), the errors."""
    sections = dict(tables)
    sens = sensitivities(frame) if not dists else pd.DataFrame()
    if not sens.empty:
        sections["Sensitivities of the distance, fitted over the grid, beside the rules of thumb"] = sens
    if not errors.empty:
        sections["Each hand method against JSBSim's distance to the v_LOF crossing, over the grid"] = errors
    return sections


def _figures(pngs: Mapping[str, bytes]) -> tuple[list[str], list[str]]:
    """The figures: named in the Markdown (``whatif_<i>.png``), inlined in the HTML."""
    md: list[str] = []
    page: list[str] = []
    for i, (caption, png) in enumerate(pngs.items()):
        md += [f"- figure `whatif_{i}.png`: {caption}", ""]
        data = base64.b64encode(png).decode("ascii")
        page.append(f"<figure><img alt='figure {i}' src='data:image/png;base64,{data}'>"
                    f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    return md, page


def render(frame: pd.DataFrame, tables: Mapping[str, pd.DataFrame], errors: pd.DataFrame,
           failed: Sequence[tuple[str, str]], aircraft: str, unit: str, pngs: Mapping[str, bytes] | None = None,
           notes: Sequence[str] = (), dists: Mapping[str, Dist] | None = None, args: argparse.Namespace | None = None,
           opening: tuple[pd.DataFrame, list[str], str] | None = None) -> tuple[str, str]:
    over = _over(frame, dists, args)
    md = [f"# What-if grid: {aircraft}", "", f"{frame.attrs['n_cases']} cases over {over}; {len(failed)} failed.", ""]
    page = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>What-if grid: {html.escape(aircraft)}"
            f"</title><style>{CSS}</style></head><body><h1>What-if grid: {html.escape(aircraft)}</h1>",
            f"<p>{html.escape(md[2])}</p>"]
    if opening is not None:
        md_opening, page_opening = _opening(opening)
        md += md_opening
        page += page_opening
    for note in notes:
        md += [f"- {note}"]
        page.append(f"<p class='note'>{html.escape(note)}</p>")
    if notes:
        md.append("")
    for title, df in _sections(frame, tables, errors, dists).items():
        md += [f"## {title}", "", markdown_table(df), ""]
        page.append(f"<h2>{html.escape(title)}</h2>" + html_table(df))
    md_figures, page_figures = _figures(pngs or {})
    md += md_figures
    page += page_figures
    if failed:
        md += ["## Failed cases", "", *[f"- {label}: {why}" for label, why in failed], ""]
        page.append("<h2>Failed cases</h2><ul>" + "".join(
            f"<li class='failed'>{html.escape(label)}: {html.escape(why)}</li>" for label, why in failed) + "</ul>")
    page.append("</body></html>")
    return "\n".join(md), "\n".join(page)


def sampled_sections(frame: pd.DataFrame, dists: Mapping[str, Dist], grid_axes: Sequence[str], sampler: str,
                     n_base: int, seed: int, unit: str = "si", processes: int = 1
                     ) -> tuple[dict[str, pd.DataFrame], list[str], dict[str, bytes]]:
    """The spread of a sampled what-if: {title: DataFrame}, warnings, figures.

    With grid axes, every statistic is per grid cell. The figures are drawn on up to ``processes`` forked
    children while the tables are made (``harness.runner.forked``).
    """
    drawing = _sample_figures(frame, unit, processes)
    sections, warnings = {}, []
    cells = frame.groupby(grid_axes, sort=False, observed=True) if grid_axes else [((), frame)]
    numeric = [k for k in dists if k != "surface"] + (["surface"] if "surface" in dists else [])
    for label, cell in cells:
        label = label if isinstance(label, tuple) else (label,)
        where = "".join(f", {k} = {v}" for k, v in zip(grid_axes, label, strict=True))
        sections[f"Distances over the samples{where} [m]: mean, sd, percentiles with "
                 f"{100 * spread.CONFIDENCE:g} % bootstrap intervals"] = spread.percentile_table(cell, seed)
        sections[f"How often each hand method is conservative{where}: longer than JSBSim"] = (
            spread.conservative_share(cell))
        sections[f"Rank correlation of each sampled key with JSBSim's lift-off distance{where}"] = (
            spread.rank_correlations(cell, numeric))
        if sampler == "saltelli":
            sobol = spread.sobol_indices(cell, list(dists), n_base)
            if sobol is not None:
                sections[f"Sobol indices of JSBSim's lift-off distance{where} (SALib, Saltelli design)"] = sobol
            else:
                warnings.append(f"no Sobol indices{where}: a sample failed, and the Saltelli design needs all")
        p95, half, change, ok, needed = spread.convergence(cell)
        text = (f"P95 of JSBSim's lift-off{where}: {p95:.1f} m from all {cell['sample'].nunique()} samples, "
                f"{half:.1f} m from the first half ({100 * change:.2f} %)")
        warnings.append(text + (f": converged (under 0.5 %); it needed about {needed} samples." if ok and needed
                                else ": NOT converged (0.5 % needed); take more samples."))
    return sections, warnings, dict(zip(SAMPLE_FIGURES, drawing.results(), strict=False))


#: a sample's figures by caption, in the page's order
SAMPLE_FIGURES = ("histograms of the distances over the samples: JSBSim and the hand methods",
                  "empirical CDFs of the same distances")


def _sample_figures(frame: pd.DataFrame, unit: str, processes: int) -> Forked:
    """``SAMPLE_FIGURES`` of JSBSim's distances and the document's three methods', started; none without a valid
    run."""
    if not (frame["status"] == "ok").any():
        return Forked([], processes)
    pairs = [p for p in spread.quantities(frame) if p[0].startswith("jsbsim") or p[0] in ("ode", "eq23", "eq5")]
    return Forked([lambda: figures.sample_histograms(frame, pairs, LABELS, unit),
                   lambda: figures.sample_ecdfs(frame, pairs, LABELS, unit)], processes)
