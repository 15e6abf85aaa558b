"""Local-map TD3 training (paper Sec. IV, Table I), CleanRL-style: one function that reads top to bottom.

    from benchmark.agents.config import TD3Config
    from benchmark.agents.td3 import train_td3
    train_td3(TD3Config(scene="a", total_steps=300_000), "data/agents/td3-a")

Twin critics on (M, M_a) (the paper's fused action map) for ``local_map``, clipped double-Q targets with
target policy smoothing, delayed actor and soft target updates. Exploration is Gaussian noise on the actor's
action whose std decays linearly from ``start_noise`` to ``end_noise`` (fractions of each action's half range:
0.125 m/s for v, 1 rad/s for w), preceded by ``learning_starts`` uniform random actions. Training uses the env's
random episodes. Randomness, checkpoints and ``resume`` as in :mod:`benchmark.agents.dqn`, and so are several
envs in lock-step (``num_envs``: every env's exploration draws in env order, one batched actor pass, then the
single-env body per env; one env is the single-env loop) and the opt-in ``fast_kernels`` (NHWC after the first
convolution of every network, fused Adam, the actor's step through :meth:`TD3Critic.linear_in_action`) and
``curriculum`` (:mod:`benchmark.agents.curriculum`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F

from benchmark.agents.bookkeeping import Bookkeeping, env_seed, stack_observations
from benchmark.agents.config import AgentConfigError, TD3Config
from benchmark.agents.curriculum import Curriculum
from benchmark.agents.folder import (
    interrupted,
    load_checkpoint,
    prepare_folder,
    save_torch,
    set_learning_rate,
    stop_on_sigterm,
)
from benchmark.agents.networks import (
    TD3Actor,
    TD3Critic,
    batch_to_tensors,
    init_parameters,
    scale_action,
    to_tensor,
    use_fast_kernels,
)
from benchmark.agents.replay import ReplayBuffer
from benchmark.env import TD3_HIGH, TD3_LOW, NavEnv, RewardConfig
from benchmark.observations import local_map_action
from scenegen.curriculum import load_curriculum

__all__ = ["train_td3"]


def train_td3(config: TD3Config, out: str | Path, resume: bool = False, progress: bool = True) -> Path:
    """Trains a TD3 agent into the folder ``out`` and returns it (layout: :mod:`benchmark.agents`)."""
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
    low, high = TD3_LOW.astype(np.float32), TD3_HIGH.astype(np.float32)
    half_range = (high - low) / 2.0
    half_range_t = torch.as_tensor(half_range, device=device)
    low_t, high_t = torch.as_tensor(low, device=device), torch.as_tensor(high, device=device)

    reward_config = RewardConfig(config.reward_step, config.reward_success, config.reward_nav, config.reward_collision,
                           config.reward_progress)

    def make_env(suite: str, scene: str, index: int = 0) -> NavEnv:
        return NavEnv(suite, scene, observation=config.observation, action="td3", max_steps=config.max_steps,
                      seed=env_seed(config.seed, index), reward=reward_config)  # fmt: skip

    envs = [make_env(config.suite, config.scene, i) for i in range(config.num_envs)]
    env = envs[0]
    curriculum = Curriculum(config, out, make_env, rng) if config.curriculum else None
    train_key = (env.suite.name, env.suite_scene.id)
    if curriculum is not None:
        envs = curriculum.start(envs)
    space = env.observation_space
    actor = init_parameters(TD3Actor(config.observation, space), generator).to(device)
    critic1 = init_parameters(TD3Critic(config.observation, space), generator).to(device)
    critic2 = init_parameters(TD3Critic(config.observation, space), generator).to(device)
    actor_target = TD3Actor(config.observation, space).to(device)
    critic1_target = TD3Critic(config.observation, space).to(device)
    critic2_target = TD3Critic(config.observation, space).to(device)
    actor_target.load_state_dict(actor.state_dict())
    critic1_target.load_state_dict(critic1.state_dict())
    critic2_target.load_state_dict(critic2.state_dict())
    fast = {"fused": True} if config.fast_kernels else {}
    if config.fast_kernels:
        for net in (actor, critic1, critic2, actor_target, critic1_target, critic2_target):
            use_fast_kernels(net)
    actor_optimizer = torch.optim.Adam(actor.parameters(), lr=config.actor_learning_rate, **fast)
    critic_optimizer = torch.optim.Adam(
        list(critic1.parameters()) + list(critic2.parameters()), lr=config.critic_learning_rate, **fast
    )
    budget = config.total_steps if config.episodes is None else config.episodes * config.max_steps
    buffer = ReplayBuffer(min(config.buffer_size, budget), space, (2,), np.float32)
    run = Bookkeeping(config, out, envs, rng, budget, "noise", env.map)  # visits: the config's scene
    modules = {
        "actor": actor, "critic1": critic1, "critic2": critic2, "actor_target": actor_target,
        "critic1_target": critic1_target, "critic2_target": critic2_target,
        "actor_optimizer": actor_optimizer, "critic_optimizer": critic_optimizer,
    }  # fmt: skip
    fused = critic1.fused
    sources = [p for net in (actor, critic1, critic2) for p in net.parameters()]
    targets = [p for net in (actor_target, critic1_target, critic2_target) for p in net.parameters()]
    updates = 0
    if resuming:
        state = load_checkpoint(out / "checkpoints" / "latest.pt")
        for name, module in modules.items():
            module.load_state_dict(state[name])
        for optimizer in (actor_optimizer, critic_optimizer):
            for group in optimizer.param_groups:
                group.update(fast)  # a loaded state sets `fused` back to its default
        set_learning_rate(actor_optimizer, config.actor_learning_rate)
        set_learning_rate(critic_optimizer, config.critic_learning_rate)
        if curriculum is not None:
            curriculum.restore(state["episode"], state.get("curriculum"), envs)
        run.restore(state)
        updates = state["updates"]
        buffer.load(out / "checkpoints" / "latest_replay.npz")

    def checkpoint() -> None:
        state = {**{name: module.state_dict() for name, module in modules.items()}, **run.state(), "updates": updates}
        if curriculum is not None:
            state["curriculum"] = curriculum.state()
        run.save_checkpoint(state, {"actor": state["actor"], "critic1": state["critic1"], "critic2": state["critic2"]},
                            buffer)  # fmt: skip

    observations = run.start(resuming, progress, config.seed)
    with stop_on_sigterm():
        while not run.done() and not interrupted(run.bar):
            # Uniform random actions first, then the actor plus decaying Gaussian noise, clipped to the box: every
            # env's draws in env order, then one actor pass for the envs past the random phase.
            noises = run.schedule(config.start_noise, config.end_noise, config.exploration_fraction)
            actions: list[np.ndarray | None] = []
            draws: dict[int, np.ndarray] = {}
            for i in range(len(envs)):
                if run.global_step + i < config.learning_starts:
                    actions.append(rng.uniform(low, high).astype(np.float32))
                else:
                    actions.append(None)
                    draws[i] = rng.normal(0.0, noises[i] * half_range)
            if draws:
                with torch.no_grad():
                    batch = to_tensor(stack_observations([observations[i] for i in draws]), device)
                    greedy = actor(batch).cpu().numpy()
                for row, (i, draw) in enumerate(draws.items()):
                    actions[i] = np.clip(greedy[row] + draw, low, high).astype(np.float32)

            for i, env in enumerate(envs):
                if run.done():
                    break
                obs, action, noise = observations[i], actions[i], noises[i]
                next_obs, reward, terminated, truncated, info = env.step(action)
                # a curriculum visits other scenes too: only the training scene's steps count as visits
                run.step(i, reward, info, visit=(env.suite.name, env.suite_scene.id) == train_key)
                buffer.add(obs, action, reward, 0.0 if terminated else config.gamma, next_obs)
                observations[i] = next_obs

                # Critic update every train_frequency steps; actor and targets every policy_delay critic updates.
                if run.global_step > config.learning_starts and run.global_step % config.train_frequency == 0:
                    b_obs, b_actions, rewards, discounts, b_next = batch_to_tensors(
                        buffer.sample(config.batch_size, rng), device
                    )
                    with torch.no_grad():
                        smoothing = torch.as_tensor(
                            rng.normal(0.0, config.policy_noise, size=(len(b_actions), 2)), device=device
                        )
                        smoothing = smoothing.float().clamp(-config.noise_clip, config.noise_clip) * half_range_t
                        next_actions = torch.maximum(torch.minimum(actor_target(b_next) + smoothing, high_t), low_t)
                        if fused:  # one fusion of (M, M_a) serves both critics: the same numbers, computed once
                            fused_next = local_map_action(b_next, next_actions)
                            next_q = torch.min(critic1_target.on_fused(fused_next), critic2_target.on_fused(fused_next))
                        else:
                            next_q = torch.min(critic1_target(b_next, next_actions),
                                               critic2_target(b_next, next_actions))  # fmt: skip
                        td_target = rewards + discounts * next_q
                    if fused:
                        fused_now = local_map_action(b_obs, b_actions)
                        q1, q2 = critic1.on_fused(fused_now), critic2.on_fused(fused_now)
                    else:
                        q1, q2 = critic1(b_obs, b_actions), critic2(b_obs, b_actions)
                    critic_loss = F.mse_loss(q1, td_target) + F.mse_loss(q2, td_target)
                    critic_optimizer.zero_grad()
                    critic_loss.backward()
                    critic_optimizer.step()
                    run.losses.append(critic_loss.item())
                    updates += 1
                    if updates % config.policy_delay == 0:
                        # The critic is frozen for the actor's step: its weight gradients were computed and then
                        # zeroed before the next critic step anyway (same numbers, less work).
                        critic1.requires_grad_(False)
                        preactivation = actor.preactivation(b_obs)
                        proposed = scale_action(torch.tanh(preactivation))
                        if fused and config.fast_kernels:
                            actor_loss = -critic1.linear_in_action(b_obs, proposed).mean()
                        else:
                            actor_loss = -critic1(b_obs, proposed).mean()
                        if config.actor_preactivation_penalty:
                            actor_loss = actor_loss + config.actor_preactivation_penalty * preactivation.square().mean()
                        actor_optimizer.zero_grad()
                        actor_loss.backward()
                        actor_optimizer.step()
                        critic1.requires_grad_(True)
                        with torch.no_grad():  # soft target updates, one fused call per list
                            torch._foreach_mul_(targets, 1.0 - config.tau)
                            torch._foreach_add_(targets, sources, alpha=config.tau)

                if terminated or truncated:
                    run.end_episode(i, info, noise)
                    if curriculum is not None:
                        env = envs[i] = curriculum.next_env(run.episode, info["outcome"] == "success", i)
                    observations[i], _ = env.reset()
                    if run.checkpoint_due():
                        checkpoint()

    checkpoint()
    save_torch({"actor": actor.state_dict(), "critic1": critic1.state_dict(), "critic2": critic2.state_dict()},
               out / "model.pt")  # fmt: skip
    run.close()
    if curriculum is not None:
        curriculum.close()
    return out
