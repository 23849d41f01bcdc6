"""What several subcommands share: the picture formats a plot may be written in."""

from __future__ import annotations

from adrrt_sumo.errors import AdrrtError

__all__ = ["PLOT_FORMATS", "check_plot_path"]

PLOT_FORMATS = {".png", ".pdf", ".svg", ".jpg", ".jpeg"}


def check_plot_path(path: str | None) -> None:
    """Refuse a plot file that could not be written, before any work is done."""
    if path is None:
        return
    from pathlib import Path

    p = Path(path)
    if p.suffix.lower() not in PLOT_FORMATS:
        raise AdrrtError(f"--plot {path}: unknown picture format {p.suffix or '(none)'!r}; use one of "
                         f"{', '.join(sorted(PLOT_FORMATS))}")
    if not p.parent.is_dir():
        raise AdrrtError(f"--plot {path}: folder {p.parent} does not exist")
    if p.is_dir():
        raise AdrrtError(f"--plot {path} is a folder")
