"""A user's demand: the vehicles, trips, flows, routes and vTypes of route files, read as SUMO names
them (a flow's vehicles ``ID.0``, ``ID.1``, ...)."""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from adrrt_sumo.errors import ScenarioError
from adrrt_sumo.sumo_config.sumocfg import open_xml, parse_time

__all__ = ["DemandVehicle", "FlowSpec", "Demand", "read_demand"]


@dataclass(frozen=True)
class DemandVehicle:
    """One vehicle (or trip) of a route file: its id, file, departure (s; None for "triggered" and the
    like), vType id, and its route's edges (a trip: its from, via and to edges)."""

    id: str
    file: Path
    depart_s: float | None
    type_id: str
    edges: tuple[str, ...]
    is_trip: bool = False


@dataclass(frozen=True)
class FlowSpec:
    """A ``<flow>`` of a route file: SUMO names its vehicles ``ID.0``, ``ID.1``, ... Its departures
    (s): ``begin`` and every ``period_s`` after (``period``, ``vehsPerHour`` or ``number`` over
    ``[begin, end]``; None for a random ``probability`` or Poisson flow), at most ``number`` of them."""

    id: str
    file: Path
    type_id: str
    edges: tuple[str, ...]
    is_trip: bool
    begin_s: float
    end_s: float | None
    period_s: float | None
    number: int | None

    def vehicle(self, k: int) -> DemandVehicle | str:
        """Its ``k``-th vehicle (``ID.k``), with its departure where the flow fixes it (its first
        possible one, ``begin``, where it is random); or why there is none."""
        if self.number is not None and k >= self.number:
            return f"flow {self.id!r} makes {self.number} vehicles ({self.id}.0 to {self.id}.{self.number - 1})"
        if self.period_s is None:
            depart = self.begin_s
        else:
            depart = self.begin_s + k * self.period_s
            if self.end_s is not None and depart > self.end_s + 1e-9:
                last = int((self.end_s - self.begin_s) / self.period_s)
                return f"flow {self.id!r} ends at {self.end_s:g} s, after its vehicle {self.id}.{last}"
        return DemandVehicle(f"{self.id}.{k}", self.file, depart, self.type_id, self.edges, self.is_trip)


@dataclass(frozen=True)
class Demand:
    """What a set of route files holds: vehicles and trips by id, vTypes by id (their attributes), and
    each edge they name with the first place that names it."""

    vehicles: dict[str, DemandVehicle]
    vtypes: dict[str, dict[str, str]]
    edges: dict[str, str]
    flows: dict[str, Path] = field(default_factory=dict)  # flow id -> its file (its vehicles are "ID.k")
    flow_specs: dict[str, FlowSpec] = field(default_factory=dict)

    def vehicle(self, vid: str) -> DemandVehicle | None:
        """The vehicle ``vid``: one the files name, or a flow's as SUMO names it (``FLOWID.N``); None
        when there is none (``why_not`` says why)."""
        v = self.vehicles.get(vid)
        if v is not None:
            return v
        found = self._flow_vehicle(vid)
        return found if isinstance(found, DemandVehicle) else None

    def why_not(self, vid: str) -> str | None:
        """Why ``vid`` is not a vehicle of the demand, when it names a flow's vehicle that does not exist."""
        found = self._flow_vehicle(vid)
        return found if isinstance(found, str) else None

    def _flow_vehicle(self, vid: str) -> DemandVehicle | str | None:
        fid, dot, k = vid.rpartition(".")
        spec = self.flow_specs.get(fid) if dot else None
        if spec is None:
            return None
        if not k.isdigit():
            return f"a vehicle of flow {fid!r} is named {fid}.N (N = 0, 1, ...)"
        return spec.vehicle(int(k))


def _flow_spec(el, f: Path, edges: tuple[str, ...], is_trip: bool) -> FlowSpec:
    def num(key):
        try:
            return float(el.get(key)) if el.get(key) is not None else None
        except ValueError:
            return None

    begin = parse_time(el.get("begin", "0"), "begin", f"{f}: flow {el.get('id', '')!r}")
    end = parse_time(el.get("end"), "end", f"{f}: flow {el.get('id', '')!r}") if el.get("end") else None
    number = int(num("number")) if num("number") is not None else None
    period = None
    if el.get("period") is not None and not el.get("period").startswith("exp("):
        period = num("period")
    elif num("vehsPerHour"):
        period = 3600.0 / num("vehsPerHour")
    elif number and end is not None and el.get("probability") is None:
        period = (end - begin) / number
    return FlowSpec(el.get("id", ""), f, el.get("type", "DEFAULT_VEHTYPE"), edges, is_trip, begin, end, period,
                    number)


