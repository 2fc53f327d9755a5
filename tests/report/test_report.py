"""The reconciliation report: its numbers are the APIs', its files are sound, failures show.

Built once on a small matrix (the built-in case, grass with 10 kt, and a case that must
fail); the default matrix is what `make report` runs.
"""
import html
import re

import numpy as np
import pandas as pd
import pytest
import small_report

import analytic
import harness
from analytic import LABELS
from harness.io import output
from harness.reconcile.compare import compare
from harness.report import aircraft_classes, bands, density_altitude, flight_manual, render
from harness.report.build import build_report
from harness.report.build import flights as report_flights
from harness.report.render import write_report
from harness.runner.flightcache import FlightCache
from harness.sim.flight.leaning import LEAN_ABOVE_M
from harness.sim.flight.session import Session

pytestmark = [pytest.mark.jsbsim, pytest.mark.usefixtures("own_method")]
CASES = small_report.CASES

_anderson = small_report.anderson


def test_report_numbers_are_the_api_numbers(built):
    _rep, out = built
    cases = pd.read_csv(out / "cases.csv")
    # the same case flown and compared through the public API, independently of the report
    result = Session("c172_roll").run(CASES[1].keys, regulatory_wind=True)
    table, _ = compare(result)
    mine = cases[(cases.surface == "grass") & (cases.headwind_kt == 10.0)]
    for row in table.itertuples():
        got = mine[(mine.method == row.method) & (mine.thrust_model == row.thrust_model)].s_m.iloc[0]
        assert got == pytest.approx(row.s_m, rel=1e-6), (row.method, row.thrust_model)
    crossing = mine[mine.method == "jsbsim_v_lof_crossing"].s_m.iloc[0]
    assert crossing == pytest.approx(result.events["v_lof_crossing"]["s_m"], rel=1e-6)


def test_cases_csv_leads_with_the_case_and_its_errors(built):
    cases = pd.read_csv(built[1] / "cases.csv")
    assert list(cases.columns[:10]) == ["aircraft", "surface", "headwind_kt", "method", "thrust_model", "s_m", "t_s",
                                       "ds_vs_jsbsim_pct", "dt_vs_jsbsim_pct", "ds_vs_document_pct"]
    ode = cases[(cases.method == "ode") & (cases.thrust_model == "document") & (cases.surface == "concrete")]
    # section 11 / Bild 6: the document's 306 m, against which ds_vs_document_pct is taken
    assert ode.ds_vs_document_pct.iloc[0] == pytest.approx(100 * (ode.s_m.iloc[0] / 306.0 - 1), abs=1e-6)


def test_documents_figures_appear_in_the_comparison(built):
    rep, out = built
    s11 = rep.tables["Section 11: the document's example against this project"]
    printed = s11.set_index("method")["document_s_m"]
    assert [printed[m] for m in ("Eq. (15) estimate", "Eq. (5)", "Eq. (23)", "numerical integration (ODE)",
                                 "flight manual (POH)")] == [232.0, 298.0, 309.0, 306.0, 264.0]   # section 11
    assert np.isnan(printed["Euler, Table 3"])                                  # Table 3 prints no s_G of its own
    bild7 = rep.tables["Bild 7: ground roll with wind (50 % counted) on concrete and grass"]
    assert list(bild7["concrete_document_s_m"]) == [306.0, 223.0, 157.0]               # Bild 7
    assert list(bild7["grass_document_s_m"]) == [359.0, 254.0, 176.0]
    ratios = rep.tables["Bild 7: grass add-on and ratios to no wind"]
    assert list(ratios["eq12_document"].iloc[1:]) == [0.82, 0.65]                       # Bild 7, as printed
    # and each printed figure stands in its own table of report.md, not merely somewhere on the page
    md = (out / "report.md").read_text()
    for title, figures in (("Section 11: the document's example against this project",
                            ("232.0", "298.0", "309.0", "306.0", "264.0")),
                           ("Bild 7: ground roll with wind (50 % counted) on concrete and grass", ("306.0", "359.0")),
                           ("Bild 7: grass add-on and ratios to no wind", ("0.82", "0.65"))):
        table = md.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]
        for figure in figures:
            assert f"| {figure} |" in table, (title, figure)


