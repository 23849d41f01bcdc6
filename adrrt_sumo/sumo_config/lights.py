"""The traffic-light programs a simulation runs, and fixed-time copies of them (for the SUMO wheel's
scenarios whose lights hold one phase for 1,000-10,000 s)."""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from adrrt_sumo.errors import ScenarioError
from adrrt_sumo.sumo_config.sumocfg import open_xml

__all__ = ["LightPrograms", "light_programs", "write_fixed_time_lights"]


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
