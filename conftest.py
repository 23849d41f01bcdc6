"""The suite compiles the planner core once, beside the tests, not once per pytest-xdist worker.

A fresh checkout has no numba cache: every process that plans first compiles the core (about 75 s of
one core here). With ``-n 2`` both workers used to compile it at the same time (at collection, through
``sweep/_warm.py``'s import), so for 90 s the two cores did the same work. Now the main pytest process
starts one warm-up process and holds a lock until it ends; the tests that need no compiled code run
first, and a worker waits for the lock before its first other test. Without the cache nothing changes
but the order; with it, the warm-up only loads the cache (~2 s)."""

from __future__ import annotations

import fcntl
import os
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

# importing it warms the planner up (it is the sweep fork server's preload): never at collection
collect_ignore = ["adrrt_sumo/sweep/_warm.py"]

LOCK_ENV = "ADRRT_TEST_WARM_LOCK"
# test files that plan nothing and load no compiled kernel: they run while the core compiles
NO_KERNELS = {"test_cli_route.py", "test_junction_rules.py", "test_lane_graph.py", "test_relevance.py",
              "test_route.py", "test_routing_optimality.py", "test_sumo_accepts_route.py", "test_structure.py"}
_waited = [False]


def pytest_configure(config) -> None:
    if hasattr(config, "workerinput") or LOCK_ENV in os.environ:  # a worker: the main process warms up
        return
    fd, path = tempfile.mkstemp(prefix="adrrt-warm-", suffix=".lock")
    fcntl.flock(fd, fcntl.LOCK_EX)
    os.environ[LOCK_ENV] = path  # the workers inherit it
    child = subprocess.Popen([sys.executable, "-c", "from adrrt_sumo.planner.warmup import warm_up; warm_up()"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def release() -> None:
        child.wait()
        fcntl.flock(fd, fcntl.LOCK_UN)
        os.close(fd)

    threading.Thread(target=release, daemon=True).start()
    config.add_cleanup(lambda: Path(path).unlink(missing_ok=True))


def _needs_kernels(item) -> bool:
    return Path(str(item.fspath)).name not in NO_KERNELS


def pytest_collection_modifyitems(config, items) -> None:
    items.sort(key=_needs_kernels)  # stable: the order within each group stays


def pytest_runtest_setup(item) -> None:
    path = os.environ.get(LOCK_ENV)
    if _waited[0] or not path or not _needs_kernels(item):
        return
    _waited[0] = True
    try:
        with open(path) as fh:
            fcntl.flock(fh, fcntl.LOCK_SH)  # blocks until the warm-up has ended
            fcntl.flock(fh, fcntl.LOCK_UN)
    except OSError:  # the lock is gone: the warm-up has ended
        pass