def test_a_failed_case_is_shown_and_the_others_appear(built):
    rep, out = built
    # only the bad case fails: c172_roll flies the 172M sheet's sea-level row alone, where its
    # C_D0 = 0.10 still climbs to 50 ft; its hot and high cells, which could not, are no longer flown
    assert [label for label, _ in rep.failed] == ["c172_roll_concrete_0kt_mass_kg-1"], rep.failed
    page = html.unescape((out / "report.html").read_text())
    assert "FAILED" in page and "mass_kg: must be > 0" in page
    cases = pd.read_csv(out / "cases.csv")
    assert (cases.method == "failed").sum() == 1
    assert set(cases[cases.method != "failed"].surface) == {"concrete", "grass"}


PROVENANCE_OF_THE_RUN = ("- date (UTC): ", "- git commit: ", "- run time [s]: ", "- flights: ")


def _numbers(out):
    """report.md without the lines that say when and how it was made, and cases.csv."""
    md = [line for line in (out / "report.md").read_text().splitlines() if not line.startswith(PROVENANCE_OF_THE_RUN)]
    return md, (out / "cases.csv").read_bytes()


def test_a_second_report_on_an_unchanged_tree_flies_nothing_and_says_the_same(built, report_cache, tmp_path,
                                                                             monkeypatch):
    # the same cases, files and code: every flight and the report built from them are read
    rep, out = built
    flown = sum(rep.flown.values())
    # a fresh cache
    assert rep.read == 0 and flown > 100 and set(rep.flown) == {"c172_roll", "c172m", "c172p", "c172s"}
    again = build_report(CASES, processes=2, use_cache=True, cache_folder=report_cache)
    assert (again.flown, again.from_cache) == ({}, True)
    assert again.provenance["flights"].startswith(f"0 flown; the report and its {flown} flights read")
    assert again.provenance["date (UTC)"] >= rep.provenance["date (UTC)"]     # its own provenance
    # as harness.write_report writes it: rendered from the report read back, every file the first report's but
    # for its provenance, and kept beside the report in the cache; then read from there (render.rendered) by the
    # next report, its own provenance filled in
    entry = render._rendered_entry(again, "si")
    assert entry is not None and entry[1] == report_cache / "rendered"
    name, folder = entry
    third = build_report(CASES, processes=2, use_cache=True, cache_folder=report_cache)
    for rep_now, where in ((again, tmp_path / "kept"), (third, tmp_path / "read")):
        if rep_now is third:        # read, not formatted: a run's files are not made again
            monkeypatch.setattr(output, "run_files", lambda *a, **k: pytest.fail("formatted again"))
        write_report(rep_now, where, keep_rendered=True)
        assert (folder / f"{name}.pickle").is_file()
        assert _numbers(where) == _numbers(out)
        for first in out.rglob("*"):
            if first.is_file() and first.name not in ("report.md", "report.html"):
                assert (where / first.relative_to(out)).read_bytes() == first.read_bytes(), first
        assert f"- date (UTC): {rep_now.provenance['date (UTC)']}" in (where / "report.md").read_text()
    # the page as rendered afresh from the same report
    assert (tmp_path / "read" / "report.html").read_text() == render.render_html(third)


def test_a_report_without_provenance_renders_none_and_no_marker(built):
    # the pages are rendered as templates with a marker where the provenance goes: none given, none shown
    import copy
    bare = copy.copy(built[0])
    bare.provenance = {}
    md, page = render.render_markdown(bare), render.render_html(bare)
    assert "\0" not in md and "\0" not in page
    assert "## Provenance\n\n\n## What explains the differences" in md
    assert "<h2>Provenance</h2><ul></ul>" in page


def test_a_report_written_again_over_itself_rewrites_only_what_changed(built, tmp_path):
    # the same report over its own folder: no file is replaced (each keeps its inode); in US units every file
    # whose bytes change is replaced, and a figure, the same picture in either system's tables, is not
    rep, _ = built
    write_report(rep, tmp_path)
    inodes = {p: p.stat().st_ino for p in tmp_path.rglob("*") if p.is_file()}
    write_report(rep, tmp_path)
    assert {p: p.stat().st_ino for p in tmp_path.rglob("*") if p.is_file()} == inodes
    write_report(rep, tmp_path, units="us")
    after = {p: p.stat().st_ino for p in tmp_path.rglob("*") if p.is_file()}
    assert after.keys() == inodes.keys()
    assert after[tmp_path / "cases.csv"] != inodes[tmp_path / "cases.csv"]
    assert after[tmp_path / "report.md"] != inodes[tmp_path / "report.md"]
    assert all(after[p] == inodes[p] for p in inodes if p.suffix == ".png")


