"""Plane geometry on room polygons (pure Python, no simulator): the one point-in-polygon test."""

from __future__ import annotations

from collections.abc import Sequence

Polygon = Sequence[tuple[float, float]]


def point_in_polygon(poly: Polygon, x: float, y: float) -> bool:
    """Whether ``(x, y)`` is inside the polygon (ray casting; points on an edge may go either way)."""
    inside = False
    for (x0, y0), (x1, y1) in zip(poly, list(poly[1:]) + [poly[0]]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


def inside_with_margin(poly: Polygon, x: float, y: float, margin: float) -> bool:
    """Inside the polygon and at least ``margin`` from every edge."""
    if not point_in_polygon(poly, x, y):
        return False
    for (x0, y0), (x1, y1) in zip(poly, list(poly[1:]) + [poly[0]]):  # distance to each edge
        qx = min(max(x, min(x0, x1)), max(x0, x1))
        qy = min(max(y, min(y0, y1)), max(y0, y1))
        if (x - qx) ** 2 + (y - qy) ** 2 < margin ** 2:
            return False
    return True
