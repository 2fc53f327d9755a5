"""Tables as Markdown and HTML, and the pages' style: one renderer for the report and the what-if page."""
from __future__ import annotations

import html
from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd


def fmt(x: Any) -> str:
    if isinstance(x, (float, np.floating)):
        value = float(x)            # a numpy float formats as the Python float it holds
        return "" if np.isnan(value) else f"{value:.2f}" if abs(value) < 10 else f"{value:.1f}"
    return str(x)


def with_headers(df: pd.DataFrame, headers: Mapping[str, str] | None = None) -> pd.DataFrame:
    """``df`` with its columns under the headers a rendered table prints (``{column: header}``; a column not
    in ``headers`` keeps its name): frames are keyed by machine names, a page by what a reader reads."""
    return df.rename(columns=headers) if headers else df


def _cell(text: str) -> str:
    """A table cell's text with its pipes escaped (``mean |error|``), which would end the cell otherwise."""
    return text.replace("|", "\\|")


def markdown_table(df: pd.DataFrame) -> str:
    head = "| " + " | ".join(_cell(str(c)) for c in df.columns) + " |"
    rule = "|" + "|".join("---" for _ in df.columns) + "|"
    body = ["| " + " | ".join(_cell(fmt(v)) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join([head, rule, *body])


CSS = ("body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
        "table{border-collapse:collapse;margin:1em 0;font-size:0.85em}"
        "td,th{border:1px solid #bbb;padding:3px 6px;text-align:right}th{background:#eee}"
        "td:first-child{text-align:left}.failed{color:#b00;font-weight:bold}figure{margin:1.5em 0}"
        "figcaption{font-size:0.9em;color:#444}img{max-width:100%}.ok{color:#060}")


#: a table with more columns than this, and more columns than rows, is shown transposed: a column per
#: row and a row per column, so that it fits a 1280 px window (the 172M sea-level row: 5 rows, 25 columns)
MAX_COLUMNS = 12


#: at most this many leading columns name a transposed table's columns (ISA offset, pressure altitude)
KEY_COLUMNS = 3


def _key_width(df: pd.DataFrame) -> int | None:
    """How many leading columns it takes to tell the rows apart (None if KEY_COLUMNS do not)."""
    for k in range(1, min(KEY_COLUMNS, len(df.columns) - 1) + 1):
        if not df.iloc[:, :k].duplicated().any():
            return k
    return None


def transposed(df: pd.DataFrame) -> tuple[list[str], list[list[Any]]]:
    """The table turned: a column per row, named by the leading columns that tell the rows apart, and a
    row per other column."""
    k = _key_width(df)
    head = [" / ".join(str(c) for c in df.columns[:k])] + [
        " / ".join(fmt(v) for v in row) for row in df.iloc[:, :k].itertuples(index=False)]
    body = [[str(c), *df[c]] for c in df.columns[k:]]
    return head, body


def html_table(df: pd.DataFrame) -> str:
    if len(df.columns) > MAX_COLUMNS and len(df.columns) > len(df) and _key_width(df):
        head, body = transposed(df)
        cells = "".join(f"<th>{html.escape(c)}</th>" for c in head)
        rows = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(v))}</td>" for v in row) + "</tr>" for row in body)
        return f"<table class='transposed'><thead><tr>{cells}</tr></thead><tbody>{rows}</tbody></table>"
    cells = "".join(f"<th>{html.escape(str(c))}</th>" for c in df.columns)
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(v))}</td>" for v in row) + "</tr>"
                   for row in df.itertuples(index=False))
    return f"<table><thead><tr>{cells}</tr></thead><tbody>{rows}</tbody></table>"
