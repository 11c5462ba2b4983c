"""Admissible lower bounds on the sequential plan length: h^max and LM-cut of the initial state.

Sequential mode proves a plan optimal by refuting every shorter horizon. A horizon below an
admissible bound need not be refuted by search: it has no plan. Both bounds are computed here
on the ground task's delete relaxation, which no domain shapes (unlike the landmark count,
``landmarks.py``), and in Python, because they are fixpoints over costs that change between
rounds (LM-cut cuts, lowers costs and recomputes).

The relaxation R of the task: each action a becomes one unit with the preconditions of a and
*every* term a may add (its add list and the terms of its positive conditional effects, their
conditions dropped); deletes are dropped; each unit costs 1.

Admissibility (bound <= the length of every sequential plan):

1. R relaxes the task. A plan a1..an of the task, started in init, passes through states
   s0 ⊆ ... (relaxed: r0 = init, r_k = r_{k-1} ∪ may_add(a_k)). By induction s_k ⊆ r_k: a term of
   s_k was in s_{k-1} (⊆ r_{k-1}) or added by a_k, which may_add(a_k) contains. So every a_k is
   applicable in R (pre(a_k) ⊆ s_{k-1} ⊆ r_{k-1}) and the goals hold in r_n: the same n units
   are a plan of R, of cost n. Hence h+(R) <= h*.
2. h^max <= h+(R) (the cost of reaching a set is at least that of its costliest member, by
   induction on the order a relaxed plan reaches its terms), and LM-cut <= h+(R) (Helmert and
   Domshlak 2009, Theorem 2: every cut is a disjunctive action landmark of R with the costs
   still left after the earlier cuts, so the cuts' minimum costs form an admissible cost
   partitioning).

With unit costs every quantity is an integer. Terms the goals need that R never reaches give
``None`` (no plan at any horizon).
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable
from dataclasses import dataclass

from gstl.theory import DomainTheory, Problem

_INIT, _GOAL = "<init>", "<goal>"    # artificial terms of LM-cut (not valid gstl term names)


@dataclass(frozen=True)
class Unit:
    """One action of the relaxation: preconditions, what it may add, its cost."""

    name: str
    pre: frozenset[str]
    add: frozenset[str]


def relaxation(theory: DomainTheory) -> tuple[Unit, ...]:
    """The units of R (see the module docstring), in the theory's action order."""
    return tuple(Unit(a.name, frozenset(a.pre), frozenset(a.may_add))
                 for a in theory.actions.values())


class _Indexed:
    """The units over integer term ids, built once for the many h^max rounds of LM-cut."""

    def __init__(self, units: Iterable[Unit], init: Iterable[str], reverse: bool = False) -> None:
        self.units = list(units)
        names = sorted({t for u in self.units for t in u.pre | u.add} | set(init),
                       reverse=reverse)
        self.id = {t: i for i, t in enumerate(names)}
        self.pre = [[self.id[t] for t in sorted(u.pre)] for u in self.units]
        self.add = [[self.id[t] for t in sorted(u.add)] for u in self.units]
        self.init = [self.id[t] for t in sorted(set(init))]
        self.users: list[list[int]] = [[] for _ in names]     # unit ids by precondition
        self.adders: list[list[int]] = [[] for _ in names]    # unit ids by added term
        for i in range(len(self.units)):
            for t in self.pre[i]:
                self.users[t].append(i)
            for t in self.add[i]:
                self.adders[t].append(i)
        self.missing = [len(p) for p in self.pre]            # preconditions per unit
        self.free = [i for i, p in enumerate(self.pre) if not p]   # units without any

    def hmax(self, cost: list[int]) -> tuple[list[float], list[int]]:
        """h^max of every term (inf: unreachable) and, per unit, a costliest precondition (the
        one Dijkstra settles last; -1 for an unreachable unit or one without preconditions).
        Written flat (no inner function): LM-cut calls it for every state the A* bound
        evaluates (gstl/planning/search_bound.py)."""
        inf = float("inf")
        value: list[float] = [inf] * len(self.users)
        chosen = [-1] * len(self.units)
        missing = self.missing[:]
        add, users = self.add, self.users
        push, pop = heapq.heappush, heapq.heappop
        heap: list[tuple[float, int]] = []
        for t in self.init:
            value[t] = 0
            heap.append((0, t))
        heapq.heapify(heap)
        for i in self.free:
            c = cost[i]
            for t in add[i]:
                if c < value[t]:
                    value[t] = c
                    push(heap, (c, t))
        settled = [False] * len(self.users)
        while heap:
            c, t = pop(heap)
            if settled[t] or c != value[t]:
                continue
            settled[t] = True
            for i in users[t]:
                left = missing[i] - 1
                missing[i] = left
                if left == 0:   # t is its costliest precondition (settled last)
                    chosen[i] = t
                    reached = c + cost[i]
                    for a in add[i]:
                        if reached < value[a]:
                            value[a] = reached
                            push(heap, (reached, a))
        return value, chosen


def hmax_costs(units: Iterable[Unit], init: Iterable[str]) -> dict[str, int]:
    """Every reachable term's h^max cost, each unit costing 1 (unreachable terms are absent)."""
    indexed = _Indexed(units, init)
    value, _ = indexed.hmax([1] * len(indexed.units))
    return {t: int(value[i]) for t, i in indexed.id.items() if value[i] != float("inf")}


