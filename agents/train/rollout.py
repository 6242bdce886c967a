"""Lockstep environments and batched acting: the worker side of training, behind a small interface.

A worker runs ``K`` :class:`~acrg_bullet.task.env.ObjectNavEnv` on the feature store in lockstep
(:class:`LockstepEnvs`): ``K`` episodes start together, every step one no-grad forward pass of the
model serves all episodes still running (:func:`collect`), and the observations are kept. The
learner then recomputes the whole rollout with gradients in ONE batched pass
(:func:`sequence_forward`: the visual part over all valid frames at once, the LSTM over time), which
is what makes A3C fast on a CPU: large matrix products instead of one small one per step.

The interface a backend drives (the local Hogwild processes of :mod:`agents.train.a3c`, the Ray
actors of :mod:`agents.train.ray_a3c`)::

    class Worker(Protocol):
        def run_rollout(self, weights: Mapping[str, Tensor] | None, index: int) -> RolloutResult: ...
        def close(self) -> None: ...

* ``weights``: a state dict to act and learn with (None: keep the current ones);
* ``index``: the rollout's number. Everything random in it (the ``K`` episodes drawn, the sampled
  actions, dropout) is seeded from ``(seed, index)``, so a rollout is a pure function of the weights
  and the index: resuming needs counters only, and a lost Ray actor's rollout can be rerun;
* the :class:`RolloutResult` holds the gradients (parameter name -> CPU tensor, already clipped) and
  the :class:`RolloutStats` (episodes, frames, rewards, success, SPL, lengths, loss terms, timings).

Hogwild applies the gradients to the shared parameters inside the worker process; a Ray driver
applies them with the same SharedAdam and sends fresh weights with the next call. Workers are
built from the (picklable) :class:`~agents.config.TrainArgs` alone.
"""

from __future__ import annotations

import copy
from collections.abc import Iterable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import torch
from gymnasium.vector import SyncVectorEnv
from torch import nn
from torch.utils.checkpoint import checkpoint

from acrg_bullet.config import MAX_STEPS_TRAIN, TARGET_CATEGORIES
from acrg_bullet.data.episodes import Episode, RoomTable, TrainingSampler
from acrg_bullet.task.env import ObjectNavEnv
from acrg_bullet.task.metrics import spl
from agents.methods.agent import obs_to_tensors
from agents.methods.base import NavigationModel, one_hot_actions

Tensor = torch.Tensor


# --- the interface -----------------------------------------------------------------------------------
@dataclass
class RolloutStats:
    """What one rollout of ``K`` episodes reports (numbers and lists only: cheap to send between processes).

    Attributes:
        index: the rollout's number.
        frames: environment steps taken (the training frames).
        reward, success, spl, length: per episode.
        loss: the loss terms (``loss``, ``policy``, ``value``, ``entropy``), means over the episodes.
        act_seconds, learn_seconds: time in acting (env steps and no-grad forwards) and in the learning pass.
        nonfinite: the loss was NaN or infinite; no gradients were returned.
        updates: the optimiser steps its gradients took (set by the backend that applied them).
        staleness: Ray backend: updates applied to the shared weights between the weights this
            rollout acted on and its own update (None where not measured: in-process, Hogwild).
    """

    index: int
    frames: int = 0
    reward: list[float] = field(default_factory=list)
    success: list[float] = field(default_factory=list)
    spl: list[float] = field(default_factory=list)
    length: list[int] = field(default_factory=list)
    loss: dict[str, float] = field(default_factory=dict)
    act_seconds: float = 0.0
    learn_seconds: float = 0.0
    nonfinite: bool = False
    updates: int = 0
    staleness: int | None = None

    @property
    def episodes(self) -> int:
        return len(self.success)


@dataclass
class RolloutResult:
    """A worker's answer: its updates, each the (clipped) gradients by parameter name, applied in order as
    optimiser steps (one per episode, or one per rollout: ``--a3c-update``); None after a non-finite loss."""

    gradients: list[dict[str, Tensor]] | None
    stats: RolloutStats


class Worker(Protocol):
    """What a training backend drives (a local Hogwild process or a Ray actor); see the module doc."""

    def run_rollout(self, weights: Mapping[str, Tensor] | None, index: int) -> RolloutResult:
        """Act ``K`` episodes with ``weights`` (None: the current ones) and return their gradients."""
        ...

    def close(self) -> None:
        """Release the environments."""
        ...


