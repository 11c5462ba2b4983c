"""The pinhole camera and its pose relative to the table.

World (table) coordinates are the design brief's: x left→right, y front→back (away from the
camera), z down→up, metres, the table surface at z = 0. Camera coordinates are OpenCV's: x right,
y down, z along the optical axis; depth images store that z. ``rotation`` has the camera axes as
columns in world coordinates, so ``world = rotation @ cam + position``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from gstl.errors import GstlError, loads_json, read_user_text

_KEYS = {"width", "height", "fx", "fy", "cx", "cy", "position", "rotation", "depth_scale"}


@dataclass(frozen=True)
class Camera:
    """Intrinsics (pixels) and pose (metres, world frame); ``depth_scale`` metres per depth unit."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    position: tuple[float, float, float]
    rotation: tuple[tuple[float, float, float], ...]
    depth_scale: float = 0.001

    @classmethod
    def look_at(cls, width: int, height: int, hfov_deg: float,
                position: tuple[float, float, float],
                target: tuple[float, float, float]) -> Camera:
        """A level camera (no roll) at ``position`` looking at ``target``."""
        c = np.asarray(position, float)
        forward = np.asarray(target, float) - c
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, (0.0, 0.0, 1.0))
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        rot = np.stack([right, down, forward], axis=1)
        f = (width / 2) / math.tan(math.radians(hfov_deg) / 2)
        return cls(width, height, f, f, (width - 1) / 2, (height - 1) / 2,
                   tuple(float(v) for v in c),
                   tuple(tuple(float(v) for v in row) for row in rot))

    @property
    def R(self) -> np.ndarray:
        return np.asarray(self.rotation, float)

    @property
    def C(self) -> np.ndarray:
        return np.asarray(self.position, float)

    def scaled(self, scale: float) -> Camera:
        """The same camera seen through an image resized by ``scale`` (pixel-centre convention)."""
        if scale == 1.0:
            return self
        return Camera(round(self.width * scale), round(self.height * scale),
                      self.fx * scale, self.fy * scale,
                      (self.cx + 0.5) * scale - 0.5, (self.cy + 0.5) * scale - 0.5,
                      self.position, self.rotation, self.depth_scale)

    def to_camera(self, world: np.ndarray) -> np.ndarray:
        """World points (..., 3) → camera coordinates (..., 3)."""
        return (np.asarray(world, float) - self.C) @ self.R

    def project(self, world: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World points → pixel coordinates ``u, v`` and depth ``z`` (metres)."""
        p = self.to_camera(world)
        z = p[..., 2]
        return self.fx * p[..., 0] / z + self.cx, self.fy * p[..., 1] / z + self.cy, z

    def backproject(self, u: np.ndarray, v: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Pixels with depth (metres) → world points (..., 3)."""
        x = (np.asarray(u, float) - self.cx) * z / self.fx
        y = (np.asarray(v, float) - self.cy) * z / self.fy
        cam = np.stack([x, y, np.asarray(z, float)], axis=-1)
        return cam @ self.R.T + self.C

    def to_dict(self) -> dict[str, Any]:
        return {"width": self.width, "height": self.height, "fx": self.fx, "fy": self.fy,
                "cx": self.cx, "cy": self.cy, "position": list(self.position),
                "rotation": [list(row) for row in self.rotation],
                "depth_scale": self.depth_scale}

    @classmethod
    def from_dict(cls, data: Any, file: str | None = None, key: str = "camera") -> Camera:
        """Validate a camera description; every problem names the file and the key."""
        if not isinstance(data, dict):
            raise GstlError(f"{key}: expected an object with {', '.join(sorted(_KEYS))}",
                            file=file)
        unknown = sorted(set(data) - _KEYS)
        if unknown:
            raise GstlError(f"{key}: unknown key {unknown[0]!r} (expected one of "
                            f"{', '.join(sorted(_KEYS))})", file=file)
        missing = sorted(_KEYS - {"depth_scale"} - set(data))
        if missing:
            raise GstlError(f"{key}: missing key {missing[0]!r}", file=file)

        def number(name: str, positive: bool = False) -> float:
            value = data[name]
            if isinstance(value, bool) or not isinstance(value, int | float) or (
                    not math.isfinite(value)) or (positive and value <= 0):
                raise GstlError(f"{key}.{name}: expected a {'positive ' if positive else ''}"
                                f"finite number, found {value!r}", file=file)
            return float(value)

        position = data["position"]
        if (not isinstance(position, list) or len(position) != 3
                or not all(isinstance(v, int | float) and not isinstance(v, bool)
                           and math.isfinite(v) for v in position)):
            raise GstlError(f"{key}.position: expected [x, y, z] in metres", file=file)
        rotation = data["rotation"]
        try:
            rot = np.asarray(rotation, float)
        except (TypeError, ValueError):
            rot = np.zeros(0)
        if rot.shape != (3, 3) or not np.allclose(rot.T @ rot, np.eye(3), atol=1e-4):
            raise GstlError(f"{key}.rotation: expected a 3x3 rotation matrix (camera axes as "
                            "columns in table coordinates)", file=file)
        for name in ("width", "height"):
            if not isinstance(data[name], int) or data[name] <= 0:
                raise GstlError(f"{key}.{name}: expected a positive integer", file=file)
        return cls(data["width"], data["height"], number("fx", True), number("fy", True),
                   number("cx"), number("cy"), tuple(float(v) for v in position),
                   tuple(tuple(float(v) for v in row) for row in rot),
                   number("depth_scale", True) if "depth_scale" in data else 0.001)


def read_camera(path: str | os.PathLike[str]) -> Camera:
    """A camera JSON file: either the camera object itself or a file with a ``camera`` key."""
    name = str(path)
    data = loads_json(read_user_text(path, "camera file"), name)
    if isinstance(data, dict) and "camera" in data:
        data = data["camera"]
    return Camera.from_dict(data, name)
