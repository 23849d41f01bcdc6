"""``adrrt run``: its arguments and what it does, importable without the rest of the CLI (a sweep's run
processes start here: ``python -m adrrt_sumo.sim.command SCENARIO.toml ...`` is ``adrrt run ...``)."""

from __future__ import annotations

import argparse
import math
import os
import sys
from collections.abc import Sequence

from adrrt_sumo.errors import run_guarded

__all__ = ["RUN_DESCRIPTION", "add_run_arguments", "run_command", "main", "simulated", "print_summary", "print_fleet",
           "default_folder", "run_folder"]

RUN_DESCRIPTION = "Exit code 0: arrived without collision; 1: not; 2: bad input."


def add_run_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", metavar="SCENARIO.toml", nargs="?",
                   help="a scenario file, or a shipped scenario's name (adrrt scenarios lists them); or give "
                        "--sumocfg instead")
    p.add_argument("--sumocfg", metavar="FILE", help="run in your own SUMO configuration (its network, demand, "
                   "additional files and options) without a scenario file")
    p.add_argument("--from", dest="origin", metavar="EDGE", help="with --sumocfg: where the ego starts "
                   "(an id that starts with '-': --from=-ID)")
    p.add_argument("--to", dest="destination", metavar="EDGE", help="with --sumocfg: the ego's destination")
    p.add_argument("--depart", type=float, metavar="S", help="with --sumocfg: when the ego enters (s; default: "
                   "the configuration's begin + 2 s)")
    p.add_argument("--ego-id", metavar="VEH", help="take over this vehicle of the demand at its departure: it keeps "
                   "its vType's size and limits and drives its own route (--from / --to not needed)")
    p.add_argument("--lights", choices=("auto", "fixed", "as-is"), help="traffic-light programs: auto (default: "
                   "fixed-time copies of programs that hold a phase for more than 300 s, as the SUMO wheel's game "
                   "scenarios do), fixed (copies of every light's, at most 30 s a phase) or as-is")
    p.add_argument("--planner", help="ad-rrt-star, ad-rrt-star:paper (Algorithm 1 as written), rrt-star, or sumo "
                                     "(SUMO's own driver)")
    p.add_argument("--seed", type=int)
    p.add_argument("--out", metavar="DIR", help="output folder (default results/NAME-PLANNER-seedK)")
    p.add_argument("--baseline", action="store_true", help="also drive the trip with SUMO's own driver")
    p.add_argument("--force", action="store_true", help="replace an earlier run's outputs in --out")
    p.add_argument("--fcd-radius", type=float, default=0.0, metavar="M",
                   help="fcd.xml also holds the vehicles within M metres of the ego (default 0: the ego only)")
    how = p.add_mutually_exclusive_group()
    how.add_argument("--gui", action="store_true", help="the same loop in sumo-gui, over TraCI (needs a display)")
    how.add_argument("--traci", action="store_true", help="the same loop over TraCI with a headless SUMO process "
                     "(libsumo is the default: in process, faster)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE",
                   help="override a scenario key (dotted, value as TOML), e.g. --set planner.lookahead_m=30")


def _count(n: int, noun: str) -> str:
    """``n`` and the noun, plural unless ``n`` is 1.

    >>> _count(1, "lane change"), _count(2, "lane change")
    ('1 lane change', '2 lane changes')
    """
    return f"{n} {noun}{'' if n == 1 else 's'}"


def simulated(summary) -> str:
    """The simulated time of a run's summary, counted from the run's begin, with SUMO's clock when the
    run began later than 0 s.

    >>> from adrrt_sumo.metrics.summary import RunSummary
    >>> print(simulated(RunSummary("s", "sumo", 1, begin_s=54000.0, sim_time_s=28.1)))
    28.1 s simulated (SUMO's clock 54000-54028.1 s)
    >>> print(simulated(RunSummary("s", "sumo", 1, sim_time_s=28.1)))
    28.1 s simulated
    """
    text = f"{summary.sim_time_s:.1f} s simulated"
    if summary.begin_s:
        text += f" (SUMO's clock {summary.begin_s:g}-{summary.begin_s + summary.sim_time_s:.1f} s)"
    return text


