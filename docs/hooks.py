"""The site's generated content: every table or figure the docs quote from the code or from a generated file.

A page asks for one with a marker on a line of its own, ``<!-- generated: NAME -->`` (an HTML comment, so
that the page read on a forge shows nothing where the site shows the table); ``on_page_markdown`` replaces
it when ``mkdocs build`` reads the page. No table is pasted into a page: each comes from the code's own
table (the case keys, the profile keys), from a file a command wrote (the nightly baseline, the package
sweep, a calibration's README, the benchmarks' history) or from a run of the hand methods, which take
milliseconds. An unknown name, or a file that is not there, stops the build.

``expand(markdown)`` is the same replacement outside MkDocs: the tests read the pages through it.
"""
from __future__ import annotations

import csv
import json
import re
import subprocess
import tomllib
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
MARKER = re.compile(r"^<!-- generated: ([a-z0-9-]+)(?: ([A-Za-z0-9_.-]+))? -->$", re.M)
NOTEBOOK = "examples/takeoff.ipynb"
BENCH_HISTORY = ROOT / "bench" / "history.csv"


def _committed(path: Path) -> str:
    """", last committed on DATE at COMMIT" for a file of the checkout, or "" outside a git checkout."""
    try:
        got = subprocess.run(["git", "log", "-1", "--format=%cs at %h", "--", str(path.relative_to(ROOT))],
                             cwd=ROOT, capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return ""
    return f", last committed on {got.stdout.strip()}" if got.returncode == 0 and got.stdout.strip() else ""


def _fenced(text: str, lang: str = "text") -> str:
    return f"```{lang}\n{text.rstrip()}\n```"


def _cell(text: Any) -> str:
    return str(text).replace("|", "/").replace("\n", " ")


def _table(head: list[str], rows: list[list[Any]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _demoted(markdown: str, levels: int = 1) -> str:
    """Markdown with its headings ``levels`` deeper (outside fenced code), to sit under a page's own title."""
    out, fenced = [], False
    for line in markdown.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        out.append("#" * levels + line if not fenced and re.match(r"#+ ", line) else line)
    return "\n".join(out)


# -- the code's own tables ---------------------------------------------------------------------------------------
def case_keys() -> str:
    """The case keys (``analytic.inputs.KEYS``), as ``harness keys`` prints them."""
    from analytic.inputs import keys_markdown
    return keys_markdown()


def case_keys_us() -> str:
    """``harness.io.case_units``: the keys in a manual's units."""
    from harness.io.case_units import keys_markdown
    return keys_markdown()


def profile_keys() -> str:
    """The keys of a take-off profile (``harness.sim.model.profiles.SECTIONS``)."""
    from harness.sim.model.profiles import keys_markdown
    return keys_markdown()


def hand_builtin() -> str:
    """``harness hand`` on the built-in case (the document's C172 at MTOW), computed as the site is built."""
    from harness.commands.hand import to_table
    from harness.reconcile.hand import hand_results
    return _fenced("$ harness hand\n" + to_table(*hand_results({}, False)))


# -- files the commands wrote --------------------------------------------------------------------------------------
def answer_baseline() -> str:
    """The report's answer table over the cases of the committed nightly baseline, by the report's own code."""
    import pandas as pd

    from harness.presentation.tables import markdown_table
    from harness.report import answer
    folder = ROOT / "results" / "baseline"
    figures = pd.read_csv(folder / "cases.csv")
    provenance = json.loads((folder / "provenance.json").read_text())
    figures = figures[figures["group"].isin(["matrix", "density_altitude"])]
    parts = figures["figure"].str.extract(r"^(?P<method>[a-z0-9_]+)(?:\((?P<thrust_model>[a-z]+)\))?\.(?P<q>s_m|t_s)$")
    long = pd.concat([figures[["group", "case"]], parts, figures["value"]], axis=1).dropna(subset=["q"])
    long = long.pivot_table(index=["group", "case", "method", "thrust_model"], columns="q", values="value",
                            dropna=False).reset_index()
    long = long.dropna(subset=["s_m", "t_s"], how="all")
    long["thrust_model"] = long["thrust_model"].where(long["thrust_model"].notna(), "jsbsim")
    long = pd.DataFrame(long.to_dict("records"))
    errors = answer.errors(long, ["group", "case"])
    n = {g: long[(long["group"] == g) & (long["method"] == answer.CROSSING)]["case"].nunique()
         for g in ("matrix", "density_altitude")}
    stamp = (f"Computed by the report's own code (`harness.report.answer`) when this site was built, from "
             f"`results/baseline/cases.csv`: the nightly baseline that `harness nightly --update-baseline` wrote "
             f"on {provenance['time_utc'][:10]} at commit {provenance['git_commit'][:7]}, over its "
             f"{n['matrix']} matrix cases and {n['density_altitude']} density-altitude cases "
             f"(`suites/nightly.toml`).")
    return stamp + "\n\n" + markdown_table(answer.shown(answer.table(errors)))


def nightly_suite() -> str:
    """The groups of the committed nightly suite, ``suites/nightly.toml``, read by the nightly's own reader."""
    from harness.regression.suite import load_suite
    rows = []
    for group in load_suite(ROOT / "suites" / "nightly.toml"):
        bands = "; ".join(f"`{b.figure}` within {b.within_pct:g} % of the chart's `{b.chart}`"
                          + (f" (known: {b.known})" if b.known else "") for b in group.bands) or "-"
        rows.append([f"`{group.name}`", group.description, ", ".join(group.aircraft), len(group.cases), bands])
    return _table(["group", "what", "aircraft", "cases", "flight-manual bands"], rows)


def nightly_tolerances() -> str:
    """The tolerances of the committed baseline, ``results/baseline/tolerances.toml``, in the order they apply."""
    tolerances = tomllib.loads((ROOT / "results" / "baseline" / "tolerances.toml").read_text())
    rows = [[f"`{t['figures']}`", f"{t['rel']:g}", f"{t['abs']:g}", t["reason"]] for t in tolerances["tolerance"]]
    return _table(["figures", "relative", "absolute", "why"], rows)


def package_sweep() -> str:
    """Every jsbsim package aircraft and take-off script through ``harness compare``: ``results/package_sweep.csv``
    as ``make package-sweep`` wrote it, rendered by ``harness.survey.package_sweep.render``."""
    from harness.survey import package_sweep as ps
    _, no_aircraft, no_scripts = ps.flights()
    stamp = f"From `results/package_sweep.csv`, written by `make package-sweep`{_committed(ps.CSV_PATH)}:"
    return stamp + "\n\n" + ps.render(ps.read_table(), no_aircraft, no_scripts)


def stock_profiles() -> str:
    """The stock aircraft's profiles (``profiles/*.toml``) as their files give them: the inputs, not results.

    Each file is read by the harness's own reader first, so that a profile it would refuse stops the build."""
    from harness.sim.model.profiles import read_profile
    rows = []
    for path in sorted((ROOT / "profiles").glob("*.toml"), key=lambda p: p.stem.lower()):
        read_profile(path)
        raw = tomllib.loads(path.read_text())
        aircraft, technique = raw.get("aircraft", {}), raw.get("technique", {})
        mtow = next((f"{v:g} {k.split('_')[-1]}" for k, v in aircraft.items() if k.startswith("mtow_")),
                    "none: its loaded mass")
        given = [f"`{k} = {v}`" for k, v in technique.items() if k not in ("source", "flaps_cmd_norm")]
        rows.append([f"`{path.stem}`", aircraft.get("pilot", "-"), aircraft.get("wing", "-"), mtow,
                     ", ".join(given) or "none: the default, the document's multiples of its own stall speed",
                     technique.get("source", "-")])
    return _table(["aircraft", "pilot", "wing", "MTOW", "[technique] as written", "its source"], rows)


def c172s_readme() -> str:
    """``aircraft/c172s/README.md``: what ``harness calibrate`` wrote from c172s's record."""
    return _demoted((ROOT / "aircraft" / "c172s" / "README.md").read_text(), 2)


def validate_climb(aircraft: str) -> str:
    """``results/validate_AIRCRAFT/validate_climb.csv``: ``harness validate --climb`` as committed, row by row
    (``tests/reconcile/test_validate.py`` flies the table again and holds the file to it)."""
    path = ROOT / "results" / f"validate_{aircraft}" / "validate_climb.csv"
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    stamp = (f"From `results/validate_{aircraft}/validate_climb.csv`, written by `harness validate --aircraft "
             f"{aircraft} --climb ...`{_committed(path)}:")
    body = [[f"{float(r['pressure_altitude_ft']):g}", f"{float(r['oat_c']):g}", f"{float(r['climb_kias']):g}",
             f"{float(r['table_roc_fpm']):.0f}",
             f"{float(r['jsbsim_roc_fpm']):.0f}" if r["status"] == "ok" else "failed",
             f"{float(r['roc_error_pct']):+.1f} %" if r["status"] == "ok" else r["note"]] for r in rows]
    return stamp + "\n\n" + _table(["pressure altitude [ft]", "OAT [C]", "climb speed [KIAS]",
                                     "table [ft/min]", f"{aircraft} [ft/min]", "error"], body)


def _recorded_by(source: str) -> str:
    if source.endswith("--record"):
        return "`--record`"
    if source.endswith("--readme"):
        return "its README block"
    return source


def bench_history(bench: str) -> str:
    """One benchmark's rows of ``bench/history.csv``: its headline figures as measured, dated, newest first."""
    with BENCH_HISTORY.open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["bench"] == bench]
    if not rows:
        raise ValueError(f"{BENCH_HISTORY}: no rows of {bench}")
    rows.sort(key=lambda r: r["date"], reverse=True)      # stable: a day's rows keep their order
    return _table(["measured", "measure", "value", "goal", "recorded by"],
                  [[f"{r['date']}, {r['commit']}", r["measure"], f"{r['value']} {r['unit']}".strip(),
                    r["goal"] or "-", _recorded_by(r["source"])] for r in rows])


def notebook() -> str:
    """The example notebook's cells as a page: its text as it is, its code as code (it commits no outputs)."""
    cells = json.loads((ROOT / NOTEBOOK).read_text())["cells"]
    parts = []
    for cell in cells:
        source = "".join(cell["source"])
        parts.append(_demoted(source) if cell["cell_type"] == "markdown" else _fenced(source, "python"))
    return "\n\n".join(parts)


def reference_sources() -> str:
    """Each file of ``reference/``: how many figures it holds, the manuals or document they come from, and the
    public transcriptions its sources name (read from the files' own ``source`` columns)."""
    import csv
    rows = []
    for path in sorted((ROOT / "reference").glob("*.csv")):
        with path.open(newline="") as f:
            records = list(csv.DictReader(f))
        sources = {r.get("source", "") for r in records}
        years: dict[str, str] = {}
        for s in sources:
            for model, year in re.findall(r"\b(172[MNPRS]) POH(?: \((\d{4})\))?", s):
                years[model] = years.get(model) or year
        named = ", ".join(f"{m} ({y})" if y else m for m, y in sorted(years.items())) or (
            "the reference document" if path.name.startswith("document") else "")
        found = sorted({t for s in sources for t in re.findall(r"github\.com/[\w.-]+/[\w.-]+", s)})
        rows.append([f"`reference/{path.name}`", len(records), named, ", ".join(found) or "none named"])
    return _table(["file", "figures", "from", "public transcriptions its sources name"], rows)


GENERATED: dict[str, Callable[..., str]] = {
    "reference-sources": reference_sources,
    "case-keys": case_keys,
    "case-keys-us": case_keys_us,
    "profile-keys": profile_keys,
    "hand-builtin": hand_builtin,
    "answer-baseline": answer_baseline,
    "nightly-suite": nightly_suite,
    "nightly-tolerances": nightly_tolerances,
    "package-sweep": package_sweep,
    "stock-profiles": stock_profiles,
    "c172s-readme": c172s_readme,
    "validate-climb": validate_climb,
    "bench-history": bench_history,
    "notebook": notebook,
}


def expand(markdown: str, where: str = "a page") -> str:
    """``markdown`` with every marker replaced by what it names (``<!-- generated: NAME -->``, or
    ``<!-- generated: NAME ARGUMENT -->``); a name not in ``GENERATED`` is an error."""
    def one(match: re.Match[str]) -> str:
        name, argument = match.group(1), match.group(2)
        if name not in GENERATED:
            raise ValueError(f"{where}: unknown generated block {name!r} (known: {', '.join(GENERATED)})")
        return GENERATED[name](*([argument] if argument else []))
    return MARKER.sub(one, markdown)


# -- the MkDocs hooks -------------------------------------------------------------------------------------------
def on_page_markdown(markdown: str, page: Any, config: Any, files: Any) -> str:
    return expand(markdown, page.file.src_uri)


def on_files(files: Any, config: Any) -> Any:
    """The example notebook served beside the pages, so that the notebook page links the file itself."""
    from mkdocs.structure.files import File
    files.append(File.generated(config, NOTEBOOK, abs_src_path=str(ROOT / NOTEBOOK)))
    return files
