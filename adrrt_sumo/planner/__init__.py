"""Sampling-based maneuver planners (RRT*, AD-RRT*) over a collision-checker seam.

problem -> collision checker -> planner -> result; the optimum oracle and path smoothing sit beside.
"""