def test_a_report_rebuilt_from_its_kept_flights_gives_the_same_files(built, kept_flights_report):
    # the flights alone read back (no whole report's entry among them): every table, case and figure is
    # computed again from them, and agrees with the report that flew them to the byte
    rep, out = built
    again, again_out = kept_flights_report
    assert (again.flown, again.read, again.from_cache) == ({}, sum(rep.flown.values()), False)
    assert _numbers(again_out) == _numbers(out)
    for png in (out / "figures").glob("*.png"):
        assert (again_out / "figures" / png.name).read_bytes() == png.read_bytes(), png.name
    for run in (out / "runs").rglob("*.csv"):
        assert (again_out / run.relative_to(out)).read_bytes() == run.read_bytes(), run


def test_provenance(built):
    prov = built[0].provenance
    for key in ("date (UTC)", "git commit", "version jsbsim", "version numpy", "version scipy",
                "version pandas", "version python", "run time [s]"):
        assert prov[key]
    inputs = built[0].tables["Inputs of each case"]
    assert set(inputs.columns) >= {"case", "mass_kg", "mu", "headwind_mps", "pressure_altitude_m", "oat_c", "status"}


def test_an_interrupted_write_leaves_the_previous_report(built, tmp_path, monkeypatch):
    rep, _ = built
    write_report(rep, tmp_path)
    before = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    calls = {"n": 0}
    real = output.atomic_write_bytes

    def dies_halfway(path, data):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return real(path, data[: len(data)])

    monkeypatch.setattr(output, "atomic_write_bytes", dies_halfway)
    with pytest.raises(KeyboardInterrupt):
        write_report(rep, tmp_path, units="us")      # every file but the figures to be written again
    after = {p: p.read_bytes() for p in tmp_path.rglob("*") if p.is_file()}
    assert set(after) == set(before)                    # no stray temporary files
    assert after[tmp_path / "report.html"] == before[tmp_path / "report.html"]


def test_atomic_write_keeps_the_old_file_when_the_writer_fails(tmp_path, monkeypatch):
    path = tmp_path / "x.txt"
    output.atomic_write_text(path, "old")

    def disk_full(fd):
        raise OSError("disk full")

    monkeypatch.setattr(output.os, "fsync", disk_full)
    with pytest.raises(OSError):
        output.atomic_write_bytes(path, b"new")
    assert path.read_text() == "old" and [p.name for p in tmp_path.iterdir()] == ["x.txt"]


def test_against_the_flight_manual_section(built):
    # c172m, c172_roll, c172p and every hand method (a), (b) against the sea-level row,
    # and the manual's wind and grass rules beside c172m and the methods
    from analytic import METHODS
    from harness.io.reference import poh_c172m_sea_level
    from harness.sim import units
    rep, out = built
    row, rules = rep.tables[flight_manual.MANUAL_ROW], rep.tables[flight_manual.MANUAL_RULES]
    assert list(row["manual_ground_roll_m"]) == list(poh_c172m_sea_level()["ground_roll_m"])
    for a in ("c172m", "c172_roll", "c172p"):
        assert row[f"jsbsim_{a}_liftoff_m"].notna().all()
    for m in ("eq15", "eq5", "eq23", "euler", "ode"):
        for tag in ("a", "b"):
            assert row[f"{m}_{tag}_s_m"].notna().all()
    # every column of the machine-keyed frames has its header as printed
    assert set(row.columns) <= set(flight_manual._row_headers())
    assert set(rules.columns) <= set(flight_manual._rules_headers())
    # the same cell flown through the API: JSBSim's lift-off and the (b) ODE to 56.4 KCAS
    # (the row flies the sheet's own sea-level cells, at the chart's 2300 lb)
    result = Session("c172m").run({"mass_kg": 2300.0 * units.LB_KG, "oat_c": 20.0, "pressure_altitude_m": 0.0})
    cell = row[row["oat_c"] == 20.0].iloc[0]
    assert cell["jsbsim_c172m_liftoff_m"] == pytest.approx(result.events["liftoff"]["s_m"], rel=1e-6)
    from harness.reconcile.cases import matched_case
    ode_b = METHODS["ode"](matched_case(result, 56.4 * units.KT_MPS))
    assert cell["ode_b_s_m"] == pytest.approx(float(ode_b.s_m), rel=1e-6)
    # the time beside the distance here too (the manual prints none): JSBSim's to lift-off,
    # the methods' to the manual's lift-off speed, which JSBSim passes before it lifts off
    assert cell["jsbsim_c172m_liftoff_t_s"] == pytest.approx(result.events["liftoff"]["t_s"], rel=1e-6)
    assert cell["ode_b_t_s"] == pytest.approx(float(ode_b.t_s), rel=1e-6)
    assert 0.0 < cell["ode_b_t_s"] < cell["jsbsim_c172m_liftoff_t_s"]
    assert set(rules["case"]) == {"headwind 9 kt", "headwind 18 kt", "tailwind 2 kt",
                                                     "tailwind 6 kt", "tailwind 10 kt", "dry grass"}
    text = (out / "report.md").read_text()
    assert "## " + flight_manual.MANUAL_ROW in text and "Against the flight manual's sea-level row" in text


