"""Summary statistics shared by the reports."""

from __future__ import annotations

import math

import pandas as pd

__all__ = ["ci95", "t95", "wilson95", "mean_ci95_clipped"]


def wilson95(successes: int, n: int) -> tuple[float, float, float]:
    """Share and Wilson's 95 % score interval of ``successes`` out of ``n`` (stays inside [0, 1], and is
    not zero-width at 0 or n, unlike the normal approximation); NaNs for n = 0.

    >>> [round(x, 4) for x in wilson95(5, 5)]
    [1.0, 0.5655, 1.0]
    """
    if n <= 0:
        return math.nan, math.nan, math.nan
    z = 1.959963984540054
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return p, max(0.0, centre - half), min(1.0, centre + half)

# two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom (tables, 3 decimals)
_T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
        2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
        2.045, 2.042)
_Z975 = 1.959963984540054


def t95(dof: int) -> float:
    """The factor of the standard error for a two-sided 95 % interval with ``dof`` degrees of freedom:
    the table up to 30, beyond it the Cornish-Fisher expansion of t in 1/dof around the normal quantile
    (four terms: within 1e-5 of the exact quantile from 30 degrees of freedom on).

    >>> t95(5), round(t95(30), 3), round(t95(60), 3), round(t95(120), 3), round(t95(10 ** 6), 3)
    (2.571, 2.042, 2.0, 1.98, 1.96)
    """
    if dof < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {dof}")
    if dof <= len(_T95):
        return _T95[dof - 1]
    z, v = _Z975, float(dof)
    g1 = (z ** 3 + z) / 4
    g2 = (5 * z ** 5 + 16 * z ** 3 + 3 * z) / 96
    g3 = (3 * z ** 7 + 19 * z ** 5 + 17 * z ** 3 - 15 * z) / 384
    g4 = (79 * z ** 9 + 776 * z ** 7 + 1482 * z ** 5 - 1920 * z ** 3 - 945 * z) / 92160
    return z + g1 / v + g2 / v ** 2 + g3 / v ** 3 + g4 / v ** 4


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


def mean_ci95_clipped(values) -> tuple[float, float, float]:
    """``ci95`` for metrics that are never negative: the interval clipped at 0, and none (NaNs) from
    fewer than two values.

    >>> [round(x, 3) for x in mean_ci95_clipped([1.0, 2.0, 3.0])]
    [2.0, 0.0, 4.484]
    """
    m, lo, hi = ci95(values)
    if pd.Series(values, dtype=float).notna().sum() < 2:
        return m, math.nan, math.nan
    return m, max(lo, 0.0), max(hi, 0.0)
