"""A user's own SUMO scenario: a ``.sumocfg`` read as SUMO reads it, and the options the closed loop
adds to it.

SUMO is started with ``-c FILE`` and the loop's options after it (the command line wins over the file),
so everything the file says that the loop does not need to change (demand, additional files, routing,
junction and lane-change models) runs exactly as the user set it. Paths in the file resolve against the
file's folder, as in SUMO.
"""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from adrrt_sumo.errors import ScenarioError

__all__ = ["SumoConfig", "read_sumocfg", "open_xml", "FlowSpec", "LightPrograms", "light_programs",
           "write_fixed_time_lights", "loop_options", "LOOP_NEEDS", "SESSION_OPTIONS", "output_options",
           "redirect_additional_outputs", "Demand", "DemandVehicle", "read_demand"]

# what the loop cannot run without: SUMO must report collisions and leave the vehicles where they are,
# and check them inside junctions too (an option the user set to anything else is an error)
LOOP_NEEDS = {"collision.action": "warn", "collision.check-junctions": "true"}
# options the session sets itself (from the scenario, or as the run's outputs): a scenario's sumo_options
# may not set them, a .sumocfg's value is replaced
SESSION_OPTIONS = {"net-file": "net", "step-length": "step_length_s", "seed": "--seed", "end": "duration_s",
                   "route-files": "route_files", "additional-files": "additional_files", "no-step-log": None,
                   "collision.mingap-factor": None, "tripinfo-output": None, "tripinfo-output.write-unfinished": None,
                   "collision-output": None, "statistic-output": None, "fcd-output": None,
                   "device.fcd.explicit": None, "device.fcd.radius": None, "device.ssm.explicit": None,
                   "device.ssm.file": None, "device.ssm.measures": None, "device.ssm.thresholds": None,
                   "device.ssm.range": None, "scale": "demand_scale"}
# options whose value is a file SUMO writes: redirected into the run folder
_OUTPUT_SUFFIXES = ("-output", "-output.file", "-log", ".file")
_OUTPUT_NAMES = {"log", "message-log", "error-log", "log-file"}
# additional-file elements whose attribute names a file SUMO writes (detectors, edge/lane data, probes)
_ADDITIONAL_OUTPUTS = {
    "file": {"e1Detector", "inductionLoop", "e2Detector", "laneAreaDetector", "e3Detector", "entryExitDetector",
             "instantInductionLoop", "edgeData", "laneData", "edgeRelations", "tazRelations", "routeProbe",
             "vTypeProbe", "multiEntryExitDetector"},
    "dest": {"timedEvent"},
    "output": {"calibrator", "routeProbe"},
}
_PATH_LIST_OPTIONS = ("route-files", "additional-files")


def open_xml(path: str | os.PathLike[str]):
    """A binary file object of an XML file, gzipped or not (told by its first bytes, as SUMO does: SUMO
    reads ``.gz`` network, route and additional files everywhere)."""
    f = open(path, "rb")
    if f.read(2) == b"\x1f\x8b":
        f.close()
        return gzip.open(path, "rb")
    f.seek(0)
    return f


def _parse(path: Path) -> ET.ElementTree:
    with open_xml(path) as f:
        return ET.parse(f)


@dataclass(frozen=True)
class SumoConfig:
    """What a ``.sumocfg`` says: ``net_path`` (absolute), the route and additional files (absolute,
    in order), ``begin_s`` / ``end_s`` (None when not set), ``step_length_s`` and every option by name
    (``options``: name -> value as written)."""

    path: Path
    net_path: Path
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    begin_s: float = 0.0
    end_s: float | None = None
    step_length_s: float = 1.0
    options: dict[str, str] = field(default_factory=dict)


def _time(value: str, name: str, where: str) -> float:
    try:
        if ":" in value:  # SUMO also takes [[D:]H:]M:S
            total = 0.0
            for part in value.split(":"):
                total = total * 60.0 + float(part)
            return total
        return float(value)
    except ValueError:
        raise ScenarioError(f"{where}: {name} {value!r} is not a time in seconds") from None


