"""Which traffic-light programs a run uses (``--lights`` / the scenario's ``lights``): the programs as
the network and additional files have them, or fixed-time copies of them.

The SUMO wheel's game scenarios (A10KW, cross, fkk_in, square, grid6) hold one phase for 10,000 s: a
player switches them. Run as shipped, a car waits at their red until the run ends. ``auto`` (the
default) gives the lights that hold a phase longer than ``LONG_PHASE_S`` fixed-time copies of their
own programs, each phase at most ``FIXED_MAX_PHASE_S``; ``fixed`` does so for every light; ``as-is``
keeps every program.
"""

from __future__ import annotations

import logging
from pathlib import Path

from adrrt_sumo.scenario import LIGHTS_MODES
from adrrt_sumo.sumo_config import light_programs, write_fixed_time_lights

__all__ = ["LIGHTS_MODES", "LONG_PHASE_S", "FIXED_MAX_PHASE_S", "LIGHTS_FILE", "fixed_lights"]

log = logging.getLogger(__name__)

LONG_PHASE_S = 300.0  # a phase held longer than this is a program switched by hand, not a cycle
FIXED_MAX_PHASE_S = 30.0
LIGHTS_FILE = "fixed_lights.add.xml"


def fixed_lights(mode: str, net_path: Path, additional_files, out_dir: Path, where: str) -> Path | None:
    """The additional file (in ``out_dir``, loaded after the others) of fixed-time light programs that
    ``mode`` asks for, or None; what it does is said in one line."""
    if mode == "as-is":
        return None
    programs = light_programs(Path(net_path), tuple(additional_files))
    long = programs.long_phases(LONG_PHASE_S)
    if mode == "auto" and not long:
        return None
    only = set(long) if mode == "auto" else None
    path = Path(out_dir) / LIGHTS_FILE
    n = write_fixed_time_lights(Path(net_path), path, FIXED_MAX_PHASE_S, additional_files=tuple(additional_files),
                                only=only)
    if mode == "auto":
        log.warning("%s: %d traffic light(s) hold a phase for up to %g s (a program switched by hand): they run "
                    "fixed-time copies of it, at most %g s a phase (--lights as-is keeps them)", where, n,
                    max(long.values()), FIXED_MAX_PHASE_S)
    else:
        log.warning("%s: %d traffic light(s) run fixed-time copies of their programs, at most %g s a phase "
                    "(--lights fixed)", where, n, FIXED_MAX_PHASE_S)
    return path if n else None
