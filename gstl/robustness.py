"""Quantitative robustness of GSTL formulas: a signed margin in metres, as STL robustness is.

ρ(φ, t) > 0 means φ holds at t and keeps holding however every box is *moved* (translated, by
a vector shorter than ρ each); ρ < 0 means φ does not hold and no such move makes it hold.
|ρ| is a lower bound on the move that flips the verdict, not always the least one; ρ = 0 says
nothing. ±∞: no move flips it (a type, a node that is not seen, a window leaving the signal).

Derivation for the spatial terms. Two box relations depend on positions (gstl.space.graph):

* *neighbours*: ``box_distance(v, u) < ε``. Translating each box by less than r changes the
  distance by less than 2r (the distance between sets is 1-Lipschitz in either translation), so
  the verdict stays for r ≤ |ε − d| / 2.
* *direction*: ``relation3(v, u, δ)`` admitted by the direction table (gstl.space.directions).
  Per axis the Allen relation is a function of the four endpoint comparisons of
  :func:`gstl.space.allen.relation` (p vs q: equal when |p − q| ≤ δ, else < or >). Translating
  the two boxes shifts all four differences p − q by one amount s on that axis, |s| below twice
  the move, so the relation is a function of s, constant between the shifts where a difference
  reaches ±δ. The axis's margin is half the least |s| at which the relation leaves (or enters)
  the axis's set — a change inside the set (b to m for "left") keeps the term; an axis
  admitting all 13 relations (``<*,*,*>``) cannot flip (+∞). (:func:`comparison_slack`, the
  distance of one comparison to its change, is the finer unit; the least of the four slacks
  is a lower bound on the axis margin.)
* v stands in the direction to a neighbour u: min of the neighbour margin and the three axes'.

Then, as in STL: ¬ negates, ∧ is min, ∨ is max; ∃ over candidates u is the max of
min(pair, τ(u)); ∀ (and a node set A, read as Definition 3 does) is the min of max(−pair, τ(u));
``N empty`` is −(max over candidates of pair); P and C relate fixed nodes (parthood does not
depend on boxes), so they are plain max/min. The candidates of N are the seen instances of v's
layer other than v. Temporal operators: □ is the min over its window, ◇ the max, the
Allen-until the max over windows of the min of its conditions (one per frame of the pattern in
:data:`gstl.monitor.UNTIL_PATTERNS`), a condition (want_φ, want_ψ) being min(±ρφ, ±ρψ). Times
outside the signal and the masked part of an anchored operand are false: −∞ (+∞ where false is
wanted).

Links without an interval cost O(T²) (O(T³) with anchored operands); the rest O(T·W).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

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
    UntilLink,
    is_spatial,
    parameters,
)
from gstl.monitor import UNTIL_PATTERNS, bounds
from gstl.space.allen import ALL, Allen, relation
from gstl.space.directions import box_distance
from gstl.space.graph import ALLEN_CODES, SpatialSignal, _sign_table, build_signal

INF = math.inf


def comparison_slack(p: float, q: float, tol: float) -> float:
    """How far p − q may move before ``allen``'s comparison of p and q changes outcome."""
    d = p - q
    if abs(d) <= tol:
        return tol - abs(d)
    return abs(d) - tol


