"""``adrrt nets``, ``scenarios``, ``edges`` and ``route``: the networks and scenarios known by name, a
network's edges, a lane-level route."""

from __future__ import annotations

import argparse
import json
import math
import sys

from adrrt_sumo.commands.common import check_plot_path
from adrrt_sumo.errors import AdrrtError

__all__ = ["nets_command", "scenarios_command", "edges_command", "add_edges_arguments", "route_command",
           "add_route_arguments"]


def nets_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.network.catalog import default_network, network_index

    default = default_network()
    for entry in network_index().values():
        mark = "*" if entry.name == default else " "
        print(f"{mark} {entry.name:<9} {entry.description}  [{entry.origin}]")
    print("(* default; any other .net.xml or .net.xml.gz path works too)")
    return 0


def scenarios_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.scenario_catalog import shipped_scenarios

    for sc in shipped_scenarios():
        print(f"{sc.name:<20} {sc.kind:<8} {sc.description}")
    print("(adrrt run NAME runs one from any folder; or give a scenario file's path)")
    return 0


def _parse_xy(text: str, flag: str) -> tuple[float, float]:
    parts = text.split(",")
    try:
        x, y = (float(v) for v in parts)
    except ValueError:
        raise AdrrtError(f"{flag} {text!r} must be x,y in network metres, e.g. {flag} 120.5,80") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise AdrrtError(f"{flag} {text!r} must be finite numbers")
    return x, y


def edges_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.network.reading import read_network

    if not (math.isfinite(args.radius) and args.radius > 0):
        raise AdrrtError(f"--radius must be a positive number of metres, got {args.radius:g}")
    xy = _parse_xy(args.near, "--near") if args.near is not None else None
    net = read_network(args.net, with_internal=False)
    if xy is not None:
        import warnings

        with warnings.catch_warnings():  # sumolib without the rtree module: a brute-force search, as fast here
            warnings.simplefilter("ignore")
            near = net.getNeighboringEdges(*xy, args.radius)
        found = sorted(((d, e) for e, d in near), key=lambda de: (de[0], de[1].getID()))
    else:
        found = [(None, e) for e in net.getEdges(withInternal=False)]
    if args.vclass:
        found = [(d, e) for d, e in found if e.allows(args.vclass)]
    rows = []
    for d, e in found:
        rows.append({"id": e.getID(), "distance_m": None if d is None else round(d, 1), "lanes": e.getLaneNumber(),
                     "length_m": round(e.getLength(), 1), "from": e.getFromNode().getID(),
                     "to": e.getToNode().getID(), "name": e.getName() or ""})
    if args.json:
        print(json.dumps(rows, indent=1))
        return 0
    if not rows:
        where = f" within {args.radius:g} m of {args.near}" if args.near is not None else ""
        print(f"no edge{' the ' + args.vclass + ' class may use' if args.vclass else ''}{where}")
        return 0
    for r in rows:
        dist = "" if r["distance_m"] is None else f"{r['distance_m']:7.1f} m  "
        print(f"{dist}{r['id']:<24} {r['lanes']} lane(s) {r['length_m']:8.1f} m  {r['from']} -> {r['to']}"
              + (f"  {r['name']}" if r["name"] else ""))
    x0, y0, x1, y1 = net.getBoundary()
    print(f"{len(rows)} edge(s); the network spans x {x0:.0f}..{x1:.0f}, y {y0:.0f}..{y1:.0f} m")
    return 0


