"""A small RGB-D renderer for table-setting demonstrations.

Objects are convex solids (boxes, n-gon prisms for round things) rasterised face by face with a
z-buffer: each face is filled as a polygon and its depth per pixel comes from the face's plane, so
depth is exact before the sensor model adds noise. The script of a demonstration (which object
moves where, when) is data (:class:`Script`); the hand follows key frames and carries what it
grasps together with whatever rests on it.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field

import cv2
import numpy as np

from gstl.errors import GstlError
from gstl.video.camera import Camera

#: Light from above, in front and to the right (world frame).
_LIGHT = np.array([0.3, -0.5, 1.0]) / np.linalg.norm([0.3, -0.5, 1.0])


@dataclass
class Solid:
    """A convex polyhedron: vertices (n, 3) in world metres, faces as vertex index lists."""

    name: str
    type: str
    color: tuple[int, int, int]  # BGR
    vertices: np.ndarray
    faces: list[list[int]]
    tracked: bool = True

    def box(self) -> np.ndarray:
        v = self.vertices
        return np.array([v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max(),
                         v[:, 2].min(), v[:, 2].max()])

    def moved(self, offset: np.ndarray) -> Solid:
        return Solid(self.name, self.type, self.color, self.vertices + offset, self.faces,
                     self.tracked)


def box_solid(name: str, type_: str, color, size, bottom_centre, tracked: bool = True) -> Solid:
    sx, sy, sz = size
    x, y, z = bottom_centre
    xs, ys, zs = (x - sx / 2, x + sx / 2), (y - sy / 2, y + sy / 2), (z, z + sz)
    vertices = np.array([(xs[i], ys[j], zs[k]) for k in (0, 1) for j in (0, 1) for i in (0, 1)])
    faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
    return Solid(name, type_, color, vertices, faces, tracked)


def cylinder_solid(name: str, type_: str, color, radius: float, height: float, bottom_centre,
                   sides: int = 24) -> Solid:
    """An upright prism; ``sides`` a multiple of 4 keeps its bounding box that of the circle."""
    x, y, z = bottom_centre
    angles = np.arange(sides) * 2 * math.pi / sides
    ring = np.stack([x + radius * np.cos(angles), y + radius * np.sin(angles)], axis=1)
    vertices = np.concatenate([np.column_stack([ring, np.full(sides, z)]),
                               np.column_stack([ring, np.full(sides, z + height)])])
    faces = [list(range(sides)), list(range(sides, 2 * sides))]
    faces += [[i, (i + 1) % sides, sides + (i + 1) % sides, sides + i] for i in range(sides)]
    return Solid(name, type_, color, vertices, faces)


def beam_solid(name: str, color, start, end, width: float) -> Solid:
    """A square beam from ``start`` to ``end`` (the sleeve of the arm; not tracked)."""
    a, b = np.asarray(start, float), np.asarray(end, float)
    axis = (b - a) / np.linalg.norm(b - a)
    u = np.cross(axis, (0.0, 0.0, 1.0))
    if np.linalg.norm(u) < 1e-6:
        u = np.array([1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    w = np.cross(axis, u)
    h = width / 2
    corners = [(-h, -h), (h, -h), (h, h), (-h, h)]
    vertices = np.array([p + cu * u + cw * w for p in (a, b) for cu, cw in corners])
    faces = [[0, 1, 2, 3], [4, 5, 6, 7]] + [[i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i]
                                            for i in range(4)]
    return Solid(name, "sleeve", color, vertices, faces, tracked=False)


@dataclass
class Frame:
    """One rendered frame before the sensor model: colour (float BGR), depth (m), ids."""

    color: np.ndarray
    depth: np.ndarray
    ids: np.ndarray  # index into the frame's solids, -1 for background
    solids: list[Solid]


class Renderer:
    """Rasterises solids into colour, depth and object-id buffers for one camera."""

    def __init__(self, camera: Camera, background: list[Solid]) -> None:
        self.camera = camera
        h, w = camera.height, camera.width
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        self._rx = (u - camera.cx) / camera.fx
        self._ry = (v - camera.cy) / camera.fy
        self._color = np.zeros((h, w, 3), np.float32)
        self._depth = np.full((h, w), np.inf)
        self._ids = np.full((h, w), -1, np.int16)
        for solid in background:
            self._draw(solid, -1, self._color, self._depth, self._ids)

    def render(self, solids: list[Solid]) -> Frame:
        color, depth, ids = self._color.copy(), self._depth.copy(), self._ids.copy()
        for index, solid in enumerate(solids):
            self._draw(solid, index, color, depth, ids)
        return Frame(color, depth, ids, solids)

    def silhouette_area(self, solid: Solid) -> int:
        """Pixels the solid would cover alone: the convex hull of its projected vertices."""
        u, v, _ = self.camera.project(solid.vertices)
        hull = cv2.convexHull(np.round(np.stack([u, v], 1) * 16).astype(np.int32))
        mask = np.zeros((self.camera.height, self.camera.width), np.uint8)
        cv2.fillConvexPoly(mask, hull, 1, lineType=cv2.LINE_8, shift=4)
        return int(mask.sum())

    def _draw(self, solid: Solid, index: int, color, depth, ids) -> None:
        cam = self.camera
        centre = solid.vertices.mean(axis=0)
        cam_pts = cam.to_camera(solid.vertices)
        if np.any(cam_pts[:, 2] <= 0.05):
            return  # behind or too close to the camera; scenes keep solids in front
        u = cam.fx * cam_pts[:, 0] / cam_pts[:, 2] + cam.cx
        v = cam.fy * cam_pts[:, 1] / cam_pts[:, 2] + cam.cy
        h, w = depth.shape
        base = np.asarray(solid.color, np.float32)
        for face in solid.faces:
            pts = solid.vertices[face]
            normal = np.cross(pts[1] - pts[0], pts[2] - pts[0])
            if np.linalg.norm(normal) < 1e-12:
                continue
            normal /= np.linalg.norm(normal)
            if np.dot(normal, pts[0] - centre) < 0:
                normal = -normal
            if np.dot(normal, cam.C - pts[0]) <= 0:
                continue  # back face
            fu, fv = u[face], v[face]
            x0, x1 = max(int(math.floor(fu.min())), 0), min(int(math.ceil(fu.max())) + 1, w)
            y0, y1 = max(int(math.floor(fv.min())), 0), min(int(math.ceil(fv.max())) + 1, h)
            if x0 >= x1 or y0 >= y1:
                continue
            mask = np.zeros((y1 - y0, x1 - x0), np.uint8)
            poly = np.round((np.stack([fu - x0, fv - y0], 1)) * 16).astype(np.int32)
            cv2.fillPoly(mask, [poly], 1, lineType=cv2.LINE_8, shift=4)
            n_c = normal @ cam.R
            d_c = float(n_c @ cam_pts[face[0]])
            denom = (n_c[0] * self._rx[y0:y1, x0:x1] + n_c[1] * self._ry[y0:y1, x0:x1] + n_c[2])
            with np.errstate(divide="ignore", invalid="ignore"):
                z = d_c / denom
            zroi = depth[y0:y1, x0:x1]
            write = (mask > 0) & (z > 0) & (z < zroi)
            if not write.any():
                continue
            zroi[write] = z[write]
            shade = 0.55 + 0.45 * max(0.0, float(normal @ _LIGHT))
            color[y0:y1, x0:x1][write] = base * shade
            ids[y0:y1, x0:x1][write] = index


# --- the sensor ---------------------------------------------------------------------------------

@dataclass
class Sensor:
    """Colour noise, depth noise (fixed pattern + sparse flicker + holes) and quantisation."""

    seed: int
    color_sigma: float = 4.0
    depth_sigma: float = 0.0015  # metres at 1 m, growing with the square of depth
    flicker: float = 0.03        # fraction of pixels whose depth flickers by 1 mm each frame
    holes: float = 0.001         # fraction of pixels without depth each frame
    max_range: float = 4.0
    _pattern: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.rng = np.random.default_rng(self.seed)

    def color(self, frame: Frame) -> np.ndarray:
        noisy = frame.color + self.rng.normal(0.0, self.color_sigma, frame.color.shape)
        return np.clip(noisy, 0, 255).astype(np.uint8)

    def depth(self, frame: Frame, depth_scale: float = 0.001, step: int = 1) -> np.ndarray:
        """Depth image at 1/``step`` of the colour resolution (registered to the colour camera:
        depth pixel (i, j) measures colour pixel (step·i, step·j))."""
        z = frame.depth[::step, ::step]
        if self._pattern is None:
            self._pattern = self.rng.normal(0.0, 1.0, z.shape)
            self._edge_pattern = self.rng.random(z.shape) < 0.5
        valid = np.isfinite(z) & (z < self.max_range)
        zz = np.where(valid, z, 0.0)
        noisy = zz + self._pattern * self.depth_sigma * zz * zz
        units = np.round(noisy / depth_scale)
        flick = self.rng.random(z.shape) < self.flicker
        units += flick * self.rng.choice((-1.0, 1.0), z.shape)
        # stereo sensors lose depth at occlusion boundaries and at random pixels
        edge = np.zeros(z.shape, bool)
        jump = np.abs(np.diff(zz, axis=1)) > 0.03
        edge[:, 1:] |= jump
        edge[:, :-1] |= jump
        holes = (edge & self._edge_pattern) | (self.rng.random(z.shape) < self.holes)
        units[~valid | holes] = 0
        return np.clip(units, 0, 65535).astype(np.uint16)


# --- scripts: what the hand does ----------------------------------------------------------------

@dataclass(frozen=True)
class ObjectSpec:
    """An object of the scene: ``shape`` box (size x, y, z) or cylinder (radius, height)."""

    name: str
    type: str
    shape: str
    size: tuple[float, ...]
    color: tuple[int, int, int]
    position: tuple[float, float, float]  # bottom centre

    def solid(self, position=None) -> Solid:
        pos = self.position if position is None else position
        if self.shape == "cylinder":
            return cylinder_solid(self.name, self.type, self.color, self.size[0], self.size[1],
                                  pos)
        return box_solid(self.name, self.type, self.color, self.size, pos)

    @property
    def height(self) -> float:
        return self.size[-1]

    def to_dict(self) -> dict:
        return {"name": self.name, "type": self.type, "shape": self.shape,
                "size": list(self.size), "color": list(self.color),
                "position": list(self.position)}

    @classmethod
    def from_dict(cls, d: dict) -> ObjectSpec:
        return cls(d["name"], d["type"], d["shape"], tuple(d["size"]), tuple(d["color"]),
                   tuple(d["position"]))


@dataclass(frozen=True)
class Move:
    """The hand takes ``obj`` (and what rests on it) to bottom centre ``to`` (x, y) on ``onto``
    (``None``: the table). Times in seconds; ``relation`` says what the move achieves."""

    obj: str
    to: tuple[float, float]
    onto: str | None
    start: float
    reach: float = 1.2
    descend: float = 0.5
    grip: float = 0.4
    lift: float = 0.5
    carry: float = 1.4
    lower: float = 0.5
    release: float = 0.4
    rise: float = 0.4
    back: float = 1.0
    relation: str = ""
    #: push the object along its support instead of lifting it: the hand carries at the
    #: grasp height (someone sliding the fork a little, the cup drifting on the plate)
    slide: bool = False

    @property
    def end(self) -> float:
        return self.start + sum((self.reach, self.descend, self.grip, self.lift, self.carry,
                                 self.lower, self.release, self.rise, self.back))

    def to_dict(self) -> dict:
        """Every field; ``slide`` only when set, so scripts without it read as before."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()
                if not (k == "slide" and not v)}

    @classmethod
    def from_dict(cls, d: dict) -> Move:
        d = dict(d)
        d["to"] = tuple(d["to"])
        return cls(**d)


