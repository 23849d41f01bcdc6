"""The ``adrrt`` command line: its subcommands (``commands/``, ``adrrt run`` in ``sim/command``) put
together. Errors become one line on stderr and exit code 2, no traceback."""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable, Sequence

from adrrt_sumo.commands import demo, network, plan, sweep
from adrrt_sumo.commands.demo import DEMO_SCENARIO
from adrrt_sumo.errors import run_guarded
from adrrt_sumo.sim.command import RUN_DESCRIPTION, add_run_arguments, run_command

__all__ = ["main", "build_parser", "DEMO_SCENARIO"]

PLACE_OPTIONS = ("--from", "--to")  # their values are often OpenStreetMap edge ids such as -7782975#3


def _join_negative_places(argv: list[str]) -> list[str]:
    """``--from -123#0`` as ``--from=-123#0`` (argparse would take the id for an option).

    >>> _join_negative_places(["route", "--from", "-7782975#3", "--to", "B"])
    ['route', '--from=-7782975#3', '--to', 'B']
    """
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] in PLACE_OPTIONS and i + 1 < len(argv) and argv[i + 1].startswith("-") and \
                not argv[i + 1].startswith("--"):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
            continue
        out.append(argv[i])
        i += 1
    return out


def _add(sub, name: str, command: Callable[[argparse.Namespace], int],
         add_arguments: Callable[[argparse.ArgumentParser], None] | None = None, **kwargs) -> None:
    """The subcommand ``name``: its parser (``kwargs``: help, description), arguments and function."""
    p = sub.add_parser(name, **kwargs)
    if add_arguments is not None:
        add_arguments(p)
    p.set_defaults(func=command)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="adrrt", description="Route and maneuver planning in SUMO (AD-RRT*).")
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="say what happens on stderr (-v: steps, -vv: details)")
    sub = parser.add_subparsers(dest="command", required=True)
    _add(sub, "nets", network.nets_command, help="list the networks known by name")
    _add(sub, "scenarios", network.scenarios_command, help="list the shipped scenarios (adrrt run NAME)")
    _add(sub, "edges", network.edges_command, network.add_edges_arguments,
         help="the edges of a network near a point (ids for --from / --to)")
    _add(sub, "route", network.route_command, network.add_route_arguments,
         help="lane-level A* route with turns and lane changes")
    _add(sub, "plan", plan.plan_command, plan.add_plan_arguments, help="plan a 2D problem file with RRT* or AD-RRT*",
         description="Exit code 0: solved; 1: no solution within the budget; 2: bad input.")
    _add(sub, "run", run_command, add_run_arguments, help="run a closed-loop scenario in SUMO",
         description=RUN_DESCRIPTION)
    _add(sub, "sweep", sweep.sweep_command, sweep.add_sweep_arguments,
         help="run a sweep (scenarios x densities x seeds x planners)",
         description="Exit code 0: every run finished; 1: some failed; 2: bad input.")
    _add(sub, "merge", sweep.merge_command, sweep.add_merge_arguments,
         help="gather the results of sweep shards run into separate folders")
    _add(sub, "report", sweep.report_command, sweep.add_report_arguments,
         help="tables, plots and a markdown report of a sweep folder")
    _add(sub, "replay", demo.replay_command, demo.add_replay_arguments,
         help="replay a finished run in sumo-gui (its run.sumocfg, the ego's written poses)",
         description="Exit code 0: replayed; 2: bad input.")
    _add(sub, "demo", demo.demo_command, demo.add_demo_arguments,
         help="the default scenario end to end (three turns through traffic on the default grid), with the "
              "SUMO-driver baseline")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = _join_negative_places(list(sys.argv[1:] if argv is None else argv))
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=(logging.WARNING, logging.INFO, logging.DEBUG)[min(args.verbose, 2)],
                        format="%(asctime)s %(name)s: %(message)s" if args.verbose else "adrrt: warning: %(message)s",
                        datefmt="%H:%M:%S", stream=sys.stderr)
    return run_guarded(args.func, args)


if __name__ == "__main__":
    sys.exit(main())
