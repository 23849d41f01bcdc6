"""The planners by name, and the drivers a closed-loop run can have (our planners, AD-RRT*'s paper
variant, or SUMO's own driver models as the baseline). Importing this loads no planner."""

__all__ = ["PLANNER_NAMES", "PAPER_DRIVER", "SUMO_DRIVER", "DRIVERS", "split_driver", "driver_name"]

PLANNER_NAMES = ("ad-rrt-star", "rrt-star")
PAPER_DRIVER = "ad-rrt-star:paper"  # AD-RRT* as Algorithm 1 writes it (planner/params.py VARIANTS)
SUMO_DRIVER = "sumo"
DRIVERS = (PLANNER_NAMES[0], PAPER_DRIVER, *PLANNER_NAMES[1:], SUMO_DRIVER)


def split_driver(name: str) -> tuple[str, str | None]:
    """``"ad-rrt-star:paper"`` -> ("ad-rrt-star", "paper"); ``"ad-rrt-star"`` -> ("ad-rrt-star", None)."""
    planner, _, variant = name.partition(":")
    return planner, (variant or None)


def driver_name(planner: str, variant: str | None) -> str:
    """The driver's name for a planner and an AD-RRT* variant (``ours`` is the plain name)."""
    return f"{planner}:{variant}" if variant and variant != "ours" else planner
