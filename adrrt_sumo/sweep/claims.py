"""Claims on runs, so that two sweep processes on one results folder (two shards of a job array, or a
second ``adrrt sweep`` started by mistake) never run the same run at once.

A claim is a file ``claims/RUN_ID.claim`` created exclusively (``O_CREAT | O_EXCL``, atomic on local
and NFSv3+ filesystems) by the process that submits the run; it holds the claimer's host, pid and a
token, and the claimer touches it every ``HEARTBEAT_S`` while the run is in flight. A claim is stale,
and taken over, when its process is gone (same host) or its heartbeat stopped ``STALE_AFTER_S`` ago
(any host: a killed sweep, a lost machine).
"""

from __future__ import annotations

import json
import os
import socket
import threading
import time
import uuid
from pathlib import Path

__all__ = ["Claims", "HEARTBEAT_S", "STALE_AFTER_S"]

HEARTBEAT_S = 20.0
STALE_AFTER_S = 120.0


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class Claims:
    """The claims of one results folder, held by this process."""

    def __init__(self, folder: str | os.PathLike[str], *, stale_after_s: float = STALE_AFTER_S,
                 heartbeat_s: float = HEARTBEAT_S) -> None:
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self.stale_after_s = stale_after_s
        self._held: dict[str, str] = {}
        self._lock = threading.Lock()
        self._me = {"host": socket.gethostname(), "pid": os.getpid()}
        self._stop = threading.Event()
        self._beat = threading.Thread(target=self._heartbeat, args=(heartbeat_s,), daemon=True)
        self._beat.start()

    def _path(self, run_id: str) -> Path:
        return self.folder / f"{run_id}.claim"

    def take(self, run_id: str) -> bool:
        """Claim ``run_id``; False when another live process holds it."""
        path = self._path(run_id)
        for _ in range(2):
            token = uuid.uuid4().hex
            try:
                fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            except FileExistsError:
                if not self._take_over_if_stale(path):
                    return False
                continue
            with os.fdopen(fd, "w") as f:
                json.dump({**self._me, "token": token, "since": time.time()}, f)
            with self._lock:
                self._held[run_id] = token
            return True
        return False

    def _take_over_if_stale(self, path: Path) -> bool:
        try:
            text = path.read_text()
            age = time.time() - path.stat().st_mtime
        except FileNotFoundError:
            return True  # released meanwhile: try again
        try:
            holder = json.loads(text)
        except ValueError:
            holder = {}  # being written right now, or damaged: judge by its age alone
        gone = holder.get("host") == self._me["host"] and not _pid_alive(int(holder.get("pid", -1)))
        if not gone and age < self.stale_after_s:
            return False
        try:
            if path.read_text() == text:  # still the stale claim we judged, not a fresh one
                path.unlink()
        except FileNotFoundError:
            pass
        return True

    def release(self, run_id: str) -> None:
        """Drop this process's claim on ``run_id`` (after its row is written)."""
        with self._lock:
            token = self._held.pop(run_id, None)
        if token is None:
            return
        path = self._path(run_id)
        try:
            if json.loads(path.read_text()).get("token") == token:
                path.unlink()
        except (FileNotFoundError, ValueError):
            pass

    def held(self) -> list[str]:
        with self._lock:
            return sorted(self._held)

    def _heartbeat(self, every_s: float) -> None:
        while not self._stop.wait(every_s):
            for run_id in self.held():
                try:
                    os.utime(self._path(run_id))
                except FileNotFoundError:
                    pass

    def close(self) -> None:
        """Stop the heartbeat and release every claim still held."""
        self._stop.set()
        for run_id in self.held():
            self.release(run_id)
