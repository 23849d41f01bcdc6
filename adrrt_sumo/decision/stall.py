"""When a trip counts as stalled ("blocked"): its route progress grew by less than a little for a while,
not counting the time it waited for a red light of its own route (a queue at a red is not stuck).

``StallClock`` answers from plain values: the time, the progress along the route, and whether the next
light on the route, within ``red_queue_m`` ahead, says stop (``red_ahead``).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["StallClock", "STOP_STATES", "red_ahead"]

STOP_STATES = "rRuyY"  # SUMO's link states that mean: do not go (red, red-amber, amber)


def red_ahead(stop_line_distance_m: float | None, state: str | None, red_queue_m: float) -> bool:
    """Whether a vehicle waits for a light: the next stop line of its route is at most ``red_queue_m``
    ahead of its front (a queue of about 20 cars) and its light's state for the route's link says stop.

    >>> red_ahead(40.0, "r", 150.0), red_ahead(40.0, "G", 150.0), red_ahead(400.0, "r", 150.0)
    (True, False, False)
    """
    return stop_line_distance_m is not None and stop_line_distance_m <= red_queue_m and state is not None \
        and state in STOP_STATES and state != ""


@dataclass
class StallClock:
    """Time without progress (s): it runs while the progress grows by less than ``progress_m`` and stands
    still while the vehicle waits for a red of its route; ``stalled_s(t)`` is how long it has run."""

    progress_m: float
    mark_t: float = 0.0  # when the vehicle last made progress (moved on by the time spent at a red)
    mark_s: float = 0.0  # where
    last_t: float = 0.0

    def start(self, t: float, s_m: float) -> None:
        self.mark_t, self.mark_s, self.last_t = t, s_m, t

    def update(self, t: float, s_m: float, waiting_for_red: bool) -> None:
        if s_m > self.mark_s + self.progress_m:
            self.mark_t, self.mark_s = t, s_m
        elif waiting_for_red:
            self.mark_t += t - self.last_t  # the clock stands still at a red
        self.last_t = t

    def stalled_s(self, t: float) -> float:
        return t - self.mark_t