def read_sumocfg(path: str | os.PathLike[str]) -> SumoConfig:
    """Read a SUMO configuration; raises ``ScenarioError`` naming the file (and the option) at fault:
    missing or unreadable file, not XML, no net-file, a listed file that does not exist."""
    p = Path(path)
    if not p.is_file():
        raise ScenarioError(f"SUMO configuration not found: {p}" if not p.exists() else f"{p} is not a file")
    try:
        root = _parse(p).getroot()
    except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
        raise ScenarioError(f"{p} is not valid XML: {exc}") from None
    except OSError as exc:
        raise ScenarioError(f"{p}: {exc.strerror}") from None
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ScenarioError(f"{p} is not a SUMO configuration (its root element is <{root.tag}>)")
    options: dict[str, str] = {}
    for section in root:
        for opt in section:
            if not isinstance(opt.tag, str):
                continue
            value = opt.get("value", opt.get("v"))
            if value is None:
                raise ScenarioError(f"{p}: option <{opt.tag}> has no value attribute")
            options[opt.tag] = value
    here = p.resolve().parent
    net = options.get("net-file")
    if not net:
        raise ScenarioError(f"{p}: no net-file (the closed loop needs the network)")
    net_path = (here / net).resolve()
    if not net_path.is_file():
        raise ScenarioError(f"{p}: net-file {net!r} not found ({net_path})")
    lists = {}
    for name in _PATH_LIST_OPTIONS:
        files = []
        for item in (s.strip() for s in options.get(name, "").split(",")):
            if not item:
                continue
            f = (here / item).resolve()
            if not f.is_file():
                raise ScenarioError(f"{p}: {name} names {item!r}, which does not exist ({f})")
            files.append(f)
        lists[name] = tuple(files)
    step = _time(options.get("step-length", "1"), "step-length", str(p))
    begin = _time(options.get("begin", "0"), "begin", str(p))
    end = _time(options["end"], "end", str(p)) if options.get("end") else None
    if end is not None and end < 0:  # SUMO's "no end"
        end = None
    return SumoConfig(p.resolve(), net_path, lists["route-files"], lists["additional-files"], begin, end, step,
                      options)


def output_options(options: dict[str, str]) -> list[str]:
    """The names among ``options`` that make SUMO write a file."""
    out = []
    for name, value in options.items():
        if not value or value.lower() in ("false", "true"):
            continue
        if name in _OUTPUT_NAMES or name.endswith(_OUTPUT_SUFFIXES):
            out.append(name)
    return out


def redirect_additional_outputs(files: tuple[Path, ...], out_dir: Path) -> tuple[list[Path], list[str]]:
    """The additional files to load, with every one that writes outputs (detectors, edgeData, a
    timedEvent's dest...) replaced by a copy in ``out_dir`` whose outputs go to ``out_dir`` (file name
    kept) and whose other relative paths point back to the original's folder; and the outputs moved."""
    loaded, moved = [], []
    for k, f in enumerate(files):
        try:
            tree = _parse(f)
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"additional file {f} is not valid XML: {exc}") from None
        changed = False
        for el in tree.getroot().iter():
            if not isinstance(el.tag, str):
                continue
            for attr, value in list(el.attrib.items()):
                if attr in _ADDITIONAL_OUTPUTS and el.tag in _ADDITIONAL_OUTPUTS[attr] and value:
                    # absolute: SUMO resolves a relative path in a file against that file's folder
                    el.set(attr, str((out_dir / Path(value).name).resolve()))
                    moved.append(Path(value).name)
                    changed = True
                elif value and "," not in value and not os.path.isabs(value) and (f.parent / value).is_file():
                    el.set(attr, str((f.parent / value).resolve()))
        if changed:
            name = f.name[:-3] if f.name.endswith(".gz") else f.name  # written uncompressed
            copy = out_dir / f"additional{k}.{name}"
            tree.write(copy, encoding="UTF-8", xml_declaration=True)
            loaded.append(copy)
        else:
            loaded.append(f)
    return loaded, sorted(set(moved))


