"""``harness validate``: an aircraft over every cell of a manual's chart, JSBSim against the chart.

Sources: the 172M chart's sea-level row (``reference/poh_c172m_takeoff_sea_level.csv``, its header's speeds),
each run's own events (the errors are recomputed here as JSBSim's distance / the chart's - 1), the definition
of the foot (0.3048 m), Eq. (14) for the stall speed, and ``tests/reconcile/test_c172m_sheets.py``'s case that lifts off
but cannot climb to 50 ft (1300 kg at 2400 m, 40 C). The flights are the sheet section's (``sheet_flights``),
read from its cache: validate flies none of them again.
"""
import csv
import json
import re
from pathlib import Path
from types import SimpleNamespace

import docs_site
import matplotlib.image as mpimg
import pandas as pd
import pytest
from clirun import run

from harness.reconcile.climb_check import FPM, read_tables, table_rate_at
from harness.reconcile.validate import chart_air_excess_power_mps
from harness.sim.flight.session import Session
from harness.sim.model.technique import kias_to_kcas
from harness.sim.record.air_segment import air_budget
from harness.sim.record.climb import measure_climb_from_air

FT = 0.3048        # m, by definition
LB = 0.45359237    # kg, by definition
SEA_LEVEL = "reference/poh_c172m_takeoff_sea_level.csv"


def _strict(text):
    """JSON as a strict parser reads it: NaN and Infinity refused."""
    def refuse(token):
        raise ValueError(f"not JSON: {token}")
    return json.loads(text, parse_constant=refuse)


def _chart(path, rows, header=("pressure_altitude_ft", "oat_c", "weight_lb", "ground_roll_ft", "total_50ft_ft",
                               "source")):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return path


# -- bad input: one line, exit 2, nothing written (no JSBSim) -------------------------------------------------
@pytest.mark.parametrize("rows, header, why", [
    ([(0, 15, 2300, 865, 1525, "x")], ("pressure_altitude_ft", "oat_c", "weight_lb", "ground_roll", "total_50ft_ft",
                                      "source"), "ground_roll: no unit given"),
    ([(0, 15, 2300, 865, 1525, "")], None, "source: empty"),
    ([(0, 15, 2300, 865, 1525, "x"), (0, 15, 2300, 870, 1530, "x")], None, "is given twice"),
])
def test_a_malformed_chart_exits_2_with_one_line_and_writes_nothing(tmp_path, rows, header, why):
    chart = _chart(tmp_path / "chart.csv", rows, *([header] if header else []))
    out = tmp_path / "out"
    got = run(["validate", "--chart", chart, "--out", out])
    assert got.returncode == 2 and why in got.stderr and len(got.stderr.strip().splitlines()) == 1, got.stderr
    assert not out.exists()


def test_an_unknown_aircraft_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    got = run(["validate", "--aircraft", "no_such_plane", "--chart", SEA_LEVEL, "--out", out])
    assert got.returncode == 2 and "unknown aircraft 'no_such_plane'" in got.stderr
    assert len(got.stderr.strip().splitlines()) == 1 and not out.exists()


# -- the command on c172m -------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def sea_level(sheet_flights, tmp_path_factory):
    """``harness validate`` on c172m over the 172M chart's sea-level row, reading the sheet section's flights."""
    _, cache = sheet_flights
    out = tmp_path_factory.mktemp("validate")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("TAKEOFF_HARNESS_CACHE", str(cache))      # the section's flights under cache/flights/
        got = run(["validate", "--aircraft", "c172m", "--chart", SEA_LEVEL, "--out", out, "--processes", "2"])
    return got, out


@pytest.mark.jsbsim
def test_every_cell_flew_and_none_was_flown_again(sea_level):
    got, _out = sea_level
    assert got.returncode == 0, got.stderr
    assert "flights: 0 flown, 5 read from the cache" in got.stdout       # the sheet section's five cells
    assert "c172m against the chart, 5 cells" in got.stdout and "0 failed" in got.stdout