HAND_SIZE = (0.08, 0.06, 0.03)
HAND_COLOR = (120, 160, 225)
SLEEVE_COLOR = (60, 55, 50)
TRAVEL_Z = 0.30  # the hand's bottom while travelling, well above every object


@dataclass(frozen=True)
class Script:
    """A whole demonstration as data: objects, the hand's rest, the moves, the clip length."""

    name: str
    objects: tuple[ObjectSpec, ...]
    moves: tuple[Move, ...]
    duration: float
    hand_rest: tuple[float, float, float] | None = (0.42, 0.72, 0.18)
    approach: str = ""

    def to_dict(self) -> dict:
        return {"name": self.name, "approach": self.approach, "duration": self.duration,
                "hand_rest": None if self.hand_rest is None else list(self.hand_rest),
                "objects": [o.to_dict() for o in self.objects],
                "moves": [m.to_dict() for m in self.moves]}

    @classmethod
    def from_dict(cls, d: dict) -> Script:
        rest = d.get("hand_rest")
        return cls(d["name"], tuple(ObjectSpec.from_dict(o) for o in d["objects"]),
                   tuple(Move.from_dict(m) for m in d.get("moves", [])), float(d["duration"]),
                   None if rest is None else tuple(rest), d.get("approach", ""))


_SCRIPT_KEYS = {"name", "approach", "duration", "hand_rest", "objects", "moves"}
_MOVE_TIMES = ("reach", "descend", "grip", "lift", "carry", "lower", "release", "rise", "back")


