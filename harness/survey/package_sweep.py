"""The jsbsim package, swept: every aircraft and take-off script through ``harness compare``.

What is flown is decided from the package's files, never typed by hand:

- **aircraft**: a folder ``aircraft/NAME/NAME.xml`` whose ``<propulsion>`` (in the file or the file it
  names) holds an ``<engine file=...>`` and whose ``<ground_reactions>`` holds a contact of type BOGEY.
  The others are listed with the reason (``Skipped``).
- **class**, in this order:

  1. *tail-dragger* (whatever the engines): ``harness.sim.model.gear.tail_dragger``, the rule the harness flies
     its tail-dragger technique by, on the file's BOGEY contacts and the empty CG of ``<mass_balance>``:
     exactly one contact aft of the CG (the tail wheel or skid), the others ahead of it on either side of
     the centre line (the main wheels). A tricycle's main wheels are aft of the CG.
  2. by the engines, the root element of each ``<engine file>`` and the thruster it drives:
     ``piston_engine`` is *piston single*, *piston twin* (two) or *piston multi* (more);
     ``turboprop_engine``, or ``turbine_engine`` driving a ``propeller``, is *turboprop*;
     ``turbine_engine`` with any other thruster (``direct``: thrust straight from the engine) is *jet*;
     ``rocket_engine`` *rocket*; ``electric_engine`` and ``brushless_dc_motor`` *electric*; engines of
     more than one kind *mixed*. The class is the model's, not the real aircraft's: OV10 and
     t6texan2 are modelled as turbines with direct thrust, so here they are jets.
- **take-off scripts**: a ``scripts/*.xml`` ``<runscript>`` whose aircraft is one of the flown aircraft,
  whose initial condition starts on the ground (its height above the terrain at most
  ``harness.sim.flight.userscript.AIRBORNE_START_M``, the harness's own bound of an air start: v1's
  ``altitude`` and ``altitudeAGL`` are heights above the terrain, ``altitudeMSL`` less ``elevation``;
  v2's ``<position>`` the same) and that gives throttle (an event ``<set>`` of
  ``fcs/throttle-cmd-norm...`` to a value above 0).

The runner flies each in its own process (``harness compare ... --out DIR/NAME``), ``PARALLEL`` at a time,
each with a wall-clock limit, and reads back what the command says: its exit code, its last line on
stderr (the one-line reason), and ``compare.json`` (the (b) reference ODE, method ``ode`` with thrust
model ``jsbsim``: its ds against JSBSim's v_LOF crossing) and ``events.json`` (lift-off distance and
time). ``verdict`` turns that into one line. The table goes to ``results/package_sweep.csv``; ``render``
gives the docs' table of it (``docs/hooks.py`` renders the committed CSV on the aircraft page).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from harness.io import output
from harness.sim import units
from harness.sim.flight.userscript import AIRBORNE_START_M
from harness.sim.model.aircraft import PACKAGE_ROOT
from harness.sim.model.aircraft_xml import included_files, location_in, read_xml
from harness.sim.model.airframe import ENGINE_KINDS, section
from harness.sim.model.gear import resting_contacts, tail_dragger
from harness.sim.paths import JSBSIM_ROOT

#: (b)'s matched ODE within this of JSBSim's v_LOF crossing reconciles a run (docs/aircraft.md) [%]
TOLERANCE_PCT = 1.0
#: runs at once (the machine the sweep was written on has two cores)
PARALLEL = 2
#: wall-clock limit of one ``harness compare`` [s]: a run takes a few seconds, its own case limit is 60 s
TIMEOUT_S = 300.0
#: the committed table
CSV_PATH = JSBSIM_ROOT / "results" / "package_sweep.csv"
COLUMNS = ["kind", "name", "aircraft", "class", "engines", "exit_code", "verdict", "ds_b_pct",
           "liftoff_s_m", "liftoff_t_s"]
TRACEBACK = "traceback"

@dataclass(frozen=True)
class Flight:
    """One ``harness compare`` of the sweep: an aircraft at its default case, or a package script."""

    kind: str            # "aircraft" or "script"
    name: str            # the aircraft's name, or the script's file stem
    aircraft: str
    aircraft_class: str
    engines: str         # e.g. "2 turbine_engine"

    @property
    def folder(self) -> str:
        return self.name if self.kind == "aircraft" else f"script-{self.name}"

    def arguments(self, root: Path = PACKAGE_ROOT) -> list[str]:
        if self.kind == "aircraft":
            return ["--aircraft", self.name]
        return ["--script", str(root / "scripts" / f"{self.name}.xml")]


@dataclass(frozen=True)
class Skipped:
    """A package aircraft or script the sweep does not fly, and why (from its files)."""

    name: str
    reason: str
    detail: str = ""     # this one's own figure, shown beside its name (the reasons group the names)


@dataclass(frozen=True)
class Outcome:
    """What one flight's command said: a row of the table."""

    flight: Flight
    exit_code: int | None      # None: killed at the wall-clock limit
    verdict: str
    ds_b_pct: float = math.nan
    liftoff_s_m: float = math.nan
    liftoff_t_s: float = math.nan

    def row(self) -> dict[str, object]:
        f = self.flight
        return {"kind": f.kind, "name": f.name, "aircraft": f.aircraft, "class": f.aircraft_class,
                "engines": f.engines, "exit_code": self.exit_code, "verdict": self.verdict,
                "ds_b_pct": self.ds_b_pct, "liftoff_s_m": self.liftoff_s_m, "liftoff_t_s": self.liftoff_t_s}


