"""What ``analysis/bench_takeovers.py`` reads from one run's folder, the same way for both drivers.

A run's folder holds ``adrrt run``'s outputs (``summary.json``, ``trajectory.csv``, ``ssm.xml``, ``fcd.xml``
with the vehicles within the run's ``--fcd-radius`` of the ego) and ``run.log``, the run's console, where
SUMO writes its warnings (a ``.sumocfg`` run keeps SUMO's warnings on). Measured here:

- ``ssm_under_1_5``: SUMO's SSM conflicts of the ego whose minimum TTC is under 1.5 s;
- emergency braking from SUMO's warnings ("Vehicle 'X' performs emergency braking ... time=T"), from the
  ego's departure on: the ego's own before its arrival (``ego_ebrake``) and in its last two steps (at least 0.5 s)
  before it (``ego_ebrake_handback``: where the ego reaches its lane's end and is handed back to SUMO); other vehicles', all of them (``foe_ebrake_all``) and those that
  had an SSM conflict with the ego spanning that time (``foe_ebrake_by_ego``: caused by the ego);
- ``ego_hard_brake_s``: time the ego braked harder than its vType's ``decel`` (comfortable), from the
  trajectory's speeds step to step;
- yields at junctions without a traffic light, from the FCD and the network's foe matrix (at a light, the
  light decides, and a car that waited at red did not yield): a SUMO vehicle whose connection through a
  junction the ego crossed is a foe of the ego's connection there, that entered the junction after the
  ego did, and that went below 3 m/s within the 8 s before it entered (it waited or slowed for the ego):
  ``foe_yields``; those of them whose link the junction gave priority over the ego's: ``foe_yields_to_ego_without_priority``
  (the foe had the right of way and gave it up);
- ``ego_max_step_m``: the largest step-to-step move of the ego in SUMO's view (FCD): a move the ego cannot
  drive in one step means it was put somewhere else (``jumped`` when over top speed x step + 5 m).
"""

from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

__all__ = ["TTC_LIMIT_S", "YIELD_SPEED_MPS", "RunMeasures", "measure_run", "JunctionFoes", "read_warnings"]

TTC_LIMIT_S = 1.5
YIELD_SPEED_MPS = 3.0  # a foe below this speed shortly before it entered the junction waited or slowed
YIELD_LOOKBACK_S = 8.0
_EBRAKE = re.compile(r"Vehicle '([^']+)' performs emergency braking on lane '([^']*)' with decel=(\d+(?:\.\d+)?),"
                     r".*?time=(\d+(?:\.\d+)?)")


@dataclass(frozen=True)
class RunMeasures:
    outcome: str
    reason: str
    arrived: bool
    travel_time_s: float | None
    distance_m: float
    collisions_sumo: int
    collisions_own: int
    ssm_conflicts: int
    ssm_under_1_5: int
    min_ttc_s: float | None
    ego_ebrake: int
    ego_ebrake_handback: int
    ego_hard_brake_s: float
    ego_max_decel_mps2: float | None
    foe_ebrake_by_ego: int
    foe_ebrake_all: int
    foe_yields: int
    foe_yields_to_ego_without_priority: int
    ego_max_step_m: float | None
    jumped: bool
    vtype: str
    wall_s: float


def read_warnings(log: Path) -> list[tuple[str, str, float, float]]:
    """(vehicle, lane, decel m/s2, time s) of every emergency braking SUMO logged in ``log``."""
    try:
        text = log.read_text(errors="replace")
    except OSError:
        return []
    return [(m[1], m[2], float(m[3]), float(m[4])) for m in _EBRAKE.finditer(text)]


