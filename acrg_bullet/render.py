"""Camera model and frame rendering (TinyRenderer; EGL where it loads).

Headings follow AI2-THOR: rotation 0 looks along world +y, 90 along +x (clockwise seen from
above); horizon 30 looks 30 degrees down.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from acrg_bullet.config import CAMERA_HEIGHT, FOV_DEG

NEAR, FAR = 0.05, 30.0


@dataclass(frozen=True)
class Frame:
    rgb: np.ndarray  # (H, W, 3) uint8
    depth: np.ndarray  # (H, W) float32 metres along the optical axis
    seg: np.ndarray  # (H, W) int32 PyBullet body unique ids, -1 for background


def heading(rotation_deg: float) -> tuple[float, float]:
    """Unit vector (x, y) of a THOR rotation."""
    a = math.radians(rotation_deg)
    return math.sin(a), math.cos(a)


def view_matrix(x: float, y: float, rotation_deg: float, horizon_deg: float,
                height: float = CAMERA_HEIGHT) -> list[float]:
    hx, hy = heading(rotation_deg)
    h = math.radians(horizon_deg)
    fwd = (hx * math.cos(h), hy * math.cos(h), -math.sin(h))
    up = (hx * math.sin(h), hy * math.sin(h), math.cos(h))
    eye = (x, y, height)
    return p.computeViewMatrix(eye, [eye[i] + fwd[i] for i in range(3)], up)


def projection_matrix(fov_deg: float = FOV_DEG) -> list[float]:
    return p.computeProjectionMatrixFOV(fov=fov_deg, aspect=1.0, nearVal=NEAR, farVal=FAR)


def linear_depth(buffer: np.ndarray, near: float = NEAR, far: float = FAR) -> np.ndarray:
    """Metric depth from PyBullet's non-linear depth buffer in [0, 1]."""
    return (far * near / (far - (far - near) * buffer)).astype(np.float32)


def render(client: int, view: list[float], size: int, renderer: int = p.ER_TINY_RENDERER,
           fov_deg: float = FOV_DEG) -> Frame:
    """Render one square frame from ``view``."""
    _, _, rgba, depth, seg = p.getCameraImage(
        size, size, viewMatrix=view, projectionMatrix=projection_matrix(fov_deg),
        renderer=renderer, lightDirection=[0.4, -0.6, 1.0], lightAmbientCoeff=0.6,
        lightDiffuseCoeff=0.5, lightSpecularCoeff=0.05, shadow=0,
        flags=p.ER_NO_SEGMENTATION_MASK * 0, physicsClientId=client,
    )
    rgba = np.asarray(rgba, dtype=np.uint8).reshape(size, size, 4)
    depth = linear_depth(np.asarray(depth, dtype=np.float32).reshape(size, size))
    seg = np.asarray(seg, dtype=np.int32).reshape(size, size)
    seg = np.where(seg < 0, -1, seg & ((1 << 24) - 1))
    return Frame(rgba[..., :3].copy(), depth, seg)
