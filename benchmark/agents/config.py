"""Hyperparameters of the DQN and TD3 agents: one frozen dataclass each, Table I of the paper as defaults.

Where Table I is silent (learning starts, update frequencies, target updates, step budgets) the defaults are
CleanRL's (``dqn.py``, ``td3_continuous_action.py``), written down per field.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from benchmark.errors import BenchmarkError
from metrics.frozen_config import config_from_mapping

__all__ = [
    "PRESETS", "AgentConfigError", "DQNConfig", "TD3Config", "config_from_dict", "config_to_dict", "preset_config",
]  # fmt: skip


class AgentConfigError(BenchmarkError):
    """An agent configuration or agent folder that cannot be used."""


@dataclass(frozen=True)
class DQNConfig:
    """Local-map DQN (Sec. IV, Table I)."""

    suite: str = "paper12-v0"
    """Suite name or folder of the training scene."""
    scene: str = "a"
    """Training scene id (the paper trains in scene a)."""
    observation: str = "local_map"
    """Observation name (``local_map``; Sec. VI comparison/ablation inputs: ``dense``, ``sparse``, ``minpool``,
    ``ipaprec``, ``local_map_o_vg``, ...)."""
    curriculum: str | None = None
    """Path of a ``curriculum.json`` (scenegen.curriculum): train on its stages in order instead of ``scene``."""
    curriculum_window: int = 50
    """Training episodes the curriculum's success rate is measured over."""
    curriculum_threshold: float = 0.8
    """Success rate over the window that advances the curriculum to its next stage."""
    seed: int = 0
    """Seeds the network initialisation, exploration, minibatch sampling and the random training episodes."""
    total_steps: int = 500_000
    """Env steps of training (ignored when ``episodes`` is set)."""
    episodes: int | None = None
    """Number of training episodes instead of a step budget (Table I: 4500)."""
    max_steps: int = 10_000
    """Step limit T_max of one training episode (Sec. IV-A: 10,000)."""
    reward_step: float = 0.0
    """r_step of Eq. 8 during training (Sec. IV-A, DQN: 0)."""
    reward_success: float = 1.0
    """r_succ of Eq. 8 (DQN: 1)."""
    reward_nav: float = -0.001
    """r_nav of Eq. 8, when the robot moved away from the goal (DQN: -0.001)."""
    reward_collision: float = -1.0
    """r_coll of Eq. 8 (DQN: -1)."""
    reward_progress: float = 0.0
    """k of the progress term k * (D_{t-1} - D_t), D the shortest-path distance to the goal in m
    (:mod:`benchmark.shaping`, potential-based shaping); 0 is Eq. 8 as the paper has it."""
    learning_rate: float = 1e-4
    """Adam learning rate (Table I)."""
    learning_rate_end: float | None = None
    """Adam learning rate at the end of the step budget, reached linearly from ``learning_rate``; None keeps the
    rate constant (Table I). The shipped agent gained from lowering its rate by hand (2.5e-4 -> 5e-5 -> 2e-5 in its
    resumes); a schedule does the same in one run."""
    gamma: float = 0.99
    """Discount factor (Table I)."""
    start_epsilon: float = 1.0
    """Initial exploration epsilon (Table I)."""
    end_epsilon: float = 0.05
    """Final exploration epsilon (Table I)."""
    exploration_fraction: float = 0.5
    """Fraction of the step budget over which epsilon decays linearly (CleanRL)."""
    batch_size: int = 64
    """Minibatch size (Table I)."""
    buffer_size: int = 1_000_000
    """Replay capacity in transitions (Table I); never allocated beyond the step budget."""
    learning_starts: int = 10_000
    """Env steps of pure exploration before the first update (CleanRL)."""
    train_frequency: int = 4
    """Env steps per gradient update (CleanRL)."""
    target_update_every: int = 1_000
    """Env steps between hard copies of the Q network into the target network (CleanRL)."""
    double_q: bool = False
    """Double DQN targets (van Hasselt et al.); the paper uses plain DQN."""
    n_step: int = 1
    """Steps of the bootstrapped return; 1 is the paper's one-step DQN target."""
    max_grad_norm: float = 10.0
    """Gradient-norm clip of each update."""
    checkpoint_every: int = 50_000
    """Env steps between periodic checkpoints (``checkpoints/step_XXXXXXXX.pt``); ``latest.pt`` is rewritten
    at each of them and at the end."""
    rolling_window: int = 100
    """Episodes in the rolling success rate of the curve and the progress bar."""
    device: str = "cpu"
    """Torch device (``cuda`` when present and wanted)."""
    torch_threads: int = 1
    """Intra-op CPU threads of torch. A run's bytes depend on the count (same count and CPU type, same bytes), so the
    default of 1 does not change with the machine's core count; on an idle 2-core CPU, 2 trains ~1.3x faster (the
    updates take most of the time and gain 1.35x, ``perf/train.py``)."""
    num_envs: int = 1
    """Envs stepped in lock-step, the greedy actions of all in one forward pass (:mod:`benchmark.agents.dqn`); 1 is
    the single-env loop. A run's bytes depend on the count."""
    fast_kernels: bool = False
    """The update's measured speed-ups that change bytes within float32 noise: NHWC after the first convolution,
    fused Adam, foreach gradient clipping (:func:`benchmark.agents.networks.use_fast_kernels`)."""
    preset: str = "table1"
    """Name of the preset the run started from (:data:`PRESETS`); a record only, the fields hold the values."""


