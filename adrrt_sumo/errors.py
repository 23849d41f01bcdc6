"""Typed errors. Every one carries a one-line message that names the file, id or value at fault;
the CLI prints that line and exits with code 2."""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

EXIT_BAD_INPUT = 2

__all__ = [
    "EXIT_BAD_INPUT",
    "run_guarded",
    "errors_into",
    "AdrrtError",
    "NetworkError",
    "NetworkFileNotFound",
    "NotASumoNetwork",
    "UnknownNetworkName",
    "VehicleClassError",
    "RouteError",
    "UnknownEdge",
    "UnknownLane",
    "PositionFarFromLane",
    "NoRoute",
    "PlanningError",
    "InvalidProblem",
    "ProblemFileError",
    "InvalidRequest",
    "ScenarioError",
    "SweepError",
    "SimulationError",
]


class AdrrtError(Exception):
    """Base of all adrrt-sumo errors."""

    def __init__(self, message: str) -> None:
        super().__init__(message)
        self.message = message


class NetworkError(AdrrtError):
    """A road network could not be found or read."""


class NetworkFileNotFound(NetworkError):
    pass


class NotASumoNetwork(NetworkError):
    pass


class UnknownNetworkName(NetworkError):
    pass


class VehicleClassError(NetworkError):
    """The vehicle class is not a SUMO class, or no lane of the network allows it."""


class RouteError(AdrrtError):
    """A route query could not be answered."""


class UnknownEdge(RouteError):
    pass


class UnknownLane(RouteError):
    pass


class PositionFarFromLane(RouteError):
    pass


class NoRoute(RouteError):
    """The destination cannot be reached from the origin under the given restrictions."""


class PlanningError(AdrrtError):
    """A planning problem or request is malformed."""


class InvalidProblem(PlanningError):
    """The problem is ill-posed: start or goal in collision or out of bounds, non-finite numbers,
    degenerate or self-intersecting polygons."""


class ProblemFileError(PlanningError):
    """A problem file could not be read or does not follow the documented format."""


class InvalidRequest(PlanningError):
    """A planner request is malformed: unknown planner, negative budget, bad parameter."""


class ScenarioError(AdrrtError):
    """A scenario file is missing, malformed, or names something that does not exist."""


class SweepError(ScenarioError):
    """A sweep file is missing, malformed, or names an unknown scenario or planner; or a sweep's folder
    cannot be read."""


class SimulationError(AdrrtError):
    """SUMO failed during a run (the run's summary records it)."""


def run_guarded(command: Callable[..., int], *args) -> int:
    """``command(*args)``'s exit code; an ``AdrrtError`` becomes its one line on stderr and
    ``EXIT_BAD_INPUT``, Ctrl-C exit code 130."""
    try:
        return command(*args)
    except AdrrtError as exc:
        print(f"adrrt: error: {exc.message}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("adrrt: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader went away (``adrrt ... | head``): stop quietly, as Unix tools do
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # Python's own flush at exit must not fail again
        return 141


INTERRUPTED = "interrupted"  # a run's outcome after Ctrl-C (exit code 130)


def _how_far(summary) -> str:
    """'Ctrl-C after 35.2 s simulated, 210 m driven of 1200 m' from what a summary holds so far (with the
    clock reached when the run began later than 0 s)."""
    parts = ["Ctrl-C"]
    if getattr(summary, "sim_time_s", None):
        begin = getattr(summary, "begin_s", 0.0) or 0.0
        parts[0] += f" after {summary.sim_time_s:g} s simulated" + (
            f" (SUMO's clock at {begin + summary.sim_time_s:g} s, from its begin at {begin:g} s)" if begin else "")
    if getattr(summary, "distance_m", None) is not None and getattr(summary, "route_length_m", None):
        parts.append(f"{summary.distance_m:.0f} m driven of the route's {summary.route_length_m:.0f} m")
    if getattr(summary, "automated", None):
        parts.append(f"{getattr(summary, 'automated_arrived', 0)} of {summary.automated} automated vehicles arrived")
    return ", ".join(parts)


@contextmanager
def errors_into(summary) -> Iterator[None]:
    """A failure inside the block ends a run with ``summary.outcome = "error"`` and its reason (libsumo
    raises its own exception types, so every exception counts; ``ADRRT_DEBUG=1`` re-raises them); Ctrl-C
    (``KeyboardInterrupt``) with ``"interrupted"`` and how far the run got, so that its outputs are
    written."""
    try:
        yield
    except KeyboardInterrupt:
        summary.outcome, summary.reason = "interrupted", _how_far(summary)
    except (AdrrtError, OSError) as exc:
        summary.outcome, summary.reason = "error", str(exc)
    except Exception as exc:  # noqa: BLE001 - the run must still report
        summary.outcome, summary.reason = "error", f"{type(exc).__name__}: {exc}"
        if os.environ.get("ADRRT_DEBUG"):
            raise
