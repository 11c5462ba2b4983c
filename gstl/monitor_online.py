"""An online monitor: declare formulas, then feed frames; verdicts come out as soon as decided.

RTAMT-style use::

    online = OnlineMonitor(ontology, {"a1": formula}, eps=0.05, tol=0.01)
    for block in stream:                # a FrameTable of one or more frames, or one Frame
        for verdict in online.update(block):
            print(verdict.name, verdict.t, verdict.value)

The semantics is the offline monitor's (:mod:`gstl.monitor`, strong semantics: times outside the
signal are false), so a verdict is only given once the future it depends on is in: a formula φ
is decided at time t when frames ``0 … t + horizon(φ)`` have arrived, and then it equals what
``Monitor`` gives at t on every prefix that long. Times count frames from the first update
(index 0), as the offline monitor's arrays do.

Why it is cheap. Spatial terms look at one frame only. A single frame (a :data:`Frame` mapping
or a one-frame table) goes through :class:`_FrameTerms`: the neighbour bits the terms read
("v is within ε of u and stands in that direction to it") come from the graph's own arithmetic
(:mod:`gstl.space.graph`: box distance, the endpoint comparisons' sign table, the relation
codes), vectorised over the pairs the terms have asked about; a term is evaluated again only
when the set of seen objects or one of the bits it read last time changed (its value is a
function of what it read), so objects at rest cost a few array operations per frame. A block of
frames (a table of several) is turned into a :class:`~gstl.space.graph.SpatialSignal` and the
maximal spatial subformulas are evaluated there by the offline monitor (vectorised over the
block); verdicts are the same, the cost per frame lower (see tests/benchmarks/bench_watch.py).
The temporal operators are then advanced one frame at a time: every subformula keeps a ring
buffer of its last values with, per time, the start of the run of equal values ending there,
so "φ throughout [x, y]" is one lookup. A node whose horizon is h emits the value at time
n − h when frame n arrives. Memory and work per frame depend on the windows of the formulas
and the number of objects, never on the length of the recording. :meth:`OnlineMonitor.advance`
feeds a frame without building verdict objects (read them with :meth:`OnlineMonitor.value`).

Over propositions (``propositions=``), a frame is a mapping name → bool: the atoms are the
propositions and ¬, ∧, ∨ are temporal nodes like the rest (``gstl watch`` follows actions so,
over its filtered terms).

Scope: every operator of the offline monitor with numeric windows (□, ◇, ¬, ∧, ∨, Allen-until
chains with anchored ``□`` operands, all 13 relations). An until link *without* an interval
looks arbitrarily far ahead (its truth at t can change with every later frame), so it has no
horizon and is refused. Bounds below 0 (the past) are refused too.

Cost: O(1) per frame and subformula, except an m-link with anchored operands, which scans its
window (O(β−α) per frame, as the offline monitor's fallback does).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.logic.ast import (
    Always,
    And,
    Atom,
    Child,
    Empty,
    Eventually,
    Formula,
    Neighbor,
    NodeSet,
    Not,
    Or,
    Parent,
    Quant,
    Until,
    is_spatial,
    parameters,
)
from gstl.monitor import UNTIL_PATTERNS, Monitor, bounds
from gstl.ontology import Ontology
from gstl.space.allen import Allen
from gstl.space.graph import (
    ALLEN_CODES,
    DEFAULT_EPS,
    DEFAULT_TOL,
    _lookup,
    _sign_table,
    _swapped_keys,
    build_signal,
)

#: One frame as a mapping: object id → (type, box ``(x0, x1, y0, y1, z0, z1)``).
Frame = Mapping[str, tuple[str, Sequence[float]]]


@dataclass(frozen=True)
class Verdict:
    """Formula ``name`` holds (``value``) or not at time ``t`` (frames since the first update)."""

    name: str
    t: int
    value: bool


# --------------------------------------------------------------------------- value streams


class _Stream:
    """The values of one subformula at consecutive times, the last ``cap`` of them kept.

    ``run[s % cap]`` is the first time of the run of equal values that ends at s, so "the
    value is v on all of [x, y]" is ``value(y) == v and run(y) <= x``."""

    __slots__ = ("cap", "values", "runs", "newest", "horizon")

    def __init__(self, horizon: int) -> None:
        self.horizon = horizon
        self.cap = 2
        self.values: list[bool] = []
        self.runs: list[int] = []
        self.newest = -1

    def allocate(self) -> None:
        self.values = [False] * self.cap
        self.runs = [0] * self.cap

    def push(self, value: bool) -> None:
        s = self.newest + 1
        i = s % self.cap
        values = self.values
        if s > 0 and values[i - 1] == value:  # index -1 is the ring's last slot
            self.runs[i] = self.runs[i - 1]
        else:
            self.runs[i] = s
        values[i] = value
        self.newest = s

    def at(self, s: int) -> bool:
        """The value at time s; False before the signal (strong semantics)."""
        if s < 0:
            return False
        return self.values[s % self.cap]

    def throughout(self, value: bool, x: int, y: int) -> bool:
        """The stream equals ``value`` at every time of [x, y] (True when empty)."""
        if x > y:
            return True
        if x < 0:
            return False
        i = y % self.cap
        return self.values[i] == value and self.runs[i] <= x


