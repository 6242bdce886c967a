"""Stored files: atomic writes, and the one error type for stored data that is broken.

``atomic_write`` writes a temp file in the same folder, then renames it, so a crash (or a full
disk) never leaves half a file: readers see the old file or the new one.

:class:`DataFileError` is what every reader of stored data (room caches, episode files) raises
for a file that is missing, truncated, damaged, of another format version or not what it claims
to be: it names the file, what is wrong and the command that rebuilds it. It subclasses
``ValueError``, which ``acrg-bench``'s ``main`` prints as ``acrg-bench <cmd>: error: ...``.
"""

from __future__ import annotations

import errno
import os
import tempfile
from pathlib import Path


class DataFileError(ValueError):
    """Stored data that is missing, truncated, damaged or of another version.

    Attributes:
        path: the file.
        problem: what is wrong with it.
        remedy: how to fix it (usually the command that rebuilds it); may be empty.
    """

    def __init__(self, path: str | os.PathLike, problem: str, remedy: str = ""):
        self.path, self.problem, self.remedy = Path(path), problem, remedy
        super().__init__(f"{path}: {problem}" + (f"; {remedy}" if remedy else ""))

    def __reduce__(self):  # picklable across worker processes
        return type(self), (self.path, self.problem, self.remedy)


class DiskFullError(DataFileError):
    """A write that ran out of disk space; the previous version of the file, if any, is kept."""


def is_disk_full(err: BaseException) -> bool:
    """Whether ``err`` is an out-of-space error (``ENOSPC``/``EDQUOT``, also as HDF5 reports it)."""
    return isinstance(err, OSError) and (err.errno in (errno.ENOSPC, errno.EDQUOT)
                                         or "No space left on device" in str(err))


def disk_full(path: Path, err: OSError, kept: str) -> DiskFullError:
    """The :class:`DiskFullError` for ``path``; ``kept`` says what was left in place."""
    e = DiskFullError(path, f"the disk is full ({err}); {kept}", f"free space on {path.parent} and rerun")
    e.__cause__ = err
    return e


def file_mode(path: Path) -> int:
    """The permission bits for a new version of ``path``: the old file's, else 0666 less the umask."""
    try:
        return path.stat().st_mode & 0o7777
    except FileNotFoundError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


def atomic_write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` atomically (readers see the old file or the new one, never a mix).

    A full disk raises :class:`DiskFullError` naming the file; the old file is left as it was.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        os.fchmod(fd, file_mode(path))  # mkstemp makes 0600: the file gets the mode a plain open() would give
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())  # the data is on disk before the rename makes it the file
        os.replace(tmp, path)
    except BaseException as err:
        Path(tmp).unlink(missing_ok=True)
        if is_disk_full(err):
            kept = "the previous file is unchanged" if path.exists() else "nothing was written"
            raise disk_full(path, err, kept) from err
        raise
