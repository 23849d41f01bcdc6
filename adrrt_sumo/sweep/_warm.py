"""Imported once by the sweep's fork server (see ``launch``): everything a run loads before its first
step, so each forked run starts warm. Starts no simulation.

Not ``adrrt_sumo.cli``: a run's process re-runs the sweep's main module (multiprocessing does, under
the name ``__mp_main__``), and that is the CLI when the sweep was started with ``python -m
adrrt_sumo.cli``; had the server imported it, runpy would warn on every run."""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import adrrt_sumo.sim.closed_loop  # noqa: E402,F401
import pandas  # noqa: E402,F401 - trajectory.csv
from adrrt_sumo.planner import _kernels  # noqa: E402

try:
    import adrrt_sumo.report.plots  # noqa: F401

    adrrt_sumo.report.plots.pyplot()
except Exception:  # noqa: BLE001 - matplotlib is optional; a run without it skips its plot
    pass

_kernels.warm_up()
