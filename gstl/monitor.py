"""The qualitative semantics of GSTL (Definition 3) on a spatial-temporal signal, vectorised.

``Monitor(signal)`` evaluates formulas over every frame at once with numpy:
:meth:`Monitor.spatial` gives a spatial term's truth at every node and frame, ``(T, N)``;
:meth:`Monitor.holds` gives a formula's truth at the root node over time, ``(T,)``;
:func:`intervals` turns a Boolean array into its maximal runs. The cost is linear in the number of
frames for every operator except the two fallbacks named below.

The project's reading of Definition 3 (decided here or in the design brief):

* **Nodes that do not exist** at a frame (an object not seen) satisfy nothing, not even ``¬μ``;
  the spatial operators only range over nodes that exist.
* **Atoms.** μ holds at v when v's type, or a category above it, is μ (``cup_1`` satisfies
  ``cup`` and ``tool``; the ``tool`` node satisfies ``tool``). ``empty`` holds nowhere. Names that
  are neither in the ontology nor bound through ``Monitor(signal, terms=…)`` are errors.
* **Quantifiers.** ∃: some related node satisfies τ; ∀: every related node does (vacuously true
  when there is none); a node set A: every related node whose id is in A does (Definition 3
  read literally, so vacuous too).
* **Neighbour order.** ``N^⟨Rx,Ry,Rz⟩`` relates v to the neighbours u such that *v stands in
  (Rx,Ry,Rz) to u* ("cup & N_E^top plate" = the cup is on the plate), as the design brief and the
  paper's examples read it; the formal clause of Definition 3 writes the order the other way.
* **``N_A^dir empty``** holds at v iff v has no neighbour u (in A, for a node set) with v dir u,
  whatever the quantifier. With the neighbour order above, the paper's
  s4 = ``fork & N_E^left empty`` says the fork is left of no neighbour within ε: the place on
  its right, where a4 puts the plate (s*2 = ``fork & N_E^left plate``), is free.
* **Time** is discrete frames; intervals are closed and relative to the evaluation time t
  (□_[α,β]φ at t iff φ at every t' ∈ [t+α, t+β]). Times outside the signal are false (strong
  semantics): a □ whose window leaves the signal is false, a ◇ counts only existing frames.
  Bounds must be whole numbers of frames.
* **Allen-until** φ ⊔^R_[α,β] ψ at t, with W = [t+α, t+β] and "at s" false outside the signal
  (for b, read the row with W = [t+α+1, t+β−1], the gap, which may be empty):

  ====  =============  ==================  =============
  R     at t+α−1       throughout W        at t+β+1
  ====  =============  ==================  =============
  b     φ∧¬ψ           ¬φ∧¬ψ               ¬φ∧ψ
  o     φ∧¬ψ           φ∧ψ                 ¬φ∧ψ
  d     ¬φ∧ψ           φ∧ψ                 ¬φ∧ψ
  e     ¬φ∧¬ψ          φ∧ψ                 ¬φ∧¬ψ
  s     ¬φ∧¬ψ          φ∧ψ                 ¬φ∧ψ
  f     ¬φ∧ψ           φ∧ψ                 ¬φ∧¬ψ
  ====  =============  ==================  =============

  b is the design brief's "strictly before with a gap of at least one time step": W spans
  φ's last point to ψ's first, so [1,75] ⊔^b_[75,76] [76,183] holds, as does the paper's
  schedule a′₃ ⊔^b_[13,14] a′₂ (a′₃ ends at 13, a′₂ starts at 14); α < β is required.
  m (closed intervals sharing one point, [1,75] m [75,183]): some w ∈ W with φ∧¬ψ at w−1,
  φ∧ψ at w and ¬φ∧ψ at w+1 (W = [t+α, t+α] is the single meeting point when α = β). A link
  without an interval lets W range over every window [t+α, t+β] with 0 ≤ α ≤ β. Inverses swap
  the operands; a chain holds iff every neighbouring pair does.
* **Anchored operands.** Inside an until, an operand ``□_[a,b] χ`` denotes, at evaluation time
  t, the signal "χ restricted to [t+a, t+b]" and requires χ throughout [t+a, t+b]. So a mined
  action ``□_[1,117] s1 ⊔^o_[75,117] □_[75,183] a1' ⊔^o_[126,183] □_[126,669] s1*`` holds at 0 on
  its own demonstration: the three Always formulas are the intervals the until relates.

Spatial operators are evaluated over all frames and nodes at once (neighbours over the sparse
neighbour edges); a spatial term at the root of a long signal is evaluated in chunks of
:data:`CHUNK` frames, which keeps the arrays in cache. Temporal operators use cumulative sums
(□, ◇) and shifted arrays (until).

Fallbacks: a link without an interval whose operands are anchored is evaluated per start time
(O(T²)); an m-link with anchored operands and α < β per meeting point (O(T·W)).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from gstl.errors import GstlError
from gstl.logic.ast import (
    Always,
    And,
    Atom,
    Child,
    Empty,
    Eventually,
    Formula,
    Interval,
    Neighbor,
    NodeSet,
    Not,
    Or,
    Parent,
    Quant,
    Until,
    UntilLink,
    atoms,
    is_spatial,
    parameters,
)
from gstl.space.allen import Allen
from gstl.space.graph import SpatialSignal

#: Per relation, the (φ, ψ) values wanted at t+α−1, throughout W, and at t+β+1.
UNTIL_PATTERNS: dict[Allen, tuple[tuple[bool, bool], tuple[bool, bool], tuple[bool, bool]]] = {
    Allen.BEFORE: ((True, False), (False, False), (False, True)),
    Allen.OVERLAPS: ((True, False), (True, True), (False, True)),
    Allen.DURING: ((False, True), (True, True), (False, True)),
    Allen.EQUAL: ((False, False), (True, True), (False, False)),
    Allen.STARTS: ((False, False), (True, True), (False, True)),
    Allen.FINISHES: ((False, True), (True, True), (False, False)),
    Allen.MEETS: ((True, False), (True, True), (False, True)),
}

Terms = Mapping[str, "Formula | np.ndarray"]

#: Frames per chunk when a spatial term is evaluated at the root of a long signal.
CHUNK = 4096


def intervals(truth: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True in a 1-D Boolean array, as closed ``(first, last)`` index pairs."""
    x = np.asarray(truth, dtype=bool).ravel()
    edges = np.diff(np.concatenate(([False], x, [False])).astype(np.int8))
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    return [(int(s), int(e)) for s, e in zip(starts, ends, strict=True)]


