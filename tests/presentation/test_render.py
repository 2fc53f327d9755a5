"""The pages' tables (harness/presentation/tables.py): a table of many columns and few rows is shown transposed so
that it fits a 1280 px window (the 172M sea-level row, 5 rows and 25 columns, was 1848 px)."""
import re

import pandas as pd

from harness.presentation.tables import MAX_COLUMNS, html_table


def _cells(page, tag):
    return re.findall(rf"<{tag}>(.*?)</{tag}>", page)


def test_a_wide_table_with_few_rows_is_transposed():
    wide = pd.DataFrame({"OAT [C]": [0.0, 10.0, 20.0]} | {f"quantity {i} [m]": [i, i + 1.0, i + 2.0]
                                                          for i in range(MAX_COLUMNS + 3)})
    page = html_table(wide)
    assert "class='transposed'" in page
    assert _cells(page, "th") == ["OAT [C]", "0.00", "10.0", "20.0"]             # the first column across the top
    assert page.count("<tr>") == 1 + MAX_COLUMNS + 3                             # a row per other column
    assert _cells(page, "td")[:4] == ["quantity 0 [m]", "0.00", "1.00", "2.00"]


def test_a_transposed_tables_columns_are_named_by_the_columns_that_tell_its_rows_apart():
    # the density-altitude tables: ISA offset repeats, ISA offset and pressure altitude together do not
    wide = pd.DataFrame({"isa_offset_k": [0.0, 0.0, 20.0], "pressure_altitude_ft": [0.0, 2000.0, 0.0]}
                        | {f"q{i}": [1.0, 2.0, 3.0] for i in range(MAX_COLUMNS)})
    head = _cells(html_table(wide), "th")
    assert head == ["isa_offset_k / pressure_altitude_ft", "0.00 / 0.00", "0.00 / 2000.0", "20.0 / 0.00"]
    assert len(set(head)) == len(head)


def test_a_narrow_or_long_table_keeps_its_shape():
    narrow = pd.DataFrame({"a": [1.0, 2.0], "b": [3.0, 4.0]})
    assert "transposed" not in html_table(narrow) and _cells(html_table(narrow), "th") == ["a", "b"]
    long = pd.DataFrame({f"c{i}": range(40) for i in range(MAX_COLUMNS + 2)})     # more rows than columns
    assert "transposed" not in html_table(long)
