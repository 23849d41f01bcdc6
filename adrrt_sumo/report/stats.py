"""Summary statistics shared by the reports."""

from __future__ import annotations

import math

import pandas as pd

__all__ = ["ci95"]


def ci95(values) -> tuple[float, float, float]:
    """Mean and a 95 % interval of the mean (normal approximation, 1.96 standard errors); NaNs ignored,
    a single value has a zero-width interval, none gives NaNs.

    >>> [round(x, 4) for x in ci95([1.0, 2.0, 3.0, None])]
    [2.0, 0.8684, 3.1316]
    """
    v = pd.Series(values, dtype=float).dropna()
    if len(v) == 0:
        return math.nan, math.nan, math.nan
    m = float(v.mean())
    half = 1.96 * float(v.std(ddof=1)) / math.sqrt(len(v)) if len(v) > 1 else 0.0
    return m, m - half, m + half
