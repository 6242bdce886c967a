"""The task's numbers, in one place (see ../shared/SPEC.md sections 1-2).

World frame: PyBullet's, z up. The benchmark's state keys follow AI2-THOR's
``x|z|rotation|horizon`` naming, where THOR's ``z`` is our world ``y``.
"""

from __future__ import annotations

# --- actions (SPEC 1): order matters, Done is index 5 -------------------------------------
ACTIONS: tuple[str, ...] = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "Done")

# --- agent and grid -----------------------------------------------------------------------
GRID_SIZE = 0.25  # metres between reachable positions
AGENT_RADIUS = 0.2  # metres, the collision cylinder
AGENT_HEIGHT = 1.8  # metres, the collision cylinder's top
CAMERA_HEIGHT = 1.5  # metres above the floor
FOV_DEG = 100.0  # field of view of the square camera
ROTATION_STEP_DEG = 45
HORIZONS_DEG: tuple[int, ...] = (0, 30)  # 30 = looking down 30 degrees
VISIBILITY_DISTANCE = 1.5  # metres from the camera to the nearest visible pixel

# --- rewards and limits (SPEC 1) ------------------------------------------------------------
REWARD_SUCCESS = 5.0
REWARD_STEP = -0.01
MAX_STEPS_TRAIN = 50
MAX_STEPS_EVAL = 100
MAX_STEPS_EVAL_LIVING_ROOM = 200

# --- categories (SPEC 2) --------------------------------------------------------------------
TARGET_CATEGORIES: tuple[str, ...] = (
    "AlarmClock", "Book", "Bowl", "CellPhone", "Chair", "CoffeeMachine", "DeskLamp",
    "FloorLamp", "Fridge", "GarbageCan", "Kettle", "Laptop", "LightSwitch", "Microwave",
    "Pan", "Plate", "Pot", "RemoteControl", "Sink", "StoveBurner", "Television", "Toaster",
)

ROOM_TYPES: tuple[str, ...] = ("Kitchen", "LivingRoom", "Bedroom", "Bathroom")

TARGETS_BY_ROOM_TYPE: dict[str, tuple[str, ...]] = {
    "Kitchen": (
        "Bowl", "CellPhone", "Chair", "CoffeeMachine", "Fridge", "GarbageCan", "Kettle",
        "LightSwitch", "Microwave", "Pan", "Plate", "Pot", "Sink", "StoveBurner", "Toaster",
    ),
    "LivingRoom": (
        "Book", "CellPhone", "Chair", "DeskLamp", "FloorLamp", "GarbageCan", "Laptop",
        "LightSwitch", "RemoteControl", "Television",
    ),
    "Bedroom": (
        "AlarmClock", "Book", "CellPhone", "Chair", "DeskLamp", "GarbageCan", "Laptop",
        "LightSwitch",
    ),
    # SPEC 2: the public bathroom list has 3; ours adds CellPhone to reach four.
    "Bathroom": ("CellPhone", "GarbageCan", "LightSwitch", "Sink"),
}

# --- the standard room set (SPEC 2) -------------------------------------------------------
ROOMS_PER_TYPE = 30
SPLITS: tuple[str, ...] = ("train", "val", "test")
MIN_TARGET_CATEGORIES_PER_ROOM = 4
MIN_WALKABLE_CELLS = 40
MAX_PENETRATION = 0.01  # metres two bodies may overlap before a room is refused


def split_of(index: int) -> str:
    """Split of room ``index`` (1-based): 1-20 train, odd 21-29 val, even 22-30 test."""
    if not 1 <= index <= ROOMS_PER_TYPE:
        raise ValueError(f"room index {index} outside 1..{ROOMS_PER_TYPE}")
    if index <= 20:
        return "train"
    return "val" if index % 2 == 1 else "test"


def room_name(room_type: str, index: int) -> str:
    """``Kitchen_07`` style name of a room."""
    if room_type not in ROOM_TYPES:
        raise ValueError(f"unknown room type {room_type!r}; expected one of {ROOM_TYPES}")
    return f"{room_type}_{index:02d}"


def parse_room_name(name: str) -> tuple[str, int]:
    """Inverse of :func:`room_name`; raises ``ValueError`` naming the bad value."""
    room_type, _, num = name.rpartition("_")
    if room_type not in ROOM_TYPES or not num.isdigit() or not 1 <= int(num) <= ROOMS_PER_TYPE:
        raise ValueError(
            f"unknown room {name!r}; expected <RoomType>_<NN> with RoomType in {ROOM_TYPES}"
            f" and NN in 01..{ROOMS_PER_TYPE}"
        )
    return room_type, int(num)


def all_room_names() -> list[str]:
    """The 120 rooms in canonical order (type, then index)."""
    return [room_name(t, i) for t in ROOM_TYPES for i in range(1, ROOMS_PER_TYPE + 1)]