def print_summary(summary, out_dir, limits=None) -> None:
    """``limits``: the scenario's ego (its ``max_lat_accel_mps2`` and ``min_turn_radius_m``), printed
    beside what was driven."""
    s = summary
    print(f"{s.scenario} [{s.driver}, seed {s.seed}]: {s.outcome}{' (' + s.reason + ')' if s.reason else ''}")
    if s.travel_time_s is not None:
        ahead = s.route_length_m - s.route_entry_m
        entered = f" from where it entered, {s.route_entry_m:.0f} m along its route" if s.route_entry_m > 0.5 else ""
        print(f"travel time {s.travel_time_s:.1f} s, distance {s.distance_m:.1f} m of {ahead:.1f} m{entered}")
    gap = "-" if s.min_gap_m is None else f"{s.min_gap_m:g} m"
    if s.min_gap_leader:  # two measures, in general of two pairs: each names its own
        gap += f" (to {s.min_gap_leader}, its leader, at {s.min_gap_time_s:g} s)"
    ttc = "-" if s.min_ttc_s is None else f"{s.min_ttc_s:g} s"
    if s.min_ttc_foe:
        ttc += f" with {s.min_ttc_foe} at {s.min_ttc_time_s:g} s, {s.min_ttc_encounter}"
    if s.ssm_conflicts is not None:
        own_gap = "-" if s.own_min_gap_m is None else f"{s.own_min_gap_m:g} m"
        own_ttc = "-" if s.own_min_ttc_s is None else f"{s.own_min_ttc_s:g} s"
        ttc += f" (SUMO's SSM, {s.ssm_conflicts} conflict(s); our own per-step measure: gap {own_gap}, TTC {own_ttc})"
    if s.own_min_clearance_m is not None:  # in any direction: also a car beside the ego
        ttc += (f"; closest {s.own_min_clearance_m:g} m box to box (to {s.min_clearance_vehicle} at "
                f"{s.min_clearance_time_s:g} s)")
    print(f"{_count(s.lane_changes, 'lane change')}, turns {s.turns_made}/{s.turns_on_route}, "
          f"{_count(s.collisions, 'collision')} (SUMO saw {s.collisions_sumo}, our overlap check {s.collisions_own}), "
          f"min gap {gap}, min TTC {ttc}")
    if s.max_lat_accel_mps2 is not None:
        def f(v, unit):
            return "-" if v is None else f"{v:.2f} {unit}"
        lat_limit = f", limit {limits.max_lat_accel_mps2:g}" if limits is not None else ""
        radius_limit = f" (limit {limits.min_turn_radius_m:g} m)" if limits is not None else ""
        print(f"driven: lateral accel max {f(s.max_lat_accel_mps2, 'm/s2')} (p95 {f(s.p95_lat_accel_mps2, 'm/s2')}"
              f"{lat_limit}), min turn radius "
              f"{'straight' if s.min_turn_radius_m is None else f(s.min_turn_radius_m, 'm')}{radius_limit}, "
              f"accel {f(s.max_accel_mps2, 'm/s2')}, decel {f(s.max_decel_mps2, 'm/s2')}, "
              f"jerk p95 {f(s.p95_abs_jerk_mps3, 'm/s3')}"
              + ("" if s.max_tracking_error_m is None else f", off its path by up to {s.max_tracking_error_m:.2f} m"))
    if s.tight_turns_on_route:
        print(f"{_count(s.tight_turns_on_route, 'turn')} on the route tighter than the ego can take (down to radius "
              f"{s.tightest_route_radius_m:g} m): driven at the ego's radius, off the lane's centre")
    if s.replans:
        kept = ", ".join(f"{getattr(s, 'replans_' + key)} {label}" for key, label in (
            ("too_sharp", "too sharp to drive"), ("too_late", "curving too soon to brake for"), ("no_solution", "unsolved"), ("blocked_ends", "start/goal blocked"),
            ("no_free_region", "no free region")) if getattr(s, "replans_" + key))
        timing = ""
        if s.planning_time_p50_ms is not None:
            timing = (f", planning p50 {s.planning_time_p50_ms:g} ms p95 {s.planning_time_p95_ms:g} ms "
                      f"max {s.planning_time_max_ms:g} ms, nodes/plan {s.nodes_per_plan_mean:g}")
        print(f"{_count(s.replans, 'replan')} ({s.replans_failed} kept the previous path{': ' + kept if kept else ''})"
              f"{timing}")
    if s.plans_time_capped:
        print(f"{s.plans_time_capped} plan(s) ended at their time ceiling, not their sample cap: this run depends "
              f"on the machine's speed")
    print(f"{simulated(s)} in {s.wall_time_s:.1f} s; outputs in {out_dir}")


