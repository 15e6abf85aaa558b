"""Read and write occupancy grids as ROS map_server maps (YAML + PGM/PNG image).

In memory a map is an :class:`OccupancyMap` (:mod:`scenegen.occupancy`): a ``(H, W)`` ``uint8`` grid with 1 =
obstacle and 0 = free, row 0 being the TOP row (largest y), plus the map_server metadata (resolution in m/px,
origin ``(x, y, yaw)`` of the lower-left pixel corner in metres/radians) and an optional mask of the cells the file
marked as unknown.

Loading follows nav2's ``map_io`` (``loadMapYaml`` / ``loadMapFromFile``) so that maps from gmapping, slam_toolbox
or nav2's map_saver load as ROS would load them:

* The YAML must hold ``image``, ``resolution``, ``origin`` (3 numbers), ``negate`` (0/1 or a bool),
  ``occupied_thresh`` and ``free_thresh``; ``mode`` (``trinary``, ``scale`` or ``raw``, any case) is optional and
  defaults to ``trinary``. Other keys are ignored (map_server ignores them too). A relative ``image`` path is
  resolved against the YAML's folder. Numbers written as strings (``"0.05"``, ``5e-2``, which PyYAML reads as a
  string) are accepted, as yaml-cpp accepts them.
* Pixel shade ``s`` is the mean of the colour channels divided by the image's maximum value (255 for 8-bit images,
  65535 for 16-bit PNGs, the header's maxval for PGM/PPM). In ``trinary`` mode an alpha channel is averaged in
  (opaque = 1), exactly as map_server does. The occupancy is ``p = 1 - s`` (``p = s`` when ``negate`` is set),
  i.e. ``p = (255 - value) / 255`` for an 8-bit grey image.
* ``trinary``: ``p > occupied_thresh`` -> occupied, ``p < free_thresh`` -> free, anything else -> unknown.
* ``scale``: map_server grades the band between the thresholds as a probability; a binary grid cannot hold
  grades, so here the band is unknown, exactly as in ``trinary``. As in map_server, the colour channels alone are
  averaged and every pixel that is not fully opaque is unknown.
* ``raw``: as in nav2, the pixel value ``v = round(255 * s)`` *is* the occupancy in percent (``negate`` is
  ignored) and values above 100 are unknown. For the binary grid ``p = v / 100`` is thresholded as in
  ``trinary``.
* Unknown cells become free (``unknown_as="free"``, the default) or obstacles (``unknown_as="occupied"``); the
  :attr:`OccupancyMap.unknown` mask keeps them either way (``None`` when the map has no unknown cell).

Note that the thresholds decide what "unknown" is: the usual grey value 205 gives ``p = 50/255 = 0.196078``, which is
unknown under ``free_thresh: 0.196`` but *free* under ``free_thresh: 0.25`` (nav2's ``depot`` map, for example).

Writing (:func:`save_map`) produces the DESIGN.md pair: ``<stem>.png`` with occupied 0 and free 254, and
``<stem>.yaml`` with the keys ``image, resolution, origin, negate, occupied_thresh, free_thresh, mode`` in that
order. Output is byte-deterministic for a given OpenCV build (fixed key order, shortest round-trip float text,
PNG compression level 9).

Untrusted files stay cheap to refuse: an image above :data:`MAX_MAP_PIXELS` is refused from its header before
it is decoded (PNG, PGM/PPM/PBM; any other format OpenCV reads right after decoding, before the float
conversion that costs most memory), YAML aliases (``*name``, the "billion laughs" bomb) are refused, and any value
of the file quoted in a message is cut to about 200 characters.

Errors are :class:`scenegen.errors.MapFormatError` with a one-line message naming the bad value or path and the fix.

Why one module of ~500 lines: reading and writing follow the same map_server rules (thresholds, modes, the pixel
values of the pair written), so a change to one is checked against the other in one file.
"""

from __future__ import annotations

import math
import os
import re
import struct
from pathlib import Path
from typing import Any, Literal

import cv2
import numpy as np
import yaml

