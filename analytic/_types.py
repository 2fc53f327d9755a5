"""Type aliases of the hand methods: annotations only, nothing here takes part in the numerics.

Every method broadcasts: a quantity is a Python float for a single case (the ODE's right-hand
side keeps floats, they are fast) or a float array for a sweep, and the two mix freely.
Arguments that a function passes through ``np.asarray`` first are annotated
``numpy.typing.ArrayLike`` (lists and tuples too); those it computes with as given are
``FloatOrArray``. Where a function has a float fast path (``isinstance(x, float)``) it says
``float | ArrayLike``: mypy does not narrow ``ArrayLike`` (whose scalars are ``complex``) to a float.
"""
from typing import TypeAlias

import numpy as np
from numpy.typing import NDArray

#: a float array, as ``np.asarray(x, dtype=float)`` gives it
FloatArray: TypeAlias = NDArray[np.float64]

#: a quantity that broadcasts: a float (``np.float64`` is one) for one case, an array for a sweep
FloatOrArray: TypeAlias = float | FloatArray
