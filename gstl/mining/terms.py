"""Per-frame spatial terms of the mining templates (Section 5, eq. "spatial terms templates").

For every frame of a :class:`~gstl.frames.FrameTable` this computes, as Boolean signals over the
whole time axis at once (no per-frame Python objects):

- ``pair``:     C²∃(ν1 ∧ N∃^dir ν2) for every ordered pair of scene objects closer than ε, one per
  direction of :data:`~gstl.space.directions.DIRECTIONS` that their 3D relation admits (both
  orders appear: ``fork_left_cup`` and ``cup_right_fork``);
- ``empty``:    C²∃(ν ∧ N∃^dir empty) when an object of type ν stands in ``dir`` to no neighbour
  (the paper's s4 = ``fork_left_empty``: the fork is left of nothing within ε);
- ``hand``:     C²∃(hand ∧ N∃^⟨*,*,*⟩ ν) when an agent instance handles an object of type ν:
  touches it at the contact distance or carries it through an object it touches
  (:mod:`~gstl.mining.hands`; the per-instance signals are kept in ``TermSignals.hands``);
- ``parthood``: C²∃(P∃ cat) when an object of category ``cat`` is seen (the paper's r4);
- ``general``:  the P∃ forms of the templates, ``C_E^2 (fork & N_E^left P_E tool)``,
  ``C_E^2 (P_E tool & N_E^left P_E tool)``, ``C_E^2 (hand & N_E^<*,*,*> P_E tool)``, … (r5, r6).

Types are the atoms (``cup``, not ``cup_1``): a term holds when *some* object of the type
satisfies it, as C∃ says. Agents are not scene neighbours: their relations are described only by
hand terms, so a hand next to the fork does not make ``fork_left_empty`` false. Parthood and
general terms are reported (Always formulas, timeline) but kept out of action mining, where they
would only repeat the specific terms at a coarser level.

**Still stretches.** Between two moves of an object its box is the median of that still
stretch, and a relation between two still objects is read from those boxes with ε and δ as
they are (:mod:`~gstl.mining.stillness`): it changes only where one of them moves. ``still``
= False reads every frame's own boxes. A still box standing on a still support (footprints
shared, its bottom within ``rest`` of the support's top) is set down on it: rigid objects do not
sink into each other, and the measured bottom of a tall box moves with its measured height
(on 7 held-out sets of 156 relation-changing manipulations the idealised still-window reader
gets 132 right as the boxes are, 135 set down, with a band from 1 to 3 cm alike).

**Hysteresis** (frames where an object moves, or every frame without still stretches).
Perception jitters, so a relation starts when it holds with ε and δ and ends
only when the objects are farther apart than ε + ``margin`` or the relation fails even with the
wider tolerance δ + ``tol_margin``. Defaults, from the noise of real RGB-D recordings (frame to
frame 95th percentile of a static box centre 0.5/1.7/0.6 cm in x/y/z; a gap or an endpoint
difference between two boxes moves by up to ≈ 1.7 cm): ``margin`` = 2 cm (above that 1.7 cm),
``tol_margin`` = 1 cm (an endpoint comparison at δ = 1 cm then has 2 cm of slack before it
flips). With both margins 0 the terms are the plain per-frame ones.

**Dropouts.** A pair relation can vanish for a few frames while nothing moved: a box lost by
the detector, a depth glitch while a hand passes in front, jitter beyond even the wider
tolerance (a cup on a 2 cm plate: the plate's measured top and the cup's bottom differ by a
centimetre and more while z jitters by 0.5 cm per box). Relations change only through a
manipulation, and manipulations last at least 50 frames (1.7 s at 30 fps, measured on 20 real
takes); so a relation off for fewer frames than that between two frames where it holds never
ended: ``bridge`` (frames; the mining settings give :data:`DEFAULT_BRIDGE` seconds) holds it
through when the gap holds a frame where either box is unseen, and the ``empty`` terms are read
from the bridged relations (an object unseen for fewer frames is still there). A lift and put back
within the gap changed no relation either. ``bridge`` = 0 switches this off.

Relations use the shared Allen table (:func:`gstl.space.allen.relation`, through a sign table
built from it) and the shared direction table; nothing here restates either.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.logic.ast import (
    And,
    Atom,
    Child,
    Empty,
    Formula,
    Neighbor,
    Neighbourhood,
    Parent,
    Quant,
)
from gstl.mining.hands import HandSignals, Motion, box_distance2, hand_signals, hysteresis
from gstl.mining.stillness import joint_stretches, rest_on_supports, still_boxes, still_frames
from gstl.ontology import Ontology
from gstl.space.allen import Allen, relation
from gstl.space.directions import DIRECTIONS
from gstl.space.graph import DEFAULT_EPS as GRAPH_EPS
from gstl.space.graph import DEFAULT_TOL as GRAPH_TOL

E = Quant.EXISTS
ANY = "any"
#: Default agent types (besides every child of ``body_part`` in the ontology).
DEFAULT_AGENTS = ("hand",)
#: ε and δ: the one default of the package (gstl.space.graph), read by every command.
DEFAULT_EPS = GRAPH_EPS
DEFAULT_TOL = GRAPH_TOL
#: Hysteresis margins of ε and δ (metres; derivation in the module docstring).
DEFAULT_MARGIN = 0.02
DEFAULT_TOL_MARGIN = 0.01
#: Band within which a still box standing on another is set down on it (metres; scaled by the
#: take's noise): three times the std of a z endpoint difference between two boxes at the
#: measured z centre std, 3 × √2 × 0.5 cm (:func:`~gstl.mining.stillness.rest_on_supports`).
DEFAULT_REST = 0.02
#: Longest relation dropout held through (seconds): shorter than the shortest manipulation,
#: 50 frames at 30 fps (the module docstring).
DEFAULT_BRIDGE = 49 / 30

KINDS = ("pair", "empty", "hand", "parthood", "general")
#: Kinds that describe the scene state the actions change.
STATE_KINDS = frozenset({"pair", "empty"})


# --------------------------------------------------------------------------- term shapes


@dataclass(frozen=True)
class Shape:
    """What a mined term says: ``subject`` is ``direction`` of ``obj``.

    ``subject``/``obj`` are type names, or category names when the matching ``*_general`` flag
    says they stand under P∃. ``obj`` is None for ``empty`` and for parthood terms;
    ``direction`` is a direction name, ``any`` for hand terms, None for parthood.
    """

    subject: str
    direction: str | None
    obj: str | None
    depth: int = 2
    subject_general: bool = False
    obj_general: bool = False

    @property
    def is_parthood(self) -> bool:
        return self.direction is None

    @property
    def is_empty(self) -> bool:
        return self.direction is not None and self.obj is None

    @property
    def is_general(self) -> bool:
        return self.subject_general or self.obj_general

    @property
    def objects(self) -> frozenset[str]:
        """The object types the term is about (``empty`` is none)."""
        return frozenset(n for n in (self.subject, self.obj) if n is not None)


def _node(name: str, general: bool) -> Formula:
    return Parent(E, Atom(name)) if general else Atom(name)


def shape_formula(shape: Shape) -> Formula:
    """The GSTL term of a shape, C^depth∃( … )."""
    if shape.is_parthood:
        body: Formula = Parent(E, Atom(shape.subject))
    else:
        target = Empty() if shape.obj is None else _node(shape.obj, shape.obj_general)
        body = And(_node(shape.subject, shape.subject_general),
                   Neighbor(E, Neighbourhood(name=shape.direction), target))
    for _ in range(shape.depth):
        body = Child(E, body)
    return body


def _read_node(f: Formula) -> tuple[str, bool] | None:
    if isinstance(f, Atom):
        return f.name, False
    if isinstance(f, Parent) and f.scope == E and isinstance(f.arg, Atom):
        return f.arg.name, True
    return None


def describe(term: Formula) -> Shape | None:
    """The shape of a term in one of the mined forms, or None for any other term."""
    depth = 0
    while isinstance(term, Child) and term.scope == E:
        term, depth = term.arg, depth + 1
    if depth == 0:
        return None
    if isinstance(term, Parent):
        node = _read_node(term)
        return None if node is None or not node[1] else Shape(node[0], None, None, depth, True)
    if not (isinstance(term, And) and isinstance(term.right, Neighbor)):
        return None
    subject = _read_node(term.left)
    nb = term.right
    if subject is None or nb.scope != E or nb.direction.name is None:
        return None
    if isinstance(nb.arg, Empty):
        return Shape(subject[0], nb.direction.name, None, depth, subject[1])
    obj = _read_node(nb.arg)
    if obj is None:
        return None
    return Shape(subject[0], nb.direction.name, obj[0], depth, subject[1], obj[1])


def shape_name(shape: Shape) -> str:
    """A readable, stable name derived from the content (``cup_back_plate``, ``hand_cup``)."""

    def node(name: str, general: bool) -> str:
        return f"any_{name}" if general else name

    if shape.is_parthood:
        return f"some_{shape.subject}"
    subject = node(shape.subject, shape.subject_general)
    if shape.obj is None:
        return f"{subject}_{shape.direction}_empty"
    obj = node(shape.obj, shape.obj_general)
    if shape.direction == ANY:
        return f"{subject}_{obj}"
    return f"{subject}_{shape.direction}_{obj}"


def term_name(term: Formula) -> str:
    """The name of any term: from its shape, else from a digest of its text."""
    shape = describe(term)
    if shape is not None:
        return shape_name(shape)
    import hashlib

    return "term_" + hashlib.sha1(str(term).encode()).hexdigest()[:10]


@dataclass(frozen=True)
class MinedTerm:
    name: str
    formula: Formula
    kind: str
    shape: Shape

    @property
    def text(self) -> str:
        return str(self.formula)


def make_term(shape: Shape, kind: str) -> MinedTerm:
    return MinedTerm(shape_name(shape), shape_formula(shape), kind, shape)


def term_kind(shape: Shape, agents: Iterable[str]) -> str:
    agents = frozenset(agents)
    if shape.is_parthood:
        return "parthood"
    if shape.is_general:
        return "general"
    if shape.direction == ANY and shape.subject in agents:
        return "hand"
    return "empty" if shape.obj is None else "pair"


# --------------------------------------------------------------------------- the Allen sign table


@cache
def _relation_by_signs() -> np.ndarray:
    """``table[27(ss+1) + 9(se+1) + 3(es+1) + (ee+1)]`` = index in ``list(Allen)`` of
    :func:`relation` for the four endpoint comparisons (start/end of x against start/end of y).

    :func:`relation` depends on the inputs only through these comparisons, so the table is filled
    by calling it on a grid of intervals that realises every reachable sign pattern; a pattern
    left at -1 is computed on the spot by :func:`relation` (never seen in practice).
    """
    order = list(Allen)
    table = np.full(81, -1, dtype=np.int8)
    grid = np.arange(0, 6.01, 0.25)
    xs, xe, ys, ye = np.meshgrid(grid, grid, grid, grid, indexing="ij")
    ok = (xs <= xe) & (ys <= ye)
    xs, xe, ys, ye = xs[ok], xe[ok], ys[ok], ye[ok]
    for tol in (0.0, 1.0):
        idx = _sign_index(xs, xe, ys, ye, tol)
        codes, first = np.unique(idx, return_index=True)
        for code, i in zip(codes, first, strict=True):
            if table[code] < 0:
                rel = relation((xs[i], xe[i]), (ys[i], ye[i]), tol)
                table[code] = order.index(rel)
    return table


def _signs(a: np.ndarray, b: np.ndarray, tol: float) -> np.ndarray:
    d = a - b
    return (d > tol).astype(np.int8) - (d < -tol).astype(np.int8)


def _sign_index(xs, xe, ys, ye, tol: float) -> np.ndarray:
    return (27 * (_signs(xs, ys, tol) + 1) + 9 * (_signs(xs, ye, tol) + 1)
            + 3 * (_signs(xe, ys, tol) + 1) + (_signs(xe, ye, tol) + 1)).astype(np.int16)


def _pair_indices(xs, xe, ys, ye, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Sign-pattern indices of x against y and of y against x (from the same comparisons:
    relation() with a tolerance is not always the converse of the swapped call)."""
    ss, se = _signs(xs, ys, tol), _signs(xs, ye, tol)
    es, ee = _signs(xe, ys, tol), _signs(xe, ye, tol)
    fwd = 27 * (ss + 1) + 9 * (se + 1) + 3 * (es + 1) + (ee + 1)
    rev = 27 * (1 - ss) + 9 * (1 - es) + 3 * (1 - se) + (1 - ee)
    return fwd.astype(np.int16), rev.astype(np.int16)


