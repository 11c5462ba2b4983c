"""Realistic frame tables with ground truth: seeded bimanual table-top takes, no rendering.

The bundled demonstrations cooperate with the miner (one hand, no jitter, the hand far from every
object but the one it moves); real recordings do not. This module writes frame tables shaped like
the 20 measured real takes: 30 fps, 500–750 frames, 5–7 objects of distinct types, two hands
(``left_hand_1``, ``right_hand_1``) often busy at once, manipulations of 50–620 frames of which
about half change no relation (hold, pour, stir and put back), hands hovering 3–6 cm from objects
they do not touch, objects carried by another one standing on them, and measurement noise:
per-axis jitter of the box centre (y, the depth, noisiest), slow drift, size jitter and drift,
depth glitches when a hand passes in front of an object, and dropped rows. Hands travel over the
table between stops and never touch what they do not manipulate; an object is moved by one hand
at a time, and nothing another hand does changes what a manipulation's truth says.

Ground truth per manipulation: the agent, the object it touches, what moved with it, the contact
frames, the kind (``held``, ``moved_and_put_back``, ``moved``) and the relations that hold just
before and just after it. Relations come from the noise-free boxes through the project's own
relation code (:func:`gstl.space.directions.relation3`, the direction table, the miner's ε and δ),
so the truth says what the miner's terms say; see ``tests/data/realistic/README.md``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gstl.errors import GstlError, atomic_output
from gstl.frames import FrameTable, write_frame_table
from gstl.mining.terms import DEFAULT_EPS, DEFAULT_TOL
from gstl.space.directions import DIRECTIONS, box_distance, directions_of, relation3

FPS = 30.0
FRAMES = (500, 750)
N_OBJECTS = (5, 7)
HANDS = ("left_hand_1", "right_hand_1")
HAND_SIZE = (0.09, 0.09, 0.07)
#: Rest positions of the hands (centres), at the table's front corners.
REST = {"left_hand_1": (-0.47, 0.02, 0.06), "right_hand_1": (0.47, 0.02, 0.06)}
#: Height of a hand's box centre while it travels between stops (above the tallest object).
TRAVEL = 0.36
#: The table surface (x, y) within which objects are placed; z = 0 is the surface.
TABLE = ((-0.36, 0.36), (0.06, 0.50))

#: Measured on real takes (cm): std of a static box centre over a take, and the 95th
#: percentile of its frame-to-frame change, per axis x, y, z.
CENTRE_STD = (0.3, 0.9, 0.5)
STEP_P95 = (0.5, 1.7, 0.6)
#: Lag-one correlation of the jitter (frame-to-frame changes are smaller than independent noise
#: of the same spread would give).
JITTER_RHO = 0.3
#: Largest slow slide of a static box over a take (m), as measured.
MAX_DRIFT = 0.08

KINDS = ("held", "moved_and_put_back", "moved")


@dataclass(frozen=True)
class Variation:
    """Settings of a corpus beyond the measured figures, for held-out sets: ``noise`` scales
    every measurement noise (jitter, drift, size noise, slides), ``objects`` is the range of
    scene objects per take, ``sizes`` spreads every object's size by a factor drawn from
    [1 − sizes, 1 + sizes] per axis. The default is the corpus of the measured figures."""

    noise: float = 1.0
    objects: tuple[int, int] = N_OBJECTS
    sizes: float = 0.0

    def check(self) -> None:
        lo, hi = self.objects
        if not 0 <= self.noise <= 5:
            raise GstlError(f"the noise scale must lie in 0..5, found {self.noise}")
        if not 2 <= lo <= hi <= len(CATALOGUE):
            raise GstlError(f"the object range must lie in 2..{len(CATALOGUE)}, found {lo}-{hi}")
        if not 0 <= self.sizes < 0.5:
            raise GstlError(f"the size spread must lie in [0, 0.5) (0.5 would let a size reach "
                           f"zero), found {self.sizes}")

    @property
    def is_default(self) -> bool:
        return self == Variation()
VERB_KIND = {"hold": "held", "stir": "held", "pour": "moved_and_put_back",
             "lift": "moved_and_put_back", "move": "moved", "carry_by": "moved"}


@dataclass(frozen=True)
class Catalogue:
    """An object type: its size (x, y, z in metres) and what can be done with it."""

    size: tuple[float, float, float]
    support: bool = False      # flat: other objects can stand on it
    container: bool = False    # can be poured into, can hold a utensil
    pourable: bool = False
    stands_in: str | None = None  # a utensil that stands in a container of this type


CATALOGUE: dict[str, Catalogue] = {
    "plate": Catalogue((0.24, 0.24, 0.02), support=True),
    "board": Catalogue((0.30, 0.20, 0.02), support=True),
    "bowl": Catalogue((0.16, 0.16, 0.07), container=True),
    "cup": Catalogue((0.08, 0.08, 0.10), container=True, pourable=True),
    "glass": Catalogue((0.07, 0.07, 0.12), container=True, pourable=True),
    "jug": Catalogue((0.12, 0.10, 0.20), pourable=True),
    "whisk": Catalogue((0.05, 0.05, 0.27), stands_in="bowl"),
    "spoon": Catalogue((0.17, 0.03, 0.02)),
    "fork": Catalogue((0.19, 0.03, 0.02)),
    "knife": Catalogue((0.21, 0.02, 0.02)),
}

ONTOLOGY_TEXT = "\n".join([
    "# Parthood for the realistic corpus (child : parent): scene, categories, object types.",
    "tool : scene", "body_part : scene", "hand : body_part",
    *(f"{t} : tool" for t in CATALOGUE), ""])

Triple = tuple[str, str, str]


@dataclass(frozen=True)
class Manipulation:
    """One ground-truth manipulation; ``first``/``last`` are the contact frames."""

    id: str
    agent: str
    object: str
    carried: tuple[str, ...]
    first: int
    last: int
    kind: str
    verb: str
    before: tuple[Triple, ...]
    after: tuple[Triple, ...]
    #: the smallest |gap − ε| (metres) between a moved object and another scene object just
    #: before and just after: below the jitter of a gap, no measurement decides the truth
    eps_margin: float = 1.0
    #: per axis x, y, z: the smallest shift of a box along it that makes an endpoint
    #: comparison deciding a direction cross δ (1.0: none near), just before and just after
    tol_margin: tuple[float, float, float] = (1.0, 1.0, 1.0)

    def to_dict(self) -> dict:
        return {"id": self.id, "agent": self.agent, "object": self.object,
                "carried": list(self.carried), "first": self.first, "last": self.last,
                "kind": self.kind, "verb": self.verb,
                "changes": {"before": [list(t) for t in self.before],
                            "after": [list(t) for t in self.after]},
                "eps_margin": self.eps_margin, "tol_margin": list(self.tol_margin)}


@dataclass(frozen=True, eq=False)
class Take:
    """A generated take: the measured frame table, the noise-free one, and the truth."""

    name: str
    seed: int
    measured: FrameTable
    truth: FrameTable
    manipulations: tuple[Manipulation, ...]
    noise: Mapping[str, list] = field(default_factory=dict)
    variation: Variation = Variation()

    @property
    def objects(self) -> dict[str, str]:
        return dict(zip(self.truth.objects, self.truth.types, strict=True))

    def truth_dict(self) -> dict:
        return {"take": self.name, "table": f"{self.name}.csv", "seed": self.seed,
                "fps": FPS, "frames": [self.truth.first_frame,
                                       self.truth.first_frame + self.truth.n_frames - 1],
                "objects": self.objects, "eps": DEFAULT_EPS, "tol": DEFAULT_TOL,
                "manipulations": [m.to_dict() for m in self.manipulations],
                "noise": dict(self.noise),
                **({} if self.variation.is_default else {"variation": {
                    "noise": self.variation.noise, "objects": list(self.variation.objects),
                    "sizes": self.variation.sizes}})}


# --------------------------------------------------------------------------- relations


def relations(boxes: Mapping[str, Sequence[float]], about: Iterable[str],
              eps: float = DEFAULT_EPS, tol: float = DEFAULT_TOL) -> frozenset[Triple]:
    """The relation triples that involve the objects ``about``, as the miner's terms read them.

    ``[X, dir, Y]``: Y is closer than ε to X and X's 3D relation to Y is admitted by ``dir``
    (the pair terms), kept when X or Y is in ``about``. ``[X, dir, "empty"]`` for X in
    ``about``: no object closer than ε stands in ``dir`` to X (the empty terms). ``boxes`` holds
    scene objects only (agents are not scene neighbours).
    """
    about = frozenset(about)
    out: set[Triple] = set()
    for x in sorted(about & set(boxes)):
        have = set()
        for y in sorted(boxes):
            if y == x or box_distance(boxes[x], boxes[y]) >= eps:
                continue
            for d in directions_of(relation3(boxes[x], boxes[y], tol)):
                out.add((x, d, y))
                have.add(d)
            for d in directions_of(relation3(boxes[y], boxes[x], tol)):
                out.add((y, d, x))
        out |= {(x, d, "empty") for d in DIRECTIONS if d not in have}
    return frozenset(out)


# --------------------------------------------------------------------------- motion


def _min_jerk(n: int) -> np.ndarray:
    tau = np.arange(1, n + 1) / n
    return tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)


def _path(keys: Sequence[tuple[int, Sequence[float]]]) -> np.ndarray:
    """Positions for frames keys[0]..keys[-1] (inclusive), smooth between the key positions."""
    f0 = keys[0][0]
    out = np.empty((keys[-1][0] - f0 + 1, 3))
    out[0] = keys[0][1]
    for (fa, pa), (fb, pb) in zip(keys, keys[1:], strict=False):
        if fb <= fa:
            raise ValueError(f"key frames must increase: {fa}, {fb}")
        pa, pb = np.asarray(pa, float), np.asarray(pb, float)
        out[fa - f0 + 1:fb - f0 + 1] = pa + _min_jerk(fb - fa)[:, None] * (pb - pa)
    return out


def _splits(rng: np.random.Generator, total: int, weights: Sequence[float]) -> list[int]:
    """Cumulative frame offsets 0 < … < total dividing ``total`` frames by noisy weights."""
    w = np.asarray(weights, float) * rng.uniform(0.7, 1.3, len(weights))
    cuts = np.round(np.cumsum(w) / w.sum() * total).astype(int)
    out, prev = [], 0
    for c in cuts[:-1]:
        prev = max(prev + 1, int(c))
        out.append(prev)
    out.append(total)
    if out[-2] >= total:
        raise ValueError("too few frames for the phases")
    return out


def _air_path(f0: int, f1: int, stops: Sequence[tuple[np.ndarray, int]]) -> np.ndarray:
    """Positions for frames f0..f1 through ``stops`` (position, frames to pause there), rising
    to :data:`TRAVEL` height between stops; frames are shared by segment length."""
    points: list[tuple[np.ndarray, int]] = []
    for k, (pos, pause) in enumerate(stops):
        if k:
            prev = stops[k - 1][0]
            points += [(np.array([prev[0], prev[1], TRAVEL]), 0),
                       (np.array([pos[0], pos[1], TRAVEL]), 0)]
        points.append((np.asarray(pos, float), pause))
    lengths = np.array([np.linalg.norm(b[0] - a[0]) for a, b in zip(points, points[1:],
                                                                      strict=False)])
    pauses = sum(p for _, p in points)
    moving = f1 - f0 - pauses
    if moving < 2 * len(lengths):
        raise ValueError("too few frames for the path")
    share = 2 + np.floor((moving - 2 * len(lengths)) * lengths / max(lengths.sum(), 1e-9))
    share[-1] += moving - share.sum()
    keys, f = [(f0, points[0][0])], f0
    if points[0][1]:
        f += points[0][1]
        keys.append((f, points[0][0]))
    for (pos, pause), n in zip(points[1:], share.astype(int), strict=True):
        f += n
        keys.append((f, pos))
        if pause:
            f += pause
            keys.append((f, pos))
    return _path(keys)


def _box(centre: Sequence[float], size: Sequence[float]) -> tuple[float, ...]:
    return tuple(v for c, s in zip(centre, size, strict=True) for v in (c - s / 2, c + s / 2))


# --------------------------------------------------------------------------- the generator


@dataclass
class _Plan:
    hand: str
    verb: str
    obj: str
    carried: tuple[str, ...]
    start: int
    first: int
    last: int
    end: int
    paths: dict[str, tuple[int, np.ndarray]]  # name → (first index, positions); stays after
    movers: frozenset[str]
    refs: frozenset[str]       # objects whose relations the truth reads: they must stay put
    targets: tuple[str, ...] = ()
    group: int = -1


@dataclass
class _Lock:
    start: int
    end: int
    movers: frozenset[str]
    refs: frozenset[str]
    group: int


class _World:
    """Noise-free positions of every box over the take, built manipulation by manipulation."""

    def __init__(self, rng: np.random.Generator, n_frames: int) -> None:
        self.rng = rng
        self.n = n_frames
        self.types: dict[str, str] = {}
        self.size: dict[str, np.ndarray] = {}
        self.pos: dict[str, np.ndarray] = {}
        self.locks: list[_Lock] = []
        self.plans: list[_Plan] = []

    # -- layout
    def add(self, name: str, typ: str, size: Sequence[float], centre: Sequence[float]) -> None:
        self.types[name] = typ
        self.size[name] = np.asarray(size, float)
        self.pos[name] = np.tile(np.asarray(centre, float), (self.n, 1))

    @property
    def scene(self) -> list[str]:
        return [o for o in self.types if self.types[o] != "hand"]

    def box(self, name: str, t: int, centre: np.ndarray | None = None) -> tuple[float, ...]:
        return _box(self.pos[name][t] if centre is None else centre, self.size[name])

    def boxes(self, t: int, override: Mapping[str, np.ndarray] | None = None) -> dict:
        override = override or {}
        return {o: self.box(o, t, override.get(o)) for o in self.scene}

    def dependents(self, name: str, t: int) -> list[str]:
        """Objects standing on or in ``name`` at index t (they move when it moves)."""
        b = self.box(name, t)
        out = []
        for o in self.scene:
            if o == name:
                continue
            c = self.box(o, t)
            inside = b[0] - 1e-6 <= (c[0] + c[1]) / 2 <= b[1] + 1e-6 and \
                b[2] - 1e-6 <= (c[2] + c[3]) / 2 <= b[3] + 1e-6
            on = abs(c[4] - b[5]) < 1e-6
            within = CATALOGUE[self.types[name]].container and b[4] < c[4] < b[5]
            if inside and (on or within):
                out.append(o)
        return out

    def locked(self, start: int, end: int,
               group: int = -1) -> tuple[frozenset[str], frozenset[str]]:
        """(moving, referenced) objects of the plans overlapping [start, end] (a reader/writer
        lock: another plan may refer to a referenced object, but move neither kind)."""
        moving: set[str] = set()
        referenced: set[str] = set()
        for lock in self.locks:
            shared = group >= 0 and lock.group == group
            if lock.start <= end and start <= lock.end and not shared:
                moving |= lock.movers
                referenced |= lock.refs
        return frozenset(moving), frozenset(referenced)

    def neighbours(self, name: str, t: int, within: float = DEFAULT_EPS + 0.005,
                   centre: np.ndarray | None = None) -> set[str]:
        b = self.box(name, t, centre)
        return {o for o in self.scene if o != name and box_distance(b, self.box(o, t)) < within}

    def free(self, name: str, centre: np.ndarray, t: int, ignore: Iterable[str],
             avoid: Iterable[str], margin: float = 0.012) -> bool:
        """The box of ``name`` at ``centre`` fits on the table from index t on."""
        b = _box(centre, self.size[name])
        (x_lo, x_hi), (y_lo, y_hi) = TABLE
        if b[0] < x_lo or b[1] > x_hi or b[2] < y_lo or b[3] > y_hi:
            return False
        ignore = set(ignore) | {name}
        avoid = set(avoid)
        for o in self.scene:
            if o in ignore:
                continue
            for s in range(t, self.n, 25):
                c = self.box(o, s)
                gap = box_distance(b, c)
                if gap < margin or (o in avoid and gap < DEFAULT_EPS + 0.005):
                    return False
        return True

    # -- committing a plan
    def commit(self, plan: _Plan) -> None:
        for name, (f0, path) in plan.paths.items():
            self.pos[name][f0:f0 + len(path)] = path
            self.pos[name][f0 + len(path):] = path[-1]
        self.locks.append(_Lock(plan.start, plan.end, plan.movers, plan.refs, plan.group))
        self.plans.append(plan)


def _layout(rng: np.random.Generator, world: _World, variation: Variation = Variation()
            ) -> None:
    """5–7 objects (``variation.objects``) of distinct types placed without overlap; some
    stacks (a cup on a plate, a whisk in a bowl) so that carrying-by and stirring can happen."""
    n = int(rng.integers(variation.objects[0], variation.objects[1] + 1))
    chosen: list[str] = []
    if rng.random() < 0.7:
        chosen += ["bowl", "whisk"]
    if rng.random() < 0.7:
        chosen += ["plate", str(rng.choice(["cup", "glass"]))]
    rest = [t for t in CATALOGUE if t not in chosen]
    rng.shuffle(rest)
    chosen += rest[:max(0, n - len(chosen))]
    chosen = chosen[:n]
    if "whisk" in chosen and "bowl" not in chosen:
        chosen[chosen.index("whisk")] = next(t for t in rest if t not in chosen and t != "whisk")
    for hand in HANDS:
        world.add(hand, "hand", HAND_SIZE, REST[hand])
    # supports and large things first, then those that may stand on or in them
    order = sorted(chosen, key=lambda t: (CATALOGUE[t].stands_in is not None,
                                          -np.prod(CATALOGUE[t].size[:2])))
    for typ in order:
        spec = CATALOGUE[typ]
        name = f"{typ}_1"
        size = np.asarray(spec.size)
        if variation.sizes > 0:
            size = size * rng.uniform(1 - variation.sizes, 1 + variation.sizes, 3)
        if spec.stands_in is not None:
            host = f"{spec.stands_in}_1"
            if host not in world.types:  # its container did not fit on the table
                continue
            hb = world.box(host, 0)
            centre = ((hb[0] + hb[1]) / 2 + rng.uniform(-0.02, 0.02),
                      (hb[2] + hb[3]) / 2 + rng.uniform(-0.02, 0.02),
                      hb[4] + 0.015 + size[2] / 2)
            world.add(name, typ, size, centre)
            continue
        plate = next((o for o in world.scene if CATALOGUE[world.types[o]].support), None)
        stack = (plate is not None and typ in ("cup", "glass") and not world.dependents(plate, 0)
                 and rng.random() < 0.8)
        for _ in range(400):
            if stack:
                pb = world.box(plate, 0)
                x = rng.uniform(pb[0] + size[0] / 2 + 0.01, pb[1] - size[0] / 2 - 0.01)
                y = rng.uniform(pb[2] + size[1] / 2 + 0.01, pb[3] - size[1] / 2 - 0.01)
                centre = np.array([x, y, pb[5] + size[2] / 2])
                ignore = [plate]
            else:
                (x_lo, x_hi), (y_lo, y_hi) = TABLE
                centre = np.array([rng.uniform(x_lo + size[0] / 2, x_hi - size[0] / 2),
                                   rng.uniform(y_lo + size[1] / 2, y_hi - size[1] / 2),
                                   size[2] / 2])
                ignore = []
            world.add(name, typ, size, centre)
            if world.free(name, centre, 0, ignore, (), margin=0.015):
                break
            del world.types[name]
        else:
            continue  # the table is full: fewer objects


class _Planner:
    """Plans one manipulation at a time for a hand, against the world built so far."""

    def __init__(self, rng: np.random.Generator, world: _World) -> None:
        self.rng = rng
        self.world = world
        self.into: str | None = None  # the container a pour must go into, if any

    # -- pieces shared by every verb
    def duration(self, median: float, lo: int, limit: int) -> int | None:
        d = int(np.clip(round(median * math.exp(self.rng.normal(0, 0.5))), lo, 620))
        d = min(d, limit)
        return d if d >= lo else None

    def grasp_offset(self, hand: str, obj: str, top: bool = False) -> np.ndarray:
        """Hand centre − object centre while in contact: at the object's side facing the hand
        or at its front (then the gap lies along y, the noisiest axis), a few millimetres off
        it or overlapping it, never below the table."""
        w = self.world
        so, sh = w.size[obj], w.size[hand]
        side = -1.0 if hand.startswith("left") else 1.0
        gap = self.rng.uniform(-0.012, 0.004)
        if self.rng.random() < 0.5:
            dx = side * (so[0] / 2 + sh[0] / 2 + gap)
            dy = self.rng.uniform(-0.25, 0.25) * so[1]
        else:
            dx = self.rng.uniform(-0.25, 0.25) * so[0]
            dy = -(so[1] / 2 + sh[1] / 2 + gap)
        if top:  # the hand's top at the object's top (a utensil held by its handle)
            dz = so[2] / 2 - sh[2] / 2
        elif so[2] <= sh[2]:  # flat: the hand rests on the table beside it
            dz = (sh[2] - so[2]) / 2
        else:
            dz = self.rng.uniform(-0.2, 1.0) * (so[2] - sh[2]) / 2
        return np.array([dx, dy, dz])

    def hover_point(self, hand: str, t: int, exclude: Iterable[str]) -> np.ndarray | None:
        """A point 3–6 cm above or beside some other object (a hand over a crowded table)."""
        w = self.world
        options = [o for o in w.scene if o not in set(exclude)]
        if not options:
            return None
        o = options[int(self.rng.integers(len(options)))]
        b = w.box(o, t)
        sh = w.size[hand]
        d = self.rng.uniform(0.03, 0.06)
        if self.rng.random() < 0.6:  # above
            return np.array([(b[0] + b[1]) / 2 + self.rng.uniform(-0.03, 0.03),
                             (b[2] + b[3]) / 2 + self.rng.uniform(-0.03, 0.03),
                             b[5] + d + sh[2] / 2])
        side = -1.0 if hand.startswith("left") else 1.0
        x = (b[0] - d - sh[0] / 2) if side < 0 else (b[1] + d + sh[0] / 2)
        return np.array([x, (b[2] + b[3]) / 2, max(sh[2] / 2, (b[4] + b[5]) / 2)])

    def hand_path(self, hand: str, start: int, first: int, last: int, end: int,
                  contact: np.ndarray, offset: np.ndarray,
                  near: Iterable[str]) -> tuple[int, np.ndarray]:
        """Rest → (hover) → beside the grasp → contact … release → back off → (hover) → rest,
        travelling over the table at :data:`TRAVEL` height between stops."""
        rng = self.rng
        rest = np.asarray(REST[hand], float)
        grasp, release = contact[0], contact[-1]
        out = offset * np.array([1, 1, 0])
        out = 0.06 * out / (np.linalg.norm(out) or 1.0) + np.array([0, 0, 0.02])
        stops: list[tuple[np.ndarray, int]] = [(rest, 0)]
        hover = self.hover_point(hand, start, near) if rng.random() < 0.6 else None
        if hover is not None and first - start >= 60:
            stops.append((hover, int(rng.integers(8, min(40, first - start - 50) + 1))))
        stops.append((grasp + out, 0))
        before = _air_path(start, first - 8, stops)
        before = np.concatenate([before, _path([(first - 8, grasp + out), (first, grasp)])[1:]])
        stops = [(release + out, 0)]
        hover = self.hover_point(hand, last, near) if rng.random() < 0.3 else None
        if hover is not None and end - last >= 60:
            stops.append((hover, int(rng.integers(8, min(30, end - last - 50) + 1))))
        stops.append((rest, 0))
        after = np.concatenate([_path([(last, release), (last + 8, release + out)]),
                                _air_path(last + 8, end, stops)[1:]])
        full = np.concatenate([before[:-1], contact, after[1:]])
        assert len(full) == end - start + 1
        return start, full

    def collides(self, hand: str, paths: Mapping[str, tuple[int, np.ndarray]], first: int,
                 last: int, allowed: Iterable[str]) -> bool:
        """The hand would touch (come within 5 mm of) an object other than those it handles, or
        pass through one, or an object it moves would touch the other hand: hands go round and
        over what they do not manipulate."""
        w = self.world
        allowed = set(allowed)

        def track(name: str, frames: np.ndarray) -> np.ndarray:
            pos = w.pos[name][frames].copy()
            if name in paths:
                f0, path = paths[name]
                inside = (frames >= f0) & (frames < f0 + len(path))
                pos[inside] = path[frames[inside] - f0]
                pos[frames >= f0 + len(path)] = path[-1]
            return pos

        def close(a: str, b: str, frames: np.ndarray) -> np.ndarray:
            pa, pb = track(a, frames), track(b, frames)
            gap = np.zeros(len(frames))
            for k in range(3):
                half = (w.size[a][k] + w.size[b][k]) / 2
                g = np.maximum(np.abs(pa[:, k] - pb[:, k]) - half, 0)
                gap += g * g
            return np.sqrt(gap) < 0.005

        start, hand_track = paths[hand]
        frames = np.arange(start, start + len(hand_track))
        for o in w.scene:
            near = close(hand, o, frames)
            if o in allowed:
                near &= (frames < first - 8) | (frames > last + 8)
            if near.any():
                return True
        others = [h for h in HANDS if h != hand]
        for name, (f0, _) in paths.items():
            if name in HANDS:
                continue
            later = np.arange(f0, w.n)
            if any(close(name, h, later).any() for h in others):
                return True
        return False

    def window(self, start: int, contact: int) -> tuple[int, int, int] | None:
        rng = self.rng
        approach = int(rng.integers(30, 80))
        retreat = int(rng.integers(30, 70))
        first = start + approach
        last = first + contact - 1
        end = last + retreat
        if end >= self.world.n - 2:
            return None
        return first, last, end

    # -- verbs
    def plan(self, hand: str, start: int, verb: str, group: int = -1,
             obj: str | None = None, window: tuple[int, int] | None = None) -> _Plan | None:
        w = self.world
        room = w.n - start - 70 - 60 - 2
        medians = {"move": 320, "carry_by": 330, "hold": 330, "lift": 310, "pour": 380,
                   "stir": 380}
        minimum = {"move": 60, "carry_by": 70, "hold": 50, "lift": 60, "pour": 90, "stir": 80}
        if window is not None:
            contact = window[1] - window[0] + 1
            first, last = window
            start = first - int(self.rng.integers(30, 50))
            end = last + int(self.rng.integers(30, 50))
            if end >= w.n - 2 or start < 1:
                return None
        else:
            d = self.duration(medians[verb], minimum[verb], room)
            if d is None:
                return None
            slot = self.window(start, d)
            if slot is None:
                return None
            first, last, end = slot
            contact = d
        moving, referenced = w.locked(start, end, group)
        busy = moving | referenced
        candidates = self.objects(verb, first - 1, busy)
        if obj is not None:
            candidates = [obj] if obj in candidates else []
        if not candidates:
            return None
        obj = candidates[int(self.rng.integers(len(candidates)))]
        method = getattr(self, "_" + verb)
        moved = method(hand, obj, first, contact, busy)
        if moved is None:
            return None
        paths, touched, carried, targets = moved
        offset = self.grasp_offset(hand, touched, top=(verb == "stir"))
        contact_path = paths[touched][1] + offset
        paths = dict(paths)
        paths[hand] = self.hand_path(hand, start, first, last, end, contact_path, offset,
                                     [touched, *carried])
        if self.collides(hand, paths, first, last, [touched, *carried]):
            return None
        movers = {name for name in paths if name != hand}
        near = set(targets)
        for name in movers:  # the neighbours before and after: the truth's relations read them
            near |= w.neighbours(name, first - 1)
            f0, path = paths[name]
            near |= w.neighbours(name, f0 + len(path) - 1, centre=path[-1])
        refs = near - movers
        if movers & busy or refs & moving or self.disturbs(paths, start, end):
            return None
        plan = _Plan(hand, verb, touched, tuple(sorted(carried)), start, first, last, end,
                     paths, frozenset(movers), frozenset(refs), tuple(targets), group)
        if not self.check(plan):
            return None
        return plan

    def disturbs(self, paths: Mapping[str, tuple[int, np.ndarray]], start: int, end: int) -> bool:
        """The paths would change what holds just before or after a committed manipulation
        (an object carried past it, say): its truth must stay what its verb means."""
        w = self.world
        for plan in w.plans:
            if plan.end < start or plan.start > end:
                continue
            movers = [plan.obj, *plan.carried]
            for t in (plan.first - 1, plan.last + 1):
                override = {}
                for name, (f0, path) in paths.items():
                    if name in w.types and w.types[name] != "hand" and t >= f0:
                        override[name] = path[min(t - f0, len(path) - 1)]
                if override and relations(w.boxes(t, override), movers) != \
                        relations(w.boxes(t), movers):
                    return True
        return False

    def objects(self, verb: str, t: int, busy: frozenset[str]) -> list[str]:
        w = self.world
        out = []
        for o in w.scene:
            if o in busy:
                continue
            spec = CATALOGUE[w.types[o]]
            deps = w.dependents(o, t)
            standing = spec.stands_in is not None
            if verb == "stir":
                ok = standing
            elif verb == "carry_by":
                ok = bool(deps) and spec.support
            elif verb == "pour":
                ok = spec.pourable and not deps
            elif verb == "hold":
                ok = not standing
            else:  # move, lift
                ok = not standing and not deps
            if ok:
                out.append(o)
        return sorted(out)

    def check(self, plan: _Plan) -> bool:
        """The plan's truth says what its verb means: relations change exactly when it moves."""
        w = self.world
        before_boxes = w.boxes(plan.first - 1)
        override = {name: path[-1] for name, (_, path) in plan.paths.items() if name in w.scene}
        after_boxes = w.boxes(plan.last + 1, override)
        movers = [plan.obj, *plan.carried]
        before = relations(before_boxes, movers)
        after = relations(after_boxes, movers)
        changed = before != after
        return changed == (VERB_KIND[plan.verb] == "moved")

    def _still_path(self, obj: str, first: int, keys: Sequence[tuple[int, Sequence[float]]]):
        p = self.world.pos[obj][first - 1]
        return first, _path([(first + f, p + np.asarray(d)) for f, d in keys])

    def _hold(self, hand, obj, first, d, busy):
        rng = self.rng
        deps = self.world.dependents(obj, first - 1)
        lift = 0.0 if deps or rng.random() < 0.4 else rng.uniform(0.005, 0.025)
        cut = _splits(rng, d - 1, [1, 2, 4, 2, 1])
        wob = rng.uniform(-0.006, 0.006, 3) * (lift > 0)
        up = np.array([0, 0, lift])
        keys = [(0, (0, 0, 0)), (cut[0], (0, 0, 0)), (cut[1], up), (cut[2], up + wob),
                (cut[3], (0, 0, 0)), (cut[4], (0, 0, 0))]
        return {obj: self._still_path(obj, first, keys)}, obj, [], []

    def _lift(self, hand, obj, first, d, busy):
        rng = self.rng
        cut = _splits(rng, d - 1, [1, 2, 3, 3, 2, 1])
        up = np.array([0, 0, rng.uniform(0.06, 0.15)])
        swing = up + np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.04, 0.02), 0.02])
        keys = [(0, (0, 0, 0)), (cut[0], (0, 0, 0)), (cut[1], up), (cut[2], swing),
                (cut[3], up), (cut[4], (0, 0, 0)), (cut[5], (0, 0, 0))]
        return {obj: self._still_path(obj, first, keys)}, obj, [], []

    def _pour(self, hand, obj, first, d, busy):
        w, rng = self.world, self.rng
        t = first - 1
        targets = [o for o in w.scene if o != obj and o not in busy
                   and CATALOGUE[w.types[o]].container
                   and box_distance(w.box(o, t), w.box(obj, t)) < 0.5]
        if self.into is not None:  # into the container the other hand holds
            targets = [self.into]
        if not targets:
            return None
        target = targets[int(rng.integers(len(targets)))]
        p, q = w.pos[obj][t], w.pos[target][t]
        tb = w.box(target, t)
        so = w.size[obj]
        toward = np.sign(p[0] - q[0]) or 1.0
        over = np.array([q[0] + toward * (w.size[target][0] / 2),
                         q[1] + rng.uniform(-0.02, 0.02),
                         tb[5] + rng.uniform(0.03, 0.06) + so[2] / 2])
        tilt = over + np.array([-toward * rng.uniform(0.01, 0.025), 0, -0.01])
        lifted = np.array([p[0], p[1], over[2]])
        cut = _splits(rng, d - 1, [1, 2, 2, 5, 2, 2, 1])
        keys = [(0, (0, 0, 0)), (cut[0], (0, 0, 0)), (cut[1], lifted - p), (cut[2], over - p),
                (cut[3], tilt - p), (cut[4], lifted - p), (cut[5], (0, 0, 0)),
                (cut[6], (0, 0, 0))]
        return {obj: self._still_path(obj, first, keys)}, obj, [], [target]

    def _stir(self, hand, obj, first, d, busy):
        w, rng = self.world, self.rng
        hosts = [o for o in w.scene if obj in w.dependents(o, first - 1)]
        if any(h in busy for h in hosts):
            return None
        radius = rng.uniform(0.008, 0.015)
        period = rng.uniform(20, 40)
        k = np.arange(d)
        ramp = np.minimum(1.0, np.minimum(k, d - 1 - k) / 15.0)
        phase = 2 * np.pi * k / period
        disp = np.stack([radius * ramp * np.sin(phase), radius * ramp * (1 - np.cos(phase)),
                         0.004 * ramp * np.sin(phase / 2)], axis=1)
        return {obj: (first, w.pos[obj][first - 1] + disp)}, obj, [], hosts

    def _move(self, hand, obj, first, d, busy, carried: Sequence[str] = (), touched=None):
        w, rng = self.world, self.rng
        t = first - 1
        p = w.pos[obj][t]
        target = self.target(obj, t, first + d, busy, carried)
        if target is None:
            return None
        q, refs = target
        tops = [w.box(o, t)[5] for o in w.scene if o not in (obj, *carried)]
        height = max([0.0, *tops]) + 0.03 - (p[2] - w.size[obj][2] / 2)
        up = np.array([0, 0, min(max(0.05, height), 0.25)])
        cut = _splits(rng, d - 1, [1, 2, 4, 2, 1])
        keys = [(0, (0, 0, 0)), (cut[0], (0, 0, 0)), (cut[1], up), (cut[2], q - p + up),
                (cut[3], q - p), (cut[4], q - p)]
        paths = {obj: self._still_path(obj, first, keys)}
        for c in carried:
            paths[c] = self._still_path(c, first, keys)
        touched = touched or obj
        movers = [obj, *carried]
        return paths, touched, [m for m in movers if m != touched], refs

    def _carry_by(self, hand, obj, first, d, busy):
        deps = self.world.dependents(obj, first - 1)
        touched = obj if self.rng.random() < 0.4 else deps[int(self.rng.integers(len(deps)))]
        return self._move(hand, obj, first, d, busy, carried=deps, touched=touched)

    def target(self, obj: str, t: int, placed: int, busy: frozenset[str],
               carried: Sequence[str]) -> tuple[np.ndarray, list[str]] | None:
        """A free place that changes a relation of ``obj``: onto a support, beside another
        object (left, right, front or back of it), or away from everything."""
        w, rng = self.world, self.rng
        p = w.pos[obj][t]
        so = w.size[obj]
        others = [o for o in w.scene if o != obj and o not in carried and o not in busy]
        ignore = list(carried)
        for _ in range(60):
            mode = rng.choice(["onto", "beside", "beside", "away"])
            refs: list[str] = []
            if mode == "onto":
                supports = [o for o in others if CATALOGUE[w.types[o]].support
                            and not CATALOGUE[w.types[obj]].support
                            and all(w.size[o][k] > so[k] + 0.03 for k in (0, 1))]
                if not supports:
                    continue
                y = supports[int(rng.integers(len(supports)))]
                yb = w.box(y, t)
                q = np.array([rng.uniform(yb[0] + so[0] / 2 + 0.01, yb[1] - so[0] / 2 - 0.01),
                              rng.uniform(yb[2] + so[1] / 2 + 0.01, yb[3] - so[1] / 2 - 0.01),
                              yb[5] + so[2] / 2])
                ignore_here = ignore + [y]
                refs = [y]
            elif mode == "beside":
                if not others:
                    continue
                x = others[int(rng.integers(len(others)))]
                xb = w.box(x, t)
                sx = w.size[x]
                gap = rng.uniform(0.015, 0.045)
                side = rng.choice(["left", "right", "front", "back"])
                q = np.array([(xb[0] + xb[1]) / 2, (xb[2] + xb[3]) / 2, so[2] / 2])
                if side in ("left", "right"):
                    sign = -1 if side == "left" else 1
                    q[0] += sign * (sx[0] / 2 + so[0] / 2 + gap)
                    q[1] += rng.uniform(-0.4, 0.4) * abs(sx[1] - so[1]) / 2
                else:
                    sign = -1 if side == "front" else 1
                    q[1] += sign * (sx[1] / 2 + so[1] / 2 + gap)
                    q[0] += rng.uniform(-0.4, 0.4) * abs(sx[0] - so[0]) / 2
                ignore_here = ignore
                refs = [x]
            else:
                (x_lo, x_hi), (y_lo, y_hi) = TABLE
                q = np.array([rng.uniform(x_lo + so[0] / 2, x_hi - so[0] / 2),
                              rng.uniform(y_lo + so[1] / 2, y_hi - so[1] / 2), so[2] / 2])
                ignore_here = ignore
            if np.linalg.norm((q - p)[:2]) < 0.08:
                continue
            if not w.free(obj, q, placed, ignore_here, busy):
                continue
            ok = True
            for c in carried:  # what stands on the object keeps its place on it
                cq = w.pos[c][t] + (q - p)
                if not w.free(c, cq, placed, [obj, *carried], busy):
                    ok = False
            if ok:
                return q, refs
        return None


