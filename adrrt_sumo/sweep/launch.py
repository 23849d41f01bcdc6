"""One run, one process: how a sweep starts ``adrrt run`` for each run of its matrix.

libsumo allows one simulation per process, so every run gets a process that has never held one. The
process is forked from a warm server (multiprocessing's forkserver with this package, libsumo, pandas
and the compiled planner kernels already loaded), which saves each run the ~1.5 s a fresh interpreter
spends importing and loading kernels. The server itself never starts a simulation. Where forking is
not possible (a daemonic worker process, as in Dask's default workers, or a platform without fork),
the run starts a fresh interpreter instead; both paths run the same CLI entry point with the same
arguments (``adrrt_sumo.sim.command``) and write the run's console output to ``RUN_DIR/run.log``; while a run is in flight,
``RUN_DIR/run.pid`` holds its process id.
"""

from __future__ import annotations

import multiprocessing
import os
import subprocess
import sys
import threading
from dataclasses import dataclass
from pathlib import Path

from adrrt_sumo.lifeline import die_with

__all__ = ["RunProcess", "launch_run", "forking_available", "start_warm_server"]

_PRELOAD = "adrrt_sumo.sweep._warm"
_LOCK = threading.Lock()
_CTX: list = []


@dataclass(frozen=True)
class RunProcess:
    """How a run's process ended: ``exit_code`` (negative: killed by that signal; None: timed out and
    killed), the last line it wrote (the CLI's one-line error on bad input), and how it was started."""

    exit_code: int | None
    last_line: str
    how: str


def forking_available() -> bool:
    """Whether this process may fork run processes from a warm server."""
    if os.environ.get("ADRRT_FRESH_INTERPRETER", "0") not in ("", "0"):  # always start a fresh interpreter
        return False
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return False
    return not multiprocessing.current_process().daemon


def _context():
    with _LOCK:
        if not _CTX:
            ctx = multiprocessing.get_context("forkserver")
            ctx.set_forkserver_preload([_PRELOAD])
            _CTX.append(ctx)
        return _CTX[0]


def _noop() -> None:
    pass


def start_warm_server() -> bool:
    """Start this process's warm server now (it takes a second or two to load everything) rather than
    on the first run; False where runs start fresh interpreters instead."""
    if not forking_available():
        return False
    proc = _context().Process(target=_noop, daemon=False)
    proc.start()
    proc.join()
    return proc.exitcode == 0


def _child(argv: list[str], log_path: str, launcher: int) -> None:
    """In the forked process: console output to the log (file descriptors too, for SUMO's own
    messages), then ``adrrt run``, whose return value becomes the exit code. Dies with ``launcher``, the
    process that waits for it (not its parent: that is the warm server, which outlives a killed sweep
    while any run it forked is alive)."""
    die_with(launcher)
    fd = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    sys.stdout.flush()
    sys.stderr.flush()
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    from adrrt_sumo.sim.command import main

    Path(log_path).with_name("run.pid").write_text(f"{os.getpid()}\n")
    code = main(argv)
    sys.stdout.flush()
    sys.stderr.flush()
    sys.exit(code)


def _last_line(log_path: Path) -> str:
    try:
        lines = log_path.read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return lines[-1] if lines else ""


def launch_run(argv: list[str], run_dir: Path, timeout_s: float) -> RunProcess:
    """Run ``adrrt run <argv>`` in a process of its own, at most ``timeout_s`` seconds (then it is
    killed)."""
    run_dir.mkdir(parents=True, exist_ok=True)
    log = run_dir / "run.log"
    pid_file = run_dir / "run.pid"
    try:
        if forking_available():
            proc = _context().Process(target=_child, args=(list(argv), str(log), os.getpid()), daemon=False)
            proc.start()
            proc.join(timeout_s)
            if proc.exitcode is None:
                proc.kill()
                proc.join()
                return RunProcess(None, _last_line(log), "forked")
            return RunProcess(proc.exitcode, _last_line(log), "forked")
        with open(log, "wb") as out:
            child = subprocess.Popen([sys.executable, "-m", "adrrt_sumo.sim.command", *argv], stdout=out,
                                     stderr=subprocess.STDOUT, env={**os.environ, "ADRRT_DIE_WITH": str(os.getpid())})
            pid_file.write_text(f"{child.pid}\n")
            try:
                code = child.wait(timeout_s)
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()
                return RunProcess(None, _last_line(log), "fresh interpreter")
        return RunProcess(code, _last_line(log), "fresh interpreter")
    finally:
        pid_file.unlink(missing_ok=True)