# ---------------------------------------------------------------------------------------------- the files

def _has_wheels(gear: ET.Element) -> bool:
    return any((c.get("type") or "").upper() == "BOGEY" for c in gear.iter("contact"))


def _cg_x_in(mass_balance: ET.Element | None) -> float | None:
    if mass_balance is None:
        return None
    cg = next((loc for loc in mass_balance.findall("location") if loc.get("name") == "CG"), None)
    try:
        return location_in(cg, "x") if cg is not None else None
    except ValueError:          # a CG without its <x>: not decided, as with no CG
        return None


def engine_class(engines: Sequence[tuple[str, str, str]]) -> str:
    """The class by the engines: ``(engine file's root element, thruster's root element, pitch)`` each."""
    kinds = set()
    for engine, thruster, _ in engines:
        if engine == "turbine_engine":
            kinds.add("turboprop" if thruster == "propeller" else "jet")
        else:
            kinds.add(ENGINE_KINDS.get(engine, engine))
    if len(kinds) != 1:
        return "mixed"
    [kind] = kinds
    if kind == "piston":
        return {1: "piston single", 2: "piston twin"}.get(len(engines), "piston multi")
    return kind


def _engines_text(engines: Sequence[tuple[str, str, str]]) -> str:
    counts: dict[str, int] = {}
    for engine, _, _ in engines:
        counts[engine] = counts.get(engine, 0) + 1
    return " + ".join(f"{n} {kind}" for kind, n in counts.items())


def read_aircraft(folder: Path, root: Path = PACKAGE_ROOT) -> Flight | Skipped:
    """One package aircraft folder: the flight of it, or why it is not flown."""
    name = folder.name
    main = folder / f"{name}.xml"
    if not main.is_file():
        return Skipped(name, f"no {name}.xml in its folder")
    try:
        xml = ET.parse(main).getroot()
        if xml.tag != "fdm_config":
            return Skipped(name, f"not a JSBSim aircraft (root element `<{xml.tag}>`)")
        included = {what: parsed for what, _, parsed in included_files(main, root, xml)}
    except (ET.ParseError, ValueError) as exc:
        return Skipped(name, f"its files do not load ({str(exc).replace(str(root) + '/', '')})")
    propulsion = section(xml, included, "propulsion")
    gear = section(xml, included, "ground_reactions")
    missing = []
    if propulsion is None or not any(e.get("file") for e in propulsion.findall("engine")):
        missing.append("no `<propulsion>`" if propulsion is None else "no `<engine file>` in its `<propulsion>`")
    if gear is None or not _has_wheels(gear):
        missing.append("no `<ground_reactions>`" if gear is None else "no BOGEY contact in its `<ground_reactions>`")
    if missing:
        return Skipped(name, " and ".join(missing))
    try:
        engines = read_xml(main, root).engines
    except ValueError as exc:
        return Skipped(name, f"its files do not load ({str(exc).replace(str(root) + '/', '')})")
    assert gear is not None
    cg_x_in = _cg_x_in(section(xml, included, "mass_balance"))
    # the harness's own rule (harness.sim.model.gear), on the contacts it can stand on and the file's empty CG
    contacts = resting_contacts(read_xml(main, root).contacts)
    tail = cg_x_in is not None and tail_dragger(contacts, cg_x_in) is not None
    return Flight("aircraft", name, name, "tail-dragger" if tail else engine_class(engines), _engines_text(engines))


