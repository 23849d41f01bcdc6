"""Shared test helpers: real SUMO networks (the shipped ones and DRT from the SUMO wheel)."""

from __future__ import annotations

import functools
import random

import pytest

from adrrt_sumo.network.lane_graph import load_lane_graph

SHIPPED = ["grid", "arterial", "spider", "random"]
ROUTING_NETS = SHIPPED + ["drt"]


@functools.lru_cache(maxsize=None)
def lane_graph(name: str, penalty: float = 10.0):
    return load_lane_graph(name, lane_change_penalty_m=penalty)


@pytest.fixture(params=ROUTING_NETS)
def net_name(request) -> str:
    return request.param


def od_pairs(graph, count: int, seed: int) -> list[tuple[str, str]]:
    """Distinct seeded random origin/destination lane ids on distinct edges (lane ids give enough distinct
    pairs even on the small arterial)."""
    rng = random.Random(seed)
    lanes = sorted(graph.graph.nodes)
    nodes = graph.graph.nodes
    pairs: dict[tuple[str, str], None] = {}
    for _ in range(50 * count):
        if len(pairs) == count:
            break
        a, b = rng.choice(lanes), rng.choice(lanes)
        if nodes[a]["edge"] != nodes[b]["edge"]:
            pairs[(a, b)] = None
    return list(pairs)


def adrrt(*args: str, timeout: float = 900, env: dict[str, str] | None = None, cwd=None):
    """Run the ``adrrt`` command line as a user would, in its own process (``env``: variables to add;
    ``cwd``: the folder it runs in)."""
    import os
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "adrrt_sumo.cli", *args], capture_output=True, text=True,
                          timeout=timeout, env={**os.environ, **(env or {})}, cwd=cwd)


def four_arm_nodes(centre_type: str) -> str:
    """A netconvert node file: a junction C of ``centre_type`` ("priority", "traffic_light") with four arms
    of 200 m (W, E major; S, N minor in ``FOUR_ARM_EDGES``)."""
    return f"""<nodes>
  <node id="C" x="0" y="0" type="{centre_type}"/>
  <node id="W" x="-200" y="0" type="priority"/> <node id="E" x="200" y="0" type="priority"/>
  <node id="S" x="0" y="-200" type="priority"/> <node id="N" x="0" y="200" type="priority"/>
</nodes>"""


FOUR_ARM_EDGES = "<edges>" + "".join(  # one lane each way at 13.9 m/s; W-E has priority 3, S-N 1
    f'<edge id="{a}_{b}" from="{a}" to="{b}" priority="{p}" numLanes="1" speed="13.9"/>'
    for a, b, p in [("W", "C", 3), ("C", "E", 3), ("E", "C", 3), ("C", "W", 3),
                    ("S", "C", 1), ("C", "N", 1), ("N", "C", 1), ("C", "S", 1)]) + "</edges>"
