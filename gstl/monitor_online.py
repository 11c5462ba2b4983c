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

Why it is cheap. Spatial terms look at one frame only, so each block of frames is turned into a
:class:`~gstl.space.graph.SpatialSignal` and the maximal spatial subformulas are evaluated there
by the offline monitor (vectorised over the block); a single frame (a :data:`Frame` mapping or a
one-frame table) is evaluated in plain Python instead, which is cheaper than numpy for a few
nodes. Feed blocks when frames arrive in bunches: verdicts are the same, the cost per frame is
lower (see tests/benchmarks/bench_watch.py). The temporal operators are then advanced one
frame at a time: every subformula keeps a ring buffer of its last values with, per time, the
start of the run of equal values ending there, so "φ throughout [x, y]" is one lookup. A node
whose horizon is h emits the value at time n − h when frame n arrives. Memory and work per
frame depend on the windows of the formulas, never on the length of the recording.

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
from gstl.space.directions import admits, box_distance, relation3
from gstl.space.graph import DEFAULT_EPS, DEFAULT_TOL, build_signal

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
        cap = self.cap
        if s > 0 and self.values[(s - 1) % cap] == value:
            self.runs[s % cap] = self.runs[(s - 1) % cap]
        else:
            self.runs[s % cap] = s
        self.values[s % cap] = value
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
        return bool(self.current[t - self.offset])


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
        s = self.arg.stream
        if self.always:
            return s.throughout(True, t + self.a, t + self.b)
        return not s.throughout(False, t + self.a, t + self.b)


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
        if not (self._at(self.before_w, t, alpha - 1) and self._at(self.after_w, t, beta + 1)):
            return False
        return all(cond.stream.throughout(True, t + j0, t + j1)
                   for cond, j0, j1 in self.segments)


class _Until(_Node):
    def __init__(self, anchors: list[_Node], links: list[_Link]) -> None:
        self.anchors, self.links = anchors, links
        self.stream = _Stream(max(n.stream.horizon for n in [*anchors, *links]))

    def inputs(self) -> list[tuple[_Node, int]]:
        return [(n, 0) for n in [*self.anchors, *self.links]]

    def step(self, t: int) -> bool:
        return (all(n.stream.at(t) for n in self.anchors)
                and all(n.stream.at(t) for n in self.links))


# --------------------------------------------------------------------------- one frame


class _OneFrame:
    """Spatial terms at the root of one frame's graph (Definition 1 and 3 as in gstl.monitor),
    in plain Python: for a single frame the numpy arrays of a SpatialSignal cost more than the
    few nodes do. Tested against the offline monitor (the block path) frame by frame."""

    def __init__(self, ontology: Ontology, boxes: Mapping[str, tuple[str, Sequence[float]]],
                 eps: float, tol: float, terms: Mapping[str, Formula]) -> None:
        self.ontology, self.terms = ontology, terms
        inner = set(ontology.parent.values())
        self.type = {c: c for c in inner}
        for obj, (typ, _) in boxes.items():
            self.type[obj] = typ
        self.children: dict[str, list[str]] = {v: [] for v in self.type}
        for v, typ in self.type.items():
            if typ in ontology.parent:
                self.children[ontology.parent[typ]].append(v)
        self.neighbours: dict[str, list[tuple[str, tuple]]] = {v: [] for v in self.type}
        objs = sorted(boxes)
        depth = {obj: ontology.depth(boxes[obj][0]) for obj in objs}
        for i, v in enumerate(objs):
            for u in objs[i + 1:]:
                if depth[v] != depth[u]:
                    continue
                a, b = boxes[v][1], boxes[u][1]
                if box_distance(a, b) < eps:
                    self.neighbours[v].append((u, relation3(a, b, tol)))
                    self.neighbours[u].append((v, relation3(b, a, tol)))
        #: keyed by the term object's id: hashing a frozen formula walks all of it, and the
        #: terms outlive this one-frame evaluator
        self.memo: dict[tuple[int, str], bool] = {}
        self.expanding: set[str] = set()

    def holds(self, f: Formula, v: str) -> bool:
        key = (id(f), v)
        got = self.memo.get(key)
        if got is None:
            got = self.memo[key] = self._eval(f, v)
        return got

    def _eval(self, f: Formula, v: str) -> bool:
        if isinstance(f, Atom):
            if f.name in self.terms:
                if f.name in self.expanding:
                    raise GstlError(f"term {f.name} is defined through itself")
                self.expanding.add(f.name)
                try:
                    return self.holds(self.terms[f.name], v)
                finally:
                    self.expanding.discard(f.name)
            if f.name not in self.ontology.names:
                known = sorted(self.ontology.names | set(self.terms))
                raise GstlError(f"unknown atomic predicate {f.name!r} (expected one of "
                                f"{', '.join(known)})")
            return self.ontology.is_a(self.type[v], f.name)
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return not self.holds(f.arg, v)
        if isinstance(f, And):
            return self.holds(f.left, v) and self.holds(f.right, v)
        if isinstance(f, Or):
            return self.holds(f.left, v) or self.holds(f.right, v)
        if isinstance(f, Parent | Child):
            if isinstance(f, Child):
                related = self.children[v]
            else:
                typ = self.type[v]
                related = [self.ontology.parent[typ]] if typ in self.ontology.parent else []
            return self._quantify(f.scope, related, f.arg)
        if isinstance(f, Neighbor):
            direction = f.direction.relations
            related = [u for u, rel in self.neighbours[v] if admits(direction, rel)]
            if isinstance(f.arg, Empty):
                if isinstance(f.scope, NodeSet):
                    related = [u for u in related if u in f.scope.nodes]
                return not related
            return self._quantify(f.scope, related, f.arg)
        raise GstlError(f"{f} is not a spatial term: temporal operators cannot appear inside "
                        "P, C or N")

    def _quantify(self, scope: object, related: list[str], arg: Formula) -> bool:
        if scope is Quant.EXISTS:
            return any(self.holds(arg, u) for u in related)
        if isinstance(scope, NodeSet):
            related = [u for u in related if u in scope.nodes]
        return all(self.holds(arg, u) for u in related)


