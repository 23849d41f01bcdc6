"""Drive the ego (moveToXY) straight onto a stopped car and report what both collision checks saw.

Run in its own process (libsumo: one simulation per process); prints one JSON line.
"""

import json
import math
import sys
from pathlib import Path

from adrrt_sumo.metrics.safety import CollisionLog, footprint_overlaps
from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.geometry import box
from adrrt_sumo.sim.ego import centre_to_sumo
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic_view import LiveTraffic


def main() -> None:
    out = Path(sys.argv[1])
    routes = out / "probe.rou.xml"
    routes.write_text("""<routes>
      <vType id="car" vClass="passenger" length="4.5" width="1.8"/>
      <vehicle id="parked" type="car" depart="0" departLane="0" departPos="100">
        <route edges="W_J1 J1_J2"/><stop lane="W_J1_0" endPos="105" duration="1000"/>
      </vehicle>
      <vehicle id="ego" type="car" depart="0" departLane="0" departPos="10"><route edges="W_J1 J1_J2"/></vehicle>
    </routes>
    """)
    log = CollisionLog("ego")
    own_steps = 0
    with SumoSession(resolve_network("arterial"), route_files=[routes], step_length_s=0.1, seed=1) as session:
        traci = session.traci
        traci.simulationStep()
        traci.simulationStep()
        traci.vehicle.setSpeedMode("ego", 0)
        view = LiveTraffic(traci)
        view.watch("ego", 50.0)
        for _ in range(60):  # let the parked car reach its stop
            traci.simulationStep()
        px, py = traci.vehicle.getPosition("parked")
        angle = traci.vehicle.getAngle("parked")
    
        heading = math.radians(90 - angle)
        cx, cy = px - 2.25 * math.cos(heading), py - 2.25 * math.sin(heading)
        for k in range(5):
            fx, fy, a = centre_to_sumo(cx, cy, heading, 4.5)  # exactly on top of the parked car
            traci.vehicle.moveToXY("ego", "W_J1", 0, fx, fy, a, 2)
            traci.simulationStep()
            t = traci.simulation.getTime()
            log.record_sumo(t, traci.simulation.getCollisions())
            hits = footprint_overlaps(box(cx, cy, heading, 4.5, 1.8), view.snapshot(t).around("ego"))
            log.record_own(t, hits)
            own_steps += bool(hits)
    print(json.dumps({"sumo": log.sumo_events, "own": log.own_events, "own_steps": own_steps}))


if __name__ == "__main__":
    main()
