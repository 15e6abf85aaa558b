"""The paper's local map observation M = [M_o, M_p, M_g] (Sec. IV-C, Eqs. 9 and 10) and the action map M_a.

Pixel convention, used for every channel and every point (beam endpoints, the robot, the goal):

* Eq. 9 maps a point (rho, theta) of the agent frame to continuous image coordinates
  ``x_I = rho cos(theta) / R + W / 2`` (column axis, grows forward) and ``y_I = -rho sin(theta) / R + H / 2``
  (row axis, grows to the robot's right; row 0 is the top row, i.e. the robot's left).
* Pixel (row, col) covers ``[row, row + 1) x [col, col + 1)`` of those coordinates, so a point lies in pixel
  ``col = floor(x_I + PIXEL_EPS)``, ``row = floor(y_I + PIXEL_EPS)`` (:func:`pixel_index`). The tiny
  ``PIXEL_EPS = 1e-4`` px (5 um at 0.05 m/px) snaps values that float32 ranges leave a hair below an integer
  back onto it, so a wall at exactly 1 m lands in one column and not in two.
* The robot centre (rho = 0) therefore lies in pixel ``(floor(H / 2), floor(W / 2))`` = (30, 30) for 60 x 60.
* A disc of radius r pixels about a pixel (row0, col0) is every pixel whose centre is within r of that pixel's
  centre: ``(row - row0)^2 + (col - col0)^2 <= r^2`` (a digital disc, symmetric, 2 floor(r) + 1 pixels across;
  29 pixels for the default robot, r = 0.15 / 0.05 = 3 px). M_p is that disc about the robot's pixel and M_g the
  same disc (same radius: the goal is drawn as "a circle" like the robot, and one radius keeps the two channels
  comparable) about the goal's pixel.

Everything is vectorised numpy plus one ``cv2.dilate``; a 360-beam frame takes a few tens of microseconds.
"""

from __future__ import annotations

import functools
import math
import sys
from dataclasses import dataclass, field
from typing import Any

import cv2
import gymnasium
import numpy as np

from benchmark.errors import ObservationError
from benchmark.observations.base import SensorFrame, check_positive

__all__ = [
    "MAX_RANGE_TOLERANCE",
    "PIXEL_EPS",
    "LocalMap",
    "clip_goal_distance",
    "disc_mask",
    "image_coordinates",
    "local_map_action",
    "pixel_index",
]

PIXEL_EPS = 1e-4
"""px. Added before flooring continuous image coordinates (see the module docstring)."""

MAX_RANGE_TOLERANCE = 1e-6
"""m. A beam with ``rho >= range_max - MAX_RANGE_TOLERANCE`` is a "no return" beam and is dropped from M_o."""


def image_coordinates(
    rho: np.ndarray | float, theta: np.ndarray | float, resolution: float, width: int, height: int
) -> tuple[np.ndarray, np.ndarray]:
    """Eq. 9: agent-frame polar coordinates to continuous image coordinates.

    Args:
        rho: (N,) or scalar, m. Distance from the robot centre.
        theta: (N,) or scalar, rad. Bearing, counter-clockwise from the forward axis.
        resolution: R, m/px.
        width: W, px.
        height: H, px.

    Returns:
        ``(x_I, y_I)``, each (N,) float64, px: ``x_I = rho cos(theta) / R + W / 2``,
        ``y_I = -rho sin(theta) / R + H / 2``.
    """
    rho = np.asarray(rho, dtype=np.float64)
    theta = np.asarray(theta, dtype=np.float64)
    return rho * np.cos(theta) / resolution + width / 2, -rho * np.sin(theta) / resolution + height / 2


def pixel_index(coordinate: np.ndarray | float) -> np.ndarray:
    """The pixel that contains a continuous image coordinate: ``floor(coordinate + PIXEL_EPS)``.

    Args:
        coordinate: (N,) or scalar, px (``x_I`` gives the column, ``y_I`` the row).

    Returns:
        (N,) or scalar intp, not clipped to the map.
    """
    return np.floor(np.asarray(coordinate, dtype=np.float64) + PIXEL_EPS).astype(np.intp)


def clip_goal_distance(distance: float, angle: float, resolution: float, width: int, height: int) -> float:
    """Eq. 10: ``d' = min(d, R W / (2 |cos a|), R H / (2 |sin a|))``, the goal pulled onto the map's border.

    Args:
        distance: d_t, m.
        angle: alpha_t, rad.
        resolution: R, m/px.
        width: W, px.
        height: H, px.

    Returns:
        d'_t, m. A term whose |cos| or |sin| is below 1e-12 is infinite (no division by zero).
    """
    c, s = abs(math.cos(angle)), abs(math.sin(angle))
    along_x = resolution * width / (2 * c) if c > 1e-12 else math.inf
    along_y = resolution * height / (2 * s) if s > 1e-12 else math.inf
    return min(distance, along_x, along_y)


