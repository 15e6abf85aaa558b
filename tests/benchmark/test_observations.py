"""Observations against independent references: Eq. 9 / Eq. 10 computed here, per-pixel loops, hand-built scans."""

from __future__ import annotations

import math
import warnings

import cv2
import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_space_limit
from gymnasium.utils.passive_env_checker import check_obs, check_observation_space
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmark.errors import ObservationError
from benchmark.observations import (
    LocalMap,
    Observation,
    SensorFrame,
    get_observation,
    local_map_action,
    observation_names,
)

R, W, H = 0.05, 60, 60
RANGE_MAX = 3.5


def frame(
    ranges,
    angles,
    *,
    range_max: float = RANGE_MAX,
    goal: tuple[float, float] = (1.0, 0.0),
    velocity: tuple[float, float] = (0.1, 0.2),
    radius: float = 0.15,
) -> SensorFrame:
    return SensorFrame(
        ranges=np.asarray(ranges, dtype=np.float32),
        angles=np.asarray(angles, dtype=np.float32),
        range_max=range_max,
        goal_distance=goal[0],
        goal_angle=goal[1],
        velocity=velocity,
        robot_radius=radius,
    )


def scan_angles(beams: int, fov_deg: float = 360.0) -> np.ndarray:
    """Beam angles, rad: from -fov/2 counter-clockwise, evenly spaced (a 360 deg scan excludes its end)."""
    if fov_deg >= 360.0:
        return np.deg2rad(-180.0 + np.arange(beams) * 360.0 / beams)
    return np.deg2rad(np.linspace(-fov_deg / 2, fov_deg / 2, beams))


def eq9_pixel(rho: float, theta: float, res: float = R, width: int = W, height: int = H) -> tuple[int, int]:
    """(row, col) from Eq. 9 with the documented floor convention, computed with Python floats."""
    x_i = rho * math.cos(theta) / res + width / 2
    y_i = -rho * math.sin(theta) / res + height / 2
    return math.floor(y_i + 1e-4), math.floor(x_i + 1e-4)


def loop_disc(height: int, width: int, row: int, col: int, radius_px: float) -> np.ndarray:
    out = np.zeros((height, width), dtype=np.float32)
    for r in range(height):
        for c in range(width):
            if (r - row) ** 2 + (c - col) ** 2 <= radius_px**2 + 1e-9:
                out[r, c] = 1.0
    return out


def loop_local_map(f: SensorFrame, res: float = R, width: int = W, height: int = H, kernel: int = 5) -> np.ndarray:
    """A straightforward per-beam / per-pixel reference of M = [M_o, M_p, M_g]."""
    out = np.zeros((3, height, width), dtype=np.float32)
    half = kernel // 2
    for rho, theta in zip(f.ranges.tolist(), f.angles.tolist(), strict=True):
        if not math.isfinite(rho) or rho < 0 or rho >= f.range_max - 1e-6:
            continue
        row, col = eq9_pixel(rho, theta, res, width, height)
        if not (0 <= row < height and 0 <= col < width):
            continue
        out[0, max(row - half, 0) : row + half + 1, max(col - half, 0) : col + half + 1] = 1.0
    radius_px = f.robot_radius / res
    out[1] = loop_disc(height, width, math.floor(height / 2), math.floor(width / 2), radius_px)
    d, a = f.goal_distance, f.goal_angle
    cos_term = res * width / (2 * abs(math.cos(a))) if abs(math.cos(a)) > 1e-12 else math.inf
    sin_term = res * height / (2 * abs(math.sin(a))) if abs(math.sin(a)) > 1e-12 else math.inf
    row, col = eq9_pixel(min(d, cos_term, sin_term), a, res, width, height)
    out[2] = loop_disc(height, width, min(max(row, 0), height - 1), min(max(col, 0), width - 1), radius_px)
    return out


def random_frame(rng: np.random.Generator, beams: int | None = None) -> SensorFrame:
    beams = int(rng.integers(1, 721)) if beams is None else beams
    range_max = float(rng.uniform(1.0, 3.5))
    ranges = rng.uniform(0.0, range_max * 1.1, beams)
    ranges[rng.random(beams) < 0.1] = range_max
    ranges[rng.random(beams) < 0.02] = np.inf
    ranges = np.minimum(ranges, range_max)
    angles = rng.uniform(-2 * np.pi, 2 * np.pi, beams)
    return frame(
        ranges,
        angles,
        range_max=range_max,
        goal=(float(rng.uniform(0, 20)), float(rng.uniform(-np.pi, np.pi))),
        velocity=(float(rng.uniform(-0.5, 0.5)), float(rng.uniform(-3, 3))),
        radius=float(rng.uniform(0.0, 0.4)),
    )


