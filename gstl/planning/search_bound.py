"""A lower bound on the sequential plan length from a bounded A* search with LM-cut.

Sequential mode proves a plan optimal by refuting every shorter horizon, and refuting the
horizons between the initial state's LM-cut and the optimum is where its time goes (zenotravel
task07: LM-cut 11, optimum 15; horizon 13 took clasp 10 s, 14 more than 120 s). LM-cut of the
initial state is A* with no expansion; expanding states raises the bound the way A* does, and
the driver does it here, in slices of work between the solver's (``_Search.refuted``):

* **The bound** is the least f = g + LM-cut over the open list, taken between expansions.
  It is admissible: let s0..sn be an optimal plan's states and s_j the first of them not yet
  expanded with g = j. Its parent was (or j = 0), so s_j was generated with g = j (a smaller g
  would give a shorter plan), and it is on the open list with f = j + h(s_j) <= j + h*(s_j) =
  n, since LM-cut is admissible in every state (``bounds.py``). States are reopened when
  reached with a smaller g (LM-cut is not consistent), which keeps that argument true.
* **A goal state popped** has g = the optimum (its f is the least, and <= n as above): the
  search then also has an optimal plan, which the solver confirms at that horizon before it
  counts (the plan gstl returns is always the solver's, re-checked by the validator).
* **An empty open list** proves that no plan exists at all.
* States the relaxation cannot take to the goals (LM-cut None) are dead ends, dropped.
* Pathmax: a child's h is at least its parent's minus one (h*(parent) <= 1 + h*(child)), so
  the bound still holds and f never falls along a path.

Successors are exact, conditional effects included (``Action.effects_in``: adding wins over
deleting, as in the simulator). The work is counted, not timed (LM-cut's rounds, the
applicability scans), so the same task gives the same bound after the same work on any machine.
"""

from __future__ import annotations

import heapq
import math

from gstl.planning.bounds import LMCut
from gstl.theory import DomainTheory, Problem


class BoundSearch:
    """A* over the task's states, resumable: ``run(work)`` expands until that much more work is
    done (checked between expansions), the goals are reached, or the open list is empty."""

    def __init__(self, theory: DomainTheory, problem: Problem) -> None:
        self.lmcut = LMCut(theory, problem)
        ids = self.lmcut.task.id
        self.names = {i: t for t, i in ids.items()}
        self._actions = []
        for action in theory.actions.values():
            if not action.pre <= ids.keys():
                continue          # needs a term nothing makes true and the start lacks
            conditional = []
            for effect in action.conditional:
                if effect.condition <= ids.keys() and (effect.positive or effect.term in ids):
                    conditional.append((frozenset(ids[c] for c in effect.condition),
                                        ids[effect.term], effect.positive))
            add = frozenset(ids[t] for t in action.add)
            delete = frozenset(ids[t] for t in action.delete if t in ids) - add
            self._actions.append((action.name, frozenset(ids[t] for t in action.pre), add,
                                  delete, tuple(conditional)))
        self.goal = frozenset(ids[g] for g in problem.goal if g in ids)
        self._unreachable_goal = len(self.goal) < len(problem.goal)
        start = frozenset(ids[t] for t in problem.init)
        self.g: dict[frozenset[int], int] = {start: 0}
        #: LM-cut of every state evaluated (None: a dead end), for states reached again with a
        #: smaller g (gripper task04: 10 % of the evaluations, rovers and zenotravel 1-2 %)
        self.h: dict[frozenset[int], int | None] = {}
        self.parent: dict[frozenset[int], tuple[frozenset[int], str]] = {}
        self.open: list[tuple[int, int, int, int, frozenset[int]]] = []
        self._count = 0
        #: the optimal plan (action names) once a goal state is popped
        self.plan: tuple[str, ...] | None = None
        #: states expanded so far
        self.expanded = 0
        h = None if self._unreachable_goal else self.lmcut.value(start)
        self.h[start] = h
        if h is not None:
            self._push(start, 0, h)

    @property
    def work(self) -> int:
        """Work done so far (LM-cut's h^max rounds and the applicability scans, in units)."""
        return self.lmcut.work + self.expanded * len(self._actions)

    @property
    def exhausted(self) -> bool:
        """No plan exists at all (the open list ran empty before a goal state)."""
        return self.plan is None and not self.open

    @property
    def bound(self) -> float:
        """No sequential plan is shorter (``math.inf`` when there is none at all)."""
        if self.plan is not None:
            return len(self.plan)
        self._drop_stale()
        return self.open[0][0] if self.open else math.inf

    def _push(self, state: frozenset[int], g: int, h: int) -> None:
        self._count += 1
        # ties: the larger g first (deeper, nearer a goal), then the order of generation
        heapq.heappush(self.open, (g + h, -g, self._count, g, state))

    def _drop_stale(self) -> None:
        while self.open and self.g[self.open[0][4]] < self.open[0][3]:
            heapq.heappop(self.open)

    def _successor(self, state: frozenset[int], add: frozenset[int], delete: frozenset[int],
                   conditional: tuple) -> frozenset[int]:
        if conditional:
            adds, dels = set(add), set(delete)
            for condition, term, positive in conditional:
                if condition <= state:
                    (adds if positive else dels).add(term)
            return (state - (dels - adds)) | adds
        return (state - delete) | add

    def run(self, work: float) -> None:
        """Expand states until ``work`` more units are done, a goal state is popped, or the open
        list is empty."""
        until = self.work + work
        while self.plan is None and self.work < until:
            self._drop_stale()
            if not self.open:
                return
            f, _, _, g, state = heapq.heappop(self.open)
            if self.goal <= state:
                self.plan = self._path(state)
                return
            self.expanded += 1
            for name, pre, add, delete, conditional in self._actions:
                if not pre <= state:
                    continue
                child = self._successor(state, add, delete, conditional)
                if self.g.get(child, math.inf) <= g + 1:
                    continue
                self.g[child] = g + 1
                self.parent[child] = (state, name)
                if child in self.h:
                    h = self.h[child]
                else:
                    h = self.h[child] = self.lmcut.value(child)
                if h is not None:
                    # pathmax: h*(child) >= h*(state) - 1 >= f - g - 1, so f never falls
                    self._push(child, g + 1, max(h, f - g - 1))

    def _path(self, state: frozenset[int]) -> tuple[str, ...]:
        names = []
        while state in self.parent:
            state, name = self.parent[state]
            names.append(name)
        return tuple(reversed(names))


__all__ = ["BoundSearch"]