@functools.lru_cache(maxsize=64)
def _disc_stamp(radius_px: float) -> np.ndarray:
    reach = math.floor(radius_px)
    d_row, d_col = np.mgrid[-reach : reach + 1, -reach : reach + 1]
    stamp = d_row**2 + d_col**2 <= radius_px**2
    stamp.setflags(write=False)
    return stamp


def disc_mask(height: int, width: int, row: int, col: int, radius_px: float) -> np.ndarray:
    """The digital disc of the pixel convention, clipped to the map.

    Args:
        height: H, px.
        width: W, px.
        row: Centre pixel row (may lie outside the map).
        col: Centre pixel column.
        radius_px: Radius, px, >= 0. Rounded to 1e-6 px so that ``0.15 / 0.05`` counts as 3.

    Returns:
        (H, W) bool: pixels whose centres are within ``radius_px`` of the centre pixel's centre.
    """
    mask = np.zeros((height, width), dtype=bool)
    _stamp_disc(mask, row, col, radius_px)
    return mask


def _stamp_disc(image: np.ndarray, row: int, col: int, radius_px: float) -> None:
    """Set the disc's pixels of ``image`` (H, W) to 1, clipped to the image."""
    stamp = _disc_stamp(round(radius_px, 6))
    reach = stamp.shape[0] // 2
    height, width = image.shape
    top, left = row - reach, col - reach
    r0, r1 = max(top, 0), min(top + stamp.shape[0], height)
    c0, c1 = max(left, 0), min(left + stamp.shape[1], width)
    if r0 < r1 and c0 < c1:
        window = image[r0:r1, c0:c1]
        window[stamp[r0 - top : r1 - top, c0 - left : c1 - left]] = 1


@functools.lru_cache(maxsize=16)
def _square_kernel(size: int) -> np.ndarray:
    return np.ones((size, size), dtype=np.uint8)