def allen_codes(xs, xe, ys, ye, tol: float) -> np.ndarray:
    """Vectorised :func:`relation`: index into ``list(Allen)`` per element (NaN → arbitrary)."""
    xs, xe, ys, ye = (np.asarray(v, dtype=float) for v in (xs, xe, ys, ye))
    idx = _sign_index(xs, xe, ys, ye, tol)
    codes = _relation_by_signs()[idx]
    missing = codes < 0
    if missing.any():  # a sign pattern the grid did not reach: ask relation() directly
        order = list(Allen)
        for pos in zip(*np.nonzero(missing), strict=True):
            codes[pos] = order.index(relation((xs[pos], xe[pos]), (ys[pos], ye[pos]), tol))
    return codes


@cache
def _admits_by_sign() -> dict[str, np.ndarray]:
    """direction → bool[3, 81]: the axis relation of that sign pattern is admitted."""
    order = list(Allen)
    rel = _relation_by_signs()
    out: dict[str, np.ndarray] = {}
    for name, axes in DIRECTIONS.items():
        table = np.zeros((3, 81), dtype=bool)
        for k, allowed in enumerate(axes):
            lut = np.array([r in allowed for r in order])
            table[k] = np.where(rel >= 0, lut[np.maximum(rel, 0)], False)
        out[name] = table
    return out


