"""Sound effects with conditions (gstl.mining.effects) against the observations they explain."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.mining.effects import Observed, sound_effects
from gstl.theory import Action, ConditionalEffect

TERMS = ("a_left_b", "b_right_a", "a_left_empty", "c_top_b", "c_front_empty")
MENTIONS = {"a_left_b": frozenset({"a", "b"}), "b_right_a": frozenset({"a", "b"}),
            "a_left_empty": frozenset({"a"}), "c_top_b": frozenset({"b", "c"}),
            "c_front_empty": frozenset({"c"})}

state = st.frozensets(st.sampled_from(TERMS))
observed = st.builds(Observed, state, state, st.frozensets(st.sampled_from("abc"), min_size=1))


def as_action(effects) -> Action:
    return Action("x", frozenset(), effects.add, effects.delete, conditional=effects.conditional)


def after(action: Action, before: frozenset[str]) -> frozenset[str]:
    adds, deletes = action.effects_in(before)
    return (before - deletes) | adds


@settings(max_examples=300, deadline=None)
@given(st.lists(observed, min_size=1, max_size=5))
def test_effects_never_claim_what_was_not_seen(obs):
    effects = sound_effects(obs, TERMS, MENTIONS, rank=lambda t: (t,))
    action = as_action(effects)
    for o in obs:
        predicted = after(action, o.before)
        assert predicted <= o.after  # every term the theory says holds did hold
        if effects.exact:
            assert predicted == o.after
    # a relation of a moved object ends unless some demonstration shows it surviving the move
    moved = frozenset().union(*(o.moved for o in obs))
    for term in TERMS:
        survives = any(term in o.before and term in o.after for o in obs)
        if MENTIONS[term] & moved and not survives and not all(term in o.after for o in obs):
            assert term in action.may_delete


def test_the_papers_a1_gets_one_conditional_add():
    """Moving the cup: where the fork was left of the cup it ends up left of nothing."""
    where_fork_was_moved = Observed(frozenset({"cup_back_plate"}),
                                    frozenset({"cup_top_plate"}), frozenset({"cup"}))
    where_fork_stood = Observed(frozenset({"cup_back_plate", "fork_left_cup"}),
                                frozenset({"cup_top_plate", "fork_left_empty"}),
                                frozenset({"cup"}))
    mentions = {"cup_back_plate": frozenset({"cup", "plate"}),
                "cup_top_plate": frozenset({"cup", "plate"}),
                "fork_left_cup": frozenset({"fork", "cup"}),
                "fork_left_empty": frozenset({"fork"}),
                "spoon_left_fork": frozenset({"spoon", "fork"})}
    effects = sound_effects([where_fork_was_moved, where_fork_stood], mentions, mentions,
                            rank=lambda t: (t,))
    assert effects.exact
    assert effects.add == {"cup_top_plate"}
    assert effects.delete == {"cup_back_plate", "fork_left_cup"}
    assert effects.conditional == {ConditionalEffect("fork_left_empty",
                                                     frozenset({"fork_left_cup"}), True)}


def test_no_condition_separates_then_the_add_is_left_out():
    same_before = frozenset({"a_left_b"})
    obs = [Observed(same_before, frozenset({"a_left_b", "c_top_b"}), frozenset({"c"})),
           Observed(same_before, frozenset({"a_left_b"}), frozenset({"c"}))]
    effects = sound_effects(obs, TERMS, MENTIONS, rank=lambda t: (t,))
    assert not effects.exact and "c_top_b" not in as_action(effects).may_add
