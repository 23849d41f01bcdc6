"""The planners' parameters: the RRT* core's (``CoreParams``), and AD-RRT*'s with its named variants
(``ours``, ``paper``); importing this loads no planner (``ad_rrt_star.py``'s docstring says where each
AD-RRT* parameter enters Algorithm 1)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from adrrt_sumo.errors import InvalidRequest

__all__ = ["CoreParams", "ADRRTStarParams", "ADDITIONS", "VARIANTS", "GUIDES", "PRUNE_MODES", "variant_params",
           "params_from_table", "params_difference"]

GUIDES = ("obstacles", "roads")
PRUNE_MODES = ("every_improvement", "at_return", "off")


@dataclass(frozen=True)
class CoreParams:
    """Parameters of the RRT* core.

    step_m: Steer's delta_q (None: 1/40 of the map's larger side). gamma_factor: multiple of the
    near-radius bound (> 1 keeps asymptotic optimality). goal_bias: share of samples at the goal point.
    For problems with a turning radius (Dubins steering): ``chord_tol_m``, how far an arc may leave the
    chords it is checked (and returned) as; ``goal_radius_turns``, the distance from the goal, in turning
    radii, within which a node tries a curve to the goal pose; ``step_turns``, Steer's step in turning
    radii when that is longer than ``step_m`` (a curve much shorter than its radius can barely turn:
    almost every sample would need a loop); ``max_detour_turns``, how much longer than its chord (in
    turning radii) a curve may be and still be tried (longer ones are loops); ``near_k_factor``: ChooseParent
    checks at most k log(n) candidates, the cheapest first (k-nearest RRT* takes k > e (1 + 1/3) = 3.6
    neighbours in the three dimensions of a pose); a sample's heading is the guide's (the
    problem's guide, else the straight line from start to goal) at the sample's projection on it, plus
    a normal jitter of ``heading_jitter_rad``, and the goal's own heading for goal-bias samples.
    ``near_cap`` (None: off): Near keeps at most ``near_cap`` times as many of its nearest nodes as the
    radius law expects in its ball, n pi r^2 / mu(X_free) for the n alive nodes spread uniformly (with
    r at its law, 6 gamma_factor^2 log n): a tree denser than uniform where the samples go (AD-RRT*'s
    regions) does not make each sample dearer.
    """

    step_m: float | None = None
    gamma_factor: float = 1.1
    goal_bias: float = 0.05
    chord_tol_m: float = 0.01
    goal_radius_turns: float = 2.0
    step_turns: float = 2.0
    max_detour_turns: float = math.pi
    near_k_factor: float = 4.0
    heading_jitter_rad: float = 0.1
    near_cap: float | None = None


@dataclass(frozen=True)
class ADRRTStarParams:
    """AD-RRT*'s parameters (the module docstring says where each enters Algorithm 1, and which are our
    additions). Lengths in metres, angles in degrees, biases are shares of a batch's samples."""

    visibility_m: float | None = None
    expansion_factor: float = 4.0
    initial_angle_deg: float = 0.0
    angle_increase_deg: float = 15.0
    band_m: float | None = None  # None: Steer's step
    stall_samples: int = 64
    advance_fraction: float = 0.3
    guide: str = "obstacles"
    guide_bias: float = 0.3
    informed: bool = True
    path_bias: float = 0.5
    path_sigma_m: float | None = None  # None: half the step
    prune: str = "every_improvement"
    radius_doubling: bool = True
    goal_bias_in_region: bool = False
    guide_cell_m: float | None = None  # None: 1/100 of the map's larger side
    guide_weight: float = 1.0  # weighted A* for the guide (> 1: faster, guide up to that factor longer)

    def __post_init__(self) -> None:
        def bad(name, want):
            raise InvalidRequest(f"AD-RRT* parameter {name} must be {want}, got {getattr(self, name)!r}")

        for name in ("guide_bias", "path_bias"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0.0 <= v <= 1.0:
                bad(name, "a share between 0 and 1")
        for name in ("expansion_factor", "angle_increase_deg", "advance_fraction", "guide_weight"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
                bad(name, "a positive number")
        for name in ("visibility_m", "band_m", "path_sigma_m", "guide_cell_m"):
            v = getattr(self, name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float))
                                  or not (math.isfinite(v) and v > 0)):
                bad(name, "a positive number or unset")
        if isinstance(self.initial_angle_deg, bool) or not isinstance(self.initial_angle_deg, (int, float)) \
                or not 0.0 <= self.initial_angle_deg <= 180.0:
            bad("initial_angle_deg", "between 0 and 180")
        if isinstance(self.stall_samples, bool) or not isinstance(self.stall_samples, int) or self.stall_samples < 1:
            bad("stall_samples", "an integer >= 1")
        if self.guide not in GUIDES:
            bad("guide", " or ".join(repr(g) for g in GUIDES))
        if self.prune not in PRUNE_MODES:
            bad("prune", ", ".join(repr(m) for m in PRUNE_MODES))
        for name in ("informed", "radius_doubling", "goal_bias_in_region"):
            if not isinstance(getattr(self, name), bool):
                bad(name, "true or false")
        for f in fields(self):  # a TOML integer where a float goes (guide_bias = 0) is that float
            v = getattr(self, f.name)
            if "float" in str(f.type) and isinstance(v, int) and not isinstance(v, bool):
                object.__setattr__(self, f.name, float(v))


# each of our additions to Algorithm 1 and the value that switches it off (Algorithm 1's own)
ADDITIONS: dict[str, object] = {"guide": "roads", "guide_bias": 0.0, "informed": False, "path_bias": 0.0,
                                "prune": "at_return", "radius_doubling": False, "goal_bias_in_region": True}
VARIANTS: dict[str, ADRRTStarParams] = {"ours": ADRRTStarParams(), "paper": ADRRTStarParams(**ADDITIONS)}


def variant_params(variant: str = "ours", **overrides) -> ADRRTStarParams:
    """The parameters of a named variant (``ours`` or ``paper``), with ``overrides`` by field name.
    Raises ``InvalidRequest`` for an unknown variant or parameter."""
    if variant not in VARIANTS:
        raise InvalidRequest(f"unknown AD-RRT* variant {variant!r}; choose from {', '.join(VARIANTS)}")
    known = {f.name for f in fields(ADRRTStarParams)}
    unknown = sorted(set(overrides) - known)
    if unknown:
        raise InvalidRequest(f"unknown AD-RRT* parameter(s) {', '.join(unknown)} (known: {', '.join(sorted(known))})")
    return replace(VARIANTS[variant], **overrides)


def params_difference(params: ADRRTStarParams, base: str = "ours") -> str:
    """``"guide=roads, guide_bias=0.0"``: the fields where ``params`` differ from variant ``base``."""
    ref = VARIANTS[base]
    return ", ".join(f"{f.name}={getattr(params, f.name)}" for f in fields(params)
                     if getattr(params, f.name) != getattr(ref, f.name))


def params_from_table(variant: str, table: dict, where: str) -> ADRRTStarParams:
    """``variant_params`` for a user's table (a scenario's ``[planner.ad_rrt_star]``, ``--param``), its
    errors prefixed with ``where`` when given."""
    try:
        return variant_params(variant, **table)
    except InvalidRequest as exc:
        raise InvalidRequest(f"{where}: {exc.message}" if where else exc.message) from None
    except TypeError as exc:
        raise InvalidRequest(f"{where}: {exc}" if where else str(exc)) from None