@cache
def _axis_codes() -> tuple[np.ndarray, np.ndarray, int]:
    """Fewer lookups: per axis, sign patterns with the same admission by every direction share a
    small code; ``codes[k][pattern]`` and ``admit[d][c0 * m * m + c1 * m + c2]``."""
    admits = _admits_by_sign()
    names = list(DIRECTIONS)
    codes = np.zeros((3, 81), dtype=np.int16)
    m = 1
    for k in range(3):
        signature = [tuple(bool(admits[n][k][i]) for n in names) for i in range(81)]
        distinct = sorted(set(signature))
        codes[k] = [distinct.index(sig) for sig in signature]
        m = max(m, len(distinct))
    admit = np.zeros((len(names), m ** 3), dtype=bool)
    for i0 in range(81):
        for i1 in range(81):
            c01 = codes[0][i0] * m * m + codes[1][i1] * m
            for d, n in enumerate(names):
                if admits[n][0][i0] and admits[n][1][i1]:
                    admit[d, c01 + codes[2]] |= admits[n][2]
    return codes, admit, m


# --------------------------------------------------------------------------- the signals


@dataclass
class TermSignals:
    """Boolean signals ``signals[t, j]``: term ``terms[j]`` holds at frame ``first_frame + t``."""

    first_frame: int
    terms: list[MinedTerm]
    signals: np.ndarray
    source: str | None = None
    index: dict[str, int] = field(default_factory=dict)
    #: per agent instance and object instance: contact/carrying and motion (hand terms)
    hands: HandSignals | None = None
    #: per term: (starts, ends) of its runs, when known (the noise filter computes them)
    runs: list[tuple[np.ndarray, np.ndarray]] | None = None

    def __post_init__(self) -> None:
        self.index = {t.name: j for j, t in enumerate(self.terms)}

    @property
    def n_frames(self) -> int:
        return int(self.signals.shape[0])

    @property
    def last_frame(self) -> int:
        return self.first_frame + self.n_frames - 1

    def at(self, frame: int, kinds: Iterable[str] | None = None) -> frozenset[str]:
        """Names of the terms that hold at ``frame`` (optionally only some kinds)."""
        t = frame - self.first_frame
        if not 0 <= t < self.n_frames:
            raise GstlError(f"frame {frame} is outside {self.first_frame}..{self.last_frame}",
                            file=self.source, frame=frame)
        wanted = None if kinds is None else frozenset(kinds)
        row = self.signals[t]
        return frozenset(term.name for j, term in enumerate(self.terms)
                         if row[j] and (wanted is None or term.kind in wanted))

    def with_signals(self, signals: np.ndarray) -> TermSignals:
        return TermSignals(self.first_frame, self.terms, signals, self.source,
                           hands=self.hands)


