"""Mining messy demonstrations: two hands over a crowded table, jitter, carrying, holds.

The frame tables are written here with numpy (30 fps, metres): every box jitters as a real
RGB-D detector's do (AR(1) noise per axis with std 0.3/0.9/0.5 cm, frame-to-frame 95th
percentile about 0.5/1.7/0.6 cm) and drifts slowly.
"""

from __future__ import annotations

import json
import logging
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.frames import FrameTable, write_frame_table
from gstl.logic.ast import child2, near
from gstl.mining.consistency import Bounds, inconsistent_pairs
from gstl.mining.episodes import episodes
from gstl.mining.generalise import (
    SHARED,
    MinedAction,
    check_consistency,
    mine,
    parametric_formula,
    replay,
)
from gstl.mining.hands import (
    Motion,
    hand_signals,
    hysteresis,
    moving_objects,
    smoothed_velocity,
    through_unseen,
)
from gstl.mining.paper import TERMS
from gstl.mining.terms import describe, make_term
from gstl.theory import Action
from tests.helpers.takes import (  # noqa: F401 - the takes the tests below are written on
    BOWL,
    CUP,
    FAR,
    FPS,
    ONTOLOGY,
    PLATE,
    SPOON,
    SPOON_RIGHT_OF_PLATE,
    WHISK,
    Box,
    N,
    Take,
    carry,
    grip,
    lifted,
)


def two_hands() -> Take:
    """The right hand moves the spoon from left of the cup to right of the plate, then lifts
    the cup and puts it back; the left hand rests by the whisk and holds the bowl still."""
    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON), "plate_1": ("plate", PLATE),
                 "bowl_1": ("bowl", BOWL), "whisk_1": ("whisk", WHISK),
                 "right_hand_1": ("hand", FAR), "left_hand_1": ("hand", FAR)})
    beside = (0.32, 0.40, 0.87, 0.95, 0.0, 0.08)  # 4 cm from the whisk: near, no contact
    take.hold("left_hand_1", 0, N - 1, beside)
    take.hold("left_hand_1", 150, 450, (0.13, 0.21, 0.74, 0.82, 0.07, 0.15))  # on the bowl
    end = carry(take, "right_hand_1", "spoon_1", 60, SPOON, SPOON_RIGHT_OF_PLATE)
    carry(take, "right_hand_1", "cup_1", end + 40, CUP, CUP, up=0.15)
    return take