def rollout_seed(seed: int, index: int, stream: int = 0) -> int:
    """A 63-bit seed for rollout ``index`` of a run seeded ``seed`` (``stream`` separates the uses)."""
    return int(np.random.SeedSequence([seed, index, stream]).generate_state(2, np.uint64)[0] >> np.uint64(1))


# --- environments ------------------------------------------------------------------------------------
def _sharing(base: ObjectNavEnv) -> ObjectNavEnv:
    """Another env over ``base``'s rooms: one copy of the room tables and store maps serves all K envs.

    Each env's episode state (``_state``, ``_steps``, ...) is rebound on reset and step, so a shallow
    copy keeps its own; only ``base`` closes the shared rooms.
    """
    env = copy.copy(base)
    env.close = lambda: None  # type: ignore[method-assign]
    return env


class LockstepEnvs:
    """``n`` ObjectNavEnv of one split on a feature store, started together and stepped one by one.

    Args:
        n: number of environments.
        observations: the store arrays the model reads (``model.observations``).
        preset: the data preset.
        split: ``train`` (episodes drawn by :meth:`sample_episodes`), ``val`` or ``test``.
        data_dir: cache folder.
        features: feature store name.
        rooms: only these rooms of the split.
        max_steps: the step limit (training: 50).

    Raises:
        FeatureStoreError: the store is missing or stale; the message names the command that builds it.
    """

    def __init__(self, n: int, observations: Sequence[str], *, preset: str, split: str = "train",
                 data_dir: str | None = None, features: str = "oracle", rooms: Sequence[str] | None = None,
                 max_steps: int | None = None):
        if n < 1:
            raise ValueError(f"n={n} environments; expected at least 1")
        base = ObjectNavEnv(preset, split, observations=tuple(observations), data_dir=data_dir, rooms=rooms,
                            max_steps=max_steps, features=features)
        self.envs = [base] + [_sharing(base) for _ in range(n - 1)]
        self.names = tuple(observations)
        self.max_steps = max_steps or MAX_STEPS_TRAIN
        self._sampler: TrainingSampler | None = None

    @property
    def base(self) -> ObjectNavEnv:
        return self.envs[0]

    def __len__(self) -> int:
        return len(self.envs)

    def keep(self, n: int) -> None:
        """Use only the first ``n`` envs (e.g. no more than there are evaluation episodes)."""
        self.envs = self.envs[:max(1, n)]

    def spread(self, n: int | None) -> int:
        """Run only ``n`` of the split's fixed episodes (None, 0: all), evenly spaced over the file.

        The episode files are grouped by room, so the first ``n`` would be one room's; spaced, they
        cover every room. Keeps no more envs than episodes. Returns the number of episodes.
        """
        episodes = self.base.episodes
        if n and n < len(episodes):
            pick = np.linspace(0, len(episodes) - 1, n).round().astype(int)
            episodes = [episodes[i] for i in pick]
            for env in self.envs:
                env.episodes = episodes
        self.keep(len(episodes))
        return len(episodes)

    def sample_episodes(self, seed: int, count: int | None = None) -> list[Episode]:
        """``count`` (default ``n``) training episodes drawn from a generator seeded ``seed`` (stateless)."""
        if self._sampler is None:
            tables = [RoomTable.from_cache(r.cache) for r in self.base.rooms.values()]
            self._sampler = TrainingSampler(tables, seed=0)
        self._sampler.rng = np.random.default_rng(seed)
        return [self._sampler.sample() for _ in range(len(self.envs) if count is None else count)]

    def reset(self, episodes: Sequence[Episode]) -> list[dict]:
        """Start env ``i`` on ``episodes[i]``; the first observations."""
        return [env.reset(options={"episode": ep})[0] for env, ep in zip(self.envs, episodes)]

    def observe(self, room: str, target: int, states: np.ndarray) -> dict[str, np.ndarray]:
        """The observations at ``states`` of ``room`` for target index ``target``, stacked, straight from the store
        (the env's ground-truth ``detections`` from its per-state table)."""
        r = self.base.rooms[room]
        out = {name: r.detections[states] if name == "detections" else r.features.get_batch(name, states)
               for name in self.names}
        out["target"] = np.full(len(states), target, np.int64)
        return out

    def vector_env(self) -> SyncVectorEnv:
        """The envs as one Gymnasium vector env (for :func:`acrg_bullet.task.evaluate.evaluate`)."""
        return SyncVectorEnv([lambda e=e: e for e in self.envs])

    def close(self) -> None:
        self.base.close()


