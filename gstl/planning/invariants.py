"""At-most-one invariants of a ground task: sets of terms of which no reachable state holds two.

A candidate set gathers the terms of one PDDL predicate that agree on every argument but one
(``(at-robot ?l)``: every cell; ``(at truck1 ?l)``: truck1's places), from the texts ``gstl
import-pddl`` keeps (``gstl.planning.structure``). It is an invariant when the initial state holds
at most one of its terms and no action can raise the count above one: an action adding a member
adds exactly one, and either needs it already (no change) or needs and deletes another member
(the one that was true: the count stays one). Induction over any sequence of actions, so the
invariant holds in every reachable state, whatever the steps a plan is cut into (relaxed
exists-steps included, unlike the planning graph's level mutexes). Rintanen's Madagascar adds
such invariants to its encodings (they are what the planning graph's mutexes give the whole
program); here they are the light program's (``encodings/invariants.lp``). Tasks with
conditional effects get none (not checked for them); theories without PDDL texts neither.
"""

from __future__ import annotations

from gstl.planning.structure import arguments, heads, pddl_texts
from gstl.theory import DomainTheory, Problem


def at_most_one_groups(theory: DomainTheory, problem: Problem) -> list[frozenset[str]]:
    """The candidate sets (module docstring) proved invariant, each of at least two terms, in
    a fixed order."""
    if any(a.conditional for a in theory.actions.values()):
        return []
    candidates: dict[tuple, set[str]] = {}
    for term, text in pddl_texts(theory.extra, "pddl_atom").items():
        if term not in theory.terms:
            continue
        head, args = tuple(heads(text)), arguments(text)
        for i in range(len(args)):
            candidates.setdefault((head, i, tuple(args[:i] + args[i + 1:])), set()).add(term)
    groups = []
    for key in sorted(candidates):
        group = frozenset(candidates[key])
        if len(group) >= 2 and is_at_most_one(theory, problem, group):
            groups.append(group)
    return groups


def is_at_most_one(theory: DomainTheory, problem: Problem, group: frozenset[str]) -> bool:
    """Whether no state reachable from the initial one holds two terms of ``group`` (the
    inductive check of the module docstring: sound, not complete)."""
    if len(problem.init & group) > 1:
        return False
    for action in theory.actions.values():
        added = action.add & group
        if not added:
            continue
        if len(added) > 1:
            return False
        (new,) = added
        removed = (action.delete - action.add) & group & action.pre
        if new not in action.pre and not removed:
            return False
    return True


def invariant_facts(groups: list[frozenset[str]], quote) -> str:
    """``invariant_member(G, T)`` facts for ``encodings/invariants.lp`` (G numbers the sets)."""
    return "".join(f"invariant_member({g}, {quote(t)}).\n"
                   for g, group in enumerate(groups) for t in sorted(group))


__all__ = ["at_most_one_groups", "invariant_facts", "is_at_most_one"]
