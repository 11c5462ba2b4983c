"""A SAT model of the spatial check made into a scene, and the monitor's independent reading of it.

:func:`realize` turns basic Allen relations between every pair of intervals (one axis) into
whole-number endpoints: the relations fix the order of the endpoints, equal ones are merged and
the rest numbered along a longest path. :func:`witness_signal` makes the model a one-frame
:class:`~gstl.space.graph.SpatialSignal` (boxes from :func:`realize`, the neighbour edges the
model chose), so :class:`gstl.monitor.Monitor` can say whether each term really holds there.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np

from gstl.frames import FrameTable
from gstl.planning.closure import Closure
from gstl.space.allen import Allen, relation
from gstl.space.directions import relation3
from gstl.space.graph import ALLEN_CODES, SpatialSignal, build_signal


@cache
def endpoint_order(rel: Allen) -> tuple[int, int, int, int]:
    """Signs (−1, 0, 1) of xs−ys, xs−ye, xe−ys, xe−ye when x stands in ``rel`` to y, read off
    :func:`allen.relation` on small intervals."""
    for xs in range(12):
        for xe in range(xs + 1, 13):
            if relation((xs, xe), (4, 8)) is rel:
                return tuple(  # type: ignore[return-value]
                    (a > b) - (a < b) for a, b in ((xs, 4), (xs, 8), (xe, 4), (xe, 8)))
    raise AssertionError(f"no sample intervals for {rel}")


class Unrealizable(AssertionError):
    """The relations admit no intervals: the encoding let an inconsistent network through."""


def realize(n: int, rel: Mapping[tuple[int, int], Allen]) -> list[tuple[int, int]]:
    """Intervals ``[lo, hi]`` (lo < hi, whole numbers) with ``rel[u, v]`` of u to v for u < v."""
    points = 2 * n  # 2u: start of u, 2u+1: its end
    root = list(range(points))

    def find(p: int) -> int:
        while root[p] != p:
            root[p] = root[root[p]]
            p = root[p]
        return p

    less: list[tuple[int, int]] = [(2 * u, 2 * u + 1) for u in range(n)]
    for (u, v), r in rel.items():
        pairs = ((2 * u, 2 * v), (2 * u, 2 * v + 1), (2 * u + 1, 2 * v), (2 * u + 1, 2 * v + 1))
        for (p, q), sign in zip(pairs, endpoint_order(r), strict=True):
            if sign == 0:
                root[find(p)] = find(q)
            else:
                less.append((p, q) if sign < 0 else (q, p))
    after: dict[int, set[int]] = {}
    for p, q in less:
        a, b = find(p), find(q)
        if a == b:
            raise Unrealizable("an endpoint both equals and precedes another")
        after.setdefault(a, set()).add(b)
    rank: dict[int, int] = {}
    busy: set[int] = set()

    def level(p: int) -> int:  # longest chain of strictly smaller endpoints below p
        if p in rank:
            return rank[p]
        if p in busy:
            raise Unrealizable("the endpoint order has a cycle")
        busy.add(p)
        below = [level(q) + 1 for q, succ in after.items() if p in succ]
        busy.discard(p)
        rank[p] = max(below, default=0)
        return rank[p]

    out = [(level(find(2 * u)), level(find(2 * u + 1))) for u in range(n)]
    for (u, v), r in rel.items():
        if relation(out[u], out[v]) is not r:
            raise Unrealizable(f"intervals {out[u]}, {out[v]} do not stand in {r}")
    return out


@dataclass(frozen=True)
class Layout:
    """A scene of the closure: one box per instance and the neighbour pairs (k, l), k < l."""

    boxes: tuple[tuple[int, int, int, int, int, int], ...]
    neighbours: frozenset[tuple[int, int]]


def layout_from(closure: Closure, rel: Mapping[tuple[int, int, int], Allen],
                adj: Sequence[tuple[int, int]]) -> Layout:
    """Boxes realising ``rel[u, v, axis]`` (instance indices u < v) on every axis."""
    n = len(closure.instances)
    axes = [realize(n, {(u, v): r for (u, v, k), r in rel.items() if k == axis})
            for axis in range(3)]
    boxes = tuple((*axes[0][u], *axes[1][u], *axes[2][u]) for u in range(n))
    return Layout(boxes, frozenset(adj))  # type: ignore[arg-type]


def witness_signal(closure: Closure, layout: Layout) -> SpatialSignal:
    """The layout as a one-frame signal whose neighbour edges are exactly the layout's."""
    K = len(closure.instances)
    types = closure.node_types[closure.n_categories:]
    boxes = np.array([layout.boxes], dtype=float).reshape(1, K, 6)
    table = FrameTable(0, closure.instances, types, boxes, source="spatial witness")
    base = build_signal(table, closure.ontology, tol=0.0)
    pairs = sorted({p for k, l in layout.neighbours for p in ((k, l), (l, k))})
    edges = np.array([k * K + l for k, l in pairs], dtype=np.int64)
    codes = np.array([[ALLEN_CODES.index(r) for r in relation3(boxes[0, k], boxes[0, l])]
                      for k, l in pairs], dtype=np.int8).reshape(-1, 3)
    neighbour = np.zeros((1, K, K), dtype=bool)
    neighbour.reshape(-1)[edges] = True
    return dataclasses.replace(base, neighbour=neighbour, edges=edges, edge_relation=codes)
