"""A ``.sumocfg`` read as SUMO reads it (paths against the file's folder, times in seconds or
``[[D:]H:]M:S``), and the XML reading the other SUMO files share (gzipped or not)."""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from adrrt_sumo.errors import ScenarioError

__all__ = ["SumoConfig", "read_sumocfg", "open_xml", "parse_xml", "parse_time"]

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


def parse_xml(path: Path) -> ET.ElementTree:
    """An XML file parsed, gzipped or not (``open_xml``)."""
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


def parse_time(value: str, name: str, where: str) -> float:
    """A SUMO time (seconds, or ``[[D:]H:]M:S``) in seconds; raises ``ScenarioError`` naming ``where`` and
    the option ``name``."""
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
        root = parse_xml(p).getroot()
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
    step = parse_time(options.get("step-length", "1"), "step-length", str(p))
    begin = parse_time(options.get("begin", "0"), "begin", str(p))
    end = parse_time(options["end"], "end", str(p)) if options.get("end") else None
    if end is not None and end < 0:  # SUMO's "no end"
        end = None
    return SumoConfig(p.resolve(), net_path, lists["route-files"], lists["additional-files"], begin, end, step,
                      options)
