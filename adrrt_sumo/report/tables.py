"""Tables as text for the markdown reports."""

from __future__ import annotations

import math

import pandas as pd

__all__ = ["markdown_table"]


def markdown_table(df: pd.DataFrame) -> str:
    """A pipe table (pandas' own needs the optional tabulate package)."""
    def cell(v):
        if isinstance(v, float):
            return "-" if math.isnan(v) else f"{v:g}"
        return str(v)

    lines = ["| " + " | ".join(map(str, df.columns)) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join(lines)
