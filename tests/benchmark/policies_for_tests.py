"""Policies used by the runner tests (loaded by file path, in their own processes)."""

from __future__ import annotations

import math
import os
import time

from benchmark.policies.base import ObservationSpec


class Scripted:
    """``forward``: full speed ahead; ``goal``: turn to the goal and drive; ``raise``/``hang``/``nan``/``shape``/
    ``die``: misbehave from the 4th step on (only in episode ``bad_episode`` when given, else drive to the goal)."""

    observation = ObservationSpec("scan")

    def __init__(self, mode: str = "goal", bad_episode: int | None = None) -> None:
        self.mode = mode
        self.bad_episode = bad_episode
        self.steps = 0
        self.episode = -1

    def reset(self, episode) -> None:
        self.steps = 0
        self.episode = episode.episode

    def act(self, obs):
        self.steps += 1
        if self.steps > 3 and self.bad_episode in (None, self.episode):
            if self.mode == "die":
                os._exit(3)
            if self.mode == "raise":
                raise RuntimeError("policy exploded")
            if self.mode == "hang":
                time.sleep(60)
            if self.mode == "nan":
                return (math.nan, 0.0)
            if self.mode == "shape":
                return (0.1, 0.0, 0.0)
        if self.mode == "forward":
            return (0.25, 0.0)
        _, alpha = obs["goal"]
        return (0.25 if abs(alpha) < 0.3 else 0.0, max(-1.0, min(1.0, 2.0 * float(alpha))))


def make_policy(mode: str = "goal", bad_episode: int | None = None) -> Scripted:
    return Scripted(mode, bad_episode)
