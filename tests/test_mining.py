"""Mining the hand-made table-setting demonstrations into a domain theory (Section 5, 7.1.2)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import FrameTable, read_frame_table, write_frame_table
from gstl.logic import parse
from gstl.mining.always import clean, denoise, runs_of
from gstl.mining.consistency import inconsistent_pairs, satisfiable
from gstl.mining.generalise import Settings, mine, read_fps, replay
from gstl.mining.paper import TERMS
from gstl.mining.terms import Shape, TermSignals, make_term
from gstl.ontology import read_ontology
from gstl.theory import ConditionalEffect, load, theory_to_facts

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "mining"
ONTOLOGY = read_ontology(ROOT / "data" / "ontology.txt")
A, B = DATA / "approach_a.csv", DATA / "approach_b.csv"


@pytest.fixture(scope="module")
def tables() -> list[FrameTable]:
    return [read_frame_table(A), read_frame_table(B)]


@pytest.fixture(scope="module")
def result(tables):
    return mine(tables, ONTOLOGY, fps=[10, 10], names=["approach_a", "approach_b"])


def by_paper(result) -> dict[str, list]:
    out: dict[str, list] = {}
    for a in result.actions:
        out.setdefault(a.paper, []).append(a)
    return out


def test_theory_contains_the_papers_four_actions(result):
    found = by_paper(result)
    assert set(found) == {"a1", "a2", "a3", "a4"}
    expected = {"a1": ("hand_cup", "cup_back_plate", "cup_top_plate"),
                "a2": ("hand_fork", "fork_left_cup", "fork_left_plate"),
                "a3": ("hand_spoon", "spoon_left_fork", "spoon_right_plate"),
                "a4": ("hand_plate", "fork_left_empty", "fork_left_plate")}
    for name, key in expected.items():
        for action in found[name]:
            assert action.key == key
            assert key[1] in action.action.pre and key[1] in action.action.delete
            assert key[2] in action.action.add
            assert action.action.hand_term == key[0] and action.action.agent == "hand_1"
            assert action.action.agent_type == "hand"
    assert {d for a in found["a2"] for d in a.demos} == {"approach_a"}
    assert {d for a in found["a4"] for d in a.demos} == {"approach_b"}
    assert found["a3"][0].action.support == 2


def test_side_effects_and_conditional_effect(result):
    """The paper's a1 ends 'fork left of cup' and starts 'fork left of empty' (approach B only):
    one action with that start as a conditional effect; it always deletes s2 (no-op in A)."""
    a1 = by_paper(result)["a1"]
    assert [a.name for a in a1] == ["move_cup_1"]
    act = a1[0].action
    assert act.pre == {"cup_back_plate"} and a1[0].exact
    assert {"cup_back_plate", "fork_left_cup"} <= act.delete
    assert "fork_left_empty" not in act.add
    assert ConditionalEffect("fork_left_empty", frozenset({"fork_left_cup"}), True) in \
        act.conditional
    a2 = by_paper(result)["a2"][0].action
    assert a2.delete >= {"fork_left_cup", "cup_right_fork"} and "cup_right_empty" in a2.add


def test_moving_an_object_ends_its_relations_unless_seen_surviving(result):
    """The fork was never moved while the spoon lay left of it, yet moving it ends that
    relation; the plate carries the cup in approach B, so the cup stays on it (seen) while the
    cup's other relations end."""
    a2 = by_paper(result)["a2"][0].action
    assert {"spoon_left_fork", "fork_right_spoon"} <= a2.delete
    a4 = by_paper(result)["a4"][0]
    assert "cup" in a4.occurrences[0].moved
    assert "cup_top_plate" not in a4.action.delete
    assert {"cup_right_fork", "plate_left_spoon"} <= a4.action.delete


def test_replay_explains_every_demonstration(result):
    for demo in result.demos:
        steps = replay(result, demo)
        assert [s.ok for s in steps] == [True] * len(steps), demo.name
        assert len(steps) == 4  # three moves and the last frame


def test_durations_in_seconds_and_formula_text(result):
    for a in result.actions:
        assert a.action.duration is None  # the planner's input, not mined
        lo, hi = a.action.hand_duration
        assert 0 < lo <= hi < 10  # seconds at 10 fps, not frames
        for window in (a.action.overlap_pre, a.action.overlap_effect):
            assert 0 < window[0] <= window[1] < hi
        f = parse(a.action.formula)
        assert str(f) == a.action.formula
        assert {"t1", "t6", "alpha1", "beta2"} <= {p for i in _intervals(f) for p in i}
    plate = by_paper(result)["a4"][0]
    assert plate.action.hand_duration == (plate.action.hand_duration[0],) * 2


def _intervals(f):
    from gstl.logic.ast import intervals

    return [i.parameters for i in intervals(f)]