# ----------------------------------------------------------------------------------------------- local map: M_o


@pytest.mark.parametrize(
    ("rho", "theta"),
    [(1.0, 0.3), (0.73, -2.1), (1.2, 2.9), (0.4, 1.57), (1.48, 0.01), (1.45, -0.78), (0.06, 0.5)],
)
def test_single_beam_lands_at_eq9_pixel_and_dilates_to_a_clipped_5x5_square(rho: float, theta: float) -> None:
    f = frame([rho], [theta])
    row, col = eq9_pixel(float(np.float32(rho)), float(np.float32(theta)))
    undilated = LocalMap(kernel=1).obstacle_map(f)
    assert np.argwhere(undilated).tolist() == [[row, col]]
    expected = np.zeros((H, W), dtype=np.float32)
    expected[max(row - 2, 0) : row + 3, max(col - 2, 0) : col + 3] = 1.0
    got = LocalMap().obstacle_map(f)
    np.testing.assert_array_equal(got, expected)
    assert got.sum() == (min(row + 2, H - 1) - max(row - 2, 0) + 1) * (min(col + 2, W - 1) - max(col - 2, 0) + 1)


@pytest.mark.parametrize("rho", [1.0, 1.0 - 5e-7, math.inf, math.nan])
def test_no_return_beams_leave_the_obstacle_map_empty(rho: float) -> None:
    # range_max 1 m puts a max-range endpoint inside the 1.5 m half-width: only the no-return rule drops it
    f = frame([rho], [0.2], range_max=1.0)
    assert LocalMap().obstacle_map(f).sum() == 0
    assert LocalMap().obstacle_map(frame([1.0 - 1e-3], [0.2], range_max=1.0)).sum() == 25


def test_beams_outside_the_map_are_dropped() -> None:
    # x_I = 1.6 / 0.05 + 30 = 62 > W; the diagonal one is inside x but outside y; the last one is inside
    f = frame([1.6, 1.6, 2.0, 1.0], [0.0, math.pi / 2, 0.9, 0.0])
    got = LocalMap(kernel=1).obstacle_map(f)
    assert np.argwhere(got).tolist() == [list(eq9_pixel(1.0, 0.0))]


def test_wall_one_metre_ahead_is_the_vertical_line_of_eq9() -> None:
    thetas = np.deg2rad(np.arange(-30, 31))
    f = frame(1.0 / np.cos(thetas), thetas)
    got = LocalMap(kernel=1).obstacle_map(f)
    column = math.floor(1.0 / R + W / 2)
    rows = sorted({math.floor(-math.tan(t) / R + H / 2 + 1e-4) for t in thetas.tolist()})
    assert set(np.nonzero(got)[1].tolist()) == {column}
    assert np.nonzero(got[:, column])[0].tolist() == rows
    dilated = LocalMap().obstacle_map(f)
    assert set(np.nonzero(dilated)[1].tolist()) == set(range(column - 2, column + 3))


# ----------------------------------------------------------------------------------------------- M_p and M_g