def bounds(interval: Interval) -> tuple[int, int]:
    """The numeric window of an interval in whole frames."""
    out = []
    for b in (interval.lo, interval.hi):
        if not b.is_number:
            raise GstlError(f"instantiate parameters first: interval {interval} has parameters "
                            f"{', '.join(sorted(interval.parameters))}")
        value = b.value()
        if int(value) != value:
            raise GstlError(f"interval {interval}: bounds must be whole frames, got {value}")
        out.append(int(value))
    return out[0], out[1]


# --------------------------------------------------------------------------- time primitives


def shift(x: np.ndarray, j: int) -> np.ndarray:
    """``out[t] = x[t+j]``, False where t+j leaves the signal."""
    T = len(x)
    out = np.zeros(T, dtype=bool)
    if j >= 0:
        if j < T:
            out[: T - j] = x[j:]
    elif -j < T:
        out[-j:] = x[: T + j]
    return out


def window_all(x: np.ndarray, a: int, b: int) -> np.ndarray:
    """``out[t]``: x at every t' ∈ [t+a, t+b], all inside the signal."""
    T = len(x)
    cs = np.concatenate(([0], np.cumsum(x, dtype=np.int64)))
    t = np.arange(T)
    lo, hi = t + a, t + b
    valid = (lo >= 0) & (hi <= T - 1)
    count = cs[np.clip(hi + 1, 0, T)] - cs[np.clip(lo, 0, T)]
    return valid & (count == b - a + 1)


def window_any(x: np.ndarray, a: int, b: int) -> np.ndarray:
    """``out[t]``: x at some existing t' ∈ [t+a, t+b]."""
    T = len(x)
    cs = np.concatenate(([0], np.cumsum(x, dtype=np.int64)))
    t = np.arange(T)
    lo, hi = np.clip(t + a, 0, T), np.clip(t + b + 1, 0, T)
    return (hi > lo) & (cs[hi] - cs[lo] > 0)


