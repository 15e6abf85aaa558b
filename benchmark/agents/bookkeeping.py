"""What the DQN and TD3 training loops keep track of besides the learning itself, in one place: env-step and episode
counters, the rolling outcomes, the visit grid (Eq. 13), each env's return and length, the TD losses of the current
episode, the curve, the progress bar and when the next checkpoint is due, with what of it a checkpoint saves.

The loops stay the CleanRL-style top-to-bottom functions (:mod:`benchmark.agents.dqn`, :mod:`benchmark.agents.td3`);
this only holds their shared state, so that an episode ends, and a run resumes, the same way in both.
"""

from __future__ import annotations

import collections
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from benchmark.agents.config import AgentConfig
from benchmark.agents.folder import Curve, save_torch
from benchmark.agents.replay import ReplayBuffer
from benchmark.agents.visits import VisitGrid
from benchmark.env import NavEnv
from scenegen.mapio import OccupancyMap

__all__ = ["ENV_SEED_STRIDE", "Bookkeeping", "env_seed", "linear_schedule", "stack_observations"]

ENV_SEED_STRIDE = 1_000_003
"""Seed distance between the envs of one run (env ``i`` is seeded ``seed + ENV_SEED_STRIDE * i``; env 0 keeps
the run's seed, so one env is the single-env loop)."""


def linear_schedule(start: float, end: float, duration: float, t: int) -> float:
    """Linear interpolation from ``start`` to ``end`` over ``duration`` steps, then ``end``."""
    slope = (end - start) / max(duration, 1.0)
    return max(slope * t + start, end) if end <= start else min(slope * t + start, end)


def env_seed(seed: int, index: int) -> int:
    """The seed of env ``index`` of a run seeded ``seed``: ``seed + ENV_SEED_STRIDE * index``."""
    return seed + ENV_SEED_STRIDE * index


def stack_observations(observations: list[object]) -> object:
    """N observations -> one batch: arrays stacked to (N, ...), dicts of arrays to dicts of (N, ...)."""
    first = observations[0]
    if isinstance(first, dict):
        return {k: np.stack([o[k] for o in observations]) for k in first}  # type: ignore[index]
    return np.stack(observations)


