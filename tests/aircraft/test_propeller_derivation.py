"""The propeller tables of c172_roll and c172m come from the derivation script that ships beside them.

engine/prop_bem.py (blade element / momentum) must regenerate
prop_DTM7553.xml exactly, so the file's C_THRUST(J) and C_POWER(J) have a traceable origin.
"""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ENGINES = Path(__file__).resolve().parents[2] / "engine"


@pytest.mark.slow
def test_prop_bem_regenerates_the_propeller_file(tmp_path):
    out = tmp_path / "prop.xml"
    ct_factor = re.search(r"<ct_factor>\s*([0-9.]+)\s*</ct_factor>",
                          (ENGINES / "prop_DTM7553.xml").read_text()).group(1)
    subprocess.run([sys.executable, str(ENGINES / "prop_bem.py"), "1.0", str(out), ct_factor], check=True,
                   capture_output=True, cwd=tmp_path)
    assert out.read_text() == (ENGINES / "prop_DTM7553.xml").read_text()
