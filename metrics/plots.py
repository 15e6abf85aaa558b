"""PNG plots of the report (matplotlib, Agg backend): the paper's Figs. "simulation" and "metrics" and more.

Every function draws from one declared table (the ones :func:`metrics.report.build_tables` returns) and writes one
PNG; none computes statistics of its own, so a plot shows exactly the numbers of its table. Legends sit outside the
axes, to their right, so that they hide no data; the saved image is cropped to what was drawn. Policies are named by
:func:`policy_labels`, which the report's HTML tables share.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

__all__ = [
    "plot_binned",
    "plot_observations",
    "plot_per_scene",
    "plot_predictor_comparison",
    "plot_ranking",
    "plot_sr_vs_metrics",
    "plot_sr_vs_ss_local",
    "policy_labels",
]

DPI = 110
_PATH_SEP = re.compile(r"[\\/]+")


def _tail(part: str, depth: int) -> str:
    """The last ``depth`` folders of a path-like part (``data/agents/a`` -> ``a``); other parts as they are."""
    if not _PATH_SEP.search(part):
        return part
    pieces = [p for p in _PATH_SEP.split(part) if p not in ("", ".")]
    return "/".join(pieces[-depth:]) if pieces else part


def _depth(spec: str) -> int:
    """The most folders any path-like part of ``spec`` has (how far a label can grow)."""
    return max((len([p for p in _PATH_SEP.split(part) if p not in ("", ".")]) for part in spec.split(":")
                if _PATH_SEP.search(part)), default=1)  # fmt: skip


def policy_labels(policies: Iterable[str]) -> dict[str, str]:
    """Short, unambiguous labels of policy ids for plots and tables.

    Every ``:``-separated part of an id that is a path keeps only its last folder: ``td3:data/agents/td3-local-map-a``
    -> ``td3:td3-local-map-a``, ``/abs/path/to/agent`` -> ``agent``, ``path/to/file.py:make`` -> ``file.py:make``;
    registered ids (``apf``) and ``module:factory`` ids stay as they are. Ids whose labels would collide keep one
    more folder at a time until they differ (``td3:runs/a/final``, ``td3:runs/b/final`` -> ``td3:a/final``,
    ``td3:b/final``), and keep the whole id when no folder tells them apart.

    Args:
        policies: Policy ids (repeats are fine).

    Returns:
        ``{policy id: label}``, distinct labels for distinct ids.
    """
    ids = sorted({str(p) for p in policies})
    depth = dict.fromkeys(ids, 1)
    full: set[str] = set()

    def label(spec: str) -> str:
        return spec if spec in full else ":".join(_tail(part, depth[spec]) for part in spec.split(":"))

    while True:
        groups: dict[str, list[str]] = {}
        for spec in ids:
            groups.setdefault(label(spec), []).append(spec)
        clashes = [members for members in groups.values() if len(members) > 1]
        if not clashes:
            return {spec: label(spec) for spec in ids}
        for members in clashes:
            growing = [m for m in members if m not in full and depth[m] < _depth(m)]
            for m in growing:
                depth[m] += 1
            if not growing:
                full.update(members)


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, bbox_inches="tight")  # a legend outside the axes stays in the picture
    plt.close(fig)
    return path


def _outside_legend(ax, **kw) -> None:
    """The axes' legend right of it, top-aligned (one column up to 16 entries): it hides no data point."""
    n = len(kw["handles"]) if "handles" in kw else len(ax.get_legend_handles_labels()[0])
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=7, ncol=1 if n <= 16 else 2,
              **kw)  # fmt: skip


def plot_sr_vs_ss_local(points: pd.DataFrame, colour_by: str, path: Path, x: str = "ss_local") -> Path:
    """Scatter of SR (with Wilson bars) against ``x`` per (policy, scene), coloured by ``colour_by`` (Fig. a, b).

    Args:
        points: Point table: ``sr``, ``sr_low``, ``sr_high``, ``x`` and ``colour_by`` columns.
        colour_by: ``"policy"`` or ``"scene"``.
        path: PNG to write.
        x: Predictor column.
    """
    fig, ax = plt.subplots(figsize=(7.5, 4))  # the legend takes the right ~2 inches
    groups = points.groupby(colour_by, sort=True)
    cmap = plt.get_cmap("tab10" if len(groups) <= 10 else "tab20")  # tab20's pairs look alike for a few keys
    for i, (key, part) in enumerate(groups):
        err = _interval_err(part)
        ax.errorbar(part[x], part["sr"], yerr=err, fmt="o", ms=5, capsize=2, color=cmap(i % cmap.N), label=str(key))
    ax.set_xlabel(x)
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.05, 1.05)
    ax.xaxis.set_major_locator(MaxNLocator(6))
    ax.invert_xaxis()
    _outside_legend(ax, title=colour_by)
    ax.set_title(f"SR vs {x}, by {colour_by}")
    return _save(fig, path)