def _exists_window(before: np.ndarray, block: np.ndarray, after: np.ndarray,
                   single: bool, gap: bool = False) -> np.ndarray:
    """``out[t]``: some l ≤ h with t ≤ l, ``before`` at l−1, ``block`` on [l, h], ``after`` at
    h+1 (h = l when ``single``). Linear: per l, the run of ``block`` starting there.

    With ``gap`` (the b relation) the window is [l−1, h+1] itself, so t ≤ l−1, and the block
    between ``before`` and ``after`` may be empty."""
    T = len(block)
    at_prev = shift(before, -1)  # before[l-1]
    if single:
        valid = at_prev & block & shift(after, 1)
    else:
        idx = np.arange(T)
        next_false = np.minimum.accumulate(np.where(block, T, idx)[::-1])[::-1]
        next_after = np.minimum.accumulate(np.where(after, idx, T + 1)[::-1])[::-1]
        after_from = np.concatenate((next_after[1:], [T + 1]))  # first after-index ≥ l+1
        valid = at_prev & block & (after_from <= np.minimum(next_false, T - 1))
    if gap:
        valid = shift(valid, 1) | (before & shift(after, 1))
    return np.logical_or.accumulate(valid[::-1])[::-1]


@dataclass(frozen=True)
class _Operand:
    """An until operand: a plain signal, or an anchored ``□_[a,b] χ`` (``a`` not None)."""

    signal: np.ndarray
    a: int | None = None
    b: int | None = None

    def base(self, j: int) -> np.ndarray:
        """The signal that gives this operand's value at offset j from the evaluation time."""
        if self.a is None or self.a <= j <= self.b:
            return self.signal
        return np.zeros_like(self.signal)


