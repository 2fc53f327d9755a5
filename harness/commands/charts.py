"""``harness charts``: the charts, climb tables and speeds by weight the package ships, by name.

Each can be given to ``harness validate --chart/--climb`` and ``harness calibrate --chart/--climb/--speeds``
from any directory, by the name listed (``harness.io.manual_chart.bundled``).
"""
from __future__ import annotations

import argparse

from harness.sim import units


def catalogue() -> list[dict[str, object]]:
    """One entry per bundled input file: ``name``, ``kind``, ``rows``, ``what`` (its weights and altitudes) and
    ``source`` (its first row's)."""
    # here, not at the top: every command's parser imports this module, and these bring pandas and scipy
    import pandas as pd

    from harness.io.manual_chart import BUNDLED, ChartError, read_chart, read_climb_table
    from harness.studies.recipe import SPEED_COLUMNS
    out: list[dict[str, object]] = []
    for path in sorted(BUNDLED.glob("*.csv")):
        entry: dict[str, object] | None = None
        for kind, reader in (("take-off chart", read_chart), ("climb table", read_climb_table)):
            try:
                cells = reader(path).cells
            except ChartError:
                continue
            weights = sorted({round(m / units.LB_KG) for m in cells["mass_kg"]})
            feet = sorted({round(h / units.FT_M) for h in cells["pressure_altitude_m"]})
            entry = {"kind": kind, "rows": len(cells), "source": str(cells["source"].iloc[0]),
                     "what": f"{', '.join(map(str, weights))} lb; {feet[0]}..{feet[-1]} ft"}
            break
        if entry is None:
            df = pd.read_csv(path)
            if not all(c in df for c in SPEED_COLUMNS[:3]):   # the speeds file's columns (recipe.read_speeds)
                continue          # a figure file the code reads itself, not an input of a command
            entry = {"kind": "speeds by weight", "rows": len(df), "source": str(df["source"].iloc[0]),
                     "what": ", ".join(f"{w:g}" for w in df["weight_lb"]) + " lb"}
        out.append({"name": f"reference/{path.name}", **entry})
    return out


def main(args: argparse.Namespace) -> int:
    print(f"{'name':<46} {'kind':<17} {'rows':>4}  what")
    for e in catalogue():
        print(f"{e['name']:<46} {e['kind']:<17} {e['rows']:>4}  {e['what']}")
        if args.sources:
            print(f"{'':<46} source: {e['source']}")
    return 0


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("charts", help="the charts, climb tables and speeds by weight the package ships, by name")
    p.add_argument("--sources", action="store_true", help="each file's source as well")
