"""How a band of errors reads, in a table's cell or a sentence: "-1.2 to +3.4", one place for every section."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

#: a band with no number in it (no case flown, no lift-off)
NOT_FLOWN = "-"


def band(lo: float, hi: float, digits: int = 1, missing: str = NOT_FLOWN) -> str:
    """``lo`` to ``hi``, signed: "-1.2 to +3.4"; ``missing`` where ``lo`` is not a number."""
    return missing if not np.isfinite(lo) else f"{lo:+.{digits}f} to {hi:+.{digits}f}"


def band_text(values: ArrayLike, digits: int = 1) -> str:
    """The band of ``values`` (NaN and inf left out), or ``NOT_FLOWN`` if none is left."""
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    if not len(finite):
        return NOT_FLOWN
    return band(finite.min(), finite.max(), digits)


def span_pct(values: ArrayLike) -> str:
    """The band of errors in % in a sentence: "-1.2 to +3.4 %" (NaN ignored)."""
    return f"{band_text(values)} %"
