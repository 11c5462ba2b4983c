"""Mining under the noise of real recordings: drifting boxes, pauses in a carry, riders,
detector dropouts and depth glitches (issue 12). Tables are built with numpy (30 fps, metres) or
read from the shipped realistic corpus (tests/data/realistic)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.frames import FrameTable, read_frame_table
from gstl.mining.generalise import Settings, mine, mine_demo
from gstl.mining.glitches import JUMP, glitch_frames, without_glitches
from gstl.mining.hands import Motion, hand_signals
from gstl.mining.terms import DEFAULT_BRIDGE, bridge_gaps, spatial_terms
from gstl.ontology import parse_ontology
from tests.helpers.takes import CUP, FAR, FPS, ONTOLOGY, SPOON, Take, carry

SHIPPED = Path(__file__).resolve().parent / "data" / "realistic"
CORPUS_ONTOLOGY = parse_ontology((SHIPPED / "ontology.txt").read_text())


def pair(table: FrameTable, hand: str, obj: str) -> int:
    return list(hand_signals(table, {"hand"}, Motion(fps=FPS)).pairs).index(
        (table.objects.index(hand), table.objects.index(obj)))


# --------------------------------------------------------------------------- the grasp


def drifting_carry() -> tuple[Take, int]:
    """The hand carries the cup; the cup's measured box slides 5 cm away from the hand's box
    during the carry (a measurement bias: boxes drift up to 8 cm over a take)."""
    take = Take({"cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    end = carry(take, "right_hand_1", "cup_1", 100, CUP, (0.70, 0.78, 0.40, 0.48, 0.0, 0.10))
    slide = np.clip((np.arange(len(take.boxes["cup_1"])) - 150) / 60, 0, 1) * 0.05
    take.boxes["cup_1"][:, 4:6] -= slide[:, None]  # down, away from the hand on top of it
    return take, end


def test_a_grasp_survives_a_drifting_box_and_ends_when_the_hand_leaves():
    take, end = drifting_carry()
    table = take.table(3)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    q = pair(table, "right_hand_1", "cup_1")
    # grasp at frame 120, release at 240 (read up to half a second early: the speed is
    # smoothed over 0.5 s each side)
    assert hands.engaged[125:225, q].all()
    assert not hands.engaged[end + 5:, q].any()  # the hand has left
    # the old reading (a gap beyond contact + margin releases) loses it while the box drifts
    gap_only = hand_signals(table, {"hand"}, Motion(fps=FPS, reach=0.03))
    assert not gap_only.engaged[125:225, q].all()


def test_a_hand_resting_beside_an_object_it_never_touched_engages_nothing():
    take = Take({"cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    beside = (CUP[0] - 0.11, CUP[0] - 0.03, CUP[2], CUP[3], 0.0, 0.08)  # 3 cm left of the cup
    take.hold("right_hand_1", 0, 599, beside)
    table = take.table(2)
    hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
    assert not hands.engaged[:, pair(table, "right_hand_1", "cup_1")].any()


# --------------------------------------------------------------------------- carrying


def test_a_carried_object_is_handled_for_the_whole_stretch_and_is_no_episode():
    """Shipped take_8: the left hand holds the glass on the plate and carries both; the plate
    hangs still in the air between the lift and the descent. It is handled (carried) through
    that pause, it rides in the glass's episode, and its move is the take's action."""
    table = read_frame_table(SHIPPED / "take_8.csv")
    truth = json.loads((SHIPPED / "take_8.truth.json").read_text())
    (m2,) = [m for m in truth["manipulations"] if m["verb"] == "carry_by"]
    demo = mine_demo(table, CORPUS_ONTOLOGY, name="take_8", fps=30.0)
    plate = [(a, r) for a, r in demo.hand_runs if r.term.name == "hand_plate"]
    assert len(plate) == 1, plate  # one run, not three pieces split by the pauses
    _, run = plate[0]
    assert run.first <= m2["first"] + 5 and run.last >= m2["last"] - 5
    (episode,) = [e for e in demo.episodes if e.agent == m2["agent"]]
    assert (episode.object, episode.carried, episode.kind) == ("glass_1", ("plate_1",), "moved")
    moves = [o for o in demo.occurrences if o.agent == m2["agent"]]
    assert [o.hand for o in moves] == ["hand_plate"]
    assert "fork_right_plate" in moves[0].before - moves[0].after


# --------------------------------------------------------------------------- dropouts


def reference_bridge(signal: list[bool], longest: int, unseen: list[bool]) -> list[bool]:
    out = list(signal)
    n = len(signal)
    t = 0
    while t < n:
        if signal[t]:
            t += 1
            continue
        end = t
        while end < n and not signal[end]:
            end += 1
        inside = t > 0 and end < n and end - t <= longest and any(unseen[t:end])
        if inside:
            out[t:end] = [True] * (end - t)
        t = end
    return out


@settings(max_examples=80, deadline=None)
@given(st.lists(st.tuples(st.booleans(), st.booleans()), min_size=1, max_size=40),
       st.integers(0, 8))
def test_bridge_gaps_matches_a_loop(frames, longest):
    signal = np.array([a for a, _ in frames])
    unseen = np.array([b for _, b in frames])
    got = bridge_gaps(signal[None], longest, unseen)[0]
    assert got.tolist() == reference_bridge(signal.tolist(), longest, unseen.tolist())


def test_a_relation_lasts_through_a_lost_detection():
    """The spoon (4 cm left of the cup) is not detected for 20 frames: it is still left of the
    cup, and "nothing left of the cup" never starts; without the bridge both flicker."""
    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON)})
    table = take.table(6)
    boxes = table.boxes.copy()
    boxes[300:320, table.objects.index("spoon_1")] = np.nan
    table = FrameTable(1, table.objects, table.types, boxes)
    frames = int(round(DEFAULT_BRIDGE * FPS))
    held = spatial_terms(table, ONTOLOGY, general=False, bridge=frames)
    plain = spatial_terms(table, ONTOLOGY, general=False)
    for signals, whole in ((held, True), (plain, False)):
        left = signals.signals[300:320, signals.index["spoon_left_cup"]]
        empty = signals.signals[300:320, signals.index["cup_right_empty"]]
        spoon_empty = signals.signals[300:320, signals.index["spoon_right_empty"]]
        assert bool(left.all()) is whole and bool(empty.any()) is not whole
        assert bool(spoon_empty.all()) is whole  # a spoon unseen for a moment is still there


def test_a_depth_glitch_is_read_as_unseen():
    """A hand passes in front of the cup: its box jumps 6 cm towards the camera for 10
    frames. Those frames are a glitch; the hand's own fast moves and the cup's jitter are not;
    a real move of the cup is not either."""
    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                 "right_hand_1": ("hand", FAR)})
    end = carry(take, "right_hand_1", "spoon_1", 60, SPOON,
                (0.30, 0.32, 0.20, 0.32, 0.0, 0.02))
    take.boxes["cup_1"][400:410, 2:4] -= 0.06
    table = take.table(9)
    glitch = glitch_frames(table, int(round(DEFAULT_BRIDGE * FPS)), {"hand"})
    cup = table.objects.index("cup_1")
    assert glitch[400:410, cup].all() and glitch[:, cup].sum() == 10
    assert not glitch[:, [k for k in range(3) if k != cup]].any()
    assert end < 400
    cleaned = without_glitches(table, 49, {"hand"})
    assert np.isnan(cleaned.boxes[400:410, cup]).all()
    assert np.array_equal(cleaned.boxes[:400], table.boxes[:400])
    assert JUMP[1] > JUMP[0] and JUMP[1] > JUMP[2]  # y, the depth, jitters most


def test_a_glitch_while_the_object_is_carried_is_unseen_and_a_quick_move_is_no_glitch():
    """The hand carries the cup 30 cm to the right (1 cm per frame) while the other hand
    passes in front of it: its depth jumps 6 cm towards the camera for 10 frames. The cup's x
    does not come back (it travels on), its depth does: those frames are a glitch (the old
    rule asked every axis to land back and missed it, splitting the grasp). The spoon moved
    8 cm away in one second and back is no glitch: its steps ramp over several frames."""
    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                 "right_hand_1": ("hand", FAR)})
    carry(take, "right_hand_1", "cup_1", 60, CUP, (0.70, 0.78, 0.40, 0.48, 0.0, 0.10))
    take.boxes["cup_1"][130:140, 2:4] -= 0.06  # inside the carry, frames 120-159
    there = (SPOON[0] + 0.08, SPOON[1] + 0.08, *SPOON[2:])
    take.glide("spoon_1", 300, 305, SPOON, there)
    take.hold("spoon_1", 306, 330, there)
    take.glide("spoon_1", 331, 336, there, SPOON)
    table = take.table(4)
    glitch = glitch_frames(table, int(round(DEFAULT_BRIDGE * FPS)), {"hand"})
    cup, spoon = table.objects.index("cup_1"), table.objects.index("spoon_1")
    assert glitch[130:140, cup].all() and glitch[:, cup].sum() == 10
    assert not glitch[:, spoon].any()


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10_000), st.floats(0.0, 0.015), st.floats(0.08, 0.20),
       st.integers(8, 13), st.integers(120, 140))
def test_a_depth_glitch_is_found_whether_the_object_stands_or_travels(seed, speed, depth,
                                                                      length, first):
    """A cup standing still (speed 0) or carried along x at up to 1.5 cm per frame (above the
    x jump size) has its depth jump ``depth`` (8-20 cm; a jump near the y jump size, 3.6 cm, is
    within the jitter's reach) towards the camera for ``length`` frames: exactly those frames
    are the glitch."""
    take = Take({"cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    travel = np.clip(np.arange(len(take.boxes["cup_1"])) - 100, 0, 100) * speed
    take.boxes["cup_1"][:, 0:2] += travel[:, None]
    take.boxes["cup_1"][first:first + length, 2:4] -= depth
    table = take.table(seed)
    glitch = glitch_frames(table, int(round(DEFAULT_BRIDGE * FPS)), {"hand"})
    cup = table.objects.index("cup_1")
    assert glitch[first:first + length, cup].all() and glitch[:, cup].sum() == length


@settings(max_examples=12, deadline=None)
@given(st.integers(0, 10_000), st.integers(10, 13), st.sets(st.integers(1, 8), min_size=1,
                                                          max_size=3), st.floats(0.08, 0.20))
def test_a_depth_glitch_with_unseen_frames_inside_is_found(seed, length, unseen, depth):
    """Frames inside a glitch where the cup is not seen at all (a lost detection, a frame the
    logger dropped) say nothing about where its box was: the glitch is still found, and its
    frames are the glitch's (before, one unseen frame hid it and split the grasp). The jump is
    8-20 cm, as in the test above: a 6 cm one can ramp over two frames with the jitter, and
    a ramp is no glitch."""
    take = Take({"cup_1": ("cup", CUP), "right_hand_1": ("hand", FAR)})
    take.boxes["cup_1"][130:130 + length, 2:4] -= depth
    table = take.table(seed)
    boxes = table.boxes.copy()
    cup = table.objects.index("cup_1")
    for u in unseen:
        boxes[130 + u, :] = np.nan  # the whole frame: every object unseen
    table = FrameTable(1, table.objects, table.types, boxes)
    glitch = glitch_frames(table, int(round(DEFAULT_BRIDGE * FPS)), {"hand"})
    assert glitch[130:130 + length, cup].all() and glitch[:, cup].sum() == length


def test_the_shipped_glitches_are_found():
    """On the shipped takes, most glitch frames of the truth are found and most found frames
    are glitches (small jumps, about 3 cm in y, are within the jitter's reach and missed)."""
    found = truth_frames = hits = 0
    for truth_path in sorted(SHIPPED.glob("*.truth.json")):
        truth = json.loads(truth_path.read_text())
        table = read_frame_table(SHIPPED / truth["table"])
        glitch = glitch_frames(table, 49, {"hand"})
        marked = np.zeros_like(glitch)
        for g in truth["noise"]["glitches"]:
            marked[g["first"] - 1:g["last"], table.objects.index(g["object"])] = True
        found, truth_frames = found + int(glitch.sum()), truth_frames + int(marked.sum())
        hits += int((glitch & marked).sum())
    assert hits >= 0.75 * truth_frames and hits >= 0.75 * found


def test_the_bridge_is_an_option_and_zero_switches_it_off():
    take, _ = drifting_carry()
    table = take.table(3)
    boxes = table.boxes.copy()
    boxes[300:310, table.objects.index("cup_1")] = np.nan
    table = FrameTable(1, table.objects, table.types, boxes)
    on = mine([table], ONTOLOGY, fps=[FPS], names=["t"])
    off = mine([table], ONTOLOGY, fps=[FPS], names=["t"], settings=Settings(bridge=0))
    some = "cup_top_empty"
    get = [r.signals.signals[:, r.signals.index[some]] for r in (on.demos[0], off.demos[0])]
    assert get[0][300:310].all() and not get[1][300:310].any()


def test_a_take_noisier_than_the_figures_gets_its_own_jump_size():
    """Twice the measured jitter: out-and-back steps beyond the nominal jump are common, yet
    no glitch is read (the jump is four of the take's own standard deviations), and a real
    10-frame glitch of 12 cm is still found."""
    from gstl.mining.glitches import jump_sizes

    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                 "plate_1": ("plate", (0.60, 0.80, 0.36, 0.52, 0.0, 0.02))})
    take.boxes["cup_1"][200:210, 2:4] -= 0.12
    quiet = take.table(4)
    exact = np.stack([take.boxes[name] for name in quiet.objects], axis=1)
    loud = FrameTable(1, quiet.objects, quiet.types, exact + 2 * (quiet.boxes - exact))
    centre = (loud.boxes[..., 0::2] + loud.boxes[..., 1::2]) / 2
    assert (jump_sizes(centre, [0, 1, 2]) > np.asarray(JUMP)).any()
    glitch = glitch_frames(loud, 49)
    cup = loud.objects.index("cup_1")
    assert glitch[200:210, cup].all() and glitch.sum() == 10