def test_written_theory_loads_and_is_deterministic(result, tables, tmp_path):
    text = theory_to_facts(result.theory)
    again = mine(tables, ONTOLOGY, fps=[10, 10], names=["approach_a", "approach_b"])
    assert theory_to_facts(again.theory) == text
    path = tmp_path / "domain.lp"
    path.write_text(text)
    theory, _ = load(path, need_goal=False)
    assert set(theory.actions) == {a.name for a in result.actions}
    assert theory.terms["fork_left_empty"] == "C_E^2 (fork & N_E^left empty)"


def test_min_support_filters(tables):
    strict = mine(tables, ONTOLOGY, fps=[10, 10], settings=Settings(min_support=2))
    assert sorted(a.paper for a in strict.actions) == ["a1", "a3"]
    assert {a.name for a in strict.dropped} >= {"move_fork_1", "move_plate_1"}


def noisy(table: FrameTable) -> FrameTable:
    """Flicker (a box jumps for one or two frames) and dropouts (an object unseen for up to
    three frames), some of them right where a hand action starts or ends."""
    boxes = table.boxes.copy()
    k = {o: i for i, o in enumerate(table.objects)}
    boxes[4, k["fork_1"], :2] += 0.3  # the fork jumps away for a frame
    boxes[100:103, k["spoon_1"]] = np.nan  # the spoon is not seen for three frames
    boxes[7:9, k["cup_1"]] = np.nan
    boxes[53:55, k["hand_1"]] = boxes[53, k["cup_1"]] + [0.06, 0.06, 0, 0, 0, 0]  # hand flicker
    boxes[160, k["plate_1"], 4:] += 0.2
    if table.source and table.source.endswith("approach_b.csv"):
        boxes[64:66, k["spoon_1"]] = np.nan  # unseen as the hand reaches the plate (a4 starts)
        boxes[46, k["fork_1"], :2] -= 0.2  # the fork jumps as the hand leaves the cup
    else:
        boxes[45:47, k["fork_1"], :2] += 0.3  # as the hand leaves the spoon
        boxes[114, k["plate_1"]] = np.nan  # as the hand reaches the cup
    return FrameTable(table.first_frame, table.objects, table.types, boxes, table.source)


def test_noise_leaves_the_theory_unchanged(tables, result):
    noisy_tables = [noisy(t) for t in tables]
    raw = mine(noisy_tables, ONTOLOGY, fps=[10, 10], names=["approach_a", "approach_b"],
               settings=Settings(min_run=1, max_gap=0, bridge=0))
    assert theory_to_facts(raw.theory) != theory_to_facts(result.theory)  # the noise matters
    filtered = mine(noisy_tables, ONTOLOGY, fps=[10, 10], names=["approach_a", "approach_b"])
    assert theory_to_facts(filtered.theory) == theory_to_facts(result.theory)


def test_clean_bridges_then_drops():
    x = np.array([1, 1, 1, 1, 1, 0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0], bool)
    assert clean(x, min_run=3, max_gap=2).astype(int).tolist() == \
        [1] * 12 + [0] * 10
    assert clean(x, min_run=1, max_gap=0).tolist() == x.tolist()


def test_consistency_reports_inconsistent_pairs():
    single = {"cup", "plate", "fork", "spoon"}
    on = parse("[]_[0,10] C_E^2 (cup & N_E^top plate)")
    behind = parse("[]_[5,20] C_E^2 (cup & N_E^back plate)")
    later = parse("[]_[11,20] C_E^2 (cup & N_E^back plate)")
    assert not satisfiable([on, behind], single=single)
    assert satisfiable([on, later], single=single)
    assert satisfiable([on, behind])  # with two cups both can hold
    fork = parse("[]_[0,10] C_E^2 (fork & N_E^left cup)")
    nothing = parse("[]_[3,4] C_E^2 (fork & N_E^left empty)")
    assert inconsistent_pairs({"on": on, "behind": behind, "later": later, "fork": fork,
                               "nothing": nothing}, single=single) == [
        ("behind", "on"), ("fork", "nothing")]


def test_mined_theory_is_consistent(result):
    assert result.inconsistent == []
    # an action whose effect excludes its precondition cannot overlap both windows fully
    from gstl.mining.consistency import Bounds
    from gstl.mining.generalise import parametric_formula

    a1 = parametric_formula(TERMS["s1"], TERMS["a1p"], TERMS["s1star"])
    single = {"cup", "plate"}
    assert satisfiable([a1], [Bounds((5, 5), ((2, 2), (2, 2)))], single)
    assert not satisfiable([a1], [Bounds((3, 3), ((2, 2), (2, 2)))], single)


