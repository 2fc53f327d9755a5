"""The report as markdown and HTML, and its files written atomically."""
from __future__ import annotations

import base64
import contextlib
import html
from pathlib import Path
from typing import TYPE_CHECKING, Any

from harness.io import cache, output
from harness.io.output_units import page_table
from harness.presentation.tables import CSS, html_table, markdown_table, with_headers
from harness.report.all_cases import EXPLANATION_HEADERS
from harness.report.answer import FIGURE, TITLE, shown
from harness.report.deviations import DEVIATIONS

if TYPE_CHECKING:
    import pandas as pd

    from harness.report.core import Report


#: what a report in US units says first: what is converted and what is not
US_NOTE = ("Units: the tables' distances in ft, masses in lb, speeds in kt and forces in lbf (--units us); the "
           "figures, the sentences and the notes under the tables keep the SI units they name.")
#: the same for a report whose figures were drawn in US units too (``build_report(units="us")``)
US_FIGURES_NOTE = ("Units: the tables' and the figures' distances in ft, masses in lb, speeds in kt and forces in "
                   "lbf (--units us); the sentences and the notes under the tables keep the SI units they name.")


def _units_note(rep: Report) -> str:
    return US_FIGURES_NOTE if rep.units == "us" else US_NOTE


def _tables(rep: Report, system: str) -> list[tuple[str, str, pd.DataFrame]]:
    """The report's tables as printed: (title, the title shown, frame under its headers), in ``system``'s units."""
    out = []
    for title, df in rep.tables.items():
        frame, headers = page_table(df, rep.headers.get(title), system)
        out.append((title, title.replace("[m]", "[ft]") if system == "us" else title, with_headers(frame, headers)))
    return out


def render_markdown(rep: Report, system: str = "si") -> str:
    """report.md: the report in ``system``'s units."""
    return _filled(_markdown_template(rep, system), _provenance_markdown(rep))


def _markdown_template(rep: Report, system: str) -> str:
    """report.md with ``PROVENANCE`` where its provenance goes (the one part a report read again changes)."""
    lines = ["# Take-off ground roll: hand methods against JSBSim", "",
             "Reconciliation of the reference document's hand methods with JSBSim take-offs of a Cessna 172 "
             "(docs/commands/report.md says how to read it).", ""]
    if system == "us":
        lines += [_units_note(rep), ""]
    if rep.answer is not None:
        lines += [f"## {TITLE}", ""]
        if FIGURE in rep.figures:
            lines += [f"![{rep.figures[FIGURE][0]}](figures/{FIGURE}.png)", ""]
        lines += [markdown_table(shown(rep.answer)), ""] + [f"- {p}" for p in rep.answer_sentences]
        lines += ["", rep.notes.get(TITLE, ""), ""]
    lines += ["## Provenance", "", PROVENANCE]
    lines += ["", "## What explains the differences", ""]
    if rep.explanation_steps is not None:
        lines += [markdown_table(with_headers(*page_table(rep.explanation_steps, EXPLANATION_HEADERS, system))), ""]
    lines += [f"- {p}" for p in rep.explanation]
    if rep.failed:
        lines += ["", "## Failed cases", ""] + [f"- **{label}**: FAILED: {err}" for label, err in rep.failed]
    for title, shown_title, df in _tables(rep, system):
        lines += ["", f"## {shown_title}"]
        if len(df):
            lines += ["", markdown_table(df)]
        if title in rep.notes:
            lines += ["", rep.notes[title]]
    lines += ["", "## Figures", ""] + [f"- `figures/{name}.png`: {cap}" for name, (cap, _) in rep.figures.items()]
    lines += ["", "## Where this project deviates from the document", ""] + [f"- {d}" for d in DEVIATIONS]
    return "\n".join(lines) + "\n"


def render_html(rep: Report, system: str = "si") -> str:
    """report.html: the report in ``system``'s units, its figures inlined."""
    return _filled(_html_template(rep, system), _provenance_html(rep))