def script_from_json(data: object, file: str | None = None) -> Script:
    """A :class:`Script` from parsed JSON, every field checked against the schema that
    :meth:`Script.to_dict` writes; a fault names its JSON path instead of a ``KeyError``."""
    def fail(path: str, expected: str, value: object) -> GstlError:
        shown = repr(value)
        return GstlError(f"{path}: expected {expected}, found "
                         f"{shown if len(shown) <= 60 else shown[:57] + '...'}", file=file)

    def mapping(value: object, path: str, keys: set[str], required: set[str]) -> dict:
        if not isinstance(value, dict):
            raise fail(path, "an object", value)
        for key in value:
            if key not in keys:
                raise fail(f"{path}.{key}", f"no such key (one of {', '.join(sorted(keys))})",
                           value[key])
        for key in sorted(required - set(value)):
            raise GstlError(f"{path}: the key {key!r} is missing", file=file)
        return value

    def text(value: object, path: str) -> str:
        if not isinstance(value, str) or not value:
            raise fail(path, "a non-empty string", value)
        return value

    def number(value: object, path: str, low: float = 0.0, strict: bool = False) -> float:
        if (isinstance(value, bool) or not isinstance(value, int | float)
                or not math.isfinite(value) or value < low or (strict and value == low)):
            raise fail(path, f"a finite number {'>' if strict else '≥'} {low:g}", value)
        return float(value)

    def vector(value: object, path: str, size: int, low: float = -math.inf,
               strict: bool = False) -> list[float]:
        if not isinstance(value, list) or len(value) != size:
            raise fail(path, f"a list of {size} numbers", value)
        return [number(v, f"{path}[{i}]", low, strict) for i, v in enumerate(value)]

    top = mapping(data, "the script", _SCRIPT_KEYS, {"name", "duration", "objects"})
    text(top["name"], "name")
    if "approach" in top and not isinstance(top["approach"], str):
        raise fail("approach", "a string", top["approach"])
    number(top["duration"], "duration", strict=True)
    if top.get("hand_rest") is not None:
        vector(top["hand_rest"], "hand_rest", 3)
    objects = top["objects"]
    if not isinstance(objects, list) or not objects:
        raise fail("objects", "a non-empty list", objects)
    names: set[str] = set()
    for i, obj in enumerate(objects):
        path = f"objects[{i}]"
        keys = {"name", "type", "shape", "size", "color", "position"}
        mapping(obj, path, keys, keys)
        name = text(obj["name"], f"{path}.name")
        if name in names:
            raise fail(f"{path}.name", "a name no other object has", name)
        names.add(name)
        text(obj["type"], f"{path}.type")
        if obj["shape"] not in ("box", "cylinder"):
            raise fail(f"{path}.shape", "'box' or 'cylinder'", obj["shape"])
        vector(obj["size"], f"{path}.size", 3 if obj["shape"] == "box" else 2, 0.0, True)
        color = obj["color"]
        if not (isinstance(color, list) and len(color) == 3 and all(
                isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= 255
                for c in color)):
            raise fail(f"{path}.color", "three integers in 0-255", color)
        vector(obj["position"], f"{path}.position", 3)
    moves = top.get("moves", [])
    if not isinstance(moves, list):
        raise fail("moves", "a list", moves)
    fields = {"obj", "to", "onto", "start", "relation", "slide", *_MOVE_TIMES}
    for i, move in enumerate(moves):
        path = f"moves[{i}]"
        mapping(move, path, fields, {"obj", "to", "onto", "start"})
        if move["obj"] not in names:
            raise fail(f"{path}.obj", "the name of an object", move["obj"])
        if move["onto"] is not None and move["onto"] not in names:
            raise fail(f"{path}.onto", "null or the name of an object", move["onto"])
        vector(move["to"], f"{path}.to", 2)
        number(move["start"], f"{path}.start")
        for key in _MOVE_TIMES:
            if key in move:
                number(move[key], f"{path}.{key}")
        if not isinstance(move.get("relation", ""), str):
            raise fail(f"{path}.relation", "a string", move["relation"])
        if not isinstance(move.get("slide", False), bool):
            raise fail(f"{path}.slide", "true or false", move["slide"])
    return Script.from_dict(top)


