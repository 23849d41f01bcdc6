"""A process that dies with another: a run must not outlive the sweep (or Dask worker) waiting for it."""

from __future__ import annotations

import os
import threading

__all__ = ["die_with"]


def die_with(pid: int) -> None:
    """Kill this process as soon as process ``pid`` (the one waiting for this run) is gone, so a run does
    not outlive its sweep or its Dask worker and go on writing a run folder that a resumed or retried
    sweep uses. A daemon thread waits on a pidfd (Linux), else polls every half second."""
    import select
    import signal
    import time

    def watch() -> None:
        try:
            fd = os.pidfd_open(pid)
        except (AttributeError, OSError):  # no pidfd here, or the process is already gone
            fd = None
        if fd is not None:
            select.select([fd], [], [])
        else:
            while True:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                except PermissionError:
                    pass
                time.sleep(0.5)
        os.kill(os.getpid(), signal.SIGKILL)

    threading.Thread(target=watch, daemon=True, name="die-with-launcher").start()
