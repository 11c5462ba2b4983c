"""Breadth-first reference search for minimal parallel plans (small domains only).

It enumerates every executable step (a non-empty set of pairwise non-interfering applicable
actions, as the simulator defines them) from every state, level by level, so it finds the
shortest parallel plans without any planning-graph reasoning. It serves as the oracle the
proposer is compared with: same minimal horizon, and the same plans once idle actions are
pruned (``prune``), because graph extraction never chooses an action no subgoal needs.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from itertools import combinations

from gstl.planning.simulator import State, apply_step, interference
from gstl.theory import DomainTheory, Problem

Plan = tuple[frozenset[str], ...]


def executable_steps(theory: DomainTheory, state: State, sequential: bool = False,
                     ) -> Iterator[frozenset[str]]:
    """Every non-empty set of applicable, pairwise non-interfering actions."""
    applicable = sorted(a.name for a in theory.actions.values() if a.pre <= state)
    sizes = [1] if sequential else range(1, len(applicable) + 1)
    for size in sizes:
        for names in combinations(applicable, size):
            acts = [theory.actions[n] for n in names]
            if all(interference(x, y) is None for x, y in combinations(acts, 2)):
                yield frozenset(names)


def minimal_horizon(theory: DomainTheory, problem: Problem, max_horizon: int = 10,
                    sequential: bool = False) -> int | None:
    """The fewest parallel steps that reach the goals (None: none within ``max_horizon``)."""
    frontier = {frozenset(problem.init)}
    seen = set(frontier)
    for h in range(max_horizon + 1):
        if any(problem.goal <= s for s in frontier):
            return h
        nxt = set()
        for state in frontier:
            for step in executable_steps(theory, state, sequential):
                after = apply_step(theory, state, step)
                if after not in seen:
                    seen.add(after)
                    nxt.add(after)
        if not nxt:
            return None
        frontier = nxt
    return None


def minimal_plans(theory: DomainTheory, problem: Problem, max_horizon: int = 10,
                  sequential: bool = False) -> tuple[int | None, set[Plan]]:
    """The minimal horizon and every plan of that many steps (all step sequences)."""
    h = minimal_horizon(theory, problem, max_horizon, sequential)
    if h is None:
        return None, set()
    plans: set[Plan] = set()

    def extend(state: State, prefix: Plan) -> None:
        if len(prefix) == h:
            if problem.goal <= state:
                plans.add(prefix)
            return
        for step in executable_steps(theory, state, sequential):
            extend(apply_step(theory, state, step), prefix + (step,))

    extend(frozenset(problem.init), ())
    return h, plans


def prune(theory: DomainTheory, problem: Problem, plan: Sequence[frozenset[str]]) -> Plan:
    """Drop idle actions: going backward from the goals, keep an action only when it adds a
    term still needed at its step; needed terms below are the kept actions' preconditions and
    the needed terms no kept action adds."""
    needed = set(problem.goal)
    kept: list[frozenset[str]] = []
    for step in reversed(plan):
        keep = frozenset(n for n in step if theory.actions[n].add & needed)
        adds = set().union(*(theory.actions[n].add for n in keep))
        pres = set().union(*(theory.actions[n].pre for n in keep))
        needed = (needed - adds) | pres
        kept.append(keep)
    return tuple(reversed(kept))
