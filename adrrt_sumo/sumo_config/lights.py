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
    an additional file's): ``programs`` light id -> (its offset, its phases as (duration s, state));
    ``others``: light id -> the phases of its other programs (a game's programs, switched by hand)."""

    programs: dict[str, tuple[str, tuple[tuple[float, str], ...]]]
    others: dict[str, tuple[tuple[tuple[float, str], ...], ...]] = None  # type: ignore[assignment]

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
    others: dict[str, list[tuple[tuple[float, str], ...]]] = {}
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
                    phases = []
                    for phase in el.iter("phase"):
                        try:
                            phases.append((float(phase.get("duration", "0")), phase.get("state", "")))
                        except ValueError:
                            raise ScenarioError(f"{path}: traffic light {tls!r} has a phase duration "
                                                f"{phase.get('duration')!r}, not a number") from None
                    if path == net_path and tls in seen:  # a light with several programs: its first one runs
                        others.setdefault(tls, []).append(tuple(phases))
                    elif phases:
                        seen.add(tls)
                        programs[tls] = (el.get("offset", "0"), tuple(phases))
                    el.clear()
        except (ET.ParseError, EOFError, gzip.BadGzipFile) as exc:
            raise ScenarioError(f"{path} is not valid XML: {exc}") from None
    return LightPrograms(programs, {k: tuple(v) for k, v in others.items()})


AMBER_S = 3.0  # the amber put between two joined programs' phases where a link goes from green to red


def _every_link_green(phases, others, max_phase_s: float) -> list[tuple[float, str]]:
    """``phases`` (each at most ``max_phase_s``), followed by the phases of ``others`` (the light's other
    programs) that give a green to a link ``phases`` never do, with an amber where a link goes from green
    straight to red: a fixed-time copy of a game's program must serve every link (bs3d's four programs
    each leave one link red for good, so the copy of one kept that link's vehicles waiting forever)."""
    out = [(min(d, max_phase_s), st) for d, st in phases]
    n = len(out[0][1]) if out else 0
    missing = {i for i in range(n) if all(st[i] not in "Gg" for _, st in out)}
    extra = []
    for program in others:
        gives = [(d, st) for d, st in program if len(st) == n and any(st[i] in "Gg" for i in missing)]
        for d, st in gives:
            extra.append((min(d, max_phase_s), st))
            missing -= {i for i in missing if st[i] in "Gg"}
        if not missing:
            break
    if not extra:
        return out
    joined, k0 = [], len(out)
    seq = out + extra
    for k, (d, st) in enumerate(seq):
        joined.append((d, st))
        nxt = seq[(k + 1) % len(seq)][1]
        if (k >= k0 - 1) and any(a in "Gg" and b in "rs" for a, b in zip(st, nxt)):  # at and after the join
            joined.append((AMBER_S, "".join("y" if a in "Gg" and b in "rs" else a for a, b in zip(st, nxt))))
    return joined


def write_fixed_time_lights(net_path: Path, out_path: Path, max_phase_s: float = 30.0, *,
                            additional_files=(), only=None) -> int:
    """An additional file that gives every traffic light of the network (or the lights in ``only``) a
    fixed-time copy of the program it runs (``light_programs``: the network's, or the additional files'
    that replace it), each phase at most ``max_phase_s`` long (the SUMO wheel's game scenarios hold one
    phase for 1,000-10,000 s), with the phases of its other programs that give a green to a link it never
    does (``_every_link_green``). SUMO runs the program loaded last, so loading it after the others replaces
    theirs. Gzipped inputs are read too. Returns the number of lights written."""
    light = light_programs(Path(net_path), additional_files)
    programs = light.programs
    root = ET.Element("additional")
    n = 0
    for tls, (offset, phases) in programs.items():
        if only is not None and tls not in only:
            continue
        logic = ET.SubElement(root, "tlLogic", id=tls, type="static", programID="adrrt_fixed", offset=offset)
        for dur, state in _every_link_green(phases, (light.others or {}).get(tls, ()), max_phase_s):
            ET.SubElement(logic, "phase", duration=f"{dur:g}", state=state)
        n += 1
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(out_path, encoding="UTF-8", xml_declaration=True)
    return n
