"""Take-off performance validation: JSBSim take-offs reconciled with the hand methods of the reference document.

The public API (``harness.api``, re-exported here): ``hand``, ``fly``, ``compare``, ``whatif``, ``limit``,
``validate``, ``calibrate``, ``write_report`` and what they return (``Run``, ``Comparison``, ``WhatIf``,
``Limit``, ``Validation``, ``Calibrated``). The hand methods themselves are ``analytic`` (pure numpy/scipy, no
JSBSim). Everything else under ``harness`` is internal and may change between releases.

>>> import harness
>>> run = harness.fly("c172m", mass_kg=1043, oat_c=30, pressure_altitude_m=1500)   # doctest: +SKIP
>>> harness.compare(run).methods("jsbsim")[["s_m", "ds_vs_crossing_pct"]]           # doctest: +SKIP
"""
from harness._version import __version__ as __version__
from harness.api import (
    Calibrated,
    Comparison,
    Limit,
    Run,
    Validation,
    WhatIf,
    calibrate,
    compare,
    fly,
    hand,
    limit,
    validate,
    whatif,
    write_report,
)

__all__ = ["Calibrated", "Comparison", "Limit", "Run", "Validation", "WhatIf", "calibrate", "compare", "fly", "hand",
           "limit", "validate", "whatif", "write_report"]