def h_max(theory: DomainTheory, problem: Problem) -> int | None:
    """h^max of the initial state: the costliest goal's cost (None: a goal is unreachable)."""
    value = hmax_costs(relaxation(theory), problem.init)
    if any(g not in value for g in problem.goal):
        return None
    return max((value[g] for g in problem.goal), default=0)


def lm_cut(theory: DomainTheory, problem: Problem, reverse: bool = False) -> int | None:
    """LM-cut of the initial state (Helmert and Domshlak 2009) with unit costs: None when a
    goal is unreachable in the relaxation. The precondition choice is the costliest
    precondition h^max settles last (any costliest one keeps the bound admissible); among
    terms of equal cost the heap settles the one first in name order, or, with ``reverse``, in
    reverse name order: another choice, other cuts, often another bound (satellite task06: 15
    and 18; transport task03: 9 and 10)."""
    cuts = lm_cut_landmarks(theory, problem, reverse)
    return None if cuts is None else len(cuts)


def lm_cut_landmarks(theory: DomainTheory, problem: Problem,
                     reverse: bool = False) -> tuple[frozenset[str], ...] | None:
    """The cuts of LM-cut (``lm_cut`` is their number): disjunctive action landmarks, each
    holding an action of every sequential plan (every plan of the task is one of R, point 1 of
    the module docstring, and each cut is a landmark of R). With unit costs they are pairwise
    disjoint: a cut holds only actions of cost 1 (an action of cost 0 whose chosen precondition
    is reached before the goal zone would put that precondition in the zone), its minimum cost
    is 1, and its actions cost 0 afterwards, so no later cut holds them. None when a goal is
    unreachable in the relaxation."""
    cutter = LMCut(theory, problem, reverse)
    cuts = cutter.cuts(cutter.ids(problem.init))
    return None if cuts is None else tuple(frozenset(cutter.units[i].name for i in cut)
                                           for cut in cuts)


class LMCut:
    """LM-cut of any state of one task, the relaxation indexed once (the initial state's term
    names fix the tie order, so its cuts are those ``lm_cut_landmarks`` always gave). ``work``
    counts the units and terms of every h^max round: a measure of the effort that does not
    depend on the machine (``gstl.planning.search_bound`` budgets by it)."""

    def __init__(self, theory: DomainTheory, problem: Problem, reverse: bool = False) -> None:
        units = [Unit(u.name, u.pre or frozenset([_INIT]), u.add) for u in relaxation(theory)]
        units.append(Unit(_GOAL, frozenset(problem.goal) or frozenset([_INIT]),
                          frozenset([_GOAL])))
        self.units = units
        self.task = _Indexed(units, frozenset(problem.init) | {_INIT}, reverse)
        self.goal = self.task.id[_GOAL]
        self.start = self.task.id[_INIT]
        self.work = 0

    def ids(self, state: Iterable[str]) -> list[int]:
        """A state's term ids (terms no action needs or adds and not in the initial state
        have none: nothing can read them)."""
        return [self.task.id[t] for t in state if t in self.task.id]

    def value(self, state: Iterable[int]) -> int | None:
        """LM-cut of the state of these term ids; None: the goals are unreachable from it."""
        cuts = self.cuts(state)
        return None if cuts is None else len(cuts)

    def cuts(self, state: Iterable[int]) -> list[set[int]] | None:
        task = self.task
        task.init = sorted(set(state) | {self.start})
        cost = [1] * len(self.units)
        cost[-1] = 0
        goal = self.goal
        cuts: list[set[int]] = []
        while True:
            value, chosen = task.hmax(cost)
            self.work += len(self.units) + len(value)
            if value[goal] == float("inf"):
                return None
            if value[goal] == 0:
                return cuts
            # goal zone: terms from which <goal> is reached by zero-cost justification edges
            zone = [False] * len(value)
            zone[goal] = True
            stack = [goal]
            while stack:
                t = stack.pop()
                for i in task.adders[t]:
                    c = chosen[i]
                    if c >= 0 and cost[i] == 0 and not zone[c]:
                        zone[c] = True
                        stack.append(c)
            # the terms reached from the state without entering the goal zone; the cut: units
            # whose chosen precondition is reached so and that add a term of the goal zone
            before = [False] * len(value)
            for t in task.init:
                before[t] = True
            stack = list(task.init)
            cut: set[int] = set()
            while stack:
                t = stack.pop()
                for i in task.users[t]:
                    if chosen[i] != t:
                        continue
                    for added in task.add[i]:
                        if zone[added]:
                            cut.add(i)
                        elif not before[added]:
                            before[added] = True
                            stack.append(added)
            assert all(cost[i] == 1 for i in cut), "unit costs: a cut holds actions of cost 1"
            cuts.append(cut)
            for i in cut:
                cost[i] = 0


def lower_bound(theory: DomainTheory, problem: Problem) -> int | None:
    """The largest of h^max and LM-cut with either tie order (all admissible, so their maximum
    is); None when the relaxation cannot reach the goals (no plan at all)."""
    bounds = [h_max(theory, problem), lm_cut(theory, problem),
              lm_cut(theory, problem, reverse=True)]
    if None in bounds:
        return None
    return max(bounds)