def test_read_fps(tmp_path):
    assert read_fps(A) == 10
    path = tmp_path / "x.csv"
    path.write_text("")
    assert read_fps(path) is None
    (tmp_path / "x.json").write_text('{"fps": -3}')
    with pytest.raises(GstlError, match="fps"):
        read_fps(path)


# --------------------------------------------------------------------------- the CLI


def test_cli_mine_writes_all_outputs(tmp_path, capsys):
    out, text, png = tmp_path / "domain.lp", tmp_path / "f.gstl", tmp_path / "t.png"
    code = main(["mine", str(A), str(B), "--ontology", str(ROOT / "data" / "ontology.txt"),
                 "-o", str(out), "--gstl", str(text), "--plot-timeline", str(png)])
    assert code == 0
    facts = out.read_text()
    assert "legend: move_plate_1 = paper a4" in facts
    assert "hand_duration(move_plate_1, " in facts and "support(move_spoon_1, 2)." in facts
    assert "overlap(move_plate_1, pre, " in facts and "agent_type(move_plate_1, hand)." in facts
    assert "add_if(move_cup_1, fork_left_empty, fork_left_cup)." in facts
    lines = [line for line in text.read_text().splitlines() if line and not line.startswith("#")]
    assert all(str(parse(line)) == line for line in lines)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "replay approach_b: 3 action(s), explained" in capsys.readouterr().out