def axis_margin(a: tuple[float, float], b: tuple[float, float], allowed: frozenset[Allen],
                tol: float) -> float:
    """Signed margin (metres of move per box) of ``relation(a, b, tol) ∈ allowed``.

    Translating the two boxes shifts a's extent against b's by one δ on this axis (|δ| below
    twice the move), so the relation is a function of δ: constant between the shifts where an
    endpoint difference reaches ±tol, and read off the four comparisons there. The margin is
    half the least |δ| at which membership in ``allowed`` changes (a change of relation inside
    ``allowed``, e.g. b to m for "left", does not count)."""
    if allowed == ALL:
        return INF
    diffs = [x - y for x in a for y in b]  # ss, se, es, ee: as allen.relation compares
    holds = relation(a, b, tol) in allowed
    cuts = sorted({side * tol - d for d in diffs for side in (-1.0, 1.0)})

    def changes(probe: float) -> bool:
        return (_shifted_relation(diffs, probe, tol, a, b) in allowed) != holds

    best = INF
    # outwards from δ = 0 on each side: each cut (a comparison exactly at ±tol), then the
    # stretch beyond it; the first change of membership is the nearest (at δ = 0 itself the
    # membership is the current one, but the stretch next to it may differ)
    up = [c for c in cuts if c >= 0]
    for k, c in enumerate(up):
        after = (c + up[k + 1]) / 2 if k + 1 < len(up) else c + 1.0
        if (c > 0 and changes(c)) or changes(after):
            best = c
            break
    down = [c for c in reversed(cuts) if c <= 0]
    for k, c in enumerate(down):
        if -c >= best:
            break
        beyond = (c + down[k + 1]) / 2 if k + 1 < len(down) else c - 1.0
        if (c < 0 and changes(c)) or changes(beyond):
            best = -c
            break
    return best / 2 if holds else -best / 2


def _shifted_relation(diffs: list[float], delta: float, tol: float, a, b) -> Allen:  # noqa: ANN001
    """``relation`` of a shifted by δ against b, from the four comparison outcomes (a
    difference within rounding of ±tol counts as at the boundary, i.e. equal)."""
    key = 0
    for d, weight in zip(diffs, (27, 9, 3, 1), strict=True):
        v = d + delta
        if abs(v) <= tol or abs(abs(v) - tol) <= 1e-12 * max(1.0, abs(v)):
            sign = 0
        else:
            sign = 1 if v < 0 else 2
        key += sign * weight
    code = int(_sign_table()[key])
    if code >= 0:
        return ALLEN_CODES[code]
    return relation((a[0] + delta, a[1] + delta), b, tol)


