"""Nearest-neighbour template rotation as OpenCV does it, and the index tables the fast matcher gathers with.

The definition of a rotation (DESIGN.md section 4) is OpenCV's: ``cv2.warpAffine`` of a ``uint8`` template with
``cv2.getRotationMatrix2D(((w - 1) / 2, (h - 1) / 2), angle, 1)``, ``INTER_NEAREST``, ``BORDER_CONSTANT`` 0,
output of the same size. Measured on OpenCV 5.1: this maps 90/180/270 degrees exactly onto ``np.rot90`` (square
templates; 180 for any shape) and 360 onto the identity, so no explicit table is needed to make those exact.

OpenCV's nearest rounding depends on the pixel type (a ``float32`` or ``uint16`` image of pixel indices is warped
differently from a ``uint8`` image at a few angles, e.g. 45 degrees on 60 x 60), so the index table is built by
warping the bytes of the pixel indices as ``uint8`` planes: the table then reproduces the ``uint8`` warp exactly,
which the tests check for every whole angle.
"""

from __future__ import annotations

from functools import lru_cache

import cv2
import numpy as np

__all__ = ["rotate_reference", "rotation_matrix", "rotation_table"]


def rotation_matrix(height: int, width: int, angle_deg: float) -> np.ndarray:
    """OpenCV's 2 x 3 affine matrix of a counter-clockwise rotation about ((w - 1) / 2, (h - 1) / 2)."""
    return cv2.getRotationMatrix2D(((width - 1) / 2.0, (height - 1) / 2.0), float(angle_deg), 1.0)


def rotate_reference(template: np.ndarray, angle_deg: float) -> np.ndarray:
    """Rotate a ``uint8`` template with ``cv2.warpAffine`` (nearest, border 0): the definition itself."""
    h, w = template.shape
    return cv2.warpAffine(
        template,
        rotation_matrix(h, w, angle_deg),
        (w, h),
        flags=cv2.INTER_NEAREST,
        borderMode=cv2.BORDER_CONSTANT,
        borderValue=0,
    )


@lru_cache(maxsize=64)
def rotation_table(height: int, width: int, angles: tuple[float, ...]) -> np.ndarray:
    """Gather table of the rotations of an ``height x width`` template.

    Args:
        height: Template height in pixels.
        width: Template width in pixels.
        angles: Rotation angles in degrees, counter-clockwise.

    Returns:
        ``int64`` array of shape ``(len(angles), height * width)``, read-only. Entry ``[a, i]`` is
        ``1 + k`` where ``k`` is the flat (row-major) source pixel that lands on output pixel ``i`` at angle
        ``angles[a]``, or ``0`` where the output pixel falls outside the template (border value 0). Gather from
        the flat template with a 0 prepended.
    """
    n = height * width
    # Index 0 is reserved for the border, so the source indices are 1..n, written in base 256.
    source = np.arange(1, n + 1, dtype=np.int64)
    n_planes = max(1, int(np.ceil(np.log2(n + 1) / 8)))
    planes = [((source >> (8 * p)) & 0xFF).astype(np.uint8).reshape(height, width) for p in range(n_planes)]
    table = np.empty((len(angles), n), dtype=np.int64)
    for a, angle in enumerate(angles):
        acc = np.zeros(n, dtype=np.int64)
        for p, plane in enumerate(planes):
            acc |= rotate_reference(plane, angle).astype(np.int64).ravel() << (8 * p)
        table[a] = acc
    table.setflags(write=False)
    return table
