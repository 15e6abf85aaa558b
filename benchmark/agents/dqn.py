"""Local-map DQN training (paper Sec. IV, Table I), CleanRL-style: one function that reads top to bottom.

    from benchmark.agents.config import DQNConfig
    from benchmark.agents.dqn import train_dqn
    train_dqn(DQNConfig(scene="a", total_steps=300_000), "data/agents/dqn-a")

Training uses the env's random episodes (drawn from ``seed``), never the suite's fixed test episodes.
Randomness comes from one ``numpy.random.Generator`` (epsilon-greedy, minibatches) and one ``torch.Generator``
(weights), both built from ``config.seed``, plus the env's own generator seeded with it. Checkpoints are taken at
the first episode end after each ``checkpoint_every`` steps; ``resume=True`` restores the networks, optimiser,
generators, visit grid and the replay buffer from ``checkpoints/latest.pt`` and ``latest_replay.npz``, and
continues the curve from that episode (a resumed run starts a fresh episode). SIGTERM or Ctrl-C stops the run
at the next step and still writes the checkpoint, ``model.pt`` and ``visits.npy``.
"""

from __future__ import annotations

import collections
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from tqdm import tqdm

from benchmark.agents.config import DQNConfig
from benchmark.agents.curriculum import Curriculum
from benchmark.agents.folder import (
    Curve,
    interrupted,
    load_checkpoint,
    prepare_folder,
    save_torch,
    set_learning_rate,
    stop_on_sigterm,
)
from benchmark.agents.networks import DQNNetwork, batch_to_tensors, init_parameters, to_tensor
from benchmark.agents.replay import ReplayBuffer
from benchmark.agents.visits import VisitGrid
from benchmark.env import NavEnv, RewardConfig
from scenegen.curriculum import load_curriculum

__all__ = ["train_dqn"]


def linear_schedule(start: float, end: float, duration: float, t: int) -> float:
    """Linear interpolation from ``start`` to ``end`` over ``duration`` steps, then ``end``."""
    slope = (end - start) / max(duration, 1.0)
    return max(slope * t + start, end) if end <= start else min(slope * t + start, end)