def _conflict_spans(ssm: Path) -> list[tuple[str, float, float, float | None]]:
    """(foe, begin s, end s, min TTC s or None) of each SSM conflict of the ego."""
    try:
        root = ET.parse(ssm).getroot()
    except (OSError, ET.ParseError):
        return []
    out = []
    for c in root.iter("conflict"):
        ttc = c.find("minTTC")
        try:
            v = float(ttc.get("value")) if ttc is not None else math.nan
        except (TypeError, ValueError):
            v = math.nan
        out.append((c.get("foe", ""), float(c.get("begin", "nan")), float(c.get("end", "nan")),
                    v if math.isfinite(v) else None))
    return out


def _read_fcd(fcd: Path) -> pd.DataFrame:
    """Every vehicle record of an FCD file: time, id, x, y, speed, lane, type."""
    rows, t = [], 0.0
    try:
        for event, el in ET.iterparse(fcd, events=("start",)):
            if el.tag == "timestep":
                t = float(el.get("time"))
            elif el.tag == "vehicle":
                rows.append((t, el.get("id"), float(el.get("x")), float(el.get("y")), float(el.get("speed")),
                             el.get("lane", ""), el.get("type", "")))
    except (OSError, ET.ParseError):
        pass
    return pd.DataFrame(rows, columns=["time", "id", "x", "y", "speed", "lane", "type"])


class JunctionFoes:
    """The network's junction model as sumolib reads it: which connection an internal (via) lane belongs
    to, and whether two connections through a junction are foes, and which one has priority."""

    def __init__(self, net_path: Path) -> None:
        import sumolib

        self.net = sumolib.net.readNet(str(net_path), withInternal=True)
        self.by_via: dict[str, object] = {}
        for edge in self.net.getEdges(withInternal=False):
            for lane in edge.getLanes():
                for conn in lane.getOutgoing():
                    via = conn.getViaLaneID()
                    if via:
                        self.by_via[via] = conn
        self._index: dict[object, int] = {}

    def _link(self, conn) -> tuple[object, int]:
        node = conn.getFrom().getToNode()
        if conn not in self._index:
            self._index[conn] = node.getLinkIndex(conn)
        return node, self._index[conn]

    def relation(self, ego_via: str, foe_via: str) -> str | None:
        """None when the two lanes' connections do not conflict (or are unknown), or meet at a traffic light
        (there the light decides who goes, and a car that waited at red did not yield); else "ego" when the
        ego's link has priority over the foe's, "foe" when the foe's has it over the ego's, "none"."""
        a, b = self.by_via.get(ego_via), self.by_via.get(foe_via)
        if a is None or b is None or a is b:
            return None
        node, ia = self._link(a)
        node_b, ib = self._link(b)
        if node is not node_b or ia < 0 or ib < 0 or node.getType().startswith("traffic_light"):
            return None
        try:
            if not node.areFoes(ia, ib):
                return None
        except (IndexError, KeyError):
            return None
        if node.forbids(a, b):
            return "ego"
        if node.forbids(b, a):
            return "foe"
        return "none"


def _junction_entries(track: pd.DataFrame, foes: JunctionFoes) -> dict[str, tuple[float, str]]:
    """Junction id -> (time the vehicle first was on one of its via lanes, that lane) along ``track``."""
    out: dict[str, tuple[float, str]] = {}
    for t, lane in zip(track.time, track.lane):
        conn = foes.by_via.get(lane)
        if conn is None:
            continue
        node = conn.getFrom().getToNode().getID()
        out.setdefault(node, (t, lane))
    return out


def count_yields(fcd: pd.DataFrame, ego: str, foes: JunctionFoes) -> tuple[int, int]:
    """(foes that yielded to the ego at a junction it crossed, those of them whose link had priority over
    the ego's): see the module's docstring for the rule."""
    ego_in = _junction_entries(fcd[fcd.id == ego], foes)
    yields = without_priority = 0
    for vid, track in fcd[fcd.id != ego].groupby("id", sort=False):
        for node, (t_in, lane) in _junction_entries(track, foes).items():
            if node not in ego_in:
                continue
            t_ego, ego_lane = ego_in[node]
            if t_in <= t_ego:
                continue
            rel = foes.relation(ego_lane, lane)
            if rel is None:
                continue
            before = track[(track.time >= t_in - YIELD_LOOKBACK_S) & (track.time < t_in)]
            if len(before) and before.speed.min() < YIELD_SPEED_MPS:
                yields += 1
                without_priority += rel == "foe"
    return yields, without_priority


