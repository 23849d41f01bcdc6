"""Files: written whole or not at all (into a temporary file beside the target, then renamed over it:
a reader never sees half a file, a crash leaves the old one), and names from user text that stay
inside their folder."""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from pathlib import Path

from adrrt_sumo.errors import AdrrtError

__all__ = ["write_atomic", "write_text_atomic", "safe_name", "prepare_out_dir", "check_out_dir", "OutputError"]


class OutputError(AdrrtError):
    """An output folder that cannot be used (a file, under a file, not writable, or holding an earlier
    run's outputs)."""


def prepare_out_dir(path: str | os.PathLike[str], *, owned: tuple[str, ...] = (), force: bool = False,
                    flag: str = "--out") -> Path:
    """Make ``path`` a folder to write into, or raise ``OutputError`` naming it. When it already holds
    any of the ``owned`` output files (an earlier run's), refuse unless ``force``, which deletes them
    (and nothing else) first. With ``owned``, a folder that holds other files and none of those (someone's
    folder, not a run's) is refused unless ``force``, which writes beside them."""
    out = Path(path)
    for parent in (out, *out.parents):
        if parent.exists() and not parent.is_dir():
            raise OutputError(f"{flag} {out}: {parent} is a file, not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"{flag} {out}: cannot create it ({exc.strerror})") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise OutputError(f"{flag} {out} is not writable")
    stale = [name for name in owned if (out / name).exists()]
    if owned and not stale and not force:  # someone's folder, not a run's: nothing is written beside their files
        foreign = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
        if foreign:
            raise OutputError(f"{flag} {out} holds files that are not a run's outputs ({foreign[0]}"
                              f"{f' and {len(foreign) - 1} more' if len(foreign) > 1 else ''}); use an empty or new "
                              f"folder, or --force to write beside them")
    if stale and not force:
        raise OutputError(f"{flag} {out} already holds an earlier run's outputs ({stale[0]}); use another "
                          f"folder, or --force to replace them")
    for name in stale:
        (out / name).unlink()
    return out


def check_out_dir(path: str | os.PathLike[str], *, flag: str = "--out") -> Path:
    """Raise ``OutputError`` when ``prepare_out_dir`` would fail on ``path`` for its place (a file on the
    way, a folder that cannot be created or written), without creating anything."""
    out = Path(path)
    for parent in (out, *out.parents):
        if parent.exists() and not parent.is_dir():
            raise OutputError(f"{flag} {out}: {parent} is a file, not a folder")
    existing = next((p for p in (out, *out.parents) if p.exists()), Path("."))
    if not os.access(existing, os.W_OK | os.X_OK):
        raise OutputError(f"{flag} {out}: {existing} is not writable")
    return out


def safe_name(text: str, fallback: str = "unnamed") -> str:
    """A file name made from user text (a scenario's name, a vehicle id): letters, digits, ``.``,
    ``_`` and ``-`` kept, every other run of characters one ``_``; never empty, ``.`` or ``..``, never a
    path.

    >>> safe_name("../../x"), safe_name("/etc/passwd"), safe_name("grid three turns"), safe_name("..")
    ('x', 'etc_passwd', 'grid_three_turns', 'unnamed')
    """
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", str(text)).strip("._")
    return name[:120] or fallback


def write_atomic(path: str | os.PathLike[str], write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp_path)`` to fill a hidden temporary file next to ``path``, then rename it to
    ``path``; the temporary file is removed when ``write`` fails."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text_atomic(path: str | os.PathLike[str], text: str) -> Path:
    return write_atomic(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