def grasp_pose(spec: ObjectSpec, box: np.ndarray) -> np.ndarray:
    """Where the hand's bottom centre goes to hold an object whose box is ``box``."""
    cx, cy = (box[0] + box[1]) / 2, (box[2] + box[3]) / 2
    if spec.type == "plate":  # by the right rim, away from what rests on it
        return np.array([box[1] + HAND_SIZE[0] / 2 - 0.03, cy, box[5]])
    return np.array([cx, cy, box[5]])


def _ease(s: float) -> float:
    s = min(max(s, 0.0), 1.0)
    return s * s * (3 - 2 * s)


class _Timeline:
    """Hand and object positions over time, built by playing the moves in order."""

    def __init__(self, script: Script) -> None:
        self.script = script
        self.specs = {o.name: o for o in script.objects}
        pos = {o.name: np.asarray(o.position, float) for o in script.objects}
        support: dict[str, str | None] = {o.name: None for o in script.objects}
        self.phases: list[tuple[float, float, np.ndarray, np.ndarray, tuple, dict]] = []
        self.states: list[tuple[float, dict]] = [(0.0, dict(pos))]
        rest = np.asarray(script.hand_rest if script.hand_rest else (0, 0, 0), float)
        for move in script.moves:
            spec = self.specs[move.obj]
            box = spec.solid(pos[move.obj]).box()
            grasp = grasp_pose(spec, box)
            carried = self._carried(move.obj, support)
            z_support = 0.0 if move.onto is None else self.specs[move.onto].solid(
                pos[move.onto]).box()[5]
            target_obj = np.array([move.to[0], move.to[1], z_support])
            offset = target_obj - pos[move.obj]
            release = grasp + offset
            carry_z = grasp[2] if move.slide else TRAVEL_Z
            keys = [
                (move.reach, rest, np.r_[grasp[:2], TRAVEL_Z], ()),
                (move.descend, np.r_[grasp[:2], TRAVEL_Z], grasp, ()),
                (move.grip, grasp, grasp, ()),
                (move.lift, grasp, np.r_[grasp[:2], carry_z], carried),
                (move.carry, np.r_[grasp[:2], carry_z], np.r_[release[:2], carry_z], carried),
                (move.lower, np.r_[release[:2], carry_z], release, carried),
                (move.release, release, release, ()),
                (move.rise, release, np.r_[release[:2], TRAVEL_Z], ()),
                (move.back, np.r_[release[:2], TRAVEL_Z], rest, ()),
            ]
            t = move.start
            snapshot = dict(pos)
            for duration, a, b, moving in keys:
                self.phases.append((t, t + duration, np.asarray(a, float), np.asarray(b, float),
                                    moving, {n: snapshot[n] - grasp for n in moving}))
                t += duration
            for name in carried:
                pos[name] = pos[name] + offset
            support[move.obj] = move.onto
            self.states.append((move.start + move.reach + move.descend + move.grip, dict(pos)))
        self.rest = rest

    @staticmethod
    def _carried(obj: str, support: dict[str, str | None]) -> tuple[str, ...]:
        out = [obj]
        changed = True
        while changed:
            changed = False
            for name, base in support.items():
                if base in out and name not in out:
                    out.append(name)
                    changed = True
        return tuple(out)

    def at(self, t: float) -> tuple[np.ndarray | None, dict[str, np.ndarray]]:
        """Hand bottom centre (None without a hand) and object bottom centres at time t."""
        pos = dict(self.states[0][1])
        for start, state in self.states[1:]:
            if t >= start:
                pos = dict(state)
        hand = self.rest.copy() if self.script.hand_rest is not None else None
        for t0, t1, a, b, moving, rel in self.phases:
            if t < t0:
                break
            s = 1.0 if t1 <= t0 else (t - t0) / (t1 - t0)
            if t <= t1:
                hand = a + (b - a) * _ease(s)
                for name in moving:
                    pos[name] = hand + rel[name]
                break
            hand = b
        return hand, pos