class _Node:
    """A subformula advanced one frame at a time; ``step(t)`` computes its value at t."""

    stream: _Stream

    def inputs(self) -> list[tuple[_Node, int]]:
        """(input node, smallest offset read relative to this node's time)."""
        return []

    def step(self, t: int) -> bool:
        raise NotImplementedError


class _Leaf(_Node):
    def __init__(self, column: int) -> None:
        self.column = column
        self.stream = _Stream(0)
        self.current: list[bool] | np.ndarray = []
        self.offset = 0

    def step(self, t: int) -> bool:
        return self.current[t - self.offset]  # Python bools (tolist, or a one-frame tuple)


class _Not(_Node):
    def __init__(self, arg: _Node) -> None:
        self.arg = arg
        self.stream = _Stream(arg.stream.horizon)

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(self.arg, 0)]

    def step(self, t: int) -> bool:
        return not self.arg.stream.at(t)


class _Binary(_Node):
    def __init__(self, left: _Node, right: _Node, conj: bool) -> None:
        self.left, self.right, self.conj = left, right, conj
        self.stream = _Stream(max(left.stream.horizon, right.stream.horizon))

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(self.left, 0), (self.right, 0)]

    def step(self, t: int) -> bool:
        a, b = self.left.stream.at(t), self.right.stream.at(t)
        return (a and b) if self.conj else (a or b)


class _Window(_Node):
    """□_[a,b] (``want`` True: all true) or ◇_[a,b] (not all false)."""

    def __init__(self, arg: _Node, a: int, b: int, always: bool) -> None:
        self.arg, self.a, self.b, self.always = arg, a, b, always
        self.stream = _Stream(b + arg.stream.horizon)

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(self.arg, self.a)]

    def step(self, t: int) -> bool:
        # _Stream.throughout inlined (this is the hot loop): the value at the window's end,
        # and whether its run reaches back to the window's start
        s = self.arg.stream
        x = t + self.a
        if x < 0:
            return not self.always
        i = (t + self.b) % s.cap
        whole = s.runs[i] <= x
        if self.always:
            return s.values[i] and whole
        return s.values[i] or not whole


@dataclass(frozen=True)
class _Operand:
    """An until operand: its node, and for an anchored ``□_[a,b] χ`` the anchor (χ's node)."""

    node: _Node
    a: int | None = None
    b: int | None = None

    def live(self, j: int) -> bool:
        """At offset j the operand reads its signal (else it is False: outside the anchor)."""
        return self.a is None or self.a <= j <= self.b


def _want(want: tuple[bool, bool], p: bool, q: bool) -> bool:
    return p == want[0] and q == want[1]


class _Cond(_Node):
    """``cond(want, φ̃, ψ̃)`` as a stream, φ̃/ψ̃ the operand's signal or constant False."""

    def __init__(self, want: tuple[bool, bool], p: _Node | None, q: _Node | None) -> None:
        self.want, self.p, self.q = want, p, q
        h = max((n.stream.horizon for n in (p, q) if n is not None), default=0)
        self.stream = _Stream(h)

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(n, 0) for n in (self.p, self.q) if n is not None]

    def step(self, t: int) -> bool:
        p = self.p.stream.at(t) if self.p is not None else False
        q = self.q.stream.at(t) if self.q is not None else False
        return p == self.want[0] and q == self.want[1]


class _Meet(_Node):
    """Plain m: before at s−1, block at s, after at s+1."""

    def __init__(self, before: _Cond, block: _Cond, after: _Cond) -> None:
        self.before, self.block, self.after = before, block, after
        self.stream = _Stream(max(before.stream.horizon, block.stream.horizon,
                                  after.stream.horizon + 1))

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(self.before, -1), (self.block, 0), (self.after, 0)]

    def step(self, t: int) -> bool:
        return (self.before.stream.at(t - 1) and self.block.stream.at(t)
                and self.after.stream.at(t + 1))


