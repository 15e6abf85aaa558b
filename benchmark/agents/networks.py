"""Networks of the DRL agents (paper Fig. "network architecture", Sec. IV-B; comparison inputs Sec. VI-A).

The paper gives the layer types, not all sizes; the choices here (small enough for a laptop CPU, ~0.2 M
parameters per map network) are:

* Map trunk (local map M, (C, 60, 60)): Conv2D(4, 4, 16) -> (16, 15, 15), Conv2D(3, 2, 32) -> (32, 8, 8),
  Conv2D(3, 1, 32) -> (32, 8, 8) (ReLU, padding 1 on the last two); then Maxpool2D(2, 2) -> (32, 4, 4), flattened
  to 512 features. The stride-4 first layer keeps an update on a 64-map batch near 8 ms on one CPU core. The
  pooling keeps a 4 x 4 grid instead of a single global maximum because a fully global pool would discard
  *where* the goal disc lies relative to the robot disc at the centre, which is what the agent steers by.
* Heads: Fc(256) -> output (3 Q values; 2 actor outputs through Tanh; 1 critic value).
* TD3 critic on ``local_map``: the trunk reads the fused (M, M_a), 5 channels (:func:`local_map_action`); on any
  other observation the action vector is concatenated to the encoder's features (the ablation's V_a).
* Dense (362,): Conv1D(7, 3, 16) -> Conv1D(5, 2, 32) -> Conv1D(3, 2, 32) over the 360 ranges, flattened (896)
  and concatenated with the goal (2).
* Minpool (38,) and Sparse (12,): an MLP Fc(256) -> Fc(256).
* IPAPRec (38,): the adaptively parametric reciprocal layer y_i = (max(x_i, 0.05 m)) ** beta_i on the 36 sector
  minima (beta_i trainable, initialised to -1, i.e. 1 / range), then the Minpool MLP.
* Ablation Dict observations ``{"map", "vector"}``: map trunk features concatenated with the vector.

Weights are initialised from an explicit ``torch.Generator`` (PyTorch's default Kaiming-uniform scheme), so the
same seed gives the same network without touching torch's global RNG.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import torch
import torch.nn.functional as F
from torch import nn

from benchmark.env import TD3_HIGH, TD3_LOW
from benchmark.observations import local_map_action

__all__ = [
    "APRec",
    "ChannelsLastReLU",
    "DQNNetwork",
    "Encoder",
    "TD3Actor",
    "TD3Critic",
    "init_parameters",
    "scale_action",
    "to_tensor",
    "use_fast_kernels",
]

HIDDEN = 256
"""Units of the fully connected layers."""
MIN_RANGE = 0.05
"""m. Floor of the ranges fed to the reciprocal layer (keeps x ** beta finite)."""


def init_parameters(module: nn.Module, generator: torch.Generator) -> nn.Module:
    """Re-initialises every Conv/Linear layer of ``module`` from ``generator`` (PyTorch's default scheme)."""
    for layer in module.modules():
        if isinstance(layer, nn.Conv1d | nn.Conv2d | nn.Linear):
            nn.init.kaiming_uniform_(layer.weight, a=math.sqrt(5), generator=generator)
            if layer.bias is not None:
                fan_in = layer.weight[0].numel()
                bound = 1.0 / math.sqrt(fan_in)
                nn.init.uniform_(layer.bias, -bound, bound, generator=generator)
    return module


def to_tensor(obs: Any, device: torch.device | str = "cpu") -> Any:
    """A (batch of) observation(s) as float32 tensors: arrays -> tensor, dicts -> dict of tensors."""
    if isinstance(obs, dict):
        return {k: torch.as_tensor(v, dtype=torch.float32, device=device) for k, v in obs.items()}
    return torch.as_tensor(obs, dtype=torch.float32, device=device)


def batch_to_tensors(batch: dict[str, Any], device: torch.device | str = "cpu") -> tuple[Any, ...]:
    """A replay minibatch (:meth:`ReplayBuffer.sample`) as tensors: (obs, actions, rewards, discounts, next_obs)."""
    return (
        to_tensor(batch["obs"], device),
        torch.as_tensor(batch["actions"], device=device),
        torch.as_tensor(batch["rewards"], device=device),
        torch.as_tensor(batch["discounts"], device=device),
        to_tensor(batch["next_obs"], device),
    )


def map_trunk(channels: int) -> nn.Sequential:
    """(B, channels, 60, 60) -> (B, 512) (module docstring)."""
    return nn.Sequential(
        nn.Conv2d(channels, 16, 4, stride=4),
        nn.ReLU(),
        nn.Conv2d(16, 32, 3, stride=2, padding=1),
        nn.ReLU(),
        nn.Conv2d(32, 32, 3, stride=1, padding=1),
        nn.ReLU(),
        nn.AdaptiveMaxPool2d(4),
        nn.Flatten(),
    )


class ChannelsLastReLU(nn.Module):
    """ReLU on a channels-last (NHWC) copy of the first convolution's output. oneDNN then runs the later
    convolutions NHWC and the max-pool's NHWC kernel is vectorised over channels: an update on a 64-map batch
    costs ~1.12x less (``perf/train.py``), equal to float32 noise (not bit-equal). Parameterless, so the
    state_dict of a trunk that holds it is the plain trunk's."""

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.relu(x.contiguous(memory_format=torch.channels_last))


def use_fast_kernels(module: nn.Module) -> nn.Module:
    """Swaps the ReLU after the first convolution of every map trunk in ``module`` for :class:`ChannelsLastReLU`
    (in place; weights and state_dict keys unchanged); returns ``module``."""
    for layer in module.modules():
        if (isinstance(layer, nn.Sequential) and len(layer) > 1 and isinstance(layer[0], nn.Conv2d)
                and isinstance(layer[1], nn.ReLU)):  # fmt: skip
            layer[1] = ChannelsLastReLU()
    return module


class APRec(nn.Module):
    """Adaptively parametric reciprocal layer (IPAPRec): y_i = max(x_i, 0.05) ** beta_i, beta_i init -1.

    Args:
        features: Number of inputs it transforms (the sector minima, metres).
    """

    def __init__(self, features: int) -> None:
        super().__init__()
        self.beta = nn.Parameter(torch.full((features,), -1.0))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.pow(x.clamp_min(MIN_RANGE), self.beta)


class Encoder(nn.Module):
    """Features of one observation kind (module docstring), ``out_features`` wide.

    Args:
        observation: Observation name (``local_map``, ``dense``, ``sparse``, ``minpool``, ``ipaprec``, or an
            ablation Dict input).
        space: Its gymnasium space.
        extra_channels: Channels appended to a Box map input (2 for the critic's action map M_a).
    """

    def __init__(self, observation: str, space: gymnasium.Space, extra_channels: int = 0) -> None:
        super().__init__()
        self.observation = observation
        self.kind: str
        if isinstance(space, gymnasium.spaces.Dict):
            self.kind = "map_vector"
            self.trunk = map_trunk(space["map"].shape[0])
            self.out_features = 512 + space["vector"].shape[0]
        elif len(space.shape) == 3:
            self.kind = "map"
            self.trunk = map_trunk(space.shape[0] + extra_channels)
            self.out_features = 512
        elif observation == "dense":
            self.kind = "dense"
            self.trunk = nn.Sequential(
                nn.Conv1d(1, 16, 7, stride=3),
                nn.ReLU(),
                nn.Conv1d(16, 32, 5, stride=2),
                nn.ReLU(),
                nn.Conv1d(32, 32, 3, stride=2),
                nn.ReLU(),
                nn.Flatten(),
            )
            beams = space.shape[0] - 2
            with torch.no_grad():
                width = self.trunk(torch.zeros(1, 1, beams)).shape[1]
            self.out_features = width + 2
        else:
            self.kind = "vector"
            width = space.shape[0]
            self.aprec = APRec(width - 2) if observation == "ipaprec" else None
            self.trunk = nn.Sequential(nn.Linear(width, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, HIDDEN), nn.ReLU())
            self.out_features = HIDDEN

    def forward(self, obs: Any) -> torch.Tensor:
        if self.kind == "map_vector":
            return torch.cat([self.trunk(obs["map"]), obs["vector"]], dim=-1)
        if self.kind == "map":
            return self.trunk(obs)
        if self.kind == "dense":
            return torch.cat([self.trunk(obs[:, None, :-2]), obs[:, -2:]], dim=-1)
        if self.aprec is not None:
            obs = torch.cat([self.aprec(obs[:, :-2]), obs[:, -2:]], dim=-1)
        return self.trunk(obs)


def head(in_features: int, out_features: int) -> nn.Sequential:
    """Fc(256) -> ReLU -> Fc(out_features)."""
    return nn.Sequential(nn.Linear(in_features, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, out_features))


class DQNNetwork(nn.Module):
    """Q network: observation -> (B, 3) Q values of the DQN actions (w = -1, 0, +1 rad/s).

    Args:
        observation: Observation name.
        space: Its gymnasium space.
        actions: Number of discrete actions.
    """

    def __init__(self, observation: str, space: gymnasium.Space, actions: int = 3) -> None:
        super().__init__()
        self.encoder = Encoder(observation, space)
        self.head = head(self.encoder.out_features, actions)

    def forward(self, obs: Any) -> torch.Tensor:
        return self.head(self.encoder(obs))


_LOW = torch.as_tensor(TD3_LOW)
_HIGH = torch.as_tensor(TD3_HIGH)


def scale_action(unit: torch.Tensor) -> torch.Tensor:
    """Tanh outputs in [-1, 1]^2 -> (v m/s in [0, 0.25], w rad/s in [-1, 1])."""
    low, high = _LOW.to(unit), _HIGH.to(unit)
    return low + (unit + 1.0) * 0.5 * (high - low)


def unit_action(action: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`scale_action`: (v, w) -> [-1, 1]^2."""
    low, high = _LOW.to(action), _HIGH.to(action)
    return 2.0 * (action - low) / (high - low) - 1.0


class TD3Actor(nn.Module):
    """Actor: observation -> (B, 2) actions (v m/s in [0, 0.25], w rad/s in [-1, 1]) through Tanh."""

    def __init__(self, observation: str, space: gymnasium.Space) -> None:
        super().__init__()
        self.encoder = Encoder(observation, space)
        self.head = head(self.encoder.out_features, 2)

    def forward(self, obs: Any) -> torch.Tensor:
        return scale_action(torch.tanh(self.preactivation(obs)))

    def preactivation(self, obs: Any) -> torch.Tensor:
        """(B, 2) outputs before the Tanh, ``forward(obs) = scale_action(tanh(preactivation(obs)))``."""
        return self.head(self.encoder(obs))


class TD3Critic(nn.Module):
    """Critic Q(s, a) -> (B,): on ``local_map`` it reads (M, M_a), 5 channels; otherwise it concatenates the
    action (scaled to [-1, 1]) to the encoder features (V_a)."""

    def __init__(self, observation: str, space: gymnasium.Space) -> None:
        super().__init__()
        self.fused = observation == "local_map"
        self.encoder = Encoder(observation, space, extra_channels=2 if self.fused else 0)
        self.head = head(self.encoder.out_features + (0 if self.fused else 2), 1)

    def forward(self, obs: Any, action: torch.Tensor) -> torch.Tensor:
        if self.fused:
            return self.on_fused(local_map_action(obs, action))
        features = torch.cat([self.encoder(obs), unit_action(action)], dim=-1)
        return self.head(features).squeeze(-1)

    def on_fused(self, fused: torch.Tensor) -> torch.Tensor:
        """Q of a batch already fused with its actions, (B, 5, H, W) from :func:`local_map_action` (``local_map``
        only), so that both critics (and their targets) share one fusion."""
        return self.head(self.encoder(fused)).squeeze(-1)

    def linear_in_action(self, obs: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        """``forward(obs, action)`` (``local_map`` only) with the action map folded into the first convolution.

        M_v = v M_p and M_w = w M_p (M_p is 0/1), and a convolution is linear, so conv(M, M_a) = conv(M; W[:, :3]) +
        v conv(M_p; W[:, 3]) + w conv(M_p; W[:, 4]) + b. The actor's update then never builds the 5-channel input nor
        its input gradient (the costliest part of that update: ~2x faster, ``perf/train.py``); equal to ``forward``
        within float32 noise.

        Args:
            obs: (B, 3, H, W) local maps.
            action: (B, 2) actions (v m/s, w rad/s).
        """
        trunk = self.encoder.trunk
        conv = trunk[0]
        weight = conv.weight
        out = F.conv2d(obs, weight[:, :3], conv.bias, stride=conv.stride, padding=conv.padding)
        robot = F.conv2d(obs[:, 1:2], torch.cat([weight[:, 3:4], weight[:, 4:5]]), None, stride=conv.stride,
                         padding=conv.padding)  # fmt: skip
        v, w = action[:, 0, None, None, None], action[:, 1, None, None, None]
        channels = weight.shape[0]
        out = out + v * robot[:, :channels] + w * robot[:, channels:]
        return self.head(trunk[1:](out)).squeeze(-1)
