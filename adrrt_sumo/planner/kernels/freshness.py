"""numba's on-disk cache knows only each kernel's own file: a kernel that calls one in another file keeps
the callee's old machine code after that file changes (numba's documented limit; an editable install
updated by ``git pull`` meets it). ``clear_stale_caches`` keeps a digest of every kernel file's source
beside the cache and, when the sources changed, removes the kernels' cached code before any is loaded,
so that everything is compiled afresh from the current sources."""

from __future__ import annotations

import hashlib
from pathlib import Path

__all__ = ["clear_stale_caches", "sources_digest"]

HERE = Path(__file__).resolve().parent
STAMP = "adrrt-kernels.digest"


def sources_digest() -> str:
    """A digest of the source of every kernel file (this folder's ``*.py``)."""
    h = hashlib.sha256()
    for path in sorted(HERE.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def clear_stale_caches(folder: Path | None = None) -> bool:
    """Remove the kernels' cached code in ``folder`` (default: where numba keeps it) when the kernel
    sources differ from those it was compiled from; whether anything was removed. Quiet when the folder
    cannot be read or written (numba then compiles in memory as it would)."""
    if folder is None:
        from adrrt_sumo.planner.kernels import tree  # any kernel: numba says where the cache lives

        try:
            folder = Path(tree.extend_tree._cache._cache_file._cache_path)
        except AttributeError:  # another numba's internals: the cache beside the sources
            folder = HERE / "__pycache__"
    digest = sources_digest()
    stamp = folder / STAMP
    try:
        if stamp.is_file() and stamp.read_text().strip() == digest:
            return False
        modules = {p.stem for p in HERE.glob("*.py")}
        stale = [p for p in folder.glob("*.nb[ic]") if p.name.split(".")[0] in modules]
        for p in stale:
            p.unlink(missing_ok=True)
        folder.mkdir(parents=True, exist_ok=True)
        stamp.write_text(digest + "\n")
        return bool(stale)
    except OSError:
        return False