def package_aircraft(root: Path = PACKAGE_ROOT) -> tuple[list[Flight], list[Skipped]]:
    """Every folder of ``root/aircraft`` (sorted, case-insensitive): the flights, and the others with why."""
    folders = sorted((p for p in (Path(root) / "aircraft").iterdir() if p.is_dir()), key=lambda p: p.name.lower())
    return _split(read_aircraft(folder, Path(root)) for folder in folders)


def _split(got: Iterable[Flight | Skipped]) -> tuple[list[Flight], list[Skipped]]:
    flown: list[Flight] = []
    skipped: list[Skipped] = []
    for one in got:
        if isinstance(one, Flight):
            flown.append(one)
        else:
            skipped.append(one)
    return flown, skipped


def ic_height_agl_m(ic: ET.Element) -> float | None:
    """The initial condition's height above the terrain [m] (v1 and v2 files), or None where it gives none."""
    def length_ft(element: ET.Element | None) -> float | None:
        if element is None or element.text is None:
            return None
        return float(element.text) * units.INCHES_PER[(element.get("unit") or "FT").upper()] / 12.0

    position = ic.find("position")
    place = position if position is not None else ic
    agl = length_ft(place.find("altitudeAGL"))
    if place is ic and ic.find("altitude") is not None:
        agl = length_ft(ic.find("altitude"))   # v1: "altitude" is above the terrain, and it wins
    if agl is None:
        msl, elevation = length_ft(place.find("altitudeMSL")), length_ft(ic.find("elevation"))
        if msl is None:
            return None
        agl = msl - (elevation or 0.0)
    return agl * units.FT_M


def gives_throttle(script: ET.Element) -> bool:
    """An event of the script sets a throttle (``fcs/throttle-cmd-norm``, any engine) above 0."""
    for s in script.iter("set"):
        if (s.get("name") or "").startswith("fcs/throttle-cmd-norm"):
            try:
                if float(s.get("value") or 0.0) > 0.0:
                    return True
            except ValueError:
                continue
    return False


def read_script(path: Path, flown: dict[str, Flight], root: Path = PACKAGE_ROOT) -> Flight | Skipped:
    """One package script: the flight of it if it is a take-off, else why not."""
    try:
        xml = ET.parse(path).getroot()
    except ET.ParseError as exc:
        return Skipped(path.stem, f"malformed XML ({exc})")
    use = xml.find("use")
    aircraft = use.get("aircraft") if use is not None else None
    if xml.tag != "runscript" or use is None or not aircraft:
        return Skipped(path.stem, "no `<use aircraft>` (not a flight script)")
    if aircraft not in flown:
        return Skipped(path.stem, f"its aircraft {aircraft} is not flown")
    ic_path = Path(root) / "aircraft" / aircraft / f"{use.get('initialize') or ''}.xml"
    try:
        height = ic_height_agl_m(ET.parse(ic_path).getroot())
    except (OSError, ET.ParseError):
        return Skipped(path.stem, f"its initial condition {ic_path.name} does not load")
    if height is None or height > AIRBORNE_START_M:
        return Skipped(path.stem, "starts in the air", f"{height:.0f} m up" if height is not None else "")
    if not gives_throttle(xml):
        return Skipped(path.stem, "gives no throttle")
    a = flown[aircraft]
    return Flight("script", path.stem, aircraft, a.aircraft_class, a.engines)


def package_scripts(flown: Iterable[Flight], root: Path = PACKAGE_ROOT) -> tuple[list[Flight], list[Skipped]]:
    """Every ``root/scripts/*.xml`` (sorted): the take-off scripts, and the others with why."""
    by_name = {f.name: f for f in flown if f.kind == "aircraft"}
    paths = sorted((Path(root) / "scripts").glob("*.xml"), key=lambda p: p.name.lower())
    return _split(read_script(path, by_name, Path(root)) for path in paths)


def flights(root: Path = PACKAGE_ROOT) -> tuple[list[Flight], list[Skipped], list[Skipped]]:
    """The sweep's flights (aircraft, then scripts), the aircraft not flown, the scripts not flown."""
    aircraft, no_aircraft = package_aircraft(root)
    scripts, no_scripts = package_scripts(aircraft, root)
    return aircraft + scripts, no_aircraft, no_scripts


