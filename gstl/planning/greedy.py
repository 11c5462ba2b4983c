"""Greedy best-first search with h^FF and preferred operators: LAMA's first iteration, in the
driver, as a member of the satisficing portfolio (``gstl/planning/satisficing.py``).

A SAT planner must reach a horizon holding a plan before it finds one; on tasks whose plans are
long and whose graph is large (sokoban, transport) the horizons' grounding and refutation take
the whole limit. Greedy search finds long plans without any horizon; the solver's programs then
shorten them (the plan's length is their bound).

* **States** are bit sets of the task's terms (ids in sorted name order, so nothing depends on
  the hash seed). Successors are the simulator's (``Action.effects_in``): the conditional
  effects whose condition held before the action fire, and adding wins over deleting.
* **Successors** come from an index by precondition: each action is filed under one of its
  preconditions (the one fewest actions need), and only the actions filed under the state's
  true terms (or under none) are tested.
* **h^FF** (Hoffmann and Nebel 2001): the relaxed plan of h^add's best supporters. Each action
  is one relaxed unit for its unconditional adds and one per positive conditional effect, whose
  condition joins the action's preconditions (a relaxed conditional effect needs its condition
  too). The relaxed plan counts distinct actions. A state whose relaxation cannot reach the
  goals is a dead end (no plan from it: the relaxation only adds) and is pruned.
* **Preferred operators** (helpful actions): the relaxed plan's actions applicable in the state.
  Two open lists, all successors and preferred successors, alternate; each time the search
  reaches a state of smaller h than ever before the preferred list gets ``BOOST`` extra turns
  (FD's boosted dual queue, as LAMA).
* **Deferred evaluation** (LAMA's lazy search): a successor enters the lists with its parent's
  h and is evaluated only when taken out, so a state's h is computed once per expansion, not
  once per successor generated.
* **Complete** on finite tasks: every state is expanded at most once (a closed set, no
  reopening: greedy search has no g to improve) and only dead ends are pruned, so an empty
  pair of lists proves that no plan exists.

The work is counted, not timed (``work``: one unit per precondition edge h^add walks, per unit
it reaches, per action tested for a successor), so ``run(work)`` stops at the same state on
any machine; ``SatisficingGreedy`` ticks in ``satisficing.py`` convert it.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable

from gstl.theory import DomainTheory, Problem

#: Extra turns of the preferred list after each new best h: Fast Downward's default for
#: LAMA (``boost=1000``), domain-independent.
BOOST = 1000


def _bits(mask: int) -> list[int]:
    """The ids set in ``mask``, in increasing order."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