class _Link(_Node):
    """One Allen-until link with a numeric window, as in :meth:`Monitor._link`."""

    def __init__(self, owner: OnlineMonitor, phi: _Operand, psi: _Operand,
                 relation: Allen, alpha: int, beta: int) -> None:
        if relation not in UNTIL_PATTERNS:
            relation, phi, psi = relation.converse, psi, phi
        self.phi, self.psi = phi, psi
        self.before_w, self.block_w, self.after_w = UNTIL_PATTERNS[relation]
        self.single = relation is Allen.MEETS
        self.never = False
        if relation is Allen.BEFORE:
            if beta <= alpha:
                self.never = True
            alpha, beta = alpha + 1, beta - 1
        self.alpha, self.beta = alpha, beta
        self.meet: _Node | None = None
        self.segments: list[tuple[_Cond, int, int]] = []
        anchored = phi.a is not None or psi.a is not None
        sig = [op.node for op in (phi, psi)]
        h = max(n.stream.horizon for n in sig)
        reads: list[tuple[_Node, int]] = [(n, min(alpha - 1, 0)) for n in sig]
        if self.single and not anchored:
            self.meet = owner._share(_Meet(owner._cond(self.before_w, *sig),
                                           owner._cond(self.block_w, *sig),
                                           owner._cond(self.after_w, *sig)))
            reads.append((self.meet, alpha))
        elif not self.single and not self.never and alpha <= beta:
            cuts = sorted({c for op in (phi, psi) if op.a is not None for c in (op.a, op.b + 1)
                           if alpha < c <= beta})
            for j0, j1 in zip([alpha, *cuts], [c - 1 for c in cuts] + [beta], strict=True):
                cond = owner._cond(self.block_w, phi.node if phi.live(j0) else None,
                                   psi.node if psi.live(j0) else None)
                self.segments.append((cond, j0, j1))
                reads.append((cond, j0))
        self.reads = reads
        self.stream = _Stream(beta + 2 + h)
        #: the two end points of a window link, bound once: (offset, φ's stream or None where
        #: φ reads False there, ψ's likewise, the wanted pair)
        self.ends = [(j, phi.node.stream if phi.live(j) else None,
                      psi.node.stream if psi.live(j) else None, want)
                     for j, want in ((alpha - 1, self.before_w), (beta + 1, self.after_w))]

    def inputs(self) -> list[tuple[_Node, int]]:
        return self.reads

    def _at(self, want: tuple[bool, bool], t: int, j: int) -> bool:
        s = t + j
        if s < 0:
            return False
        p = self.phi.node.stream.at(s) if self.phi.live(j) else False
        q = self.psi.node.stream.at(s) if self.psi.live(j) else False
        return p == want[0] and q == want[1]

    def step(self, t: int) -> bool:
        if self.never:
            return False
        alpha, beta = self.alpha, self.beta
        if self.single:
            if self.meet is not None:
                return not self.meet.stream.throughout(False, t + alpha, t + beta)
            return any(self._at(self.before_w, t, w - 1) and self._at(self.block_w, t, w)
                       and self._at(self.after_w, t, w + 1) for w in range(alpha, beta + 1))
        for j, p, q, want in self.ends:  # _at at α − 1 and β + 1, with the streams bound
            s = t + j
            if s < 0 or (p.at(s) if p is not None else False) != want[0] \
                    or (q.at(s) if q is not None else False) != want[1]:
                return False
        for cond, j0, j1 in self.segments:
            if not cond.stream.throughout(True, t + j0, t + j1):
                return False
        return True


class _Until(_Node):
    def __init__(self, anchors: list[_Node], links: list[_Link]) -> None:
        self.anchors, self.links = anchors, links
        self.stream = _Stream(max(n.stream.horizon for n in [*anchors, *links]))

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(n, 0) for n in [*self.anchors, *self.links]]

    def step(self, t: int) -> bool:
        for n in self.anchors:
            if not n.stream.at(t):
                return False
        for n in self.links:
            if not n.stream.at(t):
                return False
        return True


# --------------------------------------------------------------------------- one frame


