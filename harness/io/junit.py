"""JUnit XML, the report format CI systems show natively: one ``<testcase>`` per check."""
import xml.etree.ElementTree as ET

from harness.io.output import atomic_write_bytes


def junit_xml(checks, suite_name="harness nightly", time_s=0.0):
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


def write_junit(path, checks, time_s=0.0):
    atomic_write_bytes(path, junit_xml(checks, time_s=time_s))
