"""Lifting image regions to metric 3D boxes with depth (Section 7.1.1's "masks applied to the
depth image"): the mask's depth pixels, back-projected with the camera's intrinsics and pose into
the table frame, give a box from robust percentiles per axis. Invalid (zero) depth is ignored.

Two liftings. ``nearest`` (the original) keeps every mask pixel that agrees with its neighbours;
a few pixels of an occluder inside the mask (colours bleed at the occluder's edge) then pull the
box towards the camera. ``surface`` (the default) keeps the object's own surface: of the pixels
the neighbour rule keeps, the depths, sorted, are split where consecutive depths are further
apart than a gap, and the largest part — the dominant depth mode — is the object, or the part
that agrees with the object's depth when it was last seen whole (a prior). The gap is the larger
of ``jump`` and a multiple of the depth steps between neighbouring pixels inside the mask,
measured in the frame itself, so it follows the sensor's noise and resolution instead of a
constant tuned to one camera. Where no two sorted depths are more than ``jump`` apart there is
one part whatever the gap, and ``surface`` keeps what ``nearest`` keeps.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from gstl.video.camera import Camera

MIN_POINTS = 5


def _percentile_box(points: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """Nearest-rank percentiles per axis of points ``(3, n)``. A full sort: NumPy's vectorised
    sort is about twice as fast as a two-sided partition at these sizes (hundreds to thousands)."""
    n = points.shape[1]
    i = min(max(int(round(lo / 100 * (n - 1))), 0), n - 1)
    j = min(max(int(round(hi / 100 * (n - 1))), 0), n - 1)
    return np.sort(points, axis=1)[:, [i, j]].ravel()


def rays(camera: Camera, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """World direction per pixel ``(3, ...)``, scaled so that a point at camera depth ``z`` is
    ``position + z * ray``: back-projection becomes one multiply-add per point."""
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    cam = np.stack([(u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, np.ones_like(u)])
    return np.tensordot(camera.R, cam, axes=1)


_KERNEL = np.ones((3, 3), np.uint8)
_INF = np.float32(np.inf)


def _lift(d: np.ndarray, mask: np.ndarray, ray: np.ndarray, origin: np.ndarray,
          percentiles: tuple[float, float], jump: float) -> np.ndarray | None:
    """The box of the mask's depth ``d`` (metres, float32; 0 = none) along ``ray (3, h, w)``
    from ``origin (3, 1, 1)``."""
    valid = mask & (d > 0)
    if np.count_nonzero(valid) < MIN_POINTS:
        return None
    keep = _agreeing(d, valid, jump)
    if np.count_nonzero(keep) < MIN_POINTS:
        keep = valid
    points = ray * d  # every pixel of the box, then the kept ones: faster than two gathers
    points += origin
    points = np.take(points.reshape(3, -1), np.flatnonzero(keep), axis=1)
    return _percentile_box(points, *percentiles)


GAP_STEPS = 8  # the gap, in median neighbour-to-neighbour depth steps of the mask


@dataclass(frozen=True)
class Lifted:
    """A surface lifting: the box, its visible surface pixels, the mask pixels nearer than the
    surface by more than the gap (an occluder's), the surface's depth range (metres along the
    optical axis) and the gap (``jump`` when there was one part)."""

    box: np.ndarray
    surface: int
    nearer: int
    depth: tuple[float, float]
    gap: float


def surface_range(d: np.ndarray, valid: np.ndarray, jump: float,
                  prior: tuple[float, float] | None = None) -> tuple[float, float, float]:
    """``(low, high, gap)``: the depth interval of the object's surface among ``d[valid]``.

    The gap is ``max(jump, GAP_STEPS × median |depth step|)`` over horizontally adjacent valid
    pixels: on one surface neighbours differ by noise and slope only. Of the parts the gaps
    separate, the one with most depths within ``prior`` (widened by the gap) wins, else the
    largest; ties go to the farther part (an occluder is in front).
    """
    return _surface_range(d, valid, jump, prior)[:3]


def _surface_range(d: np.ndarray, valid: np.ndarray, jump: float,
                   prior: tuple[float, float] | None) -> tuple[float, float, float, bool]:
    """:func:`surface_range` and whether the surface is every valid depth."""
    z = np.sort(d[valid])
    spacing = np.diff(z)
    if not len(spacing) or spacing.max() <= jump:  # one part whatever the gap (≥ jump)
        return float(z[0]), float(z[-1]), jump, True
    both = valid[:, 1:] & valid[:, :-1]
    steps = np.abs(d[:, 1:] - d[:, :-1])[both]
    gap = jump
    if len(steps):
        half = len(steps) // 2
        gap = max(jump, GAP_STEPS * float(np.partition(steps, half)[half]))  # an upper median
    jumps = spacing > gap
    if not jumps.any():
        return float(z[0]), float(z[-1]), gap, True
    cuts = np.flatnonzero(jumps) + 1
    starts = np.concatenate(([0], cuts))
    ends = np.concatenate((cuts, [len(z)]))
    score = ends - starts
    if prior is not None:
        lo = np.searchsorted(z, prior[0] - gap, "left")
        hi = np.searchsorted(z, prior[1] + gap, "right")
        inside = np.clip(np.minimum(ends, hi) - np.maximum(starts, lo), 0, None)
        if inside.any():
            score = inside
    best = len(score) - 1 - int(np.argmax(score[::-1]))  # the farthest of the best
    return float(z[starts[best]]), float(z[ends[best] - 1]), gap, False


def _lift_surface(d: np.ndarray, mask: np.ndarray, ray: np.ndarray, origin: np.ndarray,
                  percentiles: tuple[float, float], jump: float,
                  prior: tuple[float, float] | None) -> Lifted | None:
    """The box of the mask's pixels on the object's surface (see :func:`surface_range`), after
    the neighbour rule of ``nearest`` drops silhouette pixels that see past the object (so that
    the surface is mostly one part, found without splitting)."""
    valid = mask & (d > 0)
    if np.count_nonzero(valid) < MIN_POINTS:
        return None
    agree = _agreeing(d, valid, jump)
    n_agree = int(np.count_nonzero(agree))
    if n_agree < MIN_POINTS:
        agree, n_agree = valid, int(np.count_nonzero(valid))
    low, high, gap, whole = _surface_range(d, agree, jump, prior)
    on, n_on = agree, n_agree
    if not whole:
        on = agree & (d >= np.float32(low))
        on &= d <= np.float32(high)
        n_on = int(np.count_nonzero(on))
        if n_on < MIN_POINTS:
            return None
    nearer = int(np.count_nonzero(valid & (d < np.float32(low) - np.float32(gap))))
    points = ray * d
    points += origin
    points = np.take(points.reshape(3, -1), np.flatnonzero(on), axis=1)
    return Lifted(_percentile_box(points, *percentiles), n_on, nearer, (low, high), gap)


def _agreeing(d: np.ndarray, valid: np.ndarray, jump: float) -> np.ndarray:
    """Valid pixels within ``jump`` of every valid 8-neighbour."""
    nearest = cv2.erode(np.where(valid, d, _INF), _KERNEL, borderType=cv2.BORDER_CONSTANT,
                        borderValue=float("inf"))
    farthest = cv2.dilate(np.where(valid, d, np.float32(0)), _KERNEL,
                          borderType=cv2.BORDER_CONSTANT, borderValue=0.0)
    nearest += jump
    farthest -= jump
    keep = (d <= nearest) & (d >= farthest)
    keep &= valid
    return keep


def _grid(n: int, offset: int, scale: float, limit: int, step: int, size: int):
    """Colour pixel (clipped to the image) and depth pixel of detection pixels
    ``offset … offset + n - 1``."""
    colour = ((np.arange(n) + offset + 0.5) / scale).astype(np.int64)
    np.clip(colour, 0, limit - 1, out=colour)
    return colour, np.minimum(colour // step, size - 1)


def lift_mask(mask: np.ndarray, x: int, y: int, scale: float, depth: np.ndarray, camera: Camera,
              percentiles: tuple[float, float], jump: float = 0.012,
              lift: str = "nearest") -> np.ndarray | None:
    """3D box ``x0,x1,y0,y1,z0,z1`` of a mask at detection resolution (origin ``x, y``, ``scale``
    of the full image); None when it has too few valid depth pixels.

    A mask pixel on the silhouette may see the background behind the object or an occluder in
    front of it (colours bleed a pixel or two under compression); such a pixel differs from a
    neighbour in the mask by more than ``jump`` metres and is dropped, as is that neighbour
    (pixels on one surface differ from their neighbours by a few millimetres). ``lift`` is
    ``nearest`` or ``surface`` (the module docstring).
    """
    h, w = mask.shape
    step = max(camera.width // depth.shape[1], 1)  # depth may be 1/step of the colour size
    cols, du = _grid(w, x, scale, camera.width, step, depth.shape[1])
    rows, dv = _grid(h, y, scale, camera.height, step, depth.shape[0])
    if (du[-1] - du[0] == w - 1) and (dv[-1] - dv[0] == h - 1):  # one depth pixel per mask pixel
        patch = depth[dv[0]:dv[-1] + 1, du[0]:du[-1] + 1]
    else:
        patch = depth[dv[:, None], du[None, :]]
    d = patch.astype(np.float32) * np.float32(camera.depth_scale)
    ray = rays(camera, cols[None, :], rows[:, None])
    if lift == "surface":
        lifted = _lift_surface(d, mask, ray, camera.C[:, None, None], percentiles, jump, None)
        return None if lifted is None else lifted.box
    return _lift(d, mask, ray, camera.C[:, None, None], percentiles, jump)


class MaskLifter:
    """:func:`lift_mask` for every instance of a video at one detection resolution, with the
    rays of every detection pixel computed once and each depth frame converted to metres once
    (the same numbers as :func:`lift_mask`)."""

    def __init__(self, camera: Camera, scale: float, size: tuple[int, int],
                 depth_size: tuple[int, int], percentiles: tuple[float, float],
                 jump: float = 0.012) -> None:
        width, height = size
        step = max(camera.width // depth_size[0], 1)
        cols, self._du = _grid(width, 0, scale, camera.width, step, depth_size[0])
        rows, self._dv = _grid(height, 0, scale, camera.height, step, depth_size[1])
        self._direct = (np.array_equal(self._du, np.arange(width))
                        and np.array_equal(self._dv, np.arange(height)))
        self._rays = rays(camera, cols[None, :], rows[:, None])
        self._origin = camera.C[:, None, None]
        self._scale = np.float32(camera.depth_scale)
        self.percentiles, self.jump = percentiles, jump
        self._d: np.ndarray | None = None

    def frame(self, depth: np.ndarray) -> None:
        """The depth frame the next calls lift with."""
        grid = depth if self._direct else depth[self._dv[:, None], self._du[None, :]]
        self._d = grid.astype(np.float32) * self._scale

    def __call__(self, mask: np.ndarray, x: int, y: int) -> np.ndarray | None:
        """The ``nearest`` lifting."""
        h, w = mask.shape
        return _lift(self._d[y:y + h, x:x + w], mask, self._rays[:, y:y + h, x:x + w],
                     self._origin, self.percentiles, self.jump)

    def surface(self, mask: np.ndarray, x: int, y: int,
                prior: tuple[float, float] | None = None) -> Lifted | None:
        """The ``surface`` lifting, ``prior`` the depth range when last seen whole."""
        h, w = mask.shape
        return _lift_surface(self._d[y:y + h, x:x + w], mask, self._rays[:, y:y + h, x:x + w],
                             self._origin, self.percentiles, self.jump, prior)

    def depth(self) -> np.ndarray:
        """The current frame's depth (metres, 0 = none) at detection resolution."""
        return self._d

    def median_height(self, mask: np.ndarray, x: int, y: int) -> float | None:
        """The median height (world z, metres) of the mask's points with depth, None without
        any: where most of the mask lies, one table-edge pixel in a speck of floor or not."""
        h, w = mask.shape
        d = self._d[y:y + h, x:x + w]
        valid = mask & (d > 0)
        if not valid.any():
            return None
        z = self._rays[2, y:y + h, x:x + w][valid] * d[valid] + self._origin[2, 0, 0]
        return float(np.median(z))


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
    return _percentile_box(points.T, *percentiles)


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
