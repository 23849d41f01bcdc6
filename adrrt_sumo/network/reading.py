"""Reading a SUMO network file with sumolib, with errors that name the file."""

from __future__ import annotations

import os
import xml.sax
from pathlib import Path

import sumolib

from adrrt_sumo.errors import NetworkFileNotFound, NotASumoNetwork
from adrrt_sumo.network.catalog import resolve_network

__all__ = ["read_network"]


def read_network(name_or_path: str | os.PathLike[str], *, with_internal: bool = True) -> sumolib.net.Net:
    """Read a network by index name or path; internal (junction) lanes are read by default.

    Raises ``NetworkFileNotFound`` or ``NotASumoNetwork`` (not XML, or XML without edges).
    """
    path: Path = resolve_network(name_or_path)
    try:
        net = sumolib.net.readNet(str(path), withInternal=with_internal)
    except FileNotFoundError as exc:
        raise NetworkFileNotFound(f"network file not found: {path}") from exc
    # sumolib parses with lxml when it is installed: its XMLSyntaxError is a SyntaxError
    except (xml.sax.SAXException, SyntaxError, ValueError, KeyError, OSError, EOFError) as exc:
        raise NotASumoNetwork(f"{path} is not a SUMO network: {str(exc).splitlines()[0][:120]}") from exc
    if not net.getEdges(withInternal=False):
        raise NotASumoNetwork(f"{path} is not a SUMO network: it has no edges")
    net.adrrt_path = path  # where it came from, for messages and reports
    return net