# --------------------------------------------------------------------------------------------- the runs

def verdict(exit_code: int | None, stderr: str, ds_b_pct: float | None, timeout_s: float = TIMEOUT_S) -> str:
    """One line for a run: it reconciles, or why not.

    Parameters
    ----------
    exit_code : the command's exit code; None if it was killed at the wall-clock limit
    stderr : everything it wrote on stderr
    ds_b_pct : the (b) reference ODE's distance against JSBSim's v_LOF crossing [%], or None/NaN
    timeout_s : the wall-clock limit it ran under [s]
    """
    if "Traceback" in stderr:
        return TRACEBACK          # never a reason: the command must say one line, not crash
    if exit_code is None:
        return f"no answer within the wall-clock limit of {timeout_s:g} s"
    if exit_code != 0:
        lines = [line.strip() for line in stderr.splitlines() if line.strip()]
        if not lines:
            return f"exit {exit_code} with nothing on stderr" if exit_code > 0 else f"killed by signal {-exit_code}"
        return lines[-1].removeprefix("harness compare: ")
    if ds_b_pct is None or not math.isfinite(ds_b_pct):
        return "exit 0, but compare.json has no (b) reference ODE"
    if abs(ds_b_pct) <= TOLERANCE_PCT:
        return f"reconciles ((b) ODE {ds_b_pct:+.2f} %)"
    return f"does not reconcile: (b) ODE {ds_b_pct:+.2f} % from JSBSim's v_LOF crossing (beyond {TOLERANCE_PCT:g} %)"


def _read_json(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def read_back(folder: Path) -> tuple[float, float, float]:
    """``(ds of (b)'s reference ODE [%], lift-off distance [m], lift-off time [s])`` from a run's files (NaN: none)."""
    ds = s = t = math.nan
    compared = _read_json(folder / "compare.json") or {}
    for row in compared.get("methods", []):
        if row.get("method") == "ode" and row.get("thrust_model") == "jsbsim":
            ds = row.get("ds_vs_crossing_pct")
            ds = math.nan if ds is None else float(ds)
    liftoff = (_read_json(folder / "events.json") or {}).get("liftoff")
    if liftoff:
        s, t = float(liftoff["s_m"]), float(liftoff["t_s"])
    return ds, s, t


#: the command line of ``harness`` in a fresh interpreter (the project may not be on PATH as ``harness``)
_HARNESS = [sys.executable, "-c", "import sys; from harness.cli import main; sys.exit(main(sys.argv[1:]))"]


def fly(flight: Flight, out_dir: Path, timeout_s: float = TIMEOUT_S, root: Path = PACKAGE_ROOT) -> Outcome:
    """``harness compare`` of one flight in its own process, into ``out_dir/flight.folder`` (emptied first)."""
    folder = Path(out_dir) / flight.folder
    if folder.exists():
        shutil.rmtree(folder)     # a failed run writes nothing: old files must not answer for it
    cmd = [*_HARNESS, "compare", *flight.arguments(root), "--out", str(folder)]
    # its own session, so that at the limit its worker process goes with it
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        stdout, stderr = proc.communicate(timeout=timeout_s)
        code: int | None = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        stdout, stderr = proc.communicate()
        code = None
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "stdout.txt").write_text(stdout)
    (folder / "stderr.txt").write_text(stderr)
    ds, s, t = read_back(folder)
    return Outcome(flight, code, verdict(code, stderr, ds, timeout_s), ds, s, t)


def sweep(todo: Sequence[Flight], out_dir: Path, parallel: int = PARALLEL, timeout_s: float = TIMEOUT_S,
          root: Path = PACKAGE_ROOT, progress: bool = False) -> list[Outcome]:
    """Every flight, ``parallel`` at a time; the outcomes in the order of ``todo``."""
    def one(flight: Flight) -> Outcome:
        got = fly(flight, out_dir, timeout_s, root)
        if progress:
            print(f"{flight.folder:<28} exit {got.exit_code}  {got.verdict}", flush=True)
        return got

    with ThreadPoolExecutor(max_workers=parallel) as pool:
        return list(pool.map(one, todo))


def table(outcomes: Iterable[Outcome]) -> pd.DataFrame:
    frame = pd.DataFrame([o.row() for o in outcomes], columns=COLUMNS)
    frame["exit_code"] = frame["exit_code"].astype("Int64")   # a run killed at the limit has none
    return frame


