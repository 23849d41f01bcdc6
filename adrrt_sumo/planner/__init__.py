"""Sampling-based maneuver planners (RRT*, AD-RRT*) over a collision-checker seam.

problem -> collision checker -> planner -> result; the optimum oracle and path smoothing sit beside.
"""

from adrrt_sumo.planner.kernels.freshness import clear_stale_caches

clear_stale_caches()  # before any kernel is loaded: no kernel runs code compiled from older sources
