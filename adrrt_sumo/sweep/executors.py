"""Where a sweep's runs execute. The sweep hands each executor a function and its arguments and gets
results back as they complete; it does not know which executor it has.

Every run gets its own ``adrrt run`` process (libsumo allows one simulation per process; see
``launch``), so an executor only decides how many run at once and on which machine.
"""

from __future__ import annotations

import logging
import os
import re
import tomllib
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from pathlib import Path
from typing import Any, Protocol

from adrrt_sumo.errors import AdrrtError
from adrrt_sumo.sweep.launch import start_warm_server

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "make_executor", "JOBQUEUES", "jobqueue_cluster"]

log = logging.getLogger(__name__)

JOBQUEUES = {"slurm": "SLURMCluster", "pbs": "PBSCluster", "sge": "SGECluster"}
IN_FLIGHT_PER_WORKER = 2  # one running, one waiting: no worker idles while the client writes a row


class Executor(Protocol):
    workers: int
    description: str
    shares_files: bool  # the runs see this machine's folders (the sweep's runs/ folder is theirs to write)

    def map_unordered(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> Iterator[tuple[Any, Any]]:
        """Yield (item, result or the exception it raised) in completion order. ``items`` is read lazily,
        ``IN_FLIGHT_PER_WORKER`` per worker at most (so that each run is claimed about when it starts, and a
        worker that finishes finds the next one waiting)."""
        ...

    def close(self) -> None: ...


class LocalExecutor:
    """``workers`` runs at a time on this machine (default: its cores). Starting one loads the warm
    server the runs fork from (see ``launch``)."""

    def __init__(self, workers: int | None = None) -> None:
        self.workers = max(1, workers or os.cpu_count() or 1)
        self.description = f"local pool, {self.workers} worker(s)"
        self.shares_files = True
        self._pool = ThreadPoolExecutor(self.workers)
        start_warm_server()

    def map_unordered(self, fn, items):
        it = iter(items)
        pending: dict = {}

        def fill() -> None:
            while len(pending) < IN_FLIGHT_PER_WORKER * self.workers:
                item = next(it, _END)
                if item is _END:
                    return
                pending[self._pool.submit(fn, item)] = item

        fill()
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                item = pending.pop(fut)
                try:
                    result = fut.result()
                except Exception as exc:  # noqa: BLE001 - a failing run becomes a failed row
                    result = exc
                yield item, result
            fill()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor:
    """A Dask distributed cluster: an existing scheduler (``address``) or a local cluster of
    ``local_workers`` processes. Needs the ``dask`` extra, imported only here. Starting one loads every
    worker's warm server."""

    def __init__(self, address: str | None = None, local_workers: int | None = None, cluster=None,
                 wait_workers: int = 0) -> None:
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise AdrrtError("Dask is not installed: pip install 'adrrt-sumo[dask]'") from None
        self._cluster = None
        self.shares_files = False
        if cluster is not None:  # a dask-jobqueue cluster: its workers are batch jobs on other machines
            self._cluster = cluster
            self._client = Client(cluster)
            self.description = f"{type(cluster).__name__} (dask-jobqueue)"
            if wait_workers:
                log.info("waiting for %d worker job(s) to start", wait_workers)
                self._client.wait_for_workers(wait_workers)
        elif address:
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
            try:
                import bokeh  # noqa: F401 - the dashboard needs it
                dashboard = ":0"
            except ImportError:
                dashboard = None
            with dask.config.set(quiet):
                self._cluster = LocalCluster(n_workers=local_workers or 1, threads_per_worker=1, processes=True,
                                             dashboard_address=dashboard, silence_logs=40)
            self._client = Client(self._cluster)
            self.shares_files = True  # its workers are processes of this machine
            self.description = f"local Dask cluster, {local_workers or 1} worker(s)"
        self.workers = sum(w.get("nthreads", 1) for w in self._client.scheduler_info()["workers"].values()) or 1
        link = getattr(self._client, "dashboard_link", None) if self._client.scheduler_info().get(
            "services", {}).get("dashboard") else None
        self.dashboard = link
        self.description += f"; dashboard {link}" if link else "; no dashboard (pip install bokeh)"
        self._client.run(start_warm_server)  # every worker loads its warm server now, side by side

    def map_unordered(self, fn, items):
        from distributed import as_completed as dask_completed

        it = iter(items)
        index: dict = {}
        counter = [0]

        def submit():
            item = next(it, _END)
            if item is _END:
                return None
            counter[0] += 1
            fut = self._client.submit(fn, item, pure=False, key=f"run-{counter[0]}-{id(item)}")
            index[fut.key] = item
            return fut

        first = [f for f in (submit() for _ in range(IN_FLIGHT_PER_WORKER * max(self.workers, 1))) if f is not None]
        if not first:
            return
        queue = dask_completed(first)
        for fut in queue:
            item = index.pop(fut.key)
            try:
                result = fut.result()
            except Exception as exc:  # noqa: BLE001 - KilledWorker and friends become failed rows
                result = exc
            fut.release()
            yield item, result
            nxt = submit()
            if nxt is not None:
                queue.add(nxt)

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


_END = object()


def jobqueue_cluster(kind: str, config_file: str | os.PathLike[str] | None):
    """A dask-jobqueue cluster object (``SLURMCluster``, ``PBSCluster``, ``SGECluster``) from a TOML file
    of its constructor's arguments (``cores``, ``memory``, ``queue``, ``account``, ``walltime``,
    ``job_extra_directives``, ...) plus ``jobs`` (how many batch jobs to start, default 1). Building it
    submits nothing; returns (cluster, jobs)."""
    if kind not in JOBQUEUES:
        raise AdrrtError(f"--jobqueue {kind!r}: choose from {', '.join(JOBQUEUES)}")
    config: dict[str, Any] = {}
    if config_file is not None:
        try:
            config = tomllib.loads(Path(config_file).read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise AdrrtError(f"--jobqueue-config {config_file}: no such file") from None
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
            raise AdrrtError(f"--jobqueue-config {config_file} is not valid TOML: {exc}") from None
    jobs = config.pop("jobs", 1)
    if not isinstance(jobs, int) or isinstance(jobs, bool) or jobs < 1:
        raise AdrrtError(f"--jobqueue-config {config_file}: jobs must be a whole number >= 1, got {jobs!r}")
    config.setdefault("cores", 1)
    config.setdefault("memory", "4GB")
    config.setdefault("processes", config["cores"])
    try:
        import dask_jobqueue
    except ImportError:
        raise AdrrtError("--jobqueue needs dask-jobqueue: pip install 'adrrt-sumo[dask]'") from None
    try:
        cluster = getattr(dask_jobqueue, JOBQUEUES[kind])(**config)
    except (TypeError, ValueError) as exc:
        raise AdrrtError(f"--jobqueue-config {config_file}: {str(exc).splitlines()[0][:200]}") from None
    return cluster, jobs


def make_executor(workers: int | None = None, scheduler: str | None = None, dask_local: int | None = None,
                  jobqueue: str | None = None, jobqueue_config: str | None = None) -> Executor:
    if jobqueue is not None:
        cluster, jobs = jobqueue_cluster(jobqueue, jobqueue_config)
        cluster.scale(jobs=jobs)
        return DaskExecutor(cluster=cluster, wait_workers=1)
    if scheduler is not None or dask_local is not None:
        return DaskExecutor(scheduler, dask_local)
    return LocalExecutor(workers)