@pytest.mark.jsbsim
def test_the_errors_are_each_runs_own_distance_over_the_charts(sea_level):
    _, out = sea_level
    with open(SEA_LEVEL) as f:
        chart = {float(r["oat_c"]): r for r in csv.DictReader(f)}
    with open(out / "validate.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["oat_c"]) for r in rows] == sorted(chart)
    with Session("c172m") as session:        # each cell flown again here, apart from the command's pipeline
        for r in rows:
            c = chart[float(r["oat_c"])]
            run_ = session.run({"mass_kg": float(c["weight_lb"]) * LB, "oat_c": float(c["oat_c"]),
                                "pressure_altitude_m": float(c["pressure_altitude_ft"]) * FT})
            ground, total = run_.events["liftoff"]["s_m"], run_.events["screen_50ft"]["s_m"]
            # a reset run agrees with the cached fresh one to about 1e-8 relative (Session.run)
            assert float(r["jsbsim_ground_roll_m"]) == pytest.approx(ground, rel=1e-6)
            assert float(r["jsbsim_total_m"]) == pytest.approx(total, rel=1e-6)
            assert float(r["ground_roll_error_pct"]) == pytest.approx(
                100.0 * (ground / (float(c["ground_roll_ft"]) * FT) - 1.0), abs=1e-4)
            assert float(r["total_error_pct"]) == pytest.approx(
                100.0 * (total / (float(c["total_50ft_ft"]) * FT) - 1.0), abs=1e-4)
            assert float(r["t_liftoff_s"]) == pytest.approx(run_.events["liftoff"]["t_s"], rel=1e-6)
            assert float(r["t_50ft_s"]) > float(r["t_liftoff_s"])
            # the chart's 52 KIAS is 56.4 KCAS (the 172M calibration); c172m rotates below it and lifts off near it
            assert 52.0 < float(r["liftoff_kcas"]) < 62.0
            # c172m flies the chart's own speeds: no note; the row's source is the chart's
            assert (r["status"], r["note"], r["source"]) == ("ok", "", c["source"])


@pytest.mark.jsbsim
def test_the_json_is_strict_and_holds_the_rows_and_the_summary(sea_level):
    _, out = sea_level
    record = _strict((out / "validate.json").read_text())
    with open(out / "validate.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(record["cells"]) == len(rows) == 5
    errors = [float(r["ground_roll_error_pct"]) for r in rows]
    stats = record["summary"]["ground_roll_error_pct"]["2300 lb"]
    assert stats["worst_pct"] == pytest.approx(max(errors, key=abs), abs=1e-9)
    assert stats["mean_abs_pct"] == pytest.approx(sum(abs(e) for e in errors) / 5, abs=1e-9)
    assert record["summary"]["cells_failed"] == 0 and record["summary"]["failed"] == []


@pytest.mark.jsbsim
def test_the_figure_has_a_panel_per_weight_and_quantity(sea_level):
    _, out = sea_level
    png = (out / "validate.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and mpimg.imread(out / "validate.png").shape[0] > 100
    record = _strict((out / "validate.json").read_text())
    assert record["figure"]["panels"] == [{"weight_lb": 2300.0, "quantity": "ground roll"},
                                          {"weight_lb": 2300.0, "quantity": "total over 50 ft"}]


@pytest.mark.jsbsim
def test_a_liftoff_speed_below_the_stall_speed_exits_2_and_writes_nothing(tmp_path):
    # Eq. (14) with c172m's C_L,max at flaps up puts its stall near 50 KCAS at 2300 lb: 30 KIAS is far below
    header = ("pressure_altitude_ft", "oat_c", "weight_lb", "ground_roll_ft", "total_50ft_ft", "liftoff_kias",
              "at_50ft_kias", "source")
    chart = _chart(tmp_path / "slow.csv", [(0, 15, 2300, 865, 1525, 52, 59, "172M at 15 C"),
                                           (0, 20, 2300, 895, 1575, 30, 35, "made slow: below the stall")], header)
    out = tmp_path / "out"
    got = run(["validate", "--chart", chart, "--out", out])
    assert got.returncode == 2 and len(got.stderr.strip().splitlines()) == 1, got.stderr
    assert "row 3: liftoff_kias: 30 KIAS" in got.stderr and "below c172m's stall speed" in got.stderr
    assert not out.exists()


@pytest.mark.jsbsim
def test_a_cell_that_cannot_fly_exits_1_and_the_others_are_written(sheet_flights, tmp_path, monkeypatch):
    # the sheet's 2300 lb, sea level, 20 C cell (read from the cache), and a cell beyond the chart that lifts off
    # but cannot climb to 50 ft within 90 s (tests/reconcile/test_c172m_sheets.py: 1300 kg at 2400 m, 40 C)
    monkeypatch.setenv("TAKEOFF_HARNESS_CACHE", str(sheet_flights[1]))
    header = ("pressure_altitude_m", "oat_c", "mass_kg", "ground_roll_m", "total_50ft_m", "source")
    chart = _chart(tmp_path / "two.csv", [(0, 20, 2300 * LB, 895 * FT, 1575 * FT, "172M chart, sea level, 20 C"),
                                          (2400, 40, 1300, 700, 1400, "beyond the chart: a test's cell")], header)
    out = tmp_path / "out"
    got = run(["validate", "--chart", chart, "--out", out, "--processes", "2"])
    assert got.returncode == 1
    failed = [line for line in got.stderr.splitlines() if "failed:" in line]
    assert len(failed) == 1 and "no climb to the screen height" in failed[0] and "2866.01 lb" in failed[0]
    with open(out / "validate.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["status"] for r in rows] == ["ok", "failed"]
    assert rows[1]["jsbsim_ground_roll_m"] == "" and "no climb to the screen height" in rows[1]["note"]
    assert float(rows[0]["ground_roll_error_pct"]) == pytest.approx(
        100.0 * (float(rows[0]["jsbsim_ground_roll_m"]) / (895 * FT) - 1.0), abs=1e-6)
    record = _strict((out / "validate.json").read_text())
    assert record["summary"]["cells_failed"] == 1 and len(record["figure"]["panels"]) == 4     # two weights
    assert (out / "validate.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# -- the energy check: the excess power the chart's air distance asks, and the run's -----------------------------
def test_the_charts_air_distance_asks_the_energy_height_over_the_time_it_takes():
    """A hand calculation (energy height h + v^2 / 2g, ``analytic.energy``): at sea level and 15 C (ISA, so TAS is
    CAS), lift-off and 50 ft both at 30 m/s and 200 m of air distance take 200 / 30 s to gain 50 ft."""
    cell = SimpleNamespace(liftoff_mps=30.0, at_50ft_mps=30.0, speeds_unit="kcas", flaps_deg=0.0, mass_kg=1000.0,
                           pressure_altitude_m=0.0, oat_c=15.0, ground_roll_m=300.0, total_50ft_m=500.0)
    assert chart_air_excess_power_mps(cell, None) == pytest.approx(50 * FT * 30.0 / 200.0, rel=1e-3)


@pytest.mark.jsbsim
def test_the_runs_air_excess_power_is_its_air_segments_energy_budget(sea_level, sheet_flights):
    """Two routes to c172m's mean excess power from lift-off to 50 ft: validate's column, and the energy
    budget of ``harness.sim.record.air_segment.air_budget`` on the same cell flown again."""
    _, out = sea_level
    with open(out / "validate.csv") as f:
        row = next(r for r in csv.DictReader(f) if float(r["oat_c"]) == 20.0)
    with Session("c172m") as session:
        budget = air_budget(session.run({"mass_kg": 2300 * LB, "oat_c": 20.0, "pressure_altitude_m": 0.0}))
    assert float(row["jsbsim_air_fpm"]) == pytest.approx(budget["energy_gain_m"] / budget["t_air_s"] * 60 / FT,
                                                         rel=0.01)
    # what the chart's 680 ft of air distance asks at its 52 -> 59 KIAS (the 172M header): a few hundred ft/min
    assert 300.0 < float(row["chart_air_fpm"]) < 900.0


# -- the climb table -----------------------------------------------------------------------------------------
C172S_CLIMB = "reference/poh_c172s_climb.csv"
CLIMB_HEADER = ("pressure_altitude_ft", "oat_c", "weight_lb", "flaps_deg", "climb_speed_kias", "rate_of_climb_fpm",
                "source")


@pytest.mark.parametrize("header, row, why", [
    ((*CLIMB_HEADER[:5], "source"), (0, 15, 2300, 0, 78, "x"), "missing column: rate_of_climb"),
    ((*CLIMB_HEADER[:4], "climb_speed", *CLIMB_HEADER[5:]), (0, 15, 2300, 0, 78, 645, "x"),
     "climb_speed: no unit given"),
    (CLIMB_HEADER, (0, 15, 2300, 20, 78, 645, "x"), "flaps_deg: 20 deg: the profile's flap command is known for"),
])
def test_a_malformed_climb_table_exits_2_with_one_line_and_writes_nothing(tmp_path, header, row, why):
    table = _chart(tmp_path / "climb.csv", [row], header)
    out = tmp_path / "out"
    got = run(["validate", "--aircraft", "c172m", "--climb", table, "--out", out])
    assert got.returncode == 2 and why in got.stderr and len(got.stderr.strip().splitlines()) == 1, got.stderr
    assert not out.exists()


def test_validate_without_a_chart_or_a_climb_table_exits_2(tmp_path):
    got = run(["validate", "--aircraft", "c172m", "--out", tmp_path / "out"])
    assert got.returncode == 2 and "--chart FILE.csv" in got.stderr and not (tmp_path / "out").exists()


def test_the_tables_rate_is_taken_at_the_height_flown(tmp_path):
    """The 172M climb table (reference/poh_c172m_climb.csv) interpolated by hand: 645 ft/min at sea level and
    605 at 1000 ft, standard temperature, give 625 at 500 ft; a table of one altitude (the 172S table's sea-level
    row at 0 C, reference/poh_c172s_climb.csv: 785 ft/min) gives its own row."""
    rows = read_tables(["reference/poh_c172m_climb.csv"])
    rate, note = table_rate_at(rows, next(rows.itertuples()), 500.0)
    assert (rate * FPM, note) == (pytest.approx(625.0, abs=1e-6), "")
    lines = Path(C172S_CLIMB).read_text().splitlines()
    single = tmp_path / "one.csv"
    single.write_text("\n".join([lines[0], lines[2]]) + "\n")      # sea level, 0 C
    one = read_tables([single])
    rate, note = table_rate_at(one, next(one.itertuples()), 400.0)
    assert rate * FPM == pytest.approx(785.0, abs=1e-6) and "measured 400 ft above it" in note


@pytest.fixture(scope="module")
def c172s_climb(tmp_path_factory):
    """``harness validate --climb`` on c172s over the whole 172S climb table: 27 climbs from the air, sea level to
    12 000 ft, -20 to 40 C."""
    out = tmp_path_factory.mktemp("climb")
    got = run(["validate", "--aircraft", "c172s", "--climb", C172S_CLIMB, "--out", out, "--processes", "2"])
    assert got.returncode == 0, got.stderr
    with open(out / "validate_climb.csv") as f:
        return got, list(csv.DictReader(f)), _strict((out / "validate_climb.json").read_text())


@pytest.mark.jsbsim
def test_each_climb_is_the_rate_a_direct_climb_measures(c172s_climb):
    """validate's rows against ``measure_climb_from_air`` called here, at sea level and at 12 000 ft: 74 and 72
    KIAS through the 172S calibration flaps up (reference/airspeed_calibration.csv), 2550 lb, flaps up; the error
    is JSBSim / table - 1. Every row of the table is flown, 12 000 ft and 10 000 ft at 40 C among them."""
    _, rows, record = c172s_climb
    assert len(rows) == 27 and record["summary"]["flown"] == 27 and record["summary"]["failed"] == []
    with Session("c172s") as session:
        for r in (rows[0], rows[-1]):
            kcas = float(kias_to_kcas(float(r["climb_kias"]), "172S", 0.0))
            assert float(r["climb_kcas"]) == pytest.approx(kcas, abs=1e-9)
            m = measure_climb_from_air(session, float(r["pressure_altitude_ft"]) * FT, float(r["oat_c"]),
                                       kcas * 0.514444444, mass_kg=2550 * LB, flap_cmd_norm=0.0)
            assert float(r["jsbsim_roc_fpm"]) == pytest.approx(m["roc_mps"] * 60 / FT, rel=1e-6)
            assert float(r["roc_error_pct"]) == pytest.approx(
                100.0 * (float(r["jsbsim_roc_fpm"]) / float(r["table_roc_fpm"]) - 1.0), abs=1e-6)


@pytest.mark.jsbsim
def test_the_committed_climb_validation_is_what_the_suite_flies(c172s_climb):
    """``results/validate_c172s/validate_climb.csv``, which the docs' accuracy page renders, against the table
    flown here: every row, the same rate to the last digit it prints."""
    _, rows, _ = c172s_climb
    with open(Path(__file__).resolve().parents[2] / "results" / "validate_c172s" / "validate_climb.csv") as f:
        committed = list(csv.DictReader(f))
    assert [(r["pressure_altitude_ft"], r["oat_c"]) for r in committed] == [
        (r["pressure_altitude_ft"], r["oat_c"]) for r in rows]
    for mine, theirs in zip(rows, committed, strict=True):
        assert float(theirs["jsbsim_roc_fpm"]) == pytest.approx(float(mine["jsbsim_roc_fpm"]), rel=1e-6)


@pytest.mark.jsbsim
def test_the_readme_quotes_c172s_climb_as_measured(c172s_climb):
    """The docs' accuracy row for c172s's climb: the range it quotes is the range flown here, to the point."""
    _, rows, _ = c172s_climb
    text = docs_site.page("accuracy.md")
    quoted = re.search(r"c172s climbs ([+-]\d+) to ([+-]\d+) % against the 172S climb table", text)
    assert quoted, "docs/accuracy.md: the c172s climb row is missing"
    errors = [float(r["roc_error_pct"]) for r in rows]
    assert (int(quoted[1]), int(quoted[2])) == (round(min(errors)), round(max(errors)))
    # the rows the calibration fitted y on, as its record says
    record = json.loads((Path(__file__).resolve().parents[2] / "aircraft" / "c172s" / "calibration.json").read_text())
    fitted = [r["fitted"] for r in record["climb"]["rows"]]
    counts = re.search(r"y, fitted on the (\d+) rows flown leaned, the (\d+) full-rich rows not fitted", text)
    assert counts and (int(counts[1]), int(counts[2])) == (sum(fitted), len(fitted) - sum(fitted))


@pytest.mark.jsbsim
def test_c172s_climbs_within_8_percent_of_every_row_of_the_172s_table(c172s_climb):
    """The goal for a calibrated aircraft against its manual's climb table (reference/poh_c172s_climb.csv): every
    row flown, each within 8 %; the rows at sea level and 2000 ft, flown full rich, are not fitted (y acts on a
    leaned engine only) and hold the same bound."""
    _, rows, _ = c172s_climb
    assert len(rows) == 27 and all(r["status"] == "ok" for r in rows)
    assert max(abs(float(r["roc_error_pct"])) for r in rows) <= 8.0


@pytest.mark.jsbsim
def test_validate_writes_the_charts_own_feet_with_units_us(tmp_path):
    """--units us: validate.csv's distances in ft under ft-named columns, so the 172M chart's 775 ft reads 775
    (reference/poh_c172m_takeoff_sea_level.csv), not 236.22 m; the flown distances in ft by the international
    foot; the rest as in SI (weights in lb, speeds in KCAS, errors in %)."""
    chart = "reference/poh_c172m_takeoff_sea_level.csv"
    for system in ("si", "us"):
        got = run(["validate", "--aircraft", "c172m", "--chart", chart, "--units", system, "--out", tmp_path / system])
        assert got.returncode == 0, got.stderr
    si = pd.read_csv(tmp_path / "si" / "validate.csv")
    us = pd.read_csv(tmp_path / "us" / "validate.csv")
    charted = pd.read_csv(chart)
    assert list(us["chart_ground_roll_ft"]) == pytest.approx(list(charted["ground_roll_ft"]), abs=1e-9)
    assert list(us["chart_total_ft"]) == pytest.approx(list(charted["total_50ft_ft"]), abs=1e-9)
    # both written to 12 significant digits (the CSV format)
    assert list(us["jsbsim_ground_roll_ft"]) == pytest.approx(list(si["jsbsim_ground_roll_m"] / 0.3048), rel=1e-10)
    assert "chart_ground_roll_m" not in us and list(us["ground_roll_error_pct"]) == list(si["ground_roll_error_pct"])
    assert list(us["weight_lb"]) == list(si["weight_lb"]) and list(us["liftoff_kcas"]) == list(si["liftoff_kcas"])