def _hard_brake_s(traj: pd.DataFrame, comfort_decel_mps2: float) -> float:
    if len(traj) < 2:
        return 0.0
    dt = traj.time_s.diff()
    decel = -traj.speed_mps.diff() / dt
    return round(float(dt[decel > comfort_decel_mps2 + 1e-6].sum()), 3)


def measure_run(folder: Path, foes: JunctionFoes | None, comfort_decel_mps2: float, max_speed_mps: float,
                step_s: float, wall_s: float = 0.0, died: str | None = None, ego_id: str = "") -> RunMeasures:
    """One run's measures (see the module's docstring). ``died``: why the run's process left no
    summary (it crashed): the outcome is then ``crashed``, measured on what SUMO wrote before."""
    s = {"outcome": "crashed", "reason": died, "ego_id": ego_id} if died is not None else \
        json.loads((folder / "summary.json").read_text())
    ego = s.get("ego_id", "")
    traj = pd.read_csv(folder / "trajectory.csv") if (folder / "trajectory.csv").is_file() else pd.DataFrame()
    fcd = _read_fcd(folder / "fcd.xml")
    track = fcd[fcd.id == ego]
    depart = float(traj.time_s.iloc[0]) - step_s if len(traj) else float(track.time.min()) if len(track) else math.inf
    arrival = depart + s["travel_time_s"] if s.get("travel_time_s") is not None else math.inf
    hand_back_s = max(2 * step_s, 0.5) + 1e-6  # the last steps before the arrival: the hand-back to SUMO
    spans = _conflict_spans(folder / "ssm.xml")
    warnings = [w for w in read_warnings(folder / "run.log") if w[3] >= depart - 1e-6]
    mine = [w for w in warnings if w[0] == ego]
    others = [w for w in warnings if w[0] != ego]
    by_ego = [w for w in others if any(f == w[0] and b - 1e-6 <= w[3] <= e + 1e-6 for f, b, e, _ in spans)]
    steps = (track.x.diff() ** 2 + track.y.diff() ** 2) ** 0.5
    max_step = round(float(steps.max()), 2) if len(track) > 1 else None
    yields, unprioritised = count_yields(fcd, ego, foes) if foes is not None and len(fcd) else (0, 0)
    return RunMeasures(
        outcome=s.get("outcome", "error"), reason=s.get("reason", ""), arrived=bool(s.get("arrived")),
        travel_time_s=s.get("travel_time_s"), distance_m=round(float(s.get("distance_m") or 0.0), 1),
        collisions_sumo=int(s.get("collisions_sumo", 0)), collisions_own=int(s.get("collisions_own", 0)),
        ssm_conflicts=len(spans), ssm_under_1_5=sum(1 for *_, v in spans if v is not None and v < TTC_LIMIT_S),
        min_ttc_s=s.get("min_ttc_s"),
        ego_ebrake=sum(1 for w in mine if w[3] < arrival - hand_back_s),
        ego_ebrake_handback=sum(1 for w in mine if w[3] >= arrival - hand_back_s),
        ego_hard_brake_s=_hard_brake_s(traj, comfort_decel_mps2) if len(traj) else 0.0,
        ego_max_decel_mps2=s.get("max_decel_mps2"),
        foe_ebrake_by_ego=len(by_ego), foe_ebrake_all=len(others), foe_yields=yields,
        foe_yields_to_ego_without_priority=unprioritised, ego_max_step_m=max_step,
        jumped=max_step is not None and max_step > max_speed_mps * step_s + 5.0,
        vtype=str(track.type.iloc[0]) if len(track) else "", wall_s=round(wall_s, 1))
