"""PyBullet clients: the one way this package connects, and which clients hold the EGL plugin.

The registry lives here, beside :func:`connect`, because of one PyBullet fact: a disconnected
client's id goes to the next connection. An entry keyed by id can so outlive its connection (a
user's ``p.disconnect`` skips :meth:`acrg_bullet.sim.render.Renderer.close`) and be taken for the
next one. Hence:

* every read drops the ids that are no longer connected;
* :func:`connect` clears the id it hands out (a fresh connection holds no plugin);
* each entry names its owner (the renderer that loaded the plugin), so a stale renderer cannot
  unregister, or unload, the plugin of the connection that inherited its id.

One case is beyond reach: an id that the user's own ``p.connect`` reuses before the registry is
read again still reads as holding the plugin (PyBullet tells two connections of one id apart in no
way); :class:`acrg_bullet.sim.render.EglBusyError` then says how to free it.

Every function is thread-safe; :func:`egl_lock` makes a check and a registration one step.
"""

from __future__ import annotations

import threading

import pybullet as p

GRAVITY = (0.0, 0.0, -9.81)

_LOCK = threading.RLock()
_EGL_OWNERS: dict[int, object] = {}  # client id -> who loaded the EGL plugin into it
# clients whose visuals a frustum culler recoloured one by one (acrg_bullet.sim.culling): PyBullet
# misreports their colours since, so no other culler may read them there
_RECOLOURED: set[int] = set()


def connect() -> int:
    """A headless PyBullet client with gravity: every connection this package makes."""
    with _LOCK:
        client = p.connect(p.DIRECT)
        _EGL_OWNERS.pop(client, None)  # the id of a client the user disconnected: this connection is new
        _RECOLOURED.discard(client)
    p.setGravity(*GRAVITY, physicsClientId=client)
    return client


def egl_lock() -> threading.RLock:
    """The registry's lock (re-entrant): hold it to check the registry and register as one step."""
    return _LOCK


def _prune() -> None:
    for client in [c for c in _EGL_OWNERS if not p.isConnected(c)]:
        del _EGL_OWNERS[client]


def egl_clients() -> list[int]:
    """The connected clients that hold the EGL plugin, sorted."""
    with _LOCK:
        _prune()
        return sorted(_EGL_OWNERS)


def holds_egl(client: int) -> bool:
    """True when ``client`` is connected and has the EGL plugin loaded."""
    with _LOCK:
        _prune()
        return client in _EGL_OWNERS


def register_egl(client: int, owner: object) -> None:
    """Record that ``owner`` loaded the EGL plugin into ``client``."""
    with _LOCK:
        _EGL_OWNERS[client] = owner


def unregister_egl(client: int, owner: object) -> bool:
    """Forget ``client``'s entry if ``owner`` made it; False when the entry is gone or another's.

    False means there is nothing of ``owner``'s left to unload: the client was disconnected, or its
    id now names another connection.
    """
    with _LOCK:
        _prune()
        if client not in _EGL_OWNERS or _EGL_OWNERS[client] is not owner:
            return False
        del _EGL_OWNERS[client]
        return True


def mark_recoloured(client: int) -> None:
    """Record that a culler set colours of ``client``'s visuals one by one (see :func:`recoloured`)."""
    with _LOCK:
        _RECOLOURED.add(client)


def recoloured(client: int) -> bool:
    """True when a culler may have recoloured ``client``'s visuals: ``getVisualShapeData`` then reports
    a link's last colour for all its visuals. An id reused by a plain ``p.connect`` stays marked (safe:
    it only turns culling off there); :func:`connect` clears it."""
    with _LOCK:
        return client in _RECOLOURED
