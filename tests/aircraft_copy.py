"""A user's own copy of the project's aircraft folders, with c172m's C_D0 changed: what ``--aircraft-root``
flies in the tests that need a model of one's own to differ from the project's."""
import shutil
from pathlib import Path

from harness.sim.paths import JSBSIM_ROOT

#: c172m's zero-lift drag as aircraft/c172m/c172m.xml sets it
C172M_CD0_LINE = '<property value="0.031">   aero/polar/cd0 </property>'


def with_c172m_cd0(folder: Path, cd0: float) -> Path:
    """The project's ``aircraft/`` copied to ``folder``, c172m's C_D0 there set to ``cd0``: ``folder``."""
    shutil.copytree(JSBSIM_ROOT / "aircraft", folder)
    xml = folder / "c172m" / "c172m.xml"
    text = xml.read_text()
    assert C172M_CD0_LINE in text
    xml.write_text(text.replace(C172M_CD0_LINE, f'<property value="{cd0:g}">   aero/polar/cd0 </property>'))
    return folder