def run_command(args: argparse.Namespace) -> int:
    """``adrrt run``: one closed-loop run (and with ``--baseline`` SUMO's driver on the same trip)."""
    from pathlib import Path

    from adrrt_sumo.files import prepare_out_dir
    from adrrt_sumo.planner.names import SUMO_DRIVER
    from adrrt_sumo.sim.closed_loop import RUN_OUTPUTS
    from adrrt_sumo.errors import ScenarioError
    from adrrt_sumo.scenario import SEED_MAX, parse_override
    from adrrt_sumo.sim.closed_loop import prepare_run, run_scenario

    overrides = dict(parse_override(o) for o in (getattr(args, "set", None) or []))
    scenario = _scenario_of(args, overrides)
    planner = args.planner or scenario.planner.driver
    if scenario.automated is not None:
        return _run_fleet_command(args, scenario, planner)
    prepared = prepare_run(scenario, planner)  # bad input fails here, before anything is written
    seed = scenario.seed if args.seed is None else args.seed
    if not 0 <= seed <= SEED_MAX:
        raise ScenarioError(f"--seed must lie in [0, {SEED_MAX}] (SUMO's range), got {seed}")
    fcd_radius = getattr(args, "fcd_radius", 0.0)
    if not (math.isfinite(fcd_radius) and fcd_radius >= 0):
        raise ScenarioError(f"--fcd-radius must be a finite number of metres >= 0, got {fcd_radius:g}")
    out = Path(args.out) if args.out else default_folder(args, scenario, planner, seed)
    if "--" in str(out.resolve()):  # SUMO echoes its options into an XML comment in every output
        raise ScenarioError(f"--out {out}: SUMO cannot write outputs under a path that contains '--'")
    # an earlier run's outputs in a folder the user named are kept unless --force; our default folder's
    # are replaced
    prepare_out_dir(out, owned=RUN_OUTPUTS, force=getattr(args, "force", False) or not args.out)
    interface = "gui" if getattr(args, "gui", False) else "traci" if getattr(args, "traci", False) else "libsumo"
    # SUMO resolves a relative path inside a file against that file's folder: the run's paths are absolute
    summary = run_scenario(scenario, out.resolve(), planner=planner, seed=seed, prepared=prepared,
                           fcd_radius_m=fcd_radius, interface=interface)
    print_summary(summary, out, scenario.ego)
    if args.baseline and planner != SUMO_DRIVER and summary.outcome != "interrupted":
        # libsumo runs one simulation per process (a second start in the same process can crash), so the
        # baseline runs in a child process
        import subprocess

        base_out = out / "baseline-sumo"
        sets = [x for o in (getattr(args, "set", None) or []) for x in ("--set", o)]
        subprocess.run([sys.executable, "-m", "adrrt_sumo.sim.command", *_scenario_args(args), "--planner",
                        SUMO_DRIVER, "--seed", str(seed), "--out", str(base_out), "--force", *sets], check=False)
    if summary.outcome == "interrupted":  # its outputs so far are written; the baseline is not run
        return 130
    return 0 if summary.outcome == "arrived" else 1  # a run with a collision has outcome "collision"


def default_folder(args: argparse.Namespace, scenario, planner: str, seed: int):
    """The run's folder without ``--out``: ``results/NAME[-TRIP]-PLANNER-seedK`` under the current folder
    (a fleet's: ``results/NAME-PLANNER-seedK``)."""
    from pathlib import Path

    from adrrt_sumo.files import safe_name

    tag = "" if scenario.automated is not None else _trip_tag(args, scenario)
    return Path("results") / safe_name(f"{scenario.name}{tag}-{planner}-seed{seed}")


def run_folder(argv: Sequence[str]):
    """The folder ``adrrt run ARGV`` writes into: its ``--out``, or the default one (``default_folder``).
    Bad input raises the ``AdrrtError`` the run would."""
    from pathlib import Path

    from adrrt_sumo.scenario import parse_override

    parser = argparse.ArgumentParser(prog="adrrt run")
    add_run_arguments(parser)
    args = parser.parse_args(list(argv))
    if args.out:
        return Path(args.out)
    scenario = _scenario_of(args, dict(parse_override(o) for o in (args.set or [])))
    return default_folder(args, scenario, args.planner or scenario.planner.driver,
                          scenario.seed if args.seed is None else args.seed)


