"""Lifting image regions to metric 3D boxes with depth (Section 7.1.1's "masks applied to the
depth image"): the mask's depth pixels, back-projected with the camera's intrinsics and pose into
the table frame, give a box from robust percentiles per axis. Invalid (zero) depth is ignored.
"""

from __future__ import annotations

import cv2
import numpy as np

from gstl.video.camera import Camera

MIN_POINTS = 5


def _percentile_box(points: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Nearest-rank percentiles per axis (one partition for both ends)."""
    n = len(points)
    i = min(max(int(round(lo / 100 * (n - 1))), 0), n - 1)
    j = min(max(int(round(hi / 100 * (n - 1))), 0), n - 1)
    q = np.partition(points, [i, j] if i != j else [i], axis=0)
    return np.array([q[i, 0], q[j, 0], q[i, 1], q[j, 1], q[i, 2], q[j, 2]])


def lift_mask(mask: np.ndarray, x: int, y: int, scale: float, depth: np.ndarray, camera: Camera,
              percentiles: tuple[float, float], jump: float = 0.012) -> np.ndarray | None:
    """3D box ``x0,x1,y0,y1,z0,z1`` of a mask at detection resolution (origin ``x, y``, ``scale``
    of the full image); None when it has too few valid depth pixels.

    A mask pixel on the silhouette may see the background behind the object or an occluder in
    front of it (colours bleed a pixel or two under compression); such a pixel differs from a
    neighbour in the mask by more than ``jump`` metres and is dropped, as is that neighbour
    (pixels on one surface differ from their neighbours by a few millimetres).
    """
    h, w = mask.shape
    cols = ((np.arange(w) + x + 0.5) / scale).astype(np.int64)  # colour pixels
    rows = ((np.arange(h) + y + 0.5) / scale).astype(np.int64)
    np.clip(cols, 0, camera.width - 1, out=cols)
    np.clip(rows, 0, camera.height - 1, out=rows)
    step = max(camera.width // depth.shape[1], 1)  # depth may be 1/step of the colour size
    du = np.minimum(cols // step, depth.shape[1] - 1)
    dv = np.minimum(rows // step, depth.shape[0] - 1)
    if (du[-1] - du[0] == w - 1) and (dv[-1] - dv[0] == h - 1):  # one depth pixel per mask pixel
        patch = depth[dv[0]:dv[-1] + 1, du[0]:du[-1] + 1]
    else:
        patch = depth[dv[:, None], du[None, :]]
    d = patch.astype(np.float32) * np.float32(camera.depth_scale)
    valid = mask & (d > 0)
    if valid.sum() < MIN_POINTS:
        return None
    kernel = np.ones((3, 3), np.uint8)
    nearest = cv2.erode(np.where(valid, d, np.float32(np.inf)), kernel,
                        borderType=cv2.BORDER_CONSTANT, borderValue=float("inf"))
    farthest = cv2.dilate(np.where(valid, d, np.float32(0)), kernel,
                          borderType=cv2.BORDER_CONSTANT, borderValue=0.0)
    keep = valid & (d <= nearest + jump) & (d >= farthest - jump)
    if keep.sum() < MIN_POINTS:
        keep = valid
    r, c = np.nonzero(keep)
    points = camera.backproject(cols[c], rows[r], d[r, c].astype(np.float64))
    return _percentile_box(points, *percentiles)


def lift_box(u0: int, v0: int, u1: int, v1: int, depth: np.ndarray, camera: Camera,
             percentiles: tuple[float, float], table_tolerance: float,
             max_object_depth: float) -> np.ndarray | None:
    """3D box from a 2D box of another detector (full-resolution pixels, ``u1, v1`` exclusive).

    A box also holds background; keep the points above the table surface (z > tolerance / 2)
    and within ``max_object_depth`` of the nearest part of the region.
    """
    step = max(camera.width // depth.shape[1], 1)
    u0, v0 = max(int(u0) // step, 0), max(int(v0) // step, 0)
    u1 = min(-(-int(u1) // step), depth.shape[1])
    v1 = min(-(-int(v1) // step), depth.shape[0])
    if u1 <= u0 or v1 <= v0:
        return None
    patch = depth[v0:v1, u0:u1]
    vv, uu = np.nonzero(patch > 0)
    if len(uu) < MIN_POINTS:
        return None
    z = patch[vv, uu].astype(np.float64) * camera.depth_scale
    points = camera.backproject((uu + u0) * step + (step - 1) / 2,
                                (vv + v0) * step + (step - 1) / 2, z)
    keep = points[:, 2] > table_tolerance / 2
    if keep.sum() >= MIN_POINTS:
        points, z = points[keep], z[keep]
    front = np.percentile(z, 5)
    near = z <= front + max_object_depth
    if near.sum() >= MIN_POINTS:
        points = points[near]
    return _percentile_box(points, *percentiles)


def lift_mask_2d(mask: np.ndarray, x: int, y: int, scale: float, camera: Camera | None,
                 width: int, height: int) -> np.ndarray:
    """Without depth: x and z from image coordinates divided by the focal length (≈ metres at
    1 m from the camera; z up), y = 0 for every object, so front/back never hold."""
    rows, cols = np.nonzero(mask)
    u = (cols + x + 0.5) / scale
    v = (rows + y + 0.5) / scale
    fx = camera.fx if camera else float(width)
    fy = camera.fy if camera else float(width)
    cx = camera.cx if camera else width / 2
    cy = camera.cy if camera else height / 2
    return np.array([(u.min() - cx) / fx, (u.max() - cx) / fx, 0.0, 0.0,
                     (cy - v.max()) / fy, (cy - v.min()) / fy])
