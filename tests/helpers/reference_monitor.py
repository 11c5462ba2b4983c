"""A deliberately simple monitor that follows Definitions 1 and 3 literally.

Per frame it builds the graph from the frame table and the ontology with explicit loops, using
only :func:`gstl.space.allen.relation` (through ``relation3``) and the direction table; per node
and time it evaluates formulas recursively. It is slow on purpose and shares nothing with
:mod:`gstl.monitor` or :mod:`gstl.space.graph` except the reading documented there.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import lru_cache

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
)
from gstl.ontology import Ontology
from gstl.space.allen import Allen
from gstl.space.directions import admits, box_distance, relation3

PATTERNS = {  # (φ, ψ) wanted before W, throughout W, after W
    Allen.BEFORE: ((1, 0), (0, 0), (0, 1)),
    Allen.OVERLAPS: ((1, 0), (1, 1), (0, 1)),
    Allen.DURING: ((0, 1), (1, 1), (0, 1)),
    Allen.EQUAL: ((0, 0), (1, 1), (0, 0)),
    Allen.STARTS: ((0, 0), (1, 1), (0, 1)),
    Allen.FINISHES: ((0, 1), (1, 1), (0, 0)),
    Allen.MEETS: ((1, 0), (1, 1), (0, 1)),
}


class ReferenceMonitor:
    def __init__(self, table: FrameTable, ontology: Ontology, eps: float, tol: float,
                 props: Mapping[str, list[bool]] | None = None) -> None:
        self.table, self.ontology, self.eps, self.tol = table, ontology, eps, tol
        self.props = dict(props or {})
        self.T = table.n_frames
        inner = set(ontology.parent.values())
        self.categories = sorted(inner)
        self.graphs = [self._graph(t) for t in range(self.T)]
        self.eval = lru_cache(maxsize=None)(self._eval)

    # Definition 1, one frame at a time ------------------------------------------------------

    def _graph(self, t: int):
        nodes: dict[str, str] = {c: c for c in self.categories}  # node id -> type
        boxes = {}
        for k, obj in enumerate(self.table.objects):
            box = [float(v) for v in self.table.boxes[t, k]]
            if not math.isnan(box[0]):
                nodes[obj] = self.table.types[k]
                boxes[obj] = box
        parent = {v: self.ontology.parent[typ] for v, typ in nodes.items()
                  if typ in self.ontology.parent}
        neighbours = {v: [] for v in nodes}
        for v in boxes:
            for u in boxes:
                same_layer = self.ontology.depth(nodes[v]) == self.ontology.depth(nodes[u])
                if v != u and same_layer and box_distance(boxes[v], boxes[u]) < self.eps:
                    neighbours[v].append((u, relation3(boxes[v], boxes[u], self.tol)))
        return nodes, parent, neighbours

    # Definition 3 ---------------------------------------------------------------------------

    def holds(self, formula: Formula, t: int) -> bool:
        return self.eval(formula, self.ontology.root, t)

    def _eval(self, f: Formula, v: str, t: int) -> bool:
        nodes, parent, neighbours = self.graphs[t]
        if v not in nodes:
            return False
        if isinstance(f, Atom):
            if f.name in self.props:
                return bool(self.props[f.name][t])
            return self.ontology.is_a(nodes[v], f.name)
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return not self.eval(f.arg, v, t)
        if isinstance(f, And):
            return self.eval(f.left, v, t) and self.eval(f.right, v, t)
        if isinstance(f, Or):
            return self.eval(f.left, v, t) or self.eval(f.right, v, t)
        if isinstance(f, Parent):
            related = [parent[v]] if v in parent else []
            return self._quantify(f.scope, related, f.arg, t)
        if isinstance(f, Child):
            related = [c for c in nodes if parent.get(c) == v]
            return self._quantify(f.scope, related, f.arg, t)
        if isinstance(f, Neighbor):
            related = [u for u, rel in neighbours[v] if admits(f.direction.relations, rel)]
            if isinstance(f.arg, Empty):
                if isinstance(f.scope, NodeSet):
                    related = [u for u in related if u in f.scope.nodes]
                return not related
            return self._quantify(f.scope, related, f.arg, t)
        # temporal operators: only at the root
        if isinstance(f, Always):
            a, b = int(f.interval.lo.value()), int(f.interval.hi.value())
            return all(0 <= s < self.T and self.eval(f.arg, v, s)
                       for s in range(t + a, t + b + 1))
        if isinstance(f, Eventually):
            a, b = int(f.interval.lo.value()), int(f.interval.hi.value())
            return any(0 <= s < self.T and self.eval(f.arg, v, s)
                       for s in range(t + a, t + b + 1))
        if isinstance(f, Until):
            for op in f.operands:
                if isinstance(op, Always) and not self.eval(op, v, t):
                    return False
            return all(self._link(f.operands[k], link, f.operands[k + 1], v, t)
                       for k, link in enumerate(f.links))
        raise TypeError(f)

    def _quantify(self, scope, related: list[str], arg: Formula, t: int) -> bool:
        if scope is Quant.EXISTS:
            return any(self.eval(arg, u, t) for u in related)
        if scope is Quant.FORALL:
            return all(self.eval(arg, u, t) for u in related)
        return all(self.eval(arg, u, t) for u in related if u in scope.nodes)

    # the Allen-until ------------------------------------------------------------------------

    def _value(self, op: Formula, v: str, s: int, t: int) -> bool:
        """The operand at time s when the until is evaluated at t (anchored □ restricted)."""
        if isinstance(op, Always):
            a, b = int(op.interval.lo.value()), int(op.interval.hi.value())
            return t + a <= s <= t + b and self.eval(op.arg, v, s)
        return self.eval(op, v, s)

    def _link(self, phi: Formula, link, psi: Formula, v: str, t: int) -> bool:
        rel = link.relation
        if rel not in PATTERNS:
            rel, phi, psi = rel.converse, psi, phi
        before, block, after = PATTERNS[rel]

        def cond(want, s: int) -> bool:
            if not 0 <= s < self.T:
                return False
            return (self._value(phi, v, s, t), self._value(psi, v, s, t)) == tuple(
                map(bool, want))

        def window(lo: int, hi: int) -> bool:
            if rel is Allen.BEFORE:  # W = [φ's last point, ψ's first point]
                return (lo < hi and cond(before, lo) and cond(after, hi)
                        and all(cond(block, s) for s in range(lo + 1, hi)))
            if rel is Allen.MEETS:
                return any(cond(before, w - 1) and cond(block, w) and cond(after, w + 1)
                           for w in range(lo, hi + 1))
            return (cond(before, lo - 1) and all(cond(block, s) for s in range(lo, hi + 1))
                    and cond(after, hi + 1))

        if link.interval is not None:
            a, b = int(link.interval.lo.value()), int(link.interval.hi.value())
            return window(t + a, t + b)
        if rel is Allen.MEETS:
            return any(window(lo, lo) for lo in range(t, self.T))
        return any(window(lo, hi) for lo in range(t, self.T) for hi in range(lo, self.T))