def stack(observations: Sequence[Mapping[str, np.ndarray]], names: Sequence[str]) -> dict[str, np.ndarray]:
    """Per-env observation dicts -> one dict of arrays with a leading env axis (``target`` and ``names``)."""
    out = {"target": np.array([o["target"] for o in observations], np.int64)}
    for k in names:
        out[k] = np.stack([o[k] for o in observations])
    return out


# --- acting --------------------------------------------------------------------------------------------
@dataclass
class Rollout:
    """``K`` episodes acted in lockstep, padded to the longest (``T`` steps).

    Attributes:
        obs: the observations as served (store dtypes), ``[T, K, ...]``; zeros where not ``valid``.
        actions: int64 ``[T, K]`` the actions taken, -1 after an episode's end.
        expert: int64 ``[T, K]`` the shortest-path action at each visited state (the DAgger label), -1 after.
        states: int64 ``[T, K]`` the state index at each step, -1 after.
        rewards: float32 ``[T, K]``.
        valid: bool ``[T, K]``, a prefix of each column.
        bootstrap: float32 ``[K]``: the value of the last state where the step limit cut the episode, else 0.
        episodes: the ``K`` episodes.
        success: bool ``[K]``.
    """

    obs: dict[str, np.ndarray]
    actions: np.ndarray
    expert: np.ndarray
    states: np.ndarray
    rewards: np.ndarray
    valid: np.ndarray
    bootstrap: np.ndarray
    episodes: list[Episode]
    success: np.ndarray

    @property
    def lengths(self) -> np.ndarray:
        return self.valid.sum(0)

    @property
    def frames(self) -> int:
        return int(self.valid.sum())

    def stats(self, index: int) -> RolloutStats:
        """The per-episode figures of this rollout (the loss terms are the learner's to add)."""
        lengths = self.lengths.tolist()
        return RolloutStats(index=index, frames=self.frames, reward=self.rewards.sum(0).astype(float).tolist(),
                            success=self.success.astype(float).tolist(),
                            spl=[spl(float(s), e.l_opt, n) for s, e, n in zip(self.success, self.episodes, lengths)],
                            length=[int(n) for n in lengths])


def lstm_step(lstm: nn.LSTM, x: Tensor, hidden: tuple[Tensor, Tensor]) -> tuple[Tensor, tuple[Tensor, Tensor]]:
    """One step of ``lstm`` (no projections, no dropout) from its own weights: ``x`` [B, I] -> (out [B, H], hidden).

    The same equations as ``nn.LSTM`` (gates i, f, g, o), as two matrix products per layer: for
    one step of a small batch oneDNN's fused RNN call costs 2-4 times more (measured on one Zen 4
    core: 10 ms against 3 ms at batch 1, 5.5 ms at batch 8, for the 3200 -> 512 two-layer LSTM).
    """
    if lstm.proj_size or lstm.bidirectional or lstm.batch_first:
        raise ValueError("lstm_step serves a plain unidirectional, time-first nn.LSTM")
    h_out, c_out = [], []
    for layer in range(lstm.num_layers):
        gates = (nn.functional.linear(x, getattr(lstm, f"weight_ih_l{layer}"), getattr(lstm, f"bias_ih_l{layer}"))
                 + nn.functional.linear(hidden[0][layer], getattr(lstm, f"weight_hh_l{layer}"),
                                        getattr(lstm, f"bias_hh_l{layer}")))
        i, f, g, o = gates.chunk(4, 1)
        c = torch.sigmoid(f) * hidden[1][layer] + torch.sigmoid(i) * torch.tanh(g)
        x = torch.sigmoid(o) * torch.tanh(c)
        h_out.append(x)
        c_out.append(c)
    return x, (torch.stack(h_out), torch.stack(c_out))


@contextmanager
def frozen(params: Iterable[nn.Parameter]) -> Iterator[None]:
    """``params`` (those that require gradients) stop requiring them inside the block, and require them again after."""
    held = [p for p in params if p.requires_grad]
    for p in held:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p in held:
            p.requires_grad_(True)


class Encodings(Protocol):
    """Stored encoder outputs ``Z`` (:class:`agents.train.encodings.EncodingCache`)."""

    def get_many(self, keys: Sequence[tuple[str, int, int]]) -> Tensor: ...