def write_table(outcomes: Iterable[Outcome], path: Path = CSV_PATH) -> pd.DataFrame:
    frame = table(outcomes)
    output.write_csv(path, frame)
    return frame


def read_table(path: Path = CSV_PATH) -> pd.DataFrame:
    return pd.read_csv(path, dtype={"kind": str, "name": str, "aircraft": str, "class": str, "engines": str,
                                    "verdict": str, "exit_code": "Int64"}, keep_default_na=False,
                       na_values={c: [""] for c in ("ds_b_pct", "liftoff_s_m", "liftoff_t_s")})


# -------------------------------------------------------------------------------------------- the block

def _number(x: float, digits: int) -> str:
    return f"{x:.{digits}f}" if math.isfinite(x) else "-"


def _cell(text: str) -> str:
    """A table cell of Markdown: no column bar, and no ``<`` that would start an HTML tag."""
    return text.replace("|", "/").replace("<", "&lt;")


def _grouped(skipped: Iterable[Skipped]) -> str:
    by_reason: dict[str, list[str]] = {}
    for s in skipped:
        by_reason.setdefault(s.reason, []).append(f"{s.name} ({s.detail})" if s.detail else s.name)
    return "; ".join(f"{reason}: {', '.join(names)}" for reason, names in by_reason.items())


def render(frame: pd.DataFrame, no_aircraft: Iterable[Skipped], no_scripts: Iterable[Skipped]) -> str:
    """The docs' table: the table of ``frame`` (``read_table``) and what was not flown, from the files."""
    lines = []
    for kind, head in (("aircraft", "| aircraft | class | engines | exit | verdict | lift-off s [m] | t [s] |"),
                       ("script", "| script | aircraft | class | exit | verdict | lift-off s [m] | t [s] |")):
        rows = frame[frame["kind"] == kind]
        good = sum(v.startswith("reconciles") for v in rows["verdict"])
        lines += [f"{kind.capitalize()}: {good} of {len(rows)} reconcile.", "", head,
                  "|" + "---|" * head.count(" | ") + "---|"]
        for r in rows.to_dict("records"):
            code = "-" if pd.isna(r["exit_code"]) else str(r["exit_code"])
            first = (f"{r['name']} | {r['class']} | {r['engines']}" if kind == "aircraft"
                     else f"{r['name']} | {r['aircraft']} | {r['class']}")
            lines.append(f"| {first} | {code} | {_cell(r['verdict'])} | {_number(r['liftoff_s_m'], 1)} "
                         f"| {_number(r['liftoff_t_s'], 2)} |")
        lines.append("")
    lines += [f"Aircraft not flown, as their files say: {_grouped(no_aircraft)}.", "",
              f"Scripts not flown, as their files say: {_grouped(no_scripts)}."]
    return "\n".join(lines)


# ----------------------------------------------------------------------------------------- command line

def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m harness.survey.package_sweep",
                                     description="every jsbsim package aircraft and take-off script through "
                                                 "harness compare, as a table")
    parser.add_argument("--out", default="results/package", help="folder of the runs' files (DIR/NAME)")
    parser.add_argument("--csv", default=str(CSV_PATH), help="the table (default results/package_sweep.csv)")
    parser.add_argument("--parallel", type=int, default=PARALLEL, help="runs at once")
    parser.add_argument("--timeout-s", type=float, default=TIMEOUT_S, help="wall-clock limit of one run [s]")
    parser.add_argument("--only", nargs="+", metavar="NAME", help="fly only these (aircraft or script stems)")
    args = parser.parse_args(argv)
    todo, no_aircraft, no_scripts = flights()
    if args.only:
        todo = [f for f in todo if f.name in args.only]
    start = time.perf_counter()
    outcomes = sweep(todo, Path(args.out), args.parallel, args.timeout_s, progress=True)
    frame = table(outcomes) if args.only else write_table(outcomes, Path(args.csv))
    print(f"\n{len(outcomes)} runs in {time.perf_counter() - start:.0f} s"
          + ("" if args.only else f"; written: {args.csv}") + "\n")
    print(render(frame, no_aircraft, no_scripts))
    return 1 if any(o.verdict == TRACEBACK for o in outcomes) else 0


if __name__ == "__main__":
    sys.exit(main())

