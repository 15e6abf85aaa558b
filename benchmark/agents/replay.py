"""Replay buffer of (obs, action, return, discount, next_obs) transitions with a seeded sampler.

Binary map observations (the local map and the ablation maps, values in {0, 1}) are stored bit-packed
(1,350 bytes per 3 x 60 x 60 map instead of 43,200 as float32), so a buffer of the Table I size fits in memory
and can be saved with a checkpoint; other observations are stored as float32.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from benchmark.agents.config import AgentConfigError

__all__ = ["ReplayBuffer"]


def _is_binary_map(space: gymnasium.spaces.Box) -> bool:
    return len(space.shape) == 3 and bool(np.all(space.low == 0.0) and np.all(space.high == 1.0))


class _Field:
    """Storage of one observation array (bit-packed when it is a binary map)."""

    def __init__(self, space: gymnasium.spaces.Box, capacity: int) -> None:
        self.shape = space.shape
        self.packed = _is_binary_map(space)
        if self.packed:
            width = (int(np.prod(self.shape)) + 7) // 8
            self.data = np.zeros((capacity, width), dtype=np.uint8)
        else:
            self.data = np.zeros((capacity, *self.shape), dtype=np.float32)

    def put(self, index: int, value: np.ndarray) -> None:
        if self.packed:
            flat = np.asarray(value).reshape(-1)
            if np.any((flat != 0) & (flat != 1)):
                raise AgentConfigError("a map observation holds values other than 0 and 1; it cannot be bit-packed")
            self.data[index] = np.packbits(flat.astype(np.uint8))
        else:
            self.data[index] = value

    def get(self, indices: np.ndarray) -> np.ndarray:
        if self.packed:
            count = int(np.prod(self.shape))
            bits = np.unpackbits(self.data[indices], axis=1, count=count)
            return bits.reshape(len(indices), *self.shape).astype(np.float32)
        return self.data[indices]


class ReplayBuffer:
    """Ring buffer of transitions.

    Args:
        capacity: Most transitions kept; the oldest is overwritten first.
        space: Observation space (Box or Dict of Boxes).
        action_shape: Shape of one action (``()`` for DQN, ``(2,)`` for TD3).
        action_dtype: Its dtype.
    """

    def __init__(self, capacity: int, space: gymnasium.Space, action_shape: tuple[int, ...], action_dtype: Any) -> None:
        self.capacity = int(capacity)
        self.keys = tuple(space.spaces) if isinstance(space, gymnasium.spaces.Dict) else None
        spaces = dict(space.spaces) if self.keys is not None else {"": space}
        self.obs = {k: _Field(s, self.capacity) for k, s in spaces.items()}
        self.next_obs = {k: _Field(s, self.capacity) for k, s in spaces.items()}
        self.actions = np.zeros((self.capacity, *action_shape), dtype=action_dtype)
        self.rewards = np.zeros(self.capacity, dtype=np.float32)
        self.discounts = np.zeros(self.capacity, dtype=np.float32)
        self.pos = 0
        self.size = 0

    def __len__(self) -> int:
        return self.size

    def add(self, obs: Any, action: Any, reward: float, discount: float, next_obs: Any) -> None:
        """Stores one transition; ``discount`` is gamma^n, or 0 when the episode terminated."""
        parts = obs if self.keys is not None else {"": obs}
        next_parts = next_obs if self.keys is not None else {"": next_obs}
        for key, field in self.obs.items():
            field.put(self.pos, parts[key])
            self.next_obs[key].put(self.pos, next_parts[key])
        self.actions[self.pos] = action
        self.rewards[self.pos] = reward
        self.discounts[self.pos] = discount
        self.pos = (self.pos + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, batch_size: int, rng: np.random.Generator) -> dict[str, Any]:
        """``batch_size`` transitions drawn uniformly with ``rng``: numpy arrays (obs dicts for Dict spaces)."""
        idx = rng.integers(0, self.size, size=batch_size)

        def gather(fields: dict[str, _Field]) -> Any:
            got = {k: f.get(idx) for k, f in fields.items()}
            return got if self.keys is not None else got[""]

        return {
            "obs": gather(self.obs),
            "actions": self.actions[idx],
            "rewards": self.rewards[idx],
            "discounts": self.discounts[idx],
            "next_obs": gather(self.next_obs),
        }

    def save(self, path: Path) -> None:
        """Writes the filled part to ``path`` (``.npz``)."""
        n = self.size
        arrays = {"pos": np.array(self.pos), "size": np.array(n)}
        for key in self.obs:
            arrays[f"obs/{key}"] = self.obs[key].data[:n]
            arrays[f"next_obs/{key}"] = self.next_obs[key].data[:n]
        arrays.update(actions=self.actions[:n], rewards=self.rewards[:n], discounts=self.discounts[:n])
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez(tmp, **arrays)
        tmp.replace(path)

    def load(self, path: Path) -> None:
        """Restores what :meth:`save` wrote (into a buffer of at least that size).

        Loading a full ring into a larger buffer (a resume with a bigger step budget) unrolls it oldest-first, so
        new transitions go to the free slots instead of overwriting the newest ones.
        """
        with np.load(path) as data:
            n, pos = int(data["size"]), int(data["pos"])
            if n > self.capacity:
                raise AgentConfigError(f"saved replay buffer holds {n} transitions, more than capacity {self.capacity}")
            grows = 0 < n < self.capacity
            order = (np.arange(n) + pos) % n if grows else slice(None)
            for key in self.obs:
                self.obs[key].data[:n] = data[f"obs/{key}"][order]
                self.next_obs[key].data[:n] = data[f"next_obs/{key}"][order]
            self.actions[:n] = data["actions"][order]
            self.rewards[:n] = data["rewards"][order]
            self.discounts[:n] = data["discounts"][order]
            self.pos, self.size = (n if grows else pos % self.capacity), n
