"""Breadth-first reference search for minimal parallel plans (small domains only).

It enumerates every executable step (a non-empty set of pairwise non-interfering applicable
actions, as the simulator defines them) from every state, level by level, so it finds the
shortest parallel plans without any planning-graph reasoning. It serves as the oracle the
proposer is compared with: same minimal horizon, and the same plans once idle actions are
pruned (``prune``), because graph extraction never chooses an action no subgoal needs.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from itertools import combinations

from gstl.planning.simulator import State, apply_step, interference, ordered_conflict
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


def exists_steps(theory: DomainTheory, state: State, order: dict[str, int],
                 ) -> Iterator[list[str]]:
    """The steps of exists-step semantics (the reference of ``exists_step.lp`` and
    ``exists_chain.lp``): every non-empty set of applicable actions in which none disturbs a
    later one in the fixed ``order`` (action → place), and no agent acts twice."""
    applicable = sorted((a for a in theory.actions.values() if a.pre <= state),
                        key=lambda a: order[a.name])
    for size in range(1, len(applicable) + 1):
        for acts in combinations(applicable, size):
            if any(x.agent is not None and x.agent == y.agent for x, y in combinations(acts, 2)):
                continue
            if all(ordered_conflict(x, y) is None for x, y in combinations(acts, 2)):
                yield [a.name for a in acts]


def minimal_horizon(theory: DomainTheory, problem: Problem, max_horizon: int = 10,
                    sequential: bool = False,
                    steps: Callable[[State], Iterable[Iterable[str]]] | None = None,
                    ) -> int | None:
    """The fewest parallel steps that reach the goals (None: none within ``max_horizon``).
    ``steps`` gives the steps of another semantics (default: :func:`executable_steps`)."""
    if steps is None:
        def steps(state: State) -> Iterator[frozenset[str]]:
            return executable_steps(theory, state, sequential)

    frontier = {frozenset(problem.init)}
    seen = set(frontier)
    for h in range(max_horizon + 1):
        if any(problem.goal <= s for s in frontier):
            return h
        nxt = set()
        for state in frontier:
            for step in steps(state):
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


def _kept(theory: DomainTheory, problem: Problem, plan: Sequence[frozenset[str]]) -> Plan:
    """One backward pass of ``prune``, with the states of ``plan`` itself."""
    states = [frozenset(problem.init)]
    for step in plan:
        states.append(apply_step(theory, states[-1], step))
    needed, needed_false = set(problem.goal), set()
    kept: list[frozenset[str]] = []
    for k in range(len(plan), 0, -1):
        before = states[k - 1]
        fired = {n: theory.actions[n].effects_in(before) for n in plan[k - 1]}
        added = set().union(*(adds for adds, _ in fired.values()))
        deleted = set().union(*(dels for _, dels in fired.values()))
        keep = frozenset(n for n, (adds, dels) in fired.items()
                         if adds & needed or dels & needed_false)
        below = {t for t in needed if t not in added}
        below_false = {c for c in needed_false if c not in deleted}
        for name in plan[k - 1]:
            action = theory.actions[name]
            if name in keep:
                below |= action.pre
            for effect in action.conditional:
                fires = effect.condition <= before
                target = needed if effect.positive else needed_false
                threat = needed_false if effect.positive else needed
                if fires and name in keep and effect.term in target:
                    below |= effect.condition     # the effect supports: its condition too
                if effect.term in threat:
                    below_false |= effect.condition - before   # it must not fire
        kept.append(keep)
        needed, needed_false = below, below_false
    return tuple(reversed(kept))


def prune(theory: DomainTheory, problem: Problem, plan: Sequence[frozenset[str]]) -> Plan:
    """Drop idle actions: going backward from the goals, keep an action only when, in the state
    where it runs, it adds a term still needed at its step or removes one needed false there.
    Needed below: the kept actions' preconditions, the needed terms nothing adds, and the
    conditions of the effects that add needed terms (remove terms needed false). Needed false
    below: for an effect of a chosen action that would delete a needed term (add a term needed
    false), every term of its condition that is false before the step; and the terms needed
    false that nothing removes. The shorter plan passes through other states, so its effects may
    fire differently: the pass is repeated until nothing is dropped (once without conditional
    effects). Mirrors the relevance of ``encodings/extraction.lp``."""
    current = tuple(frozenset(step) for step in plan)
    while True:
        kept = _kept(theory, problem, current)
        if kept == current:
            return kept
        current = kept