def _schedule(rng: np.random.Generator, world: _World) -> None:
    """Manipulations for both hands, in order of start time; hands run concurrently, each
    object is touched by one hand at a time, and a manipulation's neighbours stay put."""
    planner = _Planner(rng, world)
    free = {h: int(rng.integers(5, 60)) for h in HANDS}
    active = set(HANDS)
    group = 0
    verbs = ["move"] * 11 + ["carry_by"] * 6 + ["hold", "hold", "lift", "pour", "pour", "stir"]
    while True:
        active = {h for h in active if free[h] <= world.n - 140}
        if not active:
            break
        hand = min(sorted(active), key=lambda h: free[h])
        start = free[hand]
        other = next(h for h in HANDS if h != hand)
        plan = None
        if other in active and free[other] <= start + 40 and rng.random() < 0.35:
            pair = _pair(rng, planner, hand, other, start, max(start, free[other]), group)
            group += 1
            if pair is not None:
                for p in pair:
                    free[p.hand] = p.end + int(rng.integers(1, 40))
                continue
        for _ in range(12):
            verb = str(rng.choice(verbs))
            plan = planner.plan(hand, start, verb)
            if plan is not None:
                break
        if plan is None:
            free[hand] += 30
        else:
            world.commit(plan)
            free[hand] = plan.end + int(rng.integers(1, 60))


