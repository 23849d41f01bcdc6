"""The planners by name, and the drivers a closed-loop run can have (our planners, or SUMO's own
driver models as the baseline). Importing this loads no planner."""

__all__ = ["PLANNER_NAMES", "SUMO_DRIVER", "DRIVERS"]

PLANNER_NAMES = ("ad-rrt-star", "rrt-star")
SUMO_DRIVER = "sumo"
DRIVERS = (*PLANNER_NAMES, SUMO_DRIVER)