class Bookkeeping:
    """Counters, outcomes, visits, curve and bar of one training run over ``envs`` (stepped in lock-step).

    Args:
        config: The run's config (``total_steps``/``episodes``, ``rolling_window``, ``checkpoint_every``).
        out: The agent folder (``curve.csv`` goes there).
        envs: The envs (their order is the env slots').
        rng: The run's generator (its state goes into checkpoints).
        budget: Env steps the run may take (the bar's total without an episode budget).
        label: Name of the exploration value in the progress bar (``eps``, ``noise``).
        visit_map: Map of the training scene, which the visit grid counts cells on (a curriculum's envs may
            be elsewhere).
    """

    def __init__(self, config: AgentConfig, out: Path, envs: list[NavEnv], rng: np.random.Generator, budget: int,
                 label: str, visit_map: OccupancyMap) -> None:  # fmt: skip
        self.config, self.out, self.envs, self.rng, self.budget, self.label = config, out, envs, rng, budget, label
        self.visits = VisitGrid(visit_map)
        self.outcomes: collections.deque[bool] = collections.deque(maxlen=config.rolling_window)
        self.global_step, self.episode = 0, 0
        self.returns, self.lengths = [0.0] * len(envs), [0] * len(envs)
        self.losses: list[float] = []

    def restore(self, state: dict[str, Any]) -> None:
        """Takes back what :meth:`state` saved (a ``checkpoints/latest.pt``)."""
        self.rng.bit_generator.state = state["rng"]
        for e, env_rng in zip(self.envs, state.get("env_rngs", [state["env_rng"]]), strict=False):
            e.np_random.bit_generator.state = env_rng
        self.visits.counts[:] = np.asarray(state["visits"])  # a tensor (a numpy array in older checkpoints)
        self.outcomes.extend(state["outcomes"])
        self.global_step, self.episode = state["global_step"], state["episode"]

    def state(self) -> dict[str, Any]:
        """The bookkeeping part of a ``latest.pt``: the generators, visits, outcomes and counters."""
        return {
            "rng": self.rng.bit_generator.state,
            "env_rng": self.envs[0].np_random.bit_generator.state,
            "env_rngs": [e.np_random.bit_generator.state for e in self.envs],
            "visits": self.visits_tensor(),
            "outcomes": list(self.outcomes),
            "global_step": self.global_step,
            "episode": self.episode,
        }

    def save_checkpoint(self, latest: dict[str, Any], weights: dict[str, Any], buffer: ReplayBuffer) -> None:
        """Writes ``checkpoints/step_XXXXXXXX.pt`` (``weights`` and the visit grid so far: ``train select`` ships them
        together), the replay buffer and ``checkpoints/latest.pt`` (``latest``: everything a resume needs)."""
        folder = self.out / "checkpoints"
        step_state = {**weights, "global_step": self.global_step, "visits": self.visits_tensor()}
        save_torch(step_state, folder / f"step_{self.global_step:08d}.pt")
        buffer.save(folder / "latest_replay.npz")
        save_torch(latest, folder / "latest.pt")

    def schedule(self, start: float, end: float, fraction: float) -> list[float]:
        """Each env's exploration value (epsilon, noise std) for its next step: linear from ``start`` to ``end`` over
        ``fraction`` of the budget, env i at step ``global_step + i``."""
        duration = fraction * self.budget
        return [linear_schedule(start, end, duration, self.global_step + i) for i in range(len(self.envs))]

    def visits_tensor(self) -> torch.Tensor:
        """A copy of the visit counts as a tensor (what checkpoints store)."""
        return torch.from_numpy(self.visits.counts.copy())

    def start(self, resuming: bool, progress: bool, seed: int) -> list[Any]:
        """Opens the curve and the bar and resets every env (seeded on a fresh run, continuing the restored
        generators on a resumed one); returns the first observations."""
        config = self.config
        self.curve = Curve(self.out / "curve.csv", resuming, self.episode)
        total = self.budget if config.episodes is None else config.episodes
        self.bar = tqdm(total=total, disable=not progress, mininterval=2.0)
        self.bar.update(self.global_step if config.episodes is None else self.episode)
        self.next_checkpoint = (self.global_step // config.checkpoint_every + 1) * config.checkpoint_every
        return [e.reset(seed=None if resuming else env_seed(seed, i))[0] for i, e in enumerate(self.envs)]

    def done(self) -> bool:
        """The step (or episode) budget is spent."""
        if self.config.episodes is None:
            return self.global_step >= self.config.total_steps
        return self.episode >= self.config.episodes

    def step(self, i: int, reward: float, info: dict[str, Any], visit: bool = True) -> None:
        """Counts one step of env ``i``; ``visit``: the step is in the training scene (counts in the visit grid)."""
        self.global_step += 1
        self.lengths[i] += 1
        self.returns[i] += reward
        if visit:
            self.visits.add(*info["pose"][:2])
        if self.config.episodes is None:
            self.bar.update(1)

    def end_episode(self, i: int, info: dict[str, Any], exploration: float) -> None:
        """Records the episode env ``i`` just ended (outcome, curve row, bar) and clears its return and length and
        the losses; the caller then resets the env."""
        self.outcomes.append(info["outcome"] == "success")
        sr = sum(self.outcomes) / len(self.outcomes)
        self.curve.write_episode(self.episode, self.lengths[i], self.global_step, self.returns[i], info["outcome"], sr,
                                 exploration, self.losses)  # fmt: skip
        self.episode += 1
        if self.config.episodes is not None:
            self.bar.update(1)
        self.bar.set_postfix(episode=self.episode, sr=f"{sr:.2f}", **{self.label: f"{exploration:.2f}"})
        self.returns[i], self.lengths[i], self.losses = 0.0, 0, []

    def checkpoint_due(self) -> bool:
        """Whether a periodic checkpoint is due now (called at episode ends); moves the next one on if so."""
        if self.global_step < self.next_checkpoint:
            return False
        every = self.config.checkpoint_every
        self.next_checkpoint = (self.global_step // every + 1) * every
        return True

    def close(self) -> None:
        """Saves the visit grid, closes the curve, the bar and the envs."""
        self.visits.save(self.out / "visits.npy")
        self.curve.close()
        self.bar.close()
        for e in self.envs:
            e.close()