def _pair(rng, planner: _Planner, holder: str, worker: str, start_h: int, start_w: int,
          group: int) -> list[_Plan] | None:
    """One hand holds a container still while the other works in it: stirs the utensil standing
    in it, or pours into it. Both plans are committed together, or neither."""
    w = planner.world
    options = []
    for o in w.scene:
        spec = CATALOGUE[w.types[o]]
        if spec.stands_in is not None:
            options += [("stir", o, h) for h in w.scene if o in w.dependents(h, start_w)]
        if spec.pourable and not w.dependents(o, start_w):
            options += [("pour", o, h) for h in w.scene
                        if h != o and CATALOGUE[w.types[h]].container]
    if not options:
        return None
    verb, obj, host = options[int(rng.integers(len(options)))]
    hold = planner.plan(holder, start_h, "hold", group=group, obj=host)
    if hold is None:
        return None
    first = max(hold.first + int(rng.integers(10, 40)), start_w + 52)
    last = hold.last - int(rng.integers(10, 40))
    if last - first + 1 < 90:
        return None
    saved = {name: w.pos[name].copy() for name in hold.paths}
    w.commit(hold)
    planner.into = host if verb == "pour" else None
    work = planner.plan(worker, start_w, verb, group=group, obj=obj, window=(first, last))
    planner.into = None
    if work is None:
        w.plans.pop()
        w.locks.pop()
        w.pos.update(saved)
        return None
    w.commit(work)
    return [hold, work]


