"""``harness history``: a nightly figure over time, printed and (``--plot``) plotted."""
from __future__ import annotations

import argparse
from pathlib import Path

from harness.io import history, output
from harness.io.output_units import name_in_units
from harness.presentation import figures
from harness.presentation.tables import markdown_table

DEFAULT_HISTORY = Path("results") / "history.sqlite"


def main(args: argparse.Namespace) -> int:
    path = Path(args.history) if args.history else DEFAULT_HISTORY
    if not path.is_file():
        raise ValueError(f"--history {path}: no history database here (`harness nightly` writes one)")
    s = history.series(path, figure=args.figure, case=args.case)
    if not s.empty and args.units != "si":
        named = s["figure"].map(lambda f: name_in_units(f, args.units))
        s = s.assign(figure=named.str[0], value=s["value"] * named.str[1])
    if s.empty:
        print(f"no nightly run holds a figure matching {args.figure!r} for cases matching {args.case!r}")
        return 1
    table = s.pivot_table(index=["run_id", "time_utc"], columns=["grp", "case_id", "figure"], values="value",
                          aggfunc="first", sort=False).reset_index()
    table.columns = [" ".join(str(x) for x in c if x) if isinstance(c, tuple) else c for c in table.columns]
    print(markdown_table(table))
    updates = history.updates(path)
    if len(updates):
        print(f"\nbaseline updates: "
              f"{', '.join(f'run {r} ({why})' for r, why in updates.groupby('run_id').reason.first().items())}")
    if args.plot:
        output.atomic_write_bytes(args.plot, figures.nightly_trends(s, f"{args.figure}, nightly history"))
        print(f"plot: {args.plot}")
    return 0