def _trip_tag(args: argparse.Namespace, scenario) -> str:
    """What tells one trip of a scenario from another in the default folder's name: the taken-over
    vehicle (``-VEH``), or ``--from``/``--to`` of a ``--sumocfg`` run (``-FROM-TO``); "" for a scenario file's
    own trip. Two ``--ego-id`` runs of one configuration no longer write into the same folder."""
    if scenario.ego is not None and scenario.ego.vehicle_id:
        return f"-{scenario.ego.vehicle_id}"
    if getattr(args, "sumocfg", None) and getattr(args, "origin", None) and getattr(args, "destination", None):
        return f"-{args.origin}-{args.destination}"
    return ""


def _run_fleet_command(args: argparse.Namespace, scenario, planner: str) -> int:
    """``adrrt run`` of a scenario with ``[automated]``: a share of its traffic driven by ``planner``."""
    from pathlib import Path

    from adrrt_sumo.errors import ScenarioError
    from adrrt_sumo.files import prepare_out_dir
    from adrrt_sumo.scenario import SEED_MAX
    from adrrt_sumo.sim.fleet import FLEET_OUTPUTS, prepare_fleet, run_fleet

    for flag, given in (("--baseline", args.baseline), ("--gui", getattr(args, "gui", False)),
                        ("--traci", getattr(args, "traci", False)), ("--fcd-radius", getattr(args, "fcd_radius", 0.0))):
        if given:
            raise ScenarioError(f"{flag} is for one ego; a scenario with [automated] runs a fleet (its baseline: "
                                "--planner sumo, the same vehicles driven by SUMO)")
    prepared = prepare_fleet(scenario, planner)
    seed = scenario.seed if args.seed is None else args.seed
    if not 0 <= seed <= SEED_MAX:
        raise ScenarioError(f"--seed must lie in [0, {SEED_MAX}] (SUMO's range), got {seed}")
    out = Path(args.out) if args.out else default_folder(args, scenario, planner, seed)
    if "--" in str(out.resolve()):
        raise ScenarioError(f"--out {out}: SUMO cannot write outputs under a path that contains '--'")
    prepare_out_dir(out, owned=FLEET_OUTPUTS, force=getattr(args, "force", False) or not args.out)
    s = run_fleet(scenario, out.resolve(), planner=planner, seed=seed, prepared=prepared)
    print_fleet(s, out)
    return 130 if s.outcome == "interrupted" else 0 if s.outcome == "arrived" else 1


def print_fleet(s, out_dir) -> None:
    def f(v, unit=""):
        return "-" if v is None else f"{v:g}{unit}"

    def f1(v):
        return "-" if v is None else f"{v:.1f} s"

    what = f"share {s.share:g}" if s.share is not None else f"count {s.count}"
    print(f"{s.scenario} [{s.driver}, {what}, seed {s.seed}]: {s.outcome}{' (' + s.reason + ')' if s.reason else ''}")
    group = "chosen (SUMO drives them, the control group)" if s.driver == "sumo" else "automated"
    print(f"{group}: {s.automated_arrived}/{s.automated} arrived ({s.max_automated_at_once} at once"
          + (f"; {s.not_automated} left to SUMO, e.g. {s.not_automated_reasons.split('; ')[0][:140]}"
             if s.not_automated else "") + "), "
          f"{_count(s.collisions, 'collision')} (SUMO saw {s.collisions_sumo}, our overlap check {s.collisions_own}), "
          f"planning p95 {f(s.av_planning_time_p95_ms, ' ms')} (worst vehicle), driven lateral accel max "
          f"{f(s.av_max_lat_accel_mps2, ' m/s2')}, min turn radius {f(s.av_min_turn_radius_m, ' m')}")
    print(f"traffic: {s.vehicles_arrived}/{s.vehicles_departed} vehicles arrived, throughput "
          f"{f(s.throughput_veh_per_h, ' veh/h')}, travel time mean {f1(s.travel_time_mean_s)} (SUMO-driven "
          f"{f1(s.travel_time_sumo_driven_mean_s)}, automated {f1(s.travel_time_automated_mean_s)}), "
          f"delay mean {f1(s.delay_mean_s)} (SUMO-driven {f1(s.delay_sumo_driven_mean_s)}, automated "
          f"{f1(s.delay_automated_mean_s)}), teleports {f(s.teleports)}, SUMO collisions "
          f"{s.traffic_collisions_sumo}, SSM conflicts {s.ssm_conflicts} ({s.ssm_conflicts_automated} with an "
          f"automated vehicle)")
    per = "" if s.wall_per_automated_step_ms is None else \
        f", {s.wall_per_automated_step_ms:g} ms per automated vehicle per step"
    print(f"{simulated(s)} in {s.wall_time_s:.1f} s (SUMO {s.wall_sumo_step_s:.1f} s, automated "
          f"vehicles {s.wall_automated_s:.1f} s{per}); outputs in {out_dir}")