def loop_options(options: dict[str, str], out_dir: Path, where: str) -> tuple[list[str], list[str]]:
    """(command-line options to add after ``-c``, notes to say) for a user's options: the loop's needs
    added (a user value that contradicts one is a ``ScenarioError``), and every output the user asked
    for written into ``out_dir`` under its own file name instead of next to the configuration."""
    args, notes = [], []
    for name, need in LOOP_NEEDS.items():
        have = options.get(name)
        if have is not None and have.lower() != need:
            raise ScenarioError(f"{where}: option {name}={have!r} cannot be used with the closed loop, which needs "
                                f"{name}={need} (SUMO must report collisions and keep the vehicles)")
        if have is None:  # the session sets it
            notes.append(f"--{name} {need}")
    for name in output_options(options):
        if name in SESSION_OPTIONS:  # the run's own output of that kind replaces it
            continue
        target = out_dir / Path(options[name]).name
        args += [f"--{name}", str(target)]
        notes.append(f"--{name} {target.name} (in the run folder)")
    if options.get("output-prefix"):  # it would be put before the run folder's paths
        args += ["--output-prefix", ""]
        notes.append("--output-prefix '' (outputs go to the run folder)")
    return args, notes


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

    begin = _time(el.get("begin", "0"), "begin", f"{f}: flow {el.get('id', '')!r}")
    end = _time(el.get("end"), "end", f"{f}: flow {el.get('id', '')!r}") if el.get("end") else None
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
    vehicles: dict[str, DemandVehicle] = {}
    vtypes: dict[str, dict[str, str]] = {}
    edges: dict[str, str] = {}
    routes: dict[str, tuple[str, ...]] = {}
    pending: list[tuple[str, Path, float | None, str, str]] = []  # vehicles naming a route by id
    flows: dict[str, Path] = {}
    flow_els: dict[str, tuple] = {}  # flow id -> (its attributes, file, its edges, is a trip, route id)

    def used(es, what):
        for e in es:
            edges.setdefault(e, what)

    for f in files:
        f = Path(f)
        current = None  # the vehicle whose <route> child comes next
        flow = None  # the flow whose <route> child comes next
        try:
            with open_xml(f) as stream:
                for event, el in ET.iterparse(stream, events=("start", "end")):
                    tag = el.tag
                    if event == "start":
                        if tag in ("vehicle", "trip"):
                            dep = el.get("depart", "0")
                            try:
                                depart = float(dep)
                            except ValueError:
                                depart = None
                            current = (el.get("id", ""), depart, el.get("type", "DEFAULT_VEHTYPE"), tag == "trip")
                            ends = tuple(x for x in (el.get("from"), *(el.get("via") or "").split(), el.get("to"))
                                         if x)
                            if ends:
                                used(ends, f"{f.name}: {tag} {current[0]!r}")
                                vehicles[current[0]] = DemandVehicle(current[0], f, depart, current[2], ends, True)
                            elif el.get("route"):
                                pending.append((current[0], f, depart, current[2], el.get("route")))
                        elif tag == "flow":
                            fid = el.get("id", "")
                            flows[fid] = f
                            flow = fid
                            ends = tuple(x for x in (el.get("from"), *(el.get("via") or "").split(), el.get("to"))
                                         if x)
                            used(ends, f"{f.name}: flow {fid!r}")
                            flow_els[fid] = (dict(el.attrib), f, ends, bool(ends), el.get("route"))
                        continue
                    if tag == "vType":
                        vtypes[el.get("id", "")] = dict(el.attrib)
                    elif tag == "route":
                        es = tuple((el.get("edges") or "").split())
                        if current is not None and el.get("id") is None:
                            used(es, f"{f.name}: vehicle {current[0]!r}")
                            vid, depart, vtype, _ = current
                            vehicles[vid] = DemandVehicle(vid, f, depart, vtype, es)
                        elif flow is not None and el.get("id") is None:
                            used(es, f"{f.name}: flow {flow!r}")
                            attrs, ff, _, _, _ = flow_els[flow]
                            flow_els[flow] = (attrs, ff, es, False, None)
                        else:
                            used(es, f"{f.name}: route {el.get('id', '')!r}")
                            routes[el.get("id", "")] = es
                    elif tag in ("vehicle", "trip"):
                        current = None
                        el.clear()
                    elif tag == "flow":
                        flow = None
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"route file {f} is not valid XML: {exc}") from None
    for vid, f, depart, vtype, rid in pending:
        vehicles[vid] = DemandVehicle(vid, f, depart, vtype, routes.get(rid, ()))
    specs = {}
    for fid, (attrs, f, es, is_trip, rid) in flow_els.items():
        if rid is not None:
            es = routes.get(rid, ())
        el = ET.Element("flow", attrs)
        specs[fid] = _flow_spec(el, f, es, is_trip)
    return Demand(vehicles, vtypes, edges, flows, specs)