def test_cli_mine_json(capsys):
    import json

    assert main(["mine", str(A), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["demos"][0]["replay"]["ok"] is True
    assert {a["paper"] for a in report["actions"]} == {"a1", "a2", "a3"}


def test_cli_scene_init_and_goal(tmp_path):
    domain, problem = tmp_path / "domain.lp", tmp_path / "problem.lp"
    assert main(["mine", str(A), str(B), "-o", str(domain)]) == 0
    assert main(["scene", str(B), "--frame", "1", "--as", "init", "--domain", str(domain),
                 "-o", str(problem)]) == 0
    goal = tmp_path / "goal.lp"
    assert main(["scene", str(B), "--frame", "last", "--as", "goal", "-o", str(goal),
                 "--deadline", "40"]) == 0
    problem.write_text(problem.read_text() + goal.read_text())
    theory, prob = load(domain, problem)
    assert {"cup_back_plate", "fork_left_cup", "spoon_left_fork"} <= prob.init
    assert {"cup_top_plate", "fork_left_plate", "spoon_right_plate"} <= prob.goal
    assert not any(g.endswith("_empty") for g in prob.goal) and prob.deadline == 40
    # the initial scene names the agents it sees (a comment and agent_instance/2)
    text = problem.read_text()
    assert "% agents seen: hand_1 (hand)" in text and "agent_instance(hand_1, hand)." in text
    assert "agent_instance(hand_1, hand)." not in goal.read_text()


BAD_ROWS = {
    "unknown type": ("1,bowl_1,bowl,0,1,0,1,0,1\n", "unknown object type 'bowl'", "line 2"),
    "duplicate": ("1,cup_1,cup,0,1,0,1,0,1\n1,cup_1,cup,0,1,0,1,0,1\n", "duplicate", "line 3"),
    "order": ("2,cup_1,cup,0,1,0,1,0,1\n1,cup_1,cup,0,1,0,1,0,1\n", "out of order", "line 3"),
    # a dropped frame is a frame where nothing was seen (tests/test_frame_gaps.py); more
    # missing frame numbers than present ones is no frame count
    "gaps": ("1,cup_1,cup,0,1,0,1,0,1\n5,cup_1,cup,0,1,0,1,0,1\n", "3 of the frame numbers 1..5",
             "bad.csv"),
    "empty": ("", "empty frame table", "bad.csv"),
}


@pytest.mark.parametrize("case", sorted(BAD_ROWS))
def test_cli_bad_frames(case, tmp_path, capsys):
    body, needle, where = BAD_ROWS[case]
    bad = tmp_path / "bad.csv"
    bad.write_text("frame,object,type,x0,x1,y0,y1,z0,z1\n" + body)
    out = tmp_path / "domain.lp"
    assert main(["mine", str(A), str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err and where in err
    assert not out.exists()


def test_cli_ontology_cycle(tmp_path, capsys):
    onto = tmp_path / "cycle.txt"
    onto.write_text("tool : scene\ncup : tool\ntool : cup\n")
    out = tmp_path / "domain.lp"
    assert main(["mine", str(A), "--ontology", str(onto), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "cycle" in err or "already has parent" in err
    assert not out.exists()


def test_cli_bad_settings(tmp_path, capsys):
    out = tmp_path / "domain.lp"
    for extra in (["--min-run", "0"], ["--max-gap", "-1"], ["--eps", "0"], ["--fps", "0"],
                  ["--min-support", "0"]):
        assert main(["mine", str(A), "-o", str(out), *extra]) == 2
        assert len(capsys.readouterr().err.strip().splitlines()) == 1
    assert not out.exists()
    assert main(["scene", str(A), "--frame", "999", "--as", "init"]) == 2
    assert "frame 999" in capsys.readouterr().err


def test_table_setting_demos_bundled():
    """The six rendered demonstrations with their ground truth: the paper's a1..a4, a2 from
    the first approach (spoon, fork, cup) only and a4 from the second (cup, plate, spoon)."""
    folder = ROOT / "data" / "table_setting"
    truth = [folder / f"demo{k}_truth.csv" for k in range(1, 7)]
    tables = [read_frame_table(p) for p in truth]
    fps = [read_fps(p) for p in truth]
    assert None not in fps
    result = mine(tables, ONTOLOGY, fps=fps)
    assert set(result.legend.values()) == {"a1", "a2", "a3", "a4"}
    demos_of = {}
    for action in result.actions:
        if action.paper:
            demos_of.setdefault(action.paper, set()).update(action.demos)
    assert demos_of["a2"] == {"demo1_truth", "demo2_truth", "demo3_truth"}
    assert demos_of["a4"] == {"demo4_truth", "demo5_truth", "demo6_truth"}
    assert demos_of["a3"] == {f"demo{k}_truth" for k in range(1, 7)}
    for demo in result.demos:
        assert all(s.ok for s in replay(result, demo)), demo.name
    again = mine(tables, ONTOLOGY, fps=fps)
    assert theory_to_facts(again.theory) == theory_to_facts(result.theory)


def test_write_frame_table_round_trip_keeps_mining(tables, tmp_path, result):
    path = tmp_path / "approach_a.csv"
    write_frame_table(tables[0], path)
    again = mine([read_frame_table(path), tables[1]], ONTOLOGY, fps=[10, 10],
                 names=["approach_a", "approach_b"])
    assert theory_to_facts(again.theory) == theory_to_facts(result.theory)


def reference_exclusive_filter(pair: list[bool], empty: list[bool], min_run: int,
                               max_gap: int) -> tuple[list[bool], list[bool]]:
    """Loops: each signal cleaned on its own; at frames where both then hold, the raw one
    stays; pieces shorter than min_run go."""
    def cleaned(x: list[bool]) -> list[bool]:
        out = list(x)
        ons = [t for t, v in enumerate(x) if v]
        for a, b in zip(ons, ons[1:], strict=False):
            if 1 < b - a <= max_gap + 1:
                out[a:b] = [True] * (b - a)
        return drop(out)

    def drop(x: list[bool]) -> list[bool]:
        out, t = list(x), 0
        while t < len(x):
            if x[t]:
                u = t
                while u < len(x) and x[u]:
                    u += 1
                if u - t < min_run:
                    out[t:u] = [False] * (u - t)
                t = u
            else:
                t += 1
        return out

    p, e = cleaned(pair), cleaned(empty)
    if not any(a and b for a, b in zip(p, e, strict=True)):
        return p, e
    both = [a and b for a, b in zip(p, e, strict=True)]
    p = drop([pair[t] if both[t] else p[t] for t in range(len(p))])
    e = drop([empty[t] if both[t] else e[t] for t in range(len(e))])
    return p, e


@settings(max_examples=200, deadline=None)
@given(st.lists(st.booleans(), min_size=1, max_size=60), st.integers(1, 6), st.integers(0, 4))
def test_the_noise_filter_keeps_pair_and_empty_terms_exclusive(pair, min_run, max_gap):
    """``cup_back_plate`` and ``cup_back_empty`` (one cup): never both after filtering, and
    what the filter gives is the reference's (the empty term is the pair's complement, as
    spatial_terms computes it for an object always seen)."""
    empty = [not v for v in pair]
    terms = [make_term(Shape("cup", "back", "plate"), "pair"),
             make_term(Shape("cup", "back", None), "empty")]
    raw = TermSignals(1, terms, np.array([pair, empty], dtype=bool).T)
    out = denoise(raw, min_run, max_gap, {"cup"})
    assert not (out.signals[:, 0] & out.signals[:, 1]).any()
    want = reference_exclusive_filter(pair, empty, min_run, max_gap)
    assert (out.signals[:, 0].tolist(), out.signals[:, 1].tolist()) == want
    assert [(s.tolist(), e.tolist()) for s, e in out.runs] == [
        tuple(x.tolist() for x in runs_of(out.signals[:, j])) for j in range(2)]
    two_cups = denoise(raw, min_run, max_gap)  # not exclusive: filtered one by one
    assert two_cups.signals[:, 0].tolist() == clean(np.array(pair), min_run, max_gap).tolist()
