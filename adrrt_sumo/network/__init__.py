"""Road networks: the named catalog, reading SUMO files, and the lane-level graph."""

from adrrt_sumo.network.catalog import NetworkEntry, network_index, resolve_network
from adrrt_sumo.network.lane_graph import LaneGraph, build_lane_graph, load_lane_graph
from adrrt_sumo.network.reading import read_network

__all__ = [
    "NetworkEntry",
    "network_index",
    "resolve_network",
    "read_network",
    "LaneGraph",
    "build_lane_graph",
    "load_lane_graph",
]
