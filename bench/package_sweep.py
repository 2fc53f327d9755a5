"""The jsbsim package swept, as ``make package-sweep`` runs it.

Flies every package aircraft at its default case and every take-off script of the package's
``scripts/`` through ``harness compare`` (``harness.survey.package_sweep``: what is flown, and its
class, decided from the package's files) and writes ``results/package_sweep.csv``. The docs' aircraft
page renders that file when the site is built (``docs/hooks.py``), so committing the CSV is all it
takes to update the page. About five minutes on two cores.
"""
import sys

from harness.survey import package_sweep


def main():
    return package_sweep.main(sys.argv[1:] or ["--out", "results/package"])


if __name__ == "__main__":
    sys.exit(main())