def _html_template(rep: Report, system: str) -> str:
    """report.html with ``PROVENANCE`` where its provenance goes."""
    e = html.escape
    parts = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>Take-off ground roll report</title>"
             f"<style>{CSS}</style></head><body>",
             "<h1>Take-off ground roll: hand methods against JSBSim</h1>"]
    if system == "us":
        parts.append(f"<p>{html.escape(_units_note(rep))}</p>")
    if rep.answer is not None:
        top = ""
        if FIGURE in rep.figures:
            caption, png = rep.figures[FIGURE]
            data = base64.b64encode(png).decode("ascii")
            top = (f"<figure><img alt='{e(FIGURE)}' src='data:image/png;base64,{data}'>"
                   f"<figcaption>{e(caption)}</figcaption></figure>")
        parts += [f"<h2>{e(TITLE)}</h2>" + top + html_table(shown(rep.answer)),
                  "<ul>" + "".join(f"<li>{e(p)}</li>" for p in rep.answer_sentences) + "</ul>",
                  f"<p>{e(rep.notes.get(TITLE, ''))}</p>"]
    parts += ["<h2>Provenance</h2><ul>" + PROVENANCE + "</ul>",
              "<h2>What explains the differences</h2>"
              + (html_table(with_headers(*page_table(rep.explanation_steps, EXPLANATION_HEADERS, system)))
                 if rep.explanation_steps is not None else "")
              + "<ul>" + "".join(f"<li>{e(p)}</li>" for p in rep.explanation) + "</ul>"]
    if rep.failed:
        parts.append("<h2>Failed cases</h2><ul>" + "".join(
            f"<li class='failed'>{e(label)}: FAILED: {e(err)}</li>" for label, err in rep.failed) + "</ul>")
    for title, shown_title, df in _tables(rep, system):
        parts.append(f"<h2>{e(shown_title)}</h2>" + (html_table(df) if len(df) else ""))
        if title in rep.notes:
            parts.append(f"<p>{e(rep.notes[title])}</p>")
    parts.append("<h2>Figures</h2>")
    for name, (caption, png) in rep.figures.items():
        if name == FIGURE and rep.answer is not None:
            continue            # at the top, with the answer
        data = base64.b64encode(png).decode("ascii")
        parts.append(f"<figure><img alt='{e(name)}' src='data:image/png;base64,{data}'>"
                     f"<figcaption>{e(caption)}</figcaption></figure>")
    parts.append("<h2>Where this project deviates from the document</h2><ul>"
                 + "".join(f"<li>{e(d)}</li>" for d in DEVIATIONS) + "</ul></body></html>")
    return "\n".join(parts)


#: where a page's provenance goes in its template: the date, the commit, the run time and what was flown are
#: this writing's, the rest is the report's own
PROVENANCE = "\0provenance\0"


def _provenance_markdown(rep: Report) -> str:
    return "\n".join(f"- {k}: {v}" for k, v in rep.provenance.items())


def _provenance_html(rep: Report) -> str:
    return "".join(f"<li>{html.escape(k)}: {html.escape(str(v))}</li>" for k, v in rep.provenance.items())


def _filled(template: str, provenance: str) -> str:
    if provenance:
        return template.replace(PROVENANCE, provenance)
    # none: no line for it either in the markdown (its lines are joined by newlines), an empty list in the page
    return template.replace(PROVENANCE + "\n", "").replace(PROVENANCE, "")


def rendered(rep: Report, units: str, keep: bool = False) -> dict[str, Any]:
    """The report's files in ``units`` but for its provenance: ``{"files": {path in the report's folder: bytes},
    "md": report.md's template, "html": report.html's}`` (``PROVENANCE`` in each where it goes).

    ``keep``: a report kept in the cache (``Report.cache_slot``) keeps them beside it, once for each system of
    units and set of added hand methods (the answer table lists those registered when it is written): a second
    report of an unchanged tree writes them as they were, formatting nothing but its provenance. Only for a
    report written as it was built (``harness.write_report``, ``harness report``): one changed in between would
    find the files of the report as built.
    """
    entry = _rendered_entry(rep, units) if keep else None
    if entry is not None:
        kept = cache.load_pickle(*entry)
        if isinstance(kept, dict) and kept.keys() == {"files", "md", "html"}:
            return kept
    from harness.io.output_units import in_units
    files: dict[str, bytes] = {}
    for r in rep.results:
        if r.run is not None:
            files.update({f"runs/{r.case.label}/{k}": v for k, v in output.run_files(r.run, units).items()})
    for fig, (_, png) in rep.figures.items():
        files[f"figures/{fig}.png"] = png
    files["cases.csv"] = output.csv_text(in_units(rep.cases, units)).encode("utf-8")
    got = {"files": files, "md": _markdown_template(rep, units), "html": _html_template(rep, units)}
    if entry is not None:
        # a cache that cannot be written (full, read-only) costs the next report its formatting, nothing more
        with contextlib.suppress(OSError):
            cache.store_pickle(entry[0], got, entry[1])
    return got


def _rendered_entry(rep: Report, units: str) -> tuple[str, Path] | None:
    """The name and folder of the report's rendered files in the cache, or None where none is kept."""
    from harness.reconcile import added_methods
    methods = added_methods.fingerprint()
    if rep.cache_slot is None or methods is None:
        return None
    key, folder = rep.cache_slot
    return cache.case_key({"report": key, "units": units}, methods), Path(folder) / "rendered"


def write_report(rep: Report, out_dir: str | Path, units: str | None = None, keep_rendered: bool = False) -> None:
    """Everything is computed before the first byte is written; each file lands atomically, and a file that
    already holds what it would be given is left as it is (``output.write_files``: its time and mode stay too).
    ``units``: the tables of report.md and report.html and the CSV files (``cases.csv``, each run's time history)
    in SI or US units (``harness.io.output_units``); by default the units the report's figures were drawn in
    (``Report.units``). ``keep_rendered``: the rendered files kept in, and read from, the cache (``rendered``)."""
    units = units or rep.units
    from harness.io.output_units import check_units
    check_units(units)          # an unknown system refused before anything is written
    got = rendered(rep, units, keep_rendered)
    md, page = _filled(got["md"], _provenance_markdown(rep)), _filled(got["html"], _provenance_html(rep))
    output.write_files(out_dir, {**got["files"], "report.md": md.encode("utf-8"), "report.html": page.encode("utf-8")})