def scene_background(camera: Camera) -> list[Solid]:
    """Floor, a back wall and the table (its surface at z = 0)."""
    return [
        box_solid("floor", "floor", (70, 80, 90), (6.0, 6.0, 0.01), (0.0, 1.0, -0.76), False),
        box_solid("wall", "wall", (200, 200, 195), (6.0, 0.02, 3.0), (0.0, 1.8, -0.76), False),
        box_solid("table", "table", (170, 185, 198), (1.4, 1.1, 0.04), (0.0, 0.4, -0.04), False),
    ]


_TARGET = (0.0, 0.44, 0.0)
_POSITION = (0.0, -0.30, 0.75)


def default_camera(width: int = 320, height: int = 240, pitch: float | None = None) -> Camera:
    """In front of and above the table, looking down at its middle; ``pitch`` (degrees below
    the horizon) moves it on the circle through the default pose (about 45°) around the same
    point, so other views of the same scene can be rendered."""
    if pitch is None:
        return Camera.look_at(width, height, 60.0, _POSITION, _TARGET)
    if not 5.0 <= pitch <= 85.0:
        raise ValueError(f"camera pitch {pitch}° outside 5–85°")
    distance = math.dist(_POSITION, _TARGET)
    a = math.radians(pitch)
    position = (0.0, _TARGET[1] - distance * math.cos(a), distance * math.sin(a))
    return Camera.look_at(width, height, 60.0, position, _TARGET)