def act_step(model: nn.Module, obs: Mapping[str, Tensor], prev: Tensor, hidden: tuple[Tensor, ...],
             Z: Tensor | None = None) -> tuple[Tensor, Tensor, tuple[Tensor, ...]]:
    """``model(obs, prev, hidden)`` for acting; a NavigationModel's LSTM step runs as :func:`lstm_step`.

    ``Z``: the steps' stored encoder outputs, which then stand in for ``model.visual.encode(obs)``.
    """
    if not isinstance(model, NavigationModel):
        return model(obs, prev, hidden)
    x = model.visual(obs, prev) if Z is None else model.visual.with_action(Z, prev)
    out, hidden = lstm_step(model.policy.lstm, x, hidden)
    return model.policy.actor(out), model.policy.critic(out), hidden


def _choose(logits: Tensor, generator: torch.Generator, greedy: bool) -> Tensor:
    if greedy:
        return logits.argmax(-1).cpu()
    return torch.multinomial(torch.softmax(logits.float().cpu(), -1), 1, generator=generator)[:, 0]


@torch.no_grad()
def collect(model: nn.Module, envs: LockstepEnvs, episodes: Sequence[Episode], generator: torch.Generator, *,
            greedy: bool = False, expert_p: float = 0.0, device: torch.device | None = None,
            encodings: Encodings | None = None) -> Rollout:
    """Run ``episodes`` (one per env) in lockstep until all end; one no-grad forward per step for all running.

    Args:
        model: the network, in the mode the caller chose (training acts in eval mode: no dropout).
        envs: the environments (at least ``len(episodes)``).
        episodes: one per env.
        generator: the sampling (and expert-mixing) stream.
        greedy: argmax actions instead of sampling.
        expert_p: probability that the expert's action is taken instead of the model's (DAgger).
        device: where the model runs.
        encodings: stored encoder outputs per (room, target, state) to act from (a frozen encoder).
    """
    k, t_max, names = len(episodes), envs.max_steps, model.observations
    targets = [TARGET_CATEGORIES.index(ep.target) for ep in episodes]
    current = envs.reset(episodes)
    buf: dict[str, np.ndarray] = {}
    actions, expert, states = (np.full((t_max, k), -1, np.int64) for _ in range(3))
    rewards = np.zeros((t_max, k), np.float32)
    valid = np.zeros((t_max, k), np.bool_)
    success, cut = np.zeros(k, np.bool_), np.zeros(k, np.bool_)
    hidden = model.initial_state(k, device)
    prev = torch.full((k,), -1, dtype=torch.long)
    active = np.arange(k)
    t = 0
    for t in range(t_max):
        if not len(active):
            break
        batch = stack([current[i] for i in active], names)
        for name, v in batch.items():
            if name not in buf:  # lazily: np.zeros commits only the pages written
                buf[name] = np.zeros((t_max, k, *v.shape[1:]), v.dtype)
            buf[name][t, active] = v
        rows = torch.as_tensor(active)
        h = tuple(x[:, rows.to(x.device)] for x in hidden)
        if encodings is None:
            Z, x = None, obs_to_tensors(batch, names, device)
        else:  # the stored Z stands in for the encoder's input
            Z, x = encodings.get_many([(episodes[i].room, targets[i], envs.envs[i].state_index) for i in active]), {}
        logits, _, h = act_step(model, x, one_hot_actions(prev[rows]).to(device), h,
                                None if Z is None else Z.to(device))
        for x, hx in zip(hidden, h):
            x[:, rows.to(x.device)] = hx
        chosen = _choose(logits, generator, greedy)
        ex = np.array([envs.envs[i].optimal_action() for i in active], np.int64)
        if expert_p > 0:
            follow = torch.rand(len(active), generator=generator) < expert_p
            chosen = torch.where(follow, torch.as_tensor(ex), chosen)
        still = []
        for j, i in enumerate(active):
            env, a = envs.envs[i], int(chosen[j])
            states[t, i], expert[t, i], actions[t, i], valid[t, i] = env.state_index, ex[j], a, True
            obs, reward, terminated, truncated, info = env.step(a)
            rewards[t, i] = reward
            current[i] = obs
            if terminated or truncated:
                success[i], cut[i] = bool(info["success"]), bool(truncated and not terminated)
            else:
                still.append(i)
        prev[rows] = chosen
        active = np.array(still, np.int64)
    bootstrap = np.zeros(k, np.float32)
    if cut.any():  # the step limit cut these episodes: their return continues with V(s_T)
        rows_np = np.flatnonzero(cut)
        rows = torch.as_tensor(rows_np)
        batch = stack([current[i] for i in rows_np], names)
        h = tuple(x[:, rows.to(x.device)] for x in hidden)
        _, value, _ = act_step(model, obs_to_tensors(batch, names, device), one_hot_actions(prev[rows]).to(device), h)
        bootstrap[rows_np] = value[:, 0].float().cpu().numpy()
    used = int(valid.any(1).sum())
    return Rollout({n: v[:used] for n, v in buf.items()}, actions[:used], expert[:used], states[:used],
                   rewards[:used], valid[:used], bootstrap, list(episodes), success)


