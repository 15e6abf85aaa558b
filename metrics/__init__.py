"""Pure numerics on arrays and tables: scene similarity (paper Sec. V), complexity and statistics.

The public API, imported on first use (:mod:`metrics.exports`): similarity (Eqs. 13-17), the complexity measures,
the episode scores, the statistics and the report, and the exception root :class:`ScenebenchError`.
"""

from metrics.exports import lazy_exports

_API = {
    **dict.fromkeys(("CoarseSearch", "global_obstacle_map", "ss_global", "ss_global_many", "ss_local", "ss_score",
                     "visit_weights", "l1_norm", "l2_norm"), "metrics.similarity"),
    **dict.fromkeys(("COMPLEXITY_MEASURES", "barn_measures", "scene_barn_measures", "scene_complexity"),
                    "metrics.complexity"),
    **dict.fromkeys(("OUTCOMES", "barn_score", "spl", "success_rate"), "metrics.scores"),
    **dict.fromkeys(("compare_predictors", "difficulty_ranking", "glm_fit", "success_rates", "wilson_interval"),
                    "metrics.stats"),
    **dict.fromkeys(("shortest_path_length", "shortest_path_lengths"), "metrics.paths"),
    "write_report": "metrics.report",
    "MetricsError": "metrics.errors",
    "ScenebenchError": "metrics.scenebench_error",
}
__all__ = sorted(_API)
__getattr__, __dir__ = lazy_exports(__name__, _API)
