"""The drivable area along a route: the lanes the ego may use, as one shapely polygon."""

from __future__ import annotations

import shapely

from adrrt_sumo.network.lane_graph import LaneGraph

__all__ = ["DrivableArea"]


class DrivableArea:
    """Where the ego may drive on its route: every lane of the route's edges (all run the route's way),
    and the internal lanes of every connection from one route edge to the next, each buffered by half its
    width (flat caps). Lanes of other edges, opposite directions and junction corners stay out, so a plan
    never cuts a turn across oncoming lanes. ``around`` clips it to a box."""

    def __init__(self, lane_graph: LaneGraph, route_edges) -> None:
        net = lane_graph.net
        graph = lane_graph.graph
        edges = list(route_edges)
        lanes: set[str] = set()
        for e in edges:
            lanes.update(lane_graph.edge_lanes[e])
        for a, b in zip(edges, edges[1:]):
            for lane in lane_graph.edge_lanes[a]:
                for v, data in graph._succ[lane].items():
                    if data["kind"] == "connection" and graph.nodes[v]["edge"] == b:
                        lanes.update(data["via"])
        pieces = []
        for lane_id in lanes:
            shape = lane_graph.shape_of(lane_id)
            if len(shape) >= 2:
                width = net.getLane(lane_id).getWidth()
                pieces.append(shapely.buffer(shapely.LineString(shape), width / 2, cap_style="flat"))
        # a morphological closing (grow, then shrink, by 0.5 m) seals the slits left where lanes' flat caps
        # meet: shrunk by the ego's radius, a slit would become a wall across the road
        self.area = shapely.buffer(shapely.buffer(shapely.union_all(pieces), 0.5, join_style="mitre"), -0.5,
                                   join_style="mitre")
        shapely.prepare(self.area)

    def around(self, xmin: float, ymin: float, xmax: float, ymax: float) -> shapely.Geometry:
        return shapely.clip_by_rect(self.area, xmin, ymin, xmax, ymax)

    def contains(self, x: float, y: float) -> bool:
        return bool(shapely.contains_xy(self.area, x, y))
