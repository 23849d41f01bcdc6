"""Background traffic from a density, generated reproducibly with SUMO's randomTrips.py and duarouter."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from adrrt_sumo.errors import SimulationError
from adrrt_sumo.sumo_home import sumo_environ, sumo_home

__all__ = ["generate_background_traffic"]


def generate_background_traffic(net_path: Path, out_dir: Path, *, density_veh_per_h_per_km: float, end_s: float,
                                seed: int, vclass: str = "passenger") -> Path | None:
    """Write ``background.rou.xml`` into ``out_dir`` (None when the density is 0).

    ``density_veh_per_h_per_km`` is randomTrips' ``--insertion-density``: vehicles inserted per hour per
    kilometre of lane the class may use. The same seed gives the same file.
    """
    if density_veh_per_h_per_km <= 0:
        return None
    out = out_dir / "background.rou.xml"
    trips = out_dir / "background.trips.xml"
    cmd = [sys.executable, str(sumo_home() / "tools" / "randomTrips.py"), "-n", str(net_path),
           "-o", str(trips), "-r", str(out), "--seed", str(seed), "-b", "0", "-e", f"{end_s:g}",
           "--insertion-density", f"{density_veh_per_h_per_km:g}", "--vehicle-class", vclass,
           "--fringe-factor", "5", "--min-distance", "150", "--prefix", "bg", "--validate",
           "--trip-attributes", 'departLane="best" departSpeed="max"', "--remove-loops"]
    result = subprocess.run(cmd, env=sumo_environ(), capture_output=True, text=True)
    if result.returncode != 0 or not out.exists():
        last = (result.stderr or result.stdout).strip().splitlines()[-1:] or ["no output"]
        raise SimulationError(f"randomTrips failed for {net_path}: {last[0][:200]}")
    return out
