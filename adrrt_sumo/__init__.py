"""adrrt-sumo: route and maneuver planning (AD-RRT*) for automated driving inside SUMO.

Data flow: network -> route -> obstacles -> planner -> trajectory -> SUMO -> metrics -> report.
"""

__version__ = "0.1.0"
