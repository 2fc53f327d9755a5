"""Properties a model reads that no part of it defines: its simulator host's, defined by the harness.

A model written for FlightGear reads properties its host sets (dr1's and fokker100's
``/sim/model/pushback/position-norm``, fokker50's ``/controls/engines/engine/throttle``), or names one
nothing defines (L17's ``fcs/flaps-pos-deg`` beside its ``fcs/flap-pos-deg``). JSBSim binds such a
reference late and throws "The property ... does not exist" at the first ``run_ic``, which would end
the run. The harness defines each instead, at its neutral value, and every run says which it defined
(``RunResult.host_properties``, run.json, the summary's last line).

How they are found, up front: every property name the model's files read (component inputs, test
conditions, function operands, gains; ``reads``) that the loaded model's property tree lacks
(``find``). Should JSBSim still name one at ``run_ic`` (a reference the scan does not see),
``run_ic`` defines it and tries again, a bounded number of times.

The neutral value is 0 (a switch not thrown, a force not applied, wings not folded), except:

- a property that divides (the second operand of a ``<quotient>``): 1, since 0 would make the
  quotient infinite (f104's ``systems/radar/range``);
- a property from which a component computes a control the harness sets (fokker50's EEC writes
  ``fcs/throttle-cmd-norm`` = multiplier x host throttle, every step, over what the script set):
  the harness's setting of that control is written into the host property as well
  (``HostProperty.carries``; ``harness.sim.flight.xmlprep.mirror_controls``), so that the harness's throttle
  drives the model as its host's would. Its value until the script first sets it is 0.
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import jsbsim

from harness.sim.model.aircraft_xml import included_files

#: a property path: segments of letters, digits, ``_-.`` and an optional index, joined by "/", at least two
_SEGMENT = r"[A-Za-z_](?:[\w\-.]*[\w\-])?(?:\[\d+\])?"
PROPERTY_TOKEN = re.compile(rf"-?(/?{_SEGMENT}(?:/{_SEGMENT})+)")
#: JSBSim's message for a late-bound reference that found nothing
MISSING_MESSAGE = re.compile(r"The property (\S+) does not exist")
#: elements whose text is prose, not property names
PROSE = frozenset({"fileheader", "description", "documentation", "limitation", "note", "comment"})
#: how many properties ``run_ic`` defines from JSBSim's own error before it gives up
RETRY_LIMIT = 20
NEUTRAL_WHY = "neutral: nothing in the model sets it"
DIVISOR_WHY = "1, not 0: it divides (a <quotient>'s divisor), and 0 would make the quotient infinite"
CONTROL_WHY = "the take-off script sets it; nothing in this model has it or reads it"


def normalized(name: str) -> str:
    """A property's name as JSBSim resolves it: no leading "/", ``[0]`` dropped (``engine[0]`` is ``engine``)."""
    return name.strip().lstrip("/").replace("[0]", "")


@dataclass(frozen=True)
class HostProperty:
    """A property the harness defines for a model that reads it and has none.

    Parameters
    ----------
    name : as the model spells it (``/controls/engines/engine/throttle``)
    value : the value it is defined at [the model's unit of it; neutral]
    why : why that value
    carries : the control the harness sets that a component computes from it, whose setting is
        written here too (None: none)
    """

    name: str
    value: float
    why: str
    carries: str | None = None

    def as_dict(self) -> dict[str, object]:
        return {"value": self.value, "why": self.why, "carries": self.carries}


@dataclass(frozen=True)
class Reads:
    """What a model's files read: the names (each as first spelled), and for some of them how.

    ``divisors``: names read as a ``<quotient>``'s divisor; ``feeds``: name -> the outputs of the
    components that read it (both normalized).
    """

    names: tuple[str, ...]
    divisors: frozenset[str]
    feeds: Mapping[str, frozenset[str]]


def _tokens(text: str | None) -> list[str]:
    return [m.group(1) for word in (text or "").split() if (m := PROPERTY_TOKEN.fullmatch(word))]


def _read_by(element: ET.Element) -> list[str]:
    """The property names ``element`` and everything under it read (prose and file outputs skipped)."""
    if element.tag in PROSE or (element.tag == "output" and len(element)):
        return []       # an <output> with children is a file output, not a component's output property
    found = [] if element.tag == "output" else _tokens(element.text)
    found += _tokens(element.get("value"))        # a <test value="prop">, a <default value="prop">
    for child in element:
        found += _read_by(child)
    return found


def _component_outputs(element: ET.Element) -> frozenset[str]:
    return frozenset(normalized(o.text) for o in element.findall("output")
                     if not len(o) and o.text and o.text.strip())