def agent_types(ontology: Ontology, extra: Iterable[str] = DEFAULT_AGENTS) -> frozenset[str]:
    """The agents: the given types plus every object type under ``body_part``."""
    agents = set(extra)
    if "body_part" in ontology.names:
        agents |= {n for n in ontology.names
                   if n != "body_part" and ontology.is_a(n, "body_part")
                   and not ontology.children(n)}
    return frozenset(agents)


def check_types(table: FrameTable, ontology: Ontology) -> int:
    """Every object type must be a leaf of the ontology, all on one layer; returns that depth."""
    depths: dict[str, int] = {}
    for typ in sorted(set(table.types)):
        if typ not in ontology.names:
            leaves = sorted(n for n in ontology.names if not ontology.children(n))
            raise GstlError(f"unknown object type {typ!r} (not in the ontology; known types: "
                            f"{', '.join(leaves)})",
                            file=table.source, line=_first_line_of_type(table.source, typ))
        if ontology.children(typ):
            raise GstlError(f"type {typ!r} is a category of the ontology, not an object type",
                            file=table.source, line=_first_line_of_type(table.source, typ))
        depths[typ] = ontology.depth(typ)
    if len(set(depths.values())) > 1:
        listing = ", ".join(f"{t} (depth {d})" for t, d in sorted(depths.items()))
        raise GstlError(f"object types must lie on one layer of the ontology: {listing}",
                        file=table.source)
    depth = next(iter(depths.values()))
    if depth < 1:
        raise GstlError("an object type cannot be the ontology's root", file=table.source)
    return depth


