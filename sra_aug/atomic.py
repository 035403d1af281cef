"""Atomic file output: write to a temporary file beside the target, then rename.

A failure half-way (bad input found late, Ctrl-C, a crash, a full disk) never leaves a
half-written output; an OS error (permission, read-only file system, a parent that is a file,
no space) is an InputError located at the output path, so every command reports it the same way.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from sra_aug.errors import os_input_error


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


# mkstemp creates its file private (0600); an output gets the mode a plain open() would give it
_FILE_MODE = 0o666 & ~_umask()


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (same-directory temp file + os.replace).

    The file keeps the mode of the file it replaces; a new file gets 0666 less the umask.
    Missing parent folders are created.
    """
    path = Path(path)
    try:
        _replace(path, data)
    except OSError as err:
        if err.filename is not None and Path(err.filename).name.startswith(f".{path.name}."):
            err.filename = None  # the temporary file: the output path says it
        raise os_input_error(err, path, "write") from None


def _replace(path: Path, data: bytes) -> None:
    parent = path.parent if str(path.parent) else Path(".")
    parent.mkdir(parents=True, exist_ok=True)
    try:
        mode = path.stat().st_mode & 0o7777
    except FileNotFoundError:
        mode = _FILE_MODE
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=parent)
    try:
        os.fchmod(fd, mode)
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def atomic_write_text(path: str | Path, text: str) -> None:
    """Write UTF-8 text atomically."""
    atomic_write_bytes(path, text.encode("utf-8"))
