"""Where a sweep's runs execute. The sweep hands each executor a function and its arguments and gets
results back as they complete; it does not know which executor it has.

Every run gets its own ``adrrt run`` process (libsumo allows one simulation per process; see
``launch``), so an executor only decides how many run at once and on which machine.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any, Protocol

from adrrt_sumo.errors import AdrrtError
from adrrt_sumo.sweep.launch import start_warm_server

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "make_executor"]


class Executor(Protocol):
    workers: int
    description: str

    def map_unordered(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        """Yield (item, result or the exception it raised) in completion order."""
        ...

    def close(self) -> None: ...


class LocalExecutor:
    """``workers`` runs at a time on this machine (default: its cores). Starting one loads the warm
    server the runs fork from (see ``launch``)."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = max(1, workers or os.cpu_count() or 1)
        self.description = f"local pool, {self.workers} worker(s)"
        self._pool = ThreadPoolExecutor(self.workers)
        start_warm_server()

    def map_unordered(self, fn, items):
        futures = {self._pool.submit(fn, item): item for item in items}
        for fut in as_completed(futures):
            try:
                yield futures[fut], fut.result()
            except Exception as exc:  # noqa: BLE001 - a failing run becomes a failed row
                yield futures[fut], exc

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler (``address``) or a local cluster of
    ``local_workers`` processes. Needs the ``dask`` extra, imported only here. Starting one loads every
    worker's warm server."""

    def __init__(self, address: str | None = None, local_workers: int | None = None) -> None:
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise AdrrtError("Dask is not installed: pip install 'adrrt-sumo[dask]'") from None
        self._cluster = None
        if address:
            check_scheduler_address(address)
            try:
                self._client = Client(address, timeout="20s")
            except (OSError, TimeoutError, ValueError) as exc:
                raise AdrrtError(f"cannot reach the Dask scheduler at {address}: {str(exc).splitlines()[0][:160]}") \
                    from None
            self.description = f"Dask cluster at {address}"
        else:
            import dask

            # non-daemonic worker processes may fork each run from a warm server (see ``launch``); on an
            # existing cluster, set distributed.worker.daemon: false in its config for the same.
            # runs are whole processes that a worker only waits on: its task profiler (a stack sample
            # every 10 ms) and frequent monitors would take CPU from the runs on a small machine
            quiet = {"distributed.worker.daemon": False, "distributed.worker.profile.enabled": False,
                     "distributed.admin.system-monitor.gil.enabled": False,
                     "distributed.admin.system-monitor.interval": "2s",
                     "distributed.worker.memory.monitor-interval": "1s"}
            with dask.config.set(quiet):
                self._cluster = LocalCluster(n_workers=local_workers or 1, threads_per_worker=1, processes=True,
                                             dashboard_address=None, silence_logs=40)
            self._client = Client(self._cluster)
            self.description = f"local Dask cluster, {local_workers or 1} worker(s)"
        self.workers = sum(w.get("nthreads", 1) for w in self._client.scheduler_info()["workers"].values()) or 1
        self._client.run(start_warm_server)  # every worker loads its warm server now, side by side

    def map_unordered(self, fn, items):
        from distributed import as_completed as dask_completed

        items = list(items)
        futures = [self._client.submit(fn, item, pure=False, key=f"run-{i}-{id(item)}") for i, item in enumerate(items)]
        index = {f.key: item for f, item in zip(futures, items)}
        for fut in dask_completed(futures):
            try:
                yield index[fut.key], fut.result()
            except Exception as exc:  # noqa: BLE001 - KilledWorker and friends become failed rows
                yield index[fut.key], exc

    def close(self) -> None:
        self._client.close()
        if self._cluster is not None:
            self._cluster.close()


SCHEDULER_ADDRESS = re.compile(r"^(?:(?:tcp|tls|ws|wss|ucx)://)?[A-Za-z0-9.\-\[\]:]+:\d{1,5}$")


def check_scheduler_address(address: str) -> None:
    """Refuse what cannot be a Dask scheduler's address (``tcp://host:port``, ``tls://host:port``)."""
    if not SCHEDULER_ADDRESS.match(address):
        raise AdrrtError(f"--scheduler {address!r} is not a Dask scheduler address such as tcp://host:8786 "
                         f"or tls://host:8786")


def make_executor(workers: int | None = None, scheduler: str | None = None, dask_local: int | None = None) -> Executor:
    if scheduler is not None or dask_local is not None:
        return DaskExecutor(scheduler, dask_local)
    return LocalExecutor(workers)
