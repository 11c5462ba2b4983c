"""The paper's table-setting vocabulary (Section 6.1, eq. "knowledge base"), for the legend.

Mined terms get content names (``cup_back_plate``); this maps them back to the paper's s1…s4,
s1*…s3*, a1'…a4' and recognises mined actions that are the paper's a1…a4 (same precondition,
hand and effect terms).
"""

from __future__ import annotations

from gstl.logic.ast import And, Atom, Empty, Formula, Neighbor, Neighbourhood, Quant, child2, near
from gstl.mining.terms import term_name


def hand_term(obj: str, agent: str = "hand") -> Formula:
    """C²∃(hand ∧ N∃^⟨*,*,*⟩ obj)."""
    return child2(And(Atom(agent), Neighbor(Quant.EXISTS, Neighbourhood(name="any"), Atom(obj))))


#: The paper's terms by its names (``s1star`` is s1*, ``a1p`` is a1′), as in asp/table_setting.
TERMS: dict[str, Formula] = {
    "s1": child2(near("cup", "back", "plate")),
    "s2": child2(near("fork", "left", "cup")),
    "s3": child2(near("spoon", "left", "fork")),
    "s4": child2(near("fork", "left", Empty())),
    "s1star": child2(near("cup", "top", "plate")),
    "s2star": child2(near("fork", "left", "plate")),
    "s3star": child2(near("spoon", "right", "plate")),
    "a1p": hand_term("cup"),
    "a2p": hand_term("fork"),
    "a3p": hand_term("spoon"),
    "a4p": hand_term("plate"),
}

#: action → (precondition, hand term, effect), in the paper's names.
ACTIONS: dict[str, tuple[str, str, str]] = {
    "a1": ("s1", "a1p", "s1star"),
    "a2": ("s2", "a2p", "s2star"),
    "a3": ("s3", "a3p", "s3star"),
    "a4": ("s4", "a4p", "s2star"),
}


def mined_names() -> dict[str, str]:
    """Paper name → the mined (content) name of the same term."""
    return {paper: term_name(f) for paper, f in TERMS.items()}


def paper_action(pre: str, hand: str, effect: str) -> str | None:
    """The paper's action with these (mined-name) precondition, hand and effect terms."""
    names = mined_names()
    for action, (p, h, e) in ACTIONS.items():
        if (names[p], names[h], names[e]) == (pre, hand, effect):
            return action
    return None


def paper_term(name: str) -> str | None:
    """The paper's name of a mined term, if it has one."""
    for paper, mined in mined_names().items():
        if mined == name:
            return paper
    return None
