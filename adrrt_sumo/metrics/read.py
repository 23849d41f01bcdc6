"""A run's ``summary.json`` read back as its dataclass: a ``RunSummary`` (one ego) or a ``FleetSummary``."""

from __future__ import annotations

import json
import os
from dataclasses import MISSING, fields
from pathlib import Path
from typing import Any

from adrrt_sumo.errors import ScenarioError
from adrrt_sumo.metrics.fleet import FleetSummary
from adrrt_sumo.metrics.summary import RunSummary

__all__ = ["summary_of", "read_summary"]


def summary_of(data: dict[str, Any]) -> RunSummary | FleetSummary:
    """The summary dataclass of a ``summary.json``'s content (unknown keys ignored: a newer version's)."""
    cls = FleetSummary if data.get("kind") == "fleet" or ("automated" in data and "share" in data) else RunSummary
    names = {f.name for f in fields(cls)}
    needed = [f.name for f in fields(cls) if f.default is MISSING and f.default_factory is MISSING]
    missing = [n for n in needed if n not in data]
    if missing:
        raise ScenarioError(f"not a run's summary: no {', '.join(missing)}")
    return cls(**{k: v for k, v in data.items() if k in names})


def read_summary(path: str | os.PathLike[str]) -> RunSummary | FleetSummary:
    """``summary.json`` at ``path`` as its dataclass; a file that is not one raises ``ScenarioError``
    naming it."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ScenarioError(f"{path} is not a readable run summary ({type(exc).__name__})") from None
    if not isinstance(data, dict):
        raise ScenarioError(f"{path} is not a run's summary (not a JSON object)")
    try:
        return summary_of(data)
    except ScenarioError as exc:
        raise ScenarioError(f"{path} is {exc}") from None