@dataclass(frozen=True)
class LightPrograms:
    """The traffic-light programs a simulation runs (the one loaded last per light: the network's, or
    an additional file's): ``programs`` light id -> (its offset, its phases as (duration s, state))."""

    programs: dict[str, tuple[str, tuple[tuple[float, str], ...]]]

    def long_phases(self, longer_than_s: float) -> dict[str, float]:
        """The lights that hold a phase longer than ``longer_than_s``, with their longest phase (s)."""
        out = {}
        for tls, (_, phases) in self.programs.items():
            longest = max((d for d, _ in phases), default=0.0)
            if longest > longer_than_s:
                out[tls] = longest
        return out


def light_programs(net_path: Path, additional_files=()) -> LightPrograms:
    """Read the programs SUMO runs: every ``tlLogic`` of the network, then of the additional files in
    order (a light's later program replaces its earlier one, as in SUMO; gzipped files too). Raises
    ``ScenarioError`` naming a file that is not XML."""
    programs: dict[str, tuple[str, tuple[tuple[float, str], ...]]] = {}
    for path in (net_path, *additional_files):
        seen: set[str] = set()
        try:
            with open_xml(path) as stream:
                for _, el in ET.iterparse(stream):
                    if el.tag != "tlLogic":
                        if el.tag in ("edge", "junction", "connection", "lane", "request"):
                            el.clear()
                        continue
                    tls = el.get("id", "")
                    if path == net_path and tls in seen:  # a light with several programs: its first one
                        continue
                    seen.add(tls)
                    phases = []
                    for phase in el.iter("phase"):
                        try:
                            phases.append((float(phase.get("duration", "0")), phase.get("state", "")))
                        except ValueError:
                            raise ScenarioError(f"{path}: traffic light {tls!r} has a phase duration "
                                                f"{phase.get('duration')!r}, not a number") from None
                    if phases:
                        programs[tls] = (el.get("offset", "0"), tuple(phases))
                    el.clear()
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"{path} is not valid XML: {exc}") from None
    return LightPrograms(programs)


def write_fixed_time_lights(net_path: Path, out_path: Path, max_phase_s: float = 30.0, *,
                            additional_files=(), only=None) -> int:
    """An additional file that gives every traffic light of the network (or the lights in ``only``) a
    fixed-time copy of the program it runs (``light_programs``: the network's, or the additional files'
    that replace it), each phase at most ``max_phase_s`` long (the SUMO wheel's game scenarios hold one
    phase for 1,000-10,000 s). SUMO runs the program loaded last, so loading it after the others replaces
    theirs. Gzipped inputs are read too. Returns the number of lights written."""
    programs = light_programs(Path(net_path), additional_files).programs
    root = ET.Element("additional")
    n = 0
    for tls, (offset, phases) in programs.items():
        if only is not None and tls not in only:
            continue
        logic = ET.SubElement(root, "tlLogic", id=tls, type="static", programID="adrrt_fixed", offset=offset)
        for dur, state in phases:
            ET.SubElement(logic, "phase", duration=f"{min(dur, max_phase_s):g}", state=state)
        n += 1
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(out_path, encoding="UTF-8", xml_declaration=True)
    return n