@pytest.mark.parametrize("headwind_kt, grass, expected", [
    (9.0, False, 0.90), (18.0, False, 0.80),      # note 2: -10 % per 9 kt of headwind
    (-2.0, False, 1.10), (-10.0, False, 1.50),    # note 2: +10 % per 2 kt of tailwind, up to 10 kt
    (-14.0, False, 1.50),                         # the rule stops at 10 kt
    (0.0, True, 1.15),                            # note 3: +15 % of the ground roll on dry grass
])
def test_manual_rules(headwind_kt, grass, expected):
    from harness.reconcile.manual import manual_factor
    assert manual_factor(headwind_kt, grass) == pytest.approx(expected, abs=1e-12)


def test_manual_grass_rule_on_the_total_adds_15_percent_of_the_ground_roll():
    from harness.reconcile.manual import manual_factor
    # 865 ft ground roll, 1525 ft total (15 C): 1525 + 0.15 x 865 = 1654.75 ft
    assert manual_factor(0.0, True, False, 865.0, 1525.0) * 1525.0 == pytest.approx(1654.75, abs=1e-9)


def test_density_altitude_section(built):
    # c172m from sea level to 8000 ft at ISA and ISA+20; section 8: hot and high lengthen the roll
    rep, out = built
    table = rep.tables[density_altitude.DENSITY_ALTITUDE]
    assert len(table) == 10 and table["jsbsim_liftoff_s_m"].notna().all()
    for offset in (0.0, 20.0):
        part = table[table.isa_offset_k == offset].sort_values("pressure_altitude_ft")
        assert part["jsbsim_liftoff_s_m"].is_monotonic_increasing and part["ode_b_s_m"].is_monotonic_increasing
    isa = table[table.isa_offset_k == 0.0].set_index("pressure_altitude_ft")["jsbsim_liftoff_s_m"]
    hot = table[table.isa_offset_k == 20.0].set_index("pressure_altitude_ft")["jsbsim_liftoff_s_m"]
    assert (hot > isa).all()
    # the matched ODE follows JSBSim to its v_LOF crossing at every density altitude (the code-to-code bound,
    # docs/accuracy.md)
    assert ((table["ode_b_s_m"] / table["jsbsim_v_lof_crossing_s_m"] - 1.0).abs() < 0.01).all()
    assert (out / "figures" / "density_altitude.png").stat().st_size > 10_000


def test_the_report_agrees_with_the_nightly_baseline(built):
    # the report and `harness nightly` fly the same matrix cases through different paths (scalar
    # integrators here, the grid's vectorised ones there): within the baseline's own tolerances
    rep, _ = built
    assert rep.regression.startswith("All "), rep.regression
    # every row of its matrix compared: 2 flown cases (the third fails) x (the document's 6 methods x 2 thrust models
    # + JSBSim's 2 events), none left out
    agree = int(re.match(r"All (\d+) rows agree", rep.regression).group(1))
    assert agree == 2 * (6 * 2 + 2), rep.regression
    # the method this module's reports add (own_method) has no baseline rows yet: said, not counted as new
    assert "The rows of anderson (a method added beside the document's) are not in the baseline yet" in rep.regression