def route_command(args: argparse.Namespace) -> int:
    from adrrt_sumo.network.lane_graph import load_lane_graph
    from adrrt_sumo.errors import NoRoute
    from adrrt_sumo.route.route import plan_route, u_turn_note
    from adrrt_sumo.route.snapping import parse_place

    if args.u_turn_penalty is not None and not (math.isfinite(args.u_turn_penalty) and args.u_turn_penalty >= 0):
        raise AdrrtError(f"--u-turn-penalty must be a finite number >= 0, got {args.u_turn_penalty:g}")
    if not (math.isfinite(args.lane_change_penalty) and args.lane_change_penalty >= 0):
        raise AdrrtError(f"--lane-change-penalty must be a finite number >= 0, got {args.lane_change_penalty:g}")
    check_plot_path(args.plot)
    lane_graph = load_lane_graph(args.net, vclass=args.vclass, lane_change_penalty_m=args.lane_change_penalty)
    origin, destination = parse_place(args.origin), parse_place(args.destination)
    options = dict(cost=args.cost, forbidden_edges=args.forbid or ())
    u_free = not args.allow_u_turns and args.u_turn_penalty is None
    try:
        route = plan_route(lane_graph, origin, destination, allow_u_turns=args.allow_u_turns,
                           u_turn_penalty=args.u_turn_penalty, **options)
    except NoRoute as exc:
        note = u_turn_note(lane_graph, origin, destination, None, **options) if u_free else None
        raise NoRoute(f"{exc}; {note} (--u-turn-penalty or --allow-u-turns takes it)" if note else str(exc)) \
            from None
    note = u_turn_note(lane_graph, origin, destination, route, **options) if u_free else None
    if note:
        print(f"adrrt: note: {note} (--u-turn-penalty or --allow-u-turns takes it)", file=sys.stderr)
    if args.plot:
        from adrrt_sumo.report.plots import plot_route

        plot_route(lane_graph, route, args.plot)
    if args.json:
        data = route.to_dict()
        if not args.with_geometry:
            data.pop("reference_path")
        print(json.dumps(data, indent=2))
        return 0
    for anchor, word in ((route.origin, "from"), (route.destination, "to")):
        snap = f" (snapped {anchor.snap_distance_m:.1f} m)" if anchor.snap_distance_m > 0 else ""
        pos = f" at {anchor.pos_m:.1f} m" if anchor.pos_m is not None else ""
        print(f"{word:>4} {anchor.query} -> edge {anchor.edge}{pos}{snap}")
    events = [(t.at_m, 0, t) for t in route.turns if t.kind != "straight"]
    events += [(c.earliest_m, 1, c) for c in route.lane_changes]
    for _, _, ev in sorted(events, key=lambda e: (e[0], e[1])):
        if hasattr(ev, "junction"):
            light = f", signal {ev.tls}" if ev.tls else ""
            print(f"{ev.at_m:8.1f} m  {ev.kind:<12} at junction {ev.junction} into {ev.to_edge}{light}")
        else:
            print(f"{ev.earliest_m:8.1f} m  lane change {ev.side} on {ev.edge}: lane {ev.from_index} -> "
                  f"{ev.to_index} before {ev.latest_m:.1f} m ({ev.reason})")
    straight = sum(1 for t in route.turns if t.kind == "straight")
    print(f"{len(route.edges)} edges, {len(route.turns)} junctions ({straight} straight), "
          f"{len(route.lane_changes)} lane changes")
    print(f"length {route.length_m:.1f} m, free-flow time {route.time_s:.1f} s")
    if args.plot:
        print(f"plot written to {args.plot}")
    return 0


def add_edges_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt edges``."""
    p.add_argument("--net", default="grid", help="network name (see `adrrt nets`) or .net.xml(.gz) path")
    p.add_argument("--near", metavar="X,Y", help="only edges within --radius of this point (network metres)")
    p.add_argument("--radius", type=float, default=50.0, metavar="M", help="with --near (default 50 m)")
    p.add_argument("--vclass", default="passenger",
                   help="only edges this vehicle class may use (default passenger; '' for every edge)")
    p.add_argument("--json", action="store_true")


def add_route_arguments(p: argparse.ArgumentParser) -> None:
    """The arguments of ``adrrt route``."""
    p.add_argument("--net", default="grid", help="network name (see `adrrt nets`) or .net.xml path")
    p.add_argument("--from", dest="origin", required=True, help="edge id, lane id, or x,y in metres")
    p.add_argument("--to", dest="destination", required=True, help="edge id, lane id, or x,y in metres")
    p.add_argument("--cost", choices=["distance", "time"], default="distance")
    p.add_argument("--vclass", default="passenger", help="SUMO vehicle class (default passenger)")
    p.add_argument("--lane-change-penalty", type=float, default=10.0, metavar="M",
                   help="cost of one lane change in metres (default 10)")
    p.add_argument("--allow-u-turns", action="store_true", help="take U-turns (turnarounds) at no extra cost")
    p.add_argument("--u-turn-penalty", type=float, metavar="COST",
                   help="take U-turns at this extra cost (m, or s with --cost time); default: none taken")
    p.add_argument("--forbid", nargs="*", metavar="EDGE", help="edges the route must not use")
    p.add_argument("--json", action="store_true", help="print the route as JSON")
    p.add_argument("--with-geometry", action="store_true", help="with --json: include the reference path")
    p.add_argument("--plot", metavar="FILE.png", help="draw the network and the route")