def read_demand(files) -> Demand:
    """Scan route files (vehicles, trips, flows, routes, vTypes; gzipped or not); raises
    ``ScenarioError`` naming a file that is not XML."""
    scan = _DemandScan()
    for f in files:
        scan.read(Path(f))
    return scan.demand()


def _ends(el) -> tuple[str, ...]:
    """A trip's or flow's from, via and to edges (those it gives)."""
    return tuple(x for x in (el.get("from"), *(el.get("via") or "").split(), el.get("to")) if x)


class _DemandScan:
    """What ``read_demand`` has seen so far, over the files in order: a vehicle or flow that names its
    route by id is resolved once every file is read (``demand``)."""

    def __init__(self) -> None:
        self.vehicles: dict[str, DemandVehicle] = {}
        self.vtypes: dict[str, dict[str, str]] = {}
        self.edges: dict[str, str] = {}
        self.routes: dict[str, tuple[str, ...]] = {}
        self.pending: list[tuple[str, Path, float | None, str, str]] = []  # vehicles naming a route by id
        self.flows: dict[str, Path] = {}
        self.flow_els: dict[str, tuple] = {}  # flow id -> (its attributes, file, its edges, is a trip, route id)
        self.current = None  # the vehicle whose <route> child comes next
        self.flow = None  # the flow whose <route> child comes next

    def used(self, es, what) -> None:
        for e in es:
            self.edges.setdefault(e, what)

    def read(self, f: Path) -> None:
        self.current = None
        self.flow = None
        try:
            with open_xml(f) as stream:
                for event, el in ET.iterparse(stream, events=("start", "end")):
                    if event == "start":
                        self.start(el, f)
                    else:
                        self.end(el, f)
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"route file {f} is not valid XML: {exc}") from None

    def start(self, el, f: Path) -> None:
        tag = el.tag
        if tag in ("vehicle", "trip"):
            dep = el.get("depart", "0")
            try:
                depart = float(dep)
            except ValueError:
                depart = None
            self.current = (el.get("id", ""), depart, el.get("type", "DEFAULT_VEHTYPE"), tag == "trip")
            ends = _ends(el)
            if ends:
                self.used(ends, f"{f.name}: {tag} {self.current[0]!r}")
                self.vehicles[self.current[0]] = DemandVehicle(self.current[0], f, depart, self.current[2], ends,
                                                               True)
            elif el.get("route"):
                self.pending.append((self.current[0], f, depart, self.current[2], el.get("route")))
        elif tag == "flow":
            fid = el.get("id", "")
            self.flows[fid] = f
            self.flow = fid
            ends = _ends(el)
            self.used(ends, f"{f.name}: flow {fid!r}")
            self.flow_els[fid] = (dict(el.attrib), f, ends, bool(ends), el.get("route"))

    def end(self, el, f: Path) -> None:
        tag = el.tag
        if tag == "vType":
            self.vtypes[el.get("id", "")] = dict(el.attrib)
        elif tag == "route":
            es = tuple((el.get("edges") or "").split())
            if self.current is not None and el.get("id") is None:
                self.used(es, f"{f.name}: vehicle {self.current[0]!r}")
                vid, depart, vtype, _ = self.current
                self.vehicles[vid] = DemandVehicle(vid, f, depart, vtype, es)
            elif self.flow is not None and el.get("id") is None:
                self.used(es, f"{f.name}: flow {self.flow!r}")
                attrs, ff, _, _, _ = self.flow_els[self.flow]
                self.flow_els[self.flow] = (attrs, ff, es, False, None)
            else:
                self.used(es, f"{f.name}: route {el.get('id', '')!r}")
                self.routes[el.get("id", "")] = es
        elif tag in ("vehicle", "trip"):
            self.current = None
            el.clear()
        elif tag == "flow":
            self.flow = None

    def demand(self) -> Demand:
        vehicles = self.vehicles
        for vid, f, depart, vtype, rid in self.pending:
            vehicles[vid] = DemandVehicle(vid, f, depart, vtype, self.routes.get(rid, ()))
        specs = {}
        for fid, (attrs, f, es, is_trip, rid) in self.flow_els.items():
            if rid is not None:
                es = self.routes.get(rid, ())
            el = ET.Element("flow", attrs)
            specs[fid] = _flow_spec(el, f, es, is_trip)
        return Demand(vehicles, self.vtypes, self.edges, self.flows, specs)
