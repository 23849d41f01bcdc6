"""SUMO itself (libsumo) accepts our edge list as a route and a vehicle on it arrives."""

from __future__ import annotations

import libsumo
import pytest

from adrrt_sumo.route.route import plan_route
from adrrt_sumo.sumo_home import sumo_binary, sumo_environ
from helpers import lane_graph


@pytest.fixture
def sumo_session(monkeypatch):
    for key, value in sumo_environ().items():
        monkeypatch.setenv(key, value)

    def start(net_path):
        libsumo.start([str(sumo_binary("sumo")), "-n", str(net_path), "--no-step-log", "true",
                       "--no-warnings", "true", "--step-length", "0.5", "--seed", "1"])

    yield start
    try:
        libsumo.close()
    except libsumo.FatalTraCIError:
        pass


@pytest.mark.parametrize("name,origin,destination", [
    ("grid", "A0A1", "D3D4"),
    ("drt", "142575690#8", "24214694#4"),
])
def test_vehicle_drives_our_route_to_the_end(sumo_session, name, origin, destination):
    g = lane_graph(name)
    route = plan_route(g, origin, destination)
    sumo_session(g.net_path)
    libsumo.route.add("r0", list(route.edges))
    libsumo.vehicle.add("ego", "r0", departLane="best")
    arrived = False
    seen_edges = []
    for _ in range(int(3 * route.time_s / 0.5) + 400):
        libsumo.simulationStep()
        if "ego" in libsumo.simulation.getArrivedIDList():
            arrived = True
            break
        if "ego" in libsumo.vehicle.getIDList():
            edge = libsumo.vehicle.getRoadID("ego")
            if not edge.startswith(":") and (not seen_edges or seen_edges[-1] != edge):
                seen_edges.append(edge)
    assert arrived, f"ego did not arrive; last edges {seen_edges[-3:]}"
    assert tuple(seen_edges) == route.edges


def test_libsumo_and_pyarrow_builds_match():
    """libsumo warns on import (and two libarrow builds share the process) when the installed pyarrow
    is not the Arrow release libsumo was built against; pyproject pins the pair."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", "import pyarrow, libsumo"], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert "might be incompatible" not in out.stdout + out.stderr, out.stdout
