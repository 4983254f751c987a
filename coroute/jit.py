"""Numba's ``njit`` when numba is installed, else a no-op decorator (same results, slower).

Solver kernels (toursplit's split and ruin-and-recreate, exact's pricing) are tight scalar
loops over arrays: numba runs them 50-100x faster than CPython. Nothing in ``import
coroute`` imports this module; solvers that do stay correct without numba, so it is a
speed dependency, never a correctness one.
"""

from __future__ import annotations

try:  # pragma: no cover - exercised by whichever environment runs the tests
    from numba import njit as _numba_njit

    HAVE_NUMBA = True

    def njit(func):
        """Compile ``func`` in nopython mode, caching the machine code on disk."""
        return _numba_njit(cache=True, nogil=True)(func)

except ImportError:  # pragma: no cover
    HAVE_NUMBA = False

    def njit(func):
        """Numba is absent: run ``func`` as plain Python."""
        return func
