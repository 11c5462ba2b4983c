"""The colour profile of a domain: what to detect and how, read from JSON or TOML.

```json
{"objects": {"cup": {"hsv": [[[0, 150, 60], [6, 255, 255]], [[170, 150, 60], [179, 255, 255]]]},
             "plate": {"hsv": [[[100, 150, 60], [125, 255, 255]]], "min_area": 80}},
 "detect_width": 320, "min_area": 20, "kernel": 3, "median": 3,
 "camera": "camera.json", "epsilon": 0.05, "delta": 0.01}
```

HSV uses OpenCV's ranges (H 0–179, S and V 0–255); red wraps around, so it takes two ranges.
``kernel`` is the opening/closing square kernel, ``median`` the median filter (odd, 1 = off), both
in pixels at the detection resolution ``detect_width``; ``min_area`` too. ``camera`` is a camera
object or a file name relative to the profile (see :mod:`gstl.video.camera`). ``epsilon`` (neighbour
distance) and ``delta`` (endpoint tolerance) are metres, for the miner; they default to the one
place every command reads (:data:`gstl.space.graph.DEFAULT_EPS`, ``DEFAULT_TOL``).
"""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gstl.errors import GstlError, loads_json, read_user_text
from gstl.space.graph import DEFAULT_EPS, DEFAULT_TOL
from gstl.video.camera import Camera, read_camera

HSVRange = tuple[tuple[int, int, int], tuple[int, int, int]]

_TOP = {"objects", "detect_width", "min_area", "kernel", "median", "depth_percentiles",
        "depth_jump", "max_gap", "camera", "epsilon", "delta", "name", "description",
        "max_object_depth"}
_OBJECT = {"hsv", "min_area"}
_LIMITS = (179, 255, 255)
MAX_TYPES = 8  # one bit per type in the label image


@dataclass(frozen=True)
class ObjectColor:
    type: str
    ranges: tuple[HSVRange, ...]
    min_area: int


@dataclass(frozen=True)
class Profile:
    objects: tuple[ObjectColor, ...]
    detect_width: int = 320
    min_area: int = 20
    kernel: int = 3
    median: int = 3
    depth_percentiles: tuple[float, float] = (0.5, 99.5)
    depth_jump: float = 0.012
    max_gap: int = 15
    camera: Camera | None = None
    epsilon: float = DEFAULT_EPS
    delta: float = DEFAULT_TOL
    max_object_depth: float = 0.3
    source: str | None = None

    @property
    def types(self) -> tuple[str, ...]:
        return tuple(o.type for o in self.objects)

    def scale_for(self, width: int) -> float:
        return min(1.0, self.detect_width / width)


def read_profile(path: str | os.PathLike[str]) -> Profile:
    name = str(path)
    p = Path(path)
    text = read_user_text(p, "colour profile")
    try:
        data = tomllib.loads(text) if p.suffix == ".toml" else loads_json(text, name)
    except tomllib.TOMLDecodeError as error:
        raise GstlError(f"not valid TOML: {error}", file=name) from None
    return profile_from_dict(data, name, p.parent)


def profile_from_dict(data: Any, file: str | None = None, base: Path | None = None) -> Profile:
    def fail(key: str, what: str) -> GstlError:
        return GstlError(f"{key}: {what}", file=file)

    if not isinstance(data, dict):
        raise GstlError("a colour profile is an object with the key 'objects'", file=file)
    for key in data:
        if key not in _TOP:
            raise fail(key, f"unknown key (expected one of {', '.join(sorted(_TOP))})")
    objects = data.get("objects")
    if not isinstance(objects, dict) or not objects:
        raise fail("objects", "expected an object mapping each type to its HSV ranges")
    if len(objects) > MAX_TYPES:
        raise fail("objects", f"at most {MAX_TYPES} object types per profile")

    def integer(key: str, value: Any, low: int, odd: bool = False) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < low or (
                odd and value % 2 == 0):
            raise fail(key, f"expected {'an odd' if odd else 'an'} integer ≥ {low}, "
                            f"found {value!r}")
        return value

    def number(key: str, value: Any) -> float:
        # TOML has nan and inf (JSON is read strictly): neither is a threshold
        if (isinstance(value, bool) or not isinstance(value, int | float)
                or not math.isfinite(value) or value <= 0):
            raise fail(key, f"expected a positive finite number, found {value!r}")
        return float(value)

    min_area = integer("min_area", data.get("min_area", 20), 1)
    colors = []
    for type_, spec in objects.items():
        where = f"objects.{type_}"
        if not isinstance(spec, dict):
            raise fail(where, "expected an object with 'hsv'")
        for key in spec:
            if key not in _OBJECT:
                raise fail(f"{where}.{key}", f"unknown key (expected one of "
                                             f"{', '.join(sorted(_OBJECT))})")
        ranges = spec.get("hsv")
        if not isinstance(ranges, list) or not ranges:
            raise fail(f"{where}.hsv", "expected a list of [[h, s, v], [h, s, v]] ranges")
        parsed = []
        for k, pair in enumerate(ranges):
            at = f"{where}.hsv[{k}]"
            if (not isinstance(pair, list) or len(pair) != 2
                    or not all(isinstance(c, list) and len(c) == 3 for c in pair)):
                raise fail(at, "expected [[h_low, s_low, v_low], [h_high, s_high, v_high]]")
            for c in range(3):
                for bound in (pair[0][c], pair[1][c]):
                    if isinstance(bound, bool) or not isinstance(bound, int) or not (
                            0 <= bound <= _LIMITS[c]):
                        raise fail(at, f"{'HSV'[c]} value {bound!r} out of range 0–{_LIMITS[c]}")
                if pair[0][c] > pair[1][c]:
                    raise fail(at, f"{'HSV'[c]} low {pair[0][c]} above high {pair[1][c]} (split "
                                   "a hue range that wraps around into two ranges)")
            parsed.append((tuple(pair[0]), tuple(pair[1])))
        colors.append(ObjectColor(str(type_), tuple(parsed),
                                  integer(f"{where}.min_area", spec.get("min_area", min_area), 1)))
    percentiles = data.get("depth_percentiles", [0.5, 99.5])
    if (not isinstance(percentiles, list) or len(percentiles) != 2
            or not all(isinstance(v, int | float) for v in percentiles)
            or not 0 <= percentiles[0] < percentiles[1] <= 100):
        raise fail("depth_percentiles", "expected [low, high] with 0 ≤ low < high ≤ 100")
    camera = None
    if "camera" in data:
        cam = data["camera"]
        if isinstance(cam, str):
            camera = read_camera((base or Path(".")) / cam)
        else:
            camera = Camera.from_dict(cam, file, "camera")
    return Profile(
        objects=tuple(colors),
        detect_width=integer("detect_width", data.get("detect_width", 320), 16),
        min_area=min_area,
        kernel=integer("kernel", data.get("kernel", 3), 1, odd=True),
        median=integer("median", data.get("median", 3), 1, odd=True),
        depth_percentiles=(float(percentiles[0]), float(percentiles[1])),
        depth_jump=number("depth_jump", data.get("depth_jump", 0.012)),
        max_gap=integer("max_gap", data.get("max_gap", 15), 0),
        camera=camera,
        epsilon=number("epsilon", data.get("epsilon", DEFAULT_EPS)),
        delta=number("delta", data.get("delta", DEFAULT_TOL)),
        max_object_depth=number("max_object_depth", data.get("max_object_depth", 0.3)),
        source=file,
    )
