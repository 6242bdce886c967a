"""The Gymnasium environment: object-goal navigation in one of the benchmark's rooms.

Registered as ``acrg_bullet/ObjectNav-v0``; see :class:`ObjectNavEnv` for the spaces.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pybullet as p
from gymnasium import spaces

from acrg_bullet.config import (
    ACTIONS,
    MAX_STEPS_EVAL,
    MAX_STEPS_EVAL_LIVING_ROOM,
    MAX_STEPS_TRAIN,
    REWARD_STEP,
    REWARD_SUCCESS,
    SPLITS,
    TARGET_CATEGORIES,
)
from acrg_bullet.data.cache import CacheSettings, RoomCache, cache_path, dequantise_depth, quantise_depth
from acrg_bullet.data.episodes import (
    Episode,
    EpisodeMismatchError,
    RoomTable,
    TrainingSampler,
    evaluation_check,
    load_episode_file,
)
from acrg_bullet.data.features import FeatureStore, FeatureStoreError, list_stores, store_folder
from acrg_bullet.data.presets import DEFAULT_PRESET, get_preset
from acrg_bullet.data.presets import data_dir as default_data_dir
from acrg_bullet.roomspec.catalog import Catalog, library_hash, load_catalog
from acrg_bullet.roomspec.spec import RoomSpec
from acrg_bullet.roomspec.store import load_spec
from acrg_bullet.sim.grid import cell_xy
from acrg_bullet.sim.render import connect_rendering, view_matrix
from acrg_bullet.sim.states import DONE
from acrg_bullet.sim.visibility import InstanceLabels

OBSERVATIONS = ("rgb", "depth", "detections")
BUILT_IN = ("target", *OBSERVATIONS)  # what ``observations`` may name besides a feature store's arrays
MAX_DETECTIONS = 32
DETECTION_COLUMNS = ("category", "x1", "y1", "x2", "y2", "area", "mean_depth", "nearest")
BACKENDS = ("offline", "live")
DETECTION_HIGH = 65.535  # bounds every column: category <= 22, fractions <= 1, depths <= the uint16 mm range


def detection_rows(pixels: np.ndarray, boxes: np.ndarray, mean_depth: np.ndarray, nearest: np.ndarray,
                   category_index: np.ndarray, size: int) -> np.ndarray:
    """Ground-truth detections of one frame as ``float32 [MAX_DETECTIONS, 8]``.

    One row per target-category instance with at least one pixel, largest first (ties by
    instance order): category index + 1 (0 pads), box x1 y1 x2 y2 divided by the frame size,
    area fraction, mean depth (m), nearest distance (m).
    """
    keep = np.flatnonzero((pixels > 0) & (category_index >= 0))
    keep = keep[np.argsort(-pixels[keep], kind="stable")][:MAX_DETECTIONS]
    out = np.zeros((MAX_DETECTIONS, len(DETECTION_COLUMNS)), np.float32)
    n = len(keep)
    out[:n, 0] = category_index[keep] + 1
    out[:n, 1:5] = boxes[keep] / size
    out[:n, 5] = pixels[keep] / (size * size)
    out[:n, 6] = mean_depth[keep]
    out[:n, 7] = nearest[keep]
    return np.nan_to_num(out, nan=0.0, posinf=DETECTION_HIGH)  # a box whose depth PyBullet lost


class _Room:
    """One room as the env sees it: the cache tables, detections per state, live renderer."""

    def __init__(self, cache: RoomCache, spec: RoomSpec | None = None, features: FeatureStore | None = None):
        self.cache = cache
        self.features = features  # the chosen feature store's arrays of this room, if any
        self.spec = spec  # the live backend's, checked against the cache's spec hash
        size = cache.settings.size
        cat_idx = np.array([TARGET_CATEGORIES.index(k) if k in TARGET_CATEGORIES else -1 for k in cache.kinds])
        self.category_index = cat_idx
        self.detections = np.stack([
            detection_rows(cache.pixels[s], cache.boxes[s], cache.mean_depth[s], cache.nearest[s], cat_idx, size)
            for s in range(cache.graph.n_states)]) if cache.graph.n_states else np.zeros((0, MAX_DETECTIONS, 8))
        vis = cache.visible
        self.goal = {c: vis[:, [k for k, kind in enumerate(cache.kinds) if kind == c]].any(axis=1)
                     for c in cache.categories}
        self.live = None  # (client, renderer, instance labels of the loaded room) once a live frame is asked for
        self.getters: tuple = ()  # (name, state -> array) per stored observation


class ObjectNavEnv(gym.Env):
    """Object-goal visual navigation (ACRG / ORG / VTNet setting) in the acrg-bench rooms.

    ## Description
    The agent is placed in a room and given a target category; it must find an instance and
    choose Done while one is visible (at least the minimum number of pixels, nearest pixel
    within 1.5 m of the camera).

    ## Action Space
    ``Discrete(6)``: MoveAhead (0.25 m, diagonal headings move one cell in x and z), RotateLeft,
    RotateRight (45 degrees), LookUp, LookDown (horizons 0 and 30 down), Done.

    ## Observation Space
    A ``Dict`` with ``target`` (``Discrete(22)``, index into ``TARGET_CATEGORIES``) and the chosen
    of ``rgb`` (``uint8 [S, S, 3]``), ``depth`` (``float32 [S, S]`` metres, millimetre steps) and
    ``detections`` (``float32 [32, 8]``, see :func:`detection_rows`). With ``features=STORE``, any
    array of that feature store (:mod:`acrg_bullet.data.features`, e.g. ``resnet``, ``detr``) is
    served per state as a ``Box`` of the stored dtype and padded shape, bounded by the dtype's
    finite range.

    ## Rewards
    +5 for Done with the target visible; -0.01 for every other step (a wrong Done included).

    ## Starting State
    Training: a random train room, a target drawn from the instances present, a random state at
    horizon 0 (``options={"room": ..., "target": ...}`` fix either). Val/test: the fixed episodes of the
    preset's episode file, in order (a seeded reset starts from the first; ``options={"episode": k}``
    picks one).

    ## Episode End
    ``terminated`` on Done; ``truncated`` at the step limit (50 in training; 100 in evaluation,
    200 in living rooms). ``info``: success, l_opt, steps, failed (the last action was refused),
    state (key), room, target, episode_id.

    Args:
        preset: ``tiny`` | ``mini`` (default) | ``paper``.
        split: ``train`` | ``val`` | ``test``.
        backend: ``offline`` (frames from the cache) or ``live`` (rendered by PyBullet now; the
            graph and paths still come from the cache).
        observations: which of :data:`OBSERVATIONS` to return (``target`` is always returned), and
            arrays of the ``features`` store.
        features: a feature store of the preset (``<data>/<preset>/features/<features>/``) whose
            arrays may be observed; refused if it was made from other caches (its ``cache`` stamp)
            or for another number of states.
        data_dir: cache folder (default: ``$ACRG_DATA_DIR`` or the user cache directory).
        rooms: restrict to these rooms of the split.
        max_steps: override the step limit.
        renderer: ``auto`` | ``egl`` | ``tiny`` for the live backend (default: the one the cache was
            rendered with, so that live and offline observations are identical).
        scenes_dir: room specs for the live backend (default: ``$ACRG_SCENES_DIR`` or the committed
            ``scenes/``); a spec other than the one a cache was built from is refused.
        assets_dir: asset library for the live backend (default: ``$ACRG_ASSETS_DIR`` or ``assets/``).
        allow_episode_mismatch: val/test only: evaluate even when the episode check report
            (``<data>/<preset>/episodes_check.json``, written by ``build-scenes``) says the preset's frozen
            episodes mismatch these caches, or is out of date; without it such an env is refused
            (:class:`~acrg_bullet.data.episodes.EpisodeMismatchError`). Either way ``episode_check``
            records the check (status, report, mismatching episodes, this flag, whether it overrode a
            refusal), for result writers to store beside the results; None in training.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, preset: str = DEFAULT_PRESET, split: str = "train", backend: str = "offline",
                 observations: Sequence[str] = OBSERVATIONS, data_dir: str | Path | None = None,
                 rooms: Sequence[str] | None = None, max_steps: int | None = None, renderer: str | None = None,
                 render_mode: str | None = None, scenes_dir: str | Path | None = None,
                 assets_dir: str | Path | None = None, features: str | None = None,
                 allow_episode_mismatch: bool = False):
        if split not in SPLITS:
            raise ValueError(f"split {split!r}; expected one of {SPLITS}")
        if backend not in BACKENDS:
            raise ValueError(f"backend {backend!r}; expected one of {BACKENDS}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}; expected None or 'rgb_array'")
        self.preset = get_preset(preset)
        self.split, self.backend, self.renderer = split, backend, renderer
        self.observations = tuple(observations)
        self.render_mode = render_mode
        self.root = default_data_dir(data_dir) / self.preset.name
        self.features = features
        stored = self._stored_observations(features)
        names = self.preset.split_rooms(split)
        if rooms is not None:
            unknown = [r for r in rooms if r not in names]
            if unknown:
                raise ValueError(f"rooms {unknown} are not {split} rooms of preset {preset!r}; "
                                 f"expected some of {names}")
            names = list(rooms)
        settings = CacheSettings.for_size(self.preset.size)
        self._catalog: Catalog | None = None
        if backend == "live":  # render what the cache's graph was built from: same spec, or refuse now
            self._catalog = load_catalog(assets_dir)
            specs = {n: load_spec(n, scenes_dir, self._catalog) for n in names}
            library = library_hash(assets_dir)  # and rendered from the same assets
            caches = {n: RoomCache(cache_path(self.root, n), settings, specs[n], library) for n in names}
        else:
            specs = {}
            caches = {n: RoomCache(cache_path(self.root, n), settings) for n in names}
        try:
            self.rooms = {n: _Room(c, specs.get(n), self._open_features(c)) for n, c in caches.items()}
        except BaseException:
            for c in caches.values():
                c.close()
            raise
        self.size = self.preset.size
        self.max_steps_override = max_steps
        self.action_space = spaces.Discrete(len(ACTIONS))
        obs: dict[str, spaces.Space] = {"target": spaces.Discrete(len(TARGET_CATEGORIES))}
        if "rgb" in self.observations:
            obs["rgb"] = spaces.Box(0, 255, (self.size, self.size, 3), np.uint8)
        if "depth" in self.observations:
            obs["depth"] = spaces.Box(0.0, 65.535, (self.size, self.size), np.float32)
        if "detections" in self.observations:
            obs["detections"] = spaces.Box(0.0, DETECTION_HIGH, (MAX_DETECTIONS, len(DETECTION_COLUMNS)), np.float32)
        obs.update(self._feature_spaces(stored))
        self.observation_space = spaces.Dict(obs)
        self.episode_check: dict | None = None  # the val/test episodes' check (evaluation_check)
        if split == "train":
            self.episodes: list[Episode] = []
        else:
            file = load_episode_file(self.root / f"episodes_{split}.json", split)
            self.episodes = [e for e in file.episodes if e.room in self.rooms]
            try:
                self.episode_check = evaluation_check(self.root, self.preset.name, file,
                                                      {n: r.cache.content_stamp for n, r in self.rooms.items()},
                                                      allow_episode_mismatch)
            except EpisodeMismatchError:
                self.close()
                raise
        self._sampler: TrainingSampler | None = None
        self._next_episode = 0
        self._episode: Episode | None = None
        self._done = True

    # --- feature stores ----------------------------------------------------------------------
    def _stored_observations(self, features: str | None) -> tuple[str, ...]:
        """The observation names that are not built in (checked against the store once it is open)."""
        stored = tuple(o for o in self.observations if o not in BUILT_IN)
        if stored and features is None:
            found = list_stores(self.root)
            raise ValueError(f"observations {list(stored)}; expected built-in ones {list(BUILT_IN)}, or arrays "
                             f"of a feature store chosen with features=NAME (stores in {self.root}: "
                             f"{found or 'none'})")
        return stored

    def _open_features(self, cache: RoomCache) -> FeatureStore | None:
        """The room's folder of the chosen store, checked against its cache and the observation names."""
        if self.features is None:
            return None
        store = FeatureStore(store_folder(self.root, self.features, cache.room), expect={"cache": cache.content_stamp})
        if store.n_states != cache.graph.n_states:
            raise FeatureStoreError(store.meta_path, f"{store.n_states} states, but the room cache {cache.path} "
                                                     f"has {cache.graph.n_states}")
        bad = [o for o in self._stored_observations(self.features) if o not in store.names]
        if bad:
            raise ValueError(f"observations {bad}; expected built-in ones {list(BUILT_IN)} or arrays of feature "
                             f"store {self.features!r} {list(store.names)}")
        return store

    def _feature_spaces(self, stored: tuple[str, ...]) -> dict[str, spaces.Box]:
        """One ``Box`` per stored observation, the same in every room (else a ``ValueError``)."""
        out = {}
        for name in stored:
            kinds = {(r.features.space_shape(name), r.features.dtype(name)) for r in self.rooms.values()}
            if len(kinds) > 1:
                raise ValueError(f"feature store {self.features!r}: array {name!r} differs between rooms: "
                                 f"{sorted((s, str(d)) for s, d in kinds)}")
            shape, dtype = kinds.pop()
            # the dtype's finite range: the writer refuses inf and NaN, and infinite bounds make the
            # env checker warn; a store's values have no tighter bound that holds for every store
            info = np.finfo(dtype) if dtype.kind == "f" else np.iinfo(dtype)
            lo, hi = info.min, info.max
            out[name] = spaces.Box(lo, hi, shape, dtype)
        for r in self.rooms.values():  # the per-state readers, looked up once rather than on every step
            r.getters = tuple((name, r.features.getter(name, copy=True)) for name in stored)
        return out

    # --- episode control ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        options = options or {}
        if "episode" in options:
            ep = options["episode"]
            self._episode = ep if isinstance(ep, Episode) else self._eval_episode(int(ep))
        elif self.split == "train":
            if self._sampler is None or seed is not None:
                tables = [RoomTable.from_cache(r.cache) for r in self.rooms.values()]
                self._sampler = TrainingSampler(tables, seed=int(self.np_random.integers(2**31)))
            self._episode = self._sampler.sample(options.get("room"), options.get("target"))
        else:
            if seed is not None:  # seeding restarts the fixed evaluation sequence
                self._next_episode = 0
            self._episode = self._eval_episode(self._next_episode)
            self._next_episode = (self._next_episode + 1) % len(self.episodes)
        ep = self._episode
        if ep.room not in self.rooms:
            raise ValueError(f"episode {ep.episode_id}: room {ep.room!r} is not loaded; loaded: {sorted(self.rooms)}")
        self._room = self.rooms[ep.room]
        self._col = self._room.cache.category_column(ep.target)
        self._target = TARGET_CATEGORIES.index(ep.target)
        self._state = self._room.cache.graph.index(ep.start)
        self._steps, self._done, self._failed = 0, False, False
        room_type = ep.room.rsplit("_", 1)[0]
        self._limit = self.max_steps_override or (
            MAX_STEPS_TRAIN if self.split == "train" else
            MAX_STEPS_EVAL_LIVING_ROOM if room_type == "LivingRoom" else MAX_STEPS_EVAL)
        return self._observation(), self._info(success=False)

    def _eval_episode(self, k: int) -> Episode:
        if not self.episodes:
            raise ValueError(f"no {self.split} episodes for rooms {sorted(self.rooms)} in {self.root}")
        if not 0 <= k < len(self.episodes):
            raise ValueError(f"episode {k}; expected 0..{len(self.episodes) - 1}")
        return self.episodes[k]

    def step(self, action):
        if self._done:
            raise RuntimeError("step() called after the episode ended; call reset() first")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r}; expected an int in 0..{len(ACTIONS) - 1} ({', '.join(ACTIONS)})")
        a = int(action)
        self._steps += 1
        graph = self._room.cache.graph
        success = False
        if a == DONE:
            success = bool(self._room.goal[self._room.cache.categories[self._col]][self._state])
            self._failed = False
            terminated = True
        else:
            self._failed = bool(graph.failed[self._state, a])
            self._state = int(graph.next_state[self._state, a])
            terminated = False
        truncated = not terminated and self._steps >= self._limit
        self._done = terminated or truncated
        reward = REWARD_SUCCESS if success else REWARD_STEP
        return self._observation(), reward, terminated, truncated, self._info(success)

    # --- observations ------------------------------------------------------------------------
    def _observation(self) -> dict[str, Any]:
        obs: dict[str, Any] = {"target": self._target}
        for name, get in self._room.getters:
            obs[name] = get(self._state)
        want = self.observations
        if self.backend == "offline":
            c = self._room.cache
            if "rgb" in want:
                obs["rgb"] = c.rgb(self._state)
            if "depth" in want:
                obs["depth"] = c.depth(self._state)
            if "detections" in want:
                obs["detections"] = self._room.detections[self._state].copy()
            return obs
        rgb, depth, det = self._live_frame()
        if "rgb" in want:
            obs["rgb"] = rgb
        if "depth" in want:
            obs["depth"] = depth
        if "detections" in want:
            obs["detections"] = det
        return obs

    def _live_frame(self):
        room = self._room
        if room.live is None:
            from acrg_bullet.sim.world import load_room

            # by default the backend the cache was rendered with, so live frames equal cached ones
            client, rend = connect_rendering(self.renderer or room.cache.renderer, self.size)
            loaded = load_room(room.spec, client, self._catalog)
            room.live = (client, rend, InstanceLabels(loaded, room.cache.instances))
        client, rend, labels = room.live
        i, j, rot, hor = (int(v) for v in room.cache.graph.states[self._state])
        x, y = cell_xy((i, j))
        frame = rend.render(view_matrix(x, y, rot, hor), self.size, room.cache.settings.fov_deg)
        depth_mm = quantise_depth(frame.depth)
        depth = dequantise_depth(depth_mm)
        st = labels.stats(frame, depth, room.cache.settings.fov_deg)
        det = detection_rows(st.pixels, st.boxes, st.mean_depth, st.nearest, room.category_index, self.size)
        return frame.rgb, depth, det

    def _info(self, success: bool) -> dict[str, Any]:
        ep = self._episode
        return {"success": success, "l_opt": ep.l_opt, "steps": self._steps, "failed": self._failed,
                "state": self._room.cache.graph.key(self._state), "room": ep.room, "target": ep.target,
                "episode_id": ep.episode_id}

    # --- helpers -------------------------------------------------------------------------------
    @property
    def state_index(self) -> int:
        """Index of the current state in the room's state graph."""
        return self._state

    @property
    def room_cache(self) -> RoomCache:
        """The cache of the current episode's room."""
        return self._room.cache

    def optimal_action(self) -> int:
        """The shortest-path action from the current state (the imitation label)."""
        return int(self._room.cache.actions[self._state, self._col])

    def render(self):
        if self.render_mode == "rgb_array":
            if self.backend == "offline":
                return self._room.cache.rgb(self._state)
            return self._live_frame()[0]
        return None

    def close(self) -> None:
        for room in self.rooms.values():
            if room.live is not None:
                client, rend, _ = room.live
                rend.close()
                p.disconnect(client)
                room.live = None
            room.cache.close()
            if room.features is not None:
                room.features.close()
        self.rooms = {}

