"""How small the shared step snapshot is as a message: A10KW's own demand (the wheel's A10KW.sumocfg, as
shipped) with a share of its passenger cars watched as automated vehicles would be (perception radius 80 m,
each step's ``StepSnapshot`` built once for all of them and pickled), beside the pickled lane graph that a
message holding the network would carry.

Usage::

    python analysis/snapshot_size.py [--share 0.2] [--end 1800] [--seed 1] [--lights auto|as-is]

``--lights auto`` (the default, as ``adrrt run`` does) gives A10KW's lights, which hold one phase for
10,000 s, fixed-time copies; ``as-is`` keeps them, and the traffic jams behind them.

Prints the machine, the command, and per step: watched vehicles, vehicles in the snapshot, pickled bytes
(median, p95, max) and the time to build and pickle one.
"""

from __future__ import annotations

import argparse
import pickle
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.network.lane_graph import load_lane_graph  # noqa: E402
from adrrt_sumo.scenario import draw_uniform  # noqa: E402
from adrrt_sumo.sim.lights import fixed_lights  # noqa: E402
from adrrt_sumo.sim.traffic_view import LiveTraffic  # noqa: E402
from adrrt_sumo.sumo_config import read_sumocfg  # noqa: E402
from adrrt_sumo.sumo_home import sumo_home  # noqa: E402
from analysis.machine import describe  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--share", type=float, default=0.2)
    parser.add_argument("--end", type=float, default=1800.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--radius", type=float, default=80.0)
    parser.add_argument("--lights", choices=("auto", "as-is"), default="auto")
    args = parser.parse_args()
    import libsumo as traci

    game = Path(sumo_home()) / "tools" / "game"
    cfg = game / "A10KW.sumocfg"
    print(f"# {describe('eclipse-sumo', 'libsumo')}")
    print(f"# python analysis/snapshot_size.py {' '.join(sys.argv[1:])}")
    extra = []
    tmp = tempfile.TemporaryDirectory()
    if args.lights == "auto":
        user = read_sumocfg(cfg)
        fixed = fixed_lights("auto", user.net_path, user.additional_files, Path(tmp.name), str(cfg))
        if fixed is not None:
            extra = ["--additional-files", ",".join(str(p) for p in (*user.additional_files, fixed))]
    traci.start(["sumo", "-c", str(cfg), "--no-step-log", "true", "--no-warnings", "true", "--seed", str(args.seed),
                 "--end", f"{args.end:g}", *extra])
    traffic = LiveTraffic(traci)
    watched: set[str] = set()
    sizes, counts, in_snapshot, build_s = [], [], [], []
    try:
        while traci.simulation.getMinExpectedNumber() > 0 and traci.simulation.getTime() < args.end:
            traci.simulationStep()
            t = traci.simulation.getTime()
            for vid in traci.simulation.getArrivedIDList():
                if vid in watched:
                    watched.discard(vid)
                    traffic.unwatch(vid)
            for vid in traci.simulation.getDepartedIDList():
                if traci.vehicle.getVehicleClass(vid) == "passenger" and draw_uniform(args.seed, vid) < args.share:
                    traffic.watch(vid, args.radius)
                    watched.add(vid)
            t0 = time.perf_counter()
            snap = traffic.snapshot(t)
            data = pickle.dumps(snap, protocol=pickle.HIGHEST_PROTOCOL)
            build_s.append(time.perf_counter() - t0)
            if watched:
                sizes.append(len(data))
                counts.append(len(watched))
                in_snapshot.append(len(snap.vehicles))
    finally:
        traci.close()
    net = next(p for p in (game / "A10KW").glob("*.net.xml*"))
    graph_bytes = len(pickle.dumps(load_lane_graph(net).graph, protocol=pickle.HIGHEST_PROTOCOL))

    def q(xs, f):
        return sorted(xs)[min(len(xs) - 1, int(f * len(xs)))]

    print(f"steps with a watched vehicle: {len(sizes)}; watched at once: median {statistics.median(counts):g}, "
          f"max {max(counts)}; vehicles in a snapshot: median {statistics.median(in_snapshot):g}, max {max(in_snapshot)}")
    print(f"pickled snapshot: median {statistics.median(sizes) / 1024:.1f} KiB, p95 {q(sizes, 0.95) / 1024:.1f} KiB, "
          f"max {max(sizes) / 1024:.1f} KiB ({max(sizes) / max(max(in_snapshot), 1):.0f} bytes a vehicle at the max)")
    print(f"build + pickle: median {statistics.median(build_s) * 1e3:.2f} ms a step")
    print(f"for comparison, the lane graph pickled (networkx graph only, without sumolib's net): "
          f"{graph_bytes / 1024:.0f} KiB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
