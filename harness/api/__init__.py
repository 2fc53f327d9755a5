"""The harness from Python: the functions the commands are built on, with the names a user imports.

``import harness`` gives them (``harness.__all__``). Each takes the case keys of ``harness keys`` as keyword
arguments, SI with the unit in the name (``mass_kg=1043``, ``pressure_altitude_m=1500``, ``oat_c=30``,
``surface="grass"``), and returns a dataclass or a DataFrame whose columns carry their units the same way.

=====================  ==================================================================================
``hand(**case)``       every hand method of the reference document on one case (no JSBSim)
``fly(aircraft, ...)``  one JSBSim take-off: a ``Run`` (events, run checks, time history, ``plot()``)
``compare(run)``       that take-off against every hand method, (a) the document's aeroplane and (b) the
                       run's own: a ``Comparison``
``whatif(grid, ...)``  a grid (or a sample) of take-offs against the hand methods: a ``WhatIf``
``limit(...)``         the largest mass (or altitude, OAT, tailwind) a runway allows: a ``Limit``
``validate(...)``      an aircraft over a flight manual's take-off charts and climb tables: a ``Validation``
``calibrate(...)``     a base aircraft calibrated on one row of its manual's chart: a ``Calibrated`` folder
``write_report(out)``  the reconciliation report of the default case matrix, written to ``out`` (named
                       so because ``harness.report`` is the package of its sections)
``register_method(f)``  a hand method of your own beside the document's, in every table and figure after
=====================  ==================================================================================

Hand methods that installed packages publish (the entry-point group ``takeoff_harness.methods``) are
registered when this module loads; one that cannot be loaded is a warning naming it.

Errors: a bad input raises ``ValueError`` naming the key and the reason (the commands' exit 2); JSBSim
failing a run raises ``RuntimeError`` (exit 1). A take-off that flew but did not lift off is no error: its
``Run.status`` says why.
"""
from __future__ import annotations

from harness.api.manual import Calibrated, calibrate, validate
from harness.api.many import Limit, WhatIf, limit, whatif
from harness.api.methods import hand, in_units, register_method, unregister_method
from harness.api.reporting import write_report
from harness.api.takeoff import Comparison, Run, compare, fly
from harness.studies.validation import Validation

__all__ = ["Calibrated", "Comparison", "Limit", "Run", "Validation", "WhatIf", "calibrate", "compare", "fly", "hand",
           "in_units", "limit", "register_method", "unregister_method", "validate", "whatif", "write_report"]
