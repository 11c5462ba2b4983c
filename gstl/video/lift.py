"""Lifting image regions to metric 3D boxes with depth (Section 7.1.1's "masks applied to the
depth image"): the mask's depth pixels, back-projected with the camera's intrinsics and pose into
the table frame, give a box from robust percentiles per axis. Invalid (zero) depth is ignored.
"""

from __future__ import annotations

import numpy as np

from gstl.video.camera import Camera

MIN_POINTS = 5


def _percentile_box(points: np.ndarray, lo: float, hi: float) -> np.ndarray:
    q = np.percentile(points, [lo, hi], axis=0)  # (2, 3)
    return np.array([q[0, 0], q[1, 0], q[0, 1], q[1, 1], q[0, 2], q[1, 2]])


def lift_mask(mask: np.ndarray, x: int, y: int, scale: float, depth: np.ndarray, camera: Camera,
              percentiles: tuple[float, float], erode: int = 1) -> np.ndarray | None:
    """3D box ``x0,x1,y0,y1,z0,z1`` of a mask at detection resolution (origin ``x, y``, ``scale``
    of the full image); None when it has too few valid depth pixels."""
    m = mask
    if erode > 0 and min(m.shape) > 2 * erode + 1:
        import cv2  # local: only needed here

        k = np.ones((2 * erode + 1, 2 * erode + 1), np.uint8)
        eroded = cv2.erode(m.astype(np.uint8), k, borderType=cv2.BORDER_CONSTANT, borderValue=0)
        if eroded.sum() >= MIN_POINTS:
            m = eroded > 0
    rows, cols = np.nonzero(m)
    u = ((cols + x + 0.5) / scale).astype(np.int64)
    v = ((rows + y + 0.5) / scale).astype(np.int64)
    np.clip(u, 0, depth.shape[1] - 1, out=u)
    np.clip(v, 0, depth.shape[0] - 1, out=v)
    d = depth[v, u]
    keep = d > 0
    if keep.sum() < MIN_POINTS:
        return None
    z = d[keep].astype(np.float64) * camera.depth_scale
    points = camera.backproject(u[keep], v[keep], z)
    return _percentile_box(points, *percentiles)


def lift_box(u0: int, v0: int, u1: int, v1: int, depth: np.ndarray, camera: Camera,
             percentiles: tuple[float, float], table_tolerance: float,
             max_object_depth: float) -> np.ndarray | None:
    """3D box from a 2D box of another detector (full-resolution pixels, ``u1, v1`` exclusive).

    A box also holds background; keep the points above the table surface (z > tolerance / 2)
    and within ``max_object_depth`` of the nearest part of the region.
    """
    u0, v0 = max(int(u0), 0), max(int(v0), 0)
    u1, v1 = min(int(u1), depth.shape[1]), min(int(v1), depth.shape[0])
    if u1 <= u0 or v1 <= v0:
        return None
    patch = depth[v0:v1, u0:u1]
    vv, uu = np.nonzero(patch > 0)
    if len(uu) < MIN_POINTS:
        return None
    z = patch[vv, uu].astype(np.float64) * camera.depth_scale
    points = camera.backproject(uu + u0, vv + v0, z)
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
