"""Camera model, frame rendering and the choice of rendering backend (TinyRenderer or EGL).

Headings follow AI2-THOR: rotation 0 looks along world +y, 90 along +x (clockwise seen from
above); horizon 30 looks 30 degrees down.

Backends. ``tiny`` is PyBullet's CPU rasterizer (``ER_TINY_RENDERER``). ``egl`` is PyBullet's
``eglRenderer`` plugin (OpenGL through EGL: a GPU where the driver offers one, Mesa's llvmpipe in
software otherwise). Two PyBullet facts shape the API:

* the plugin is loaded per physics client and only sees bodies created *after* it loads, so a
  client's backend is chosen before its room is loaded (:class:`Renderer` refuses otherwise);
* once loaded, the plugin serves every ``getCameraImage`` of that client, whatever ``renderer``
  flag is passed, and unloading it leaves the client's existing bodies invisible to TinyRenderer;
* the plugin keeps process-wide state: with two live EGL clients, unloading one can make the
  other's next frame segfault, so :func:`load_egl` allows one live EGL client per process (the
  registry of :mod:`acrg_bullet.sim.client`);
* the plugin prints with C stdio, below Python's streams: on loading (the GL strings, which
  :func:`capture_output` reads), on every frame and on unloading (which :func:`silence_stdout` and
  :func:`capture_output` keep off the user's terminal, without touching anything of the user's).

``auto`` picks EGL only where it loads, renders a probe scene correctly and is either on a GPU or
faster than TinyRenderer; the decision is made once per process (per frame size) and logged.
The environment variable ``ACRG_RENDERER`` (auto | egl | tiny) forces a backend.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import importlib.util
import logging
import math
import os
import re
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
import pybullet as p

from acrg_bullet.config import CAMERA_HEIGHT, FOV_DEG
from acrg_bullet.sim.client import connect, egl_clients, egl_lock, holds_egl, register_egl, unregister_egl
from acrg_bullet.sim.culling import FrustumCuller

log = logging.getLogger(__name__)

NEAR, FAR = 0.05, 30.0
# metres; its x and y differ so that no heading (multiple of 45 degrees) sees it as zero
EYE_NUDGE = (1.3e-4, 0.7e-4, 0.0)
BACKENDS: tuple[str, ...] = ("auto", "egl", "tiny")
RENDERER_ENV = "ACRG_RENDERER"
PROBE_SIZE = 128
# Probe acceptance: EGL and TinyRenderer rasterize edges slightly differently (measured on the
# committed rooms at 128 px: masks agree on 92-99 % of pixels, median depth gap ~8 mm).
PROBE_MIN_MASK_AGREEMENT = 0.9
PROBE_MAX_MEDIAN_DEPTH_GAP = 0.05  # metres, on pixels where both masks agree
EGL_SPEED_MARGIN = 0.5  # software EGL must be twice as fast as TinyRenderer: timing noise must never flip
# the backend, since caches (and so visibility and episodes) depend on the renderer
SOFTWARE_GL = re.compile(r"llvmpipe|softpipe|swrast|swiftshader|lavapipe|software", re.IGNORECASE)
_SEG_UID_BITS = (1 << 24) - 1  # seg = uid + (link + 1) << 24 with ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX
_LIGHT = dict(lightDirection=[0.4, -0.6, 1.0], lightAmbientCoeff=0.6, lightDiffuseCoeff=0.5,
              lightSpecularCoeff=0.05, shadow=0)

T = TypeVar("T")


class RendererError(RuntimeError):
    """A rendering backend that was asked for cannot be used here."""


class EglBusyError(RendererError):
    """Another live client of this process holds the EGL plugin (one at a time is safe)."""


class BadFrameError(RuntimeError):
    """A rendered frame shows a known PyBullet failure (empty mask, far-plane depth, unknown ids)."""


@dataclass(frozen=True)
class Frame:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metres along the optical axis
    seg: np.ndarray  # (H, W) int32 PyBullet body unique ids, -1 for background


# --- camera model -------------------------------------------------------------------------------

def heading(rotation_deg: float) -> tuple[float, float]:
    """Unit vector (x, y) of a THOR rotation."""
    a = math.radians(rotation_deg)
    return math.sin(a), math.cos(a)


def view_matrix(x: float, y: float, rotation_deg: float, horizon_deg: float,
                height: float = CAMERA_HEIGHT) -> list[float]:
    """PyBullet view matrix of a camera at ``(x, y, height)`` with a THOR rotation and horizon.

    The eye sits :data:`EYE_NUDGE` off the lattice point: from lattice-aligned cameras room geometry
    puts vertices exactly on the camera plane (w = 0), where TinyRenderer writes NaN depth and
    black pixels (0.2-0.8 % of a room's states); a tenth of a millimetre removes all of them.
    """
    hx, hy = heading(rotation_deg)
    h = math.radians(horizon_deg)
    fwd = (hx * math.cos(h), hy * math.cos(h), -math.sin(h))
    up = (hx * math.sin(h), hy * math.sin(h), math.cos(h))
    eye = (x + EYE_NUDGE[0], y + EYE_NUDGE[1], height + EYE_NUDGE[2])
    return p.computeViewMatrix(eye, [eye[i] + fwd[i] for i in range(3)], up)


def projection_matrix(fov_deg: float = FOV_DEG) -> list[float]:
    return p.computeProjectionMatrixFOV(fov=fov_deg, aspect=1.0, nearVal=NEAR, farVal=FAR)


def linear_depth(buffer: np.ndarray, near: float = NEAR, far: float = FAR) -> np.ndarray:
    """Metric depth from PyBullet's non-linear depth buffer in [0, 1].

    Computed in float64: in float32 the denominator cancels badly near the far plane.
    """
    b = np.array(buffer, dtype=np.float64)  # a copy, worked on in place: the same operations, fewer passes
    b *= far - near
    np.subtract(far, b, out=b)
    np.divide(far * near, b, out=b)
    return b.astype(np.float32)


def _camera_image(client: int, view: list[float], size: int, renderer: int, fov_deg: float) -> Frame:
    def shoot() -> tuple:
        return p.getCameraImage(size, size, viewMatrix=view, projectionMatrix=projection_matrix(fov_deg),
                                renderer=renderer, flags=0, physicsClientId=client, **_LIGHT)

    _, _, rgba, depth, seg = silence_stdout(shoot) if holds_egl(client) else shoot()
    rgba = np.asarray(rgba, dtype=np.uint8).reshape(size, size, 4)
    depth = linear_depth(np.asarray(depth, dtype=np.float32).reshape(size, size))
    seg = np.asarray(seg, dtype=np.int32).reshape(size, size)
    # flags=0 already gives plain uids (checked in one pass); the mask keeps that true should link
    # bits ever be asked for
    if seg.size and (seg.min() < -1 or seg.max() > _SEG_UID_BITS):
        seg = np.where(seg < 0, -1, seg & _SEG_UID_BITS).astype(np.int32)
    return Frame(rgba[..., :3].copy(), depth, seg)


def render(client: int, view: list[float], size: int, renderer: int = p.ER_TINY_RENDERER,
           fov_deg: float = FOV_DEG) -> Frame:
    """Render one square frame from ``view``.

    On a client with the EGL plugin loaded the plugin renders whatever ``renderer`` says.
    """
    return _camera_image(client, view, size, renderer, fov_deg)


# --- frame validity -----------------------------------------------------------------------------

def check_frame(frame: Frame, expected_uids: Iterable[int], expect_content: bool = True,
                max_inconsistent: float = 0.01) -> None:
    """Raise :class:`BadFrameError` on the known ways a PyBullet frame comes out wrong.

    Args:
        frame: the frame to check.
        expected_uids: body uids loaded in the client; any other id in the mask is an error.
        expect_content: bodies are in front of the camera (always true inside a closed room), so an
            all-background mask or an all-far depth buffer is a failure, not an empty view.
        max_inconsistent: largest fraction of pixels whose mask and depth disagree (a body pixel at
            the far plane, or a background pixel nearer than it).
    """
    expected = {int(u) for u in expected_uids}
    seg, depth = frame.seg, frame.depth
    if seg.shape != depth.shape or frame.rgb.shape != seg.shape + (3,):
        raise BadFrameError(f"frame shapes disagree: rgb {frame.rgb.shape}, depth {depth.shape}, seg {seg.shape}")
    finite = np.isfinite(depth)
    if not finite.all():
        raise BadFrameError(f"depth is NaN or infinite on {int((~finite).sum())} of {depth.size} pixels "
                            "(TinyRenderer does this where a vertex lies on the camera plane)")
    if depth.min() < NEAR * 0.5:
        raise BadFrameError(f"depth {depth.min():.4f} m is nearer than the near plane ({NEAR} m)")
    ids = _present_ids(seg)
    unknown = sorted(int(u) for u in ids if u != -1 and u not in expected)
    if unknown:
        raise BadFrameError(f"segmentation ids {unknown[:10]} match no loaded body "
                            f"(expected ids among {sorted(expected)[:10]}...)")
    background = seg == -1
    at_far = depth >= FAR * 0.999
    if expect_content and background.all():
        raise BadFrameError("segmentation mask is all background though bodies are in front of the camera "
                            "(EGL plugin loaded after the bodies, or a renderer that lost the scene?)")
    if expect_content and at_far.all():
        raise BadFrameError(f"depth buffer is all at the far plane ({FAR} m) though bodies are in front of "
                            "the camera")
    bad = float((background != at_far).mean())
    if bad > max_inconsistent:
        raise BadFrameError(f"mask and depth disagree on {bad:.1%} of pixels (expected <= {max_inconsistent:.1%})")


def _present_ids(seg: np.ndarray) -> np.ndarray:
    """The distinct values of a mask, sorted: a count per value where they are small uids (a sort otherwise)."""
    if seg.size and seg.min() >= -1 and seg.max() < 1 << 16:
        return np.flatnonzero(np.bincount(seg.ravel() + 1)) - 1
    return np.unique(seg)


# --- the EGL plugin -----------------------------------------------------------------------------

_REDIRECT_LOCK = threading.RLock()  # descriptors are process-wide: one redirection at a time


def _flush_python_streams() -> None:
    """Flush ``sys.stdout`` and ``sys.stderr``, whatever they are now (None under pythonw, a
    notebook's stream, pytest's capture): what Python buffered belongs where it was headed."""
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(AttributeError, OSError, ValueError):  # None, no flush, or closed
            stream.flush()


@functools.cache
def _c_stdio_flush() -> Callable[[], object]:
    """``fflush(NULL)`` of the C library, or a no-op where there is none to load (Windows)."""
    try:
        return functools.partial(ctypes.CDLL(None).fflush, None)
    except (AttributeError, OSError, TypeError):
        return lambda: 0


@contextlib.contextmanager
def _redirected(fds: tuple[int, ...], target: int) -> Iterator[None]:
    """Point the descriptors ``fds`` at ``target`` meanwhile, then back, whatever happens.

    Private on purpose: only our own C calls run inside (:func:`capture_output`,
    :func:`silence_stdout`), never user code. The lock serialises redirections: two threads
    redirecting at once would restore each other's saved descriptors and could leave fd 1 on a
    closed temporary file for good.
    """
    with _REDIRECT_LOCK:
        _flush_python_streams()  # the user's pending output goes out before the switch, not into it
        _c_stdio_flush()()
        saved: list[tuple[int, int, bool]] = []
        try:
            for fd in fds:
                try:
                    keep = os.dup(fd)
                except OSError:  # a closed descriptor: nothing to protect, and nothing to write to
                    continue
                saved.append((fd, keep, os.get_inheritable(fd)))
                os.dup2(target, fd)
            yield
        finally:
            _c_stdio_flush()()  # C stdio buffers a redirected stream: empty it into the target first
            for fd, keep, inheritable in reversed(saved):
                os.dup2(keep, fd, inheritable)
                os.close(keep)
            _flush_python_streams()


def capture_output(call: Callable[[], T], fds: tuple[int, ...] = (1, 2)) -> tuple[T, str]:
    """Run ``call`` (a C call: the plugin's load or unload) with ``fds`` sent to a temporary file.

    Returns ``call``'s result and the text written to ``fds`` meanwhile. Only ``call`` runs
    redirected; Python's streams are flushed before and after, so what the user printed never ends
    up here. Descriptors are process-wide, though: what another thread writes to them during the
    call is captured too.
    """
    with tempfile.TemporaryFile() as tmp:
        with _redirected(fds, tmp.fileno()):
            result = call()
        tmp.seek(0)
        return result, tmp.read().decode(errors="replace")


def silence_stdout(call: Callable[[], T]) -> T:
    """Run ``call`` with fd 1 sent to /dev/null: the EGL plugin prints a line on every frame.

    A few system calls per frame (a temporary file would cost a quarter of a 64 px EGL frame); what
    another thread writes to fd 1 during the call is lost with the plugin's line.
    """
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        with _redirected((1,), devnull):
            return call()
    finally:
        os.close(devnull)


def egl_plugin_path() -> str | None:
    """File of PyBullet's ``eglRenderer`` plugin, or None when this build has none."""
    spec = importlib.util.find_spec("eglRenderer")  # what pkgutil.get_loader did; that goes in 3.14
    return spec.origin if spec is not None else None


@dataclass(frozen=True)
class GlInfo:
    vendor: str = ""
    renderer: str = ""
    version: str = ""
    devices: int | None = None  # EGL devices the plugin enumerated

    @property
    def software(self) -> bool:
        """True for a software rasterizer (Mesa llvmpipe and kin) or when nothing was reported."""
        return not self.renderer or bool(SOFTWARE_GL.search(self.renderer))


def parse_gl_banner(text: str) -> GlInfo:
    """The ``GL_VENDOR`` / ``GL_RENDERER`` / ``GL_VERSION`` and device lines the plugin prints on loading."""
    found = {k: m.group(1).strip() for k in ("VENDOR", "RENDERER", "VERSION")
             if (m := re.search(rf"^GL_{k}=(.*)$", text, re.MULTILINE))}
    devices = re.search(r"EGL device choice: -?\d+ of (\d+)", text)
    return GlInfo(found.get("VENDOR", ""), found.get("RENDERER", ""), found.get("VERSION", ""),
                  int(devices.group(1)) if devices else None)


def load_egl(client: int, owner: object | None = None) -> tuple[int, GlInfo]:
    """Load the EGL plugin into ``client`` (which must hold no bodies yet); its id and GL strings.

    Args:
        client: PyBullet client id.
        owner: who may unregister the plugin again (:func:`acrg_bullet.sim.client.unregister_egl`);
            by default no one: the entry then lasts until the client disconnects.
    """
    path = egl_plugin_path()
    if path is None:
        raise RendererError("this pybullet build has no eglRenderer plugin (pkgutil.get_loader('eglRenderer') "
                            "is None); use ACRG_RENDERER=tiny")
    with egl_lock():  # the busy check and the registration are one step, whatever other threads do
        others = [c for c in egl_clients() if c != client]  # ``client`` itself: an id reused by p.connect
        if others:
            raise EglBusyError(f"client {others} already holds the EGL plugin in this process; two live EGL "
                               "clients can crash PyBullet (a segfault once the first is unloaded): close that "
                               "Renderer or disconnect its client first (and connect through "
                               "acrg_bullet.sim.world.connect, which knows a reused client id is free)")
        bodies = p.getNumBodies(physicsClientId=client)
        if bodies:
            raise RendererError(f"client {client} already holds {bodies} bodies; the EGL plugin only sees bodies "
                                "created after it loads, so attach the renderer before loading the room")
        plugin, text = capture_output(lambda: p.loadPlugin(path, "_eglRendererPlugin", physicsClientId=client))
        log.debug("eglRenderer plugin output:\n%s", text)
        if plugin < 0:
            raise RendererError(f"p.loadPlugin({path!r}, '_eglRendererPlugin') failed (returned {plugin}); "
                                f"plugin output: {text.strip()[-300:]!r}")
        register_egl(client, object() if owner is None else owner)
    return plugin, parse_gl_banner(text)


# --- a client's renderer ------------------------------------------------------------------------

class Renderer:
    """The rendering backend of one PyBullet client.

    Create it on a fresh client, before the room is loaded (the EGL plugin misses earlier bodies).

    Args:
        client: PyBullet client id.
        backend: ``"egl"`` or ``"tiny"`` (resolve ``"auto"`` first with :func:`resolve_backend`).
        cull: with TinyRenderer, skip the bodies wholly outside each frame's view
            (:class:`~acrg_bullet.sim.culling.FrustumCuller`): the same frames, faster. Recolour
            bodies by whole links only (PyBullet does not report per-visual colours back).
    """

    def __init__(self, client: int, backend: str = "tiny", cull: bool = True):
        if backend not in ("egl", "tiny"):
            raise ValueError(f"backend {backend!r}: expected 'egl' or 'tiny' (resolve 'auto' first)")
        self.client = client
        self.backend = backend
        self.plugin: int | None = None
        self.gl = GlInfo()
        # TinyRenderer only: it skips alpha-0 visuals before their vertex stage; EGL draws on a GPU
        # (or llvmpipe) where the bodies outside the view cost little, and its frames stay untouched
        self.culler = FrustumCuller(client) if cull and backend == "tiny" else None
        if backend == "egl":
            self.plugin, self.gl = load_egl(client, owner=self)

    @property
    def flag(self) -> int:
        return p.ER_BULLET_HARDWARE_OPENGL if self.backend == "egl" else p.ER_TINY_RENDERER

    def render(self, view: list[float], size: int, fov_deg: float = FOV_DEG,
               expected_uids: Iterable[int] | None = None) -> Frame:
        """Render one square frame; with ``expected_uids`` it is checked by :func:`check_frame`."""
        if self.culler is None:
            frame = _camera_image(self.client, view, size, self.flag, fov_deg)
        else:
            with self.culler.hidden(view, projection_matrix(fov_deg)):
                frame = _camera_image(self.client, view, size, self.flag, fov_deg)
        if expected_uids is not None:
            check_frame(frame, expected_uids)
        return frame

    def close(self) -> None:
        """Unload the plugin (the client's bodies then render with neither backend: reload them).

        Harmless when called twice, after the user disconnected the client, or once the client's id
        names another connection (whose plugin this renderer must not unload).
        """
        plugin, self.plugin = self.plugin, None
        if plugin is None:
            return
        with egl_lock():
            if unregister_egl(self.client, self):
                capture_output(lambda: p.unloadPlugin(plugin, physicsClientId=self.client))


def connect_rendering(backend: str | None = None, size: int = PROBE_SIZE) -> tuple[int, Renderer]:
    """A headless client with gravity and its renderer attached, ready for ``load_room``."""
    choice = resolve_backend(backend, size)
    client = connect()
    try:
        return client, Renderer(client, choice.backend)
    except Exception:
        p.disconnect(client)
        raise


# --- the probe and the auto choice --------------------------------------------------------------

def _probe_scene(client: int) -> list[int]:
    """A closed 4 x 4 m room with a dozen coloured solids: what a backend must render right."""
    def body(shape: int, pos, rgba, **kw) -> int:
        col = p.createCollisionShape(shape, physicsClientId=client, **kw)
        if "height" in kw:  # the visual call names a cylinder's height "length"
            kw = {"radius": kw["radius"], "length": kw["height"]}
        vis = p.createVisualShape(shape, rgbaColor=rgba, physicsClientId=client, **kw)
        return p.createMultiBody(0, col, vis, pos, physicsClientId=client)

    grey = [0.8, 0.8, 0.78, 1]
    uids = [body(p.GEOM_BOX, [2, 2, -0.05], [0.6, 0.5, 0.4, 1], halfExtents=[2.1, 2.1, 0.05]),
            body(p.GEOM_BOX, [2, 2, 2.55], grey, halfExtents=[2.1, 2.1, 0.05])]
    for pos, half in (([2, -0.05, 1.25], [2.1, 0.05, 1.25]), ([2, 4.05, 1.25], [2.1, 0.05, 1.25]),
                      ([-0.05, 2, 1.25], [0.05, 2.1, 1.25]), ([4.05, 2, 1.25], [0.05, 2.1, 1.25])):
        uids.append(body(p.GEOM_BOX, pos, grey, halfExtents=half))
    for k in range(12):
        a = 2 * math.pi * k / 12
        pos = [2 + 1.3 * math.cos(a), 2 + 1.3 * math.sin(a), 0.3 + 0.1 * (k % 3)]
        rgba = [0.2 + 0.6 * ((k * 37) % 11) / 10, 0.2 + 0.6 * ((k * 53) % 7) / 6, 0.3 + 0.5 * (k % 4) / 3, 1]
        if k % 3 == 0:
            uids.append(body(p.GEOM_BOX, pos, rgba, halfExtents=[0.2, 0.15, 0.3]))
        elif k % 3 == 1:
            uids.append(body(p.GEOM_SPHERE, pos, rgba, radius=0.22))
        else:
            uids.append(body(p.GEOM_CYLINDER, pos, rgba, radius=0.15, height=0.6))
    return uids


_PROBE_VIEWS = ((1.0, 1.0, 45, 0), (3.0, 2.0, 270, 30), (2.0, 3.0, 180, 0), (2.0, 2.0, 90, 30))


@dataclass(frozen=True)
class Probe:
    """What rendering the probe scene with both backends showed."""

    size: int
    egl_loads: bool
    gl: GlInfo
    egl_ok: bool  # frames valid and agreeing with TinyRenderer's
    problem: str  # why EGL is unusable ("" when it is usable)
    mask_agreement: float  # worst frame's fraction of pixels whose uid agrees, nan without EGL
    depth_gap: float  # worst frame's median |depth difference| on agreeing pixels, metres
    tiny_ms: float
    egl_ms: float  # nan without EGL

    @property
    def egl_gpu(self) -> bool:
        return self.egl_loads and not self.gl.software


def _time_frames(client: int, flag: int, size: int, frames: int) -> tuple[list[Frame], float]:
    views = [view_matrix(*v) for v in _PROBE_VIEWS]
    out = [_camera_image(client, v, size, flag, FOV_DEG) for v in views]  # also warms up
    start = time.perf_counter()
    for k in range(frames):
        _camera_image(client, views[k % len(views)], size, flag, FOV_DEG)
    return out, (time.perf_counter() - start) * 1000 / frames


def compare_frames(a: Frame, b: Frame) -> tuple[float, float]:
    """Fraction of pixels whose uid agrees, and the median |depth gap| (m) on those pixels."""
    same = a.seg == b.seg
    gap = float(np.median(np.abs(a.depth - b.depth)[same])) if same.any() else math.inf
    return float(same.mean()), gap


def probe_egl(size: int = PROBE_SIZE, frames: int = 12,
              scene: Callable[[int], list[int]] = _probe_scene) -> Probe:
    """Render ``scene`` with both backends in two scratch clients; check EGL against TinyRenderer.

    Args:
        size: frame size in pixels (the speed comparison depends on it).
        frames: frames timed per backend.
        scene: builds the scene in a client and returns its body uids.
    """
    tiny_client = connect()
    egl_client = connect()
    try:
        uids = scene(tiny_client)
        tiny_frames, tiny_ms = _time_frames(tiny_client, p.ER_TINY_RENDERER, size, frames)
        nan = float("nan")
        try:
            _, gl = load_egl(egl_client)
        except EglBusyError:
            raise  # in use, not incapable: not a result to cache
        except RendererError as e:
            return Probe(size, False, GlInfo(), False, str(e), nan, nan, tiny_ms, nan)
        scene(egl_client)
        egl_frames, egl_ms = _time_frames(egl_client, p.ER_BULLET_HARDWARE_OPENGL, size, frames)
        problem, agree, gap = "", 1.0, 0.0
        for k, (t, e) in enumerate(zip(tiny_frames, egl_frames)):
            try:
                check_frame(t, uids)
                check_frame(e, uids)
            except BadFrameError as err:
                problem = problem or f"probe view {k}: {err}"
            a, g = compare_frames(t, e)
            agree, gap = min(agree, a), max(gap, g)
        if not problem and agree < PROBE_MIN_MASK_AGREEMENT:
            problem = f"EGL and TinyRenderer masks agree on only {agree:.1%} of pixels " \
                      f"(expected >= {PROBE_MIN_MASK_AGREEMENT:.0%})"
        if not problem and gap > PROBE_MAX_MEDIAN_DEPTH_GAP:
            problem = f"EGL depth differs from TinyRenderer's by a median {gap:.3f} m " \
                      f"(expected <= {PROBE_MAX_MEDIAN_DEPTH_GAP} m)"
        return Probe(size, True, gl, not problem, problem, agree, gap, tiny_ms, egl_ms)
    finally:
        capture_output(lambda: p.disconnect(egl_client))  # the plugin says goodbye on stdout
        p.disconnect(tiny_client)


@functools.lru_cache(maxsize=None)
def cached_probe(size: int = PROBE_SIZE) -> Probe:
    """:func:`probe_egl` once per process and frame size."""
    return probe_egl(size)


@dataclass(frozen=True)
class Choice:
    backend: str  # "egl" or "tiny"
    reason: str


def decide(probe: Probe) -> Choice:
    """The ``auto`` rule: EGL only where it loads, renders right, and is on a GPU or faster."""
    if not probe.egl_loads:
        return Choice("tiny", f"EGL does not load ({probe.problem})")
    where = "a GPU" if probe.egl_gpu else "software"
    gl = f"{probe.gl.renderer or 'unknown GL renderer'} ({where})"
    speed = f"{probe.egl_ms:.1f} vs {probe.tiny_ms:.1f} ms per {probe.size} px frame"
    if not probe.egl_ok:
        return Choice("tiny", f"EGL loads on {gl} but fails the probe: {probe.problem}")
    if probe.egl_gpu:
        return Choice("egl", f"EGL runs on {gl} and passes the probe; {speed}")
    if probe.egl_ms < EGL_SPEED_MARGIN * probe.tiny_ms:
        return Choice("egl", f"EGL on {gl} passes the probe and is faster than TinyRenderer: {speed}")
    return Choice("tiny", f"EGL on {gl} passes the probe but is not faster than TinyRenderer: {speed}")


def requested_backend(backend: str | None = None) -> str:
    """``backend`` if given, else ``$ACRG_RENDERER``, else ``"auto"``; checked against :data:`BACKENDS`."""
    value = backend if backend is not None else os.environ.get(RENDERER_ENV, "auto")
    value = value.strip().lower()
    if value not in BACKENDS:
        source = "argument" if backend is not None else f"${RENDERER_ENV}"
        raise ValueError(f"renderer {value!r} (from {source}): expected one of {BACKENDS}")
    return value


@functools.lru_cache(maxsize=None)
def _auto_choice(size: int) -> Choice:
    choice = decide(cached_probe(size))
    log.info("renderer auto: chose %s: %s", choice.backend, choice.reason)
    return choice


def resolve_backend(backend: str | None = None, size: int = PROBE_SIZE) -> Choice:
    """The concrete backend for ``backend`` (argument, else ``$ACRG_RENDERER``, else auto).

    A forced ``egl`` that does not load or fails the probe raises :class:`RendererError`.
    """
    want = requested_backend(backend)
    if want == "tiny":
        return Choice("tiny", "forced")
    if want == "auto":
        return _auto_choice(size)
    probe = cached_probe(size)
    if not probe.egl_ok:
        raise RendererError(f"renderer 'egl' was forced but cannot be used: {probe.problem}")
    return Choice("egl", f"forced; {probe.gl.renderer or 'unknown GL renderer'}")