def _cond(want: tuple[bool, bool], p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return (p == want[0]) & (q == want[1])


# --------------------------------------------------------------------------- the monitor


class Monitor:
    """Evaluates GSTL formulas on a :class:`SpatialSignal`.

    ``terms`` binds extra atom names: to a formula (a named term such as ``s1``), to a ``(T,)``
    Boolean array (a proposition of the whole scene, true at every existing node) or to a
    ``(T, N)`` array (truth per node).
    """

    def __init__(self, signal: SpatialSignal, terms: Terms | None = None) -> None:
        self.signal = signal
        self.terms = dict(terms or {})
        self.T = signal.n_frames
        self._present = signal.present
        parent = signal.parent
        #: (node, its children's columns) and (node, [its parent]) for the parthood operators
        self._groups = [(v, np.flatnonzero(parent == v)) for v in range(signal.n_nodes)
                        if (parent == v).any()]
        self._parent_of = [(v, np.array([p])) for v, p in enumerate(parent) if p >= 0]
        self._spatial: dict[Formula, np.ndarray] = {}
        self._time: dict[Formula, np.ndarray] = {}
        self._admitted: dict[object, np.ndarray] = {}
        self._expanding: set[str] = set()

    # ------------------------------------------------------------------ public API

    def spatial(self, term: Formula) -> np.ndarray:
        """``(T, N)`` bool: the spatial term at every frame and node (nodes as ``signal.nodes``)."""
        if not is_spatial(term):
            raise GstlError(f"{term} is not a spatial term (it has a temporal operator); "
                            "use holds()")
        return self._sp(term)

    def holds(self, formula: Formula) -> np.ndarray:
        """``(T,)`` bool: the formula at the root node at every frame."""
        params = parameters(formula)
        if params:
            raise GstlError(f"instantiate parameters first: {', '.join(sorted(params))}")
        return self._tm(formula)

    # ------------------------------------------------------------------ spatial terms

    def _sp(self, f: Formula) -> np.ndarray:
        cached = self._spatial.get(f)
        if cached is None:
            cached = self._spatial_uncached(f) & self._present
            self._spatial[f] = cached
        return cached

    def _spatial_uncached(self, f: Formula) -> np.ndarray:
        if isinstance(f, Atom):
            return self._atom(f.name)
        if isinstance(f, Empty):
            return np.zeros_like(self._present)
        if isinstance(f, Not):
            return ~self._sp(f.arg)
        if isinstance(f, And):
            return self._sp(f.left) & self._sp(f.right)
        if isinstance(f, Or):
            return self._sp(f.left) | self._sp(f.right)
        if isinstance(f, Parent | Child):
            return self._parthood(f)
        if isinstance(f, Neighbor):
            return self._neighbour(f)
        raise GstlError(f"{f} is not a spatial term: temporal operators cannot appear inside "
                        "P, C or N")

    def _parthood(self, f: Parent | Child) -> np.ndarray:
        """P_A / C_A τ: the related nodes are the parent, or the existing children (a tree)."""
        x = self._sp(f.arg)
        related = self._groups if isinstance(f, Child) else self._parent_of
        if isinstance(f.scope, NodeSet):
            inside = self._in_set(f.scope)
            related = [(v, cols[inside[cols]]) for v, cols in related]
        exists = f.scope is Quant.EXISTS
        out = np.zeros_like(self._present) if exists else np.ones_like(self._present)
        for v, cols in related:
            if len(cols) == 0:
                continue
            if exists:
                out[:, v] = x[:, cols].any(axis=1)
            else:
                out[:, v] = ~(self._present[:, cols] & ~x[:, cols]).any(axis=1)
        return out

    def _neighbour(self, f: Neighbor) -> np.ndarray:
        """N_A^dir τ over the sparse neighbour edges (k, l, t): linear in the edges."""
        sig = self.signal
        c, K = sig.n_categories, sig.n_nodes - sig.n_categories
        key = f.direction.relations
        edges = self._admitted.get(key)
        if edges is None:
            edges = self._admitted[key] = sig.admitted_edges(key)
        t, kl = np.divmod(edges, K * K)
        k, l = np.divmod(kl, K)
        if isinstance(f.scope, NodeSet):
            keep = self._in_set(f.scope)[c + l]
            t, k, l = t[keep], k[keep], l[keep]
        source = t * K + k
        out = np.zeros_like(self._present)
        inst = np.zeros((self.T, K), dtype=bool)
        if isinstance(f.arg, Empty):
            out[:, :c] = True  # categories have no neighbours
            inst.reshape(-1)[source] = True
            out[:, c:] = ~inst
            return out
        hit = np.ascontiguousarray(self._sp(f.arg)[:, c:]).reshape(-1)[t * K + l]
        if f.scope is Quant.EXISTS:
            inst.reshape(-1)[source[hit]] = True
        else:
            out[:, :c] = True
            inst[:] = True
            inst.reshape(-1)[source[~hit]] = False
        out[:, c:] = inst
        return out

    def _atom(self, name: str) -> np.ndarray:
        sig = self.signal
        if name in self.terms:
            bound = self.terms[name]
            if isinstance(bound, Formula):
                if name in self._expanding:
                    raise GstlError(f"term {name} is defined through itself")
                self._expanding.add(name)
                try:
                    if is_spatial(bound):
                        return self._sp(bound)
                    return np.repeat(self._tm(bound)[:, None], sig.n_nodes, axis=1)
                finally:
                    self._expanding.discard(name)
            value = np.asarray(bound, dtype=bool)
            if value.shape == (self.T,):
                return np.repeat(value[:, None], sig.n_nodes, axis=1)
            if value.shape == (self.T, sig.n_nodes):
                return value
            raise GstlError(f"term {name}: expected {self.T} frames, got shape {value.shape}")
        if name in sig.ontology.names:
            return np.broadcast_to(sig.is_a(name)[None, :], self._present.shape)
        known = sorted(sig.ontology.names | set(self.terms))
        raise GstlError(f"unknown atomic predicate {name!r} (expected one of {', '.join(known)})")

    def _in_set(self, scope: NodeSet) -> np.ndarray:
        """Node ids of A; ids the signal does not have match nothing (an object not seen)."""
        return np.array([n in scope.nodes for n in self.signal.nodes], dtype=bool)

    # ------------------------------------------------------------------ temporal formulas

    def _tm(self, f: Formula) -> np.ndarray:
        cached = self._time.get(f)
        if cached is None:
            cached = self._time[f] = self._time_uncached(f)
        return cached

    def _time_uncached(self, f: Formula) -> np.ndarray:
        if is_spatial(f):
            if f in self._spatial or self.T <= 2 * CHUNK:
                return self._sp(f)[:, self.signal.root]
            return self._root_in_chunks(f)
        if isinstance(f, Not):
            return ~self._tm(f.arg)
        if isinstance(f, And):
            return self._tm(f.left) & self._tm(f.right)
        if isinstance(f, Or):
            return self._tm(f.left) | self._tm(f.right)
        if isinstance(f, Always):
            return window_all(self._tm(f.arg), *bounds(f.interval))
        if isinstance(f, Eventually):
            return window_any(self._tm(f.arg), *bounds(f.interval))
        if isinstance(f, Until):
            return self._until(f)
        raise GstlError(f"{f} is not a spatial term: temporal operators cannot appear inside "
                        "P, C or N")

    def _root_in_chunks(self, f: Formula) -> np.ndarray:
        """A spatial term at the root, frame chunk by frame chunk: spatial operators look at one
        frame only, and chunks keep the per-node arrays in cache (linear time in practice)."""
        terms: dict[str, Formula | np.ndarray] = {}
        todo = [f]
        while todo:  # the named terms f reaches; temporal ones are evaluated on the whole signal
            for name in atoms(todo.pop()):
                if name in terms or name not in self.terms:
                    continue
                bound = self.terms[name]
                if isinstance(bound, Formula) and is_spatial(bound):
                    terms[name] = bound
                    todo.append(bound)
                elif isinstance(bound, Formula):
                    terms[name] = self._sp(Atom(name))[:, self.signal.root]
                else:
                    terms[name] = np.asarray(bound)
        out = np.empty(self.T, dtype=bool)
        for start in range(0, self.T, CHUNK):
            stop = min(start + CHUNK, self.T)
            part = {name: value if isinstance(value, Formula) else value[start:stop]
                    for name, value in terms.items()}
            sub = Monitor(self.signal.window(start, stop), part)
            out[start:stop] = sub._sp(f)[:, self.signal.root]
        return out

    def _operand(self, f: Formula) -> _Operand:
        if isinstance(f, Always):
            a, b = bounds(f.interval)
            return _Operand(self._tm(f.arg), a, b)
        return _Operand(self._tm(f))

    def _until(self, f: Until) -> np.ndarray:
        ops = [self._operand(op) for op in f.operands]
        out = np.ones(self.T, dtype=bool)
        for op in ops:
            if op.a is not None:
                out &= window_all(op.signal, op.a, op.b)
        for k, link in enumerate(f.links):
            out &= self._link(ops[k], link, ops[k + 1])
        return out

    def _link(self, phi: _Operand, link: UntilLink, psi: _Operand) -> np.ndarray:
        rel = link.relation
        if rel not in UNTIL_PATTERNS:
            rel = rel.converse
            phi, psi = psi, phi
        before, block, after = UNTIL_PATTERNS[rel]
        single = rel is Allen.MEETS
        gap = rel is Allen.BEFORE
        anchored = phi.a is not None or psi.a is not None
        T = self.T
        if link.interval is None:
            if not anchored:
                return _exists_window(_cond(before, phi.signal, psi.signal),
                                      _cond(block, phi.signal, psi.signal),
                                      _cond(after, phi.signal, psi.signal), single, gap)
            return self._exists_anchored(phi, psi, before, block, after, single, gap)
        alpha, beta = bounds(link.interval)

        def at(want: tuple[bool, bool], j: int) -> np.ndarray:
            return shift(_cond(want, phi.base(j), psi.base(j)), j)

        if gap:
            # b: W runs from φ's last point to ψ's first; the gap strictly inside may be empty.
            if beta <= alpha:
                return np.zeros(T, dtype=bool)
            alpha, beta = alpha + 1, beta - 1
            if alpha > beta:
                return at(before, alpha - 1) & at(after, beta + 1)
        if single:
            if not anchored:
                meet = (shift(_cond(before, phi.signal, psi.signal), -1)
                        & _cond(block, phi.signal, psi.signal)
                        & shift(_cond(after, phi.signal, psi.signal), 1))
                return window_any(meet, alpha, beta)
            out = np.zeros(T, dtype=bool)
            for w in range(alpha, beta + 1):
                out |= at(before, w - 1) & at(block, w) & at(after, w + 1)
            return out
        out = at(before, alpha - 1) & at(after, beta + 1)
        cuts = sorted({c for op in (phi, psi) if op.a is not None for c in (op.a, op.b + 1)
                       if alpha < c <= beta})
        for j0, j1 in zip([alpha, *cuts], [c - 1 for c in cuts] + [beta], strict=True):
            out &= window_all(_cond(block, phi.base(j0), psi.base(j0)), j0, j1)
        return out

    def _exists_anchored(self, phi: _Operand, psi: _Operand, before, block, after,
                         single: bool, gap: bool) -> np.ndarray:
        """No interval, anchored operands: the operands depend on t, so solve per t."""
        T = self.T
        out = np.zeros(T, dtype=bool)
        idx = np.arange(T)

        def at_time(op: _Operand, t: int) -> np.ndarray:
            if op.a is None:
                return op.signal
            return op.signal & (idx >= t + op.a) & (idx <= t + op.b)

        for t in range(T):
            p, q = at_time(phi, t), at_time(psi, t)
            found = _exists_window(_cond(before, p, q), _cond(block, p, q),
                                   _cond(after, p, q), single, gap)
            out[t] = found[t]
        return out


def monitor(signal: SpatialSignal, formula: Formula, terms: Terms | None = None) -> np.ndarray:
    """Shorthand: the formula's truth at the root over time."""
    return Monitor(signal, terms).holds(formula)


__all__ = ["Monitor", "UNTIL_PATTERNS", "bounds", "intervals", "monitor", "shift",
           "window_all", "window_any"]
