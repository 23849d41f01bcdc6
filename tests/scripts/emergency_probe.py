"""A short trip on the arterial with SUMO's warnings on: prints SUMO's log lines that name an emergency
braking or a teleport by TraCI (libsumo writes them to this process's stderr), one JSON list on stdout.
Arguments: the output folder, then optionally the step length (s; default 0.1) and the planner.

Run in its own process (libsumo: one simulation per process)."""

import json
import os
import sys
import tempfile
from pathlib import Path

from adrrt_sumo.scenario import load_scenario
from adrrt_sumo.sim import session
from adrrt_sumo.sim.closed_loop import run_scenario

SCENARIO = """
name = "emergency-probe"
net = "arterial"
duration_s = 90.0
seed = 1
step_length_s = {step_length_s}

[ego]
from = "J1_J2"
to = "J2_E"
depart_s = 1.0
depart_speed_mps = 8.0
"""


def main() -> None:
    out = Path(sys.argv[1])
    plain_init = session.SumoSession.__init__

    def with_warnings(self, *args, **kwargs):  # our scenarios run SUMO with --no-warnings: turned off here
        plain_init(self, *args, **kwargs)
        if "--no-warnings" in self.args:
            i = self.args.index("--no-warnings")
            del self.args[i:i + 2]
        self.args += ["--error-log", str(out / "sumo.log")]

    session.SumoSession.__init__ = with_warnings
    path = out / "probe.toml"
    path.write_text(SCENARIO.format(step_length_s=sys.argv[2] if len(sys.argv) > 2 else "0.1"))
    summary = run_scenario(load_scenario(path), out / "run", planner=sys.argv[3] if len(sys.argv) > 3 else None)
    lines = (out / "sumo.log").read_text().splitlines()
    print(json.dumps({"outcome": summary.outcome, "sumo_arrived": summary.sumo_arrived,
                      "warnings": [ln for ln in lines if "emergency braking" in ln or "implied speed" in ln]}))


if __name__ == "__main__":
    main()