@dataclass(frozen=True)
class TD3Config:
    """Local-map TD3 with the fused action map critic (Sec. IV, Table I)."""

    suite: str = "paper12-v0"
    """Suite name or folder of the training scene."""
    scene: str = "a"
    """Training scene id."""
    observation: str = "local_map"
    """Observation name; ``local_map`` feeds the critic (M, M_a) (5 channels), others concatenate V_a."""
    curriculum: str | None = None
    """Path of a ``curriculum.json``, as for DQN: train on its stages in order instead of ``scene``."""
    curriculum_window: int = 50
    """Training episodes the curriculum's success rate is measured over."""
    curriculum_threshold: float = 0.8
    """Success rate over the window that advances the curriculum to its next stage."""
    seed: int = 0
    """Seeds the network initialisation, exploration noise, minibatch sampling and the training episodes."""
    total_steps: int = 300_000
    """Env steps of training (ignored when ``episodes`` is set)."""
    episodes: int | None = None
    """Number of training episodes instead of a step budget (Table I: 2500)."""
    max_steps: int = 2_000
    """Step limit T_max of one training episode (Sec. IV-A: 2,000)."""
    reward_step: float = -0.05
    """r_step of Eq. 8 during training (Sec. IV-A, TD3: -0.05)."""
    reward_success: float = 5.0
    """r_succ of Eq. 8 (TD3: 5)."""
    reward_nav: float = -0.1
    """r_nav of Eq. 8 (TD3: -0.1)."""
    reward_collision: float = -5.0
    """r_coll of Eq. 8 (TD3: -5)."""
    reward_progress: float = 0.0
    """k of the progress term, as for DQN (0: Eq. 8)."""
    actor_learning_rate: float = 5e-5
    """Adam learning rate of the actor (Table I)."""
    critic_learning_rate: float = 1e-3
    """Adam learning rate of the critics (Table I)."""
    gamma: float = 0.99
    """Discount factor (Table I)."""
    start_noise: float = 1.0
    """Initial std of the Gaussian exploration noise, as a fraction of each action's half range (Table I)."""
    end_noise: float = 0.05
    """Final exploration noise std, same units (Table I)."""
    exploration_fraction: float = 0.5
    """Fraction of the step budget over which the exploration noise decays linearly."""
    policy_noise: float = 0.2
    """Target policy smoothing noise std, fraction of the half range (Table I)."""
    noise_clip: float = 0.5
    """Clip of the target smoothing noise, fraction of the half range (TD3 paper)."""
    policy_delay: int = 2
    """Critic updates per actor and target update (Table I)."""
    actor_preactivation_penalty: float = 0.0
    """lambda of an actor-loss term lambda * mean(u^2) on the actor's pre-Tanh outputs u; 0 is TD3 as the paper uses
    it. Without it an actor that the young critic pushes towards v = 0 saturates Tanh (u ~ -6, gradient ~1e-5) and
    never comes back once moving pays (``fast`` preset: the paper's critic learns early that random driving
    collides)."""
    tau: float = 0.005
    """Soft target update factor (Table I)."""
    batch_size: int = 64
    """Minibatch size (Table I)."""
    buffer_size: int = 200_000
    """Replay capacity in transitions (Table I)."""
    learning_starts: int = 10_000
    """Env steps of uniform random actions before the first update (CleanRL: 25e3, shortened for CPU)."""
    train_frequency: int = 2
    """Env steps per critic update."""
    checkpoint_every: int = 50_000
    """Env steps between periodic checkpoints."""
    rolling_window: int = 100
    """Episodes in the rolling success rate."""
    device: str = "cpu"
    """Torch device."""
    torch_threads: int = 1
    """Intra-op CPU threads of torch (as for DQN; the TD3 updates gain 1.50x from 2 threads)."""
    num_envs: int = 1
    """Envs stepped in lock-step, the actor's actions of all in one forward pass; 1 is the single-env loop."""
    fast_kernels: bool = False
    """As for DQN: NHWC after the first convolution of every network and fused Adam (float32 noise, not bytes)."""
    preset: str = "table1"
    """Name of the preset the run started from (:data:`PRESETS`); a record only."""