@dataclass
class RenderedFrame:
    index: int            # 1-based frame number
    color: np.ndarray     # uint8 BGR after the sensor
    depth: np.ndarray     # uint16 depth units after the sensor
    truth: list[tuple]    # (object, type, x0, x1, y0, y1, z0, z1)
    truth2d: list[tuple]  # (object, u0, v0, u1, v1, visible fraction)


def render_script(script: Script, camera: Camera, fps: float, seed: int,
                  n_frames: int | None = None, depth_step: int = 1,
                  noise: float = 1.0) -> Iterator[RenderedFrame]:
    """Frames 1… of a demonstration with ground truth (3D boxes in metres, visible 2D boxes).
    ``noise`` multiplies the sensor's colour and depth noise (1: the bundled demos')."""
    timeline = _Timeline(script)
    renderer = Renderer(camera, scene_background(camera))
    sensor = Sensor(seed)
    sensor.color_sigma *= noise
    sensor.depth_sigma *= noise
    total = n_frames if n_frames is not None else int(round(script.duration * fps))
    for index in range(total):
        t = index / fps
        hand, pos = timeline.at(t)
        solids = [timeline.specs[o.name].solid(pos[o.name]) for o in script.objects]
        if hand is not None:
            solids.append(box_solid("hand_1", "hand", HAND_COLOR, HAND_SIZE, hand))
            # the person sits behind the table, facing the camera
            wrist = hand + np.array([0.01, HAND_SIZE[1] / 2 - 0.005, HAND_SIZE[2] * 0.6])
            shoulder = np.array([0.30, 1.10, 0.55])
            solids.append(beam_solid("sleeve", SLEEVE_COLOR, wrist, shoulder, 0.05))
        frame = renderer.render(solids)
        truth, truth2d = [], []
        for k, solid in enumerate(solids):
            if not solid.tracked:
                continue
            truth.append((solid.name, solid.type, *map(float, solid.box())))
            ys, xs = np.nonzero(frame.ids == k)
            full = renderer.silhouette_area(solid)
            if len(xs):
                truth2d.append((solid.name, int(xs.min()), int(ys.min()), int(xs.max()) + 1,
                                int(ys.max()) + 1, min(1.0, len(xs) / max(full, 1))))
            else:
                truth2d.append((solid.name, 0, 0, 0, 0, 0.0))
        yield RenderedFrame(index + 1, sensor.color(frame),
                           sensor.depth(frame, camera.depth_scale, depth_step),
                            truth, truth2d)


