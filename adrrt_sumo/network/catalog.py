"""The index of named networks (``sumo_nets/index.toml``): ``--net grid`` instead of a path."""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from adrrt_sumo.errors import NetworkFileNotFound, UnknownNetworkName
from adrrt_sumo.sumo_home import sumo_home

__all__ = ["NetworkEntry", "nets_dir", "network_index", "default_network", "resolve_network"]

NETWORK_SUFFIXES = (".net.xml", ".net.xml.gz")


@dataclass(frozen=True)
class NetworkEntry:
    """One named network: where its file is and what it is."""

    name: str
    path: Path
    description: str
    origin: str  # "repository" (sumo_nets/) or "sumo-wheel"


def nets_dir() -> Path:
    """The ``sumo_nets`` folder: ``$ADRRT_NETS_DIR``, or the one the package ships (``adrrt_sumo/_data``,
    a link to the repository's ``sumo_nets/`` in a checkout)."""
    env = os.environ.get("ADRRT_NETS_DIR")
    return Path(env) if env else (Path(__file__).resolve().parents[1] / "_data" / "sumo_nets").resolve()


@lru_cache(maxsize=4)
def _read_index(index_path: Path) -> tuple[str, dict[str, NetworkEntry]]:
    try:
        with open(index_path, "rb") as f:
            raw = tomllib.load(f)
    except FileNotFoundError:  # no networks by name here (a worker given the files themselves): paths only
        return "grid", {}
    entries: dict[str, NetworkEntry] = {}
    for name, spec in raw.get("networks", {}).items():
        if "file" in spec:
            entries[name] = NetworkEntry(name, index_path.parent / spec["file"], spec["description"], "repository")
        else:
            entries[name] = NetworkEntry(name, sumo_home() / spec["sumo"], spec["description"], "sumo-wheel")
    return raw.get("default", next(iter(entries))), entries


def network_index() -> dict[str, NetworkEntry]:
    """All named networks, in index order."""
    return dict(_read_index(nets_dir() / "index.toml")[1])


def default_network() -> str:
    """Name of the default network (the urban grid)."""
    return _read_index(nets_dir() / "index.toml")[0]


def resolve_network(name_or_path: str | os.PathLike[str]) -> Path:
    """A network name from the index, or a path to a ``.net.xml`` / ``.net.xml.gz`` file.

    Raises
    ------
    UnknownNetworkName
        Neither a known name nor something that looks like a network path.
    NetworkFileNotFound
        The path (or the file behind the name) does not exist.
    """
    text = os.fspath(name_or_path)
    index = network_index()
    if text in index:
        path = index[text].path
    elif text.endswith(NETWORK_SUFFIXES) or os.sep in text or Path(text).suffix:
        path = Path(text)
    else:
        raise UnknownNetworkName(
            f"unknown network {text!r}: not a name in the index ({', '.join(index)}) nor a .net.xml path"
        )
    if not path.is_file():
        raise NetworkFileNotFound(f"network file not found: {path}")
    return path