@pytest.mark.parametrize("radius", [0.0, 0.05, 0.15, 0.17, 0.3, 0.5])
def test_position_disc_has_the_area_of_a_disc_and_is_centred(radius: float) -> None:
    mp = LocalMap().position_map(frame([1.0], [0.0], radius=radius))
    r_px = radius / R
    # a pixel is counted iff its centre is within r: the digital disc lies between the discs of radius r -+ sqrt(2)/2
    assert abs(mp.sum() - math.pi * r_px**2) <= math.pi * (math.sqrt(2) * r_px + 0.5)
    rows, cols = np.nonzero(mp)
    assert rows.mean() == H / 2 and cols.mean() == W / 2
    assert mp[H // 2, W // 2] == 1.0
    np.testing.assert_array_equal(mp, loop_disc(H, W, H // 2, W // 2, r_px))


def test_default_robot_disc_is_the_29_pixel_digital_disc_of_radius_3() -> None:
    # 0.15 / 0.05 is 2.9999999999999996 in floating point: the 4 pixels at distance exactly 3 must stay in
    assert LocalMap().position_map(frame([1.0], [0.0])).sum() == 29


@pytest.mark.parametrize(
    ("alpha", "edge"),
    [(0.0, (None, W - 1)), (math.pi / 2, (0, None)), (math.pi / 4, (0, W - 1)), (-3 * math.pi / 4, (H - 1, 0))],
)
def test_far_goal_disc_sits_on_the_map_edge(alpha: float, edge: tuple[int | None, int | None]) -> None:
    f = frame([1.0], [0.0], goal=(10.0, alpha))
    lm = LocalMap()
    cos_term = R * W / (2 * abs(math.cos(alpha))) if abs(math.cos(alpha)) > 1e-12 else math.inf
    sin_term = R * H / (2 * abs(math.sin(alpha))) if abs(math.sin(alpha)) > 1e-12 else math.inf
    row, col = eq9_pixel(min(10.0, cos_term, sin_term), alpha)
    row, col = min(max(row, 0), H - 1), min(max(col, 0), W - 1)
    assert lm.goal_pixel(f) == (row, col)
    if edge[0] is not None:
        assert row == edge[0]
    if edge[1] is not None:
        assert col == edge[1]
    mg = lm.goal_map(f)
    assert mg[row, col] == 1.0
    np.testing.assert_array_equal(mg, loop_disc(H, W, row, col, 0.15 / R))


@pytest.mark.parametrize("alpha", [0.0, 0.7, math.pi / 2, 2.5, math.pi, -1.2, -3 * math.pi / 4])
def test_near_goal_disc_sits_at_the_eq9_position(alpha: float) -> None:
    f = frame([1.0], [0.0], goal=(0.5, alpha))
    row, col = eq9_pixel(0.5, alpha)
    assert LocalMap().goal_pixel(f) == (row, col)
    np.testing.assert_array_equal(LocalMap().goal_map(f), loop_disc(H, W, row, col, 0.15 / R))


def test_goal_disc_is_never_empty() -> None:
    rng = np.random.default_rng(4)
    lm = LocalMap()
    for _ in range(300):
        f = frame([1.0], [0.0], goal=(float(rng.uniform(0, 50)), float(rng.uniform(-np.pi, np.pi))), radius=0.0)
        assert lm.goal_map(f).sum() == 1.0


# ----------------------------------------------------------------------------------------------- whole map


@pytest.mark.parametrize(
    "map_settings",
    [{}, {"kernel": 3}, {"kernel": 1}, {"width": 40, "height": 50, "resolution": 0.1}, {"width": 61, "height": 61}],
)
def test_local_map_matches_the_loop_reference(map_settings: dict) -> None:
    rng = np.random.default_rng(9)
    lm = get_observation("local_map", **map_settings)
    ref_settings = {
        "res": map_settings.get("resolution", R),
        "width": map_settings.get("width", W),
        "height": map_settings.get("height", H),
        "kernel": map_settings.get("kernel", 5),
    }
    for _ in range(25):
        f = random_frame(rng)
        got = lm(f)
        assert got.dtype == np.float32 and got.shape == (3, ref_settings["height"], ref_settings["width"])
        np.testing.assert_array_equal(got, loop_local_map(f, **ref_settings))


@settings(max_examples=60, deadline=None)
@given(
    rho=st.floats(0.0, 4.0),
    theta=st.floats(-7.0, 7.0),
    d=st.floats(0.0, 30.0),
    alpha=st.floats(-math.pi, math.pi),
    radius=st.floats(0.0, 0.5),
)
def test_local_map_matches_the_loop_reference_for_any_single_beam(
    rho: float, theta: float, d: float, alpha: float, radius: float
) -> None:
    f = frame([rho, rho / 2], [theta, -theta], goal=(d, alpha), radius=radius)
    np.testing.assert_array_equal(LocalMap()(f), loop_local_map(f))


def room_scan(beams: int, pose=(1.1, 0.9, 0.3), room=(2.6, 2.0), pillar=(1.9, 1.3, 0.12)) -> SensorFrame:
    """Analytic scan of a rectangular room [0, w] x [0, h] with a round pillar, from a robot at (x, y, yaw)."""
    x0, y0, yaw = pose
    theta = scan_angles(beams)
    c, s = np.cos(theta + yaw), np.sin(theta + yaw)
    with np.errstate(divide="ignore", invalid="ignore"):
        to_x = np.where(c > 0, (room[0] - x0) / c, np.where(c < 0, -x0 / c, np.inf))
        to_y = np.where(s > 0, (room[1] - y0) / s, np.where(s < 0, -y0 / s, np.inf))
    dx, dy = pillar[0] - x0, pillar[1] - y0
    b = dx * c + dy * s
    disc = b * b - (dx * dx + dy * dy - pillar[2] ** 2)
    to_pillar = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    to_pillar = np.where(to_pillar > 0, to_pillar, np.inf)
    return frame(np.minimum.reduce([to_x, to_y, to_pillar, np.full(beams, RANGE_MAX)]), theta)


def test_obstacle_channel_overlaps_across_beam_counts_table_ii() -> None:
    full = room_scan(360)
    lm = LocalMap()
    reference = lm.obstacle_map(full) > 0
    ious = {}
    previous = reference
    for beams in (60, 30):
        step = 360 // beams
        subset = frame(full.ranges[::step], full.angles[::step])
        np.testing.assert_array_equal(subset.ranges, room_scan(360).ranges[::step])
        m_o = lm.obstacle_map(subset) > 0
        # the beams are a subset of the 360 (and the 30 of the 60) and dilation is monotone: containment is exact
        assert not np.any(m_o & ~previous)
        ious[beams] = (m_o & reference).sum() / (m_o | reference).sum()
        distance = cv2.distanceTransform((~m_o).astype(np.uint8), cv2.DIST_L2, 5)
        print(
            f"IoU({beams} vs 360 beams) = {ious[beams]:.3f}; "
            f"farthest 360-beam pixel from it {distance[reference].max():.2f} px"
        )
        previous = m_o
    # Table II: success barely moves down to 60 beams and drops a little at 30. Across a beam, 6 deg at the
    # <= 2.1 m a wall inside the map can be is <= 0.22 m = 4.4 px, under the 5 px kernel, so the 60-beam band is
    # mostly unbroken and only thinner (oblique walls stretch the gaps); at 12 deg (8.8 px) it breaks up. For this
    # room the measured IoUs are 0.84 and 0.65. The bounds sit just under them yet above what a broken pipeline
    # gives: shifting the 60-beam map by one pixel alone drops its IoU to 0.76, a 5 cm range bias to 0.72.
    assert ious[60] >= 0.8
    assert ious[30] >= 0.55
    assert ious[30] <= ious[60]


# ----------------------------------------------------------------------------------------------- action map


def test_local_map_action_replaces_the_robot_disc_by_the_action() -> None:
    m = LocalMap()(room_scan(360))
    fused = local_map_action(m, np.array([0.2, -0.7]))
    assert fused.shape == (5, H, W) and fused.dtype == np.float32
    np.testing.assert_array_equal(fused[:3], m)
    disc = m[1] != 0
    assert np.all(fused[3][disc] == np.float32(0.2)) and np.all(fused[3][~disc] == 0)
    assert np.all(fused[4][disc] == np.float32(-0.7)) and np.all(fused[4][~disc] == 0)


def test_local_map_action_works_on_numpy_and_torch_batches() -> None:
    torch = pytest.importorskip("torch")
    rng = np.random.default_rng(2)
    maps = np.stack([LocalMap()(random_frame(rng)) for _ in range(4)])
    actions = rng.uniform(-1, 1, (4, 2)).astype(np.float32)
    fused = local_map_action(maps, actions)
    assert fused.shape == (4, 5, H, W)
    for i in range(4):
        np.testing.assert_array_equal(fused[i], local_map_action(maps[i], actions[i]))
    fused_torch = local_map_action(torch.from_numpy(maps), torch.from_numpy(actions))
    assert isinstance(fused_torch, torch.Tensor) and fused_torch.dtype == torch.float32
    np.testing.assert_array_equal(fused_torch.numpy(), fused)


@pytest.mark.parametrize(("map_shape", "action_shape"), [((3, H, W), (3,)), ((2, 3, H, W), (2,)), ((4, H, W), (2,))])
def test_local_map_action_rejects_mismatched_shapes(map_shape, action_shape) -> None:
    with pytest.raises(ObservationError, match="local_map_action"):
        local_map_action(np.zeros(map_shape, np.float32), np.zeros(action_shape, np.float32))


# ----------------------------------------------------------------------------------------------- vector observations


def test_dense_is_the_normalised_scan_then_the_goal() -> None:
    ranges = np.linspace(0.1, RANGE_MAX, 360)
    ranges[7] = np.inf
    f = frame(ranges, scan_angles(360), goal=(4.0, -math.pi / 2))
    got = get_observation("dense")(f)
    expected = [min(r, RANGE_MAX) / RANGE_MAX for r in ranges.astype(np.float32).tolist()] + [0.4, -0.5]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    assert got[7] == 1.0


@pytest.mark.parametrize("beams", [359, 60, 720])
def test_dense_refuses_other_beam_counts(beams: int) -> None:
    with pytest.raises(ObservationError, match=f"beams=360.*{beams} beams"):
        get_observation("dense")(frame(np.ones(beams), scan_angles(beams)))


def test_sparse_picks_the_beams_at_minus_90_to_90_degrees() -> None:
    ranges = 0.1 + 0.009 * np.arange(360)  # beam i at -180 + i degrees: the -90 .. 90 samples are beams 90 .. 270
    f = frame(ranges, scan_angles(360), goal=(20.0, math.pi))
    got = get_observation("sparse")(f)
    expected = [float(np.float32(ranges[90 + 20 * k])) / RANGE_MAX for k in range(10)] + [1.0, 1.0]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)


def test_sparse_on_a_coarse_or_narrow_lidar() -> None:
    angles = scan_angles(30)  # 12 deg apart from -180
    ranges = 0.2 + 0.1 * np.arange(30)
    got = get_observation("sparse")(frame(ranges, angles))
    wanted = np.deg2rad(np.linspace(-90, 90, 10))
    nearest = [int(np.argmin([abs((a - w + np.pi) % (2 * np.pi) - np.pi) for a in angles])) for w in wanted]
    np.testing.assert_allclose(got[:10], np.float32(ranges[nearest]) / RANGE_MAX, atol=1e-6)
    with pytest.raises(ObservationError, match="nearest beam"):
        get_observation("sparse")(frame(np.ones(90), scan_angles(90, fov_deg=90)))


def test_minpool_takes_the_minimum_of_each_10_degree_sector() -> None:
    rng = np.random.default_rng(3)
    ranges = rng.uniform(0.2, RANGE_MAX, 360).astype(np.float32)
    f = frame(ranges, scan_angles(360), goal=(2.5, 1.0))
    got = get_observation("minpool")(f)
    expected = [ranges[10 * k : 10 * k + 10].min() / RANGE_MAX for k in range(36)] + [0.25, 1.0 / math.pi]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    raw = get_observation("ipaprec")(f)
    np.testing.assert_allclose(raw[:36], [ranges[10 * k : 10 * k + 10].min() for k in range(36)], atol=1e-6)
    np.testing.assert_array_equal(raw[36:], got[36:])


def test_minpool_places_a_lone_obstacle_in_its_sector_and_leaves_empty_sectors_free() -> None:
    # a 90 deg LiDAR: beams from -45 to 45 deg; one close return at 12.5 deg -> sector floor((12.5 + 180) / 10) = 19
    angles = scan_angles(91, fov_deg=90)
    ranges = np.full(91, RANGE_MAX)
    ranges[int(np.argmin(np.abs(angles - np.deg2rad(12.5))))] = 0.7
    got = get_observation("minpool")(frame(ranges, angles))
    expected = np.ones(36)
    expected[19] = 0.7 / RANGE_MAX
    np.testing.assert_allclose(got[:36], expected, atol=1e-6)


def test_ipaprec_refuses_a_longer_range_lidar() -> None:
    with pytest.raises(ObservationError, match="range_max=6"):
        get_observation("ipaprec")(frame(np.ones(360), scan_angles(360), range_max=6.0))
    assert get_observation("ipaprec", range_max=6.0).space().high[0] == 6.0


def test_goal_and_velocity_vectors_are_normalised_as_documented() -> None:
    f = frame([1.0], [0.0], goal=(3.0, -math.pi / 4), velocity=(0.125, -2.0))
    np.testing.assert_allclose(get_observation("goal_vector")(f), [0.3, -0.25], atol=1e-7)
    np.testing.assert_allclose(get_observation("velocity_vector")(f), [0.5, -1.0], atol=1e-7)
    np.testing.assert_allclose(get_observation("goal_vector", goal_range=2.0)(f), [1.0, -0.25], atol=1e-7)
    # alpha = -pi is the same bearing as pi: (-pi, pi] maps it to +1
    assert get_observation("goal_vector")(frame([1.0], [0.0], goal=(1.0, -math.pi)))[1] == 1.0


def test_ablation_inputs_are_local_map_channels_plus_vectors() -> None:
    f = frame(room_scan(360).ranges, scan_angles(360), goal=(3.0, 0.4), velocity=(0.2, 0.5))
    full = LocalMap()(f)
    vg = get_observation("goal_vector")(f)
    va = get_observation("velocity_vector")(f)
    cases = {
        "local_map_va": (full, va),
        "local_map_op_vg_va": (full[:2], np.concatenate([vg, va])),
        "local_map_o_vg": (full[:1], vg),
    }
    for name, (m, v) in cases.items():
        got = get_observation(name)(f)
        np.testing.assert_array_equal(got["map"], m)
        np.testing.assert_array_equal(got["vector"], v)


# ----------------------------------------------------------------------------------------------- spaces, registry


def frames_for(name: str, rng: np.random.Generator, count: int) -> list[SensorFrame]:
    if name in ("dense", "scan"):
        return [random_frame(rng, beams=360) for _ in range(count)]
    if name == "sparse":
        # sparse needs beams near -90..90 deg: full-circle scans with at least 18 beams
        out = []
        for _ in range(count):
            f = random_frame(rng, beams=int(rng.integers(18, 721)))
            out.append(frame(f.ranges, scan_angles(f.beams), range_max=f.range_max, velocity=f.velocity))
        return out
    return [random_frame(rng) for _ in range(count)]


@pytest.mark.parametrize("name", observation_names())
def test_every_output_is_in_the_space_and_passes_gymnasiums_checks(name: str) -> None:
    obs = get_observation(name)
    space = obs.space()
    rng = np.random.default_rng(11)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_observation_space(space)
        check_space_limit(space, "observation")
        previous = None
        for f in frames_for(name, rng, 40):
            out = obs(f)
            check_obs(out, space, "step")
            assert space.contains(out), name
            if previous is not None:
                parts = out.values() if isinstance(out, dict) else [out]
                olds = previous.values() if isinstance(previous, dict) else [previous]
                assert not any(np.shares_memory(a, b) for a in parts for b in olds)
            previous = out
    assert obs.space() == space
    assert obs.name == name


def test_unknown_name_suggests_the_nearest() -> None:
    with pytest.raises(ObservationError, match="did you mean 'local_map'"):
        get_observation("local_mpa")
    with pytest.raises(ObservationError, match="registered: dense"):
        get_observation("rgbd")


def test_unknown_setting_is_named() -> None:
    with pytest.raises(ObservationError, match=r"unknown setting\(s\) 'kernal'.*resolution, width, height, kernel"):
        get_observation("local_map", kernal=3)
    with pytest.raises(ObservationError, match=r"unknown setting\(s\) 'name'"):
        get_observation("dense", name="other")


@pytest.mark.parametrize(
    ("name", "bad"),
    [
        ("local_map", {"kernel": 4}),
        ("local_map", {"resolution": 0.0}),
        ("local_map", {"width": 0}),
        ("local_map_va", {"kernel": 2}),
        ("dense", {"beams": 0}),
        ("minpool", {"sectors": 0}),
        ("goal_vector", {"goal_range": -1.0}),
        ("velocity_vector", {"w_max": float("nan")}),
    ],
)
def test_bad_settings_are_refused(name: str, bad: dict) -> None:
    with pytest.raises(ObservationError, match=next(iter(bad))):
        get_observation(name, **bad)


def test_sensor_frame_rejects_mismatched_scans() -> None:
    with pytest.raises(ObservationError, match="one length"):
        frame(np.ones(10), np.zeros(9))
    with pytest.raises(ObservationError, match="range_max"):
        frame(np.ones(3), np.zeros(3), range_max=0.0)


@pytest.mark.parametrize("name", observation_names())
def test_every_registered_observation_follows_the_protocol(name: str) -> None:
    obs = get_observation(name)
    assert isinstance(obs, Observation)
    assert isinstance(obs.space(), gymnasium.spaces.Space)