# --------------------------------------------------------------------------- the noise scale


def louder(take: Take, seed: int, k: float) -> FrameTable:
    """The take's table with its jitter and drift k times as large."""
    table = take.table(seed)
    exact = np.stack([take.boxes[name] for name in table.objects], axis=1)
    return FrameTable(1, table.objects, table.types, exact + k * (table.boxes - exact))


def still_scene() -> Take:
    return Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                 "plate_1": ("plate", (0.60, 0.80, 0.36, 0.52, 0.0, 0.02)),
                 "right_hand_1": ("hand", FAR)})


def test_the_noise_scale_is_the_takes_jitter_over_the_measured_figures():
    """The helpers' jitter is the measured one (scale ≈ 1); k times it reads ≈ k; no jitter at
    all keeps the defaults (1); the hand's own motion is not read."""
    from gstl.mining.noise import noise_scale

    take = still_scene()
    for seed in (1, 2):
        assert 0.8 <= noise_scale(take.table(seed), {"hand"}) <= 1.25
        assert 2.2 <= noise_scale(louder(take, seed, 2.5), {"hand"}) <= 3.1
    exact = take.table(1)
    clean = FrameTable(1, exact.objects, exact.types,
                       np.stack([take.boxes[n] for n in exact.objects], axis=1))
    assert noise_scale(clean, {"hand"}) == 1.0
    hand = clean.objects.index("right_hand_1")
    clean.boxes[:, hand] += np.random.default_rng(0).normal(0, 0.05, (clean.n_frames, 1))
    assert noise_scale(clean, {"hand"}) == 1.0


