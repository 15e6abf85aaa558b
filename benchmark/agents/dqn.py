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

**Several environments** (``num_envs`` > 1, the ``fast`` preset): the loop below steps ``num_envs`` envs in
lock-step. Each round draws every env's epsilon-greedy choice from the one generator (in env order), evaluates the
greedy ones in one batched forward pass (the Q network's cost per observation falls ~5x from batch 1 to 8), then
runs the single-env body for env 0, 1, ... in turn: step, n-step queue, update when due, episode end. With one env
this is exactly the single-env loop (same draws, same bytes as before the vector path existed); with N, env ``i``
is seeded ``seed + ENV_SEED_STRIDE * i``, so a run is byte-reproducible for a given (seed, num_envs, torch_threads).
``fast_kernels`` adds the update's measured speed-ups (NHWC after the first convolution, fused Adam, foreach
clipping): equal to float32 noise, not bit-equal, hence opt-in.
"""

from __future__ import annotations

import collections
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from benchmark.agents.bookkeeping import (
    ENV_SEED_STRIDE,
    Bookkeeping,
    env_seed,
    linear_schedule,
    stack_observations,
)
from benchmark.agents.config import AgentConfigError, DQNConfig
from benchmark.agents.curriculum import Curriculum
from benchmark.agents.folder import (
    interrupted,
    load_checkpoint,
    prepare_folder,
    save_torch,
    set_learning_rate,
    stop_on_sigterm,
)
from benchmark.agents.networks import DQNNetwork, batch_to_tensors, init_parameters, to_tensor, use_fast_kernels
from benchmark.agents.replay import ReplayBuffer
from benchmark.env import NavEnv, RewardConfig
from scenegen.curriculum import load_curriculum

__all__ = ["ENV_SEED_STRIDE", "env_seed", "stack_observations", "train_dqn"]

def td_update(q_network: DQNNetwork, target_network: DQNNetwork, optimizer: torch.optim.Optimizer,
              buffer: ReplayBuffer, rng: np.random.Generator, config: DQNConfig,
              device: torch.device) -> float:  # fmt: skip
    """One TD update on a minibatch of ``config.batch_size`` drawn with ``rng``; returns the loss (Huber)."""
    b_obs, actions, rewards, discounts, b_next = batch_to_tensors(buffer.sample(config.batch_size, rng), device)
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
    torch.nn.utils.clip_grad_norm_(q_network.parameters(), config.max_grad_norm,
                                   foreach=True if config.fast_kernels else None)  # fmt: skip
    optimizer.step()
    return loss.item()


def train_dqn(config: DQNConfig, out: str | Path, resume: bool = False, progress: bool = True) -> Path:
    """Trains a DQN agent into the folder ``out`` and returns it (layout: :mod:`benchmark.agents`)."""
    out = Path(out)
    if not (isinstance(config.num_envs, int) and config.num_envs >= 1):
        raise AgentConfigError(f"--num-envs {config.num_envs!r} must be an integer >= 1")
    if config.curriculum:  # a bad curriculum is refused before the agent folder exists (it would block the rerun)
        load_curriculum(config.curriculum)
    resuming = prepare_folder(out, config, resume)
    torch.set_num_threads(config.torch_threads)
    device = torch.device(config.device)
    rng = np.random.default_rng(config.seed)
    generator = torch.Generator().manual_seed(config.seed)

    rewards = RewardConfig(config.reward_step, config.reward_success, config.reward_nav, config.reward_collision,
                           config.reward_progress)

    def make_env(suite: str, scene: str, index: int = 0) -> NavEnv:
        return NavEnv(suite, scene, observation=config.observation, action="dqn", max_steps=config.max_steps,
                      seed=env_seed(config.seed, index), reward=rewards)  # fmt: skip

    envs = [make_env(config.suite, config.scene, i) for i in range(config.num_envs)]
    env = envs[0]
    curriculum = Curriculum(config, out, make_env, rng) if config.curriculum else None
    train_key = (env.suite.name, env.suite_scene.id)
    if curriculum is not None:
        envs = curriculum.start(envs)
    q_network = init_parameters(DQNNetwork(config.observation, env.observation_space), generator).to(device)
    target_network = DQNNetwork(config.observation, env.observation_space).to(device)
    target_network.load_state_dict(q_network.state_dict())
    fast = {"fused": True} if config.fast_kernels else {}
    if config.fast_kernels:
        use_fast_kernels(q_network)
        use_fast_kernels(target_network)
    optimizer = torch.optim.Adam(q_network.parameters(), lr=config.learning_rate, **fast)
    # The step budget bounds the buffer: transitions never outnumber steps.
    budget = config.total_steps if config.episodes is None else config.episodes * config.max_steps
    buffer = ReplayBuffer(min(config.buffer_size, budget), env.observation_space, (), np.int64)
    run = Bookkeeping(config, out, envs, rng, budget, "eps", env.map)  # visits: the config's scene
    if resuming:
        state = load_checkpoint(out / "checkpoints" / "latest.pt")
        q_network.load_state_dict(state["q"])
        target_network.load_state_dict(state["target"])
        optimizer.load_state_dict(state["optimizer"])
        for group in optimizer.param_groups:
            group.update(fast)  # a loaded state sets `fused` back to its default
        set_learning_rate(optimizer, config.learning_rate)
        if curriculum is not None:
            curriculum.restore(state["episode"], state.get("curriculum"), envs)
        run.restore(state)
        buffer.load(out / "checkpoints" / "latest_replay.npz")

    def checkpoint() -> None:
        state = {"q": q_network.state_dict(), "target": target_network.state_dict(),
                 "optimizer": optimizer.state_dict(), **run.state()}  # fmt: skip
        if curriculum is not None:
            state["curriculum"] = curriculum.state()
        run.save_checkpoint(state, {"q": state["q"]}, buffer)

    observations = run.start(resuming, progress, config.seed)
    pending: list[collections.deque[tuple[object, int, float]]] = [collections.deque() for _ in envs]
    with stop_on_sigterm():
        while not run.done() and not interrupted(run.bar):
            # Epsilon-greedy actions of every env, epsilon decaying linearly over exploration_fraction of the
            # budget: the draws in env order, then one forward pass for the envs that act greedily.
            epsilons = run.schedule(config.start_epsilon, config.end_epsilon, config.exploration_fraction)
            actions: list[int | None] = []
            for i in range(len(envs)):
                actions.append(int(rng.integers(env.action_space.n)) if rng.random() < epsilons[i] else None)
            greedy = [i for i, a in enumerate(actions) if a is None]
            if greedy:
                with torch.no_grad():
                    batch = to_tensor(stack_observations([observations[i] for i in greedy]), device)
                    best = q_network(batch).argmax(dim=1).tolist()
                for i, a in zip(greedy, best, strict=True):
                    actions[i] = int(a)

            for i, env in enumerate(envs):
                if run.done():
                    break
                obs, action, epsilon = observations[i], actions[i], epsilons[i]
                next_obs, reward, terminated, truncated, info = env.step(action)
                # a curriculum visits other scenes too: only the training scene's steps count as visits
                run.step(i, reward, info, visit=(env.suite.name, env.suite_scene.id) == train_key)

                # n-step returns: a transition leaves the queue once n rewards are known, or at the episode's end
                # (bootstrapping from the final observation on a timeout, not on success or collision).
                queue = pending[i]
                queue.append((obs, action, reward))
                while len(queue) == config.n_step or (queue and (terminated or truncated)):
                    ret = sum(r * config.gamma**k for k, (_, _, r) in enumerate(queue))
                    discount = 0.0 if terminated else config.gamma ** len(queue)
                    first_obs, first_action, _ = queue.popleft()
                    buffer.add(first_obs, first_action, ret, discount, next_obs)
                observations[i] = next_obs

                # One TD update every train_frequency steps once learning has started.
                if run.global_step > config.learning_starts and run.global_step % config.train_frequency == 0:
                    if config.learning_rate_end is not None:
                        set_learning_rate(optimizer, linear_schedule(config.learning_rate, config.learning_rate_end,
                                                                     run.budget, run.global_step))  # fmt: skip
                    run.losses.append(td_update(q_network, target_network, optimizer, buffer, rng, config, device))
                if run.global_step % config.target_update_every == 0:
                    target_network.load_state_dict(q_network.state_dict())

                if terminated or truncated:
                    run.end_episode(i, info, epsilon)
                    if curriculum is not None:
                        env = envs[i] = curriculum.next_env(run.episode, info["outcome"] == "success", i)
                    observations[i], _ = env.reset()
                    if run.checkpoint_due():
                        checkpoint()

    checkpoint()
    save_torch({"q": q_network.state_dict()}, out / "model.pt")
    run.close()
    if curriculum is not None:
        curriculum.close()
    return out
