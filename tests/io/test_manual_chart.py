"""A flight manual's take-off chart as a user gives it (the CSV that ``harness
calibrate`` and ``harness validate`` read, and its bad input).

Sources: the 172S chart's sea-level row (``reference/poh_c172s_takeoff_sea_level.csv``, each row naming
its public transcription); the international foot (0.3048 m), avoirdupois pound
(0.45359237 kg) and knot (1852 m / 3600 s) by definition.
"""
import pytest

from harness.io.manual_chart import ChartError, read_chart
from harness.sim.paths import JSBSIM_ROOT

C172S_SL = JSBSIM_ROOT / "reference" / "poh_c172s_takeoff_sea_level.csv"
GOOD_HEADER = ("pressure_altitude_ft,oat_c,weight_lb,ground_roll_ft,total_50ft_ft,liftoff_kias,at_50ft_kias,flaps_deg,"
               "source")
GOOD_ROW = "0,20,2550,995,1690,51,56,10,172S POH Fig. 5-5"


def test_the_172s_sea_level_row_in_si_with_its_sources():
    """The sheet's five cells at 2550 lb, flaps 10, 51/56 KIAS; 860 ft = 262.128 m, 2550 lb = 1156.6605 kg."""
    chart = read_chart(C172S_SL)
    cells = chart.cells
    assert list(cells.oat_c) == [0.0, 10.0, 20.0, 30.0, 40.0]
    assert list(cells.ground_roll_m / 0.3048) == pytest.approx([860, 925, 995, 1070, 1150])
    assert list(cells.total_50ft_m / 0.3048) == pytest.approx([1465, 1575, 1690, 1810, 1945])
    assert cells.ground_roll_m.iloc[0] == pytest.approx(262.128, abs=1e-9)
    assert list(cells.mass_kg) == pytest.approx([2550 * 0.45359237] * 5)
    assert (cells.pressure_altitude_m == 0.0).all() and (cells.flaps_deg == 10.0).all()
    assert cells.liftoff_mps.iloc[0] == pytest.approx(51 * 1852 / 3600) and chart.speeds_kias
    assert cells.source.str.contains("172S").all()


def _chart(tmp_path, header=GOOD_HEADER, row=GOOD_ROW):
    path = tmp_path / "chart.csv"
    path.write_text(f"{header}\n{row}\n")
    return path


def test_a_well_formed_chart_in_metres_and_kilograms_reads(tmp_path):
    path = _chart(tmp_path, "pressure_altitude_m,oat_c,mass_kg,ground_roll_m,total_50ft_m,source",
                  "0,15,1000,250,450,a manual")
    cells = read_chart(path).cells
    assert cells.mass_kg.iloc[0] == 1000.0 and cells.ground_roll_m.iloc[0] == 250.0
    assert "liftoff_mps" not in cells          # speeds are optional: the aircraft's technique then


@pytest.mark.parametrize("header, row, message", [
    (GOOD_HEADER.replace("pressure_altitude_ft,", ""), GOOD_ROW[2:],
     "missing column: pressure_altitude (pressure_altitude_ft or pressure_altitude_m)"),
    (GOOD_HEADER.replace("ground_roll_ft", "ground_roll"), GOOD_ROW,
     "ground_roll: no unit given (name the column ground_roll_ft or ground_roll_m)"),
    (GOOD_HEADER.replace("weight_lb", "weight"), GOOD_ROW, "weight: no unit given"),
    (GOOD_HEADER.replace(",source", ",remarks"), GOOD_ROW, "remarks: not a column of a take-off chart"),
    (GOOD_HEADER.replace("at_50ft_kias,", ""), "0,20,2550,995,1690,51,10,x",
     "at_50ft: give the lift-off speed and the speed at 50 ft together"),
    (GOOD_HEADER, "0,20,2550,nine hundred,1690,51,56,10,x", "row 2: ground_roll_ft: 'nine hundred' is not a number"),
    (GOOD_HEADER, "0,20,2550,-995,1690,51,56,10,x", "row 2: ground_roll_ft: must be positive"),
    (GOOD_HEADER, "0,20,2550,995,900,51,56,10,x", "row 2: total_50ft_ft: the total over 50 ft is shorter"),
    (GOOD_HEADER, "0,20,2550,995,1690,51,56,10,", "row 2: source: empty"),
])
def test_bad_charts_are_one_line_naming_the_column_and_why(tmp_path, header, row, message):
    path = _chart(tmp_path, header, row)
    with pytest.raises(ChartError) as caught:
        read_chart(path)
    text = str(caught.value)
    assert message in text and str(path) in text and "\n" not in text


def test_a_file_that_is_not_there_or_empty_says_so(tmp_path):
    with pytest.raises(ChartError, match="not found"):
        read_chart(tmp_path / "missing.csv")
    (tmp_path / "empty.csv").write_text(GOOD_HEADER + "\n")
    with pytest.raises(ChartError, match="no rows"):
        read_chart(tmp_path / "empty.csv")