from metrics.atomic_write import write_atomic
from scenegen.errors import MapFormatError
from scenegen.occupancy import (
    DEFAULT_RESOLUTION,
    OccupancyMap,
    check_binary,
    finite_float,
    origin_tuple,
    positive_float,
    resample,
    same_resolution,
    shown_text,
    shown_value,
)

__all__ = [
    "DEFAULT_FREE_THRESH",
    "DEFAULT_OCCUPIED_THRESH",
    "DEFAULT_RESOLUTION",
    "MAP_MODES",
    "MAX_MAP_PIXELS",
    "PNG_FREE",
    "PNG_OCCUPIED",
    "PNG_UNKNOWN",
    "OccupancyMap",
    "load_map",
    "resample",
    "same_resolution",
    "save_map",
]

DEFAULT_OCCUPIED_THRESH = 0.65
"""map_server ``occupied_thresh`` written by :func:`save_map` and assumed for a bare image."""
DEFAULT_FREE_THRESH = 0.196
"""map_server ``free_thresh`` written by :func:`save_map` and assumed for a bare image."""
MAP_MODES = ("trinary", "scale", "raw")
"""The map_server ``mode`` values understood by :func:`load_map`."""
PNG_OCCUPIED = 0
"""Pixel value of an occupied cell in a written PNG."""
PNG_FREE = 254
"""Pixel value of a free cell in a written PNG."""
PNG_UNKNOWN = 205
"""Pixel value of an unknown cell in map_saver output (never written by :func:`save_map`)."""
MAX_MAP_PIXELS = 8192 * 8192
"""Most pixels (width x height) of a map image :func:`load_map` decodes: 2**26 (67 million), e.g. 8192 x 8192.

That is a 410 m square at 0.05 m/px: twice the side of the largest generated scene (200 m, 4000 x 4000 px) and more
than a SLAM map of a large building floor. Loading costs about 25 bytes per pixel of a grey image at its peak (an
8192 x 8192 PNG peaked at 2.2 GB resident), so the largest accepted map still fits a CI machine; a larger image is
refused before it is decoded instead of ending in a MemoryError or OpenCV's own assertion.
"""

_REQUIRED_KEYS = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
_YAML_SUFFIXES = frozenset({".yaml", ".yml"})
_SCENE_MAP_NAME = "map.yaml"
_STEM_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9._-]*")
_PNG_PARAMS = (cv2.IMWRITE_PNG_COMPRESSION, 9)
_PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
# Netpbm header: magic, then width, height and (not for P1/P4) maxval, separated by whitespace and '#' comments.
# The comment body is possessive (*+), so the separator has one way to match and the regex stays linear.
_NETPBM_SEP = rb"(?:\s|#[^\r\n]*+)+"
_NETPBM_RE = re.compile(rb"P([1-6])" + _NETPBM_SEP + rb"(\d+)" + _NETPBM_SEP + rb"(\d+)(?:" + _NETPBM_SEP + rb"(\d+))?")
_NETPBM_HEADER_BYTES = 1 << 16  # a longer header (a huge comment) is left to OpenCV and the check after decoding


