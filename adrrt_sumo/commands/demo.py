"""``adrrt demo`` and ``replay``: the default scenario end to end, a finished run replayed."""

from __future__ import annotations

import argparse

from adrrt_sumo.sim.command import run_command

__all__ = ["DEMO_SCENARIO", "demo_command", "add_demo_arguments", "replay_command", "add_replay_arguments"]

DEMO_SCENARIO = "grid_three_turns"  # on the shipped default network (sumo_nets/index.toml)


def replay_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.sim.replay import replay_run

    from pathlib import Path

    out = Path(args.out) if args.out else Path(args.run_dir) / "replay"
    fcd = replay_run(Path(args.run_dir), out, gui=not args.headless)
    print(f"replayed {args.run_dir}; its FCD in {fcd}")
    return 0


def demo_command(args: argparse.Namespace) -> int:
    from pathlib import Path

    args.scenario = str(Path(__file__).resolve().parent.parent / "_data" / "scenarios" / f"{DEMO_SCENARIO}.toml")
    args.set = None
    args.planner = None
    args.seed = None
    args.baseline = True
    args.force = True  # the demo's folder is its own: a second demo replaces the first one's outputs
    return run_command(args)


def add_replay_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt replay``."""
    p.add_argument("run_dir", metavar="RUN_DIR", help="a run's output folder")
    p.add_argument("--headless", action="store_true", help="SUMO without its GUI (no display needed)")
    p.add_argument("--out", metavar="DIR", help="where the replay's fcd.xml goes (default RUN_DIR/replay)")


def add_demo_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt demo``."""
    p.add_argument("--out", metavar="DIR")
