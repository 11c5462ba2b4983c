"""Generated held-out takes (gstl.video.corpus), one manipulation each, that the per-frame
reading got wrong: each test mines the take as ``gstl mine`` does and scores the manipulation
with the benchmark's rule (tests/benchmarks/fidelity.py), then shows the old reading failing
it, so the test can fail."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from gstl.mining.always import denoise
from gstl.mining.generalise import Settings, mine
from gstl.mining.hands import hand_signals, moving_objects, smoothed_velocity
from gstl.mining.report import json_text
from gstl.mining.terms import spatial_terms
from gstl.ontology import parse_ontology
from gstl.video.corpus import ONTOLOGY_TEXT, Variation, generate_take
from tests.benchmarks.fidelity import action_score

ONTOLOGY = parse_ontology(ONTOLOGY_TEXT)


def verdict(seed: int, variation: Variation, manipulation: str,
            settings: Settings | None = None) -> str:
    take = generate_take(seed, variation=variation)
    result = mine([take.measured], ONTOLOGY, fps=[30.0], names=[take.name],
                  settings=settings or Settings())
    truth = json.loads(json.dumps(take.truth_dict()))
    _, _, lines = action_score(json.loads(json_text(result)), truth)
    moved = [m["id"] for m in truth["manipulations"] if m["kind"] == "moved"]
    return dict(zip(moved, lines, strict=True))[manipulation]


@pytest.mark.parametrize("seed, variation, manipulation", [
    # the knife 5.8 cm from the plate: frame by frame it dips below eps = 5 cm, and the
    # hysteresis holds "knife_front_plate" from there on
    (9016, Variation(noise=0.5, objects=(4, 6)), "m3"),
    # the bowl 5.9 cm right of the glass, the same at 1.5 times the noise
    (8016, Variation(noise=1.5, objects=(6, 8), sizes=0.2), "m2"),
])
def test_still_objects_are_read_from_their_still_stretch(seed, variation, manipulation):
    assert verdict(seed, variation, manipulation).endswith(": right")
    old = verdict(seed, variation, manipulation, replace(Settings(), still=False))
    assert not old.endswith(": right"), old


def test_the_precondition_is_what_held_before_the_move():
    """"board_front_jug" ends inside the jug's hand run, so it matches the template as τ1, but
    it held for a minority of the second before the hand run only (the chosen instance was
    that one until the choice asked for τ1 in the state before); the precondition is what
    held there (jug_back_spoon)."""
    line = verdict(9012, Variation(noise=0.5, objects=(4, 6)), "m1")
    assert line.endswith(": right"), line


def test_a_flicker_at_the_placement_keeps_the_action():
    """The glass set down behind the jug: "glass_back_jug" flickers on at one frame, off for
    two, then on for good, while "glass_back_empty" fills the two. Filtered one by one, both
    bridge their gaps and overlap for three frames; the action's learned windows then force its
    precondition and effect to overlap, Definition 4 dropped it, and the manipulation was
    unexplained. The filter keeps them exclusive, and the action is right."""
    variation = Variation(noise=1.3, objects=(4, 7), sizes=0.25)
    line = verdict(12020, variation, "m2")
    assert line.endswith(": right"), line
    take = generate_take(12020, variation=variation)
    settings, _ = Settings().for_table(take.measured, frozenset({"hand"}))
    raw = spatial_terms(take.measured, ONTOLOGY, eps=settings.eps, tol=settings.tol,
                        margin=settings.margin, tol_margin=settings.tol_margin,
                        motion=settings.motion(30.0), bridge=settings.bridge_frames(30.0),
                        rest=settings.rest)
    one_by_one = denoise(raw, settings.min_run, settings.max_gap)
    together = denoise(raw, settings.min_run, settings.max_gap, {"glass", "jug"})
    a, b = (raw.index[n] for n in ("glass_back_jug", "glass_back_empty"))
    assert (one_by_one.signals[:, a] & one_by_one.signals[:, b]).any()  # the old reading
    assert not (together.signals[:, a] & together.signals[:, b]).any()


def _right_and_read(seed: int, variation: Variation, manipulation: str, obj: str):
    """The manipulation's verdict is right; the take, its motion settings, the object's index."""
    line = verdict(seed, variation, manipulation)
    assert line.endswith(": right"), line
    take = generate_take(seed, variation=variation)
    settings, _ = Settings().for_table(take.measured, frozenset({"hand"}))
    return take, settings.motion(30.0), take.measured.objects.index(obj)


def test_a_knife_pushed_slower_than_drift_is_moved():
    """The knife slid 14 cm across the table over 15 s by the hand touching it: about 1 cm/s,
    below the speed threshold at every frame (the old reading: held, no action). It ends
    displaced as the hand did, so it moved, and the action is right."""
    take, motion, k = _right_and_read(12016, Variation(noise=1.3, objects=(4, 7), sizes=0.25),
                                      "m2", "knife_1")
    by_speed = moving_objects(smoothed_velocity(take.measured, motion), motion)
    assert not by_speed[78:682, k].any()  # the old reading never sees it move
    assert hand_signals(take.measured, {"hand"}, motion).moving[78:682, k].all()


def test_a_grasp_first_seen_as_carrying_starts_when_the_hand_came_to_rest():
    """The knife's box slid 6 cm off the knife (a slow slide of the measurement): the hand
    resting on it from frame 372 stays 3–6 cm from the box, beyond the contact distance, and
    the grasp was first read at the lift (frame 404), when knife and hand move together. The
    second before that was the grasp itself, where the knife's box, read frame by frame near
    its move, stood "left of" the cup it stands in front of: a wrong precondition. The hand
    held it from when it came to rest within reach, and the action is right."""
    take, motion, k = _right_and_read(8006, Variation(noise=1.5, objects=(6, 8), sizes=0.2),
                                      "m3", "knife_1")
    assert not moving_objects(smoothed_velocity(take.measured, motion), motion)[370:400, k].any()
    hands = hand_signals(take.measured, {"hand"}, motion)
    q = hands.pairs.index((take.measured.objects.index("left_hand_1"), k))
    held = hands.engaged[:, q]
    start = 450  # inside the carry: back to the first frame of its grasp
    while held[start - 1]:
        start -= 1
    assert 365 <= start + 1 <= 385  # truth: contact from frame 372; the lift at 404


def test_a_put_back_is_an_episode_not_an_action():
    """The cup poured and put back on the board (m2): "cup_top_board" ends at the lift and
    starts again at the put back, inside the hand run, so the template matches it as τ1 and as
    τ3. That instance changed nothing and was kept as an action, move_cup_1 (pre and effect
    cup_top_board); the real lift off the board later (m3) shares its precondition and hand
    term, and Definition 4 dropped it: m3 was unexplained. A hand run whose states before and
    after agree on what it moved is an episode, reported with no action."""
    variation = Variation(noise=1.0, objects=(5, 7), sizes=0.2)
    line = verdict(14016, variation, "m3")
    assert line.endswith(": right"), line
    take = generate_take(14016, variation=variation)
    result = mine([take.measured], ONTOLOGY, fps=[30.0], names=[take.name])
    assert not result.inconsistent
    (back,) = [o for o in result.demos[0].put_back if o.hand == "hand_cup"]
    assert back.pre == "cup_top_board" and back.frames["t4"] < 315  # m2, not m3
    report = json.loads(json_text(result))["demos"][0]
    (episode,) = [e for e in report["episodes"] if e["object"] == "cup_1" and e["first"] < 300]
    assert episode["kind"] == "moved and put back" and episode["action"] is None
    assert any(a["action"] is None and a["why"].startswith("put back")
               for a in report["actions"])


@pytest.mark.parametrize("seed, variation, agent, obj, support", [
    # the right hand holds the glass on the plate still (m2): the hand, level with the glass,
    # touches the plate's top face too, and that run was 4 frames longer: the episode went to
    # the plate, and the glass had none
    (11005, Variation(noise=0.8, objects=(6, 7), sizes=0.1), "right_hand_1", "glass_1",
     "plate_1"),
    # the right hand carries the cup with the board under it (m1): two runs of the same frames,
    # both kept, the board's a false episode; it is carried with the cup
    (8014, Variation(noise=1.5, objects=(6, 8), sizes=0.2), "right_hand_1", "cup_1",
     "board_1"),
])
def test_the_support_under_a_gripped_object_is_no_episode(seed, variation, agent, obj, support):
    """Of two runs of one hand that are one grasp, the episode is the object the hand grips
    (level with it), not the support under it that it touches at its top face."""
    take = generate_take(seed, variation=variation)
    result = mine([take.measured], ONTOLOGY, fps=[30.0], names=[take.name])
    truth = take.truth_dict()
    (m,) = [m for m in truth["manipulations"] if m["agent"] == agent and m["object"] == obj]
    found = [e for e in result.demos[0].episodes if e.agent == agent
             and e.first <= m["last"] and e.last >= m["first"]]
    assert [e.object for e in found] == [obj], found
    (episode,) = found
    assert abs(episode.first - m["first"]) <= 10 and abs(episode.last - m["last"]) <= 10
    assert set(episode.carried) == ({support} if m["carried"] else set())
