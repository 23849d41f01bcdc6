"""Imported once by the sweep's fork server (see ``launch``): everything a run loads before its first
step, so each forked run starts warm. Starts no simulation.

Not ``adrrt_sumo.cli``: a run's process re-runs the sweep's main module (multiprocessing does, under
the name ``__mp_main__``), and that is the CLI when the sweep was started with ``python -m
adrrt_sumo.cli``; had the server imported it, runpy would warn on every run."""

import importlib
import os

os.environ.setdefault("MPLBACKEND", "Agg")

for _name in ("adrrt_sumo.sim.closed_loop", "pandas"):  # the run itself; pandas writes trajectory.csv
    importlib.import_module(_name)
try:
    from adrrt_sumo.report.plots import pyplot

    pyplot()
except Exception:  # noqa: BLE001 - matplotlib is optional; a run without it skips its plot
    pass

from adrrt_sumo.planner.warmup import warm_up  # noqa: E402

warm_up()
