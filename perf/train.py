"""Training throughput on CPU, the vectorised path against today's single-env loop, side by side in one run;
prints one JSON line.

* **Collection** (env step + greedy action of the local-map Q network + replay insert): one env acting with a
  batch-1 forward pass (the single-env loop) against ``--envs`` envs in lock-step acting with one batched pass.
* **Updates** (:func:`benchmark.agents.dqn.td_update`, minibatch 64, Table I): plain against the fast kernels, on
  one and two torch threads, interleaved in rounds so that a busy machine slows both alike; medians.
* **End to end**: :func:`benchmark.agents.dqn.train_dqn` for ``--train-steps`` env steps with the same number of
  gradient updates per env step (Table I: one per 4 steps, batch 64, 1-step targets), today's loop (one env, one
  thread) against the new path (``--envs`` envs, fast kernels, two threads); ``end_to_end_speedup`` is the ratio of
  their steps/s. Both include the same set-up (envs, networks), which is small next to the loop.

With ``--td3``, the TD3 critic update rate on one and two threads is measured too.

    .venv/bin/python perf/train.py [--steps 1000] [--updates 60] [--envs 8] [--train-steps 8000] [--td3]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import tempfile
import time
from pathlib import Path

# perf/scenegen.py is named like the package: keep this folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np
import torch
import torch.nn.functional as F

from benchmark.agents.config import DQNConfig
from benchmark.agents.dqn import stack_observations, td_update, train_dqn
from benchmark.agents.networks import DQNNetwork, TD3Actor, TD3Critic, init_parameters, to_tensor, use_fast_kernels
from benchmark.agents.replay import ReplayBuffer
from benchmark.env import NavEnv


def collect(env: NavEnv, act, buffer: ReplayBuffer, steps: int) -> float:
    """Env steps/s of a collection loop that acts with ``act(obs)`` and stores each transition."""
    obs, _ = env.reset(seed=0)
    start = time.perf_counter()
    for _ in range(steps):
        with torch.no_grad():
            action = act(to_tensor(obs)[None])
        next_obs, reward, terminated, truncated, _ = env.step(action)
        buffer.add(obs, action, reward, 0.0 if terminated else 0.99, next_obs)
        obs = next_obs
        if terminated or truncated:
            obs, _ = env.reset()
    return steps / (time.perf_counter() - start)


def timed(update, count: int) -> float:
    update()  # warm-up
    start = time.perf_counter()
    for _ in range(count):
        update()
    return count / (time.perf_counter() - start)


def collect_vector(envs: list[NavEnv], q: DQNNetwork, buffer: ReplayBuffer, steps: int) -> float:
    """Env steps/s of lock-step collection: one batched greedy forward pass per round for all envs."""
    observations = [e.reset(seed=i)[0] for i, e in enumerate(envs)]
    start = time.perf_counter()
    done = 0
    while done < steps:
        with torch.no_grad():
            actions = q(to_tensor(stack_observations(observations))).argmax(1).tolist()
        for i, env in enumerate(envs):
            next_obs, reward, terminated, truncated, _ = env.step(actions[i])
            buffer.add(observations[i], actions[i], reward, 0.0 if terminated else 0.99, next_obs)
            observations[i] = env.reset()[0] if terminated or truncated else next_obs
        done += len(envs)
    return done / (time.perf_counter() - start)


def interleaved(updates: dict[str, tuple[int, object]], count: int, rounds: int = 6) -> dict[str, float]:
    """Updates/s of each ``name -> (threads, update)``, median over ``rounds`` interleaved rounds."""
    rates: dict[str, list[float]] = {k: [] for k in updates}
    for threads, update in updates.values():
        torch.set_num_threads(threads)
        update()  # warm-up
    for _ in range(rounds):
        for name, (threads, update) in updates.items():
            torch.set_num_threads(threads)
            rates[name].append(timed(update, max(count // rounds, 1)))
    torch.set_num_threads(1)
    return {k: float(np.median(v)) for k, v in rates.items()}


def end_to_end(config: DQNConfig, out: Path) -> float:
    """Env steps/s of a whole :func:`train_dqn` run of ``config``."""
    start = time.perf_counter()
    train_dqn(config, out, progress=False)
    return config.total_steps / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=1000, help="collection steps per way")
    parser.add_argument("--updates", type=int, default=60, help="updates per variant")
    parser.add_argument("--envs", type=int, default=8, help="envs of the vectorised path")
    parser.add_argument("--train-steps", type=int, default=8000, help="env steps of each end-to-end run")
    parser.add_argument("--scene", default="a")
    parser.add_argument("--td3", action="store_true", help="also the TD3 critic updates")
    args = parser.parse_args()
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    gen = torch.Generator().manual_seed(0)

    env = NavEnv("paper12-v0", args.scene, action="dqn", max_steps=500, seed=0)
    space = env.observation_space
    q, target = init_parameters(DQNNetwork("local_map", space), gen), DQNNetwork("local_map", space)
    buffer = ReplayBuffer(2 * args.steps + args.envs, space, (), np.int64)
    single_steps = collect(env, lambda o: int(q(o).argmax()), buffer, args.steps)
    env.close()
    envs = [NavEnv("paper12-v0", args.scene, action="dqn", max_steps=500, seed=i) for i in range(args.envs)]
    vector_steps = collect_vector(envs, q, buffer, args.steps)
    for e in envs:
        e.close()

    def make_update(fast: bool):
        config = DQNConfig(fast_kernels=fast)
        net, tgt = DQNNetwork("local_map", space), DQNNetwork("local_map", space)
        net.load_state_dict(q.state_dict())
        tgt.load_state_dict(target.state_dict())
        if fast:
            use_fast_kernels(net)
            use_fast_kernels(tgt)
        opt = torch.optim.Adam(net.parameters(), lr=1e-4, **({"fused": True} if fast else {}))
        return lambda: td_update(net, tgt, opt, buffer, rng, config, torch.device("cpu"))

    variants = {"plain_1": (1, make_update(False)), "fast_1": (1, make_update(True)),
                "plain_2": (2, make_update(False)), "fast_2": (2, make_update(True))}  # fmt: skip
    rates = interleaved(variants, args.updates)

    base = DQNConfig(total_steps=args.train_steps, learning_starts=args.train_steps // 4, max_steps=500,
                     checkpoint_every=10**9, scene=args.scene)  # fmt: skip
    new = dataclasses.replace(base, num_envs=args.envs, fast_kernels=True, torch_threads=2)
    with tempfile.TemporaryDirectory(prefix="scenebench-perf-") as scratch:
        old_rate = end_to_end(base, Path(scratch) / "single")
        new_rate = end_to_end(new, Path(scratch) / "vector")
        torch.set_num_threads(1)
    result = {
        "scene": args.scene,
        "envs": args.envs,
        "batch_size": 64,
        "updates_per_env_step": 1 / base.train_frequency,
        "collect_steps_per_s_single_env": round(single_steps, 1),
        "collect_steps_per_s_vector": round(vector_steps, 1),
        "collect_speedup": round(vector_steps / single_steps, 3),
        "updates_per_s_plain_1_thread": round(rates["plain_1"], 1),
        "updates_per_s_fast_1_thread": round(rates["fast_1"], 1),
        "updates_per_s_plain_2_threads": round(rates["plain_2"], 1),
        "updates_per_s_fast_2_threads": round(rates["fast_2"], 1),
        "update_speedup_fast_kernels": round(rates["fast_1"] / rates["plain_1"], 3),
        "update_speedup_fast_2_threads": round(rates["fast_2"] / rates["plain_1"], 3),
        "train_steps_per_s_single_env": round(old_rate, 1),
        "train_steps_per_s_vector": round(new_rate, 1),
        "end_to_end_speedup": round(new_rate / old_rate, 3),
    }
    if args.td3:
        result.update(td3_rates(args, space, rng, gen))
    print(json.dumps(result))


def td3_rates(args: argparse.Namespace, space, rng: np.random.Generator, gen: torch.Generator) -> dict[str, float]:
    """TD3 critic updates/s (policy delay 2) on one and two threads."""
    env = NavEnv("paper12-v0", args.scene, action="td3", max_steps=500, seed=0)
    actor = init_parameters(TD3Actor("local_map", space), gen)
    critics = [init_parameters(TD3Critic("local_map", space), gen) for _ in range(2)]
    targets = [TD3Critic("local_map", space) for _ in range(2)]
    actor_target = TD3Actor("local_map", space)
    td3_buffer = ReplayBuffer(args.steps, space, (2,), np.float32)
    collect(env, lambda o: actor(o)[0].numpy(), td3_buffer, args.steps)
    env.close()
    c_opt = torch.optim.Adam([p for c in critics for p in c.parameters()], lr=1e-3)
    a_opt = torch.optim.Adam(actor.parameters(), lr=5e-5)
    count = [0]

    def td3_update() -> None:
        b = td3_buffer.sample(64, rng)
        obs, nxt, act = to_tensor(b["obs"]), to_tensor(b["next_obs"]), torch.as_tensor(b["actions"])
        with torch.no_grad():
            na = actor_target(nxt)
            y = torch.as_tensor(b["rewards"]) + torch.as_tensor(b["discounts"]) * torch.min(
                targets[0](nxt, na), targets[1](nxt, na)
            )
        loss = sum(F.mse_loss(c(obs, act), y) for c in critics)
        c_opt.zero_grad()
        loss.backward()
        c_opt.step()
        count[0] += 1
        if count[0] % 2 == 0:  # policy delay 2 (Table I)
            a_loss = -critics[0](obs, actor(obs)).mean()
            a_opt.zero_grad()
            a_loss.backward()
            a_opt.step()

    def actor_step(new: bool):
        def step() -> None:  # today: the 5-channel input and the critic's weight gradients; new: frozen, folded
            obs = to_tensor(td3_buffer.sample(64, rng)["obs"])
            critics[0].requires_grad_(not new)
            q = critics[0].linear_in_action(obs, actor(obs)) if new else critics[0](obs, actor(obs))
            a_opt.zero_grad()
            (-q.mean()).backward()
            a_opt.step()
            critics[0].requires_grad_(True)

        return step

    rates = interleaved({"one": (1, td3_update), "two": (2, td3_update), "actor_old": (1, actor_step(False)),
                         "actor_new": (1, actor_step(True))}, args.updates)  # fmt: skip
    return {"td3_critic_updates_per_s": round(rates["one"], 1),
            "td3_critic_updates_per_s_2_threads": round(rates["two"], 1),
            "td3_actor_steps_per_s": round(rates["actor_old"], 1),
            "td3_actor_steps_per_s_frozen_folded": round(rates["actor_new"], 1),
            "td3_actor_step_speedup": round(rates["actor_new"] / rates["actor_old"], 3)}  # fmt: skip


if __name__ == "__main__":
    main()
