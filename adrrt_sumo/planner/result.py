"""What a planner is asked (termination) and what it answers (status, path, cost, trace, tree, and what its
steering, its sampling regions and the smoothing did, as typed fields)."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from adrrt_sumo.errors import InvalidRequest
from adrrt_sumo.planner.params import ADRRTStarParams
from adrrt_sumo.planner.region import SectorRegion

__all__ = ["PlanStatus", "StopReason", "Termination", "TreeSnapshot", "DubinsReport", "ADRRTStarReport", "Smoothing",
           "PlanResult"]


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


class StopReason(str, enum.Enum):
    """Which limit of the ``Termination`` ended a run (its value is what ``to_dict`` writes). TIME is the
    only one that depends on the machine's speed.

    Examples
    --------
    >>> StopReason.SAMPLES_AFTER_FIRST.value, StopReason.TIME == "time"
    ('samples_after_first', True)
    """

    TIME = "time"
    NODES = "nodes"
    SAMPLES = "samples"
    SAMPLES_AFTER_FIRST = "samples_after_first"
    FIRST = "first"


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
class DubinsReport:
    """Curvature-bounded steering's part of a result: ``description`` (the curves' radius and chord
    tolerance), ``chord_step_m``, the longest chord an arc of the path is cut into, and ``poses`` (k, 3),
    x (m), y (m), heading (rad, CCW from east), the path's tree nodes and the goal (None when unsolved)."""

    description: str
    chord_step_m: float
    poses: np.ndarray | None = None

    def as_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"steering": self.description, "chord_step_m": self.chord_step_m}
        if self.poses is not None:
            out["poses"] = self.poses
        return out


@dataclass(frozen=True, eq=False)
class ADRRTStarReport:
    """What AD-RRT*'s connectivity region did in one run: where its global path came from
    (``guide_source``) and the path itself (``guide``, (n, 2), rounded to 0.1 mm), how often the region
    widened, lengthened and advanced, how many nodes Prune Path removed, the final ``A_length_m``, the
    parameters, and ``regions``, (samples seen, region) at each change. ``recorded`` holds every batch
    with its region label when the planner records samples (``record_samples``), else None; it is not
    part of ``as_dict``."""

    guide_source: str
    widenings: int
    lengthenings: int
    advances: int
    pruned: int
    A_length_m: float
    params: ADRRTStarParams
    guide: np.ndarray
    regions: tuple[tuple[int, SectorRegion], ...]
    recorded: tuple[tuple[np.ndarray, object], ...] | None = None

    def as_dict(self) -> dict[str, Any]:
        return {"guide_source": self.guide_source, "widenings": self.widenings, "lengthenings": self.lengthenings,
                "advances": self.advances, "pruned": self.pruned, "A_length_m": self.A_length_m,
                "params": self.params, "guide": self.guide, "regions": self.regions}


@dataclass(frozen=True, eq=False)
class Smoothing:
    """The shortcut of a solved path (``plan(..., smooth=True)``): ``path`` (n, 2), its length
    ``cost_m``, and the largest Menger curvature (1/m) of the planned path and of the shortcut."""

    path: np.ndarray
    cost_m: float
    max_curvature_per_m: float
    smoothed_max_curvature_per_m: float

    def as_dict(self) -> dict[str, Any]:
        return {"smoothed_path": self.path, "smoothed_cost_m": self.cost_m,
                "max_curvature_per_m": self.max_curvature_per_m,
                "smoothed_max_curvature_per_m": self.smoothed_max_curvature_per_m}


@dataclass(frozen=True, eq=False)
class PlanResult:
    """Outcome of one run. ``path`` is (n, 2) from start to the exact goal point (empty when unsolved),
    ``cost_m`` its length (inf when unsolved); ``cost_trace`` holds (elapsed s, best cost m) at each
    improvement; ``time_to_first_s`` is None when no path was found. ``stopped_by`` says which limit of
    the ``Termination`` ended the run (None when no run took place, e.g. an invalid problem).
    ``nodes_grown`` counts every node the tree ever held (pruned ones too), ``samples_to_first`` the samples
    drawn until the first path (None: none found); both are None when no run took place. ``dubins`` is
    set for problems with a turning radius, ``ad_rrt_star`` by AD-RRT*, ``smoothing`` by a smoothed
    ``plan``."""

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
    stopped_by: StopReason | None = None
    nodes_grown: int | None = None
    samples_to_first: int | None = None
    dubins: DubinsReport | None = None
    ad_rrt_star: ADRRTStarReport | None = None
    smoothing: Smoothing | None = None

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
        """JSON-ready: the fields above, then AD-RRT*'s, the steering's and the run's counts, then the
        smoothing's, under their keys of ``as_dict``."""
        more: dict[str, Any] = {}
        if self.ad_rrt_star is not None:
            more |= self.ad_rrt_star.as_dict()
        if self.dubins is not None:
            more |= self.dubins.as_dict()
        if self.nodes_grown is not None:
            more |= {"nodes_grown": self.nodes_grown, "samples_to_first": self.samples_to_first}
        if self.smoothing is not None:
            more |= self.smoothing.as_dict()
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
            "stopped_by": self.stopped_by.value if self.stopped_by is not None else "",
            "message": self.message,
            **{k: _plain(v) for k, v in more.items()},
        }
