"""The room specification: a plain data model (imports nothing of ours).

A spec is what the generator writes into ``scenes/<Room>.json`` and what every later stage
(simulator, caches, episodes) reads. Floats are rounded when written so that the JSON is
byte-stable. :func:`load_spec` validates every field and names the file and field on error.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable, Container
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from acrg_bullet.roomspec.geometry import point_in_polygon

SPEC_FORMAT = 1
ROUND_POS = 4  # 0.1 mm
ROUND_QUAT = 6
ROUND_GAIN = 4
SURFACES = ("floor", "wall", "ceiling")  # the keys of RoomSpec.materials
GAIN_RANGE = (0.6, 1.3)  # a sane light gain per colour channel (the generator draws within 0.77-1.19)


class SpecError(ValueError):
    """A scene spec that is malformed, edited by hand, or refers to unknown things."""


@dataclass(frozen=True)
class Pose:
    """Position (metres, world frame, z up) and orientation as a quaternion ``(x, y, z, w)``."""

    xyz: tuple[float, float, float]
    quat: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Body:
    """One object instance in a room.

    Attributes:
        id: instance id, unique in the room, e.g. ``"Toaster_1"`` (kind, then a 1-based count).
        asset: the library asset, e.g. ``"Toaster_2"``.
        kind: the asset's kind (target category or furniture kind).
        pose: the settled pose.
        parent: id of the receptacle it rests on, or None (floor or wall).
        surface: the parent's surface name, or the anchor kind it is mounted on.
    """

    id: str
    asset: str
    kind: str
    pose: Pose
    parent: str | None = None
    surface: str | None = None


@dataclass(frozen=True)
class Door:
    """The door opening: on polygon edge ``wall`` (edge i joins vertex i and i+1), at distance
    ``offset`` from vertex i to the opening's centre, ``width`` wide and ``height`` tall."""

    wall: int
    offset: float
    width: float
    height: float


@dataclass(frozen=True)
class Lighting:
    """The room's light, baked into every colour at load (both renderers honour it that way).

    ``gain`` multiplies the red, green and blue of every body's and structure piece's colour
    (clipped to 1): warmer light raises red over blue, a dimmer room lowers all three.
    """

    gain: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class RoomSpec:
    """A whole room. ``polygon`` lists the floor outline counter-clockwise, axis-aligned.

    ``materials`` names the floor, wall and ceiling materials
    (:data:`acrg_bullet.roomspec.materials.MATERIALS`: a texture and a tint); ``lighting`` is None
    in specs written before rooms had their own light (a neutral gain), and is then left out of
    the JSON.
    """

    name: str
    room_type: str
    index: int
    split: str
    seed: int
    polygon: tuple[tuple[float, float], ...]
    wall_height: float
    materials: dict[str, str]
    door: Door
    bodies: tuple[Body, ...]
    generator_version: int
    rejections: int = 0
    format: int = SPEC_FORMAT
    extra: dict[str, Any] = field(default_factory=dict)
    lighting: Lighting | None = None

    @property
    def light_gain(self) -> tuple[float, float, float]:
        return self.lighting.gain if self.lighting is not None else (1.0, 1.0, 1.0)

    def body(self, body_id: str) -> Body:
        for b in self.bodies:
            if b.id == body_id:
                return b
        raise KeyError(f"room {self.name}: no body {body_id!r}")

    def bodies_of(self, kind: str) -> list[Body]:
        return [b for b in self.bodies if b.kind == kind]


# --- (de)serialisation ----------------------------------------------------------------------


def _round(x: float, nd: int) -> float:
    return round(float(x), nd) + 0.0  # + 0.0 turns -0.0 into 0.0


def to_dict(spec: RoomSpec) -> dict[str, Any]:
    """JSON-ready dict with rounded floats."""
    d = asdict(spec)
    d["polygon"] = [[_round(x, ROUND_POS), _round(y, ROUND_POS)] for x, y in spec.polygon]
    d["wall_height"] = _round(spec.wall_height, ROUND_POS)
    d["door"] = {k: (_round(v, ROUND_POS) if isinstance(v, float) else v) for k, v in d["door"].items()}
    for b in d["bodies"]:
        b["pose"] = {
            "xyz": [_round(v, ROUND_POS) for v in b["pose"]["xyz"]],
            "quat": [_round(v, ROUND_QUAT) for v in b["pose"]["quat"]],
        }
    if spec.lighting is None:
        del d["lighting"]
    else:
        d["lighting"] = {"gain": [_round(g, ROUND_GAIN) for g in spec.lighting.gain]}
    return d


def dumps(spec: RoomSpec) -> str:
    """Canonical JSON text of a spec (what goes on disk)."""
    return json.dumps(to_dict(spec), indent=1, sort_keys=True) + "\n"