@dataclass(frozen=True)
class LocalMap:
    """The local map M = [M_o, M_p, M_g] (paper Sec. IV-C), float32 (3, H, W) with values in {0, 1}.

    * M_o: the endpoints (Eq. 9) of the beams that returned (``rho < range_max - MAX_RANGE_TOLERANCE``; non-finite
      ranges count as no return) and fall inside the map, dilated by ``cv2.dilate`` with a ``kernel x kernel``
      square (OpenCV's default border: nothing outside the map spreads in, the square is clipped at the edge).
    * M_p: the robot's disc, radius ``robot_radius / R`` px, about the robot's pixel (module docstring).
    * M_g: the same disc about the goal's pixel: the distance clipped by Eq. 10, mapped by Eq. 9, and the pixel
      index clipped to [0, W - 1] x [0, H - 1] so that a goal on the far border (x_I = W) stays in the map.

    Attributes:
        resolution: R, m/px (the paper: 0.05).
        width: W, px (60).
        height: H, px (60).
        kernel: Side of the square dilation kernel of M_o, odd px (5); 1 leaves the endpoints undilated.
    """

    resolution: float = 0.05
    width: int = 60
    height: int = 60
    kernel: int = 5
    name: str = field(default="local_map", init=False)

    def __post_init__(self) -> None:
        check_positive(self.name, resolution=self.resolution)
        for key in ("width", "height", "kernel"):
            value = getattr(self, key)
            if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < 1:
                raise ObservationError(f"{self.name}: setting {key}={value!r} must be an integer >= 1 (pixels).")
        if self.kernel % 2 == 0:
            raise ObservationError(
                f"{self.name}: setting kernel={self.kernel} must be odd so that the dilation is centred on the "
                f"endpoint; use {self.kernel + 1} or {self.kernel - 1}."
            )

    @property
    def centre_pixel(self) -> tuple[int, int]:
        """(row, col) of the robot centre: ``(floor(H / 2), floor(W / 2))``."""
        return int(pixel_index(self.height / 2)), int(pixel_index(self.width / 2))

    def space(self) -> gymnasium.spaces.Box:
        """Box [0, 1]^(3, H, W), float32."""
        return gymnasium.spaces.Box(0.0, 1.0, shape=(3, self.height, self.width), dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """The local map of one frame.

        Args:
            frame: The sensor frame.

        Returns:
            (3, H, W) float32 in {0, 1}: [M_o, M_p, M_g].
        """
        out = np.zeros((3, self.height, self.width), dtype=np.float32)
        out[0] = self._obstacles(frame)
        radius_px = frame.robot_radius / self.resolution
        out[1] = _centre_disc(self.height, self.width, round(radius_px, 6))
        _stamp_disc(out[2], *self.goal_pixel(frame), radius_px)
        return out

    def obstacle_map(self, frame: SensorFrame) -> np.ndarray:
        """M_o alone: (H, W) float32 in {0, 1}."""
        return self._obstacles(frame).astype(np.float32)

    def position_map(self, frame: SensorFrame) -> np.ndarray:
        """M_p alone: (H, W) float32 in {0, 1}."""
        radius_px = round(frame.robot_radius / self.resolution, 6)
        return _centre_disc(self.height, self.width, radius_px).astype(np.float32)

    def goal_map(self, frame: SensorFrame) -> np.ndarray:
        """M_g alone: (H, W) float32 in {0, 1}."""
        mask = disc_mask(self.height, self.width, *self.goal_pixel(frame), frame.robot_radius / self.resolution)
        return mask.astype(np.float32)

    def endpoint_pixels(self, frame: SensorFrame) -> tuple[np.ndarray, np.ndarray]:
        """The pixels of the beam endpoints that make M_o before dilation.

        Args:
            frame: The sensor frame.

        Returns:
            ``(rows, cols)``, each (K,) intp, K <= N: returned beams whose endpoints lie inside the map.
        """
        ranges = frame.ranges
        returned = (ranges >= 0) & (ranges < frame.range_max - MAX_RANGE_TOLERANCE)
        x_i, y_i = image_coordinates(ranges[returned], frame.angles[returned], self.resolution, self.width, self.height)
        cols, rows = pixel_index(x_i), pixel_index(y_i)
        inside = (cols >= 0) & (cols < self.width) & (rows >= 0) & (rows < self.height)
        return rows[inside], cols[inside]

    def goal_pixel(self, frame: SensorFrame) -> tuple[int, int]:
        """(row, col) of the goal disc's centre: Eq. 10, then Eq. 9, then the index clipped to the map."""
        distance = clip_goal_distance(frame.goal_distance, frame.goal_angle, self.resolution, self.width, self.height)
        # scalar Eq. 9 and the floor of pixel_index, in plain floats (this runs once per frame)
        x_i = distance * math.cos(frame.goal_angle) / self.resolution + self.width / 2
        y_i = -distance * math.sin(frame.goal_angle) / self.resolution + self.height / 2
        col = min(max(math.floor(x_i + PIXEL_EPS), 0), self.width - 1)
        row = min(max(math.floor(y_i + PIXEL_EPS), 0), self.height - 1)
        return row, col

    def _obstacles(self, frame: SensorFrame) -> np.ndarray:
        image = np.zeros((self.height, self.width), dtype=np.uint8)
        image[self.endpoint_pixels(frame)] = 1
        if self.kernel > 1:
            image = cv2.dilate(image, _square_kernel(self.kernel))
        return image


@functools.lru_cache(maxsize=64)
def _centre_disc(height: int, width: int, radius_px: float) -> np.ndarray:
    mask = disc_mask(height, width, int(pixel_index(height / 2)), int(pixel_index(width / 2)), radius_px)
    mask.setflags(write=False)
    return mask


def local_map_action(local_map: Any, action: Any) -> Any:
    """The TD3 critic's input: M fused with the action map M_a = [M_v, M_w] (paper Sec. IV-C).

    M_v (M_w) is M_p with its non-zero pixels replaced by v (w) and its other pixels 0.

    Args:
        local_map: (3, H, W) or (B, 3, H, W) local maps [M_o, M_p, M_g], numpy array or torch tensor.
        action: (2,) or (B, 2) actions [v m/s, w rad/s], same kind as ``local_map`` (numpy or torch).

    Returns:
        (5, H, W) or (B, 5, H, W) [M_o, M_p, M_g, M_v, M_w]: float32 numpy for numpy input; for torch input a
        tensor of ``local_map``'s dtype on its device.

    Raises:
        ObservationError: shapes that do not match the above.
    """
    torch = sys.modules.get("torch")
    if torch is not None and isinstance(local_map, torch.Tensor):
        action = torch.as_tensor(action, dtype=local_map.dtype, device=local_map.device)
        _check_action_shapes(tuple(local_map.shape), tuple(action.shape))
        occupied = local_map[..., 1:2, :, :] != 0
        action_map = torch.where(occupied, action[..., :, None, None], action.new_zeros(()))
        return torch.cat([local_map, action_map], dim=-3)
    local_map = np.asarray(local_map, dtype=np.float32)
    action = np.asarray(action, dtype=np.float32)
    _check_action_shapes(local_map.shape, action.shape)
    occupied = local_map[..., 1:2, :, :] != 0
    action_map = np.where(occupied, action[..., :, None, None], np.float32(0.0))
    return np.concatenate([local_map, action_map], axis=-3)


def _check_action_shapes(map_shape: tuple[int, ...], action_shape: tuple[int, ...]) -> None:
    if len(map_shape) not in (3, 4) or map_shape[-3] != 3:
        raise ObservationError(
            f"local_map_action needs local maps of shape (3, H, W) or (B, 3, H, W), got {map_shape}; "
            "pass the output of the local_map observation."
        )
    if action_shape != (*map_shape[:-3], 2):
        raise ObservationError(
            f"local_map_action needs actions of shape {(*map_shape[:-3], 2)} for local maps of shape {map_shape}, "
            f"got {action_shape}; pass one [v, w] per map."
        )