class _Layout:
    """The graph of the objects seen in a frame, its nodes as ints: categories first (every
    inner name of the ontology, as build_signal makes them), then the seen objects in order.
    Rebuilt only when the set of seen objects changes."""

    def __init__(self, ontology: Ontology, objects: Sequence[tuple[str, str]]) -> None:
        inner = sorted(set(ontology.parent.values()))
        self.names = [*inner, *(obj for obj, _ in objects)]
        self.types = [*inner, *(typ for _, typ in objects)]
        self.n_categories = len(inner)
        index = {name: v for v, name in enumerate(self.names)}
        self.root = index[ontology.root]
        self.children: list[list[int]] = [[] for _ in self.names]
        self.parents: list[list[int]] = [[] for _ in self.names]
        for v, typ in enumerate(self.types):
            if typ in ontology.parent:
                p = index[ontology.parent[typ]]
                self.children[p].append(v)
                self.parents[v].append(p)
        c = self.n_categories
        depth = [ontology.depth(typ) for _, typ in objects]
        #: per object node, the other objects of its layer (the candidates of N)
        self.candidates: list[list[int]] = [[] for _ in self.names]
        for k in range(len(objects)):
            self.candidates[c + k] = [c + l for l in range(len(objects))
                                      if l != k and depth[l] == depth[k]]


