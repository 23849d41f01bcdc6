"""Rebuild the shipped networks from netgenerate / netconvert (the eclipse-sumo wheel's binaries).

Usage: ``python sumo_nets/build.py`` (writes ``sumo_nets/*.net.xml``). The commands are deterministic
for a given SUMO version; the version used is recorded in each file's header by SUMO itself.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from adrrt_sumo.sumo_home import run_sumo_tool  # noqa: E402

COMMON = ["--seed", "42"]

NETWORKS: dict[str, tuple[str, list[str]]] = {
    # 5x5 urban grid, 200 m blocks, 2 lanes per direction plus a 40 m left-turn lane, traffic lights.
    "grid": (
        "netgenerate",
        ["--grid", "--grid.number", "5", "--grid.length", "200", "--grid.attach-length", "200",
         "-L", "2", "--turn-lanes", "1", "--turn-lanes.length", "40", "--tls.guess", "true",
         "--default.speed", "13.89"],
    ),
    # 3-lane arterial with two signalised crossings (plain XML input beside this script).
    "arterial": (
        "netconvert",
        ["--node-files", str(HERE / "arterial.nod.xml"), "--edge-files", str(HERE / "arterial.edg.xml"),
         "--tls.default-type", "static"],
    ),
    # Irregular spider web: 6 arms, 4 rings 120 m apart, 2 lanes, traffic lights guessed.
    "spider": (
        "netgenerate",
        ["--spider", "--spider.arm-number", "6", "--spider.circle-number", "4",
         "--spider.space-radius", "120", "-L", "2", "--tls.guess", "true", "--default.speed", "13.89"],
    ),
    # Random planar network (seeded): irregular angles and degrees.
    "random": (
        "netgenerate",
        ["--rand", "--rand.iterations", "120", "--rand.min-distance", "120", "--rand.max-distance", "300",
         "--rand.min-angle", "35", "-L", "2", "--tls.guess", "true", "--default.speed", "13.89"],
    ),
}


def build(name: str) -> Path:
    tool, args = NETWORKS[name]
    out = HERE / f"{name}.net.xml"
    run_sumo_tool(tool, *args, *COMMON, "--output-file", str(out))
    return out


if __name__ == "__main__":
    for net_name in sys.argv[1:] or list(NETWORKS):
        print(f"{net_name}: {build(net_name).relative_to(HERE.parent)}")
