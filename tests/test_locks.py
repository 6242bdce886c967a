"""LockFile: exclusive, taken in turn by waiting holders, and gone from the folder once released."""

from __future__ import annotations

import threading
import time

import pytest

from acrg_bullet.data.locks import LockFile


def test_the_file_exists_only_while_held(tmp_path):
    lock = LockFile(tmp_path / "room.h5.lock")
    with lock:
        assert lock.held and lock.path.exists()
    assert not lock.held and list(tmp_path.iterdir()) == []
    lock.release()  # a second release is a no-op


def test_a_file_left_by_a_killed_holder_is_taken_and_removed(tmp_path):
    (tmp_path / "x.lock").touch()  # the kernel dropped the lock; the file stayed
    with LockFile(tmp_path / "x.lock") as lock:
        assert lock.held
    assert list(tmp_path.iterdir()) == []


def test_a_held_lock_is_refused_without_waiting(tmp_path):
    first, second = LockFile(tmp_path / "a.lock"), LockFile(tmp_path / "a.lock")
    with first:
        assert second.acquire(wait=False) is False and not second.held
    assert second.acquire(wait=False) is True
    second.release()
    with first, pytest.raises(RuntimeError, match="already held"):
        first.acquire()


def test_a_waiter_on_a_removed_file_locks_the_new_one(tmp_path):
    """The race that makes removing lock files unsafe: B waits on the file A then removes."""
    a, b, c = (LockFile(tmp_path / "x.lock") for _ in range(3))
    a.acquire()
    t = threading.Thread(target=b.acquire)
    t.start()
    time.sleep(0.2)  # b has opened a's file and waits in flock
    a.release()  # removes the file b waits on
    t.join(10)
    assert b.held and b.path.exists()  # b started over on the file the path names now
    assert c.acquire(wait=False) is False  # so a newcomer, who opens that path, is excluded
    b.release()
    assert not (tmp_path / "x.lock").exists()


def test_holders_never_overlap(tmp_path):
    inside, overlaps = [0], []

    def work():
        for _ in range(20):
            with LockFile(tmp_path / "x.lock"):
                inside[0] += 1
                if inside[0] != 1:
                    overlaps.append(inside[0])
                time.sleep(0.001)
                inside[0] -= 1

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert overlaps == [] and list(tmp_path.iterdir()) == []