class _FrameTerms:
    """Spatial terms at the root of one frame after another, incrementally.

    The semantics is the offline monitor's, on a one-frame graph: neighbour pairs and their
    relations come from :mod:`gstl.space.graph`'s own vectorised comparisons (the same box
    distance, sign table and relation codes as ``build_signal``), per frame, for the pairs the
    terms have asked about. What a term reads from a frame is its layout (which objects are seen)
    and, per (pair, direction), one bit: "v is a neighbour of u and stands in that direction to
    it". A term keeps the bits its last evaluation read; at the next frame it is evaluated again
    only if the layout or one of those bits changed (evaluation is a function of what it read,
    so an unchanged input gives the same path and the same value). Objects at rest cost a few
    array operations per frame; only what moves is looked at again.
    """

    def __init__(self, ontology: Ontology, eps: float, tol: float,
                 terms: Mapping[str, Formula], leaves: Sequence[Formula]) -> None:
        self.ontology, self.eps, self.tol, self.terms = ontology, eps, tol, terms
        self.leaves = list(leaves)
        directions: dict[object, int] = {}
        todo = list(leaves)
        seen_terms: set[str] = set()
        while todo:
            for node in todo.pop().walk():
                if isinstance(node, Neighbor):
                    directions.setdefault(node.direction.relations, len(directions))
                elif isinstance(node, Atom) and node.name in terms \
                        and node.name not in seen_terms:
                    seen_terms.add(node.name)
                    todo.append(terms[node.name])
        self.directions = directions
        #: allowed[d, code3]: direction d admits the relation triple with code3 = x·169+y·13+z
        table = np.zeros((max(1, len(directions)), 13 ** 3), dtype=bool)
        codes = np.arange(13 ** 3)
        for direction, d in directions.items():
            ok = np.ones(13 ** 3, dtype=bool)
            for axis, allowed in enumerate(direction):
                mask = np.array([r in allowed for r in ALLEN_CODES], dtype=bool)
                ok &= mask[codes // 13 ** (2 - axis) % 13]
            table[d] = ok
        self.allowed = table
        self._allowed_t = np.ascontiguousarray(table.T)  # (13³, D)
        self._lut, self._swapped = _sign_table(), _swapped_keys()
        self.is_a: dict[tuple[str, str], bool] = {}
        self.signature: object = None
        self.layout: _Layout | None = None
        self.values: list[bool] = []
        self.deps: list[set[int]] = []
        self._expanding: set[str] = set()

    # ------------------------------------------------------------------ one frame

    def update(self, signature: object, objects: Sequence[tuple[str, str]] | None,
               boxes: np.ndarray) -> list[bool]:
        """The leaves' values on the next frame: ``boxes`` (K, 6) of the seen objects, in the
        order of ``objects`` (only read when ``signature`` differs from the last frame's)."""
        fresh = signature != self.signature
        if fresh:
            self.signature = signature
            self.layout = _Layout(self.ontology, objects or ())
            self.pairs: dict[tuple[int, int], int] = {}
            self.first: list[int] = []
            self.second: list[int] = []
            self.bits = np.zeros((0, 2, self.allowed.shape[0]), dtype=bool)
            self._rows: np.ndarray | None = None
        self.boxes = boxes
        changed: set[int] = set()
        if self.first and not fresh:
            if self._rows is None:  # the pairs' box rows, both sides in one index array
                c = self.layout.n_categories
                self._rows = np.array(self.first + self.second) - c
            bits = self._bits(self._rows)
            moved = np.flatnonzero(bits.reshape(-1) != self.bits.reshape(-1))
            self.bits = bits
            changed = set(moved.tolist())
        self._flat: list[bool] | None = None
        if fresh or not self.values:
            self.values = [False] * len(self.leaves)
            self.deps = [set() for _ in self.leaves]
            todo = range(len(self.leaves))
        else:
            todo = [i for i, deps in enumerate(self.deps)
                    if changed and not deps.isdisjoint(changed)]
        root = self.layout.root
        for i in todo:
            self._reading: set[int] = set()
            self._memo: dict[tuple[int, int], bool] = {}
            self.values[i] = self.holds(self.leaves[i], root)
            self.deps[i] = self._reading
        return self.values

    def _bits(self, rows: np.ndarray) -> np.ndarray:
        """(P, 2, D) bool: pair p's first object is a neighbour of its second and stands in
        direction d to it ([p, 0, d]), and the other way round ([p, 1, d]); ``rows``: the
        first objects' box rows, then the second ones'. The arithmetic of gstl.space.graph
        (``_edges``, ``_relation_codes``) in fewer array operations: all endpoint differences
        at once, d[p, axis, i, j] = end i of the first − end j of the second."""
        P = len(rows) // 2
        both = self.boxes[rows].reshape(2, P, 3, 2)
        a, b = both[0], both[1]
        d = a[:, :, :, None] - b[:, :, None, :]
        # distance: per-axis gaps lo(a) − hi(b) and lo(b) − hi(a) (= −(hi(a) − lo(b)), exact)
        gap = np.maximum(np.maximum(d[:, :, 0, 1], -d[:, :, 1, 0]), 0.0)
        gap *= gap
        near = np.sqrt(gap[:, 0] + gap[:, 1] + gap[:, 2]) < self.eps
        # the four endpoint comparisons per axis (0 equal, 1 less, 2 greater), as _sign does
        sign = (d < -self.tol).view(np.uint8) + (d > self.tol).view(np.uint8) * np.uint8(2)
        key = sign.reshape(P, 3, 4).astype(np.int64) @ _KEY_WEIGHTS
        keys = np.concatenate((key, self._swapped[key])).reshape(2, P, 3)
        codes = self._lut[keys]
        if codes.min() < 0:  # a pattern the sign table never met: allen.relation decides
            ends = (a[:, :, 0], a[:, :, 1], b[:, :, 0], b[:, :, 1])
            codes[0] = _lookup(codes[0], *ends, self.tol)
            codes[1] = _lookup(codes[1], *ends[2:], *ends[:2], self.tol)
        code3 = codes.astype(np.int64) @ _CODE_WEIGHTS  # (2, P)
        out = self._allowed_t[code3]  # (2, P, D)
        out &= near[None, :, None]
        return out.transpose(1, 0, 2)

    def _bit(self, v: int, u: int, direction: object) -> bool:
        """v neighbours u and stands in ``direction`` to it (recorded as read)."""
        key = (v, u) if v < u else (u, v)
        p = self.pairs.get(key)
        if p is None:
            p = self.pairs[key] = len(self.first)
            self.first.append(key[0])
            self.second.append(key[1])
            self._rows = None
            c = self.layout.n_categories
            new = self._bits(np.array([key[0] - c, key[1] - c]))
            self.bits = np.concatenate((self.bits, new))
            self._flat = None
        if self._flat is None:
            self._flat = self.bits.reshape(-1).tolist()
        d = self.directions[direction]
        flat = (p * 2 + (v > u)) * self.allowed.shape[0] + d
        self._reading.add(flat)
        return self._flat[flat]

    # ------------------------------------------------------------------ terms (Definition 3)

    def holds(self, f: Formula, v: int) -> bool:
        key = (id(f), v)
        got = self._memo.get(key)
        if got is None:
            got = self._memo[key] = self._eval(f, v)
        return got

    def _type_is(self, typ: str, name: str) -> bool:
        got = self.is_a.get((typ, name))
        if got is None:
            got = self.is_a[typ, name] = self.ontology.is_a(typ, name)
        return got

    def _eval(self, f: Formula, v: int) -> bool:
        layout = self.layout
        if isinstance(f, Atom):
            if f.name in self.terms:
                if f.name in self._expanding:
                    raise GstlError(f"term {f.name} is defined through itself")
                self._expanding.add(f.name)
                try:
                    return self.holds(self.terms[f.name], v)
                finally:
                    self._expanding.discard(f.name)
            if f.name not in self.ontology.names:
                known = sorted(self.ontology.names | set(self.terms))
                raise GstlError(f"unknown atomic predicate {f.name!r} (expected one of "
                                f"{', '.join(known)})")
            return self._type_is(layout.types[v], f.name)
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return not self.holds(f.arg, v)
        if isinstance(f, And):
            return self.holds(f.left, v) and self.holds(f.right, v)
        if isinstance(f, Or):
            return self.holds(f.left, v) or self.holds(f.right, v)
        if isinstance(f, Parent | Child):
            related = layout.children[v] if isinstance(f, Child) else layout.parents[v]
            if isinstance(f.scope, NodeSet):
                related = [u for u in related if layout.names[u] in f.scope.nodes]
            if f.scope is Quant.EXISTS:
                return any(self.holds(f.arg, u) for u in related)
            return all(self.holds(f.arg, u) for u in related)
        if isinstance(f, Neighbor):
            direction = f.direction.relations
            related = layout.candidates[v]
            if isinstance(f.scope, NodeSet):
                related = [u for u in related if layout.names[u] in f.scope.nodes]
            if isinstance(f.arg, Empty):
                return not any(self._bit(v, u, direction) for u in related)
            if f.scope is Quant.EXISTS:  # the cheap side first: τ at u, then the pair
                return any(self.holds(f.arg, u) and self._bit(v, u, direction)
                           for u in related)
            return all(self.holds(f.arg, u) or not self._bit(v, u, direction)
                       for u in related)
        raise GstlError(f"{f} is not a spatial term: temporal operators cannot appear inside "
                        "P, C or N")


#: key of the four comparisons (ss, se, es, ee), as gstl.space.graph._relation_codes forms it
_KEY_WEIGHTS = np.array([27, 9, 3, 1], dtype=np.int64)
#: code of a relation triple (x, y, z) into the 13³ table of admitted directions
_CODE_WEIGHTS = np.array([169, 13, 1], dtype=np.int64)


# --------------------------------------------------------------------------- the monitor


class OnlineMonitor:
    """Monitors named formulas on frames fed one block at a time (see the module docstring).

    ``terms`` binds atom names to formulas (named terms such as ``s1``); they are expanded
    before compiling, so temporal terms become part of the formula.
    """

    def __init__(self, ontology: Ontology | None, formulas: Mapping[str, Formula],
                 eps: float = DEFAULT_EPS, tol: float = DEFAULT_TOL,
                 terms: Mapping[str, Formula] | None = None,
                 propositions: Sequence[str] | None = None) -> None:
        self.ontology, self.eps, self.tol = ontology, eps, tol
        #: over propositions (``update`` takes name → bool) instead of frames of boxes
        self.propositions = None if propositions is None else frozenset(propositions)
        if ontology is None and self.propositions is None:
            raise GstlError("an online monitor needs an ontology (frames of boxes) or "
                            "propositions")
        self.terms = dict(terms or {})
        self._spatial_terms = {k: v for k, v in self.terms.items() if is_spatial(v)}
        self._nodes: list[_Node] = []
        self._shared: dict[object, _Node] = {}
        self._leaves: dict[Formula, _Leaf] = {}
        self.roots: dict[str, _Node] = {}
        for name, formula in formulas.items():
            params = parameters(formula)
            if params:
                raise GstlError(f"formula {name}: instantiate parameters first: "
                                f"{', '.join(sorted(params))}")
            self.roots[name] = self._compile(self._expand(formula, ()))
        for node in self._nodes:  # ring buffers long enough for every reader
            for child, offset in node.inputs():
                need = node.stream.horizon - child.stream.horizon - min(offset, 0) + 2
                child.stream.cap = max(child.stream.cap, need)
        for node in self._nodes:
            node.stream.allocate()
        #: per node, in order: its horizon, its step and its stream's push (bound once)
        self._plan = [(node.stream.horizon, node.step, node.stream.push) for node in self._nodes]
        self._terms = list(self._leaves)
        self._leaf_list = list(self._leaves.values())
        self._frame_terms = None if ontology is None else _FrameTerms(
            ontology, eps, tol, self._spatial_terms, self._terms)
        self._checked: object = None
        self.n_frames = 0

    @property
    def horizons(self) -> dict[str, int]:
        """Per formula, how many frames after t its verdict at t waits for."""
        return {name: node.stream.horizon for name, node in self.roots.items()}

    # ------------------------------------------------------------------ feeding frames

    def update(self, frames: FrameTable | Frame | Mapping[str, bool]) -> list[Verdict]:
        """Consume the next frame(s) and return the verdicts they decide, by time then name.
        Over propositions, one frame is a mapping proposition → bool."""
        out: list[Verdict] = []
        self.advance(frames, out)
        return out

    def advance(self, frames: FrameTable | Frame | Mapping[str, bool],
                verdicts: list[Verdict] | None = None) -> int:
        """Consume the next frame(s); returns how many. Without ``verdicts`` no verdict object
        is built (read them with :meth:`value`: the cheap path of a watcher); with it, each
        frame's verdicts are appended as they are decided."""
        if self.propositions is not None:
            n = 1
            self._set_propositions(frames)  # type: ignore[arg-type]
        elif isinstance(frames, FrameTable) and frames.n_frames != 1:
            n = frames.n_frames
            if n == 0:
                return 0
            signal = build_signal(frames, self.ontology, eps=self.eps, tol=self.tol)
            offline = Monitor(signal, self._spatial_terms)
            for term, leaf in self._leaves.items():
                leaf.current = offline.holds(term).tolist()
                leaf.offset = self.n_frames
            self._frame_terms = _FrameTerms(self.ontology, self.eps, self.tol,
                                            self._spatial_terms, self._terms)
            self._checked = None
        else:
            n = 1
            values = self._frame_terms.update(*self._frame(frames))
            for leaf, value in zip(self._leaf_list, values, strict=True):
                leaf.current = (value,)
                leaf.offset = self.n_frames
        plan = self._plan
        roots = list(self.roots.items()) if verdicts is not None else []
        for frame in range(self.n_frames, self.n_frames + n):
            for horizon, step, push in plan:
                t = frame - horizon
                if t >= 0:
                    push(step(t))
            for name, root in roots:  # before the ring buffers move on
                t = frame - root.stream.horizon
                if t >= 0:
                    verdicts.append(Verdict(name, t, root.stream.at(t)))
        self.n_frames += n
        return n

    def value(self, name: str, t: int) -> bool | None:
        """Formula ``name``'s verdict at time t: None while undecided or no longer kept (a
        verdict is kept for at least one frame after it is decided)."""
        stream = self.roots[name].stream
        if t < 0 or t > stream.newest or t <= stream.newest - stream.cap:
            return None
        return stream.at(t)

    def _set_propositions(self, values: Mapping[str, bool]) -> None:
        for term, leaf in self._leaves.items():
            name = term.name  # type: ignore[attr-defined]
            if name not in values:
                raise GstlError(f"proposition {name} has no value at time {self.n_frames}")
            leaf.current = (bool(values[name]),)
            leaf.offset = self.n_frames

    def _frame(self, frames: FrameTable | Frame) -> tuple[object, tuple, np.ndarray]:
        """One frame as (signature of the seen objects, the objects and types, (K, 6) boxes),
        checked as build_signal checks a table (the types once per set of seen objects)."""
        if isinstance(frames, FrameTable):
            row = frames.boxes[0]
            present = ~np.isnan(row[:, 0])
            signature = (frames.objects, frames.types, present.tobytes())
            boxes = row[present] if not present.all() else row
            source = frames.source
            if signature == self._checked:
                return signature, (), boxes
            objects = tuple((obj, typ) for obj, typ, seen in zip(
                frames.objects, frames.types, present, strict=True) if seen)
        else:
            source = "frame"
            objects = tuple((obj, typ) for obj, (typ, _) in frames.items())
            signature = objects
            try:
                boxes = np.array([box for _, box in frames.values()], dtype=float)
            except (TypeError, ValueError):
                boxes = np.zeros((0, 0))
            if boxes.shape != (len(objects), 6) or np.isnan(boxes).any():
                for obj, (_, box) in frames.items():
                    values = tuple(map(float, box))
                    if len(values) != 6 or any(np.isnan(values)):
                        raise GstlError(f"object {obj}: expected a box x0,x1,y0,y1,z0,z1, "
                                        f"got {box!r}", file=source)
                boxes = boxes.reshape(len(objects), 6)
            if signature == self._checked:
                return signature, objects, boxes
        names, inner = self.ontology.names, set(self.ontology.parent.values())
        for obj, typ in objects:
            if typ not in names or typ in inner:
                raise GstlError(f"object {obj} has type {typ!r}, which is not a leaf type of "
                                f"the ontology", file=source)
            if obj in names:
                raise GstlError(f"object id {obj} clashes with an ontology name", file=source)
        self._checked = signature
        return signature, objects, boxes

    def feed(self, table: FrameTable, block: int = 1) -> Iterable[Verdict]:
        """Every verdict of a whole table, fed ``block`` frames at a time."""
        for start in range(0, table.n_frames, block):
            yield from self.update(table.slice(start, start + block))

    # ------------------------------------------------------------------ compiling

    def _expand(self, f: Formula, seen: tuple[str, ...]) -> Formula:
        if isinstance(f, Atom) and f.name in self.terms:
            if f.name in seen:
                raise GstlError(f"term {f.name} is defined through itself")
            return self._expand(self.terms[f.name], (*seen, f.name))
        if not self.terms:
            return f
        if isinstance(f, Not):
            return Not(self._expand(f.arg, seen))
        if isinstance(f, And | Or):
            return type(f)(self._expand(f.left, seen), self._expand(f.right, seen))
        if isinstance(f, Always | Eventually):
            return type(f)(f.interval, self._expand(f.arg, seen))
        if isinstance(f, Until):
            return Until(tuple(self._expand(op, seen) for op in f.operands), f.links)
        if is_spatial(f):
            for name in _atom_names(f) & set(self.terms):
                if not is_spatial(self.terms[name]):
                    raise GstlError(f"{f}: term {name} is temporal, so it cannot be used "
                                    "inside P, C or N online")
        return f

    def _share(self, node: _Node, key: object | None = None) -> _Node:
        if key is not None and key in self._shared:
            return self._shared[key]
        if key is not None:
            self._shared[key] = node
        self._nodes.append(node)
        return node

    def _cond(self, want: tuple[bool, bool], p: _Node | None, q: _Node | None) -> _Cond:
        key = ("cond", want, id(p), id(q))
        return self._share(_Cond(want, p, q), key)  # type: ignore[return-value]

    def _compile(self, f: Formula) -> _Node:
        key = ("formula", f)
        if key in self._shared:
            return self._shared[key]
        if self.propositions is not None and isinstance(f, Atom):
            if f.name not in self.propositions:
                raise GstlError(f"{f.name} is not one of the monitor's propositions")
            leaf = _Leaf(len(self._leaves))
            self._leaves[f] = leaf
            return self._share(leaf, key)
        if self.propositions is not None and isinstance(f, Parent | Child | Neighbor | Empty):
            raise GstlError(f"{f}: a monitor over propositions has no boxes for P, C or N")
        if self.propositions is None and is_spatial(f):
            leaf = _Leaf(len(self._leaves))
            self._leaves[f] = leaf
            return self._share(leaf, key)
        if isinstance(f, Not):
            return self._share(_Not(self._compile(f.arg)), key)
        if isinstance(f, And | Or):
            return self._share(_Binary(self._compile(f.left), self._compile(f.right),
                                       isinstance(f, And)), key)
        if isinstance(f, Always | Eventually):
            a, b = self._window(f)
            return self._share(_Window(self._compile(f.arg), a, b, isinstance(f, Always)), key)
        if isinstance(f, Until):
            ops: list[_Operand] = []
            anchors: list[_Node] = []
            for op in f.operands:
                if isinstance(op, Always):
                    a, b = self._window(op)
                    ops.append(_Operand(self._compile(op.arg), a, b))
                    anchors.append(self._compile(op))
                else:
                    ops.append(_Operand(self._compile(op)))
            links: list[_Link] = []
            for k, link in enumerate(f.links):
                if link.interval is None:
                    raise GstlError(f"{f}: an until link without an interval looks arbitrarily "
                                    "far ahead, so it cannot be monitored online; give it a "
                                    "window")
                alpha, beta = bounds(link.interval)
                if alpha < 0:
                    raise GstlError(f"{f}: window [{alpha}, {beta}] reaches into the past; "
                                    "the online monitor needs bounds >= 0")
                node = _Link(self, ops[k], ops[k + 1], link.relation, alpha, beta)
                links.append(self._share(node))  # type: ignore[arg-type]
            return self._share(_Until(anchors, links), key)
        raise GstlError(f"{f}: not a formula the online monitor knows")

    @staticmethod
    def _window(f: Always | Eventually) -> tuple[int, int]:
        a, b = bounds(f.interval)
        if a < 0:
            raise GstlError(f"{f}: window [{a}, {b}] reaches into the past; the online monitor "
                            "needs bounds >= 0")
        return a, b


def _atom_names(f: Formula) -> set[str]:
    return {n.name for n in f.walk() if isinstance(n, Atom)}


__all__ = ["Frame", "OnlineMonitor", "Verdict"]