def load_map(path: str | os.PathLike[str], *, unknown_as: Literal["free", "occupied"] = "free") -> OccupancyMap:
    """Load a ROS map_server map as a binary occupancy grid.

    Args:
        path: One of: a map_server YAML (``.yaml``/``.yml``) naming a PGM or PNG image (relative to the YAML's folder
            or absolute); a bare image (PNG, PGM, ...) read in map_server convention with resolution 0.05 m/px,
            origin ``(0, 0, 0)``, negate 0, ``occupied_thresh`` 0.65, ``free_thresh`` 0.196, trinary mode; or a
            scene folder holding ``map.yaml``.
        unknown_as: What unknown cells become in ``grid``: ``"free"`` (0, the default) or ``"occupied"`` (1).

    Returns:
        The map; ``grid`` is ``(H, W)`` for an image ``W`` pixels wide and ``H`` high, row 0 = image top row.

    Raises:
        MapFormatError: The path, YAML or image is missing or unreadable, a required key is missing, a value
            (resolution, origin, negate, thresholds, mode) is invalid, the YAML uses aliases, or the image has more
            than :data:`MAX_MAP_PIXELS` pixels. The message names the path/key and the fix.
    """
    if unknown_as not in ("free", "occupied"):
        raise MapFormatError(f"unknown_as must be 'free' or 'occupied', got {unknown_as!r}")
    p = Path(os.fspath(path))
    if p.is_dir():
        yaml_path = p / _SCENE_MAP_NAME
        if not yaml_path.is_file():
            raise MapFormatError(
                f"scene folder {p} has no {_SCENE_MAP_NAME}; pass a map_server YAML or a PNG/PGM image instead"
            )
        return _load_yaml_map(yaml_path, unknown_as)
    if not p.exists():
        raise MapFormatError(
            f"map file {p} does not exist; pass a map_server .yaml, a PNG/PGM image or a scene folder holding "
            f"{_SCENE_MAP_NAME}"
        )
    if p.suffix.lower() in _YAML_SUFFIXES:
        return _load_yaml_map(p, unknown_as)
    shade, alpha, color = _read_image(p, context=f"map image {p}")
    grid, unknown = _classify(
        shade,
        alpha,
        color,
        negate=False,
        occupied_thresh=DEFAULT_OCCUPIED_THRESH,
        free_thresh=DEFAULT_FREE_THRESH,
        mode="trinary",
        unknown_as=unknown_as,
    )
    return OccupancyMap(grid=grid, resolution=DEFAULT_RESOLUTION, origin=(0.0, 0.0, 0.0), unknown=unknown)


def save_map(
    grid: np.ndarray,
    folder: str | os.PathLike[str],
    *,
    stem: str = "map",
    resolution: float = DEFAULT_RESOLUTION,
    origin: tuple[float, float, float] | list[float] = (0.0, 0.0, 0.0),
) -> tuple[Path, Path]:
    """Write a binary grid as a map_server pair ``<stem>.png`` + ``<stem>.yaml``.

    The PNG is 8-bit grey, occupied 0 and free 254 (no unknown cells: the grid is binary). The YAML is, in this
    key order: ``image: <stem>.png``, ``resolution``, ``origin: [x, y, yaw]``, ``negate: 0``,
    ``occupied_thresh: 0.65``, ``free_thresh: 0.196``, ``mode: trinary``. The same arguments always give the same
    bytes. The folder is created if needed; each file is written to a temporary name and renamed into place.

    Args:
        grid: ``(H, W)`` array holding only 0 (free) and 1 (obstacle), any integer, bool or float dtype; row 0 is
            the TOP row.
        folder: Output folder.
        stem: File name without extension (letters, digits, ``._-``; no path separators).
        resolution: Cell size in m/px (> 0).
        origin: ``(x, y, yaw)`` of the lower-left pixel corner, metres and radians.

    Returns:
        ``(png_path, yaml_path)``.

    Raises:
        MapFormatError: The grid is not 2-D or not binary, ``stem``/``resolution``/``origin`` is invalid, or the
            folder cannot be created or written.
    """
    arr = np.asarray(grid)
    if arr.ndim != 2 or arr.size == 0:
        raise MapFormatError(
            f"save_map grid must be a non-empty 2-D (H, W) array, got shape {arr.shape}; pass one row per image row"
        )
    check_binary(arr, "save_map grid")
    if not isinstance(stem, str) or not _STEM_RE.fullmatch(stem):
        raise MapFormatError(
            f"save_map stem {stem!r} is not a plain file name; use letters, digits, '.', '_' or '-' (no folders, "
            "no extension needed)"
        )
    res = positive_float(resolution, "resolution", "save_map")
    org = origin_tuple(origin, "save_map")

    image = np.where(arr != 0, PNG_OCCUPIED, PNG_FREE).astype(np.uint8)
    ok, buf = cv2.imencode(".png", image, list(_PNG_PARAMS))
    if not ok:  # pragma: no cover - OpenCV always encodes a 2-D uint8 array
        raise MapFormatError(f"OpenCV could not encode the {arr.shape} grid as PNG")
    png_name = f"{stem}.png"
    yaml_text = (
        f"image: {png_name}\n"
        f"resolution: {_yaml_float(res)}\n"
        f"origin: [{', '.join(_yaml_float(v) for v in org)}]\n"
        "negate: 0\n"
        f"occupied_thresh: {_yaml_float(DEFAULT_OCCUPIED_THRESH)}\n"
        f"free_thresh: {_yaml_float(DEFAULT_FREE_THRESH)}\n"
        "mode: trinary\n"
    )

    out = Path(os.fspath(folder))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise MapFormatError(
            f"cannot create map output folder {out} ({exc.strerror or exc}); choose a writable folder"
        ) from exc
    png_path = out / png_name
    yaml_path = out / f"{stem}.yaml"
    _write_atomic(png_path, buf.tobytes())
    _write_atomic(yaml_path, yaml_text.encode("utf-8"))
    return png_path, yaml_path