def plot_binned(bins: pd.DataFrame, path: Path, x: str = "ss_local") -> Path:
    """Mean and std of SR per equal-width bin of ``x`` (Fig. c); ``bins`` from :func:`metrics.stats.binned`."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    full = bins[bins["n"] > 0]
    ax.errorbar(full["centre"], full["mean"], yerr=full["std"].fillna(0), fmt="s-", capsize=3)
    for _, row in full.iterrows():
        ax.annotate(f"n={int(row['n'])}", (row["centre"], row["mean"]), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")  # fmt: skip
    ax.set_xlabel(f"{x} (bin centre)")
    ax.set_ylabel("success rate, mean ± std")
    ax.invert_xaxis()
    ax.set_title(f"SR in {len(bins)} equal bins of {x}")
    return _save(fig, path)


def plot_per_scene(per_scene: pd.DataFrame, path: Path) -> Path:
    """Mean and std over policies of SR and SS_local per scene (Fig. d)."""
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ax.errorbar(per_scene["ss_local_mean"], per_scene["sr_mean"], xerr=per_scene["ss_local_std"].fillna(0),
                yerr=per_scene["sr_std"].fillna(0), fmt="o", capsize=3)  # fmt: skip
    for _, row in per_scene.iterrows():
        ax.annotate(str(row["scene"]), (row["ss_local_mean"], row["sr_mean"]), xytext=(4, 4),
                    textcoords="offset points")  # fmt: skip
    ax.set_xlabel("ss_local, mean ± std over policies")
    ax.set_ylabel("success rate, mean ± std")
    ax.invert_xaxis()
    ax.set_title("per scene")
    return _save(fig, path)


def plot_sr_vs_metrics(points: pd.DataFrame, path: Path, metrics: tuple[str, ...] = ("l1", "l2", "ss_global")) -> Path:
    """SR against the Discussion's baselines and SS_global, one panel each (Fig. "metrics")."""
    present = [m for m in metrics if m in points]
    fig, axes = plt.subplots(1, max(len(present), 1), figsize=(4 * max(len(present), 1), 3.6), squeeze=False)
    cmap = plt.get_cmap("tab10")
    for ax, m in zip(axes[0], present, strict=False):
        for i, (key, part) in enumerate(points.groupby("policy", sort=True)):
            ax.plot(part[m], part["sr"], "o", color=cmap(i % 10), label=str(key))
        ax.set_xlabel(m)
        ax.set_ylabel("success rate")
        ax.set_ylim(-0.05, 1.05)
    if present:
        _outside_legend(axes[0][len(present) - 1], title="policy")
    return _save(fig, path)


def plot_predictor_comparison(comparison: pd.DataFrame, path: Path) -> Path:
    """Bars of leave-one-scene-out deviance explained and rank correlation per predictor set."""
    fig, axes = plt.subplots(1, 2, figsize=(10, max(3, 0.28 * len(comparison) + 1)), sharey=True)
    y = np.arange(len(comparison))
    axes[0].barh(y, comparison["cv_deviance_explained"].clip(lower=-1))
    axes[0].set_xlabel("CV deviance explained (clipped at -1)")
    err = np.vstack([comparison["cv_spearman"] - comparison["cv_spearman_low"],
                     comparison["cv_spearman_high"] - comparison["cv_spearman"]]).clip(min=0)  # fmt: skip
    axes[1].barh(y, comparison["cv_spearman"], xerr=np.nan_to_num(err), capsize=2)
    axes[1].set_xlabel("CV Spearman of predicted vs observed SR")
    axes[0].set_yticks(y, comparison["predictor"], fontsize=7)
    axes[0].invert_yaxis()
    return _save(fig, path)


def _interval_err(frame: pd.DataFrame) -> np.ndarray:
    """(2, N) error-bar lengths of an SR interval, clipped at 0: a Wilson bound can sit a rounding error on the
    wrong side of its estimate (SR = 0 or 1), which matplotlib refuses."""
    return np.clip(np.vstack([frame["sr"] - frame["sr_low"], frame["sr_high"] - frame["sr"]]), 0.0, None)


def plot_ranking(ranking: pd.DataFrame, path: Path) -> Path:
    """Scenes from easiest to hardest: SR with Wilson interval, coloured by tier."""
    fig, ax = plt.subplots(figsize=(7, 3.6))
    colours = {"easy": "tab:green", "medium": "tab:orange", "hard": "tab:red"}
    x = np.arange(len(ranking))
    err = _interval_err(ranking)
    ax.bar(x, ranking["sr"], yerr=err, capsize=3, color=[colours.get(t, "tab:blue") for t in ranking["tier"]])
    _outside_legend(ax, handles=[Patch(color=c, label=tier) for tier, c in colours.items()], title="tier")
    ax.set_xticks(x, ranking["scene"].astype(str))
    ax.set_ylabel("pooled success rate")
    ax.set_ylim(0, 1.05)
    ax.set_title("difficulty ranking (easy → hard)")
    return _save(fig, path)


def plot_observations(table: pd.DataFrame, path: Path) -> Path:
    """Fig. "comp": mean +- std over agents of SR, and mean navigation time, per (algorithm, observation) against
    SS_global, one line each.

    Args:
        table: One row per (``kind``, ``observation``, ``scene``) with ``ss_global``, ``sr_mean``, ``sr_std`` and
            ``time_mean`` (s).
        path: PNG to write.
    """
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6))
    for (kind, obs), g in table.groupby(["kind", "observation"]):
        g = g.sort_values("ss_global")
        axes[0].errorbar(g["ss_global"], g["sr_mean"], yerr=g["sr_std"].fillna(0), fmt="o-", capsize=2,
                         label=f"{kind}/{obs}")  # fmt: skip
        axes[1].plot(g["ss_global"], g["time_mean"], "o-", label=f"{kind}/{obs}")
    axes[0].set_ylabel("success rate, mean ± std over agents")
    axes[1].set_ylabel("navigation time of successes, s")
    for ax in axes:
        ax.set_xlabel("SS_global to the training scene")
        ax.invert_xaxis()
    _outside_legend(axes[1], title="algorithm/observation")
    return _save(fig, path)