def train_dqn(config: DQNConfig, out: str | Path, resume: bool = False, progress: bool = True) -> Path:
    """Trains a DQN agent into the folder ``out`` and returns it (layout: :mod:`benchmark.agents`)."""
    out = Path(out)
    if config.curriculum:  # a bad curriculum is refused before the agent folder exists (it would block the rerun)
        load_curriculum(config.curriculum)
    resuming = prepare_folder(out, config, resume)
    torch.set_num_threads(config.torch_threads)
    device = torch.device(config.device)
    rng = np.random.default_rng(config.seed)
    generator = torch.Generator().manual_seed(config.seed)

    rewards = RewardConfig(config.reward_step, config.reward_success, config.reward_nav, config.reward_collision)

    def make_env(suite: str, scene: str) -> NavEnv:
        return NavEnv(suite, scene, observation=config.observation, action="dqn", max_steps=config.max_steps,
                      seed=config.seed, reward=rewards)  # fmt: skip

    env = make_env(config.suite, config.scene)
    curriculum = Curriculum(config, out, make_env, rng) if config.curriculum else None
    train_key = (env.suite.name, env.suite_scene.id)
    q_network = init_parameters(DQNNetwork(config.observation, env.observation_space), generator).to(device)
    target_network = DQNNetwork(config.observation, env.observation_space).to(device)
    target_network.load_state_dict(q_network.state_dict())
    optimizer = torch.optim.Adam(q_network.parameters(), lr=config.learning_rate)
    # The step budget bounds the buffer: transitions never outnumber steps.
    budget = config.total_steps if config.episodes is None else config.episodes * config.max_steps
    buffer = ReplayBuffer(min(config.buffer_size, budget), env.observation_space, (), np.int64)
    visits = VisitGrid(env.suite_scene.map().grid.shape, env.suite_scene.map().resolution)
    outcomes: collections.deque[bool] = collections.deque(maxlen=config.rolling_window)
    global_step, episode = 0, 0
    if resuming:
        state = load_checkpoint(out / "checkpoints" / "latest.pt")
        q_network.load_state_dict(state["q"])
        target_network.load_state_dict(state["target"])
        optimizer.load_state_dict(state["optimizer"])
        set_learning_rate(optimizer, config.learning_rate)
        rng.bit_generator.state = state["rng"]
        env.np_random.bit_generator.state = state["env_rng"]
        visits.counts[:] = np.asarray(state["visits"])  # a tensor (a numpy array in older checkpoints)
        outcomes.extend(state["outcomes"])
        global_step, episode = state["global_step"], state["episode"]
        buffer.load(out / "checkpoints" / "latest_replay.npz")
    curve = Curve(out / "curve.csv", resuming, episode)

    def checkpoint() -> None:
        state = {
            "q": q_network.state_dict(),
            "target": target_network.state_dict(),
            "optimizer": optimizer.state_dict(),
            "rng": rng.bit_generator.state,
            "env_rng": env.np_random.bit_generator.state,
            "visits": torch.from_numpy(visits.counts.copy()),
            "outcomes": list(outcomes),
            "global_step": global_step,
            "episode": episode,
        }
        # A step checkpoint carries the visit grid so far: `train select` ships it with the chosen weights.
        step_state = {"q": state["q"], "global_step": global_step, "visits": torch.from_numpy(visits.counts.copy())}
        save_torch(step_state, out / "checkpoints" / f"step_{global_step:08d}.pt")
        buffer.save(out / "checkpoints" / "latest_replay.npz")
        save_torch(state, out / "checkpoints" / "latest.pt")

    def done() -> bool:
        return global_step >= config.total_steps if config.episodes is None else episode >= config.episodes

    bar = tqdm(total=budget if config.episodes is None else config.episodes, disable=not progress, mininterval=2.0)
    bar.update(global_step if config.episodes is None else episode)
    obs, _ = env.reset(seed=None if resuming else config.seed)
    pending: collections.deque[tuple[object, int, float]] = collections.deque()
    episode_return, episode_steps, losses = 0.0, 0, []
    next_checkpoint = (global_step // config.checkpoint_every + 1) * config.checkpoint_every
    with stop_on_sigterm():
        while not done() and not interrupted(bar):
            # Epsilon-greedy action, epsilon decaying linearly over exploration_fraction of the budget.
            epsilon = linear_schedule(
                config.start_epsilon, config.end_epsilon, config.exploration_fraction * budget, global_step
            )
            if rng.random() < epsilon:
                action = int(rng.integers(env.action_space.n))
            else:
                with torch.no_grad():
                    obs_t = to_tensor(obs, device)
                    obs_t = {k: v[None] for k, v in obs_t.items()} if isinstance(obs_t, dict) else obs_t[None]
                    action = int(q_network(obs_t).argmax(dim=1).item())

            next_obs, reward, terminated, truncated, info = env.step(action)
            global_step += 1
            episode_steps += 1
            episode_return += reward
            if (env.suite.name, env.suite_scene.id) == train_key:  # a curriculum visits other scenes too
                visits.add(*info["pose"][:2])
            if config.episodes is None:
                bar.update(1)

            # n-step returns: a transition leaves the queue once n rewards are known, or at the episode's end
            # (bootstrapping from the final observation on a timeout, not on success or collision).
            pending.append((obs, action, reward))
            while len(pending) == config.n_step or (pending and (terminated or truncated)):
                ret = sum(r * config.gamma**i for i, (_, _, r) in enumerate(pending))
                discount = 0.0 if terminated else config.gamma ** len(pending)
                first_obs, first_action, _ = pending.popleft()
                buffer.add(first_obs, first_action, ret, discount, next_obs)
            obs = next_obs

            # One TD update every train_frequency steps once learning has started.
            if global_step > config.learning_starts and global_step % config.train_frequency == 0:
                b_obs, actions, rewards, discounts, b_next = batch_to_tensors(
                    buffer.sample(config.batch_size, rng), device
                )
                with torch.no_grad():
                    next_q = target_network(b_next)
                    if config.double_q:
                        best = q_network(b_next).argmax(dim=1, keepdim=True)
                        next_value = next_q.gather(1, best).squeeze(1)
                    else:
                        next_value = next_q.max(dim=1).values
                    td_target = rewards + discounts * next_value
                q_value = q_network(b_obs).gather(1, actions[:, None]).squeeze(1)
                loss = F.smooth_l1_loss(q_value, td_target)
                optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(q_network.parameters(), config.max_grad_norm)
                optimizer.step()
                losses.append(loss.item())
            if global_step % config.target_update_every == 0:
                target_network.load_state_dict(q_network.state_dict())

            if terminated or truncated:
                outcomes.append(info["outcome"] == "success")
                sr = sum(outcomes) / len(outcomes)
                curve.write_episode(episode, episode_steps, global_step, episode_return, info["outcome"], sr, epsilon,
                                    losses)  # fmt: skip
                episode += 1
                if config.episodes is not None:
                    bar.update(1)
                bar.set_postfix(episode=episode, sr=f"{sr:.2f}", eps=f"{epsilon:.2f}")
                if curriculum is not None:
                    env = curriculum.next_env(episode, info["outcome"] == "success", env)
                obs, _ = env.reset()
                episode_return, episode_steps, losses = 0.0, 0, []
                if global_step >= next_checkpoint:
                    checkpoint()
                    next_checkpoint = (global_step // config.checkpoint_every + 1) * config.checkpoint_every

    checkpoint()
    save_torch({"q": q_network.state_dict()}, out / "model.pt")
    visits.save(out / "visits.npy")
    curve.close()
    bar.close()
    env.close()
    if curriculum is not None:
        curriculum.close()
    return out