def _first_line_of_type(source: str | None, typ: str) -> int | None:
    if source is None:
        return None
    import csv

    try:
        with open(source, newline="") as handle:
            reader = csv.reader(handle)
            header = [h.strip() for h in next(reader)]
            col = header.index("type")
            for row in reader:
                if len(row) > col and row[col].strip() == typ:
                    return reader.line_num
    except (OSError, StopIteration, ValueError, csv.Error):
        return None
    return None


def spatial_terms(table: FrameTable, ontology: Ontology, *, eps: float = DEFAULT_EPS,
                  tol: float = DEFAULT_TOL, agents: Iterable[str] | None = None,
                  general: bool = True, chunk: int = 16384, margin: float = DEFAULT_MARGIN,
                  tol_margin: float = DEFAULT_TOL_MARGIN, motion: Motion | None = None,
                  hands: HandSignals | None = None, bridge: int = 0,
                  still: bool = True, rest: float = DEFAULT_REST) -> TermSignals:
    """All template terms of every frame as Boolean signals (vectorised over frames).

    ``hands``: the contact signals of the table (computed with ``motion`` when not given);
    ``bridge``: a pair relation off for at most this many frames between two frames where it
    holds is held through them (dropouts; the module docstring), before the ``empty`` terms
    are read from the pair relations; ``still``: a still object's box is its still stretch's
    median, and a relation between two still objects is read from those boxes with ε and δ,
    no hysteresis (:mod:`~gstl.mining.stillness`); ``rest``: with still stretches, a still box
    whose bottom lies within this of a still support's top is set down on it (0: off)."""
    if not 0 < eps < math.inf:
        raise GstlError(f"the neighbour distance eps must be positive and finite, found {eps}")
    if not 0 <= tol < math.inf:
        raise GstlError(f"the tolerance tol must not be negative and be finite, found {tol}")
    if not (margin >= 0 and tol_margin >= 0):
        raise GstlError(f"the margins must not be negative, found {margin} and {tol_margin}")
    if bridge < 0:
        raise GstlError(f"the dropout bridge must not be negative, found {bridge}")
    depth = check_types(table, ontology)
    agent_set = agent_types(ontology) if agents is None else frozenset(agents)
    types = table.types
    scene = [k for k, t in enumerate(types) if t not in agent_set]
    hand_idx = [k for k, t in enumerate(types) if t in agent_set]
    if hands is None:
        hands = hand_signals(table, agent_set, motion or Motion())
    calm = None
    source = table.boxes
    if still:
        motion = motion or Motion()
        guard = max(1, int(round(motion.window * motion.fps)))
        calm = still_frames(hands.moving, guard)
        source = still_boxes(table.boxes, calm, scene)  # agents are no scene neighbours
        source = rest_on_supports(source, calm, scene, tol, rest, inplace=True)
    cat = {t: ontology.parent.get(t, t) for t in set(types)}
    dirs = list(DIRECTIONS)

    columns: dict[Shape, int] = {}
    sources: list[list[tuple[str, tuple]]] = []  # per column: how to compute it

    def column(shape: Shape) -> int:
        if shape not in columns:
            columns[shape] = len(columns)
            sources.append([])
        return columns[shape]

    def node(name: str, general_: bool) -> str:
        return cat[name] if general_ else name

    pairs = list(itertools.combinations(scene, 2))
    joint = {}
    if calm is not None and hands.velocity is not None:
        joint = joint_stretches(table.boxes, hands.moving, hands.velocity, pairs, motion.speed,
                                guard, int(round(motion.min_motion * motion.fps)))
    pair_cols: list[tuple[int, int, int]] = []  # (pair index, direction index, column), i→j
    pair_cols_rev: list[tuple[int, int, int]] = []  # the same for j→i
    for p, (i, j) in enumerate(pairs):
        for d, name in enumerate(dirs):
            for sg, og in ((False, False), (False, True), (True, True)) if general else (
                    (False, False),):
                s_ij = Shape(node(types[i], sg), name, node(types[j], og), depth, sg, og)
                pair_cols.append((p, d, column(s_ij)))
                s_ji = Shape(node(types[j], sg), name, node(types[i], og), depth, sg, og)
                pair_cols_rev.append((p, d, column(s_ji)))
    empty_cols: list[tuple[int, int, int]] = []  # (scene position, direction, column)
    for pos, k in enumerate(scene):
        for d, name in enumerate(dirs):
            empty_cols.append((pos, d, column(Shape(types[k], name, None, depth))))
            if general:
                empty_cols.append((pos, d, column(Shape(cat[types[k]], name, None, depth, True))))
    hand_pairs = [(h, k) for h in hand_idx for k in scene]
    hand_cols: list[tuple[int, int]] = []
    for q, (h, k) in enumerate(hand_pairs):
        hand_cols.append((q, column(Shape(types[h], ANY, types[k], depth))))
        if general:
            hand_cols.append((q, column(Shape(types[h], ANY, cat[types[k]], depth, False, True))))
            hand_cols.append((q, column(Shape(cat[types[h]], ANY, cat[types[k]], depth,
                                              True, True))))
    part_cols = [(k, column(Shape(cat[types[k]], None, None, depth, True)))
                 for k in range(len(types))]

    n = table.n_frames
    out = np.zeros((len(columns), n), dtype=bool)  # one contiguous row per term
    I = np.array([i for i, _ in pairs], dtype=int)
    J = np.array([j for _, j in pairs], dtype=int)
    scene_arr = np.array(scene, dtype=int)
    pos = {k: q for q, k in enumerate(scene)}
    if list(hands.pairs) != hand_pairs:
        raise ValueError("the hand signals belong to another table or agent set")
    eps2, far2 = eps * eps, (eps + margin) ** 2
    state: np.ndarray | None = None  # hysteresis state of the pair relations between chunks
    # dropouts can be bridged only for pairs with an unseen frame: their relations are kept
    # whole, ok[(i→j, j→i), direction, frame], and bridged after the last chunk
    unseen = np.isnan(table.boxes[:, :, 0])
    bridged = ({p for p, (i, j) in enumerate(pairs) if unseen[:, i].any() or unseen[:, j].any()}
               if bridge > 0 else set())
    relation_of: dict[int, np.ndarray] = {}
    has_nb = np.zeros((len(scene), len(dirs), n), dtype=bool)
    for start in range(0, n, chunk):
        boxes = np.ascontiguousarray(source[start:start + chunk].transpose(2, 1, 0))
        steps = boxes.shape[2]  # boxes[coordinate, object, frame]
        rows = slice(start, start + steps)
        present = ~np.isnan(boxes[0])
        for k, c in part_cols:
            out[c, rows] |= present[k]
        if pairs:
            d2 = np.empty((len(pairs), steps))
            for p, (i, j) in enumerate(pairs):  # row views: no copy of every pair's boxes
                d2[p] = box_distance2(boxes[:, i], boxes[:, j])
            inside = {p: np.flatnonzero(m[rows]) for p, (m, _, _) in joint.items()}
            for p, t in inside.items():  # moving together: the joint stretch's boxes
                if len(t):
                    d2[p, t] = box_distance2(joint[p][1][start + t].T, joint[p][2][start + t].T)
            reach = d2 < eps2 if margin == 0 else d2 <= far2
            # only pairs near at some frame, or in a relation as the chunk starts, can stand in
            # a relation in this chunk (most pairs are far apart)
            candidates = (d2 < eps2).any(axis=1)
            if state is not None:
                candidates |= state.any(axis=(0, 1))
            active = np.flatnonzero(candidates)
            held = np.zeros((2, len(dirs), len(pairs)), dtype=bool)
            if len(active):
                near = d2[active] < eps2
                # the relation matters only within reach (beyond it a relation neither starts
                # nor survives): read it at those (pair, frame) positions alone
                pi, ti = np.nonzero(reach[active])
                sa, sb = boxes[:, I[active][pi], ti], boxes[:, J[active][pi], ti]
                for a_, p in enumerate(active):
                    if int(p) in joint:
                        m, ja, jb = joint[int(p)]
                        sel = np.flatnonzero((pi == a_) & m[start + ti])
                        sa[:, sel] = ja[start + ti[sel]].T
                        sb[:, sel] = jb[start + ti[sel]].T
                shape = (2, len(dirs), len(active), steps)
                admitted = np.zeros(shape, dtype=bool)
                admitted[0][:, pi, ti], admitted[1][:, pi, ti] = _admitted(sa, sb, tol)
                on = admitted & near
                if margin == 0 and tol_margin == 0:
                    both = on
                else:
                    far = ~reach[active]  # NaN (an object unseen) ends the relation
                    keep = admitted
                    if tol_margin > 0 and len(pi):
                        wide = _admitted(sa, sb, tol + tol_margin)
                        keep[0][:, pi, ti] |= wide[0]
                        keep[1][:, pi, ti] |= wide[1]
                    before = None if state is None else state[:, :, active]
                    off = far | ~keep
                    if calm is not None:  # both still: the stretch boxes decide, as they are
                        c = calm[rows][:, I[active]] & calm[rows][:, J[active]]
                        for a_, p in enumerate(active):
                            if int(p) in joint:
                                c[:, a_] |= joint[int(p)][0][rows]
                        off = np.where(c.T, ~on, off)
                    both = hysteresis(on, off, before, axis=-1)
                held[:, :, active] = both[..., -1]
            state = held
            slot = {int(p): a for a, p in enumerate(active)}
            for p, d, c in pair_cols:
                if p in slot:
                    out[c, rows] |= both[0, d, slot[p]]
            for p, d, c in pair_cols_rev:
                if p in slot:
                    out[c, rows] |= both[1, d, slot[p]]
            for p, a in slot.items():
                i, j = pairs[p]
                has_nb[pos[i], :, rows] |= both[0, :, a]
                has_nb[pos[j], :, rows] |= both[1, :, a]
                if p in bridged:
                    if p not in relation_of:
                        relation_of[p] = np.zeros((2, len(dirs), n), dtype=bool)
                    relation_of[p][:, :, rows] = both[:, :, a]
        if hand_pairs:
            engaged = hands.engaged[rows]
            for q, c in hand_cols:
                out[c, rows] |= engaged[:, q]
    by_pair: dict[int, list[tuple[int, int, int]]] = {}
    for p, d, c in pair_cols:
        by_pair.setdefault(p, []).append((0, d, c))
    for p, d, c in pair_cols_rev:
        by_pair.setdefault(p, []).append((1, d, c))
    for p, rel in relation_of.items():  # bridging only adds frames
        i, j = pairs[p]
        rows_of = rel.reshape(-1, n)
        full = bridge_gaps(rows_of, bridge, unseen[:, i] | unseen[:, j]).reshape(rel.shape)
        if np.array_equal(full, rel):
            continue
        for side, d, c in by_pair[p]:
            out[c] |= full[side, d]
        has_nb[pos[i]] |= full[0]
        has_nb[pos[j]] |= full[1]
    if scene:
        present = ~unseen[:, scene_arr].T
        if bridge > 0:  # an object lost for a moment is still there
            present = bridge_gaps(present, bridge, None)
        empty = present[:, None, :] & ~has_nb
        for q, d, c in empty_cols:
            out[c] |= empty[q, d]
    terms = []
    for shape in columns:
        terms.append(make_term(shape, term_kind(shape, agent_set)))
    _check_names(terms, table.source)
    order = sorted(range(len(terms)), key=lambda j: (KINDS.index(terms[j].kind), terms[j].name))
    return TermSignals(table.first_frame, [terms[j] for j in order], out[order].T, table.source,
                       hands=hands)


