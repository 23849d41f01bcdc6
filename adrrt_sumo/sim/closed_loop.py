"""The closed loop: SUMO steps, live obstacles, AD-RRT* (or RRT*) maneuvers, write-back, safety metrics.

Per step (``step_length_s``): read the vehicles around the ego (context subscription) -> check collisions
(SUMO's report and our own footprint overlap) -> replan when due (``replan_hz``) or when the path is
blocked -> speed from IDM (leader along the path, red lights, curvature) -> advance along the path ->
``moveToXY`` the ego's next pose (validated) -> ``simulationStep``.

Maneuvers: the target is the route's reference path (which already moves into the lanes the turns need),
shifted into the adjacent lane around a slow or stopped leader when that lane has a safe gap. The local
problem spans the ego and a goal ``lookahead_m`` ahead on the target (or short of the leader), inside the
drivable area, around the other vehicles' predicted footprints; the planner's path is shortcut, rounded,
and joined to the target beyond the goal.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from adrrt_sumo.errors import AdrrtError, InvalidProblem, ScenarioError, SimulationError
from adrrt_sumo.network.catalog import resolve_network
from adrrt_sumo.network.lane_graph import LaneGraph, load_lane_graph
from adrrt_sumo.obstacles.live import DrivableArea, TrafficView, VehicleState, box, centre_to_sumo, sumo_to_centre
from adrrt_sumo.planner.api import PLANNERS, plan
from adrrt_sumo.planner.collision import PolygonCollisionChecker
from adrrt_sumo.planner.problem import PlanningProblem
from adrrt_sumo.planner.result import Termination
from adrrt_sumo.route.route import Route, plan_route
from adrrt_sumo.route.snapping import parse_place
from adrrt_sumo.scenario import Scenario
from adrrt_sumo.sim.session import SumoSession
from adrrt_sumo.sim.traffic import generate_background_traffic
from adrrt_sumo.metrics.safety import CollisionLog, footprint_overlaps, gap_and_ttc
from adrrt_sumo.metrics.summary import RunSummary
from adrrt_sumo.trajectory.path import DrivePath, chaikin, resample, smooth_polyline
from adrrt_sumo.trajectory.speed import IDM

__all__ = ["RunSummary", "prepare_run", "run_scenario", "EGO_ID"]

EGO_ID = "ego"
CONFLICT_HORIZON_S = 1.5  # how far ahead in time the ego keeps clear of where others may go
CLEARANCE_M = 0.4  # lateral margin the local planner keeps to other vehicles' predicted boxes


@dataclass(frozen=True)
class PreparedRun:
    scenario: Scenario
    net_path: Path
    lane_graph: LaneGraph
    route: Route


def prepare_run(scenario: Scenario, planner: str | None = None) -> PreparedRun:
    """Everything that can fail on bad input, before anything is written: network, route, scripted
    vehicles' edges, planner name."""
    name = planner or scenario.planner.name
    if name not in PLANNERS and name != "sumo":
        raise ScenarioError(f"unknown planner {name!r}; choose from {', '.join(PLANNERS)} or sumo")
    net_path = resolve_network(scenario.net)
    lane_graph = load_lane_graph(net_path)
    route = plan_route(lane_graph, parse_place(scenario.ego.origin), parse_place(scenario.ego.destination))
    for v in scenario.vehicles:
        for e in v.route:
            if e not in lane_graph.edge_lanes:
                raise ScenarioError(f"{scenario.source}: vehicle {v.id!r} uses unknown edge {e!r}")
    return PreparedRun(scenario, net_path, lane_graph, route)


def _write_scripted_routes(scenario: Scenario, path: Path) -> None:
    ego = scenario.ego
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>",
             f'    <vType id="ego_type" vClass="passenger" length="{ego.length_m:g}" width="{ego.width_m:g}" '
             f'maxSpeed="{ego.max_speed_mps:g}" color="1,0,0"/>',
             ]
    for v in scenario.vehicles:
        lines.append(f'    <vType id="scripted_{v.id}" vClass="passenger" color="0,0,1" maxSpeed="{v.max_speed_mps:g}" '
                     'lcStrategic="-1" lcSpeedGain="0" lcKeepRight="0" lcCooperative="0"/>')
    for v in sorted(scenario.vehicles, key=lambda v: v.depart_s):
        stop = ""
        if v.stop_pos_m is not None:
            lane = v.stop_lane if v.stop_lane is not None else v.depart_lane
            stop = (f'\n        <stop lane="{v.route[0]}_{lane}" endPos="{v.stop_pos_m:g}" '
                    f'duration="{v.stop_duration_s:g}"/>')
        lines.append(f'    <vehicle id="{v.id}" type="scripted_{v.id}" depart="{v.depart_s:g}" '
                     f'departLane="{v.depart_lane}" departPos="{v.depart_pos_m:g}" departSpeed="0">\n'
                     f'        <route edges="{" ".join(v.route)}"/>{stop}\n    </vehicle>')
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n")