AgentConfig = DQNConfig | TD3Config

PRESETS: dict[str, dict[str, dict[str, Any]]] = {
    "dqn": {
        "table1": {},
        "fast": {
            "preset": "fast",
            "num_envs": 8,
            "fast_kernels": True,
            "torch_threads": 2,
            "double_q": True,
            "n_step": 3,
            "max_steps": 1_000,
            "learning_rate": 2.5e-4,
            "learning_starts": 5_000,
            "exploration_fraction": 0.25,
            "total_steps": 600_000,
            "reward_progress": 0.1,
        },
    },
    "td3": {
        "table1": {},
        "fast": {
            "preset": "fast",
            "num_envs": 8,
            "fast_kernels": True,
            "torch_threads": 2,
            "max_steps": 1_000,
            "train_frequency": 4,
            "exploration_fraction": 0.25,
            "total_steps": 300_000,
            "reward_progress": 10.0,
            "start_noise": 0.5,
            "actor_preactivation_penalty": 0.01,
        },
    },
}
"""Named starting points for ``train --preset NAME``: ``table1`` is Table I (the documented baseline, the field
defaults); ``fast`` trains the local-map DQN in far less wall time: 8 envs in lock-step with batched acting, the
update's fast kernels and both cores, plus the sample-efficiency settings the field uses (Double DQN, 3-step
returns), the 2.5e-4 learning rate the shipped agent started with, T_max 1,000 steps (scene a's longest
suite path, 11.2 m, takes ~750), a shorter epsilon decay, and
a dense progress reward (``reward_progress``, potential-based shaping on the shortest-path distance to the goal,
:mod:`benchmark.shaping`; k = 0.1 per metre, a whole path worth about one success). TD3's ``fast`` preset is the
same recipe on Table I's TD3 (8 envs, fast kernels, both cores, one critic update per 4 env steps) with k = 10 per
metre (driving at full speed towards the goal earns +0.25 a step against r_step -0.05; k = 0.5 and k = 2.5 left
every episode a timeout after 75k and 100k steps), exploration noise starting at 0.5 instead of 1.0 of the half
range, and a small penalty on the actor's pre-Tanh outputs (``actor_preactivation_penalty``; without it the actor
saturated at v = 0 within the first 15k updates' worth of steps and the critic's later dQ/dv > 0 could not move it).
Options given next to ``--preset`` override its values."""


def preset_config(kind: str, preset: str = "table1", **overrides: Any) -> AgentConfig:
    """The config of algorithm ``kind`` (``dqn``/``td3``) from preset ``preset`` with ``overrides`` on top.

    Raises:
        AgentConfigError: an unknown kind or preset (the known ones are named).
    """
    if kind not in PRESETS:
        raise AgentConfigError(f"unknown agent kind {kind!r}; use one of {', '.join(PRESETS)}")
    if preset not in PRESETS[kind]:
        raise AgentConfigError(f"{kind} has no preset {preset!r}; its presets: {', '.join(PRESETS[kind])}")
    return _KINDS[kind](**{**PRESETS[kind][preset], **overrides})
_KINDS: dict[str, type] = {"dqn": DQNConfig, "td3": TD3Config}


def config_to_dict(config: AgentConfig) -> dict[str, Any]:
    """``{"kind": "dqn"|"td3", **fields}``, JSON-ready."""
    kind = "dqn" if isinstance(config, DQNConfig) else "td3"
    return {"kind": kind, **dataclasses.asdict(config)}


def config_from_dict(data: dict[str, Any]) -> AgentConfig:
    """The config saved by :func:`config_to_dict`; an unknown kind or key is an AgentConfigError naming it."""
    data = dict(data)
    kind = data.pop("kind", None)
    if kind not in _KINDS:
        raise AgentConfigError(f"config kind {kind!r} is unknown; expected 'dqn' or 'td3'")
    return config_from_mapping(_KINDS[kind], data, what=f"the {kind} agent config", error=AgentConfigError)