def test_the_report_opens_with_the_answer(built):
    # one table first, a row per hand method, its bands (distance and time) against JSBSim (a)
    # and (b) and against the manual; one plain sentence per method; the details follow
    from harness.report import answer
    rep, out = built
    md = (out / "report.md").read_text()
    headings = [line for line in md.splitlines() if line.startswith("## ")]
    assert headings[0] == "## " + answer.TITLE
    assert md.index(answer.TITLE) < md.index("## Provenance") < md.index("## Section 11")
    table = answer.shown(rep.answer).set_index("method")
    assert list(table.index) == [LABELS[m] for m in analytic.registry_ids()]
    assert len(rep.answer_sentences) == len(analytic.registry_ids())
    # the band, recomputed from cases.csv (the matrix's ds_vs_jsbsim_pct and dt_vs_jsbsim_pct) and the density
    # altitude section's runs: the smallest and largest error over them
    cases = pd.read_csv(out / "cases.csv")
    da, columns = rep.frames["density_altitude"]
    da_err = answer.errors(da, columns)
    for m in ("eq5", "eq23", "euler", "ode"):
        mine = cases[(cases.method == m) & (cases.thrust_model == "jsbsim")].dropna(subset=["ds_vs_jsbsim_pct"])
        other = da_err[(da_err.method == m) & (da_err.thrust_model == "jsbsim")]
        d = np.concatenate([mine.ds_vs_jsbsim_pct, other.ds_pct])
        t = np.concatenate([mine.dt_vs_jsbsim_pct, other.dt_pct])
        digits = 2 if m == "ode" else 1
        assert table.loc[LABELS[m], "(b) distance vs JSBSim [%]"] == f"{d.min():+.{digits}f} to {d.max():+.{digits}f}"
        assert table.loc[LABELS[m], "(b) time vs JSBSim [%]"] == f"{t.min():+.{digits}f} to {t.max():+.{digits}f}"
    # against the 172M manual: c172m's methods in the flight-manual section's sea-level row
    assert table.loc[LABELS["eq5"], "(b) vs the 172M manual [%]"] != bands.NOT_FLOWN
    said = rep.answer_sentences[analytic.registry_ids().index("eq23")]
    assert said.startswith(LABELS["eq23"]) and table.loc[LABELS["eq23"], "(b) distance vs JSBSim [%]"] in said


def test_every_comparison_shows_the_time_beside_the_distance(built):
    # the document's example, all cases, the density altitude; JSBSim's to its crossing and to
    # lift-off, each hand method's to v_LOF
    from harness.report import all_cases, density_altitude, document_example
    rep, out = built
    s11 = rep.tables[document_example.SECTION11].set_index("method")
    builtin = next(r for r in rep.results if r.ok and r.case.label == "c172_roll_concrete_0kt")
    # Eq. (5) accelerates uniformly: s = v t / 2, so t = 2 s_G / (v_LOF - v_W) (a kinematic identity)
    v_ground = builtin.document.v_ground_lof_mps
    eq5 = s11.loc["Eq. (5)"]
    assert eq5["a_t_s"] == pytest.approx(2.0 * eq5["a_s_m"] / v_ground, rel=1e-9)
    crossing, liftoff = (s11.loc[f"JSBSim c172_roll, to {w}", "b_t_s"] for w in ("the v_LOF crossing", "lift-off"))
    assert 0.0 < crossing < liftoff
    # the code-to-code bound (docs/accuracy.md) holds in time as in distance: the matched ODE's event time
    assert s11.loc["numerical integration (ODE)", "b_t_s"] == pytest.approx(crossing, rel=0.01)
    times = rep.tables[all_cases.MATRIX_TIME]
    assert ((times["ode_b_t_s"] / times["jsbsim_v_lof_crossing_t_s"] - 1.0).abs() < 0.01).all()
    assert (times["jsbsim_liftoff_t_s"] > times["jsbsim_v_lof_crossing_t_s"]).all()
    spread = rep.tables[all_cases.SPREAD]
    assert {"time_min_pct", "time_max_pct", "distance_min_pct"} <= set(spread.columns)
    da = rep.tables[density_altitude.DENSITY_ALTITUDE_TIME]
    assert ((da["ode_b_t_s"] / da["jsbsim_v_lof_crossing_t_s"] - 1.0).abs() < 0.01).all()
    for offset in (0.0, 20.0):
        part = da[da.isa_offset_k == offset].sort_values("pressure_altitude_ft")
        assert part["jsbsim_liftoff_t_s"].is_monotonic_increasing      # thinner air, longer to lift-off
    md = (out / "report.md").read_text()
    assert "## " + all_cases.MATRIX_TIME in md and "## " + density_altitude.DENSITY_ALTITUDE_TIME in md


