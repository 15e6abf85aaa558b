"""Curricula: monotone stage orders, cover sets against a known optimum, scenes generated to a similarity band."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import numpy as np
import pytest

from metrics.similarity import ss_global
from scenebench_cli import main
from scenegen.curriculum import (
    PoolScene,
    SimilarityCache,
    blocked_share,
    build_curriculum,
    cover,
    cover_objective,
    generate_to_similarity,
    greedy_cover,
    load_curriculum,
)
from scenegen.errors import SceneGenerationError, ScenegenError
from scenegen.export import load_grid
from scenegen.families import generate_scene
from scenegen.raster import rasterize
from scenegen.suites import DATA_DIR


def small_pool(n: int = 8) -> list[PoolScene]:
    """Small 4 x 4 m clutter scenes of rising density (80 x 80 px: 4 windows each, fast to match)."""
    pool = []
    for i in range(n):
        scene = generate_scene("clutter", {"width_m": 4.0, "height_m": 4.0, "density": 0.02 + 0.015 * i}, seed=i)
        pool.append(PoolScene(f"s{i}", Path("."), "", rasterize(scene)))
    return pool


@pytest.fixture()
def cache(tmp_path: Path) -> SimilarityCache:
    return SimilarityCache(tmp_path / "ss.jsonl")


@pytest.mark.parametrize("order", ["similarity", "complexity", "mixed"])
def test_every_stage_order_is_monotone_in_its_score(order: str, cache: SimilarityCache) -> None:
    pool = small_pool()
    cur = build_curriculum(
        pool, pool[0], order, stages=3, complexity=blocked_share, complexity_name="blocked_share", cache=cache
    )
    flat = [s for stage in cur["stages"] for s in stage["scenes"]]
    assert [s["rank"] for s in flat] == list(range(len(pool)))
    assert [len(st["scenes"]) for st in cur["stages"]] == [3, 3, 2]
    sims = np.array([s["ss_global"] for s in flat])
    comps = np.array([s["complexity"] for s in flat])
    if order == "similarity":
        assert np.all(np.diff(sims) <= 0)
        assert flat[0]["id"] == "s0"  # the reference is most similar to itself
    elif order == "complexity":
        assert np.all(np.diff(comps) >= 0)
    else:
        rank_sim = np.argsort(np.argsort(-sims, kind="stable"), kind="stable")
        rank_comp = np.argsort(np.argsort(comps, kind="stable"), kind="stable")
        assert np.all(np.diff((rank_sim + rank_comp) / 2) >= 0)


def test_similarity_scores_are_the_library_values_and_cached(cache: SimilarityCache) -> None:
    pool = small_pool(4)
    cur = build_curriculum(pool, pool[1], "similarity", stages=1, cache=cache)
    by_id = {s["id"]: s["ss_global"] for s in cur["stages"][0]["scenes"]}
    for p in pool:
        assert by_id[p.id] == pytest.approx(ss_global(pool[1].grid, p.grid).score, abs=1e-12)
    assert cache.misses == 4
    again = SimilarityCache(cache.path)  # a new process reads the file
    build_curriculum(pool, pool[1], "similarity", stages=1, cache=again)
    assert again.hits == 4 and again.misses == 0


def test_a_curriculum_can_start_in_its_reference_scene_and_keeps_the_pool_order_after_it(cache) -> None:
    pool = small_pool(6)
    reference = PoolScene("ref", Path("."), "paper12-v0", pool[2].grid)
    plain = build_curriculum(pool, reference, "similarity", stages=2, cache=cache)
    first = build_curriculum(pool, reference, "similarity", stages=2, cache=cache, reference_first=True)
    assert [s["stage"] for s in first["stages"]] == [0, 1, 2]
    (own,) = first["stages"][0]["scenes"]
    assert (own["id"], own["suite"], own["rank"]) == ("ref", "paper12-v0", -1)
    assert own["ss_global"] == pytest.approx(ss_global(reference.grid, reference.grid).score, abs=1e-12)
    assert [st["scenes"] for st in first["stages"][1:]] == [st["scenes"] for st in plain["stages"]]
    assert first["params"]["reference_first"] and not plain["params"]["reference_first"]


def test_greedy_cover_finds_the_known_optimum_and_beats_random() -> None:
    # Test scene j is covered (0.9) only by pool scene 2j; odd pool scenes are decoys at 0.25 for every test.
    tests, pool = 4, 10
    matrix = np.full((pool, tests), 0.1)
    matrix[1::2] = 0.25
    for j in range(tests):
        matrix[2 * j, j] = 0.9
    best = max(itertools.combinations(range(pool), 4), key=lambda c: cover_objective(matrix, c))
    assert sorted(best) == [0, 2, 4, 6]  # the known optimum, by brute force
    assert sorted(greedy_cover(matrix, 4, "mean")) == [0, 2, 4, 6]
    matrix[1::2] = 0.05  # with decoys worse than the floor, the worst-case greedy finds the optimum too
    assert sorted(greedy_cover(matrix, 4, "worst")) == [0, 2, 4, 6]
    matrix[1::2] = 0.25
    rng = np.random.default_rng(0)
    random_mean = np.mean([cover_objective(matrix, rng.choice(pool, 4, replace=False)) for _ in range(200)])
    assert cover_objective(matrix, [0, 2, 4, 6]) == pytest.approx(0.9)
    assert random_mean < 0.9


def test_cover_on_real_maps_beats_a_random_choice(cache: SimilarityCache) -> None:
    pool = small_pool(8)
    tests = [pool[1], pool[6]]
    result = cover(pool, tests, budget=2, cache=cache, random_draws=100, seed=1)
    assert set(result.chosen) == {1, 6}  # each test scene is best covered by itself
    assert result.coverage == pytest.approx(1.0, abs=1e-6)
    assert result.coverage > result.random_mean


def test_targeted_generation_returns_only_scenes_inside_the_band(tmp_path: Path, cache: SimilarityCache) -> None:
    reference = small_pool(1)[0]
    presets = [{"width_m": 4.0, "height_m": 4.0, "density": d} for d in (0.02, 0.05, 0.08)]
    folders, report = generate_to_similarity(
        "clutter",
        reference,
        (0.3, 0.9),
        3,
        tmp_path / "out",
        seed=100,
        budget=60,
        cache=cache,
        presets=presets,
        progress=False,
    )
    assert len(folders) == 3 and report["accepted"] == 3 and 0 < report["acceptance_rate"] <= 1
    for folder in folders:
        value = ss_global(reference.grid, load_grid(folder)).score
        assert 0.3 <= value <= 0.9


def test_an_unreachable_band_fails_clearly(tmp_path: Path, cache: SimilarityCache) -> None:
    reference = small_pool(1)[0]
    presets = [{"width_m": 4.0, "height_m": 4.0, "density": 0.05}]
    with pytest.raises(SceneGenerationError, match=r"only 0 of 2 .* within 5 tries"):
        generate_to_similarity(
            "clutter",
            reference,
            (0.999, 1.0),
            2,
            tmp_path,
            seed=7,
            budget=5,
            cache=cache,
            presets=presets,
            progress=False,
        )


def test_curriculum_cli_writes_a_loadable_file(tmp_path: Path, capsys) -> None:
    pool_dir = tmp_path / "pool"
    for i in range(3):
        assert (
            main(
                [
                    "generate",
                    "--family",
                    "clutter",
                    "--set",
                    "width_m=4",
                    "--set",
                    "height_m=4",
                    "--seed",
                    str(i),
                    "--out",
                    str(pool_dir),
                ]
            )
            == 0
        )
    out = tmp_path / "curriculum.json"
    ref = next(pool_dir.iterdir())
    assert (
        main(
            [
                "curriculum",
                "--pool",
                str(pool_dir),
                "--reference",
                str(ref),
                "--stages",
                "2",
                "--out",
                str(out),
                "--cache",
                str(tmp_path / "c.jsonl"),
            ]
        )
        == 0
    )
    data = load_curriculum(out)
    assert data["order"] == "similarity" and sum(len(s["scenes"]) for s in data["stages"]) == 3
    json.loads(out.read_text())
    # two pools mix (a scene given twice counts once), and the reference can come first
    other = tmp_path / "other"
    assert main(["generate", "--family", "clutter", "--set", "width_m=4", "--set", "height_m=4", "--seed", "9",
                 "--out", str(other)]) == 0  # fmt: skip
    mixed = tmp_path / "mixed.json"
    assert main(["curriculum", "--pool", str(pool_dir), "--pool", str(other), "--pool", str(pool_dir),
                 "--reference", str(ref), "--reference-first", "--stages", "2", "--out", str(mixed),
                 "--cache", str(tmp_path / "c.jsonl")]) == 0  # fmt: skip
    data = load_curriculum(mixed)
    ids = [s["path"] for st in data["stages"][1:] for s in st["scenes"]]
    assert len(data["stages"]) == 3 and len(ids) == len(set(ids)) == 4
    assert data["stages"][0]["scenes"][0]["path"] == str(ref)


def test_bad_curriculum_input_is_refused(tmp_path: Path, cache: SimilarityCache) -> None:
    pool = small_pool(3)
    with pytest.raises(ScenegenError, match="stages"):
        build_curriculum(pool, pool[0], stages=5, cache=cache)
    (tmp_path / "bad.json").write_text('{"format": "other"}')
    with pytest.raises(ScenegenError, match="scenebench-curriculum"):
        load_curriculum(tmp_path / "bad.json")
    assert (DATA_DIR / "suites" / "paper12-v0").exists()


def test_schedule_advances_a_stage_when_the_windowed_success_rate_meets_the_threshold() -> None:
    from scenegen.curriculum import CurriculumSchedule

    curriculum = {"stages": [{"scenes": [{"id": "x"}]}, {"scenes": [{"id": "y"}]}, {"scenes": [{"id": "z"}]}]}
    schedule = CurriculumSchedule(curriculum, window=4, threshold=0.75)
    outcomes = [True, False, False, False, True, True, True]  # last 4: F T T T -> 0.75 at episode 7
    advanced = [schedule.record(o) for o in outcomes]
    assert advanced == [False] * 6 + [True] and schedule.stage == 1 and schedule.scenes == [{"id": "y"}]
    for _ in range(3):
        assert not schedule.record(True)  # a fresh window: 3 episodes are not enough
    assert schedule.record(True) and schedule.stage == 2
    for _ in range(4):
        schedule.record(True)
    assert schedule.finished and schedule.stage == 2 and schedule.advanced_at == [7, 11]


def test_a_batch_gives_every_pair_its_own_value_and_computes_only_what_is_missing(cache: SimilarityCache) -> None:
    pool = small_pool(4)
    odd = generate_scene("clutter", {"width_m": 5.0, "height_m": 3.5, "density": 0.05}, seed=9)
    tests = [p.grid for p in pool] + [rasterize(odd), pool[2].grid]  # another size, and one map twice
    first = cache.ss_global(pool[0].grid, tests[1])
    assert cache.misses == 1
    values = cache.ss_global_many(pool[0].grid, tests)
    assert values == [ss_global(pool[0].grid, t).score for t in tests]  # to the bit, pair by pair
    assert values[1] == first and values[5] == values[2]
    assert (cache.misses, cache.hits) == (1 + 4, 2)  # the known pair and the repeated map are not matched again
    assert len(cache.path.read_text().splitlines()) == 5
