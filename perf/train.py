"""Training throughput on CPU: env steps/s during collection (env step + greedy action of the local-map Q network
or TD3 actor + replay insert) and gradient updates/s (minibatch of 64 from the replay buffer, Table I), for DQN and
TD3, all measured in this run with one torch thread; then the same updates with two threads.

Prints one JSON line.

    .venv/bin/python perf/train.py [--steps 1000] [--updates 100] [--scene a]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

# perf/scenegen.py is named like the package: keep this folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np
import torch
import torch.nn.functional as F

from benchmark.agents.networks import DQNNetwork, TD3Actor, TD3Critic, init_parameters, to_tensor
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--updates", type=int, default=100)
    parser.add_argument("--scene", default="a")
    args = parser.parse_args()
    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    gen = torch.Generator().manual_seed(0)

    env = NavEnv("paper12-v0", args.scene, action="dqn", max_steps=500, seed=0)
    space = env.observation_space
    q, target = init_parameters(DQNNetwork("local_map", space), gen), DQNNetwork("local_map", space)
    dqn_buffer = ReplayBuffer(args.steps, space, (), np.int64)
    dqn_steps = collect(env, lambda o: int(q(o).argmax()), dqn_buffer, args.steps)
    env.close()
    q_opt = torch.optim.Adam(q.parameters(), lr=1e-4)

    def dqn_update() -> None:
        b = dqn_buffer.sample(64, rng)
        with torch.no_grad():
            y = (
                torch.as_tensor(b["rewards"])
                + torch.as_tensor(b["discounts"]) * target(to_tensor(b["next_obs"])).max(1).values
            )
        pred = q(to_tensor(b["obs"])).gather(1, torch.as_tensor(b["actions"])[:, None]).squeeze(1)
        loss = F.smooth_l1_loss(pred, y)
        q_opt.zero_grad()
        loss.backward()
        q_opt.step()

    dqn_updates = timed(dqn_update, args.updates)

    env = NavEnv("paper12-v0", args.scene, action="td3", max_steps=500, seed=0)
    actor = init_parameters(TD3Actor("local_map", space), gen)
    critics = [init_parameters(TD3Critic("local_map", space), gen) for _ in range(2)]
    targets = [TD3Critic("local_map", space) for _ in range(2)]
    actor_target = TD3Actor("local_map", space)
    td3_buffer = ReplayBuffer(args.steps, space, (2,), np.float32)
    td3_steps = collect(env, lambda o: actor(o)[0].numpy(), td3_buffer, args.steps)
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

    td3_updates = timed(td3_update, args.updates)
    # The same updates with two intra-op threads, side by side: does the learner gain from the second core?
    torch.set_num_threads(2)
    dqn_updates_2, td3_updates_2 = timed(dqn_update, args.updates), timed(td3_update, args.updates)
    torch.set_num_threads(1)
    print(json.dumps({
        "scene": args.scene,
        "torch_threads": 1,
        "dqn_collect_steps_per_s": round(dqn_steps, 1),
        "dqn_updates_per_s": round(dqn_updates, 1),
        "td3_collect_steps_per_s": round(td3_steps, 1),
        "td3_critic_updates_per_s": round(td3_updates, 1),
        "dqn_updates_per_s_2_threads": round(dqn_updates_2, 1),
        "td3_critic_updates_per_s_2_threads": round(td3_updates_2, 1),
        "dqn_update_speedup_2_threads": round(dqn_updates_2 / dqn_updates, 3),
        "td3_update_speedup_2_threads": round(td3_updates_2 / td3_updates, 3),
        "batch_size": 64,
    }))  # fmt: skip


if __name__ == "__main__":
    main()
