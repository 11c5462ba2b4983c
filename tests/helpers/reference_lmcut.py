"""The LM-cut of gstl 163b938 (before issue 16's speed-ups), kept verbatim as the reference the
fast ``gstl.planning.bounds.LMCut`` must match cut for cut: a full h^max Dijkstra (heap of
(cost, term) pairs) for every round: ``_Indexed.hmax``, which the fast one no longer calls."""

from __future__ import annotations

from collections.abc import Iterable

from gstl.planning.bounds import _GOAL, _INIT, Unit, _Indexed, relaxation
from gstl.theory import DomainTheory, Problem


class ReferenceLMCut:
    """LM-cut of any state of one task (the old ``LMCut``: same indexing, same tie order)."""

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
        return [self.task.id[t] for t in state if t in self.task.id]

    def value(self, state: Iterable[int]) -> int | None:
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
            value, chosen = task.hmax(cost)  # the Dijkstra h^max the old LMCut ran
            self.work += len(self.units) + len(value)
            if value[goal] == float("inf"):
                return None
            if value[goal] == 0:
                return cuts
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
            assert all(cost[i] == 1 for i in cut)
            cuts.append(cut)
            for i in cut:
                cost[i] = 0