def test_the_motion_threshold_follows_the_noise_scale():
    """At 3 times the jitter the smoothed speed of still objects passes the default 6 cm/s:
    spurious motion; with the threshold scaled by the take's noise scale, none. An option
    given explicitly is taken as it is."""
    from dataclasses import replace

    loud = louder(still_scene(), 3, 3.0)
    base = hand_signals(loud, {"hand"}, Motion(fps=FPS)).moving
    scene = [k for k, t in enumerate(loud.types) if t != "hand"]
    assert base[:, scene].any()  # the defaults as written see motion in jitter
    demo = mine_demo(loud, ONTOLOGY, name="loud", fps=FPS)
    assert demo.noise_scale > 2.5
    assert not demo.signals.hands.moving[:, scene].any()
    fixed = mine_demo(loud, ONTOLOGY, name="loud", fps=FPS,
                      settings=replace(Settings(), fixed=frozenset({"speed"})))
    assert fixed.signals.hands.moving[:, scene].any()
    given = mine_demo(loud, ONTOLOGY, name="loud", fps=FPS, settings=Settings(noise=1.0))
    assert given.noise_scale == 1.0 and given.signals.hands.moving[:, scene].any()


def test_the_noise_scale_is_reported_and_an_option(capsys):
    from gstl.cli import main

    take = str(SHIPPED / "take_1.csv")
    args = ["-q", "mine", take, "--json", "--ontology", str(SHIPPED / "ontology.txt")]
    assert main(args) == 0
    own = json.loads(capsys.readouterr().out)["demos"][0]["noise_scale"]
    assert 1.0 <= own < 1.2  # the shipped corpus has the measured noise
    assert main([*args, "--noise-scale", "2"]) == 0
    assert json.loads(capsys.readouterr().out)["demos"][0]["noise_scale"] == 2.0
    assert main([*args, "--noise-scale", "0"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--noise-scale" in err


def offset_carry(seed: int) -> FrameTable:
    """The hand carries the cup 26 cm to the right, but the cup's measured box sits 13 cm
    behind the cup the whole take (a biased detector): the hand's box never comes within the
    contact distance of it for long (5 cm of gap, 0.9 cm of jitter per box)."""
    take = Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", SPOON),
                 "right_hand_1": ("hand", FAR)})
    moved = (CUP[0] + 0.26, CUP[1] + 0.26, *CUP[2:])
    carry(take, "right_hand_1", "cup_1", 100, CUP, moved)
    take.boxes["cup_1"][:, 2:4] += 0.13
    return take.table(seed)