class Robustness:
    """Robustness of formulas on a :class:`SpatialSignal` (same node reading as the monitor)."""

    def __init__(self, signal: SpatialSignal) -> None:
        self.signal = signal
        self.T = signal.n_frames
        self.c = signal.n_categories
        self.boxes = signal.table.boxes
        self._cache: dict[Formula, np.ndarray] = {}
        self._pairs: dict[object, dict[tuple[int, int, int], float]] = {}

    # ------------------------------------------------------------------ spatial terms

    def spatial(self, term: Formula) -> np.ndarray:
        """``(T, N)`` float: the term's margin at every frame and node."""
        if not is_spatial(term):
            raise GstlError(f"{term} is not a spatial term")
        got = self._cache.get(term)
        if got is None:
            got = self._cache[term] = self._spatial(term)
        return got

    def _spatial(self, f: Formula) -> np.ndarray:
        sig = self.signal
        present = sig.present
        out = np.full(present.shape, -INF)
        if isinstance(f, Atom):
            if f.name not in sig.ontology.names:
                raise GstlError(f"unknown atomic predicate {f.name!r} (robustness knows only "
                                "the ontology's names)")
            value = np.where(sig.is_a(f.name), INF, -INF)
            out[:] = value[None, :]
        elif isinstance(f, Empty):
            pass
        elif isinstance(f, Not):
            out = -self.spatial(f.arg)
        elif isinstance(f, And):
            out = np.minimum(self.spatial(f.left), self.spatial(f.right))
        elif isinstance(f, Or):
            out = np.maximum(self.spatial(f.left), self.spatial(f.right))
        elif isinstance(f, Parent | Child):
            out = self._parthood(f)
        elif isinstance(f, Neighbor):
            out = self._neighbour(f)
        return np.where(present, out, -INF)

    def _scope_ok(self, scope: object, node: int) -> bool:
        return not isinstance(scope, NodeSet) or self.signal.nodes[node] in scope.nodes

    def _parthood(self, f: Parent | Child) -> np.ndarray:
        sig = self.signal
        x = self.spatial(f.arg)
        out = np.empty(sig.present.shape)
        parent = sig.parent
        for v in range(sig.n_nodes):
            if isinstance(f, Child):
                related = [u for u in range(sig.n_nodes) if parent[u] == v]
            else:
                related = [int(parent[v])] if parent[v] >= 0 else []
            related = [u for u in related if self._scope_ok(f.scope, u)]
            for t in range(self.T):
                vals = [x[t, u] for u in related if sig.present[t, u]]
                if f.scope is Quant.EXISTS:
                    out[t, v] = max(vals, default=-INF)
                else:
                    out[t, v] = min(vals, default=INF)
        return out

    def pair_margin(self, t: int, k: int, l: int, direction) -> float:  # noqa: ANN001
        """Instance k neighbours instance l and stands in ``direction`` to it, at frame t."""
        a, b = self.boxes[t, k], self.boxes[t, l]
        gap = (self.signal.eps - box_distance(a, b)) / 2
        out = gap
        for axis, allowed in enumerate(direction):
            ia = (float(a[2 * axis]), float(a[2 * axis + 1]))
            ib = (float(b[2 * axis]), float(b[2 * axis + 1]))
            out = min(out, axis_margin(ia, ib, allowed, self.signal.tol))
        return out

    def _neighbour(self, f: Neighbor) -> np.ndarray:
        sig = self.signal
        c, K = self.c, sig.n_nodes - self.c
        direction = f.direction.relations
        empty = isinstance(f.arg, Empty)
        x = None if empty else self.spatial(f.arg)
        out = np.empty(sig.present.shape)
        exists = f.scope is Quant.EXISTS and not empty
        out[:, :c] = INF if not exists else -INF  # categories have no neighbours
        layer = sig.layer
        for t in range(self.T):
            for k in range(K):
                vals = []
                for l in range(K):
                    u = c + l
                    if (l == k or not sig.present[t, u] or not sig.present[t, c + k]
                            or layer[u] != layer[c + k] or not self._scope_ok(f.scope, u)):
                        continue
                    if not empty and x[t, u] == (-INF if exists else INF):
                        continue  # τ decides this candidate whatever the boxes (the default)
                    pair = self.pair_margin(t, k, l, direction)
                    if empty:
                        vals.append(-pair)
                    elif exists:
                        vals.append(min(pair, x[t, u]))
                    else:
                        vals.append(max(-pair, x[t, u]))
                if exists:
                    out[t, c + k] = max(vals, default=-INF)
                else:
                    out[t, c + k] = min(vals, default=INF)
        return out

    # ------------------------------------------------------------------ formulas

    def robustness(self, formula: Formula) -> np.ndarray:
        """``(T,)`` float: the formula's margin at the root over time."""
        params = parameters(formula)
        if params:
            raise GstlError(f"instantiate parameters first: {', '.join(sorted(params))}")
        return self._tm(formula)

    def _tm(self, f: Formula) -> np.ndarray:
        if is_spatial(f):
            return self.spatial(f)[:, self.signal.root]
        if isinstance(f, Not):
            return -self._tm(f.arg)
        if isinstance(f, And):
            return np.minimum(self._tm(f.left), self._tm(f.right))
        if isinstance(f, Or):
            return np.maximum(self._tm(f.left), self._tm(f.right))
        if isinstance(f, Always | Eventually):
            a, b = bounds(f.interval)
            x = self._tm(f.arg)
            out = np.full(self.T, -INF)
            for t in range(self.T):
                lo, hi = t + a, t + b
                if isinstance(f, Always):
                    if lo >= 0 and hi <= self.T - 1:
                        out[t] = x[lo:hi + 1].min()
                else:
                    lo, hi = max(lo, 0), min(hi, self.T - 1)
                    if lo <= hi:
                        out[t] = x[lo:hi + 1].max()
            return out
        if isinstance(f, Until):
            return self._until(f)
        raise GstlError(f"{f}: not a formula robustness knows")

    def _until(self, f: Until) -> np.ndarray:
        ops = []
        out = np.full(self.T, INF)
        for op in f.operands:
            if isinstance(op, Always):
                a, b = bounds(op.interval)
                ops.append((self._tm(op.arg), a, b))
                out = np.minimum(out, self._tm(op))
            else:
                ops.append((self._tm(op), None, None))
        for k, link in enumerate(f.links):
            out = np.minimum(out, self._link(ops[k], link, ops[k + 1]))
        return out

    def _link(self, phi, link: UntilLink, psi) -> np.ndarray:  # noqa: ANN001
        rel = link.relation
        if rel not in UNTIL_PATTERNS:
            rel, phi, psi = rel.converse, psi, phi
        before, block, after = UNTIL_PATTERNS[rel]
        T = self.T

        def signal_at(op, t: int) -> np.ndarray:  # noqa: ANN001
            x, a, b = op
            if a is None:
                return x
            idx = np.arange(T)
            return np.where((idx >= t + a) & (idx <= t + b), x, -INF)

        def cond(want, p: np.ndarray, q: np.ndarray) -> np.ndarray:  # noqa: ANN001
            return np.minimum(p if want[0] else -p, q if want[1] else -q)

        def at(arr: np.ndarray, s: int) -> float:
            return float(arr[s]) if 0 <= s < T else -INF

        def block_min(arr: np.ndarray, lo: int, hi: int) -> float:
            if lo > hi:
                return INF
            if lo < 0 or hi > T - 1:
                return -INF
            return float(arr[lo:hi + 1].min())

        def windows(bf: np.ndarray, kf: np.ndarray, af: np.ndarray, lo: int, hi: int) -> float:
            """The pattern on window [lo, hi] (b: [φ's last, ψ's first]; m: some meeting w)."""
            if rel is Allen.BEFORE:
                if lo >= hi:
                    return -INF
                return min(at(bf, lo), block_min(kf, lo + 1, hi - 1), at(af, hi))
            if rel is Allen.MEETS:
                return max((min(at(bf, w - 1), at(kf, w), at(af, w + 1))
                            for w in range(lo, hi + 1)), default=-INF)
            return min(at(bf, lo - 1), block_min(kf, lo, hi), at(af, hi + 1))

        out = np.full(T, -INF)
        anchored = phi[1] is not None or psi[1] is not None
        conds = None
        for t in range(T):
            if conds is None or anchored:
                p, q = signal_at(phi, t), signal_at(psi, t)
                conds = (cond(before, p, q), cond(block, p, q), cond(after, p, q))
            if link.interval is not None:
                a, b = bounds(link.interval)
                out[t] = windows(*conds, t + a, t + b)
            elif anchored or t == 0:
                starts = []  # per first point lo >= t, the best window starting there
                for lo in range(t, T):
                    his = range(lo, T if rel is not Allen.MEETS else lo + 1)
                    starts.append(max(windows(*conds, lo, hi) for hi in his))
                if anchored:
                    out[t] = max(starts)
                else:  # the operands do not depend on t: suffix maxima of the same starts
                    out[:] = np.maximum.accumulate(np.array(starts)[::-1])[::-1]
                    break
        return out