def plate_carried() -> Take:
    """One hand holds the cup on the plate and carries both until the plate is left of the
    spoon: the hand never touches the plate."""
    plate: Box = (0.40, 0.60, 0.30, 0.50, 0.0, 0.04)  # thick: an Allen tolerance of 1 cm
    cup: Box = (0.46, 0.54, 0.36, 0.44, 0.04, 0.14)  # (2 cm with its margin) needs that
    spoon: Box = (0.90, 0.92, 0.32, 0.48, 0.0, 0.02)
    moved = (0.46 + 0.26, 0.54 + 0.26, 0.36, 0.44, 0.04, 0.14)
    take = Take({"cup_1": ("cup", cup), "plate_1": ("plate", plate), "spoon_1": ("spoon", spoon),
                 "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "cup_1", 100, cup, moved, riders=("plate_1",), up=0.05)
    return take


@pytest.fixture(scope="module")
def crowded():
    tables = [two_hands().table(seed) for seed in (1, 2)]
    return mine(tables, ONTOLOGY, fps=[FPS] * 2, names=["take1", "take2"])


def test_two_hands_are_two_agents_and_only_the_real_move_is_an_action(crowded):
    assert [a.name for a in crowded.actions] == ["move_spoon_1_by_right_hand_1"]
    action = crowded.actions[0].action
    assert action.agent == "right_hand_1" and action.agent_type == "hand"
    assert action.pre == {"spoon_left_cup"} and "spoon_right_plate" in action.add
    assert {"spoon_left_cup", "cup_right_spoon"} <= action.delete
    assert action.support == 2
    for demo in crowded.demos:
        assert all(step.ok for step in replay(crowded, demo)), demo.name


def test_every_manipulation_is_an_episode(crowded):
    for demo in crowded.demos:
        got = [(e.agent, e.object, e.kind) for e in demo.episodes]
        assert got == [("right_hand_1", "spoon_1", "moved"),
                       ("left_hand_1", "bowl_1", "held"),
                       ("right_hand_1", "cup_1", "moved and put back")], demo.name
        held = demo.episodes[1]
        assert abs(held.first - 151) <= 3 and abs(held.last - 451) <= 3


def test_json_report_contract(crowded, tmp_path, capsys):
    paths = []
    for seed in (1, 2):
        path = tmp_path / f"take{seed}.csv"
        write_frame_table(two_hands().table(seed), path)
        (tmp_path / f"take{seed}.json").write_text('{"fps": 30}')
        paths.append(str(path))
    onto = tmp_path / "ontology.txt"
    onto.write_text("tool : scene\nbody_part : scene\ncup : tool\nplate : tool\nspoon : tool\n"
                    "bowl : tool\nwhisk : tool\nhand : body_part\n")
    assert main(["mine", *paths, "--ontology", str(onto), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    (action,) = report["actions"]
    assert action["name"] == "move_spoon_1_by_right_hand_1" and action["object"] == "spoon"
    assert {"pre", "add", "del"} <= set(action)
    assert [i["demo"] for i in action["instances"]] == ["take1", "take2"]
    assert all(i["agent"] == "right_hand_1" and i["first"] < i["last"]
               for i in action["instances"])
    episodes = report["demos"][0]["episodes"]
    assert [(e["agent"], e["object"], e["kind"], e["action"]) for e in episodes] == [
        ("right_hand_1", "spoon_1", "moved", "move_spoon_1_by_right_hand_1"),
        ("left_hand_1", "bowl_1", "held", None),
        ("right_hand_1", "cup_1", "moved and put back", None)]
    assert all(isinstance(e["first"], int) and e["first"] <= e["last"] for e in episodes)


def test_the_old_proximity_reading_would_merge_the_hands():
    """At ε = 6 cm the left hand is 'near' the whisk whenever it rests; by contact, never."""
    table = two_hands().table(1)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = hands.pairs.index((table.objects.index("left_hand_1"), table.objects.index("whisk_1")))
    assert not hands.engaged[:, q].any()
    loose = hand_signals(table, {"hand"}, Motion(contact=0.06, contact_margin=0.0, fps=FPS))
    rest = np.r_[0:150, 452:N]  # the left hand rests beside the whisk, off the bowl
    assert loose.engaged[rest, q].mean() > 0.9


def test_an_object_carried_through_another_is_moved_with_it():
    table = plate_carried().table(4)
    result = mine([table], ONTOLOGY, fps=[FPS], names=["carry"])
    (action,) = result.actions
    assert action.name == "move_plate_1" and action.action.agent == "right_hand_1"
    assert action.key == ("hand_plate", "spoon_right_empty", "spoon_right_plate")
    assert action.occurrences[0].moved == {"plate", "cup"}
    assert "cup_top_plate" not in action.action.delete  # seen surviving the move
    assert all(step.ok for step in replay(result, result.demos[0]))
    from gstl.mining.report import episode_action

    demo = result.demos[0]
    got = {(e.object, e.kind, episode_action(result, demo, e), e.carried)
           for e in demo.episodes}
    # one manipulation: the hand holds the cup, the plate rides along inside that episode
    assert got == {("cup_1", "moved", "move_plate_1", ("plate_1",))}
    # without carrying, the hand never handles the plate: the move is not explained
    rigid = hand_signals(table, {"hand"}, Motion(speed=1e9, fps=FPS))
    q = rigid.pairs.index((table.objects.index("right_hand_1"), table.objects.index("plate_1")))
    assert not rigid.engaged[:, q].any()


def test_jitter_alone_is_not_motion():
    still = Take({"cup_1": ("cup", CUP), "plate_1": ("plate", PLATE)}).table(7)
    hands = hand_signals(still, {"hand"}, Motion(fps=FPS))
    assert not hands.moving.any()
    moving = two_hands().table(1)
    spoon = moving.objects.index("spoon_1")
    motion = hand_signals(moving, {"hand"}, Motion(fps=FPS)).moving[:, spoon]
    assert motion[105:175].all() and not motion[:90].any() and not motion[200:300].any()


def test_a_take_without_action_is_a_warning(tmp_path, capsys, caplog):
    take = Take({"cup_1": ("cup", CUP), "plate_1": ("plate", PLATE),
                 "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "cup_1", 100, CUP, CUP, up=0.15)
    path = tmp_path / "pour.csv"
    write_frame_table(take.table(4), path)
    out = tmp_path / "domain.lp"
    with caplog.at_level(logging.WARNING, logger="gstl.mining"):
        assert main(["mine", str(path), "--fps", "30", "-o", str(out)]) == 0
    assert "no action found" in caplog.text
    assert out.read_text().startswith("%")
    capsys.readouterr()
    assert main(["mine", str(path), "--fps", "30", "--json"]) == 0
    (episode,) = json.loads(capsys.readouterr().out)["demos"][0]["episodes"]
    assert episode["kind"] == "moved and put back" and episode["action"] is None


# --------------------------------------------------------------------------- hysteresis


def reference_hysteresis(on, off, initial):
    state, out = initial, []
    for a, b in zip(on, off, strict=True):
        state = True if a else False if b else state
        out.append(state)
    return out


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(st.booleans(), st.booleans()), min_size=1, max_size=40),
       st.booleans())
def test_hysteresis_matches_a_loop(events, initial):
    on = np.array([a for a, _ in events])
    off = np.array([b for _, b in events])
    got = hysteresis(on[None], off[None], np.array([initial]), axis=-1)[0]
    assert got.tolist() == reference_hysteresis(on, off, initial)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from([0, 1, 2, 3, 4, 5, 7, 9, 10, 12]), min_size=2, max_size=40))
def test_a_relation_ends_only_beyond_the_margin(gaps_cm):
    """The spoon at a gap of g cm left of the cup: 'spoon_left_cup' starts below ε = 6 cm and
    ends only above ε + margin = 8 cm (read frame by frame: the hysteresis alone)."""
    from gstl.mining.terms import spatial_terms

    n = len(gaps_cm)
    boxes = np.empty((n, 2, 6))
    boxes[:, 0] = CUP
    for t, g in enumerate(gaps_cm):
        x1 = CUP[0] - g / 100
        boxes[t, 1] = (x1 - 0.02, x1, *SPOON[2:])
    table = FrameTable(1, ("cup_1", "spoon_1"), ("cup", "spoon"), boxes)
    signals = spatial_terms(table, ONTOLOGY, general=False, still=False)
    got = signals.signals[:, signals.index["spoon_left_cup"]].tolist()
    assert got == reference_hysteresis([g < 6 for g in gaps_cm], [g > 8 for g in gaps_cm],
                                       False)


# --------------------------------------------------------------------------- Definition 4


def _mined(name, pre, hand, effect, overlap_pre=(1, 1), agent="hand_1"):
    terms = {t: make_term(describe(f), "pair") for t, f in
             (("pre", pre), ("effect", effect))}
    terms["hand"] = make_term(describe(hand), "hand")
    names = {k: v.name for k, v in terms.items()}
    action = Action(name, frozenset({names["pre"]}), frozenset({names["effect"]}),
                    frozenset({names["pre"]}), agent=agent, hand_term=names["hand"],
                    overlap_pre=overlap_pre, overlap_effect=(1, 1), hand_duration=(3, 4))
    key = (names["hand"], names["pre"], names["effect"])
    return MinedAction(action, key, []), {t.name: t for t in terms.values()}


def test_definition_4_fails_for_exclusive_effects_after_the_same_hand_run():
    """From the same precondition and hand term, 'cup on plate' and 'cup left of plate' cannot
    both follow: with the situation shared the pair is inconsistent; with fresh parameters (the
    old check) it never was."""
    left = child2(near("cup", "left", "plate"))
    onto, t1 = _mined("onto", TERMS["s1"], TERMS["a1p"], TERMS["s1star"])
    beside, t2 = _mined("beside", TERMS["s1"], TERMS["a1p"], left)
    single = {"cup", "plate"}
    kept, report = check_consistency([onto, beside], {**t1, **t2}, single)
    assert report == [("beside", "onto", "onto")] and [a.name for a in kept] == ["beside"]
    formulas = {"onto": parametric_formula(TERMS["s1"], TERMS["a1p"], TERMS["s1star"]),
                "beside": parametric_formula(TERMS["s1"], TERMS["a1p"], left)}
    assert inconsistent_pairs(formulas, single=single) == []
    assert inconsistent_pairs(formulas, single=single,
                              shared={("beside", "onto"): SHARED}) == [("beside", "onto")]
    # two hands are two situations: nothing shared, nothing inconsistent
    other, t3 = _mined("beside", TERMS["s1"], TERMS["a1p"], left, agent="hand_2")
    assert check_consistency([onto, other], {**t1, **t3}, single)[1] == []


def test_definition_4_fails_when_learned_bounds_contradict():
    """An action and one with the converse effect (compatible terms) from the same
    precondition and hand term, whose learned precondition overlaps are disjoint."""
    below = child2(near("plate", "below", "cup"))
    quick, t1 = _mined("quick", TERMS["s1"], TERMS["a1p"], TERMS["s1star"],
                       overlap_pre=(Fraction(2, 5), Fraction(3, 5)))
    slow, t2 = _mined("slow", TERMS["s1"], TERMS["a1p"], below, overlap_pre=(1, Fraction(6, 5)))
    same, t3 = _mined("same", TERMS["s1"], TERMS["a1p"], below,
                      overlap_pre=(Fraction(1, 2), 1))
    terms = {**t1, **t2, **t3}
    single = {"cup", "plate"}
    assert check_consistency([quick, slow], terms, single)[1] == [("quick", "slow", "slow")]
    assert check_consistency([quick, same], terms, single)[1] == []
    assert inconsistent_pairs(
        {"quick": parametric_formula(TERMS["s1"], TERMS["a1p"], TERMS["s1star"]),
         "slow": parametric_formula(TERMS["s1"], TERMS["a1p"], below)},
        {"quick": Bounds((3, 4), ((Fraction(2, 5), Fraction(3, 5)), (1, 1))),
         "slow": Bounds((3, 4), ((1, Fraction(6, 5)), (1, 1)))}, single) == []


def test_two_hands_at_once_plan_in_one_parallel_step():
    """The right hand moves the spoon while the left hand moves the whisk to the bowl's other
    side: each action learns only its own changes (the other hand's are no evidence), replay
    explains both, and the planner runs the two moves in one step, one per hand."""
    from dataclasses import replace

    from gstl.mining.scene import common_goal, scene_terms
    from gstl.planning.loop import Planner
    from gstl.planning.proposer import Proposer
    from gstl.theory import Problem

    whisk_left: Box = (0.06, 0.08, 0.72, 0.84, 0.0, 0.03)  # 2 cm left of the bowl

    def take() -> Take:
        t = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                  "plate_1": ("plate", PLATE), "bowl_1": ("bowl", BOWL),
                  "whisk_1": ("whisk", WHISK), "right_hand_1": ("hand", FAR),
                  "left_hand_1": ("hand", FAR)})
        carry(t, "right_hand_1", "spoon_1", 60, SPOON, SPOON_RIGHT_OF_PLATE)
        carry(t, "left_hand_1", "whisk_1", 100, WHISK, whisk_left)
        return t

    result = mine([take().table(s) for s in (1, 2)], ONTOLOGY, fps=[FPS] * 2,
                  names=["t1", "t2"])
    spoon, whisk = (a.action for a in result.actions)
    assert spoon.agent == "right_hand_1" and whisk.agent == "left_hand_1"
    assert not any("whisk" in t or "bowl" in t for t in spoon.add | spoon.delete)
    assert not any("spoon" in t for t in whisk.add | whisk.delete)
    for demo in result.demos:
        assert all(step.ok for step in replay(result, demo)), demo.name
    first = result.demos[0].signals
    init = scene_terms(first, first.first_frame, "init")
    goal = common_goal([d.signals for d in result.demos])
    theory = replace(result.theory, terms={**result.theory.terms, **init, **goal})
    problem = Problem(frozenset(init), frozenset(goal), 40)
    (candidate,) = Proposer(theory, problem).all_minimal()
    assert candidate.steps == (frozenset({spoon.name, whisk.name}),)
    plan = Planner(theory, problem, durations={n: (5, 5) for n in theory.actions}).plan()
    assert plan.status == "feasible"
    assert {s["agent"] for s in plan.plan} == {"right_hand_1", "left_hand_1"}
    assert len({s["start"] for s in plan.plan}) == 1  # at the same time