def content_hash(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def part_hashes(spec: RoomSpec) -> dict[str, str]:
    """Short hashes of each top-level field and each body, so a hand edit can be named."""
    d = to_dict(spec)
    out = {}
    for key, value in d.items():
        if key == "bodies":
            for b in value:
                out[f"bodies[{b['id']}]"] = content_hash(json.dumps(b, sort_keys=True))[:12]
        else:
            out[key] = content_hash(json.dumps(value, sort_keys=True))[:12]
    return out


class _Reader:
    """Typed field access that names the file and field on error."""

    def __init__(self, path: str):
        self.path = path

    def fail(self, where: str, msg: str) -> SpecError:
        return SpecError(f"{self.path}: field '{where}': {msg}")

    def get(self, d: Any, key: str, where: str, kind: type | tuple[type, ...]) -> Any:
        if not isinstance(d, dict) or key not in d:
            raise self.fail(f"{where}{key}", "missing")
        v = d[key]
        if kind is float and isinstance(v, int) and not isinstance(v, bool):
            v = float(v)
        if not isinstance(v, kind) or isinstance(v, bool) and kind is not bool:
            name = kind.__name__ if isinstance(kind, type) else "/".join(k.__name__ for k in kind)
            raise self.fail(f"{where}{key}", f"expected {name}, got {type(v).__name__} {v!r}")
        if isinstance(v, float) and not math.isfinite(v):
            raise self.fail(f"{where}{key}", f"not a finite number: {v!r}")
        return v

    def floats(self, v: Any, n: int, where: str) -> tuple[float, ...]:
        if not isinstance(v, list) or len(v) != n:
            raise self.fail(where, f"expected a list of {n} numbers, got {v!r}")
        out = []
        for i, x in enumerate(v):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise self.fail(f"{where}[{i}]", f"expected a finite number, got {x!r}")
            out.append(float(x))
        return tuple(out)


def from_dict(d: Any, path: str = "<spec>") -> RoomSpec:
    """Build a :class:`RoomSpec` from parsed JSON, checking every field's type."""
    r = _Reader(path)
    fmt = r.get(d, "format", "", int)
    if fmt != SPEC_FORMAT:
        raise r.fail("format", f"spec format {fmt}, this code reads format {SPEC_FORMAT}")
    poly_raw = r.get(d, "polygon", "", list)
    polygon = tuple(r.floats(v, 2, f"polygon[{i}]") for i, v in enumerate(poly_raw))
    door_raw = r.get(d, "door", "", dict)
    door = Door(
        wall=r.get(door_raw, "wall", "door.", int), offset=r.get(door_raw, "offset", "door.", float),
        width=r.get(door_raw, "width", "door.", float), height=r.get(door_raw, "height", "door.", float),
    )
    bodies = []
    for i, b in enumerate(r.get(d, "bodies", "", list)):
        w = f"bodies[{i}]."
        pose_raw = r.get(b, "pose", w, dict)
        pose = Pose(r.floats(r.get(pose_raw, "xyz", w + "pose.", list), 3, w + "pose.xyz"),  # type: ignore[arg-type]
                    r.floats(r.get(pose_raw, "quat", w + "pose.", list), 4, w + "pose.quat"))  # type: ignore[arg-type]
        parent = b.get("parent") if isinstance(b, dict) else None
        surface = b.get("surface") if isinstance(b, dict) else None
        for key, val in (("parent", parent), ("surface", surface)):
            if val is not None and not isinstance(val, str):
                raise r.fail(w + key, f"expected a string or null, got {val!r}")
        bodies.append(Body(r.get(b, "id", w, str), r.get(b, "asset", w, str), r.get(b, "kind", w, str),
                           pose, parent, surface))
    materials = r.get(d, "materials", "", dict)
    for k, v in materials.items():
        if not isinstance(v, str):
            raise r.fail(f"materials.{k}", f"expected a material name, got {v!r}")
    lighting = None
    if "lighting" in d:
        light_raw = r.get(d, "lighting", "", dict)
        unknown = sorted(set(light_raw) - {"gain"})
        if unknown:
            raise r.fail(f"lighting.{unknown[0]}", "unknown field (expected only 'gain')")
        gain = r.floats(r.get(light_raw, "gain", "lighting.", list), 3, "lighting.gain")
        lighting = Lighting(gain)  # type: ignore[arg-type]
    return RoomSpec(
        name=r.get(d, "name", "", str), room_type=r.get(d, "room_type", "", str),
        index=r.get(d, "index", "", int), split=r.get(d, "split", "", str),
        seed=r.get(d, "seed", "", int), polygon=polygon,  # type: ignore[arg-type]
        wall_height=r.get(d, "wall_height", "", float), materials=dict(materials), door=door,
        bodies=tuple(bodies), generator_version=r.get(d, "generator_version", "", int),
        rejections=r.get(d, "rejections", "", int), format=fmt, extra=dict(r.get(d, "extra", "", dict)),
        lighting=lighting,
    )


# --- semantic checks (the caller passes what is known) ----------------------------------------


def validate(spec: RoomSpec, path: str, *, room_types: Container[str], split_of: Callable[[int], str],
             asset_kind: Callable[[str], str | None], materials: Container[str]) -> None:
    """Check a spec's meaning: names, split, polygon, assets and kinds, poses, parents.

    Args:
        asset_kind: maps an asset id to its kind, or None when the asset is unknown.
        materials: known material names.
    """
    r = _Reader(path)
    if spec.room_type not in room_types:
        raise r.fail("room_type", f"unknown room type {spec.room_type!r}")
    if spec.name != f"{spec.room_type}_{spec.index:02d}":
        raise r.fail("name", f"{spec.name!r} does not match room_type and index")
    if Path(path).suffix == ".json" and Path(path).stem != spec.name:
        raise r.fail("name", f"{spec.name!r} but the file is named {Path(path).name}")
    try:
        want_split = split_of(spec.index)
    except ValueError as e:
        raise r.fail("index", str(e)) from None
    if spec.split != want_split:
        raise r.fail("split", f"{spec.split!r}, expected {want_split!r} for room {spec.index}")
    _check_polygon(spec.polygon, r)
    if not 0 <= spec.door.wall < len(spec.polygon):
        raise r.fail("door.wall", f"edge {spec.door.wall} not in 0..{len(spec.polygon) - 1}")
    for k in SURFACES:
        if k not in spec.materials:
            raise r.fail(f"materials.{k}", "missing")
    for k, m in spec.materials.items():
        if k not in SURFACES:
            raise r.fail(f"materials.{k}", f"unknown surface (expected {', '.join(SURFACES)})")
        if m not in materials:
            raise r.fail(f"materials.{k}", f"unknown material {m!r}")
    lo, hi = GAIN_RANGE
    for i, g in enumerate(spec.light_gain):
        if not lo <= g <= hi:
            raise r.fail(f"lighting.gain[{i}]", f"{g} outside the sane range {lo}..{hi}")
    ids = set()
    for i, b in enumerate(spec.bodies):
        w = f"bodies[{i}]"
        if b.id in ids:
            raise r.fail(f"{w}.id", f"duplicate instance id {b.id!r}")
        ids.add(b.id)
        kind = asset_kind(b.asset)
        if kind is None:
            raise r.fail(f"{w}.asset", f"unknown asset {b.asset!r} (not in the asset catalog)")
        if kind != b.kind:
            raise r.fail(f"{w}.kind", f"{b.kind!r} but asset {b.asset!r} is a {kind!r}")
        if not b.id.startswith(b.kind + "_"):
            raise r.fail(f"{w}.id", f"{b.id!r} should start with its kind {b.kind!r}")
        n = math.sqrt(sum(q * q for q in b.pose.quat))
        if abs(n - 1) > 1e-3:
            raise r.fail(f"{w}.pose.quat", f"not a unit quaternion (norm {n:.4f})")
        x, y, z = b.pose.xyz
        if not _inside(spec.polygon, x, y, margin=-0.2) or not -0.1 <= z <= spec.wall_height:
            raise r.fail(f"{w}.pose.xyz", f"{b.pose.xyz} outside the room")
    for i, b in enumerate(spec.bodies):
        if b.parent is not None and b.parent not in ids:
            raise r.fail(f"bodies[{i}].parent", f"unknown parent {b.parent!r}")


def _check_polygon(poly: tuple[tuple[float, float], ...], r: _Reader) -> None:
    if len(poly) < 4:
        raise r.fail("polygon", f"needs at least 4 vertices, got {len(poly)}")
    area = 0.0
    for i, (a, b) in enumerate(zip(poly, poly[1:] + poly[:1])):
        if a[0] != b[0] and a[1] != b[1]:
            raise r.fail(f"polygon[{i}]", f"edge {a} -> {b} is not axis-aligned")
        area += a[0] * b[1] - b[0] * a[1]
    if area <= 0:
        raise r.fail("polygon", "vertices must run counter-clockwise (positive area)")


def _inside(poly, x: float, y: float, margin: float = 0.0) -> bool:
    """Point in polygon (ray casting), optionally grown by ``-margin``."""
    xs = [v[0] for v in poly]
    ys = [v[1] for v in poly]
    if not (min(xs) + margin <= x <= max(xs) - margin and min(ys) + margin <= y <= max(ys) - margin):
        return False
    if margin < 0:
        return True
    return point_in_polygon(poly, x, y)


def read_json(path: str | Path) -> Any:
    path = Path(path)
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise SpecError(f"{path}: no such scene spec") from None
    except json.JSONDecodeError as e:
        raise SpecError(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}): {e.msg}") from None