class _Ego:
    """The controlled ego: its path, arc length on it, speed, and the last pose written to SUMO."""

    def __init__(self, path: DrivePath, s: float, speed: float) -> None:
        self.path = path
        self.s = s
        self.v = speed
        self.a = 0.0
        self.last_xy: tuple[float, float] | None = None


def _offset_path(ref: DrivePath, s_from: float, s_to: float, offset_m: float, ramp_m: float) -> np.ndarray:
    """The reference shifted sideways by ``offset_m`` (left positive) between two arc lengths, with smooth
    ramps of ``ramp_m`` on both ends; returns points from ``s_from - ramp_m`` to ``s_to + ramp_m``."""
    s = np.arange(max(0.0, s_from - ramp_m), min(ref.length_m, s_to + ramp_m), 1.0)
    pts = np.array([ref.pose_at(x) for x in s])
    w = np.clip(np.minimum((s - (s_from - ramp_m)) / ramp_m, ((s_to + ramp_m) - s) / ramp_m), 0, 1)
    w = w * w * (3 - 2 * w)
    nx, ny = -np.sin(pts[:, 2]), np.cos(pts[:, 2])
    return np.column_stack([pts[:, 0] + w * offset_m * nx, pts[:, 1] + w * offset_m * ny])


def run_scenario(scenario: Scenario, out_dir: Path, *, planner: str | None = None, seed: int | None = None,
                 prepared: PreparedRun | None = None, write_outputs: bool = True) -> RunSummary:
    """Run one scenario into ``out_dir`` with ``planner`` (default: the scenario's; ``"sumo"`` lets SUMO's
    own driver models drive the ego as the baseline). Always writes ``summary.json``; a SUMO error mid-run
    ends the run with outcome ``error`` and its reason, with the outputs so far flushed."""
    prepared = prepared or prepare_run(scenario, planner)
    driver = planner or scenario.planner.name
    seed = scenario.seed if seed is None else seed
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = RunSummary(scenario=scenario.name, driver=driver, seed=seed,
                         route_length_m=prepared.route.reference_path.length_m,
                         turns_on_route=sum(1 for t in prepared.route.turns if t.kind != "straight"))
    t_wall = time.perf_counter()
    rows: list[dict[str, Any]] = []
    try:
        scripted = out_dir / "scripted.rou.xml"
        _write_scripted_routes(scenario, scripted)
        routes = [scripted]
        bg = generate_background_traffic(prepared.net_path, out_dir, seed=seed,
                                         density_veh_per_h_per_km=scenario.traffic.density_veh_per_h_per_km,
                                         end_s=scenario.traffic.end_s)
        if bg is not None:
            routes.append(bg)
        with SumoSession(prepared.net_path, route_files=routes, step_length_s=scenario.step_length_s, seed=seed,
                         fcd_path=out_dir / "fcd.xml" if write_outputs else None,
                         end_s=scenario.duration_s + 1) as traci:
            loop = _Loop(traci, prepared, driver, seed, summary, rows)
            loop.run()
    except (AdrrtError, OSError) as exc:
        summary.outcome, summary.reason = "error", str(exc)
    except Exception as exc:  # libsumo raises its own types; the run must still report
        summary.outcome, summary.reason = "error", f"{type(exc).__name__}: {exc}"
        if os.environ.get("ADRRT_DEBUG"):
            raise
    summary.wall_time_s = round(time.perf_counter() - t_wall, 3)
    if write_outputs:
        _write_outputs(out_dir, summary, rows, prepared)
    return summary


def _write_outputs(out_dir: Path, summary: RunSummary, rows: list[dict], prepared: PreparedRun) -> None:
    import pandas as pd

    tmp = out_dir / "summary.json.tmp"
    tmp.write_text(json.dumps(summary.to_dict(), indent=2) + "\n")
    tmp.replace(out_dir / "summary.json")
    pd.DataFrame(rows).to_csv(out_dir / "trajectory.csv", index=False)
    try:
        from adrrt_sumo.report.plots import plot_run

        plot_run(prepared.lane_graph, prepared.route, rows, summary, out_dir / "path.png")
    except AdrrtError:
        pass  # matplotlib not installed: the other outputs stand


