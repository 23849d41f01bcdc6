"""Calling a compiled kernel many times from Python with arguments of unchanging types.

numba's dispatcher works out the type of every argument on every call; for the tree and the collision
data (namedtuples of 16 and 15 arrays) that costs ~45 us a call, more than a batch of 32 samples takes in
the kernel (``analysis/bench_kernels.py --dispatch``). A ``BoundKernel`` skips it: it calls the compiled
entry point for its arguments' kinds (each array's dtype, dimensions, contiguity and writability, inside
tuples too; each other argument's Python type), found once per process (the first call with those kinds
goes through the dispatcher, compiling if need be). Between calls it remembers the tuples it was given:
the same tuple objects again (one run's tree and collision data) need no look at their arrays.
"""

from __future__ import annotations

import numpy as np

__all__ = ["BoundKernel"]

_ENTRIES: dict = {}  # (dispatcher, kinds of the arguments) -> the compiled entry point


def _kind(a, deep: bool):
    t = type(a)
    if t is np.ndarray:
        f = a.flags
        return (a.dtype.num, a.ndim, f.c_contiguous, f.writeable)
    if isinstance(a, tuple):
        return (t, tuple(_kind(x, True) for x in a)) if deep else id(a)
    return t


class BoundKernel:
    """``fn`` (a numba dispatcher) called through its compiled entry point for the arguments' kinds. Make
    one per run (it is not meant to be shared between threads)."""

    __slots__ = ("fn", "_entry", "_kinds", "_tuples")

    def __init__(self, fn) -> None:
        self.fn = fn
        self._entry = None
        self._kinds = None
        self._tuples = ()  # keeps the tuples whose ids ``_kinds`` holds alive

    def __call__(self, *args):
        shallow = tuple(_kind(a, False) for a in args)
        if self._entry is not None and shallow == self._kinds:
            return self._entry(*args)
        key = (self.fn, tuple(_kind(a, True) for a in args))
        entry = _ENTRIES.get(key)
        if entry is None:
            out = self.fn(*args)
            compiled = self.fn.overloads.get(tuple(self.fn.typeof_pyval(a) for a in args))
            if compiled is None:  # numba converted an argument: leave such calls to the dispatcher
                return out
            _ENTRIES[key] = compiled.entry_point
        self._entry, self._kinds = _ENTRIES[key], shallow
        self._tuples = tuple(a for a in args if isinstance(a, tuple))
        return out if entry is None else entry(*args)
