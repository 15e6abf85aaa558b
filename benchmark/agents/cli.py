"""``scenebench train dqn|td3``: a thin layer over :func:`benchmark.agents.dqn.train_dqn` / ``td3.train_td3``.

    scenebench train dqn --suite paper12-v0 --scene a --steps 300000 --seed 0 --out data/agents/dqn-a
    scenebench train dqn ... --out data/agents/dqn-a --resume      # continue from checkpoints/latest.pt
    scenebench train select data/agents/dqn-a --workers 2           # ship the best checkpoint on held-out episodes

Every hyperparameter of :class:`DQNConfig` / :class:`TD3Config` is also an option (``--learning-rate 1e-4``,
``--max-steps 500``, ...); unset options keep the Table I defaults, or with ``--resume`` the run's own config.
Also runnable as ``python -m benchmark.agents.cli train dqn ...``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
import typing
from collections.abc import Sequence
from pathlib import Path

from benchmark.agents.config import PRESETS, AgentConfigError, DQNConfig, TD3Config, preset_config

__all__ = ["main", "register"]

_SPECIAL = {"total_steps": "--steps", "episodes": "--episodes"}


def _bool(text: str) -> bool:
    if text.lower() in ("1", "true", "yes"):
        return True
    if text.lower() in ("0", "false", "no"):
        return False
    raise argparse.ArgumentTypeError(f"{text!r} is not a boolean; use true or false")


def _add_config_options(parser: argparse.ArgumentParser, cls: type) -> None:
    hints = typing.get_type_hints(cls)
    for field in dataclasses.fields(cls):
        flag = _SPECIAL.get(field.name, "--" + field.name.replace("_", "-"))
        hint = hints[field.name]
        # int | None -> int
        kind = {int: int, float: float, str: str, bool: _bool, str | None: str, float | None: float}.get(hint, int)
        help_ = f"default: {field.default!r}"
        if field.name == "preset":
            help_ = (f"starting values ({', '.join(PRESETS['dqn' if cls is DQNConfig else 'td3'])}; default table1, "
                     "Table I); other options override them")  # fmt: skip
        parser.add_argument(flag, dest=field.name, type=kind, default=None, help=help_)


def _cmd_train(args: argparse.Namespace) -> int:
    cls = DQNConfig if args.algorithm == "dqn" else TD3Config
    values = {f.name: getattr(args, f.name) for f in dataclasses.fields(cls) if getattr(args, f.name) is not None}
    saved = Path(args.out) / "config.json"
    if args.resume and saved.exists() and "preset" not in values:
        # A resumed run starts from its own config, so `--resume --out DIR` is enough (a run started from a preset
        # would otherwise differ from the Table I defaults); the options given change what they name, and
        # train_dqn / train_td3 refuse changes outside the resumable fields.
        from benchmark.agents.folder import load_config  # torch: imported only when a command needs it

        own = load_config(Path(args.out))
        if not isinstance(own, cls):
            raise AgentConfigError(f"{args.out!r} holds a {type(own).__name__[:-6].upper()} agent; resume it with "
                                   f"`scenebench train {type(own).__name__[:-6].lower()} --resume --out {args.out}`")
        config = dataclasses.replace(own, **values)
    else:
        config = preset_config(args.algorithm, values.pop("preset", "table1"), **values)
    start = time.perf_counter()
    if args.algorithm == "dqn":
        from benchmark.agents.dqn import train_dqn

        out = train_dqn(config, Path(args.out), resume=args.resume, progress=not args.no_progress)
    else:
        from benchmark.agents.td3 import train_td3

        out = train_td3(config, Path(args.out), resume=args.resume, progress=not args.no_progress)
    print(f"agent written to {out} in {time.perf_counter() - start:.0f} s; evaluate with "
          f"`scenebench run --policy {args.algorithm}:{out} --out RUN`")  # fmt: skip
    return 0


def _cmd_select(args: argparse.Namespace) -> int:
    from benchmark.agents.select import select_checkpoint

    frame = select_checkpoint(args.agent_dir, args.episodes, args.seed, args.workers, args.from_step,
                              progress=not args.no_progress)  # fmt: skip
    print(frame.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    best = json.loads((Path(args.agent_dir) / "config.json").read_text())["selected"]
    grid = f"up to step {best['visits_up_to_step']}" if best.get("visits_up_to_step") else "of all training steps"
    print(f"model.pt <- {best['checkpoint']} (validation SR {best['validation_sr']:.2f}), visits.npy {grid}; "
          "last weights and full visit grid: model_last.pt, visits_last.npy")  # fmt: skip
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``train dqn`` and ``train td3``."""
    train = sub.add_parser("train", help="train a DRL agent (DQN or TD3, paper Sec. IV)")
    algos = train.add_subparsers(dest="algorithm", required=True)
    for name, cls in (("dqn", DQNConfig), ("td3", TD3Config)):
        p = algos.add_parser(name, help=f"train the local-map {name.upper()} agent (Table I defaults)")
        p.add_argument("--out", required=True, help="agent folder to write")
        p.add_argument("--resume", action="store_true", help="continue from OUT/checkpoints/latest.pt")
        p.add_argument("--no-progress", action="store_true", help="no progress bar")
        _add_config_options(p, cls)
        p.set_defaults(func=_cmd_train)
    sel = algos.add_parser("select", help="evaluate every checkpoint on held-out episodes; ship the best as model.pt")
    sel.add_argument("agent_dir")
    sel.add_argument("--episodes", type=int, default=100, help="validation episodes in the training scene")
    sel.add_argument("--seed", type=int, default=1000, help="seed of the validation episodes (not the suite's)")
    sel.add_argument("--workers", type=int, default=1)
    sel.add_argument("--from-step", type=int, default=0, help="skip checkpoints before this env step")
    sel.add_argument("--no-progress", action="store_true")
    sel.set_defaults(func=_cmd_select)


def main(argv: Sequence[str] | None = None) -> int:
    """Standalone entry point (``python -m benchmark.agents.cli``)."""
    from metrics.errors import ScenebenchError

    parser = argparse.ArgumentParser(prog="scenebench")
    register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ScenebenchError as err:
        print(f"scenebench: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