# --------------------------------------------------------------------------- measurement noise


def _smooth_curve(rng: np.random.Generator, n: int) -> np.ndarray:
    """A slow random curve over n frames with unit standard deviation."""
    t = np.arange(n) / n
    out = np.zeros(n)
    for _ in range(3):
        out += rng.normal() * np.sin(2 * np.pi * (rng.uniform(0.3, 1.5) * t + rng.uniform()))
    out -= out.mean()
    return out / (out.std() or 1.0)


def _jitter(rng: np.random.Generator, n: int, std: float) -> np.ndarray:
    """AR(1) noise with lag-one correlation :data:`JITTER_RHO` and the given spread."""
    e = rng.normal(0, std * math.sqrt(1 - JITTER_RHO ** 2), n)
    out = np.empty(n)
    out[0] = rng.normal(0, std)
    for i in range(1, n):
        out[i] = JITTER_RHO * out[i - 1] + e[i]
    return out


def noise_levels() -> tuple[np.ndarray, np.ndarray]:
    """(jitter std, drift std) per axis in metres, from the measured figures: a Gaussian
    frame-to-frame change of spread s·√(2(1−ρ)) has its 95th percentile at 1.96 times that."""
    step = np.asarray(STEP_P95) / 100
    total = np.asarray(CENTRE_STD) / 100
    jitter = step / (1.96 * math.sqrt(2 * (1 - JITTER_RHO)))
    drift = np.sqrt(np.maximum(total ** 2 - jitter ** 2, 0))
    return jitter, drift


