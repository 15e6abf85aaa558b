"""Trained agents as policies: ``--policy dqn:AGENT_DIR`` / ``td3:AGENT_DIR`` in the runner.

Builds the network from the folder's ``config.json``, loads ``model.pt`` (or a checkpoint given as
``checkpoint=``) and acts greedily. Imports no training code (only the networks and the config dataclasses).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import torch

from benchmark.agents.config import AgentConfigError, DQNConfig, TD3Config, config_from_dict
from benchmark.agents.networks import DQNNetwork, TD3Actor, to_tensor
from benchmark.env import DQN_ACTIONS
from benchmark.lidar import LidarConfig
from benchmark.observations import get_observation
from benchmark.policies.base import ObservationSpec
from metrics.scenebench_error import ScenebenchError

__all__ = ["AgentPolicy", "load_dqn_policy", "load_td3_policy"]


class AgentPolicy:
    """A greedy DRL policy: ``act(obs) -> (v m/s, w rad/s)``.

    Attributes:
        observation: What it observes (the training observation with the default LiDAR of DESIGN.md section 3).
        network: The Q network (DQN) or the actor (TD3), in eval mode.
        kind: ``dqn`` or ``td3``.
    """

    def __init__(self, kind: str, network: torch.nn.Module, observation: str, device: str,
                 lidar: LidarConfig | None = None) -> None:  # fmt: skip
        self.kind = kind
        self.network = network.eval()
        self.observation = ObservationSpec(observation, lidar=lidar or LidarConfig())
        self.device = torch.device(device)

    def act(self, observation: Any) -> tuple[float, float]:
        obs = to_tensor(observation, self.device)
        obs = {k: v[None] for k, v in obs.items()} if isinstance(obs, dict) else obs[None]
        with torch.no_grad():
            out = self.network(obs)[0]
        if self.kind == "dqn":
            return DQN_ACTIONS[int(out.argmax())]
        v, w = out.cpu().numpy().astype(np.float64)
        return float(v), float(w)


# Observations whose input shape does not depend on the beam count: the local maps draw any scan (Table II
# changes beams and FoV at deployment); the vector observations (dense: 360 ranges, minpool: 36 sectors) do not.
_ANY_LIDAR = ("local_map", "local_map_o_vg", "local_map_op_vg_va", "local_map_va")


def _deployment_lidar(observation: str, beams: int | None, fov_deg: float | None) -> LidarConfig | None:
    """The LiDAR a deployed agent gets (Table II), or None for the default of DESIGN.md section 3."""
    if beams is None and fov_deg is None:
        return None
    if observation not in _ANY_LIDAR:
        raise AgentConfigError(f"beams/fov_deg change the LiDAR of a local-map agent only; this agent observes "
                               f"{observation!r}, whose input size is fixed by the default LiDAR")  # fmt: skip
    default = LidarConfig()
    try:
        return LidarConfig(beams=default.beams if beams is None else beams,
                           fov_deg=default.fov_deg if fov_deg is None else fov_deg)  # fmt: skip
    except ScenebenchError as err:
        raise AgentConfigError(f"deployment LiDAR: {err}") from None


def _load(agent_dir: str | Path, kind: str, device: str, checkpoint: str | None, threads: int | None,
          beams: int | None = None, fov_deg: float | None = None) -> AgentPolicy:  # fmt: skip
    folder = Path(agent_dir)
    path = folder / "config.json"
    if not path.exists():
        raise AgentConfigError(
            f"{str(folder)!r} is not an agent folder (no config.json); train one with `scenebench train {kind}`"
        )
    config = config_from_dict(json.loads(path.read_text())["config"])
    expected = DQNConfig if kind == "dqn" else TD3Config
    if not isinstance(config, expected):
        other = "td3" if kind == "dqn" else "dqn"
        raise AgentConfigError(f"{str(folder)!r} holds a {other} agent; load it as {other}:{folder}")
    weights = folder / checkpoint if checkpoint is not None else folder / "model.pt"
    if not weights.exists():
        raise AgentConfigError(f"{str(weights)!r} does not exist; the agent has not finished training")
    if threads is not None:
        torch.set_num_threads(threads)
    space = get_observation(config.observation).space()
    state = torch.load(weights, map_location=device, weights_only=True)
    if kind == "dqn":
        network: torch.nn.Module = DQNNetwork(config.observation, space)
        network.load_state_dict(state["q"])
    else:
        network = TD3Actor(config.observation, space)
        network.load_state_dict(state["actor"])
    lidar = _deployment_lidar(config.observation, beams, fov_deg)
    return AgentPolicy(kind, network.to(device), config.observation, device, lidar)


def load_dqn_policy(
    agent_dir: str | Path,
    device: str = "cpu",
    checkpoint: str | None = None,
    threads: int | None = 1,
    beams: int | None = None,
    fov_deg: float | None = None,
) -> AgentPolicy:
    """The greedy policy of a DQN agent folder.

    Args:
        agent_dir: Folder written by ``scenebench train dqn``.
        device: Torch device.
        checkpoint: Weights file relative to the folder (``checkpoints/step_00050000.pt``); default ``model.pt``.
        threads: torch intra-op threads to use in this process (1 suits several runner workers); None: leave.
        beams: LiDAR beams at deployment (Table II: 360, 260, 160, 60, 30); None: the default 360. Local-map
            observations only, whose input does not depend on the beam count.
        fov_deg: LiDAR field of view at deployment, degrees (Table II: 360, 270, 180); None: 360.
    """
    return _load(agent_dir, "dqn", device, checkpoint, threads, beams, fov_deg)


def load_td3_policy(
    agent_dir: str | Path,
    device: str = "cpu",
    checkpoint: str | None = None,
    threads: int | None = 1,
    beams: int | None = None,
    fov_deg: float | None = None,
) -> AgentPolicy:
    """The deterministic actor of a TD3 agent folder (arguments as :func:`load_dqn_policy`)."""
    return _load(agent_dir, "td3", device, checkpoint, threads, beams, fov_deg)