# --- learning pass --------------------------------------------------------------------------------------
def previous_actions(actions: np.ndarray) -> Tensor:
    """Taken actions ``[T, K]`` (-1 = none) -> one-hot previous actions ``[T, K, 6]`` (zeros at t = 0)."""
    prev = np.full_like(actions, -1)
    prev[1:] = actions[:-1]
    return one_hot_actions(torch.as_tensor(prev))


def valid_observations(obs: Mapping[str, np.ndarray], valid: np.ndarray, names: Sequence[str],
                       device: torch.device | None = None) -> dict[str, Tensor]:
    """The valid frames of ``[T, K, ...]`` observations, flattened in (t, k) order, as model tensors."""
    return obs_to_tensors({k: v[valid] for k, v in obs.items()}, names, device)


def _visual(visual: nn.Module, obs: Mapping[str, Tensor], prev: Tensor, chunk: int) -> Tensor:
    """``visual(obs, prev)``; beyond ``chunk`` frames, in checkpointed chunks of ``chunk`` frames.

    A checkpointed chunk keeps only its inputs and recomputes its forward pass during the backward
    (with the same dropout masks: the RNG state is replayed), so the learning pass holds one
    chunk's activations (about 10 MB per ACRG frame) instead of the whole rollout's, for one more
    forward pass of the visual part.
    """
    n = len(prev)
    if not chunk or n <= chunk or not torch.is_grad_enabled():
        return visual(obs, prev)
    parts = [checkpoint(visual, {k: v[a:a + chunk] for k, v in obs.items()}, prev[a:a + chunk], use_reentrant=False)
             for a in range(0, n, chunk)]
    return torch.cat(parts)


def sequence_forward(model: nn.Module, obs: Mapping[str, Tensor] | None, prev: Tensor, valid: Tensor, chunk: int = 0,
                     Z: Tensor | None = None) -> tuple[Tensor, Tensor]:
    """Logits ``[T, K, 6]`` and values ``[T, K]`` of ``K`` episodes that start at ``t = 0``, in one pass.

    Args:
        model: a :class:`~agents.methods.base.NavigationModel` (its visual part runs on the valid
            frames only, its LSTM once over the padded ``[T, K]``) or any model with
            ``forward_sequence`` (the observations are padded for it).
        obs: the valid frames, ``[N, ...]`` in (t, k) order (:func:`valid_observations`).
        prev: one-hot previous actions ``[T, K, 6]``.
        valid: bool ``[T, K]``.
        chunk: bound the visual part's activations to this many frames (:func:`_visual`; 0: no bound).
        Z: the valid frames' stored encoder outputs ``[N, encoding_dim]``, in place of ``obs`` (a frozen
            encoder: only the action token and the policy run).
    """
    t, k = valid.shape
    flat = valid.reshape(-1).nonzero()[:, 0]
    hidden = model.initial_state(k, prev.device)
    if isinstance(model, NavigationModel):
        prev_valid = prev.reshape(t * k, -1)[flat]
        x_valid = (_visual(model.visual, obs, prev_valid, chunk) if Z is None
                   else model.visual.with_action(Z, prev_valid))
        x = x_valid.new_zeros(t * k, x_valid.shape[1]).index_copy(0, flat, x_valid).reshape(t, k, -1)
        logits, value, _ = model.policy.forward_sequence(x, hidden)
    else:
        padded = {n: v.new_zeros(t * k, *v.shape[1:]).index_copy(0, flat, v).reshape(t, k, *v.shape[1:])
                  for n, v in obs.items()}
        logits, value, _ = model.forward_sequence(padded, prev, hidden)
    return logits, value[..., 0]
