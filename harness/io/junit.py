"""JUnit XML, the report format CI systems show natively: one ``<testcase>`` per check."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Sequence
from pathlib import Path
from typing import Protocol

from harness.io.output import atomic_write_bytes


class Check(Protocol):
    """What a testcase reads of a check (``harness.regression.nightly.Check``, a floor above io)."""

    kind: str
    group: str
    case: str
    name: str
    ok: bool
    message: str
    skipped: str


def junit_xml(checks: Sequence[Check], suite_name: str = "harness nightly", time_s: float = 0.0) -> bytes:
    """The XML of a list of ``harness.regression.nightly.Check`` (bytes).

    A testcase is named by the case and the figure; its class is ``nightly.<group>.<kind>``.
    A failed check carries baseline, now and tolerance in its message; a known failure is
    ``<skipped>`` with the reason it is known.
    """
    failures = sum(1 for c in checks if not c.ok and not c.skipped)
    skipped = sum(1 for c in checks if not c.ok and c.skipped)
    root = ET.Element("testsuites", name=suite_name, tests=str(len(checks)), failures=str(failures),
                      errors="0", skipped=str(skipped), time=f"{time_s:.1f}")
    suite = ET.SubElement(root, "testsuite", name=suite_name, tests=str(len(checks)), failures=str(failures),
                          errors="0", skipped=str(skipped), time=f"{time_s:.1f}")
    for c in checks:
        case = ET.SubElement(suite, "testcase", classname=f"nightly.{c.group}.{c.kind}", name=f"{c.case}: {c.name}",
                             time="0")
        if c.ok:
            continue
        if c.skipped:
            ET.SubElement(case, "skipped", message=f"known: {c.skipped}").text = c.message
        else:
            ET.SubElement(case, "failure", message=c.message, type=c.kind).text = c.message
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True) + b"\n"


def write_junit(path: str | Path, checks: Sequence[Check], time_s: float = 0.0) -> None:
    atomic_write_bytes(path, junit_xml(checks, time_s=time_s))