class _Loop:
    def __init__(self, traci, prepared: PreparedRun, driver: str, seed: int, summary: RunSummary,
                 rows: list[dict]) -> None:
        self.traci = traci
        self.p = prepared
        self.sc = prepared.scenario
        self.driver = driver
        self.seed = seed
        self.summary = summary
        self.rows = rows
        self.lg = prepared.lane_graph
        self.route = prepared.route
        # the reference path, with its corners (lane ends meeting internal lanes) rounded for driving
        self.ref = DrivePath.from_points(resample(chaikin(resample(prepared.route.reference_path.xy, 2.0), 3), 1.0))
        self.dt = self.sc.step_length_s
        self.idm = IDM(max_accel_mps2=self.sc.ego.max_accel_mps2, comfort_decel_mps2=self.sc.ego.comfort_decel_mps2)
        self.collisions = CollisionLog(EGO_ID)
        self.plan_times: list[float] = []
        self.plan_nodes: list[int] = []
        self.plan_costs: list[float] = []
        self.entries = self._junction_entries()
        # (arc length, tls id, link index) of every signalised junction on the route
        self.stops = [(s, t.tls, t.tl_link) for s, t in zip(self.entries, self.route.turns) if t.tls and t.tl_link >= 0]
        self._route_edges = set(self.route.edges)
        self.drivable = DrivableArea(self.lg, self.route.edges) if driver != "sumo" else None
        if driver != "sumo":
            from adrrt_sumo.planner import _kernels

            _kernels.warm_up()  # compile or load the planner core now, not inside the first plan

    # set-up ------------------------------------------------------------------------------------------------
    def _junction_entries(self) -> list[float]:
        """Arc length on the reference path where each of the route's junctions is entered."""
        out = []
        hint = 0.0
        for t in self.route.turns:
            end = self.lg.shape_of(t.from_lane)[-1]
            hint, _ = self.ref.project(float(end[0]), float(end[1]), s_hint=hint, window_m=400)
            out.append(hint)
        return out

    def _edge_at(self, s: float) -> tuple[str, int]:
        """(edge, lane index) of the reference path at arc length ``s``."""
        x, y, _ = self.ref.pose_at(s)
        return self._lane_at(x, y)

    def _lane_at(self, x: float, y: float) -> tuple[str, int]:
        """(edge, lane index) of the lane nearest to a point."""
        tree, lane_ids, lines = self.lg.snap_index
        hit = tree.query_nearest(shapely.Point(x, y))
        lane = lane_ids[int(hit[0])]
        node = self.lg.graph.nodes[lane]
        return node["edge"], node["index"]

    # the loop ----------------------------------------------------------------------------------------------
    def run(self) -> None:
        traci, sc = self.traci, self.sc
        r = self.route
        traci.route.add("ego_route", list(r.edges))
        first_lane = self.lg.graph.nodes[r.lanes[0]]["index"]
        traci.vehicle.add(EGO_ID, "ego_route", typeID="ego_type", depart=f"{sc.ego.depart_s:g}",
                          departLane=str(first_lane), departPos=f"{r.origin.pos_m or 0.0:g}",
                          departSpeed=f"{sc.ego.depart_speed_mps:g}")
        ego: _Ego | None = None
        view = None
        depart_time = None
        last_plan = -math.inf
        last_lane = None
        candidate_lane, candidate_steps = None, 0
        vehicle_sum, counted = 0, 0
        wall_depart = None
        odometer = 0.0
        prev_xy = None
        min_gap, min_ttc = math.inf, math.inf
        stuck_since = None
        while True:
            traci.simulationStep()
            t = traci.simulation.getTime()
            self.summary.sim_time_s = round(t, 3)
            self.summary.steps += 1
            present = EGO_ID in traci.vehicle.getIDList()
            if depart_time is None:
                if not present:
                    if t > sc.duration_s:
                        raise SimulationError("the ego was never inserted")
                    continue
                depart_time = t
                wall_depart = time.perf_counter()
                view = TrafficView(traci, EGO_ID, sc.planner.perception_radius_m)
                if self.driver != "sumo":
                    traci.vehicle.setSpeedMode(EGO_ID, 0)
                    traci.vehicle.setLaneChangeMode(EGO_ID, 0)
                    fx, fy = traci.vehicle.getPosition(EGO_ID)
                    cx, cy, _ = sumo_to_centre(fx, fy, traci.vehicle.getAngle(EGO_ID), sc.ego.length_m)
                    s0, _ = self.ref.project(cx, cy)
                    ego = _Ego(self.ref, s0, traci.vehicle.getSpeed(EGO_ID))
                continue
            self.collisions.record_sumo(t, traci.simulation.getCollisions())
            vehicle_sum += traci.vehicle.getIDCount()
            counted += 1
            if not present:
                self._finish_missing(ego, t, depart_time)
                break
            others = view.read()
            if self.driver == "sumo":
                done, gap, ttc, xy, lane = self._baseline_step(t, depart_time)
            else:
                done, gap, ttc, xy, lane, last_plan = self._ego_step(ego, others, t, depart_time, last_plan)
            if prev_xy is not None:
                odometer += math.dist(prev_xy, xy)
            prev_xy = xy
            # a lane change counts once the ego has been in the new lane of the same edge for 1 s
            if lane is not None:
                if lane == candidate_lane:
                    candidate_steps += 1
                else:
                    candidate_lane, candidate_steps = lane, 1
                if candidate_steps * self.dt >= 1.0 - 1e-9 and candidate_lane != last_lane:
                    if last_lane is not None and candidate_lane[0] == last_lane[0]:
                        self.summary.lane_changes += 1
                    last_lane = candidate_lane
            min_gap, min_ttc = min(min_gap, gap), min(min_ttc, ttc)
            speed = ego.v if ego else traci.vehicle.getSpeed(EGO_ID)
            stuck_since = (stuck_since or t) if speed < 0.1 else None
            if done:
                self.summary.outcome, self.summary.arrived = "arrived", True
                self.summary.travel_time_s = round(t - depart_time, 3)
                if EGO_ID in traci.vehicle.getIDList():
                    traci.vehicle.remove(EGO_ID)
                break
            if t >= sc.duration_s:
                self.summary.outcome, self.summary.reason = "timeout", f"not arrived after {sc.duration_s:g} s"
                break
            if stuck_since is not None and t - stuck_since > 60.0:
                self.summary.outcome, self.summary.reason = "blocked", "standing still for 60 s"
                break
        s = self.summary
        if depart_time is not None and wall_depart is not None:
            s.ego_sim_time_s = round(self.traci.simulation.getTime() - depart_time, 3)
            s.ego_wall_time_s = round(time.perf_counter() - wall_depart, 3)
        s.vehicles_mean = round(vehicle_sum / counted, 1) if counted else 0.0
        s.distance_m = round(odometer, 3)
        s.collisions_sumo = len(self.collisions.sumo_events)
        s.collisions_own = len(self.collisions.own_events)
        s.collision_events = self.collisions.sumo_events + [dict(e, check="own") for e in self.collisions.own_events]
        if (s.collisions_sumo or s.collisions_own) and s.outcome == "arrived":
            s.reason = "arrived, with collisions"
        s.min_gap_m = None if math.isinf(min_gap) else round(min_gap, 3)
        s.min_ttc_s = None if math.isinf(min_ttc) else round(min_ttc, 3)
        if self.plan_times:
            pt = np.asarray(self.plan_times) * 1000
            s.planning_time_p50_ms = round(float(np.percentile(pt, 50)), 3)
            s.planning_time_p95_ms = round(float(np.percentile(pt, 95)), 3)
            s.planning_time_max_ms = round(float(pt.max()), 3)
        if self.plan_nodes:
            s.nodes_per_plan_mean = round(float(np.mean(self.plan_nodes)), 1)
        if self.plan_costs:
            s.path_cost_mean_m = round(float(np.mean(self.plan_costs)), 3)

    def _finish_missing(self, ego, t, depart_time) -> None:
        s_end = self.ref.length_m
        if ego is None or ego.path.length_m - ego.s < 5.0 or self.ref.project(*ego.path.pose_at(ego.s)[:2])[0] > s_end - 5:
            self.summary.outcome, self.summary.arrived = "arrived", True
            self.summary.travel_time_s = round(t - depart_time, 3)
        else:
            self.summary.outcome, self.summary.reason = "error", "SUMO removed the ego before its destination"

    # SUMO's own driver (baseline) ------------------------------------------------------------------------
    def _baseline_step(self, t, depart_time):
        traci = self.traci
        fx, fy = traci.vehicle.getPosition(EGO_ID)
        leader = traci.vehicle.getLeader(EGO_ID, 100.0)
        gap, ttc = math.inf, math.inf
        if leader:
            gap = leader[1]
            closing = traci.vehicle.getSpeed(EGO_ID) - traci.vehicle.getSpeed(leader[0])
            ttc = gap / closing if closing > 1e-6 else math.inf
        edge = traci.vehicle.getRoadID(EGO_ID)
        lane = (edge, traci.vehicle.getLaneIndex(EGO_ID)) if not edge.startswith(":") else None
        self.rows.append({"time_s": round(t, 3), "x_m": fx, "y_m": fy, "speed_mps": traci.vehicle.getSpeed(EGO_ID),
                          "edge": edge, "gap_m": gap, "ttc_s": ttc})
        self.summary.turns_made = sum(1 for tt in self.route.turns if tt.kind != "straight"
                                      and tt.to_edge in self.route.edges[:traci.vehicle.getRouteIndex(EGO_ID) + 1])
        return False, gap, ttc, (fx, fy), lane

    # our ego ---------------------------------------------------------------------------------------------
    def _ego_step(self, ego: _Ego, others: list[VehicleState], t: float, depart_time: float, last_plan: float):
        sc = self.sc
        cx, cy, ch = ego.path.pose_at(ego.s)
        me = box(cx, cy, ch, sc.ego.length_m, sc.ego.width_m)
        self.collisions.record_own(t, footprint_overlaps(me, others))
        s_route, _ = self.ref.project(cx, cy, s_hint=getattr(self, "_s_route", 0.0), window_m=60)
        self._s_route = s_route
        self.summary.turns_made = sum(1 for s_entry, turn in zip(self.entries, self.route.turns)
                                      if turn.kind != "straight" and s_route > s_entry + 5)
        # replanning: at the fixed rate, or at once when the path ahead is blocked
        due = t - last_plan >= 1.0 / sc.planner.replan_hz - 1e-9
        blocked = False
        if not due and t - last_plan >= self.dt:
            ahead = ego.path.piece(ego.s, ego.s + 25.0)
            blocked = any(shapely.intersects(shapely.buffer(shapely.LineString(ahead), sc.ego.width_m / 2 + 0.2),
                                             v.footprint()) for v in others if v.speed_mps > 0.5
                          and math.hypot(v.x_m - cx, v.y_m - cy) < 30) if len(ahead) >= 2 else False
        planned = False
        if due or blocked:
            self._replan(ego, others, s_route)
            last_plan = t
            planned = True
        # longitudinal control
        leaders = self._leaders(ego, others)
        gap, ttc = gap_and_ttc(ego.s, ego.v, sc.ego.length_m, leaders)
        conflict = self._conflict_gap(ego, others, {lid for lid, *_ in leaders})
        v_limit = min(sc.ego.max_speed_mps, self._speed_limit(s_route))
        v_des = min(v_limit, self._curve_cap(ego))
        lead = min(leaders, key=lambda l: l[1]) if leaders else None
        a = self.idm.accel(ego.v, v_des, None if lead is None else gap, 0.0 if lead is None else lead[3])
        if conflict is not None:  # a vehicle predicted to cross or merge into the path: stop short of it
            a = min(a, self.idm.accel(ego.v, v_des, conflict, 0.0))
        stop_gap = self._red_light_gap(s_route, ego.v)
        if stop_gap is not None:
            # a constant deceleration that ends at the stop line (1 m before it), or IDM when closer
            need = -ego.v ** 2 / (2 * max(stop_gap - 1.0, 0.1)) if stop_gap > 1.5 else -self.idm.max_decel_mps2
            a = min(a, max(need, -self.idm.max_decel_mps2)) if ego.v > 0.05 else min(a, 0.0)
        v_new = min(max(0.0, ego.v + a * self.dt), sc.ego.max_speed_mps)
        ego.a = (v_new - ego.v) / self.dt
        ego.v = v_new
        ego.s = min(ego.s + ego.v * self.dt, ego.path.length_m)
        self.summary.max_curvature_per_m = max(self.summary.max_curvature_per_m, ego.path.max_curvature_between(ego.s - 1, ego.s + 1))
        self.summary.max_lat_accel_mps2 = max(self.summary.max_lat_accel_mps2, ego.v ** 2 * ego.path.max_curvature_between(ego.s - 1, ego.s + 1))
        # write-back
        nx, ny, nh = ego.path.pose_at(ego.s)
        fx, fy, angle = centre_to_sumo(nx, ny, nh, sc.ego.length_m)
        if not all(math.isfinite(v) for v in (fx, fy, angle)):
            raise SimulationError(f"non-finite ego pose at t={t:g} s")
        if ego.last_xy is not None and math.dist(ego.last_xy, (fx, fy)) > sc.ego.max_speed_mps * self.dt * 1.5 + 0.5:
            raise SimulationError(f"ego pose jumped {math.dist(ego.last_xy, (fx, fy)):.2f} m at t={t:g} s")
        ego.last_xy = (fx, fy)
        edge, lane_index = self._lane_at(nx, ny)
        if edge not in self._route_edges:  # near a junction the nearest lane can be a crossing street's
            edge, lane_index = self._edge_at(min(s_route + 0.5, self.ref.length_m))
        self.traci.vehicle.moveToXY(EGO_ID, edge, lane_index, fx, fy, angle, 2)
        self.rows.append({"time_s": round(t, 3), "x_m": round(nx, 3), "y_m": round(ny, 3),
                          "heading_rad": round(nh, 4), "speed_mps": round(ego.v, 3), "accel_mps2": round(ego.a, 3),
                          "route_s_m": round(s_route, 2), "edge": edge, "lane_index": lane_index,
                          "gap_m": round(gap, 2) if math.isfinite(gap) else None,
                          "ttc_s": round(ttc, 2) if math.isfinite(ttc) else None, "replanned": planned})
        done = s_route >= self.ref.length_m - 1.0
        return done, gap, ttc, (nx, ny), (edge, lane_index), last_plan

    def _curve_cap(self, ego: _Ego) -> float:
        """Highest speed from which every point ahead can be reached at its lateral-acceleration bound
        with comfortable braking: min over points i of sqrt(v_i^2 + 2 b d_i)."""
        b = self.sc.ego.comfort_decel_mps2
        reach = ego.v ** 2 / (2 * b) + 15.0
        path = ego.path
        m = (path.s_m >= ego.s) & (path.s_m <= ego.s + reach)
        if not m.any():
            return math.inf
        k = path.curvature_per_m[m]
        d = path.s_m[m] - ego.s
        v_curve = np.sqrt(self.sc.ego.max_lat_accel_mps2 / np.maximum(k, 1e-9))
        return float(np.min(np.sqrt(v_curve ** 2 + 2 * b * d)))

    def _speed_limit(self, s_route: float) -> float:
        edge, idx = self._edge_at(s_route)
        return self.lg.graph.nodes[f"{edge}_{idx}"]["speed_mps"] if f"{edge}_{idx}" in self.lg.graph else 13.89

    def _red_light_gap(self, s_route: float, v: float) -> float | None:
        """Distance from the ego's front to the next stop line whose light says stop, else None."""
        half = self.sc.ego.length_m / 2
        for s_stop, tls, link in self.stops:
            dist = s_stop - s_route - half
            if dist < -0.5:
                continue
            if dist > 120:
                return None
            state = self.traci.trafficlight.getRedYellowGreenState(tls)
            c = state[link] if link < len(state) else "G"
            if c in "rRu" or (c in "yY" and dist > v * v / (2 * self.sc.ego.comfort_decel_mps2)):
                return max(dist, 0.0)
            return None
        return None

    def _leaders(self, ego: _Ego, others: list[VehicleState]) -> list[tuple[str, float, float, float]]:
        """(id, arc length on the ego's path, length, speed along the path) of vehicles in its corridor
        ahead."""
        out = []
        cx, cy, ch = ego.path.pose_at(ego.s)
        for v in others:
            rel = (v.x_m - cx) * math.cos(ch) + (v.y_m - cy) * math.sin(ch)
            if rel < -2 or rel > 90:
                continue
            s, d = ego.path.project(v.x_m, v.y_m, s_hint=ego.s + rel, window_m=30)
            if s <= ego.s or d > 0.5 * (self.sc.ego.width_m + v.width_m) + 0.2:
                continue
            _, _, ph = ego.path.pose_at(s)
            along = v.speed_mps * math.cos(v.heading_rad - ph)
            out.append((v.id, s, v.length_m, along))
        return out

    def _conflict_gap(self, ego: _Ego, others: list[VehicleState], leader_ids: set[str]) -> float | None:
        """Distance from the ego's front to the first point of its path ahead that another vehicle (not a
        leader in its corridor, not a follower) may occupy within ``CONFLICT_HORIZON_S``, else None."""
        sc = self.sc
        cx, cy, ch = ego.path.pose_at(ego.s)
        front = ego.s + sc.ego.length_m / 2
        reach = ego.v * CONFLICT_HORIZON_S + ego.v ** 2 / (2 * sc.ego.comfort_decel_mps2) + 8.0
        ahead = ego.path.piece(front, front + reach)
        if len(ahead) < 2:
            return None
        line = shapely.LineString(ahead)
        best = None
        for v in others:
            if v.id in leader_ids or math.hypot(v.x_m - cx, v.y_m - cy) > reach + 15:
                continue
            rel = (v.x_m - cx) * math.cos(ch) + (v.y_m - cy) * math.sin(ch)
            if rel < -sc.ego.length_m / 2:
                continue  # behind the ego: it must yield to us
            region = shapely.buffer(v.predicted(CONFLICT_HORIZON_S, self.lg, accel_mps2=1.5), sc.ego.width_m / 2)
            hit = line.intersection(region)
            if hit.is_empty:
                continue
            first = min(line.project(shapely.Point(c)) for g in getattr(hit, "geoms", [hit]) for c in g.coords)
            best = first if best is None else min(best, first)
        return best

    # planning --------------------------------------------------------------------------------------------
    def _replan_failed(self, reason: str) -> None:
        """Count a replan that keeps the previous path, by reason (a ``RunSummary.replans_*`` field)."""
        self.summary.replans_failed += 1
        field_ = f"replans_{reason}"
        setattr(self.summary, field_, getattr(self.summary, field_) + 1)

    def _replan(self, ego: _Ego, others: list[VehicleState], s_route: float) -> None:
        sc, ps = self.sc, self.sc.planner
        self.summary.replans += 1
        stitch = ego.s + max(ego.v * 0.3, 0.5)
        sx, sy, sh = ego.path.pose_at(stitch)
        s_start, _ = self.ref.project(sx, sy, s_hint=s_route, window_m=40)
        # target: the reference path, or a pass in the adjacent lane around a slow or stopped leader
        target = self.ref
        goal_s = min(s_start + ps.lookahead_m, self.ref.length_m)
        blocker = self._slow_leader(others, s_start)
        if blocker is not None:
            s_b, v_b = blocker
            passing = self._passing_path(s_b, v_b, others, s_start)
            if passing is not None:
                target = passing
                goal_s = None
            else:
                goal_s = min(goal_s, s_b - v_b.length_m / 2 - sc.ego.length_m / 2 - 4.0)
        if target is self.ref:
            if goal_s - s_start < 3.0:
                return
            guide = self.ref.piece(s_start, goal_s)
        else:
            ts, _ = target.project(sx, sy)
            guide = target.piece(ts, min(ts + ps.lookahead_m + 10, target.length_m))
        goal = guide[-1]
        span = np.vstack([guide, [[sx, sy]]])
        margin = 12.0
        xmin, ymin = span.min(axis=0) - margin
        xmax, ymax = span.max(axis=0) + margin
        area = self.drivable.around(xmin, ymin, xmax, ymax)
        radius = sc.ego.width_m / 2 + CLEARANCE_M
        obstacles = []
        for v in others:
            if not (xmin - 10 <= v.x_m <= xmax + 10 and ymin - 10 <= v.y_m <= ymax + 10):
                continue
            rel = (v.x_m - sx) * math.cos(sh) + (v.y_m - sy) * math.sin(sh)
            lat = abs(-(v.x_m - sx) * math.sin(sh) + (v.y_m - sy) * math.cos(sh))
            if rel < -sc.ego.length_m and lat < 2.0:
                continue  # a follower in our lane: it brakes for us
            poly = v.predicted(ps.prediction_horizon_s, self.lg, grow_length_m=sc.ego.length_m, accel_mps2=1.5)
            obstacles.append(list(poly.exterior.coords)[:-1])
        region = max(getattr(area, "geoms", [area]), key=lambda g: g.area if g.contains(shapely.Point(sx, sy)) else -1.0)
        if region.is_empty or not isinstance(region, shapely.Polygon):
            self._replan_failed("no_free_region")
            return
        for hole in region.interiors:
            obstacles.append(list(hole.coords)[:-1])
        drivable = list(shapely.simplify(shapely.Polygon(region.exterior), 0.05).exterior.coords)[:-1]
        try:
            problem = PlanningProblem.create((xmin, ymin, xmax, ymax), (sx, sy), tuple(goal), obstacles,
                                             robot_radius_m=radius, goal_tolerance_m=1.5,
                                             guide=[tuple(p) for p in guide], drivable=drivable)
        except InvalidProblem:
            # start or goal not free (a vehicle right there): pull the goal back, else keep the path
            problem = None
            for back in np.arange(len(guide) - 2, 0, -3):
                try:
                    problem = PlanningProblem.create((xmin, ymin, xmax, ymax), (sx, sy), tuple(guide[back]),
                                                     obstacles, robot_radius_m=radius, goal_tolerance_m=1.5,
                                                     guide=[tuple(p) for p in guide[:back + 1]], drivable=drivable)
                    break
                except InvalidProblem:
                    continue
            if problem is None:
                self._replan_failed("blocked_ends")
                return
        checker = PolygonCollisionChecker(problem.bounds, problem.grown_obstacles, problem.space, cell_m=2.0)
        t0 = time.perf_counter()
        result = plan(problem, self.driver, checker=checker, seed=self.seed * 100003 + self.summary.replans,
                      termination=Termination(time_budget_s=ps.time_budget_s, max_samples=ps.max_samples,
                                              samples_after_first=400))
        self.plan_times.append(time.perf_counter() - t0)
        self.plan_nodes.append(result.nodes)
        if not result.solved:
            self._replan_failed("no_solution")
            return
        self.plan_costs.append(result.cost_m)
        smooth = smooth_polyline(result.path, checker, step_m=1.0)
        bend = DrivePath.from_points(smooth).curvature_per_m.max() if len(smooth) > 2 else 0.0
        if bend > 1.0 / sc.ego.min_turn_radius_m:  # sharper than the ego can turn: keep the previous path
            self._replan_failed("too_sharp")
            return
        # keep the stretch already committed to, then the plan, then the target beyond the goal
        kept = ego.path.piece(ego.s, stitch)
        gx, gy = problem.goal
        ts, _ = target.project(gx, gy)
        rest = target.piece(ts, target.length_m) if target is not self.ref else self.ref.piece(ts, self.ref.length_m)
        if target is not self.ref:
            rs, _ = self.ref.project(*target.xy[-1])
            rest = np.vstack([rest, self.ref.piece(rs, self.ref.length_m)])
        ahead = chaikin(resample(np.vstack([kept[-1:], smooth[1:], rest[1:]]), 2.0), 2)
        pts = np.vstack([kept, ahead[1:]])
        ego.path = DrivePath.from_points(resample(pts, 1.0))
        ego.s, _ = ego.path.project(*ego.path.pose_at(0.0)[:2])
        ego.s = 0.0

    def _slow_leader(self, others: list[VehicleState], s_start: float):
        """(arc length on the reference, vehicle) of the nearest slow or stopped vehicle on the reference
        path within 60 m ahead, or None."""
        best = None
        for v in others:
            s, d = self.ref.project(v.x_m, v.y_m, s_hint=s_start + 30, window_m=50)
            if s <= s_start or s - s_start > 60 or d > 1.6:
                continue
            if v.speed_mps < max(2.0, 0.4 * self._speed_limit(s)):
                if best is None or s < best[0]:
                    best = (s, v)
        return best

    def _passing_path(self, s_b: float, v_b: VehicleState, others: list[VehicleState], s_start: float):
        """A path in the adjacent lane (left first) past the blocker when that lane is drivable, runs the
        same way, and has a safe gap; else None."""
        edge, idx = self._edge_at(s_b)
        width = self.lg.graph.nodes[f"{edge}_{idx}"]["width_m"] if f"{edge}_{idx}" in self.lg.graph else 3.2
        for side in (1, -1):
            if f"{edge}_{idx + side}" not in self.lg.graph:
                continue
            pts = _offset_path(self.ref, s_b - 12.0, s_b + 12.0, side * width, 15.0)
            if len(pts) < 2 or not all(self.drivable.contains(x, y) for x, y in pts[::4]):
                continue
            lane_line = shapely.LineString(pts)
            safe = True
            for v in others:
                if v.id == v_b.id:
                    continue
                if lane_line.distance(shapely.Point(v.x_m, v.y_m)) < 2.5:
                    safe = False
                    break
            if not safe:
                continue
            before = self.ref.piece(max(0.0, s_start), max(0.0, s_b - 27.0))
            after_s, _ = self.ref.project(*pts[-1])
            return DrivePath.from_points(resample(np.vstack([before, pts, self.ref.piece(after_s, min(after_s + 5, self.ref.length_m))]), 1.0))
        return None