# --- writing a demonstration --------------------------------------------------------------------

def write_demo(script: Script, out_dir, camera: Camera, fps: float, seed: int,
               video_suffix: str = ".mp4", n_frames: int | None = None,
               progress: bool = False, depth_step: int = 1, noise: float = 1.0) -> dict:
    """Render ``script`` into ``out_dir``: ``<name>.mp4`` (colour), ``<name>_depth.npz``,
    ``<name>_truth.csv`` (frame table, metres), ``<name>_truth2d.csv`` (visible 2D boxes and
    visible fraction) and ``<name>.json`` (fps, camera, script, files). Returns the JSON data."""
    import csv
    import json
    from pathlib import Path

    from tqdm import tqdm

    from gstl.errors import atomic_output
    from gstl.frames import from_rows, write_frame_table
    from gstl.video.io import VideoWriter, write_depth

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = script.name
    total = n_frames if n_frames is not None else int(round(script.duration * fps))
    depth_frames, rows, rows2d = [], [], []
    with VideoWriter(out / f"{name}{video_suffix}", fps) as video:
        for frame in tqdm(render_script(script, camera, fps, seed, total, depth_step,
                                        noise),
                          total=total,
                          disable=not progress, desc=name, unit="frame", leave=False):
            video.write(frame.color)
            depth_frames.append(frame.depth)
            rows += [(frame.index, *row) for row in frame.truth]
            rows2d += [(frame.index, *row) for row in frame.truth2d]
    write_depth(out / f"{name}_depth.npz", depth_frames)
    write_frame_table(from_rows(rows, source=name), out / f"{name}_truth.csv")
    with atomic_output(out / f"{name}_truth2d.csv") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(("frame", "object", "u0", "v0", "u1", "v1", "visible"))
        for frame_no, obj, u0, v0, u1, v1, visible in rows2d:
            writer.writerow((frame_no, obj, u0, v0, u1, v1, f"{visible:.3f}"))
    meta = {
        "name": name, "fps": fps, "frames": total, "seed": seed, "noise": noise,
        "depth_size": [camera.width // depth_step, camera.height // depth_step],
        "video": f"{name}{video_suffix}", "depth": f"{name}_depth.npz",
        "truth": f"{name}_truth.csv", "truth2d": f"{name}_truth2d.csv",
        "units": "metres; x right, y away from the camera, z up; table surface z = 0",
        "camera": camera.to_dict(), "script": script.to_dict(),
        "moves": [_move_frames(m, fps) for m in script.moves],
    }
    with atomic_output(out / f"{name}.json") as handle:
        json.dump(meta, handle, indent=1)
        handle.write("\n")
    return meta


def _move_frames(move: Move, fps: float) -> dict:
    """The key frames of a move (1-based frame numbers), for the miner and the tests."""
    t = move.start
    marks = {"start": t}
    for phase in ("reach", "descend", "grip", "lift", "carry", "lower", "release", "rise",
                  "back"):
        t += getattr(move, phase)
        marks[phase + "_end"] = t
    return {"object": move.obj, "onto": move.onto, "to": list(move.to),
            "relation": move.relation,
            **{k: int(round(v * fps)) + 1 for k, v in marks.items()}}