# --------------------------------------------------------------------------------------------------------------
# helpers


def _load_yaml_map(yaml_path: Path, unknown_as: str) -> OccupancyMap:
    try:
        text = yaml_path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise MapFormatError(f"cannot read map YAML {yaml_path} ({exc}); check the path and permissions") from exc
    try:
        doc = yaml.load(text, Loader=_NoAliasLoader)  # SafeLoader that also refuses aliases
    except _AliasRefused as exc:
        raise MapFormatError(
            f"map YAML {yaml_path} uses the alias *{shown_text(exc.anchor)} at line {exc.line}; aliases are refused "
            "(a map_server YAML needs none, and nested ones expand exponentially): write the value out"
        ) from None
    except yaml.YAMLError as exc:
        where = ""
        mark = getattr(exc, "problem_mark", None)
        if mark is not None:
            where = f" at line {mark.line + 1}, column {mark.column + 1}"
        problem = shown_text(getattr(exc, "problem", None) or type(exc).__name__)
        raise MapFormatError(f"map YAML {yaml_path} cannot be parsed{where}: {problem}; fix the YAML syntax") from exc
    if not isinstance(doc, dict):
        raise MapFormatError(
            f"map YAML {yaml_path} must be a mapping with keys {', '.join(_REQUIRED_KEYS)}, got "
            f"{type(doc).__name__}; write it as map_server expects"
        )
    for key in _REQUIRED_KEYS:
        if key not in doc or doc[key] is None:
            raise MapFormatError(
                f"map YAML {yaml_path} is missing required key '{key}'; add it (map_server needs "
                f"{', '.join(_REQUIRED_KEYS)})"
            )
    ctx = f"map YAML {yaml_path}"

    image_value = doc["image"]
    if isinstance(image_value, int) and not isinstance(image_value, bool):
        image_value = str(image_value)
    if not isinstance(image_value, str) or not image_value.strip():
        raise MapFormatError(
            f"{ctx}: 'image' must be a non-empty file name, got {shown_value(image_value)}; name the PGM/PNG"
        )
    image_path = Path(image_value)
    if not image_path.is_absolute():
        image_path = yaml_path.parent / image_path

    if isinstance(doc["resolution"], list | tuple):
        # Some tools write (x, y) cell sizes; map_server (and every consumer of its maps) has square cells only.
        raise MapFormatError(
            f"{ctx}: resolution {doc['resolution']!r} gives non-square pixels; map_server maps have one resolution "
            "(square pixels): resample the image to square pixels and give one number"
        )
    resolution = positive_float(doc["resolution"], "resolution", ctx)
    origin = origin_tuple(doc["origin"], ctx)
    negate = _parse_negate(doc["negate"], ctx)
    occupied_thresh = finite_float(doc["occupied_thresh"], "occupied_thresh", ctx)
    free_thresh = finite_float(doc["free_thresh"], "free_thresh", ctx)
    if not (0.0 <= free_thresh < occupied_thresh <= 1.0):
        raise MapFormatError(
            f"{ctx}: thresholds free_thresh={free_thresh!r}, occupied_thresh={occupied_thresh!r} are invalid; "
            "need 0 <= free_thresh < occupied_thresh <= 1 (usual values 0.196 and 0.65)"
        )
    mode_value = doc.get("mode")
    if mode_value is None:
        mode = "trinary"
    elif isinstance(mode_value, str) and mode_value.strip().lower() in MAP_MODES:
        mode = mode_value.strip().lower()
    else:
        raise MapFormatError(
            f"{ctx}: unknown mode {shown_value(mode_value)}; use one of {', '.join(MAP_MODES)} or omit it"
        )

    if not image_path.is_file():
        raise MapFormatError(
            f"{ctx} names image {image_path}, which does not exist; fix the 'image' key (a relative path is "
            "resolved against the YAML's folder)"
        )
    shade, alpha, color = _read_image(image_path, context=f"image {image_path} named by {ctx}")
    grid, unknown = _classify(
        shade,
        alpha,
        color,
        negate=negate,
        occupied_thresh=occupied_thresh,
        free_thresh=free_thresh,
        mode=mode,
        unknown_as=unknown_as,
    )
    return OccupancyMap(grid=grid, resolution=resolution, origin=origin, unknown=unknown)


