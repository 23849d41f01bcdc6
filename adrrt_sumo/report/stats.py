"""Summary statistics shared by the reports."""

from __future__ import annotations

import math

import pandas as pd

__all__ = ["ci95", "t95"]

# two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom (beyond: within 2 % of 1.96)
_T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
        2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
        2.045, 2.042)


def t95(dof: int) -> float:
    """The factor of the standard error for a two-sided 95 % interval with ``dof`` degrees of freedom."""
    return _T95[dof - 1] if dof <= len(_T95) else 1.96


def ci95(values) -> tuple[float, float, float]:
    """Mean and a 95 % interval of the mean (Student's t over the n values, as a handful of seeds
    needs: with 5 the half-width is 2.78 standard errors, not 1.96); NaNs ignored, a single value has a
    zero-width interval, none gives NaNs.

    >>> [round(x, 4) for x in ci95([1.0, 2.0, 3.0, None])]
    [2.0, -0.4843, 4.4843]
    """
    v = pd.Series(values, dtype=float).dropna()
    if len(v) == 0:
        return math.nan, math.nan, math.nan
    m = float(v.mean())
    half = t95(len(v) - 1) * float(v.std(ddof=1)) / math.sqrt(len(v)) if len(v) > 1 else 0.0
    return m, m - half, m + half
