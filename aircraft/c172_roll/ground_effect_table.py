#!/usr/bin/env python3
"""Write the lifting-line ground-effect table of ``polar.xml`` from ``analytic.aero``.

Usage (from the repo root): ``python aircraft/c172_roll/ground_effect_table.py`` prints the
table; ``--write`` replaces the one in ``polar.xml``. The numbers are not typed: they are
``analytic.aero.ground_effect_factor_lifting_line`` at ``BREAKPOINTS`` (h/b), and
``tests/analytic/test_ground_effect.py`` checks that the file's table is this one and that JSBSim's
linear interpolation between its rows stays within 0.001 of the law.
"""
import argparse
import re
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO))

from analytic.aero import ground_effect_factor_lifting_line  # noqa: E402

POLAR = REPO / "aircraft" / "c172_roll" / "polar.xml"
#: h/b rows: 40 geometric from 0.05 (the wheels are 1.3 m below the wing) to 5, then 10 and 20
BREAKPOINTS = np.append(np.unique(np.round(np.geomspace(0.05, 5.0, 40), 4)), [10.0, 20.0])
_TABLE = re.compile(r"(<!-- lifting-line table: begin -->).*?(<!-- lifting-line table: end -->)", re.S)


def table_rows():
    factors = ground_effect_factor_lifting_line(BREAKPOINTS, 1.0)
    return [(float(x), float(p)) for x, p in zip(BREAKPOINTS, factors, strict=True)]


def table_text(indent="            "):
    return "\n".join(f"{indent}{x:8.4f}  {p:.6f}" for x, p in table_rows())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="replace the table in polar.xml")
    args = parser.parse_args(argv)
    text = table_text()
    if not args.write:
        print(text)
        return 0
    xml = POLAR.read_text()
    new, n = _TABLE.subn(lambda m: f"{m.group(1)}\n{text}\n            {m.group(2)}", xml)
    if n != 1:
        print(f"{POLAR}: expected one lifting-line table between its markers, found {n}", file=sys.stderr)
        return 2
    POLAR.write_text(new)
    print(f"wrote {len(BREAKPOINTS)} rows into {POLAR}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
