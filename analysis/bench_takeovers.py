"""The ego in the SUMO wheel's calibrated scenarios: vehicles of their own demand taken over (``adrrt run
--sumocfg CFG --ego-id VEH``), each trip driven by our driver (AD-RRT*, the default planner) and by SUMO's
(``--planner sumo``), same vehicle, same seed.

Usage: ``python analysis/bench_takeovers.py [--seeds 1 2 3 4 5 6] [--per-seed 2] [--scenarios NAME ...]
[--out analysis/takeovers] [--runs results/bench_takeovers] [--report-only]``

Which vehicles (the rule): in each scenario, the passenger cars of its demand (the vTypes listed in
``SCENARIOS``; where a flow draws its vType from a distribution, the vehicles SUMO draws ``passenger``
for at that seed, read from a plain SUMO run of the demand with that seed) that depart within the
scenario's window (seconds after its begin) on a route of at least its ``min_edges`` edges (a trip's:
its from and to), ordered by id; ``--per-seed`` of them are drawn per seed with
``random.Random("SCENARIO:SEED")``, and the trip runs with that seed (SUMO's and the planner's).

Each run: lights ``auto`` (the default), the trip only (the run ends when the ego arrives; simulated time
capped at its departure + the scenario's ``cap_s``), plans capped by samples (``planner.time_budget_s``
raised to 10 s, as in analysis/bench_maneuvers.py, so the machine's load cannot change a seed's run),
FCD of the vehicles within 60 m of the ego, SUMO's warnings in the run's ``run.log``. Each run is its own
process forked from the sweep's warm server (``adrrt_sumo.sweep.launch``), one at a time. What is
measured: ``analysis/takeover_measures.py``. Rows go to ``OUT/takeovers.csv`` as each trip finishes;
trips already there are skipped, so a stopped run continues where it was. ``OUT/takeovers.md`` is the
report (rebuilt after every trip, and with ``--report-only``).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import random
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from analysis.machine import describe  # noqa: E402
from analysis.takeover_measures import JunctionFoes, RunMeasures, measure_run  # noqa: E402
from analysis.takeover_report import write_report  # noqa: E402

DRIVERS = ("ad-rrt-star", "sumo")
FCD_RADIUS_M = 60.0
RUN_TIMEOUT_S = 3600.0


@dataclass(frozen=True)
class TakeoverScenario:
    """One of the wheel's game scenarios: its ``.sumocfg``, the departure window (s after its begin),
    the shortest route taken, the passenger vTypes (None: a flow's drawn type ``passenger``) and the
    simulated time allowed after the departure."""

    name: str
    sumocfg: str
    window_s: tuple[float, float]
    min_edges: int
    car_types: tuple[str, ...] | None
    cap_s: float


SCENARIOS = {s.name: s for s in (
    TakeoverScenario("A10KW", "A10KW.sumocfg", (60.0, 400.0), 4,
                     ("veh_passenger", "veh_mw_passenger", "veh_mwb_passenger"), 360.0),
    TakeoverScenario("bs3d", "bs3d.sumocfg", (20.0, 120.0), 2, None, 180.0),
    TakeoverScenario("fokr_bs_demo", "fokr_bs_demo.sumocfg", (30.0, 300.0), 2, ("veh_car",), 180.0),
    TakeoverScenario("cross", "cross.sumocfg", (0.0, 200.0), 2, None, 180.0),
    TakeoverScenario("cross_demo", "cross_demo.sumocfg", (0.0, 200.0), 2, None, 180.0),
    TakeoverScenario("fkk_in", "fkk_in.sumocfg", (0.0, 200.0), 2, None, 180.0),
)}


def game_dir() -> Path:
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game"


def drawn_types(sc: TakeoverScenario, seed: int, end_s: float, work: Path) -> dict[str, str]:
    """Vehicle id -> the vType SUMO draws for it at ``seed`` (a plain SUMO run of the demand alone, no
    additional files, up to ``end_s``; its tripinfo names each vehicle's type)."""
    from adrrt_sumo.sumo_config import read_sumocfg
    from adrrt_sumo.sumo_home import sumo_binary, sumo_environ

    cfg = read_sumocfg(game_dir() / sc.sumocfg)
    out = work / f"types-{sc.name}-seed{seed}.xml"
    work.mkdir(parents=True, exist_ok=True)
    subprocess.run([str(sumo_binary("sumo")), "-n", str(cfg.net_path), "-r", ",".join(map(str, cfg.route_files)),
                    "--begin", f"{cfg.begin_s:g}", "--end", f"{end_s:g}", "--seed", str(seed),
                    "--tripinfo-output", str(out), "--tripinfo-output.write-unfinished", "true",
                    "--no-warnings", "true", "--no-step-log", "true", "--duration-log.disable", "true",
                    "--xml-validation", "never"], check=True, capture_output=True, env={**os.environ, **sumo_environ()})
    return {el.get("id"): el.get("vType", "") for el in ET.parse(out).getroot().iter("tripinfo")}


def candidates(sc: TakeoverScenario, seed: int, work: Path) -> list[tuple[str, float, int]]:
    """(vehicle id, departure s, route edges) of the scenario's vehicles the rule admits at ``seed``."""
    from adrrt_sumo.sumo_config import read_demand, read_sumocfg

    cfg = read_sumocfg(game_dir() / sc.sumocfg)
    demand = read_demand(cfg.route_files)
    lo, hi = cfg.begin_s + sc.window_s[0], cfg.begin_s + sc.window_s[1]
    vehicles = [v for v in demand.vehicles.values() if v.depart_s is not None and lo <= v.depart_s <= hi]
    for spec in demand.flow_specs.values():
        if spec.period_s is None:  # a random flow's departures are not known before the run
            continue
        k = 0
        while not isinstance(v := spec.vehicle(k), str) and v.depart_s <= hi:
            if v.depart_s >= lo:
                vehicles.append(v)
            k += 1
    types = drawn_types(sc, seed, hi + 1.0, work) if sc.car_types is None else {}
    out = []
    for v in vehicles:
        vtype = types.get(v.id, "") if sc.car_types is None else v.type_id
        cars = ("passenger",) if sc.car_types is None else sc.car_types
        if vtype in cars and len(v.edges) >= sc.min_edges and v.edges[0] != v.edges[-1]:
            out.append((v.id, v.depart_s, len(v.edges)))
    return sorted(out)


def chosen(sc: TakeoverScenario, seed: int, per_seed: int, work: Path) -> list[tuple[str, float, int]]:
    pool = candidates(sc, seed, work)
    return sorted(random.Random(f"{sc.name}:{seed}").sample(pool, min(per_seed, len(pool))), key=lambda v: v[1])


def run_one(sc: TakeoverScenario, vid: str, depart_s: float, seed: int, driver: str, run_dir: Path,
            foes: JunctionFoes) -> RunMeasures:
    from adrrt_sumo.sumo_config import read_sumocfg
    from adrrt_sumo.sweep.launch import launch_run

    step = read_sumocfg(game_dir() / sc.sumocfg).step_length_s or 1.0
    argv = ["--sumocfg", str(game_dir() / sc.sumocfg), f"--ego-id={vid}", "--planner", driver, "--seed", str(seed),
            "--set", f"duration_s={depart_s + sc.cap_s:g}", "--set", "planner.time_budget_s=10.0",
            "--fcd-radius", f"{FCD_RADIUS_M:g}", "--out", str(run_dir), "--force"]
    (run_dir / "summary.json").unlink(missing_ok=True)
    t0 = time.perf_counter()
    done = launch_run(argv, run_dir, timeout_s=RUN_TIMEOUT_S)
    wall = time.perf_counter() - t0
    died = None if (run_dir / "summary.json").is_file() else \
        f"the run's process died (exit code {done.exit_code}; its last line: {done.last_line[:160]})"
    return measure_run(run_dir, foes, comfort_decel_mps2=4.5, max_speed_mps=40.0, step_s=step, wall_s=wall,
                       died=died, ego_id=vid)


def trip_row(sc: TakeoverScenario, vid: str, depart_s: float, n_edges: int, seed: int, runs: Path,
             foes: JunctionFoes) -> dict:
    row = {"scenario": sc.name, "seed": seed, "vehicle": vid, "depart_s": depart_s, "route_edges": n_edges}
    for driver in DRIVERS:
        tag = "ours" if driver != "sumo" else "sumo"
        m = run_one(sc, vid, depart_s, seed, driver, runs / sc.name / f"{vid}-seed{seed}-{driver}", foes)
        row.update({f"{tag}_{k}": v for k, v in asdict(m).items()})
    return row


def read_rows(path: Path) -> list[dict]:
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def append_row(path: Path, row: dict) -> None:
    new = not path.is_file()
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        if new:
            w.writeheader()
        w.writerow(row)


def git_commit() -> str:
    try:
        rev = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return rev + ("+" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def plan(args) -> list[tuple[TakeoverScenario, int, tuple[str, float, int]]]:
    """Every trip, seed by seed, the scenarios in turn within a seed (a stopped run has covered them all)."""
    work = Path(args.runs) / "_types"
    return [(SCENARIOS[name], seed, v) for seed in args.seeds for name in args.scenarios
            for v in chosen(SCENARIOS[name], seed, args.per_seed, work)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    parser.add_argument("--per-seed", type=int, default=2, help="vehicles drawn per scenario and seed")
    parser.add_argument("--scenarios", nargs="+", default=list(SCENARIOS), choices=list(SCENARIOS))
    parser.add_argument("--out", default=str(ROOT / "analysis" / "takeovers"))
    parser.add_argument("--runs", default=str(ROOT / "results" / "bench_takeovers"), help="the runs' folders")
    parser.add_argument("--report-only", action="store_true", help="rebuild the report from the CSV")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / "takeovers.csv"
    command = "python analysis/bench_takeovers.py " + " ".join(sys.argv[1:] if argv is None else argv)
    meta = {"machine": describe("eclipse-sumo", "libsumo", "numba"), "commit": git_commit(),
            "command": command.strip(), "seeds": args.seeds, "per_seed": args.per_seed, "scenarios": args.scenarios}
    meta_path = out / "takeovers.json"  # the command that ran the trips (a --report-only call keeps it)
    if args.report_only:
        saved = json.loads(meta_path.read_text()) if meta_path.is_file() else meta
        write_report(out, read_rows(csv_path), saved, planned=saved.get("planned"))
        return 0
    trips = plan(args)
    meta["planned"] = len(trips)
    meta_path.write_text(json.dumps(meta, indent=1) + "\n")
    done = {(r["scenario"], int(r["seed"]), r["vehicle"]) for r in read_rows(csv_path)}
    print(f"{len(trips)} trips planned, {sum((s.name, k, v[0]) in done for s, k, v in trips)} already done", flush=True)
    foes: dict[str, JunctionFoes] = {}
    for sc, seed, (vid, depart, n_edges) in trips:
        if (sc.name, seed, vid) in done:
            continue
        if sc.name not in foes:
            from adrrt_sumo.sumo_config import read_sumocfg

            foes[sc.name] = JunctionFoes(read_sumocfg(game_dir() / sc.sumocfg).net_path)
        row = trip_row(sc, vid, depart, n_edges, seed, Path(args.runs), foes[sc.name])
        append_row(csv_path, row)
        print(f"{sc.name} {vid} seed {seed}: ours {row['ours_outcome']} {row['ours_travel_time_s']} s, "
              f"SUMO {row['sumo_outcome']} {row['sumo_travel_time_s']} s", flush=True)
        write_report(out, read_rows(csv_path), meta, planned=len(trips))
    write_report(out, read_rows(csv_path), meta, planned=len(trips))
    return 0


if __name__ == "__main__":
    sys.exit(main())