#: Moving every box coordinate by at most Δ changes a spatial term's margin by at most
#: ``LIPSCHITZ``·Δ: a pair's distance margin (ε − d)/2 by √3·Δ (each axis gap by 2Δ, their norm
#: by 2√3·Δ), an endpoint comparison's slack/2 by Δ (its sign flips only where the slack is 0),
#: and ¬, min, max (∧, ∨, the quantifiers over a fixed set of seen nodes) keep the constant.
LIPSCHITZ = math.sqrt(3)


class FrameMargins:
    """Margins of spatial terms at the root, one frame after another, for early warnings.

    A term's margin is computed (:class:`Robustness` on the one-frame signal) unless it is known
    to lie on the same side of ``floor`` as when it was last computed, with the same objects
    seen: when no box it depends on changed at all, or when (i) its directions are the named
    ones (left … top, any: per axis "shares more than a point", "before or meets", or its
    mirror, or anything), (ii) those boxes are wider than 2δ on every axis, then and now, and
    (iii) no coordinate moved by more than Δ with |ρ − floor| > :data:`LIPSCHITZ`·Δ. Under (i)
    and (ii) an axis's membership is decided by the two comparisons of one box's end against
    the other's start (meets needs the other two to be "less", which width > 2δ gives), so the
    margin moves by at most Δ per axis even when boxes change size, and the distance margin by
    √3·Δ. Thin boxes (a plate 2 cm high with δ = 1 cm) are recomputed whenever they move.

    The boxes a term depends on: for a mined relation term ``C²∃(A ∧ N∃^dir B)`` (A, B
    ontology names) only the objects that are A or B (at any other node the conjunction, or the
    neighbour's τ, is −∞, so its boxes never reach the max), and it is computed on them alone;
    for every other term, all objects.
    """

    def __init__(self, ontology, eps: float, tol: float,  # noqa: ANN001
                 terms: Mapping[str, Formula]) -> None:
        self.ontology, self.eps, self.tol, self.terms = ontology, eps, tol, terms
        self._cache: dict[str, tuple[object, np.ndarray, float]] = {}
        self._rows: dict[tuple[str, tuple[str, ...]], np.ndarray] = {}
        self._named = {name: all(n.direction.name is not None for n in f.walk()
                                 if isinstance(n, Neighbor)) for name, f in terms.items()}
        self.computed = 0  # margins computed (the rest were known to stay on their side)

    def _relevant(self, name: str, types: tuple[str, ...]) -> np.ndarray:
        """Bool per object of the table: its box can change the term's margin."""
        got = self._rows.get((name, types))
        if got is None:
            names = _relation_names(self.terms[name])
            got = np.array([names is None or any(self.ontology.is_a(t, n) for n in names)
                            for t in types], dtype=bool)
            self._rows[name, types] = got
        return got

    def _wide(self, boxes: np.ndarray) -> bool:
        return bool((boxes[:, 1::2] - boxes[:, 0::2] > 2 * self.tol).all())

    def margins(self, frame: FrameTable, names: Iterable[str], floor: float) -> dict[str, float]:
        """Per term of ``names``, its margin at this one-frame table, or the last computed one
        when that is known to lie on the same side of ``floor`` as the current margin."""
        boxes = frame.boxes[0]
        present = ~np.isnan(boxes[:, 0])
        key = (frame.objects, frame.types, present.tobytes())
        out: dict[str, float] = {}
        robust = None
        for name in names:
            rows = present & self._relevant(name, frame.types)
            seen = boxes[rows]
            cached = self._cache.get(name)
            if cached is not None and cached[0] == key:
                _, ref, rho = cached
                moved = float(np.abs(seen - ref).max()) if len(seen) else 0.0
                if moved == 0 or (self._named[name] and self._wide(seen) and self._wide(ref)
                                  and abs(rho - floor) > LIPSCHITZ * moved + 1e-12):
                    out[name] = rho
                    continue
            self.computed += 1
            if rows.all():
                if robust is None:
                    robust = Robustness(build_signal(frame, self.ontology, self.eps,
                                                     self.tol))
                rho = float(robust.robustness(self.terms[name])[0])
            elif not rows.any():
                rho = -INF  # none of the objects it relates is seen
            else:
                keep = np.flatnonzero(rows)
                part = FrameTable(frame.first_frame, tuple(frame.objects[k] for k in keep),
                                  tuple(frame.types[k] for k in keep), boxes[keep][None])
                signal = build_signal(part, self.ontology, self.eps, self.tol)
                rho = float(Robustness(signal).robustness(self.terms[name])[0])
            self._cache[name] = (key, seen.copy(), rho)
            out[name] = rho
        return out


def _relation_names(term: Formula) -> frozenset[str] | None:
    """A and B of ``C²∃(A ∧ N∃^dir B)`` (both atoms); None for any other term."""
    inner = term
    for _ in range(2):
        if not (isinstance(inner, Child) and inner.scope is Quant.EXISTS):
            return None
        inner = inner.arg
    if isinstance(inner, And) and isinstance(inner.left, Atom) \
            and isinstance(inner.right, Neighbor) and inner.right.scope is Quant.EXISTS \
            and isinstance(inner.right.arg, Atom):
        return frozenset({inner.left.name, inner.right.arg.name})
    return None


def robustness(signal: SpatialSignal, formula: Formula) -> np.ndarray:
    """Shorthand: the formula's margin at the root over time, in the table's units."""
    return Robustness(signal).robustness(formula)


__all__ = ["LIPSCHITZ", "FrameMargins", "Robustness", "axis_margin", "comparison_slack",
           "robustness"]
