"""Move the ego off its lanes (moveToXY, keepRoute=2) and report what SUMO and ``LiveTraffic`` say of it
in the step after: SUMO then leaves the ego out of its own context subscription's results.

Run in its own process (libsumo: one simulation per process); prints one JSON line.
"""

import json
import sys
from pathlib import Path

from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic_view import LiveTraffic


def main() -> None:
    out = Path(sys.argv[1])
    routes = out / "probe.rou.xml"
    routes.write_text("""<routes>
      <vType id="car" vClass="passenger" length="4.5" width="1.8"/>
      <vehicle id="other" type="car" depart="0" departLane="0" departPos="40"><route edges="W_J1 J1_J2"/></vehicle>
      <vehicle id="ego" type="car" depart="0" departLane="0" departPos="10"><route edges="W_J1 J1_J2"/></vehicle>
    </routes>
    """)
    steps = []
    with SumoSession(resolve_network("arterial"), route_files=[routes], step_length_s=0.1, seed=1) as session:
        traci = session.traci
        traci.simulationStep()
        traci.simulationStep()
        traci.vehicle.setSpeedMode("ego", 0)
        view = LiveTraffic(traci)
        view.watch("ego", 50.0)
        traci.simulationStep()
        x, y = traci.vehicle.getPosition("ego")
        angle = traci.vehicle.getAngle("ego")
        for offset_m in (0.0, 30.0, 30.0, 0.0):
            traci.vehicle.moveToXY("ego", "W_J1", 0, x, y + offset_m, angle, 2)
            traci.simulationStep()
            snapshot = view.snapshot(traci.simulation.getTime())
            others = [v.id for v in snapshot.around("ego")]
            subscribed = "ego" in (traci.vehicle.getContextSubscriptionResults("ego") or {})
            steps.append({"offset_m": offset_m, "lane_pos_m": traci.vehicle.getLanePosition("ego"),
                          "in_subscription": subscribed, "ego_present": "ego" in snapshot.present, "others": others})
    print(json.dumps(steps))


if __name__ == "__main__":
    main()
