"""The scenarios the package ships (``scenarios/*.toml``, in ``adrrt_sumo/_data``): ``adrrt run NAME``
from any folder, ``adrrt scenarios`` lists them."""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from pathlib import Path

__all__ = ["ShippedScenario", "scenarios_dir", "shipped_scenarios", "find_scenario"]


@dataclass(frozen=True)
class ShippedScenario:
    name: str  # the file's stem: what ``adrrt run`` takes
    path: Path
    description: str
    kind: str  # "one ego" or "fleet"


def scenarios_dir() -> Path:
    return (Path(__file__).resolve().parent / "_data" / "scenarios").resolve()


def shipped_scenarios() -> list[ShippedScenario]:
    """Every shipped closed-loop scenario (sweep files and the paper's 2D problems left out), by name."""
    out = []
    for path in sorted(scenarios_dir().glob("*.toml")):
        try:
            with open(path, "rb") as f:
                raw = tomllib.load(f)
        except (OSError, tomllib.TOMLDecodeError):
            continue
        if "ego" not in raw and "automated" not in raw:  # a sweep
            continue
        out.append(ShippedScenario(path.stem, path, str(raw.get("description", "")).strip(),
                                   "fleet" if "automated" in raw else "one ego"))
    return out


def find_scenario(text: str) -> Path | None:
    """The shipped scenario ``text`` names (``arterial_overtake`` or ``arterial_overtake.toml``), when no
    file of that name exists where it was given; None otherwise."""
    if os.path.exists(text) or os.sep in text:
        return None
    stem = text[:-5] if text.endswith(".toml") else text
    return next((s.path for s in shipped_scenarios() if s.name == stem), None)