class GreedySearch:
    """Greedy best-first search over the task's states, resumable: ``run(work)`` goes on until
    that much more work is done (checked between expansions), a plan is found, or no state is
    left (``exhausted``: no plan exists)."""

    def __init__(self, theory: DomainTheory, problem: Problem, *, preferred: bool = True,
                 deferred: bool = True) -> None:
        self.preferred = preferred
        self.deferred = deferred
        names = sorted(set(theory.terms) | set(problem.init) | set(problem.goal)
                       | {t for a in theory.actions.values()
                          for t in a.pre | a.add | a.delete
                          | {c for e in a.conditional for c in e.condition | {e.term}}})
        self.id = {t: i for i, t in enumerate(names)}
        ids = self.id
        self.term_count = len(names)
        #: per action: name, pre mask, add mask, unconditional delete mask (minus adds),
        #: conditional effects as (condition mask, term bit, positive)
        self.actions: list[tuple[str, int, int, int, tuple[tuple[int, int, bool], ...]]] = []
        for action in theory.actions.values():
            pre = sum(1 << ids[t] for t in set(action.pre))
            add = sum(1 << ids[t] for t in set(action.add))
            delete = sum(1 << ids[t] for t in set(action.delete)) & ~add
            conditional = tuple(sorted(
                (sum(1 << ids[c] for c in set(e.condition)), 1 << ids[e.term], e.positive)
                for e in action.conditional))
            self.actions.append((action.name, pre, add, delete, conditional))
        self._index()
        self._relaxation()
        self.goal = sum(1 << ids[t] for t in set(problem.goal))
        self._goal_ids = _bits(self.goal)
        self._is_goal = [False] * self.term_count
        for t in self._goal_ids:
            self._is_goal[t] = True
        start = sum(1 << ids[t] for t in set(problem.init))
        #: the plan (action names) once found
        self.plan: tuple[str, ...] | None = None
        #: states expanded and evaluated so far
        self.expanded = 0
        self.evaluated = 0
        #: work units done so far (see the module docstring)
        self.work = 0
        self._parent: dict[int, tuple[int, int] | None] = {start: None}
        self._closed: set[int] = set()
        self._queues: list[list[tuple[int, int, int]]] = [[], []]   # all, preferred
        self._count = 0
        self._turn = 0
        self._boost = 0
        self._best = math.inf
        #: eager evaluation: the h and preferred actions of the states queued
        self._eager: dict[int, tuple[int, set[int]]] = {}
        if self.deferred:
            self._push(0, 0, start)
        else:
            h, preferred = self._evaluate(start)
            if h is not None:
                self._note(h)
                self._eager[start] = (h, preferred)
                self._push(0, h, start)

    # ---- set-up

    def _index(self) -> None:
        """Each action filed under its precondition the fewest actions need (ties: the smaller
        id); actions without preconditions in ``_free``."""
        need = [0] * self.term_count
        for _, pre, *_ in self.actions:
            for t in _bits(pre):
                need[t] += 1
        self._by_pre: list[list[int]] = [[] for _ in range(self.term_count)]
        self._free: list[int] = []
        for i, (_, pre, *_) in enumerate(self.actions):
            if pre == 0:
                self._free.append(i)
            else:
                key = min(_bits(pre), key=lambda t: (need[t], t))
                self._by_pre[key].append(i)

    def _relaxation(self) -> None:
        """The units of h^add: (action, precondition ids, added ids) for each action's
        unconditional adds and for each positive conditional effect (its condition joins the
        preconditions)."""
        units: list[tuple[int, list[int], list[int]]] = []
        for i, (_, pre, add, _, conditional) in enumerate(self.actions):
            units.append((i, _bits(pre), _bits(add)))
            for condition, term, positive in conditional:
                if positive and not term & add:
                    units.append((i, _bits(pre | condition), _bits(term)))
        self._units = units
        self._users: list[list[int]] = [[] for _ in range(self.term_count)]
        self._unit_free: list[int] = []
        for u, (_, pre, _) in enumerate(units):
            for t in pre:
                self._users[t].append(u)
            if not pre:
                self._unit_free.append(u)
        self._missing = [len(pre) for _, pre, _ in units]
        self._adds = [add for _, _, add in units]

    # ---- the heuristic

    def _evaluate(self, state: int) -> tuple[int | None, set[int]]:
        """h^FF of ``state`` (None: a dead end) and its preferred actions."""
        self.evaluated += 1
        inf = math.inf
        value = [inf] * self.term_count
        support = [-1] * self.term_count
        missing = self._missing[:]
        total = [0] * len(self._units)
        adds, users, is_goal = self._adds, self._users, self._is_goal
        # h^add's costs are integers: a bucket per cost, each settled in term order (what a
        # heap of (cost, term) pops, without its cost); a term's cost only falls before its
        # bucket comes, and a unit reached from bucket c adds to c + 1 or later
        buckets: list[list[int]] = [_bits(state), []]
        for t in buckets[0]:
            value[t] = 0
        for u in self._unit_free:
            for a in adds[u]:
                if 1 < value[a]:
                    value[a], support[a] = 1, u
                    buckets[1].append(a)
        left = len(self._goal_ids)
        work = 0
        c = 0
        while c < len(buckets) and left:
            bucket = buckets[c]
            bucket.sort()
            for t in bucket:
                if not left:
                    break
                if value[t] != c:
                    continue            # reached more cheaply since
                if is_goal[t]:
                    left -= 1
                waiting = users[t]
                work += len(waiting)
                for u in waiting:
                    m = missing[u] - 1
                    missing[u] = m
                    reached = total[u] + c
                    total[u] = reached
                    if not m:
                        reached += 1
                        for a in adds[u]:
                            if reached < value[a]:
                                value[a], support[a] = reached, u
                                while len(buckets) <= reached:
                                    buckets.append([])
                                buckets[reached].append(a)
            c += 1
        self.work += work + len(self._units)        # the edges walked, the arrays set up
        if left:
            return None, set()
        # the relaxed plan: best supporters back from the goals
        chosen: set[int] = set()
        preferred: set[int] = set()
        seen = set(self._goal_ids)
        stack = [t for t in self._goal_ids if value[t] > 0]
        while stack:
            t = stack.pop()
            u = support[t]
            action, pre, _ = self._units[u]
            chosen.add(action)
            if all(value[p] == 0 for p in pre):
                preferred.add(action)
            for p in pre:
                if p not in seen and value[p] > 0:
                    seen.add(p)
                    stack.append(p)
        self.work += len(seen)
        return len(chosen), preferred

    # ---- successors

    def applicable(self, state: int) -> list[int]:
        """The actions applicable in ``state``, in the theory's order."""
        found = [i for i in self._free]
        checked = len(found)
        actions, by_pre = self.actions, self._by_pre
        for t in _bits(state):
            for i in by_pre[t]:
                checked += 1
                pre = actions[i][1]
                if pre & state == pre:
                    found.append(i)
        self.work += checked
        found.sort()
        return found

    def successor(self, state: int, i: int) -> int:
        """The state after action ``i`` (the simulator's: conditional effects read ``state``,
        adding wins over deleting)."""
        _, _, add, delete, conditional = self.actions[i]
        if conditional:
            for condition, term, positive in conditional:
                if condition & state == condition:
                    if positive:
                        add |= term
                    else:
                        delete |= term
        return (state & ~(delete & ~add)) | add

    def state_of(self, terms) -> int:
        return sum(1 << self.id[t] for t in set(terms) if t in self.id)

    def terms_of(self, state: int) -> frozenset[str]:
        names = sorted(self.id, key=self.id.get)
        return frozenset(names[i] for i in _bits(state))

    # ---- the search

    @property
    def exhausted(self) -> bool:
        """No plan exists (every state reachable without a dead end was expanded)."""
        return self.plan is None and not any(self._queues)

    def _push(self, queue: int, h: int, state: int) -> None:
        self._count += 1
        heapq.heappush(self._queues[queue], (h, self._count, state))

    def _note(self, h: int) -> None:
        if h < self._best:
            self._best = h
            if self.preferred:
                self._boost += BOOST

    def _pop(self) -> int | None:
        """The next state: the preferred list while boosted, else the two in turn (an empty
        one gives its turn to the other)."""
        queues = self._queues
        if self._boost > 0 and queues[1]:
            self._boost -= 1
            return heapq.heappop(queues[1])[2]
        self._turn ^= 1
        for q in (self._turn, 1 - self._turn):
            if queues[q]:
                return heapq.heappop(queues[q])[2]
        return None

    def run(self, work: float, stop: Callable[[], bool] | None = None) -> None:
        """Expand states until ``work`` more units are done, a plan is found, no state is left,
        or ``stop()`` (read every 64 expansions: the time limit) says so."""
        until = self.work + work
        while self.plan is None and self.work < until:
            if stop is not None and self.expanded % 64 == 63 and stop():
                return
            state = self._pop()
            if state is None:
                return
            if state in self._closed:
                continue
            self._closed.add(state)
            if self.goal & state == self.goal:
                self.plan = self._path(state)
                return
            if self.deferred:
                h, preferred = self._evaluate(state)
                if h is None:
                    continue            # a dead end
                self._note(h)
            else:
                h, preferred = self._eager.pop(state)
            self.expanded += 1
            for i in self.applicable(state):
                child = self.successor(state, i)
                if child in self._closed:
                    continue
                new = child not in self._parent
                if new:
                    self._parent[child] = (state, i)
                key = h
                if not self.deferred:
                    if not new:
                        continue        # generated, evaluated and queued before
                    key, child_preferred = self._evaluate(child)
                    if key is None:
                        self._closed.add(child)     # a dead end
                        continue
                    self._note(key)
                    self._eager[child] = (key, child_preferred)
                self._push(0, key, child)
                if self.preferred and i in preferred:
                    self._push(1, key, child)

    def _path(self, state: int) -> tuple[str, ...]:
        names = []
        step = self._parent[state]
        while step is not None:
            state, i = step
            names.append(self.actions[i][0])
            step = self._parent[state]
        return tuple(reversed(names))


__all__ = ["BOOST", "GreedySearch"]