def _read_image(path: Path, *, context: str) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Decode an image into map_server shades.

    Returns:
        ``(trinary_shade, alpha, color_shade)``: ``(H, W)`` float64 mean shade in [0, 1] with alpha averaged in as
        map_server's trinary mode does; ``(H, W)`` alpha in [0, 1] or ``None`` without an alpha channel;
        ``(H, W)`` mean shade of the colour channels only.
    """
    try:
        with open(path, "rb") as fh:
            head = fh.read(_NETPBM_HEADER_BYTES)
            size = _header_size(head)
            if size is not None:  # refused before the rest of a (possibly huge) file is even read
                _check_pixels(*size, context)
            data = head + fh.read()
    except OSError as exc:
        raise MapFormatError(f"cannot read {context} ({exc.strerror or exc}); check the path and permissions") from exc
    try:
        img = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_UNCHANGED) if data else None
    except cv2.error as exc:  # OpenCV's own refusals, e.g. a header above its 2**30-pixel limit
        raise MapFormatError(
            f"{context} cannot be decoded by OpenCV ({shown_text(str(exc).strip().splitlines()[-1])}); re-export it "
            "as an 8-bit PGM or PNG"
        ) from None
    if img is None or img.size == 0:
        raise MapFormatError(
            f"{context} is corrupt or not an image OpenCV can read; re-export it as an 8-bit PGM or PNG"
        )
    _check_pixels(img.shape[1], img.shape[0], context)  # formats whose header is not read above
    if img.dtype == np.uint8:
        maxval = 255.0
    elif img.dtype == np.uint16:
        maxval = 65535.0
    else:
        raise MapFormatError(f"{context} has pixel type {img.dtype}; re-export it as an 8- or 16-bit PGM or PNG")
    header_max = _netpbm_maxval(data)
    if header_max is not None:
        maxval = float(header_max)

    values = img.astype(np.float64)
    if values.ndim == 2:
        values = values[:, :, None]
    channels = values.shape[2]
    if channels == 1:
        color, alpha = values, None
    elif channels == 2:  # grey + alpha (OpenCV normally expands this to BGRA)
        color, alpha = np.repeat(values[:, :, :1], 3, axis=2), values[:, :, 1]
    elif channels == 3:
        color, alpha = values, None
    elif channels == 4:
        color, alpha = values[:, :, :3], values[:, :, 3]
    else:
        raise MapFormatError(f"{context} has {channels} channels; re-export it as grey, RGB or RGBA")

    color_mean = np.clip(color.mean(axis=2) / maxval, 0.0, 1.0)
    if alpha is None:
        return color_mean, None, color_mean
    if color.shape[2] == 1:  # map_server always averages R, G and B (equal for grey) with alpha
        color = np.repeat(color, 3, axis=2)
    trinary_mean = np.clip((color.sum(axis=2) + alpha) / (4.0 * maxval), 0.0, 1.0)
    return trinary_mean, np.clip(alpha / maxval, 0.0, 1.0), color_mean


def _header_size(head: bytes) -> tuple[int, int] | None:
    """``(width, height)`` in pixels from the first bytes of a PNG (IHDR) or netpbm (P1-P6) file, else ``None``."""
    if head.startswith(_PNG_SIGNATURE) and head[12:16] == b"IHDR" and len(head) >= 24:
        width, height = struct.unpack(">II", head[16:24])
        return int(width), int(height)
    match = _NETPBM_RE.match(head)
    if match is None:
        return None
    return int(match.group(2)), int(match.group(3))


def _check_pixels(width: int, height: int, context: str) -> None:
    """Refuses an image of more than :data:`MAX_MAP_PIXELS` pixels (``width``, ``height`` in pixels)."""
    if width * height > MAX_MAP_PIXELS:
        side = math.isqrt(MAX_MAP_PIXELS)
        raise MapFormatError(
            f"{context} is {width} x {height} px, more than the {MAX_MAP_PIXELS} pixels ({side} x {side}, "
            "MAX_MAP_PIXELS) that scenebench loads; crop the map or downsample it (e.g. to 0.1 m/px) first"
        )


def _netpbm_maxval(data: bytes) -> int | None:
    """The maxval of a PGM/PPM header (P2, P3, P5, P6), or ``None`` for other formats or a malformed header.

    OpenCV returns netpbm samples unscaled, while map_server (ImageMagick) scales them by maxval.
    """
    match = _NETPBM_RE.match(data, 0, _NETPBM_HEADER_BYTES)
    if match is None or match.group(1) not in (b"2", b"3", b"5", b"6") or match.group(4) is None:
        return None
    maxval = int(match.group(4))
    return maxval if maxval > 0 else None


def _classify(
    trinary_shade: np.ndarray,
    alpha: np.ndarray | None,
    color_shade: np.ndarray,
    *,
    negate: bool,
    occupied_thresh: float,
    free_thresh: float,
    mode: str,
    unknown_as: str,
) -> tuple[np.ndarray, np.ndarray | None]:
    """Threshold shades into ``(grid uint8 (H, W), unknown bool (H, W) or None)`` following map_server."""
    if mode == "raw":
        percent = np.floor(color_shade * 255.0 + 0.5)  # std::round: half away from zero (values are >= 0)
        in_range = percent <= 100.0
        p = np.where(in_range, percent / 100.0, 0.0)
        occupied = in_range & (p > occupied_thresh)
        free = in_range & (p < free_thresh)
    else:
        shade = trinary_shade if mode == "trinary" else color_shade
        p = shade if negate else 1.0 - shade
        occupied = p > occupied_thresh
        free = p < free_thresh
        if mode == "scale" and alpha is not None:
            opaque = alpha >= 1.0
            occupied &= opaque
            free &= opaque
    unknown = ~(occupied | free)
    grid = occupied.astype(np.uint8)
    if unknown_as == "occupied":
        grid[unknown] = 1
    return grid, (unknown if unknown.any() else None)


class _AliasRefused(yaml.YAMLError):
    def __init__(self, anchor: str, line: int) -> None:
        super().__init__(f"alias *{anchor} at line {line}")
        self.anchor, self.line = anchor, line


class _NoAliasLoader(yaml.SafeLoader):
    """PyYAML's SafeLoader that stops at the first alias (``*name``) before it is expanded."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise _AliasRefused(str(event.anchor), event.start_mark.line + 1)
        return super().compose_node(parent, index)


def _parse_negate(value: Any, ctx: str) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, int) and value in (0, 1):
        return bool(value)
    if isinstance(value, str) and value.strip().lower() in ("0", "1", "true", "false"):
        return value.strip().lower() in ("1", "true")
    raise MapFormatError(
        f"{ctx}: 'negate' must be 0 or 1, got {shown_value(value)}; use negate: 0 unless white means occupied"
    )


def _yaml_float(value: float) -> str:
    """Shortest round-trip text of a float that PyYAML (YAML 1.1) still reads as a float (``1.0e-05``)."""
    text = repr(float(value))
    mantissa, sep, exponent = text.partition("e")
    if sep and "." not in mantissa:
        text = f"{mantissa}.0e{exponent}"
    return text


def _write_atomic(path: Path, data: bytes) -> None:
    try:
        write_atomic(path, data)
    except OSError as exc:
        raise MapFormatError(f"cannot write {path} ({exc.strerror or exc}); choose a writable output folder") from exc
