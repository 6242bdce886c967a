"""An exclusive lock on a file that exists only while the lock is held.

Builds of one cache (or one feature store) take turns through an ``flock`` on ``<name>.lock``
beside it. Unlinking a lock file on release would race with a process already waiting on it: that
process would then hold a lock on a file nobody else can open. So :meth:`LockFile.acquire`
checks, once it holds the lock, that the path still names the file it locked, and starts over
on the new file when not. With that check a holder may unlink the file before it unlocks, and a
finished build leaves no ``.lock`` behind. A killed holder leaves its file; the kernel has
dropped the lock, and the next build of that name takes and removes it.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path


class LockFile:
    """An exclusive ``flock`` on ``path``, created when taken and removed when released.

    Every process that takes the lock must go through this class (the same check on the path).
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        self._fd: int | None = None

    @property
    def held(self) -> bool:
        return self._fd is not None

    def acquire(self, wait: bool = True) -> bool:
        """Take the lock: wait for it, or (``wait=False``) return False at once if another holds it."""
        if self.held:
            raise RuntimeError(f"{self.path}: this lock is already held")
        flags = fcntl.LOCK_EX if wait else fcntl.LOCK_EX | fcntl.LOCK_NB
        while True:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, flags)
            except BlockingIOError:
                os.close(fd)
                return False
            if self._names(fd):
                self._fd = fd
                return True
            os.close(fd)  # the holder before us removed this file: lock the one at the path now

    def release(self) -> None:
        """Remove the file (still holding the lock, so no one else is past the check), then unlock."""
        if self._fd is None:
            return
        fd, self._fd = self._fd, None
        try:
            if self._names(fd):
                self.path.unlink()
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)

    def _names(self, fd: int) -> bool:
        """Whether ``path`` is the file open at ``fd``."""
        try:
            st = self.path.stat()
        except FileNotFoundError:
            return False
        own = os.fstat(fd)
        return (st.st_dev, st.st_ino) == (own.st_dev, own.st_ino)

    def __enter__(self) -> LockFile:
        self.acquire()
        return self

    def __exit__(self, *exc) -> None:
        self.release()