_SHORT = {"-n": "net-file", "-r": "route-files", "-a": "additional-files", "-c": "configuration-file"}
# not part of a replay's configuration: the run's outputs (a replay writes its own) and GUI switches
_NOT_REPLAYED = ("tripinfo-output", "tripinfo-output.write-unfinished", "collision-output", "statistic-output",
                 "fcd-output", "device.fcd.explicit", "device.fcd.radius", "device.ssm.explicit", "device.ssm.file",
                 "device.ssm.measures", "device.ssm.thresholds", "device.ssm.range", "start", "quit-on-end")


def write_run_config(args: list[str], path: Path) -> dict[str, str]:
    """A ``.sumocfg`` of the simulation a run's SUMO command line (``args``, binary first) describes: a
    user's configuration's options merged in (the command line's win, as in SUMO), files in the run
    folder named relative to it, the run's own outputs left out. Returns the options written."""
    options: dict[str, str] = {}
    i = 1
    pairs = []
    while i < len(args):
        name = _SHORT.get(args[i], args[i].lstrip("-"))
        pairs.append((name, args[i + 1]))
        i += 2
    for name, value in pairs:
        if name == "configuration-file":
            cfg = read_sumocfg(value)
            options.update(cfg.options)
            options["net-file"] = str(cfg.net_path)
            options["route-files"] = ",".join(str(p) for p in cfg.route_files)
            options["additional-files"] = ",".join(str(p) for p in cfg.additional_files)
    for name, value in pairs:
        if name != "configuration-file":
            options[name] = value
    for name in _NOT_REPLAYED:
        options.pop(name, None)
    for name in output_options(options):  # anything else the user asked to be written: the replay's own
        options.pop(name, None)
    here = path.parent.resolve()
    for name in ("net-file", "route-files", "additional-files"):
        if options.get(name):
            files = []
            for item in options[name].split(","):
                # the command line's paths are the working folder's; a .sumocfg's are its own folder's
                p = Path(item).resolve()
                files.append(str(p.relative_to(here)) if p.is_relative_to(here) else str(p))
            options[name] = ",".join(files)
        else:
            options.pop(name, None)
    root = ET.Element("configuration")
    for name, value in options.items():
        ET.SubElement(root, name, value=value)
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return options


def runnable_config(cfg: SumoConfig, out_dir: Path, gui: bool) -> Path:
    """The user's configuration as the loop starts it: without a GUI, a copy in ``out_dir`` without its
    ``gui_only`` section (``sumo`` refuses some of its options, e.g. bs3d's ``osg-view``), every relative
    path in it pointing back to the original's folder; with one, the file itself."""
    if gui:
        return cfg.path
    tree = _parse(cfg.path)
    root = tree.getroot()
    for section in list(root):
        if section.tag == "gui_only":
            root.remove(section)
    here = cfg.path.parent
    for section in root:
        for opt in section:
            value = opt.get("value")
            if not value or opt.tag.endswith(("-output", "-log")) or opt.tag in _OUTPUT_NAMES:
                continue
            items = [s.strip() for s in value.split(",")]
            if items and all(s and not os.path.isabs(s) and (here / s).exists() for s in items):
                opt.set("value", ",".join(str((here / s).resolve()) for s in items))
    copy = out_dir / "user.sumocfg"
    tree.write(copy, encoding="UTF-8", xml_declaration=True)
    return copy