def bridge_gaps(signal: np.ndarray, longest: int, unseen: np.ndarray | None = None
                ) -> np.ndarray:
    """Along the last axis of a (rows, frames) Boolean array: runs of False of at most
    ``longest`` frames between two True frames become True; with ``unseen`` (frames, the same
    for every row) only runs that contain an unseen frame."""
    n = signal.shape[-1]
    if longest <= 0 or n == 0:
        return signal
    frames = np.arange(n)
    last_on = np.maximum.accumulate(np.where(signal, frames, -1), axis=-1)
    next_on = np.minimum.accumulate(np.where(signal, frames, n)[..., ::-1], axis=-1)[..., ::-1]
    gap = next_on - last_on - 1
    fill = (last_on >= 0) & (next_on < n) & (gap <= longest)
    if unseen is not None:
        count = np.concatenate([[0], np.cumsum(unseen)])
        fill &= count[np.minimum(next_on, n)] - count[np.maximum(last_on, -1) + 1] > 0
    return signal | fill


def _admitted(a: np.ndarray, b: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """``ok[d, p, t]``: boxes ``a[:, p, t]`` and ``b[:, p, t]`` stand in direction d (and the
    converse order), by the Allen relations per axis at tolerance ``tol``."""
    codes, admit, m = _axis_codes()
    code = np.zeros(a.shape[1:], dtype=np.int16)
    code_rev = np.zeros(a.shape[1:], dtype=np.int16)
    for k in range(3):
        fwd, rev = _pair_indices(a[2 * k], a[2 * k + 1], b[2 * k], b[2 * k + 1], tol)
        code = code * m + codes[k][fwd]
        code_rev = code_rev * m + codes[k][rev]
    return admit[:, code], admit[:, code_rev]


def _check_names(terms: Sequence[MinedTerm], source: str | None) -> None:
    seen: dict[str, MinedTerm] = {}
    for term in terms:
        other = seen.setdefault(term.name, term)
        if other.formula != term.formula:
            raise GstlError(f"two mined terms get the name {term.name}: {other.text} and "
                            f"{term.text}; rename a type in the ontology", file=source)


def state_at(signals: TermSignals, frame: int) -> frozenset[str]:
    """The scene state (pair and empty terms) at a frame: what actions change."""
    return signals.at(frame, STATE_KINDS)
