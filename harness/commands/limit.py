"""``harness limit``: the largest mass (or pressure altitude, OAT, tailwind) a runway allows."""
from __future__ import annotations

import argparse

from analytic import LABELS
from harness.api import limit
from harness.commands.defaults import DEFAULT_AIRCRAFT
from harness.io import output
from harness.io.caseio import gather
from harness.sim.conditions import RUN_KEYS
from harness.studies.limit import NoAnswer

EXIT_NO_ANSWER = 1


def main(args: argparse.Namespace) -> int:
    fixed = gather(args.case, args.set, RUN_KEYS)
    try:
        answer = limit(args.solve, args.available_m, args.aircraft or DEFAULT_AIRCRAFT, distance=args.distance,
                       factor=args.factor, case_timeout_s=args.case_timeout_s, aircraft_root=args.aircraft_root,
                       **fixed).answer
    except NoAnswer as exc:
        print(f"harness limit: {exc}", flush=True)
        return EXIT_NO_ANSWER
    if args.json:
        print(output.to_json(answer))
        return 0
    a = answer
    print(f"{args.aircraft or DEFAULT_AIRCRAFT}: the largest {a['solve']} for a {a['distance']} distance x "
          f"{a['factor']:g} within {a['available_m']:g} m: {a['value']:.2f} (JSBSim: {a['s_m']:.1f} m, "
          f"{len(a['runs'])} runs)")
    env = a.get("envelope")
    if env and not env["within"]:
        print(f"above the MTOW: the runway allows {a['value']:.2f} kg, more than the aircraft's maximum take-off "
              f"mass {env['mtow_kg']:.2f} kg; the mass it may take off with is {env['allowed']:.2f} kg, limited by "
              "the MTOW, not the runway")
    methods = a["methods"]
    if "note" in methods:
        print(methods["note"])
        return 0
    print(f"\n{'method':<24}{'(a) document':>14}{'(b) jsbsim':>14}")
    for m, v in methods.items():
        cells = "".join(f"{v[t]:>14.2f}" if v[t] is not None else f"{'no answer':>14}" for t in ("document", "jsbsim"))
        print(f"{LABELS[m]:<24}{cells}")
    return 0
