"""Joining a new plan to the path being driven: the stretch already committed to, then the plan, then
the target beyond the plan's goal (and the reference beyond a passing path's end)."""

from __future__ import annotations

import numpy as np

from adrrt_sumo.lane_path import LanePath, chaikin, resample

__all__ = ["stitch", "held_offset", "END_SLACK_M"]

END_SLACK_M = 0.5


def stitch(committed: LanePath, s_now_m: float, s_stitch_m: float, plan_xy: np.ndarray, goal_xy,
           target: LanePath, reference: LanePath) -> LanePath:
    """The new path: ``committed`` from ``s_now_m`` to ``s_stitch_m`` (where the plan starts), the
    plan's points after its start, then ``target`` from the goal on (and, when the target is not the
    reference, the reference from the target's end on); the joins are rounded (two Chaikin passes at
    2 m) and the whole resampled at 1 m. Arc length 0 of the result is the ego's position now."""
    kept = committed.piece(s_now_m, s_stitch_m)
    ts, _ = target.local_coordinates(*goal_xy)
    rest = target.piece(ts, target.length_m)
    if target is not reference:
        rs, _ = reference.local_coordinates(*target.xy[-1])
        if rs < reference.length_m - END_SLACK_M:  # a target that runs to the route's end ends the path
            rest = np.vstack([rest, reference.piece(rs, reference.length_m)])
    ahead = chaikin(resample(np.vstack([kept[-1:], plan_xy[1:], rest[1:]]), 2.0), 2)
    return LanePath.from_points(resample(np.vstack([kept, ahead[1:]]), 1.0))


def held_offset(reference: LanePath, s_m: float, offset_m: float, hold_m: float, ramp_m: float) -> LanePath:
    """A path that starts ``offset_m`` to the left (right: negative) of ``reference`` at its arc length
    ``s_m``, keeps that offset for ``hold_m``, eases back onto the reference over ``ramp_m`` (smoothstep)
    and follows it to its end: the lane a vehicle stands in beside its route's lane, until a plan takes it
    across (at a takeover, SUMO may insert a vehicle on another lane of its first edge than its route's).
    Arc length 0 is at ``s_m``."""
    end = min(reference.length_m, s_m + hold_m + ramp_m)
    s = np.arange(s_m, end, 1.0)
    if len(s) == 0 or end - s[-1] > 1e-9:
        s = np.append(s, end)
    poses = reference.poses_at(s)
    w = np.clip((s_m + hold_m + ramp_m - s) / max(ramp_m, 1e-9), 0.0, 1.0)
    w = w * w * (3.0 - 2.0 * w)
    held = np.column_stack([poses[:, 0] - w * offset_m * np.sin(poses[:, 2]),
                            poses[:, 1] + w * offset_m * np.cos(poses[:, 2])])
    rest = reference.xy[reference.s_m > end + 0.5]
    return LanePath.from_points(np.vstack([held, rest]) if len(rest) else held)
