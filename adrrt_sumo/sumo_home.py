"""Locate the SUMO installation that the ``eclipse-sumo`` wheel brings.

No system SUMO and no manual ``SUMO_HOME`` are needed: ``import sumo`` knows its folder.
"""

from __future__ import annotations

import os
import subprocess
from functools import lru_cache
from pathlib import Path

__all__ = ["sumo_home", "sumo_binary", "sumo_environ", "run_sumo_tool"]


@lru_cache(maxsize=1)
def sumo_home() -> Path:
    """The SUMO folder: ``$SUMO_HOME`` if set and valid, else the eclipse-sumo wheel's."""
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return Path(env)
    import sumo  # the eclipse-sumo wheel

    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str) -> Path:
    """Path of a SUMO binary such as ``sumo``, ``netgenerate`` or ``netconvert``."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise FileNotFoundError(f"SUMO binary {name!r} not found in {path.parent}")
    return path


def sumo_environ() -> dict[str, str]:
    """A copy of the process environment with ``SUMO_HOME`` and ``PROJ_LIB`` set.

    Without them SUMO warns that it disables XML validation and netconvert warns about proj.db.
    """
    env = dict(os.environ)
    home = sumo_home()
    env["SUMO_HOME"] = str(home)
    env.setdefault("PROJ_LIB", str(home / "data" / "proj"))
    return env


def run_sumo_tool(name: str, *args: str) -> subprocess.CompletedProcess[str]:
    """Run a SUMO binary with arguments; raises ``subprocess.CalledProcessError`` on failure."""
    return subprocess.run(
        [str(sumo_binary(name)), *args],
        env=sumo_environ(),
        check=True,
        capture_output=True,
        text=True,
    )
