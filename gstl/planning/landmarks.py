"""Landmarks of a task, for the count of sequential mode (``encodings/landmarks.lp``).

A term Y is a landmark of X with respect to P when every action that adds X without needing P
needs Y: once P is needed and false, X is first made true before P, so by such an action, and Y
must hold before it. From the goals (P = ``root``) this gives the landmark graph that the
encoding follows on every state. Where terms have PDDL predicates, "every such action needs some
term of predicate Q" gives a disjunctive landmark (a group: "the ball is in one of the
grippers").

From the initial state more is known: before goal G is first reached, only actions whose
preconditions are reachable (relaxed) without G can run, so only those count as achievers
(logistics: a package can reach the airport only by the truck that must fetch it first). Such
initial landmarks hold for the plan as a whole, not for every state, so they give a bound on
the horizon only. A term that holds at the start but is a landmark of a term whose own landmark
below is mutex with it must be made true again (the truck must come back) -- the encoding adds
those once the planning graph says which pairs are mutex.

Conditional effects: an effect that adds X is an achiever of X whose preconditions are the
action's and the effect's condition (it fires only where both hold, so whatever every such
achiever needs holds before X is first made true). An action counts once in the shares however
many of its effects achieve landmarks.

Computed here, in Python, because it is a worklist over the landmark graph: written as rules it
is either not stratified or grounds every pair of terms against every achiever (miconic task30:
a minute).
"""

from __future__ import annotations

from collections import defaultdict, deque
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace

from gstl.theory import Action, DomainTheory, Problem

ROOT = "root"
#: Shares are in 1/SCALE of an action, so that fractions stay integers in the encoding.
SCALE = 60


@dataclass(frozen=True)
class Landmarks:
    """What ``encodings/landmarks.lp`` reads, as facts (see its header for their meaning)."""

    edges: frozenset[tuple[str, str, str]]              # (Y, X, P)
    groups: tuple[frozenset[str], ...]                  # disjunctive landmarks, by index
    group_for: frozenset[tuple[int, str, str]]          # (group, X, P)
    shares: Mapping[str | int, int]                     # term, or group index → share
    initial: frozenset[str]                             # initial landmarks (false at the start)
    again: frozenset[tuple[str, str]]                   # (Y, W): Y again if mutex with W
    initial_shares: Mapping[str, int]

    def facts(self, quote: Callable[[str], str]) -> str:
        q = quote
        lines = [f"landmark({q(y)}, {q(x)}, {q(p)})." for y, x, p in sorted(self.edges)]
        for i, members in enumerate(self.groups):
            lines += [f"member(group({i}), {q(y)})." for y in sorted(members)]
        lines += [f"group_for(group({i}), {q(x)}, {q(p)})." for i, x, p in sorted(self.group_for)]
        lines += [f"share({f'group({k})' if isinstance(k, int) else q(k)}, {w})."
                  for k, w in sorted(self.shares.items(), key=str)]
        lines += [f"initial_landmark({q(x)})." for x in sorted(self.initial)]
        lines += [f"again_candidate({q(y)}, {q(w)})." for y, w in sorted(self.again)]
        lines += [f"initial_share({q(k)}, {w})." for k, w in sorted(self.initial_shares.items())]
        return "\n".join(lines) + ("\n" if lines else "")


def _common_pre(serving: list[Action], exclude: str) -> set[str]:
    common = set(serving[0].pre)
    for action in serving[1:]:
        common &= action.pre
    common.discard(exclude)
    return common


def _shares(keys: Iterable[str | int], adders: Mapping[str | int, list[Action]],
            ) -> dict[str | int, int]:
    """SCALE // the largest number of keys one adder of a key achieves."""
    keys = set(keys)
    gain: dict[str, int] = defaultdict(int)
    for key in keys:
        for action in adders.get(key, ()):
            gain[action.name] += 1
    return {key: SCALE // max(gain[a.name] for a in adders[key])
            for key in keys if adders.get(key)}


def achievers(theory: DomainTheory) -> dict[str, list[Action]]:
    """Term -> the actions that may add it, one entry per action. An action that adds the term
    only by conditional effects stands with the terms common to their conditions among its
    preconditions: whichever of them fires, those held before."""
    out: dict[str, list[Action]] = defaultdict(list)
    for action in theory.actions.values():
        for term in sorted(action.may_add):
            if term in action.add:
                out[term].append(action)
                continue
            conditions = [e.condition for e in action.conditional
                          if e.positive and e.term == term]
            out[term].append(replace(action, pre=action.pre | frozenset.intersection(*conditions)))
    return dict(out)


