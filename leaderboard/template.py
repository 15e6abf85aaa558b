"""``scenebench leaderboard init DIR``: a submission folder that works as written, to edit into your own.

It holds ``submission.toml`` (the manifest, which declares the observation once), ``agent.py`` (a small
goal-seeking policy that steers around what its LiDAR sees, written against the ``scan`` observation) and a
``README.md`` with the commands that run it locally and submit it.
"""

from __future__ import annotations

import re
from pathlib import Path

from leaderboard.errors import SubmissionError

__all__ = ["TEMPLATE_FILES", "init_submission"]

_MANIFEST = """\
# scenebench leaderboard submission (see `scenebench leaderboard submit --help`)
name = "{name}"
authors = ["Your Name"]
contact = "you@example.org"
policy = "agent:make_policy"      # module:factory, importable from this folder
observation = "scan"              # what act() receives: scan, local_map, dense, minpool, sparse, ipaprec
# training_scene = "train-001"    # scene you trained in (transferability is measured against it)
"""

_AGENT = '''\
"""A goal-seeking policy for the `scan` observation: head for the goal, turn away from what is close ahead.

obs["ranges"]: (N,) m, obs["angles"]: (N,) rad counter-clockwise from forward, obs["goal"]: [distance m,
bearing rad], obs["velocity"]: [v m/s, w rad/s]. act() returns (v m/s, w rad/s); the robot clips them to its
limits. The observation is declared once, in submission.toml.
"""

import numpy as np

SAFE_M = 0.45      # obstacles closer than this ahead make the policy turn
CRUISE = 0.25      # m/s


class GoalSeeker:
    def reset(self, episode):
        pass

    def act(self, obs):
        ranges, angles = np.asarray(obs["ranges"]), np.asarray(obs["angles"])
        _, bearing = obs["goal"]
        bearing = float(np.arctan2(np.sin(bearing), np.cos(bearing)))
        ahead = np.abs(np.arctan2(np.sin(angles), np.cos(angles))) < 0.5
        if ranges[ahead].min() < SAFE_M:
            left = ranges[(angles > 0.3) & (angles < 1.6)].mean()
            right = ranges[(angles < -0.3) | (angles > 2 * np.pi - 1.6)].mean()
            return 0.0, 1.0 if left >= right else -1.0
        return (CRUISE if abs(bearing) < 0.4 else 0.05), float(np.clip(2.0 * bearing, -1.0, 1.0))


def make_policy():
    return GoalSeeker()
'''

_README = """\
# {name}

Try it locally on the public protocol's scenes, then submit:

    scenebench run --suite procedural-v0 --scenes dev-000,dev-001 --episodes 2 \\
        --policy {folder}/agent.py --out runs/{name}
    scenebench leaderboard submit {folder} --protocol leaderboard-dev-v1

`submit` evaluates it in a sandbox on this machine; against a leaderboard server, pack the folder
(`tar czf {name}.tar.gz -C {folder} .`) and upload it on the server's /submit page.
"""

TEMPLATE_FILES = ("submission.toml", "agent.py", "README.md")


def init_submission(folder: str | Path, name: str | None = None) -> list[Path]:
    """Writes a working submission template into ``folder`` (created if missing); returns the files written.

    Args:
        folder: Target folder; it must not already hold any of :data:`TEMPLATE_FILES`.
        name: Submission name (letters, digits, ``-``, ``_``, ``.``); default the folder's name.

    Raises:
        SubmissionError: a template file already exists there (nothing is overwritten), a bad name, or the folder
            cannot be written.
    """
    folder = Path(folder)
    name = name or folder.resolve().name or "my-policy"
    if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]{0,63}", name):
        raise SubmissionError(f"submission name {name!r} must be 1-64 letters, digits, '.', '_' or '-'; give --name")
    clash = [f for f in TEMPLATE_FILES if (folder / f).exists()]
    if clash:
        raise SubmissionError(f"{str(folder)!r} already holds {', '.join(clash)}; choose an empty folder")
    texts = {"submission.toml": _MANIFEST.format(name=name), "agent.py": _AGENT,
             "README.md": _README.format(name=name, folder=folder)}  # fmt: skip
    try:
        folder.mkdir(parents=True, exist_ok=True)
        for file, text in texts.items():
            (folder / file).write_text(text)
    except OSError as err:
        raise SubmissionError(f"cannot write the template into {str(folder)!r} ({err.strerror})") from None
    return [folder / f for f in TEMPLATE_FILES]
