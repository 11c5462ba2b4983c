"""Random small planning tasks (hypothesis), for property tests against the reference."""

from __future__ import annotations

from hypothesis import strategies as st

from gstl.planning.reference import minimal_horizon
from gstl.theory import Action, ConditionalEffect, DomainTheory, Problem

TERMS = ("p", "q", "r", "s", "u")


@st.composite
def tasks(draw, max_actions: int = 4, conditional: bool = False):
    terms = TERMS[: draw(st.integers(3, len(TERMS)))]
    subset = st.frozensets(st.sampled_from(terms), max_size=2)
    effects = st.builds(ConditionalEffect, st.sampled_from(terms),
                        st.frozensets(st.sampled_from(terms), min_size=1, max_size=2),
                        st.booleans())
    actions = {}
    for i in range(draw(st.integers(2 if conditional else 1, max_actions))):
        name = f"a{i}"
        add = draw(st.frozensets(st.sampled_from(terms), min_size=0 if conditional else 1,
                                 max_size=2))
        cond = draw(st.frozensets(effects, max_size=2)) if conditional else frozenset()
        if not add and not cond:
            add = frozenset({draw(st.sampled_from(terms))})
        actions[name] = Action(name, draw(subset), add, draw(subset),
                               agent=draw(st.sampled_from([None, "left", "right"])),
                               conditional=cond)
    init = draw(st.frozensets(st.sampled_from(terms), max_size=3))
    goal = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=2 if conditional else 3))
    if conditional and goal <= init:
        init = init - {min(goal)}       # something to do
    return DomainTheory({t: None for t in terms}, actions), Problem(init, goal)


STRIPS_TERMS = tuple("abcdefg")


@st.composite
def strips_tasks(draw):
    """Up to 7 terms and 9 actions: larger than tasks() so that LM-cut finds
    several cuts and their costs interact."""
    terms = STRIPS_TERMS[: draw(st.integers(3, len(STRIPS_TERMS)))]
    some = st.frozensets(st.sampled_from(terms), max_size=3)
    actions = {}
    for i in range(draw(st.integers(1, 9))):
        add = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=2))
        actions[f"a{i}"] = Action(f"a{i}", draw(some), add, draw(some))
    init = draw(st.frozensets(st.sampled_from(terms), max_size=3))
    goal = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=4))
    return DomainTheory({t: None for t in terms}, actions), Problem(init, goal)


def optimal_length(theory: DomainTheory, problem: Problem) -> int | None:
    """Breadth-first over every state (at most 2^7): exhaustive, None when no plan exists."""
    return minimal_horizon(theory, problem, max_horizon=2 ** len(theory.terms),
                           sequential=True)