# --------------------------------------------------------------------------- the monitor


class OnlineMonitor:
    """Monitors named formulas on frames fed one block at a time (see the module docstring).

    ``terms`` binds atom names to formulas (named terms such as ``s1``); they are expanded
    before compiling, so temporal terms become part of the formula.
    """

    def __init__(self, ontology: Ontology, formulas: Mapping[str, Formula],
                 eps: float = DEFAULT_EPS, tol: float = DEFAULT_TOL,
                 terms: Mapping[str, Formula] | None = None) -> None:
        self.ontology, self.eps, self.tol = ontology, eps, tol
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
        self._terms = list(self._leaves)
        self.n_frames = 0

    @property
    def horizons(self) -> dict[str, int]:
        """Per formula, how many frames after t its verdict at t waits for."""
        return {name: node.stream.horizon for name, node in self.roots.items()}

    # ------------------------------------------------------------------ feeding frames

    def update(self, frames: FrameTable | Frame) -> list[Verdict]:
        """Consume the next frame(s) and return the verdicts they decide, by time then name."""
        if isinstance(frames, FrameTable) and frames.n_frames != 1:
            n = frames.n_frames
            if n == 0:
                return []
            signal = build_signal(frames, self.ontology, eps=self.eps, tol=self.tol)
            offline = Monitor(signal, self._spatial_terms)
            for term, leaf in self._leaves.items():
                leaf.current = offline.holds(term).tolist()
                leaf.offset = self.n_frames
        else:
            n = 1
            one = _OneFrame(self.ontology, self._frame(frames), self.eps, self.tol,
                            self._spatial_terms)
            root = self.ontology.root
            for term, leaf in self._leaves.items():
                leaf.current = [one.holds(term, root)]
                leaf.offset = self.n_frames
        out: list[Verdict] = []
        roots = list(self.roots.items())
        nodes = self._nodes
        for frame in range(self.n_frames, self.n_frames + n):
            for node in nodes:
                t = frame - node.stream.horizon
                if t >= 0:
                    node.stream.push(node.step(t))
            for name, root in roots:
                t = frame - root.stream.horizon
                if t >= 0:
                    out.append(Verdict(name, t, root.stream.at(t)))
        self.n_frames += n
        return out

    def _frame(self, frames: FrameTable | Frame) -> dict[str, tuple[str, tuple[float, ...]]]:
        """One frame as object → (type, box), checked as build_signal checks a table."""
        if isinstance(frames, FrameTable):
            present = ~np.isnan(frames.boxes[0, :, 0])
            frame = {obj: (typ, tuple(map(float, frames.boxes[0, k])))
                     for k, (obj, typ) in enumerate(zip(frames.objects, frames.types,
                                                        strict=True)) if present[k]}
            source = frames.source
        else:
            frame, source = {}, "frame"
            for obj, (typ, box) in frames.items():
                values = tuple(map(float, box))
                if len(values) != 6 or any(np.isnan(values)):
                    raise GstlError(f"object {obj}: expected a box x0,x1,y0,y1,z0,z1, got "
                                    f"{box!r}", file=source)
                frame[obj] = (typ, values)
        names, inner = self.ontology.names, set(self.ontology.parent.values())
        for obj, (typ, _) in frame.items():
            if typ not in names or typ in inner:
                raise GstlError(f"object {obj} has type {typ!r}, which is not a leaf type of "
                                f"the ontology", file=source)
            if obj in names:
                raise GstlError(f"object id {obj} clashes with an ontology name", file=source)
        return frame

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
        if is_spatial(f):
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