def _reachable_without(theory: DomainTheory, init: frozenset[str], goal: str,
                       ) -> tuple[set[str], set[str]]:
    """Relaxed reachability from init with no action adding goal applied: (terms, actions whose
    preconditions are reachable). A conditional effect is a unit of its own, with the action's
    preconditions and its condition; one that adds goal is not applied, the rest of its action
    is (it may run with the condition false). Over-approximating what is reachable only weakens
    the initial landmarks."""
    reached = set(init) - {goal}
    units: list[tuple[str, frozenset[str], frozenset[str]]] = []   # (action, needs, adds)
    for action in theory.actions.values():
        units.append((action.name, action.pre, frozenset() if goal in action.add else action.add))
        if goal in action.add:
            continue
        for effect in action.conditional:
            if effect.positive and effect.term != goal:
                units.append((action.name, action.pre | effect.condition,
                              frozenset([effect.term])))
    missing = [len(needs - reached) for _, needs, _ in units]
    waiting: dict[str, list[int]] = defaultdict(list)
    for i, (_, needs, _) in enumerate(units):
        for term in needs - reached:
            waiting[term].append(i)
    ready = deque(i for i in range(len(units)) if missing[i] == 0)
    applicable: set[str] = set()
    while ready:
        name, needs, adds = units[ready.popleft()]
        if needs == theory.actions[name].pre:
            applicable.add(name)
        for term in adds - reached:
            reached.add(term)
            for other in waiting.pop(term, ()):
                missing[other] -= 1
                if missing[other] == 0:
                    ready.append(other)
    return reached, applicable


def landmarks(theory: DomainTheory, problem: Problem,
              predicates: Mapping[str, str] | None = None) -> Landmarks:
    """The landmark graph from the goals, its groups (when ``predicates`` gives each term's PDDL
    predicate), the shares, and the initial landmarks with the terms that may be needed again."""
    predicates = predicates or {}
    adders = achievers(theory)

    # the landmark graph, from the goals, for every state
    edges: set[tuple[str, str, str]] = set()
    seen = {(g, ROOT) for g in problem.goal}
    queue = deque(sorted(seen))
    serving_of: dict[tuple[str, str], list[Action]] = {}
    while queue:
        x, p = queue.popleft()
        serving = [a for a in adders.get(x, ()) if p not in a.pre]
        serving_of[(x, p)] = serving
        if not serving:
            continue
        for y in sorted(_common_pre(serving, x)):
            edges.add((y, x, p))
            if (y, x) not in seen:
                seen.add((y, x))
                queue.append((y, x))
    counted = {x for x, _ in seen}
    index: dict[frozenset[str], int] = {}
    group_for: set[tuple[int, str, str]] = set()
    for (x, p), serving in sorted(serving_of.items()):
        if not serving or not predicates:
            continue
        by_predicate: list[dict[str, set[str]]] = []
        for action in serving:
            found: dict[str, set[str]] = defaultdict(set)
            for term in action.pre - {x}:
                if term in predicates:
                    found[predicates[term]].add(term)
            by_predicate.append(found)
        for q in set.intersection(*(set(f) for f in by_predicate)):
            members = frozenset().union(*(f[q] for f in by_predicate))
            if len(members) < 2 or members & counted:
                continue
            group_for.add((index.setdefault(members, len(index)), x, p))
    groups = tuple(sorted(index, key=index.get))
    group_adders: dict[str | int, list[Action]] = {
        i: list({a.name: a for y in sorted(members) for a in adders.get(y, ())}.values())
        for i, members in enumerate(groups)}
    shares = _shares(counted | set(group_adders), {**adders, **group_adders})

    # initial landmarks: first achievers, goal by goal
    initial: set[str] = set()
    again: set[tuple[str, str]] = set()
    for goal in sorted(problem.goal - problem.init):
        _, applicable = _reachable_without(theory, problem.init, goal)
        children: dict[str, set[str]] = defaultdict(set)
        held: dict[str, set[str]] = defaultdict(set)
        seen0 = {(goal, ROOT)}
        queue = deque(seen0)
        while queue:
            x, p = queue.popleft()
            serving = [a for a in adders.get(x, ()) if p not in a.pre and a.name in applicable]
            if not serving:
                continue
            common = _common_pre(serving, x)
            held[x] |= common & problem.init
            for y in sorted(common - problem.init):
                children[x].add(y)
                if (y, x) not in seen0:
                    seen0.add((y, x))
                    queue.append((y, x))
        initial |= {x for x, _ in seen0}
        for x, ys in held.items():
            below, stack = set(), list(children[x])
            while stack:
                w = stack.pop()
                if w not in below:
                    below.add(w)
                    stack.extend(children[w])
            again |= {(y, w) for y in ys for w in below}
    initial_shares = _shares(initial | {y for y, _ in again}, adders)
    return Landmarks(frozenset(edges), groups, frozenset(group_for), shares,
                     frozenset(initial), frozenset(again), initial_shares)
