"""Train Stable-Baselines3's DQN on scenebench's env, then run the trained policy on the suite's fixed episodes.

    .venv/bin/python examples/sb3_dqn.py --steps 20000

The env is the paper's navigation task (``scenebench/Nav-v0``, scene ``a`` of ``paper12-v0``) with the local-map
observation as a uint8 image, so SB3's ``CnnPolicy`` takes it as it is.
"""

from __future__ import annotations

import argparse

import gymnasium
import torch
from stable_baselines3 import DQN

import benchmark  # noqa: F401  - registers scenebench/Nav-v0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20_000, help="environment steps to train (default 20000)")
    parser.add_argument("--episodes", type=int, default=5, help="fixed episodes to evaluate (default 5)")
    args = parser.parse_args()
    torch.set_num_threads(1)  # small networks: one thread is faster than two fighting over two cores
    kwargs = dict(suite="paper12-v0", scene="a", observation="local_map", action="discrete-3", image_dtype="uint8")
    env = gymnasium.make("scenebench/Nav-v0", **kwargs)
    model = DQN("CnnPolicy", env, buffer_size=20_000, learning_starts=500, seed=0, device="cpu", verbose=0)
    model.learn(args.steps)
    outcomes = []
    for k in range(args.episodes):
        obs, info = env.reset(options={"episode": k})
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        outcomes.append(info["outcome"])
    print(f"trained {model.num_timesteps} steps; fixed episodes 0..{args.episodes - 1}: {outcomes}")


if __name__ == "__main__":
    main()