def reads(roots: Iterable[ET.Element]) -> Reads:
    """Every property name the parsed files ``roots`` read, in file order, each once."""
    names: dict[str, str] = {}
    divisors: set[str] = set()
    feeds: dict[str, set[str]] = {}
    for root in roots:
        for name in _read_by(root):
            names.setdefault(normalized(name), name)
        for quotient in root.iter("quotient"):
            for operand in list(quotient)[1:]:
                divisors.update(normalized(n) for n in _read_by(operand))
        for component in root.iter():
            outputs = _component_outputs(component)
            if outputs:
                for name in _read_by(component):
                    feeds.setdefault(normalized(name), set()).update(outputs)
    return Reads(tuple(names.values()), frozenset(divisors), {k: frozenset(v) for k, v in feeds.items()})


def merged(*parts: Reads) -> Reads:
    """The reads of several sets of files as one (a model's and a user's script's)."""
    names = dict.fromkeys(n for part in parts for n in part.names)
    feeds: dict[str, frozenset[str]] = {}
    for part in parts:
        for name, outputs in part.feeds.items():
            feeds[name] = feeds.get(name, frozenset()) | outputs
    return Reads(tuple(names), frozenset().union(*(p.divisors for p in parts)), feeds)


@lru_cache(maxsize=64)
def _model_reads(aircraft_file: Path, jsbsim_root: Path, mtime_ns: int) -> Reads:
    roots = [ET.parse(aircraft_file).getroot()] + [root for _, _, root in included_files(aircraft_file, jsbsim_root)]
    return reads(roots)


def model_reads(aircraft_file: str | Path, jsbsim_root: str | Path) -> Reads:
    """``reads`` of an aircraft file and every file it includes (``harness.sim.model.aircraft_xml.included_files``)."""
    path = Path(aircraft_file)
    return _model_reads(path, Path(jsbsim_root), path.stat().st_mtime_ns)


def _exists(pm: jsbsim.FGPropertyManager, name: str) -> bool:
    try:
        return bool(pm.hasNode(name))
    except Exception:   # any error: a name JSBSim cannot parse is not one it holds
        return False


def find(fdm: jsbsim.FGFDMExec, model: Reads, controls: Iterable[str] = ()) -> dict[str, HostProperty]:
    """The properties ``model`` reads that the loaded ``fdm`` lacks, each at its neutral value.

    ``controls``: the properties the harness sets (its script's ``<set>`` names); a missing property
    that a component computing one of them reads carries it (``HostProperty.carries``). A control the model
    lacks is defined too (JSBSim refuses a ``<set>`` of a property no part of the model has: an electric or
    a rocket engine has no starter and no magnetos).
    """
    pm = fdm.get_property_manager()
    wanted = {normalized(c): c for c in controls}
    out: dict[str, HostProperty] = {}
    for name in model.names:
        if _exists(pm, name):
            continue
        key = normalized(name)
        carried = sorted(wanted[o] for o in model.feeds.get(key, ()) if o in wanted)
        if carried:
            out[name] = HostProperty(name, 0.0, f"carries {carried[0]}: a component of the model computes that "
                                                f"control from it, so the harness's setting of it is written here "
                                                "too (0 until then)", carried[0])
        elif key in model.divisors:
            out[name] = HostProperty(name, 1.0, DIVISOR_WHY)
        else:
            out[name] = HostProperty(name, 0.0, NEUTRAL_WHY)
    for name in dict.fromkeys(controls):
        if name not in out and not _exists(pm, name):
            out[name] = HostProperty(name, 0.0, CONTROL_WHY)
    return out


def define(fdm: jsbsim.FGFDMExec, host: Mapping[str, HostProperty]) -> None:
    """Set each host property on ``fdm`` at its value (JSBSim creates a property on its first set)."""
    for prop in host.values():
        fdm[prop.name] = prop.value


def run_ic(fdm: jsbsim.FGFDMExec, host: dict[str, HostProperty]) -> None:
    """``fdm.run_ic()``; where JSBSim names a property that does not exist, it is defined at 0, added to
    ``host`` and ``run_ic`` tried again, at most ``RETRY_LIMIT`` times (then JSBSim's error stands)."""
    for _ in range(RETRY_LIMIT):
        try:
            fdm.run_ic()
            return
        except jsbsim.BaseError as exc:
            missing = MISSING_MESSAGE.search(str(exc))
            if missing is None or missing.group(1) in host:
                raise
            name = missing.group(1)
            host[name] = HostProperty(name, 0.0, NEUTRAL_WHY + " (named by JSBSim's error at run_ic)")
            fdm[name] = 0.0
    fdm.run_ic()
