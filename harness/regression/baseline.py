"""The nightly's baseline folder: read (cases.csv, tolerances.toml, provenance.json), and rewritten in one move.

The provenance names what a run's figures depend on (the commit, the versions, the hash of every file the
suite's runs read), so that a figure that moved can be traced to the file that changed.
"""
from __future__ import annotations

import datetime as dt
import json
import os
import shutil
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from harness.io import output, provenance
from harness.io.history import UpdateRow
from harness.regression.nightly import figure_names
from harness.regression.suite import Group, SuiteError, Tolerance, load_tolerances, tolerance_for
from harness.sim.model.aircraft import JSBSIM_ROOT, get_profile

#: the committed baseline
DEFAULT_BASELINE = JSBSIM_ROOT / "results" / "baseline"


def load_baseline(folder: str | Path) -> tuple[pd.DataFrame, list[Tolerance], dict[str, Any]]:
    """(figures, tolerances, provenance) of a baseline folder; ``SuiteError`` naming the file."""
    folder = Path(folder)
    cases = folder / "cases.csv"
    if not cases.is_file():
        raise SuiteError(f"{cases}: no baseline here (`harness nightly --update-baseline --reason ...` writes one)")
    try:
        # names stay text: a group called "2024" or "NA" is a name, not a number or a gap
        base = pd.read_csv(cases, dtype={"group": str, "case": str, "aircraft": str, "given": str, "figure": str},
                           keep_default_na=False, na_values={"value": ["", "NaN", "nan"]})
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise SuiteError(f"{cases}: malformed baseline: {exc}") from None
    missing = {"group", "case", "figure", "value"} - set(base.columns)
    if missing:
        raise SuiteError(f"{cases}: malformed baseline: no column {sorted(missing)[0]!r}")
    tolerances = load_tolerances(folder / "tolerances.toml")
    prov_path = folder / "provenance.json"
    try:
        before = json.loads(prov_path.read_text()) if prov_path.is_file() else {}
    except json.JSONDecodeError as exc:
        raise SuiteError(f"{prov_path}: malformed: {exc}") from None
    return base, tolerances, before



@dataclass(frozen=True)
class Baseline:
    """The baseline a nightly is held to: its figures, their tolerances, and the provenance of the run it was."""

    figures: pd.DataFrame
    tolerances: list[Tolerance]
    provenance: dict[str, Any]


def held_baseline(folder: str | Path, groups: Sequence[Group]) -> Baseline:
    """The baseline in ``folder``, with a tolerance for every figure the suite's runs can give: checked before
    anything flies (``SuiteError`` naming the tolerance file otherwise)."""
    figures, tolerances, prov = load_baseline(folder)
    for group in groups:
        for figure in figure_names():
            tolerance_for(tolerances, group.name, figure, Path(folder) / "tolerances.toml")
    return Baseline(figures, tolerances, prov)


def changed_figures(folder: str | Path, figures: pd.DataFrame) -> tuple[list[UpdateRow], str | None]:
    """The figures an update to ``figures`` changes against the baseline in ``folder``, at the precision the
    baseline keeps (cases.csv: 12 significant digits), and why the old one was not compared (None where it was:
    where there is none yet, or one this nightly cannot read, every figure is new)."""
    try:
        old = load_baseline(folder)[0]
        why_not = None
    except SuiteError as exc:
        old, why_not = figures.iloc[0:0], str(exc)
    merged = figures.merge(old[["group", "case", "figure", "value"]], on=["group", "case", "figure"],
                           how="outer", suffixes=("", "_old"))
    updates = []
    for r in merged.itertuples():
        new, was = (float(f"{x:.12g}") for x in (r.value, r.value_old))
        if not (new == was or (new != new and was != was)):
            updates.append((r.group, r.case, r.figure, r.value_old, r.value))
    return updates, why_not


def run_provenance(suite_path: str | Path, groups: Iterable[Group], aircraft_root: str | Path | None) -> dict[str, Any]:
    """The commit, the versions and the hash of every file the suite's runs read, named as in a checkout."""
    hashes = provenance.file_hashes([(JSBSIM_ROOT, ["engine", "systems", "scripts", "suites", "profiles"]),
                                     (Path(provenance.__file__).resolve().parents[2], ["analytic", "harness"])])
    # the project's aircraft, from the user's copy when one is flown (named as the project's, so
    # that a changed file shows as changed); the jsbsim package's stock aircraft from the package
    own = Path(aircraft_root) if aircraft_root else JSBSIM_ROOT / "aircraft"
    hashes.update({f"aircraft/{k}": v for k, v in provenance.file_hashes([(own, ["."])]).items()})
    for a in dict.fromkeys(a for g in groups for a in g.aircraft):
        profile = get_profile(a, aircraft_root)
        if profile.from_package:
            stock = provenance.file_hashes([(profile.aircraft_dir.parent, [a])])
            hashes.update({f"jsbsim package/aircraft/{k}": v for k, v in stock.items()})
    return {"time_utc": dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds"),
            "git_commit": provenance.git_commit(), "versions": provenance.versions(),
            "file_hashes": hashes, "suite": str(suite_path), "suite_hash": provenance.file_hash(suite_path)}



def write_baseline(folder: str | Path, figures: pd.DataFrame, prov: Mapping[str, Any], reason: str,
                   summary_md: str) -> None:
    """Rewrite the baseline folder in one move: a full new folder, then two renames.

    The tolerances (and any other file) are carried over; a new folder gets the project's.
    """
    folder = Path(folder)
    tmp = folder.parent / f".{folder.name}.new-{os.getpid()}"
    old = folder.parent / f".{folder.name}.old-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    if folder.is_dir():
        shutil.copytree(folder, tmp)
    else:
        tmp.mkdir(parents=True)
        shutil.copy2(DEFAULT_BASELINE / "tolerances.toml", tmp / "tolerances.toml")
    figures.to_csv(tmp / "cases.csv", index=False, float_format="%.12g")
    (tmp / "provenance.json").write_text(output.to_json(dict(prov, reason=reason)) + "\n")
    (tmp / "nightly.md").write_text(summary_md + "\n")
    for stale in ("report.md",):
        (tmp / stale).unlink(missing_ok=True)
    if folder.exists():
        os.rename(folder, old)
    os.rename(tmp, folder)
    shutil.rmtree(old, ignore_errors=True)
