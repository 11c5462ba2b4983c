"""The hierarchical graph of Definition 1, built per frame from a frame table and an ontology.

Layers come from parthood: the ontology's root (``scene``) is layer 0, its categories the next
layers, and the object instances of the frame table (``cup_1``) replace their leaf types. Every
node has one parent (the category of its type); two nodes of the same layer are neighbours when
their minimal box distance is below ε. Only object instances have boxes, so only they have
neighbours; category nodes exist at every frame, an instance node where the object is seen.

A :class:`SpatialSignal` keeps the whole sequence of frame graphs as arrays over time so that the
monitor can evaluate operators on all frames at once:

* ``present[t, n]``      node n exists at frame index t;
* ``neighbour[t, k, l]`` instances k and l are neighbours (k ≠ l, both present, distance < ε);
* ``edges``, ``edge_relation`` the neighbour pairs as flat indices into ``(T, K, K)`` with, per
  pair and axis, the Allen relation (code into :data:`ALLEN_CODES`) of k's extent to l's, with
  tolerance δ (endpoints closer than δ are equal). Only neighbours need relations, so they are
  kept sparse; :attr:`SpatialSignal.relation` gives the dense ``(T, K, K, 3)`` array.

The relation codes come from :func:`gstl.space.allen.relation` itself (a lookup over the signs of
the four endpoint comparisons), so the table exists once.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from functools import cache

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.ontology import Ontology
from gstl.space.allen import Allen, relation
from gstl.space.directions import Direction, Relation3

#: Default neighbour threshold ε in metres: boxes closer than 5 cm are neighbours.
DEFAULT_EPS = 0.05
#: Default tolerance δ in metres: endpoints closer than 1 cm count as equal (depth noise).
DEFAULT_TOL = 0.01

#: Relation code i stands for ``ALLEN_CODES[i]``.
ALLEN_CODES: tuple[Allen, ...] = tuple(Allen)
_CODE = {r: i for i, r in enumerate(ALLEN_CODES)}


@dataclass(frozen=True)
class FrameGraph:
    """One frame's graph: nodes that exist, parent edges, neighbour edges with their relation
    triple ``neighbours[(v, u)]`` = relation of v's box to u's box."""

    frame: int
    nodes: tuple[str, ...]
    parent: dict[str, str]
    neighbours: dict[tuple[str, str], Relation3]


@dataclass(frozen=True, eq=False)
class SpatialSignal:
    """The sequence of frame graphs of a frame table (Definition 2's x(v, t)), as arrays."""

    table: FrameTable
    ontology: Ontology
    eps: float
    tol: float
    nodes: tuple[str, ...]  # root, categories (by layer), then the table's objects
    node_types: tuple[str, ...]  # a category's own name; an instance's type
    parent: np.ndarray  # (N,) int, -1 for the root
    layer: np.ndarray  # (N,) int, 0 for the root
    n_categories: int  # instance k is node n_categories + k
    present: np.ndarray  # (T, N) bool
    neighbour: np.ndarray  # (T, K, K) bool
    edges: np.ndarray  # (E,) flat indices into (T, K, K) of the neighbour pairs
    edge_relation: np.ndarray  # (E, 3) int8 codes into ALLEN_CODES, k's box to l's
    _index: dict[str, int] = field(default_factory=dict, repr=False)

    @property
    def n_frames(self) -> int:
        return self.table.n_frames

    @property
    def n_nodes(self) -> int:
        return len(self.nodes)

    @property
    def root(self) -> int:
        return 0

    @property
    def first_frame(self) -> int:
        return self.table.first_frame

    def index(self, node: str) -> int:
        return self._index[node]

    def is_a(self, name: str) -> np.ndarray:
        """``(N,)`` bool: the node's type, or one of its ancestor categories, is ``name``."""
        return np.array([self.ontology.is_a(t, name) for t in self.node_types], dtype=bool)

    def children_matrix(self) -> np.ndarray:
        """``(N, N)`` bool, ``[v, c]``: c is a child of v (static; presence is separate)."""
        out = np.zeros((self.n_nodes, self.n_nodes), dtype=bool)
        for c, p in enumerate(self.parent):
            if p >= 0:
                out[p, c] = True
        return out

    @property
    def relation(self) -> np.ndarray:
        """``(T, K, K, 3)`` int8 codes of k's box to l's per axis; -1 where not neighbours."""
        out = np.full((*self.neighbour.shape, 3), -1, dtype=np.int8)
        out.reshape(-1, 3)[self.edges] = self.edge_relation
        return out

    def admitted_edges(self, direction: Direction) -> np.ndarray:
        """Flat indices into ``(T, K, K)`` of the neighbour pairs (k, l) where k stands in
        ``direction`` to l (a subset of :attr:`edges`)."""
        ok = np.ones(len(self.edges), dtype=bool)
        for a, axis in enumerate(direction):
            mask = np.array([r in axis for r in ALLEN_CODES], dtype=bool)
            if not mask.all():
                ok &= mask[self.edge_relation[:, a]]
        return self.edges[ok]

    def admitted(self, direction: Direction) -> np.ndarray:
        """``(T, K, K)`` bool: k and l are neighbours and k stands in ``direction`` to l."""
        out = np.zeros(self.neighbour.shape, dtype=bool)
        out.reshape(-1)[self.admitted_edges(direction)] = True
        return out

    def window(self, start: int, stop: int) -> SpatialSignal:
        """The signal of frame indices [start, stop) (arrays are views where possible)."""
        K = self.neighbour.shape[1]
        lo, hi = np.searchsorted(self.edges, [start * K * K, stop * K * K])
        return SpatialSignal(
            self.table.slice(start, stop), self.ontology, self.eps, self.tol, self.nodes,
            self.node_types, self.parent, self.layer, self.n_categories,
            self.present[start:stop], self.neighbour[start:stop],
            self.edges[lo:hi] - start * K * K, self.edge_relation[lo:hi], self._index)

    def frame_graph(self, t: int) -> FrameGraph:
        """The graph of frame index ``t`` as plain Python data (for reports and tests)."""
        alive = [n for n in range(self.n_nodes) if self.present[t, n]]
        names = tuple(self.nodes[n] for n in alive)
        parent = {self.nodes[n]: self.nodes[self.parent[n]] for n in alive if self.parent[n] >= 0}
        c = self.n_categories
        neighbours = {}
        rel = self.relation[t]
        for k, l in zip(*np.nonzero(self.neighbour[t]), strict=True):
            triple = tuple(ALLEN_CODES[int(i)] for i in rel[k, l])
            neighbours[self.nodes[c + k], self.nodes[c + l]] = triple
        return FrameGraph(self.first_frame + t, names, parent, neighbours)  # type: ignore[arg-type]


def build_signal(table: FrameTable, ontology: Ontology, eps: float = DEFAULT_EPS,
                 tol: float = DEFAULT_TOL) -> SpatialSignal:
    """The spatial-temporal signal of a frame table; unknown or non-leaf types are errors."""
    if not eps > 0:
        raise GstlError(f"neighbour threshold eps must be positive, got {eps}")
    if not tol >= 0:
        raise GstlError(f"tolerance must not be negative, got {tol}")
    names = ontology.names
    inner = {p for p in ontology.parent.values()}
    for obj, typ in zip(table.objects, table.types, strict=True):
        if typ not in names:
            raise GstlError(
                f"object {obj} has type {typ!r}, which the ontology does not know "
                f"(expected one of {', '.join(sorted(names - inner))})", file=table.source)
        if typ in inner:
            raise GstlError(
                f"object {obj} has type {typ!r}, a category of the ontology "
                f"(expected a leaf type such as {', '.join(sorted(names - inner)[:4])})",
                file=table.source)
    categories = sorted(inner, key=lambda n: (ontology.depth(n), n))
    nodes = (*categories, *table.objects)
    node_types = (*categories, *table.types)
    index = {n: i for i, n in enumerate(nodes)}
    if len(index) != len(nodes):
        clash = sorted(set(categories) & set(table.objects))
        raise GstlError(f"object id(s) {', '.join(clash)} clash with ontology names",
                        file=table.source)
    parent = np.array([index[ontology.parent[t]] if t in ontology.parent else -1
                       for t in node_types], dtype=np.int64)
    layer = np.array([ontology.depth(t) for t in node_types], dtype=np.int64)
    n_cat = len(categories)
    T, K = table.n_frames, len(table.objects)
    present = np.ones((T, n_cat + K), dtype=bool)
    present[:, n_cat:] = table.present
    edges, edge_relation = _edges(table.boxes, layer[n_cat:], eps, tol)
    neighbour = np.zeros((T, K, K), dtype=bool)
    neighbour.reshape(-1)[edges] = True
    return SpatialSignal(table, ontology, float(eps), float(tol), nodes, node_types, parent,
                         layer, n_cat, present, neighbour, edges, edge_relation, index)


#: Frames per chunk while building: keeps the work in cache, so the time grows linearly.
_CHUNK = 4096


def _edges(boxes: np.ndarray, layers: np.ndarray, eps: float,
           tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Neighbour pairs (flat indices into ``(T, K, K)``, sorted) and their relation codes.

    Neighbours: distinct seen instances of one layer whose minimal box distance is below ε,
    computed as :func:`~gstl.space.directions.box_distance` does (per-axis gaps, Euclidean
    norm). The relations of (k, l) and (l, k) come from the same endpoint comparisons. (With
    a tolerance, (l, k) is not always the converse of (k, l): boxes thinner than δ.)
    """
    T, K = boxes.shape[:2]
    pairs = [(k, l) for k in range(K) for l in range(k + 1, K) if layers[k] == layers[l]]
    if not pairs or T == 0:
        return np.zeros(0, dtype=np.int64), np.zeros((0, 3), dtype=np.int8)
    first, second = (np.array(side) for side in zip(*pairs, strict=True))
    all_edges, all_codes = [], []
    for start in range(0, T, _CHUNK):
        chunk = boxes[start:start + _CHUNK]
        by_object = np.ascontiguousarray(chunk.transpose(2, 1, 0))  # (6, K, Tc): rows gather
        total = np.zeros((len(pairs), chunk.shape[0]))
        for axis in range(3):
            lo, hi = by_object[2 * axis], by_object[2 * axis + 1]
            gap = np.maximum(np.maximum(lo[first] - hi[second], lo[second] - hi[first]), 0.0)
            total += gap * gap
        with np.errstate(invalid="ignore"):
            pair, t = np.nonzero(np.sqrt(total) < eps)  # NaN (object not seen) is not close
        k, l = first[pair], second[pair]
        rows = chunk.reshape(-1, 6)
        forward, backward = _relation_codes(np.take(rows, t * K + k, axis=0),
                                            np.take(rows, t * K + l, axis=0), tol, both=True)
        frame = (t + start) * K * K
        flat = np.concatenate((frame + k * K + l, frame + l * K + k))
        order = np.argsort(flat, kind="stable")
        all_edges.append(flat[order])
        all_codes.append(np.concatenate((forward, backward))[order])
    return np.concatenate(all_edges), np.concatenate(all_codes)


def relations(boxes: np.ndarray, tol: float) -> np.ndarray:
    """``(T, K, K, 3)`` int8 Allen codes of box k to box l per axis, for every pair."""
    T, K = boxes.shape[:2]
    a = np.broadcast_to(boxes[:, :, None], (T, K, K, 6)).reshape(-1, 6)
    b = np.broadcast_to(boxes[:, None, :], (T, K, K, 6)).reshape(-1, 6)
    return _relation_codes(a, b, tol).reshape(T, K, K, 3)


def _relation_codes(a: np.ndarray, b: np.ndarray, tol: float, both: bool = False):
    """``(E, 3)`` codes of boxes ``a[e]`` to ``b[e]`` (``(E, 6)`` arrays, all seen); with
    ``both``, also the codes of ``b[e]`` to ``a[e]`` from the same comparisons."""
    xs, xe, ys, ye = a[:, 0::2], a[:, 1::2], b[:, 0::2], b[:, 1::2]  # (E, 3) each
    key = _sign(xs, ys, tol) * np.uint8(27)
    key += _sign(xs, ye, tol) * np.uint8(9)
    key += _sign(xe, ys, tol) * np.uint8(3)
    key += _sign(xe, ye, tol)
    lut = _sign_table()
    forward = _lookup(lut[key], xs, xe, ys, ye, tol)
    if not both:
        return forward
    return forward, _lookup(lut[_swapped_keys()[key]], ys, ye, xs, xe, tol)


def _lookup(codes: np.ndarray, xs, xe, ys, ye, tol: float) -> np.ndarray:
    for e, axis in zip(*np.nonzero(codes < 0), strict=True):  # a pattern the lookup never met
        codes[e, axis] = _CODE[relation((xs[e, axis], xe[e, axis]), (ys[e, axis], ye[e, axis]),
                                        tol)]
    return codes


@cache
def _swapped_keys() -> np.ndarray:
    """Key of (y, x) from the key of (x, y): the four comparisons swap roles and signs."""
    flip = (0, 2, 1)
    out = np.empty(81, dtype=np.uint8)
    for key in range(81):
        ss, se, es, ee = key // 27, key // 9 % 3, key // 3 % 3, key % 3
        out[key] = flip[ss] * 27 + flip[es] * 9 + flip[se] * 3 + flip[ee]
    return out


def _sign(p: np.ndarray, q: np.ndarray, tol: float) -> np.ndarray:
    """0, 1, 2 for p≈q, p<q, p>q: the comparison ``allen.relation`` makes (|p−q| ≤ tol is
    equal), shifted to ≥ 0. ``|d| > tol`` splits exactly into ``d < −tol`` or ``d > tol``."""
    d = p - q
    out = (d < -tol).view(np.uint8)
    out += (d > tol).view(np.uint8) * np.uint8(2)
    return out


@cache
def _sign_table() -> np.ndarray:
    """Relation code for each pattern of the four endpoint comparisons, read off
    :func:`allen.relation` on intervals of a fine grid (tolerance 1, step 1/2)."""
    lut = np.full(81, -1, dtype=np.int8)
    grid = [i / 2 for i in range(13)]

    def sign(p: float, q: float) -> int:
        return 0 if abs(p - q) <= 1.0 else (1 if p < q else 2)

    for xs, xe, ys, ye in itertools.product(grid, repeat=4):
        if xs > xe or ys > ye:
            continue
        key = sign(xs, ys) * 27 + sign(xs, ye) * 9 + sign(xe, ys) * 3 + sign(xe, ye)
        if lut[key] < 0:
            lut[key] = _CODE[relation((xs, xe), (ys, ye), 1.0)]
    return lut


__all__ = ["ALLEN_CODES", "DEFAULT_EPS", "DEFAULT_TOL", "FrameGraph", "SpatialSignal",
           "build_signal", "relations"]
