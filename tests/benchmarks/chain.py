"""Generated table-setting tasks with chains of interference (shared by the benchmark)."""

from __future__ import annotations

from gstl.theory import Action, DomainTheory, Problem


def chain_task(n: int, hands: int = 1) -> tuple[DomainTheory, Problem]:
    """N objects to place. Object i starts beside object i-1 (term beside_i); moving object i
    needs that relation, and moving i-1 (either way) breaks it and leaves i loose (loose_i), as
    the cup's move leaves the fork "left of empty" in the paper. A loose object is placed by
    pushing it instead (like a4). Every order of the objects is a plan, with move or push
    decided by the order; with one hand the minimal horizon is N."""
    terms: list[str] = []
    actions: dict[str, Action] = {}
    agents = [f"hand{h}" for h in range(hands)]
    for i in range(1, n + 1):
        terms += [f"away_{i}", f"beside_{i}", f"placed_{i}", f"loose_{i}"]
    for i in range(1, n + 1):
        disturb_del = {f"beside_{i + 1}"} if i < n else set()
        disturb_add = {f"loose_{i + 1}"} if i < n else set()
        for g in agents:
            suffix = f"_{g}" if hands > 1 else ""
            move = f"move_{i}{suffix}"
            actions[move] = Action(move, frozenset({f"away_{i}", f"beside_{i}"}),
                                   frozenset({f"placed_{i}"} | disturb_add),
                                   frozenset({f"away_{i}", f"beside_{i}"} | disturb_del),
                                   agent=g)
            if i > 1:
                push = f"push_{i}{suffix}"
                actions[push] = Action(push, frozenset({f"away_{i}", f"loose_{i}"}),
                                       frozenset({f"placed_{i}"} | disturb_add),
                                       frozenset({f"away_{i}", f"loose_{i}"} | disturb_del),
                                       agent=g)
    init = frozenset({f"away_{i}" for i in range(1, n + 1)} | {f"beside_{i}" for i in
                                                                range(1, n + 1)})
    goal = frozenset(f"placed_{i}" for i in range(1, n + 1))
    return DomainTheory({t: None for t in terms}, actions), Problem(init, goal)
