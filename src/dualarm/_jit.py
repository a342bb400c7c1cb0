"""The one switch between the readable model and its compiled fast path.

Every model kernel is decorated with :func:`kernel`. With numba installed the very same function
is compiled (``numba.njit``, cached on disk); the plain Python function stays reachable as
``f.py_func``. Set ``DUALARM_NO_JIT=1`` to run everything as plain Python (slow, for debugging).
There is no second hand-written copy of the model.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import TypeVar

F = TypeVar("F", bound=Callable)

try:  # pragma: no cover - exercised through the environment
    import numba as _numba
except ImportError:  # pragma: no cover
    _numba = None

JIT_ENABLED: bool = _numba is not None and os.environ.get("DUALARM_NO_JIT", "0") != "1"


def kernel(fn: F) -> F:
    """Compile ``fn`` with ``numba.njit(cache=True)`` when the JIT is enabled, else return it as is."""
    if not JIT_ENABLED:
        return fn
    return _numba.njit(cache=True)(fn)  # type: ignore[return-value]
