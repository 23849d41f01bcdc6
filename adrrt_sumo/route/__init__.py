"""Routes on the lane graph: A*, snapping of origins and destinations, turns, lane changes, geometry."""

from adrrt_sumo.route.astar import astar_multi
from adrrt_sumo.route.route import LaneChange, Route, Turn, plan_route
from adrrt_sumo.route.snapping import Anchor, parse_place, resolve_place

__all__ = ["astar_multi", "Route", "Turn", "LaneChange", "plan_route", "Anchor",
           "parse_place", "resolve_place"]
