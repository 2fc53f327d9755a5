"""The documentation site builds strictly: MkDocs with ``--strict``, so that a broken
link or anchor, a page missing from the nav, a docstring mkdocstrings cannot render, or a generated block
whose file is gone fails the suite; and the generated blocks are what their sources say.

Sources: ``mkdocs.yml`` (its ``validation`` turns a missing anchor and a page outside the nav into
warnings, which ``--strict`` fails on); ``docs/hooks.py``, which puts in every table the pages quote from
the code or from a generated file; ``bench/history.py``, which writes the benchmarks' history.
"""
import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import docs_site
import pytest

ROOT = docs_site.ROOT
MKDOCS = Path(sys.executable).parent / "mkdocs"


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    got = subprocess.run([str(MKDOCS), "build", "--strict", "--site-dir", str(out)], cwd=ROOT,
                         capture_output=True, text=True, timeout=300, env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    return out, got


@pytest.mark.slow
def test_the_site_builds_strictly_with_no_warning(site):
    out, got = site
    assert got.returncode == 0, got.stderr[-4000:]
    warnings = [line for line in got.stderr.splitlines() if "WARNING" in line or "ERROR" in line]
    assert warnings == [], "\n".join(warnings)
    assert (out / "index.html").is_file() and (out / "commands" / "keys" / "index.html").is_file()


@pytest.mark.slow
def test_the_built_pages_hold_the_generated_tables_and_the_api(site):
    out, got = site
    assert got.returncode == 0, got.stderr[-4000:]
    keys = (out / "commands" / "keys" / "index.html").read_text()
    assert "<code>mass_kg</code>" in keys and "<code>euler_dt_s</code>" in keys
    assert "<code>mtow_kg/mtow_lb</code>" in (out / "commands" / "profile" / "index.html").read_text()
    api = (out / "api" / "index.html").read_text()
    for name in ("hand", "fly", "Run", "compare", "Comparison", "whatif", "WhatIf", "limit", "Limit", "validate",
                 "Validation", "write_report"):
        assert f'id="harness.api.{name}"' in api, name
    # the notebook is served beside its page, which links it
    assert (out / "examples" / "takeoff.ipynb").read_bytes() == (ROOT / "examples" / "takeoff.ipynb").read_bytes()
    assert "<!-- generated:" not in (out / "aircraft" / "index.html").read_text()


@pytest.mark.slow
def test_the_site_loads_nothing_from_the_network(site):
    """Offline, as the report is: no page asks a font or script of another host (Material's Google Fonts among
    them), and the calibration README's `<ct_factor>` survives as code."""
    out, got = site
    assert got.returncode == 0, got.stderr[-4000:]
    pages = list(out.rglob("*.html"))
    assert len(pages) > 20
    for page in pages:
        text = page.read_text()
        assert "fonts.googleapis" not in text and "fonts.gstatic" not in text, page
        assert not re.search(r"""<(?:script|link)[^>]+(?:src|href)=["']https?://""", text), page
    assert "<code>&lt;ct_factor&gt;</code>" in (out / "adding-an-aircraft" / "index.html").read_text()


def test_every_marker_names_a_generated_block_and_an_unknown_one_is_an_error():
    hooks = docs_site.hooks()
    for path in sorted(docs_site.DOCS.rglob("*.md")):
        for name, _ in hooks.MARKER.findall(path.read_text()):
            assert name in hooks.GENERATED, f"{path}: {name}"
    with pytest.raises(ValueError, match="unknown generated block 'nope'"):
        hooks.expand("text\n<!-- generated: nope -->\n", "a test")
    assert hooks.expand("no marker here") == "no marker here"


def test_the_bench_history_is_what_record_writes_and_every_bench_has_its_table(tmp_path):
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        import history
    finally:
        sys.path.remove(str(ROOT / "bench"))
    target = tmp_path / "history.csv"
    history.record("bench_x", [("a ratio", "1.23", "", "<= 1.25")], history=target)
    history.record("bench_x", [("a time", "4.5", "s", "")], history=target)
    with target.open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["measure"] for r in rows] == ["a ratio", "a time"] and rows[0]["source"].endswith("--record")
    with history.HISTORY.open(newline="") as f:
        committed = list(csv.DictReader(f))
    assert list(committed[0]) == history.COLUMNS
    benches = sorted(p.stem for p in (ROOT / "bench").glob("bench_*.py"))
    assert sorted({r["bench"] for r in committed}) == benches           # a history for each bench, of no other
    page = docs_site.source("benchmarks.md")
    assert [b for b in benches if f"<!-- generated: bench-history {b} -->" not in page] == []
    assert all(r["value"] for r in committed) and all(len(r["date"]) == 10 for r in committed)


def test_the_api_reference_documents_every_public_name():
    # docs/api.md names each member of harness.__all__ (``::: harness.api.NAME``), and nothing internal
    import harness
    page = docs_site.source("api.md")
    documented = set(re.findall(r"^::: harness\.api\.(\w+)$", page, flags=re.M))
    assert documented == set(harness.__all__)


def test_every_test_the_faults_page_names_exists():
    """docs/faults.md holds each promise to a named test: a test renamed or removed fails here, so the page
    never vouches for a promise nothing checks."""
    root = Path(__file__).resolve().parents[1]
    text = (root / "docs" / "faults.md").read_text()
    named = re.findall(r"`(tests/[\w/]+\.py)::(\w+)`", text)
    assert len(named) >= 20
    for path, name in named:
        source = (root / path).read_text()
        assert re.search(rf"^def {name}\(", source, re.M), f"docs/faults.md names {path}::{name}: no such test"


def test_the_sources_page_names_every_reference_file_with_its_count_and_its_transcriptions():
    # read from the files themselves: a file added to reference/ is on the page, with the repositories its
    # rows name (every github.com/owner/repo in its sources) and no path outside the project
    import csv
    page = docs_site.page("references.md")
    root = Path(__file__).resolve().parents[1]
    for path in sorted((root / "reference").glob("*.csv")):
        rows = list(csv.DictReader(path.open(newline="")))
        line = next(x for x in page.splitlines() if x.startswith(f"| `reference/{path.name}`"))
        assert f"| {len(rows)} |" in line
        for repo in {m for r in rows for m in re.findall(r"github\.com/[\w.-]+/[\w.-]+", r.get("source", ""))}:
            assert repo in line
    assert "shared/" not in page and "Anderson" in page and "Berechnung der Rollstrecke" in page


def test_every_test_the_docs_cite_exists():
    # the docs cite tests as evidence (docs/faults.md, docs/accuracy.md, ...): a test renamed or moved must not
    # leave a citation that leads nowhere
    import ast
    root = Path(__file__).resolve().parents[1]
    pages = [root / "README.md", *sorted((root / "docs").rglob("*.md")), *sorted((root / "aircraft").rglob("*.md"))]
    cited = {(m.group(1), m.group(2)) for page in pages
             for m in re.finditer(r"(tests/[\w/]+\.py)::(\w+)", page.read_text())}
    assert cited
    missing = []
    for path, name in sorted(cited):
        file = root / path
        defined = ({n.name for n in ast.walk(ast.parse(file.read_text())) if isinstance(n, ast.FunctionDef)}
                   if file.is_file() else set())
        if name not in defined:
            missing.append(f"{path}::{name}")
    assert missing == []
