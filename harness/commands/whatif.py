"""``harness whatif``: a grid of take-offs on density altitude, mass, wind, surface, flight-manual style.

Writes ``DIR/whatif.csv`` (one row per case x method), ``DIR/whatif.md`` and a self-contained
``DIR/whatif.html``: flight-manual tables (rows pressure altitude, columns OAT) of JSBSim's
ground roll and total over 50 ft when both are on the grid, each hand method's error against
JSBSim over the grid, and the cases that failed with their reasons (``harness.whatif`` computes them,
``harness.report.whatif`` shapes them). Every case is written, the failed ones too; the files land
atomically once everything is computed.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from harness.api import whatif
from harness.io import cache, output
from harness.io.caseio import gather
from harness.io.output_units import in_units
from harness.report.whatif import answer_section, render
from harness.sim.conditions import RUN_KEYS
from harness.sim.model.aircraft import DEFAULT_AIRCRAFT
from harness.studies.grid import parse_grid
from harness.studies.sampling import parse_samples

EXIT_SOME_FAILED = 1


def main(args: argparse.Namespace) -> int:
    from harness.sim.flight import userscript
    if args.script:
        script_aircraft = userscript.read(args.script).aircraft
        if args.aircraft not in (None, script_aircraft):
            raise ValueError(f"--aircraft: the script {args.script} flies {script_aircraft}, not {args.aircraft}")
        args.aircraft = script_aircraft
    args.aircraft = args.aircraft or DEFAULT_AIRCRAFT
    fixed = gather(args.case, args.set, RUN_KEYS)
    axes = parse_grid(args.grid, args.large) if args.grid else {}
    out = Path(args.out)
    # the grid and the sample go on as values, parsed here once
    got = whatif(axes or None, args.aircraft, sample=parse_samples(args.sample) if args.sample else None,
                 samples=args.samples, sampler=args.sampler, seed=args.seed, units=args.units,
                 regulatory_wind=args.regulatory_wind, processes=args.processes,
                 case_timeout_s=args.case_timeout_s, aircraft_root=args.aircraft_root,
                 keep_timehistories=out / "runs" if args.keep_timehistories else None,
                 use_cache=not args.no_cache, executor=args.executor, scheduler=args.scheduler, script=args.script,
                 large=args.large, **fixed)
    frame, tables, errors, pngs, failed, notes = got.frame, got.tables, got.errors, got.figures, got.failed, got.notes
    dists, label_keys = got.dists, got.label_keys
    opening = answer_section(frame, label_keys)
    md, page = render(frame, tables, errors, failed, args.aircraft, args.units, pngs, notes, dists, args, opening)
    for i, png in enumerate(pngs.values()):
        output.atomic_write_bytes(out / f"whatif_{i}.png", png)
    output.write_csv(out / "whatif.csv", in_units(frame, args.units))
    output.atomic_write_text(out / "whatif.md", md + "\n")
    output.atomic_write_text(out / "whatif.html", page)
    print(md)
    print(f"{frame.attrs['n_flown']} of {frame.attrs['n_cases']} cases flown, the rest from the cache "
          f"({cache.cache_dir()})" if not args.no_cache else f"{frame.attrs['n_flown']} cases flown (no cache)")
    print(f"written: {out / 'whatif.csv'}, whatif.md, whatif.html")
    if failed:
        label, why = failed[0]
        more = f" (and {len(failed) - 1} more: whatif.md lists them)" if len(failed) > 1 else ""
        print(f"harness whatif: {len(failed)} of {frame.attrs['n_cases']} cases failed; {label}: {why}{more}",
              file=sys.stderr)
    return EXIT_SOME_FAILED if failed else 0