def _measure(rng: np.random.Generator, world: _World, names: Sequence[str],
             scale: float = 1.0) -> tuple:
    n = world.n
    jitter, drift = noise_levels()
    jitter, drift = jitter * scale, drift * scale
    true = np.stack([world.pos[o] for o in names], axis=1)  # (n, K, 3)
    sizes = np.stack([world.size[o] for o in names])  # (K, 3)
    centre = true.copy()
    size = np.tile(sizes, (n, 1, 1))
    slides = []
    for j, name in enumerate(names):
        for k in range(3):
            centre[:, j, k] += _jitter(rng, n, jitter[k]) + drift[k] * _smooth_curve(rng, n)
            size[:, j, k] *= 1 + 0.03 * scale * _smooth_curve(rng, n)
            size[:, j, k] += _jitter(rng, n, 0.0015 * scale)
        if world.types[name] != "hand" and rng.random() < 0.12:
            amount = rng.uniform(0.02, MAX_DRIFT) * scale
            direction = np.array([rng.normal(0, 0.4), 1.0, 0.0])
            direction /= np.linalg.norm(direction)
            a, b = sorted(rng.integers(0, n, 2))
            b = max(b, a + n // 4)
            ramp = np.clip((np.arange(n) - a) / max(1, b - a), 0, 1)
            ramp = ramp ** 2 * (3 - 2 * ramp)
            centre[:, j] += amount * ramp[:, None] * direction
            slides.append({"object": name, "metres": round(float(amount), 4)})
    size = np.maximum(size, 0.005)
    glitches = _glitches(rng, world, names, true, sizes)
    for g in glitches:
        j = names.index(g["object"])
        a, b = g["first"] - 1, g["last"]
        centre[a:b, j, 1] -= g["metres"]
    boxes = np.empty((n, len(names), 6))
    boxes[:, :, 0::2] = centre - size / 2
    boxes[:, :, 1::2] = centre + size / 2
    dropped = []
    for _ in range(int(rng.integers(3, 9))):
        j = int(rng.integers(len(names)))
        length = int(min(20, 1 + rng.geometric(0.2)))
        a = int(rng.integers(0, n - length))
        rows = boxes[a:a + length].copy()
        rows[:, j] = np.nan
        if np.isnan(rows[:, :, 0]).all(axis=1).any():
            continue  # a frame keeps at least one row (a frame table has no empty frames)
        boxes[a:a + length, j] = np.nan
        dropped.append({"object": names[j], "first": a + 1, "last": a + length})
    truth = np.empty_like(boxes)
    truth[:, :, 0::2] = true - sizes / 2
    truth[:, :, 1::2] = true + sizes / 2
    return boxes, truth, {"glitches": glitches, "dropped": dropped, "slides": slides}


def _glitches(rng, world: _World, names: Sequence[str], true: np.ndarray,
              sizes: np.ndarray) -> list[dict]:
    """Depth of an object jumps towards the camera for about ten frames while a hand passes in
    front of it (the hand's pixels enter the object's depth)."""
    runs = []
    hands = [names.index(h) for h in HANDS]
    for j, name in enumerate(names):
        if world.types[name] == "hand":
            continue
        for h in hands:
            hx = np.abs(true[:, h, 0] - true[:, j, 0]) < (sizes[h, 0] + sizes[j, 0]) / 2
            front = true[:, h, 1] + sizes[h, 1] / 2 < true[:, j, 1] - sizes[j, 1] / 2
            low = true[:, h, 2] - sizes[h, 2] / 2 < true[:, j, 2] + sizes[j, 2] / 2 + 0.10
            mask = hx & front & low
            starts = np.flatnonzero(mask & ~np.r_[False, mask[:-1]])
            for s in starts:
                e = s
                while e + 1 < len(mask) and mask[e + 1]:
                    e += 1
                if e - s >= 3:
                    depth = float(true[s, j, 1] - true[s, h, 1])
                    runs.append((name, int(s), int(e), depth))
    out = []
    rng.shuffle(runs)
    for name, s, e, depth in runs[:int(rng.integers(2, 5))]:
        length = min(e - s + 1, int(rng.integers(8, 13)))
        jump = max(0.03, depth * float(rng.uniform(0.4, 0.9)))
        out.append({"object": name, "first": s + 1, "last": s + length,
                    "metres": round(jump, 4)})
    scene = [o for o in names if world.types[o] != "hand"]
    while len(out) < 2:
        length = int(rng.integers(8, 13))
        s = int(rng.integers(0, world.n - length))
        out.append({"object": scene[int(rng.integers(len(scene)))], "first": s + 1,
                    "last": s + length, "metres": round(float(rng.uniform(0.03, 0.08)), 4)})
    return sorted(out, key=lambda g: (g["first"], g["object"]))


# --------------------------------------------------------------------------- public surface


def generate_take(seed: int, name: str | None = None,
                  variation: Variation = Variation()) -> Take:
    """One take from a seed (the same seed gives the same take, byte for byte)."""
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise GstlError(f"a take's seed must be a non-negative integer, found {seed!r}")
    variation.check()
    rng = np.random.default_rng(seed)
    n = int(rng.integers(FRAMES[0], FRAMES[1] + 1))
    least = variation.objects[0]
    for _ in range(50):  # a crowded draw may leave objects off the table: draw again
        world = _World(rng, n)
        _layout(rng, world, variation)
        if len(world.scene) >= least:
            break
    else:
        raise GstlError(f"seed {seed}: no layout with {least} objects fits on the table")
    _schedule(rng, world)
    names = sorted(world.types)
    measured, truth, noise = _measure(rng, world, names, variation.noise)
    types = tuple(world.types[o] for o in names)
    truth_table = FrameTable(1, tuple(names), types, np.round(truth, 6))
    measured_table = FrameTable(1, tuple(names), types, np.round(measured, 4))
    manipulations = []
    scene = [k for k, o in enumerate(names) if world.types[o] != "hand"]

    def boxes_at(t: int) -> dict[str, np.ndarray]:  # the truth as written, rounded
        return {names[k]: truth_table.boxes[t, k] for k in scene}

    for i, plan in enumerate(sorted(world.plans, key=lambda p: (p.first, p.hand)), start=1):
        movers = [plan.obj, *plan.carried]
        before = relations(boxes_at(plan.first - 1), movers)
        after = relations(boxes_at(plan.last + 1), movers)
        frames = (plan.first - 1, plan.last + 1)
        margin = min(_eps_margin(boxes_at(t), movers) for t in frames)
        tol_margin = tuple(round(min(v), 4) for v in zip(
            *(tol_margins(boxes_at(t), movers) for t in frames), strict=True))
        manipulations.append(Manipulation(
            f"m{i}", plan.hand, plan.obj, plan.carried, plan.first + 1, plan.last + 1,
            VERB_KIND[plan.verb], plan.verb, tuple(sorted(before)), tuple(sorted(after)),
            round(margin, 4), tol_margin))
    return Take(name or f"take_{seed}", seed, measured_table, truth_table, tuple(manipulations),
                noise, variation)


def _eps_margin(boxes: Mapping[str, Sequence[float]], movers: Iterable[str],
                eps: float = DEFAULT_EPS) -> float:
    """The smallest |gap − ε| between a mover and another scene object (1.0 when none)."""
    movers = set(movers)
    out = 1.0
    for x in sorted(movers & set(boxes)):
        for y in sorted(boxes):
            if y not in movers:
                out = min(out, abs(box_distance(boxes[x], boxes[y]) - eps))
    return out


def tol_margins(boxes: Mapping[str, Sequence[float]], movers: Iterable[str],
                eps: float = DEFAULT_EPS, tol: float = DEFAULT_TOL) -> list[float]:
    """Per axis, the smallest shift of one box of a pair closer than ε (a mover and another
    object) along it at which an endpoint comparison crosses δ and :func:`relations` about
    the movers reads otherwise (1.0 when none is that near).

    A shift of the other box by s moves each of its endpoints b against an endpoint a of the
    mover on that axis; a comparison flips where ``a − b − s = ±δ``; each such s is tried just
    below and just above, and counts when the relations differ (a comparison that decides no
    direction, as between the starts of two overlapping boxes, does not count)."""
    movers = set(movers)
    shifts: list[list[tuple[float, float, str]]] = [[], [], []]
    for x in sorted(movers & set(boxes)):
        for y in sorted(boxes):
            if y == x or (y in movers and y < x):
                continue
            if box_distance(boxes[x], boxes[y]) >= eps:
                continue
            for k in range(3):
                for a in boxes[x][2 * k:2 * k + 2]:
                    for b in boxes[y][2 * k:2 * k + 2]:
                        for sign in (-1, 1):
                            s = float(a - b + sign * tol)
                            shifts[k].append((abs(s), s, y))
    moved = {n: np.asarray(v, dtype=float) for n, v in boxes.items()}
    out = [1.0, 1.0, 1.0]
    for k in range(3):
        for size, shift, y in sorted(shifts[k]):
            if size >= 1.0:
                break
            seen = []
            for s in (shift - 1e-7, shift + 1e-7):
                trial = dict(moved)
                trial[y] = moved[y].copy()
                trial[y][2 * k:2 * k + 2] += s
                seen.append(relations(trial, movers, eps, tol))
            if seen[0] != seen[1]:
                out[k] = size
                break
    return out


def write_take(take: Take, folder: str | Path) -> tuple[Path, Path]:
    """``<take>.csv`` (the measured frame table) and ``<take>.truth.json`` side by side, and the
    corpus ontology; each file is written whole or not at all."""
    folder = Path(folder)
    csv_path = folder / f"{take.name}.csv"
    truth_path = folder / f"{take.name}.truth.json"
    write_frame_table(take.measured, csv_path)
    with atomic_output(truth_path) as handle:
        handle.write(_truth_text(take.truth_dict()))
    with atomic_output(folder / "ontology.txt") as handle:
        handle.write(ONTOLOGY_TEXT)
    return csv_path, truth_path


def _truth_text(data: Mapping) -> str:
    """JSON with one line per key, per manipulation and per noise event: readable, diffable."""
    lines = []
    for key, value in data.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):
            items = ",\n".join(f"  {json.dumps(v)}" for v in value)
            lines.append(f" {json.dumps(key)}: [\n{items}\n ]")
        elif isinstance(value, dict) and value and all(isinstance(v, list)
                                                       for v in value.values()):
            inner = []
            for k, events in value.items():
                rows = ",\n".join(f"   {json.dumps(e)}" for e in events)
                inner.append(f"  {json.dumps(k)}: [\n{rows}\n  ]" if events
                             else f"  {json.dumps(k)}: []")
            lines.append(f" {json.dumps(key)}: {{\n" + ",\n".join(inner) + "\n }")
        else:
            lines.append(f" {json.dumps(key)}: {json.dumps(value)}")
    return "{\n" + ",\n".join(lines) + "\n}\n"


def take_seeds(takes: int, seed: int) -> list[int]:
    """The seeds of a corpus: ``seed``, ``seed + 1``, … (one take each)."""
    return [seed + i for i in range(takes)]


def read_truth(path: str | Path) -> dict:
    """A ``<take>.truth.json`` file, checked for the fields the benchmark reads."""
    try:
        data = json.loads(Path(path).read_text())
    except OSError as error:
        raise GstlError(f"cannot read ground truth ({error.strerror})", file=path) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise GstlError(f"not JSON ({error})", file=path) from None
    if not isinstance(data, dict) or not isinstance(data.get("manipulations"), list):
        raise GstlError("expected an object with a 'manipulations' list", file=path)
    for i, m in enumerate(data["manipulations"]):
        missing = [k for k in ("id", "agent", "object", "first", "last", "kind", "changes")
                   if k not in m]
        if missing or m["kind"] not in KINDS:
            raise GstlError(f"manipulation {i}: expected id, agent, object, first, last, "
                            f"kind in {KINDS} and changes", file=path)
    return data
