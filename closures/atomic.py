"""Atomic file output shared by closures, micro and macro.

Every result file of the project is written under a temporary name in its destination
folder and renamed into place only when complete, so a crash or an interrupt never leaves a
half-written file under the real name (``DESIGN.md`` §3).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_output(path: str | os.PathLike, fsync: bool = False) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; rename it to ``path`` if the block succeeds.

    The temporary file keeps ``path``'s suffix (some writers, e.g. matplotlib, pick the format
    from it). On any exception the temporary file is removed and ``path`` is left as it was.
    With ``fsync=True`` the data are flushed to disk before the rename (for point files that
    must survive a power cut or a killed batch job).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}",
                                dir=path.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        if fsync:
            with open(tmp, "rb+") as fh:
                os.fsync(fh.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
