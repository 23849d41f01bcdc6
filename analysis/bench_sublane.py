"""What the sublane model costs SUMO itself: bare SUMO (no ego, no loop) on the SUMO wheel's own
scenarios, with and without ``--lateral-resolution 0.8``, side by side in one run (this machine is shared
and noisy: only the ratio within a pair means much).

Usage::

    python analysis/bench_sublane.py [--end 900] [--repeats 3]

Prints, per scenario, the wall time and real-time factor (simulated s per wall s) of each setting, the
vehicles SUMO inserted, and the ratio. The loop turns the sublane model on unless a .sumocfg sets its own
``lateral-resolution`` (other drivers then see a lane change in progress); this is what that choice costs.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from adrrt_sumo.sumo_config import read_sumocfg, runnable_config, write_fixed_time_lights  # noqa: E402
from adrrt_sumo.sumo_home import sumo_binary, sumo_home  # noqa: E402
from analysis.machine import describe  # noqa: E402

GAME = Path(sumo_home()) / "tools" / "game"
SCENARIOS = {"A10KW": ("A10KW.sumocfg", "A10KW/osm.net.xml"), "DRT": ("DRT.sumocfg", "DRT/osm.net.xml"),
             "bs3d": ("bs3d.sumocfg", "bs3d/bs.net.xml")}


def one(cfg: Path, lights: Path, end_s: float, sublane: bool, out: Path, original: Path) -> tuple[float, int]:
    stats = out / f"stats-{cfg.stem}-{int(sublane)}.xml"
    args = [str(sumo_binary("sumo")), "-c", str(cfg), "--end", f"{end_s:g}", "--no-step-log", "true",
            "--no-warnings", "true", "--verbose", "false", "--duration-log.statistics", "false",
            "-a", ",".join([str(lights)] + [str((original.parent / a).resolve()) for a in _additional(original)
                                              if not a.endswith("input_additional.add.xml")]),
            "--tripinfo-output", str(out / "tripinfo.xml"), "--statistic-output", str(stats)]
    if sublane:
        args += ["--lateral-resolution", "0.8"]
    t0 = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True, cwd=out)
    wall = time.perf_counter() - t0
    inserted = int(ET.parse(stats).getroot().find("vehicles").get("inserted"))
    return wall, inserted


def _additional(cfg: Path) -> list[str]:
    for el in ET.parse(cfg).getroot().iter("additional-files"):
        return [s.strip() for s in el.get("value", "").split(",") if s.strip()]
    return []


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--end", type=float, default=900.0)
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    print(f"# {describe('eclipse-sumo')}")
    print(f"# python analysis/bench_sublane.py {' '.join(sys.argv[1:])}".rstrip())
    print(f"# bare SUMO, {args.end:g} s simulated, fixed-time lights (<= 30 s a phase), median of {args.repeats}; "
          "each pair alternates, so load changes hit both settings")
    print("| scenario | vehicles inserted | without: wall s (x real time) | sublane 0.8: wall s (x real time) | cost |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for name, (cfg_name, net) in SCENARIOS.items():
            lights = out / f"{name}.lights.add.xml"
            write_fixed_time_lights(GAME / net, lights)
            cfg = runnable_config(read_sumocfg(GAME / cfg_name), out, gui=False)  # without its gui_only options
            cfg = cfg.rename(out / f"{name}.sumocfg")
            walls = {False: [], True: []}
            inserted = 0
            for _ in range(args.repeats):
                for sublane in (False, True):
                    wall, inserted = one(cfg, lights, args.end, sublane, out, GAME / cfg_name)
                    walls[sublane].append(wall)
            w0, w1 = statistics.median(walls[False]), statistics.median(walls[True])
            print(f"| {name} | {inserted} | {w0:.2f} ({args.end / w0:.0f}x) | {w1:.2f} ({args.end / w1:.0f}x) | "
                  f"{w1 / w0:.2f}x |", flush=True)


if __name__ == "__main__":
    main()