# --------------------------------------------------------------------------- detector dropouts


def reference_through_unseen(state, unseen):
    """A loop: an unseen frame keeps the contact iff the next seen frame has it."""
    out = []
    for t, (s, u) in enumerate(zip(state, unseen, strict=True)):
        if not u:
            out.append(s)
            continue
        nxt = next((k for k in range(t, len(state)) if not unseen[k]), None)
        out.append(bool(s and nxt is not None and state[nxt]))
    return out


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(st.booleans(), st.booleans()), min_size=1, max_size=40))
def test_through_unseen_matches_a_loop(frames):
    state = np.array([a for a, _ in frames])
    unseen = np.array([b for _, b in frames])
    got = through_unseen(state[:, None], unseen[:, None])[:, 0]
    assert got.tolist() == reference_through_unseen(state.tolist(), unseen.tolist())


def moved_cup(lost: tuple[int, int] | None = None, who: str = "right_hand_1") -> FrameTable:
    take = Take({"cup_1": ("cup", CUP), "plate_1": ("plate", PLATE),
                 "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "cup_1", 100, CUP, (0.60, 0.68, 0.40, 0.48, 0.02, 0.12))
    table = take.table(11)
    if lost is not None:  # the detector loses one box while the hand grips the cup
        boxes = table.boxes.copy()
        boxes[lost[0]:lost[1], table.objects.index(who)] = np.nan
        table = FrameTable(1, table.objects, table.types, boxes)
    return table


@pytest.mark.parametrize("who", ["right_hand_1", "cup_1"])
def test_a_grasp_survives_the_detector_losing_a_box(who):
    """Frames 165-179 (0.5 s, mid-carry) without the hand's or the cup's box: one episode."""
    table = moved_cup((165, 180), who)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = hands.pairs.index((table.objects.index("right_hand_1"), table.objects.index("cup_1")))
    assert hands.engaged[120:240, q].all()
    found = [(e.object, e.kind) for e in episodes(table, hands, 0.05, FPS)]
    assert found == [("cup_1", "moved")]


def test_a_box_lost_after_the_release_ends_the_contact():
    """The hand leaves at frame 240; losing the cup from 235 on does not extend the grasp."""
    table = moved_cup((235, N), "cup_1")
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = hands.pairs.index((table.objects.index("right_hand_1"), table.objects.index("cup_1")))
    assert not hands.engaged[235:, q].any()


def test_an_object_moving_with_the_hand_stays_held_through_a_wider_gap():
    """Mid-carry the boxes' gap opens to 3.5 cm (beyond the 3 cm release) for 8 frames while
    cup and hand move together: still one grasp. The same gap at rest releases."""
    take = Take({"cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "cup_1", 100, CUP, (0.70, 0.78, 0.40, 0.48, 0.0, 0.10))
    # a 3.5 cm gap mid-carry (frames 170-177) and at rest in the grasp (frames 125-132)
    for a, b in ((170, 178), (125, 133)):
        hand = take.boxes["right_hand_1"][a:b]
        cup_top = take.boxes["cup_1"][a:b, 5]
        lift = cup_top + 0.035 - hand[:, 4]
        hand[:, 4] += lift
        hand[:, 5] += lift
    table = take.table(3)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = hands.pairs.index((table.objects.index("right_hand_1"), table.objects.index("cup_1")))
    assert hands.moving[170:178, table.objects.index("cup_1")].all()
    assert hands.engaged[170:178, q].all()
    assert not hands.engaged[126:132, q].any()


# --------------------------------------------------------------------------- episode rules


def test_a_touch_shorter_than_a_second_is_no_episode():
    """The hand brushes the plate for 20 frames on its way; only the cup's move is one."""
    take = Take({"cup_1": ("cup", CUP), "plate_1": ("plate", PLATE),
                 "right_hand_1": ("hand", FAR)})
    take.hold("right_hand_1", 30, 49, grip(PLATE))
    carry(take, "right_hand_1", "cup_1", 100, CUP, (0.40, 0.48, 0.20, 0.28, 0.0, 0.10))
    table = take.table(5)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = hands.pairs.index((table.objects.index("right_hand_1"), table.objects.index("plate_1")))
    assert hands.engaged[32:48, q].all()  # a real contact...
    found = [(e.object, e.kind) for e in episodes(table, hands, 0.05, FPS)]
    assert found == [("cup_1", "moved")]  # ...but no manipulation
    longer = [(e.object, e.kind) for e in episodes(table, hands, 0.05, FPS, min_episode=0.5)]
    assert longer == [("plate_1", "held"), ("cup_1", "moved")]



@pytest.fixture(scope="module")
def spoon_signals():
    from gstl.mining.always import denoise
    from gstl.mining.terms import spatial_terms

    take = Take({"plate_1": ("plate", PLATE), "spoon_1": ("spoon", SPOON),
                 "cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "spoon_1", 60, SPOON, SPOON_RIGHT_OF_PLATE)
    return denoise(spatial_terms(take.table(8), ONTOLOGY))


@settings(max_examples=60, deadline=None)
@given(st.integers(-40, N + 40), st.integers(0, 60))
def test_settled_state_is_the_majority_beside_a_frame(spoon_signals, lo, width):
    """The state read beside a hand run: the state terms holding in more than half of the
    frames lo..lo+width inside the table (the nearest frame when none is inside)."""
    from gstl.mining.generalise import STATE_KINDS, settled

    s = spoon_signals
    hi = lo + width
    frames = [f for f in range(lo, hi + 1) if s.first_frame <= f <= s.last_frame]
    if not frames:
        nearest = min(max(lo, s.first_frame), s.last_frame)
        assert settled(s, lo, hi) == s.at(nearest, STATE_KINDS)
        return
    counts: dict[str, int] = {}
    for f in frames:
        for name in s.at(f, STATE_KINDS):
            counts[name] = counts.get(name, 0) + 1
    assert settled(s, lo, hi) == {n for n, c in counts.items() if 2 * c > len(frames)}


def shifted(box: Box, dx: float = 0.0, dy: float = 0.0) -> Box:
    return (box[0] + dx, box[1] + dx, box[2] + dy, box[3] + dy, box[4], box[5])


@pytest.mark.parametrize("pushed", [True, False])
def test_an_object_pushed_slower_than_drift_moves_only_with_the_hand(pushed):
    """The hand on the cup for 400 frames while the cup's box travels 12 cm (0.9 cm/s, far
    below the speed threshold). Pushed, the hand's box travels with it: the cup moved, and
    the move ends "cup_left_plate". Held still while the measurement slides (the hand stays
    put): no motion, a held episode, no action."""
    take = Take({"cup_1": ("cup", CUP), "plate_1": ("plate", PLATE),
                 "right_hand_1": ("hand", FAR)})
    end = shifted(CUP, dx=0.12)  # 4 cm left of the plate
    take.glide("right_hand_1", 60, 79, FAR, grip(CUP))
    take.glide("cup_1", 80, 479, CUP, end)
    take.after("cup_1", 480, end)
    if pushed:
        take.glide("right_hand_1", 80, 479, grip(CUP), grip(end))
        take.hold("right_hand_1", 480, 499, grip(end))
        take.glide("right_hand_1", 500, 519, grip(end), FAR)
    else:
        take.hold("right_hand_1", 80, 499, grip(CUP))
        take.glide("right_hand_1", 500, 519, grip(CUP), FAR)
    take.after("right_hand_1", 520, FAR)
    table = take.table(3)
    motion = Motion(fps=FPS)
    cup = table.objects.index("cup_1")
    assert not moving_objects(smoothed_velocity(table, motion), motion)[:, cup].any()
    hands = hand_signals(table, {"hand"}, motion)
    assert hands.moving[100:460, cup].all() == pushed and hands.moving[:, cup].any() == pushed
    result = mine([table], ONTOLOGY, fps=[FPS])
    kinds = [e.kind for e in result.demos[0].episodes if e.object == "cup_1"]
    assert kinds == (["moved"] if pushed else ["held"])
    effects = {t for a in result.actions for t in a.action.add}
    assert ("cup_left_plate" in effects) == pushed
