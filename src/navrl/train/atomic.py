"""Atomic file writes: a temporary file in the same folder, flushed and fsynced, then ``os.replace``.

A reader (or a resume after ``kill -9``) sees the old file or the new one, never
half of one; a failed write (disk full, unwritable folder) leaves the old file
as it was and raises :class:`RunDirError` saying so.
"""

from __future__ import annotations

import errno
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import BinaryIO

TMP_SUFFIX = ".tmp"


class RunDirError(OSError):
    """A run directory that cannot be written (full disk, no permission, a file in the way)."""


def atomic_write(path: str | Path, write: Callable[[BinaryIO], None]) -> Path:
    """Writes ``path`` through ``write(file)`` atomically.

    Raises:
        RunDirError: the folder cannot be created or written; ``path`` is unchanged.
    """
    path = Path(path)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=TMP_SUFFIX, dir=path.parent)
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp's 0600 would hide the run from other users
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as err:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise RunDirError(err.errno, _explain(path, err)) from err
    except BaseException:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _umask() -> int:
    mask = os.umask(0o022)  # the only way to read it is to set it
    os.umask(mask)
    return mask


def atomic_write_text(path: str | Path, text: str) -> Path:
    """:func:`atomic_write` of a UTF-8 text."""
    return atomic_write(path, lambda f: f.write(text.encode()))


def remove_stale_temporaries(folder: str | Path) -> list[Path]:
    """Deletes temporaries left by writes that a crash interrupted (never taken for the real file)."""
    folder = Path(folder)
    stale = sorted(folder.glob(f".*{TMP_SUFFIX}")) if folder.is_dir() else []
    for p in stale:
        p.unlink(missing_ok=True)
    return stale


def _explain(path: Path, err: OSError) -> str:
    reason = {errno.ENOSPC: "the disk is full", errno.EDQUOT: "the disk quota is exceeded",
              errno.EFBIG: "the file is larger than this process may write",
              errno.EACCES: "permission denied", errno.EPERM: "permission denied",
              errno.EROFS: "the file system is read-only",
              errno.ENOTDIR: "a file is in the way of a folder"}.get(err.errno, err.strerror or str(err))
    kept = "the previous version is unchanged" if path.exists() else "nothing was written"
    return (f"could not write {path}: {reason} ({err.__class__.__name__}: {err}); {kept}. "
            f"Free space or fix the permissions and run the same command again, or choose another "
            f"run directory (hydra.run.dir=...)")
