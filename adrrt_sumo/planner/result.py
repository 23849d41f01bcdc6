"""What a planner is asked (termination) and what it answers (status, path, cost, trace, tree)."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from adrrt_sumo.errors import InvalidRequest

__all__ = ["PlanStatus", "Termination", "TreeSnapshot", "PlanResult"]


def _plain(value: Any) -> Any:
    """``value`` as JSON-ready data: arrays to lists, dataclasses to dicts, other objects to text."""
    import dataclasses

    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: _plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if value is None or isinstance(value, (bool, int, float, str)):
        return value if not (isinstance(value, float) and not math.isfinite(value)) else None
    return str(value)


class PlanStatus(enum.Enum):
    SOLVED = "solved"
    NO_SOLUTION = "no solution within budget"
    INVALID_PROBLEM = "invalid problem"


@dataclass(frozen=True)
class Termination:
    """When a run stops: whichever comes first of the time budget (s, wall clock, guide search
    included), the node cap (alive tree nodes), the sample cap, or ``samples_after_first`` samples after
    the first solution. Set ``stop_at_first`` to stop as soon as a path exists."""

    time_budget_s: float = 1.0
    max_nodes: int = 200_000
    max_samples: int | None = None
    samples_after_first: int | None = None
    stop_at_first: bool = False

    def __post_init__(self) -> None:
        if not (isinstance(self.time_budget_s, (int, float)) and math.isfinite(self.time_budget_s)
                and self.time_budget_s > 0):
            raise InvalidRequest(f"time budget must be a positive number of seconds, got {self.time_budget_s!r}")
        if not (isinstance(self.max_nodes, int) and self.max_nodes >= 2):
            raise InvalidRequest(f"max_nodes must be an integer >= 2, got {self.max_nodes!r}")
        for name in ("max_samples", "samples_after_first"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, int) and v >= 0):
                raise InvalidRequest(f"{name} must be a non-negative integer, got {v!r}")


@dataclass(frozen=True, eq=False)
class TreeSnapshot:
    """The tree's alive nodes: ``xy`` (n, 2) and ``parent`` (index into ``xy``, -1 for the root)."""

    xy: np.ndarray
    parent: np.ndarray

    def segments(self) -> np.ndarray:
        """(m, 2, 2) parent-child segments, for plotting."""
        child = np.flatnonzero(self.parent >= 0)
        return np.stack([self.xy[self.parent[child]], self.xy[child]], axis=1)


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Outcome of one run. ``path`` is (n, 2) from start to the exact goal point (empty when unsolved),
    ``cost_m`` its length (inf when unsolved); ``cost_trace`` holds (elapsed s, best cost m) at each
    improvement; ``time_to_first_s`` is None when no path was found. ``stopped_by`` says which limit of
    the ``Termination`` ended the run: "time" (the only one that depends on the machine's speed),
    "nodes", "samples", "samples_after_first" or "first"."""

    planner: str
    status: PlanStatus
    path: np.ndarray
    cost_m: float
    nodes: int
    samples: int
    time_to_first_s: float | None
    elapsed_s: float
    cost_trace: tuple[tuple[float, float], ...]
    seed: int
    tree: TreeSnapshot | None = None
    message: str = ""
    extras: dict[str, Any] = field(default_factory=dict)
    stopped_by: str = ""

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    def cost_at(self, t_s: float) -> float:
        """Best cost reached by elapsed time ``t_s`` (inf before the first solution)."""
        best = math.inf
        for t, c in self.cost_trace:
            if t <= t_s:
                best = c
        return best

    def to_dict(self) -> dict[str, Any]:
        return {
            "planner": self.planner,
            "status": self.status.value,
            "path": self.path.tolist(),  # unrounded: a printed path passes the same exact check
            "cost_m": self.cost_m if math.isfinite(self.cost_m) else None,
            "nodes": self.nodes,
            "samples": self.samples,
            "time_to_first_s": self.time_to_first_s,
            "elapsed_s": self.elapsed_s,
            "cost_trace": [[round(t, 6), c] for t, c in self.cost_trace],
            "seed": self.seed,
            "stopped_by": self.stopped_by,
            "message": self.message,
            **{k: _plain(v) for k, v in self.extras.items()},
        }