def test_an_object_moving_with_the_hand_is_handled_without_a_touch():
    for seed in (1, 2, 3):
        table = offset_carry(seed)
        hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
        q = pair(table, "right_hand_1", "cup_1")
        assert hands.engaged[150:210, q].all(), seed  # the carry
        assert hands.carried[150:210, q].all()  # handled, not touched
        assert not hands.engaged[:100, q].any() and not hands.engaged[300:, q].any()
        # the contact distance alone (frame by frame) reads it now and then only
        touch = hand_signals(table, {"hand"}, Motion(fps=FPS, contact_margin=0.0))
        assert touch.engaged[150:210, q].mean() < 0.2
        demo = mine_demo(table, ONTOLOGY, name="offset", fps=FPS)
        assert [(e.object, e.kind) for e in demo.episodes] == [("cup_1", "moved")], seed


@pytest.mark.parametrize("option", ["--noise-scale", "--eps", "--tol", "--margin", "--reach",
                                    "--fps"])
def test_an_infinite_setting_is_refused(option, capsys):
    """inf would silently mine nothing (every gap within ε, every margin unreachable)."""
    from gstl.cli import main

    args = ["-q", "mine", str(SHIPPED / "take_1.csv"), "--ontology",
            str(SHIPPED / "ontology.txt"), option, "inf"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "finite" in err and "Traceback" not in err


# --------------------------------------------------------------------------- units


@pytest.mark.parametrize("factor", [1000.0, 100.0])
@pytest.mark.parametrize("command", ["mine", "scene"])
def test_a_table_in_millimetres_or_centimetres_is_refused(tmp_path, capsys, factor, command):
    """A shipped take written in mm (cm) was mined into 6 (5) episodes where it has 2, with
    exit 0: its noise scale (1,040) widened the margins but not ε. Now: one line, exit 2."""
    from gstl.cli import main
    from gstl.frames import write_frame_table

    table = read_frame_table(SHIPPED / "take_1.csv")
    scaled = FrameTable(table.first_frame, table.objects, table.types, table.boxes * factor)
    path, out = tmp_path / "take_mm.csv", tmp_path / "out.lp"
    write_frame_table(scaled, path)
    args = ([command, str(path), "--ontology", str(SHIPPED / "ontology.txt"), "-o", str(out)]
            + (["--frame", "1", "--as", "init"] if command == "scene" else []))
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "metres" in err and "take_mm.csv" in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_the_noisiest_corpus_setting_is_still_measured():
    """The bound is ε, above every held-out setting: at ``gstl corpus --noise 5`` (the largest
    it makes) the scene jitters by at most 4.4 cm in y and is mined."""
    from gstl.mining.terms import agent_types
    from gstl.video.corpus import Variation, generate_take

    take = generate_take(2000001, variation=Variation(5.0, (2, 2)))
    settings, scale = Settings().for_table(take.measured, agent_types(CORPUS_ONTOLOGY))
    assert scale > 4