def test_the_sections_tables_are_keyed_by_machine_names_and_printed_under_their_headers(built):
    # the frames the sentences read are keyed by machine names; the page prints each column
    # under its header, in the frame's order
    from harness.report import all_cases, density_altitude, document_example
    rep, out = built
    md = (out / "report.md").read_text()
    for title in (document_example.SECTION11, document_example.BILD7_DISTANCES, document_example.BILD7_RATIOS,
                  all_cases.MATRIX, all_cases.MATRIX_TIME, all_cases.WATERFALL, all_cases.SPREAD, all_cases.CLOSEST,
                  all_cases.BUDGET, density_altitude.DENSITY_ALTITUDE, density_altitude.DENSITY_ALTITUDE_TIME):
        table, headers = rep.tables[title], rep.headers[title]
        assert all(re.fullmatch(r"[a-z0-9_]+", c) for c in table.columns), (title, list(table.columns))
        assert set(table.columns) <= set(headers), title
        printed = md.split(f"## {title}\n", 1)[1].split("\n## ", 1)[0]
        # a header's own pipes escaped, as a markdown table needs them ("mean |error|")
        cells = (headers[c].replace("|", "\\|") for c in table.columns)
        assert "\n| " + " | ".join(cells) + " |\n" in printed, title
    assert "| method | document [m] | this project, m-file model (a) [m] |" in md


def _kind(flight):
    return f"{flight.case_fn.__module__}.{flight.case_fn.__qualname__}"


def test_flights_flown_on_one_worker_are_the_same_bytes_as_on_two(built, report_cache, one_worker):
    """Flights of the report flown again on one worker, none read from a cache, each after another case than on the
    two workers that filled the report's cache: each one's kept outcome the same bytes as the two workers' (each case
    is flown on a freshly loaded FDM, whichever worker flies it after whichever case). The report computed from the
    kept flights alone is the same bytes as the report (the test above), so one built from these is too."""
    rep, _ = built
    planned, plan, folder = one_worker
    assert plan.processes == 1 and plan.flight_cache.read == 0 and sum(plan.flown.values()) == len(planned)
    # every aircraft the report flies, and cases of every kind (the class aircraft's descriptions, the matrix's
    # take-offs, the manual's rows, the climbs, density altitude's leaned cases)
    assert set(plan.flown) == set(rep.flown)
    every = report_flights(CASES, True, aircraft_classes.CLASS_AIRCRAFT, None)
    assert {_kind(f) for f in planned} == {_kind(f) for f in every}
    # a case above 3000 ft, which the pilot leans on the brakes before the roll
    assert any(isinstance(p, dict) and p.get("pressure_altitude_m", 0) > LEAN_ABOVE_M
               for f in planned for p in (f.payload if isinstance(f.payload, tuple) else ()))
    kept = sorted((folder / "flights").glob("*.pickle"))
    assert {f"{plan.flight_cache.key(f.spec, f.case_fn, f.payload)}.pickle" for f in planned} == {k.name for k in kept}
    for one in kept:
        assert one.read_bytes() == (report_cache / "flights" / one.name).read_bytes(), one.name


def test_what_explains_the_differences_is_a_table_a_line_a_step(built):
    """The steps from the document's ground roll to JSBSim's lift-off, as the waterfall gives them, each with why
    in one line; under them the paragraphs that are not steps."""
    from harness.report import all_cases
    rep, out = built
    steps = rep.explanation_steps
    assert list(steps["step"]) == list(rep.tables[all_cases.WATERFALL]["step"])
    assert list(steps["s_m"]) == list(rep.tables[all_cases.WATERFALL]["s_m"])
    assert steps["why"].str.len().between(20, 200).all() and "\n" not in "".join(steps["why"])
    md = (out / "report.md").read_text()
    section = md.split("## What explains the differences\n", 1)[1].split("\n## ", 1)[0]
    assert section.lstrip().startswith("| step | s [m] | change [m] | why |")
    assert section.count("\n| ") == len(steps) + 1           # the header and a row a step (the rule starts "|-")