def _scenario_of(args: argparse.Namespace, overrides: dict):
    """The scenario the arguments name: a scenario file, or a .sumocfg with --from and --to."""
    from pathlib import Path

    from adrrt_sumo.errors import ScenarioError
    from adrrt_sumo.scenario import apply_overrides, load_scenario, scenario_from_dict
    from adrrt_sumo.sumo_config import read_sumocfg

    cfg_path = getattr(args, "sumocfg", None)
    ego_id = getattr(args, "ego_id", None)
    if ego_id is not None:
        overrides = {**overrides, "ego.id": ego_id}
    if args.scenario and cfg_path:
        raise ScenarioError("give a scenario file or --sumocfg, not both (a scenario file may name its sumocfg)")
    if getattr(args, "lights", None) is not None:
        overrides = {**overrides, "lights": args.lights}
    if args.scenario:
        for flag in ("origin", "destination", "depart"):
            if getattr(args, flag, None) is not None:
                raise ScenarioError(f"--{ {'origin': 'from', 'destination': 'to'}.get(flag, flag)} goes with --sumocfg; "
                                    "a scenario file says it in [ego]")
        return load_scenario(_scenario_path(args.scenario), overrides)
    if not cfg_path:
        raise ScenarioError("give a scenario file (SCENARIO.toml) or --sumocfg FILE --from EDGE --to EDGE")
    if not (args.origin and args.destination) and ego_id is None:
        raise ScenarioError("--sumocfg needs --from EDGE and --to EDGE (where the ego starts and ends), "
                            "or --ego-id VEH")
    cfg = read_sumocfg(cfg_path)
    depart = cfg.begin_s + 2.0 if args.depart is None else args.depart
    ego = {"depart_s": depart, **({"from": args.origin} if args.origin else {}),
           **({"to": args.destination} if args.destination else {})}
    raw = {"name": Path(cfg_path).stem.replace(".sumocfg", ""), "sumocfg": str(Path(cfg_path).resolve()), "ego": ego}
    if overrides:
        apply_overrides(raw, overrides, cfg_path)
    return scenario_from_dict(raw, cfg_path, Path.cwd())


def _scenario_path(text: str) -> str:
    """A scenario file's path, or the shipped scenario ``text`` names (``arterial_overtake``); a name
    that is neither is an error listing the shipped ones."""
    from adrrt_sumo.errors import ScenarioError
    from adrrt_sumo.scenario_catalog import find_scenario, shipped_scenarios

    shipped = find_scenario(text)
    if shipped is not None:
        return str(shipped)
    if not os.path.exists(text) and not text.endswith(".toml") and os.sep not in text:
        names = ", ".join(s.name for s in shipped_scenarios())
        raise ScenarioError(f"no scenario file {text!r} and no shipped scenario of that name (shipped: {names}; "
                            "`adrrt scenarios` lists them)")
    return text


def _scenario_args(args: argparse.Namespace) -> list[str]:
    """The arguments that name the same scenario again (for the baseline's own process)."""
    lights = ["--lights", args.lights] if getattr(args, "lights", None) else []
    if args.scenario:
        return [str(args.scenario)] + (["--ego-id", args.ego_id] if getattr(args, "ego_id", None) else []) + lights
    out = ["--sumocfg", str(args.sumocfg)] + lights
    out += ["--from", args.origin] if args.origin else []
    out += ["--to", args.destination] if args.destination else []
    out += ["--ego-id", args.ego_id] if getattr(args, "ego_id", None) else []
    return out + (["--depart", repr(args.depart)] if args.depart is not None else [])


def main(argv: Sequence[str] | None = None) -> int:
    """``adrrt run`` with ``argv``; a process started by a sweep dies with the process named in
    ``ADRRT_DIE_WITH`` (see ``adrrt_sumo.lifeline``)."""
    if os.environ.get("ADRRT_DIE_WITH", "").isdigit():
        from adrrt_sumo.lifeline import die_with

        die_with(int(os.environ.pop("ADRRT_DIE_WITH")))
    parser = argparse.ArgumentParser(prog="adrrt run", description=RUN_DESCRIPTION)
    add_run_arguments(parser)
    return run_guarded(run_command, parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
