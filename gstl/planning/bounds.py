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
from collections.abc import Iterable, Sequence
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
    depend on the machine (``gstl.planning.search_bound`` budgets by it). A round resumed or
    cut short (``_Explorer``) still counts in full, so the count is the full recomputation's
    (``tests/helpers/reference_lmcut.py``) and the search's schedule with it; what changed is
    the time a unit takes (``gstl.planning.work.SEARCH_UNIT_TICKS``)."""

    def __init__(self, theory: DomainTheory, problem: Problem, reverse: bool = False) -> None:
        units = [Unit(u.name, u.pre or frozenset([_INIT]), u.add) for u in relaxation(theory)]
        units.append(Unit(_GOAL, frozenset(problem.goal) or frozenset([_INIT]),
                          frozenset([_GOAL])))
        self.units = units
        self.task = _Indexed(units, frozenset(problem.init) | {_INIT}, reverse)
        self.goal = self.task.id[_GOAL]
        self.start = self.task.id[_INIT]
        self._groups = _Groups(self.task)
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
        """The cuts of LM-cut in the state of these term ids (None: the goals are unreachable
        from it), each a set of unit ids, exactly those of the full recomputation described
        at ``_Explorer``."""
        groups = self._groups
        explorer = _Explorer(groups, sorted(set(state) | {self.start}))
        cost = explorer.cost
        goal = self.goal
        value, chosen = explorer.value, explorer.chosen
        adders, group_of = self.task.adders, groups.group_of
        per_round = len(self.units) + len(value)
        cuts: list[set[int]] = []
        level, cut = 0, set()
        while True:
            explorer.explore(level, {group_of[i] for i in cut})
            self.work += per_round
            if value[goal] == _UNREACHED:
                return None
            if value[goal] == 0:
                return cuts
            # goal zone: terms from which <goal> is reached by zero-cost justification edges
            zone = [False] * len(value)
            zone[goal] = True
            stack = [goal]
            zoned = [goal]
            while stack:
                t = stack.pop()
                for i in adders[t]:
                    c = chosen[group_of[i]]
                    if c >= 0 and cost[i] == 0 and not zone[c]:
                        zone[c] = True
                        stack.append(c)
                        zoned.append(c)
            # the cut: units that add a term of the goal zone and whose chosen precondition is
            # reached from the state without entering the goal zone ("before" it)
            before = [0] * len(value)          # 1 before, -1 not, 0 not known yet
            for t in explorer.init:
                before[t] = 1
            cut: set[int] = set()
            for z in zoned:
                for i in adders[z]:
                    c = chosen[group_of[i]]
                    if c >= 0 and (before[c] > 0 or (before[c] == 0 and not zone[c]
                                                     and _before(c, before, zone, adders,
                                                                 chosen, group_of))):
                        cut.add(i)
            cuts.append(cut)
            level = len(value)
            for i in cut:
                assert cost[i] == 1, "unit costs: a cut holds actions of cost 1"
                cost[i] = 0
                if value[chosen[group_of[i]]] < level:
                    level = value[chosen[group_of[i]]]
            explorer.recost({group_of[i] for i in cut})


def _before(term: int, before: list[int], zone: list[bool], adders: list[list[int]],
            chosen: list[int], group_of: list[int]) -> bool:
    """Whether the state reaches ``term`` (not in the goal zone, not known either way) by
    justification edges (a unit's chosen precondition to what it adds) that stay outside the
    zone: a search backwards from it, which records what it learns in ``before`` (the terms
    of a path found, or every term searched when none is)."""
    via = {term: -1}
    stack = [term]
    while stack:
        t = stack.pop()
        for i in adders[t]:
            c = chosen[group_of[i]]
            if c < 0 or c in via:
                continue
            known = before[c]
            if known > 0:                 # a path: every term on it is before the zone
                while t >= 0:
                    before[t] = 1
                    t = via[t]
                return True
            if known == 0 and not zone[c]:
                via[c] = t
                stack.append(c)
    for t in via:
        before[t] = -1
    return False


_UNREACHED = 1 << 62     # h^max of a term not reached (an int, unlike inf: cheaper to compare)


class _Groups:
    """The units of LM-cut's relaxation grouped by their preconditions: the units of a group
    are reached at once, with the same chosen precondition, so h^max counts a group's
    preconditions once and adds the union of its units' adds (sokoban, gripper, transport:
    about one unit a group; satellite task06 489 units in 102 groups, zenotravel task07 497
    in 153)."""

    def __init__(self, task: _Indexed) -> None:
        index: dict[tuple[int, ...], int] = {}
        self.group_of = [index.setdefault(tuple(pre), len(index)) for pre in task.pre]
        self.members: list[list[int]] = [[] for _ in index]
        for i, g in enumerate(self.group_of):
            self.members[g].append(i)
        self.users: list[list[int]] = [[] for _ in task.users]   # group ids by precondition
        for pre, g in index.items():
            for t in pre:
                self.users[t].append(g)
        self.missing = [len(pre) for pre in index]
        #: per group: the terms its units add
        self.add = [sorted({t for i in units for t in task.add[i]}) for units in self.members]
        self.unit_add = task.add


class _Explorer:
    """h^max of LM-cut's rounds in one state, each round resumed where the last one's cut
    changed something, with the very choices of a full recomputation (so the cuts are the
    same as recomputing from scratch, ``tests/helpers/reference_lmcut.py``).

    The full recomputation is Dijkstra on a heap of (cost, term) pairs; a unit's chosen
    precondition is the one settled last. Costs are 0 or 1, so it settles level by level
    (h^max 0, 1, ...), and within a level in the order of a heap of term ids: this does the
    same with one heap per level. A cut turns units of cost 1 into cost 0, each firing at the
    level of its chosen precondition, so every level below the lowest such one settles as
    before, and so does every unit those levels fire: the next round starts from the saved
    state at the start of that level (the remaining preconditions of every group, the terms
    reached at that level's cost) instead of from the state."""

    def __init__(self, groups: _Groups, init: list[int]) -> None:
        self.groups = groups
        self.init = init
        terms, units = len(groups.users), len(groups.group_of)
        self.cost = [1] * units
        self.cost[-1] = 0                    # the goal unit
        self.value = [_UNREACHED] * terms
        self.chosen = [-1] * len(groups.members)           # per group
        self.order: list[int] = []           # terms in the order settled
        self.starts = [0]                    # per level: where in ``order`` it begins
        self.saved = [(groups.missing, init)]  # per level: preconditions left, terms reached
        # per group: the terms its units of cost 1 add, and those its units of cost 0 add
        self.add1: list[Sequence[int]] = list(groups.add)
        self.add0: list[Sequence[int]] = [()] * len(groups.members)
        self.recost([groups.group_of[-1]])

    def recost(self, changed: Iterable[int]) -> None:
        """The two add lists of these groups again, after their units' costs changed."""
        cost, members, unit_add = self.cost, self.groups.members, self.groups.unit_add
        for g in changed:
            if len(members[g]) == 1:
                i = members[g][0]
                self.add1[g], self.add0[g] = ((unit_add[i], ()) if cost[i] else
                                              ((), unit_add[i]))
                continue
            one = {t for i in members[g] if cost[i] for t in unit_add[i]}
            zero = {t for i in members[g] if not cost[i] for t in unit_add[i]}
            self.add1[g], self.add0[g] = sorted(one - zero), sorted(zero)

    def explore(self, level: int, changed: Iterable[int] = ()) -> None:
        """Settle every level from ``level`` up with the current costs: ``level`` 0 the whole
        h^max, or the lowest level at which a group of ``changed`` (those whose units' costs
        changed since the last call) fired in the last call. Stops early where the last
        call's saved state at the start of a level comes again: the same preconditions left
        for every group and the same terms reached at the level's cost, with every group of
        ``changed`` fired. From there the last call went on as this one would (the same
        groups left, at the same costs), only at a higher level: its choices stand and its
        values drop by the difference."""
        value, chosen = self.value, self.chosen
        users, add1, add0 = self.groups.users, self.add1, self.add0
        old_order, old_starts, old_saved = self.order, self.starts, self.saved
        first = old_starts[level]
        old_value = value[:]
        for t in old_order[first:]:
            value[t] = _UNREACHED
        order, starts, saved = old_order[:first], old_starts[:level + 1], old_saved[:level + 1]
        later = {n: w for w, n in enumerate(old_starts) if w > level}  # level by terms settled
        changed = list(changed)
        missing, current = saved[level]
        missing, current = missing[:], current[:]    # a sorted list is a heap
        for t in current:
            value[t] = level
        push, pop = heapq.heappush, heapq.heappop
        following: list[int] = []
        while True:
            while current:
                t = pop(current)
                if value[t] != level:
                    continue                   # reached at a lower cost since: settled then
                order.append(t)
                for g in users[t]:
                    left = missing[g] - 1
                    missing[g] = left
                    if left == 0:              # t is its costliest precondition (settled last)
                        chosen[g] = t
                        reached = level + 1
                        for a in add1[g]:
                            if reached < value[a]:
                                value[a] = reached
                                following.append(a)
                        for a in add0[g]:
                            if level < value[a]:
                                value[a] = level
                                push(current, a)
            level += 1
            current = [t for t in following if value[t] == level]
            current.sort()
            if not current:
                break
            following = []
            again = later.get(len(order))
            if (again is not None and again >= level and old_saved[again][1] == current
                    and old_saved[again][0] == missing
                    and all(missing[g] == 0 for g in changed)):
                drop = again - level
                rest = old_order[len(order):]
                for t in rest:
                    value[t] = old_value[t] - drop
                order += rest
                starts += old_starts[again:]
                saved += old_saved[again:]
                break
            starts.append(len(order))
            saved.append((missing[:], current[:]))
        self.order, self.starts, self.saved = order, starts, saved


def lower_bound(theory: DomainTheory, problem: Problem) -> int | None:
    """The largest of h^max and LM-cut with either tie order (all admissible, so their maximum
    is); None when the relaxation cannot reach the goals (no plan at all)."""
    bounds = [h_max(theory, problem), lm_cut(theory, problem),
              lm_cut(theory, problem, reverse=True)]
    if None in bounds:
        return None
    return max(bounds)