def test_the_report_writes_its_csv_files_in_us_units_when_asked(built, tmp_path):
    """write_report(units="us") on the report already built (nothing flown again): cases.csv and each run's time
    history in ft under renamed columns, the same numbers by the international foot; an unknown system refused
    before anything is written."""
    rep, out = built
    write_report(rep, tmp_path / "us", units="us")
    si, us = pd.read_csv(out / "cases.csv"), pd.read_csv(tmp_path / "us" / "cases.csv")
    assert "s_m" in si and "s_m" not in us
    assert list(us["s_ft"]) == pytest.approx(list(si["s_m"] / 0.3048), rel=1e-10, nan_ok=True)
    run = next((out / "runs").iterdir()).name
    th = pd.read_csv(tmp_path / "us" / "runs" / run / "timehistory.csv")
    assert "s_ft" in th and "vcas_kt" in th
    with pytest.raises(ValueError, match="--units: 'metric'"):
        write_report(rep, tmp_path / "bad", units="metric")
    assert not (tmp_path / "bad").exists()
    # the page's tables too: the manual's own figure again (the 172M chart's 775 ft at 0 C, sea level), every
    # "[m]" header a "[ft]" one over numbers divided by the international foot, and the page says so
    md_si, md_us = (out / "report.md").read_text(), (tmp_path / "us" / "report.md").read_text()
    assert "| OAT [C] | manual: ground roll [ft] |" in md_us and "\n| 0.00 | 775.0 |" in md_us
    us_html = (tmp_path / "us" / "report.html").read_text()
    assert "(--units us)" in md_us and "(--units us)" in us_html and "(--units us)" not in md_si
    assert "| step | s [ft] | change [ft] | why |" in md_us          # what explains the differences
    assert "## All cases: s_G [ft]" in md_us and "## All cases: s_G [m]" in md_si
    title = "Density altitude: c172m"
    si_rows = [line for line in md_si.split(f"## {title}")[1].splitlines() if line.startswith("| ")]
    us_rows = [line for line in md_us.split(f"## {title}")[1].splitlines() if line.startswith("| ")]
    assert "jsbsim_liftoff [m]" in si_rows[0] and "jsbsim_liftoff [ft]" in us_rows[0]
    col = si_rows[0].split("|").index(" jsbsim_liftoff [m] ")
    assert float(us_rows[2].split("|")[col]) == pytest.approx(float(si_rows[2].split("|")[col]) / 0.3048, abs=0.06)


def test_a_method_of_ones_own_is_in_the_reports_tables_and_in_its_cache_key(built):
    """Anderson's Eq. (6.95) (``examples/anderson_takeoff.py``), registered for this module's reports (``own_method``):
    its bands in the answer against JSBSim (b), (a) and the manual, its rows in cases.csv, its columns in the flight
    manual's row; and the report's cache key holds it, so that a report built without it is not served with it."""
    from harness.report import build, regression
    rep, out = built
    assert rep.answer.text("anderson", "jsbsim") is not None and rep.answer.text("anderson", "document") is not None
    assert rep.answer.has_manual and rep.answer.text("anderson", "jsbsim", "manual") is not None
    answer_md = (out / "report.md").read_text().split("| method |")[1].split("\n\n")[0]
    assert "| Anderson Eq. (6.95) |" in answer_md
    cases = pd.read_csv(out / "cases.csv")
    mine = cases[cases.method == "anderson"]
    assert set(mine.thrust_model) == {"document", "jsbsim"} and mine.s_m.notna().any()
    assert rep.tables[flight_manual.MANUAL_ROW]["anderson_b_s_m"].notna().all()
    planned = report_flights(CASES, True, aircraft_classes.CLASS_AIRCRAFT, None)
    flights = FlightCache()

    def key():
        return build.report_key(planned, flights, regression.BASELINE, CASES, True, aircraft_classes.CLASS_AIRCRAFT)
    with_it = key()
    harness.unregister_method("anderson")
    try:
        without = key()
    finally:
        harness.register_method(_anderson())
    assert with_it is not None and without is not None and with_it != without
