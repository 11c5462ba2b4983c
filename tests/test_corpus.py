"""The realistic corpus: determinism, noise as measured on real takes, a consistent ground truth,
the shipped set, and the scoring code of the mining-fidelity benchmark."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import read_frame_table
from gstl.mining.terms import describe, spatial_terms
from gstl.ontology import parse_ontology
from gstl.space.directions import box_distance
from gstl.video.corpus import (
    FRAMES,
    HANDS,
    MAX_DRIFT,
    N_OBJECTS,
    ONTOLOGY_TEXT,
    generate_take,
    read_truth,
    relations,
    tol_margins,
    write_take,
)
from tests.benchmarks.fidelity import (
    Span,
    action_score,
    episode_score,
    match,
    report_episodes,
    right_action,
    truth_report,
    truth_spans,
    typed,
    undecidable_reason,
)
from tests.benchmarks.naive_contact import box_gaps, naive_episodes, runs

SHIPPED = Path(__file__).resolve().parent / "data" / "realistic"
SEEDS = range(1, 13)


@cache
def take(seed: int):
    return generate_take(seed)


def centres(boxes: np.ndarray) -> np.ndarray:
    return (boxes[..., 0::2] + boxes[..., 1::2]) / 2


def movers_of(m) -> set[str]:
    return {m.object, *m.carried}


# --------------------------------------------------------------------------- the generator


def test_a_seed_gives_the_same_take_byte_for_byte(tmp_path):
    a, b = generate_take(5), generate_take(5)
    assert a.measured == b.measured and a.truth == b.truth
    assert a.truth_dict() == b.truth_dict()
    write_take(a, tmp_path / "a")
    write_take(b, tmp_path / "b")
    for name in ("take_5.csv", "take_5.truth.json", "ontology.txt"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    assert generate_take(6).measured != a.measured


def check_shape(t) -> None:
    assert FRAMES[0] <= t.truth.n_frames <= FRAMES[1]
    scene = [typ for typ in t.truth.types if typ != "hand"]
    assert N_OBJECTS[0] <= len(scene) <= N_OBJECTS[1]
    assert len(set(scene)) == len(scene)  # distinct types: type terms name one object
    assert [o for o in t.truth.objects if o in HANDS] == sorted(HANDS)
    for m in t.manipulations:
        assert 50 <= m.last - m.first + 1 <= 620


def test_static_noise_matches_the_real_takes():
    """Median over static objects of the std of the box centre, and of the 95th percentile of
    its frame-to-frame change, per axis, within 15 % of the figures measured on real takes
    (depth glitches and dropped rows left out: they are modelled on their own). The figures are
    written here, not read from the generator, so changing them there fails this test."""
    stds, steps = [], []
    for seed in SEEDS:
        t = take(seed)
        moving = set().union(*(movers_of(m) for m in t.manipulations))
        boxes = t.measured.boxes.copy()
        for g in t.noise["glitches"]:
            boxes[g["first"] - 1:g["last"], t.measured.objects.index(g["object"])] = np.nan
        for k, obj in enumerate(t.measured.objects):
            if t.measured.types[k] == "hand" or obj in moving:
                continue
            c = centres(boxes[:, k]) * 100
            stds.append(np.nanstd(c, axis=0))
            steps.append(np.nanpercentile(np.abs(np.diff(c, axis=0)), 95, axis=0))
    assert len(stds) >= 10
    std, step = np.median(stds, axis=0), np.median(steps, axis=0)
    np.testing.assert_allclose(std, [0.3, 0.9, 0.5], rtol=0.15)
    np.testing.assert_allclose(step, [0.5, 1.7, 0.6], rtol=0.15)
    assert std[1] == max(std) and step[1] == max(step)  # y, the depth, is the noisiest


def check_noise_events(t) -> None:
    assert len(t.noise["glitches"]) >= 2 and t.noise["dropped"]
    for g in t.noise["glitches"]:
        assert 1 <= g["last"] - g["first"] + 1 <= 13 and g["metres"] > 0
        k = t.measured.objects.index(g["object"])
        y = centres(t.measured.boxes[:, k])[:, 1] - centres(t.truth.boxes[:, k])[:, 1]
        clean = y.copy()
        for other in t.noise["glitches"]:
            if other["object"] == g["object"]:
                clean[other["first"] - 1:other["last"]] = np.nan
        before = clean[max(0, g["first"] - 11):g["first"] - 1]
        during = y[g["first"] - 1:g["last"]]
        if np.isfinite(before).any() and np.isfinite(during).any():
            # the depth jumped towards the camera
            assert np.nanmean(during) - np.nanmean(before) < -0.5 * g["metres"]
    for d in t.noise["dropped"]:
        k = t.measured.objects.index(d["object"])
        assert np.isnan(t.measured.boxes[d["first"] - 1:d["last"], k]).all()
    for s in t.noise["slides"]:
        assert 0 < s["metres"] <= MAX_DRIFT


def check_contact(t) -> None:
    seed = t.seed
    objects = t.truth.objects
    for m in t.manipulations:
        h, o = objects.index(m.agent), objects.index(m.object)
        gaps = [box_distance(t.truth.boxes[f - 1, h], t.truth.boxes[f - 1, o])
                for f in range(m.first, m.last + 1)]
        assert max(gaps) <= 0.0045, (seed, m.id)


def check_motion(t) -> None:
    """Every change of a true box lies inside the contact frames of a manipulation of that
    object (or one carried with it); in a move the object keeps its offset to the hand."""
    seed = t.seed
    objects = t.truth.objects
    c = centres(t.truth.boxes)
    for k, obj in enumerate(objects):
        if obj in HANDS:
            continue
        moved = np.flatnonzero(np.abs(np.diff(c[:, k], axis=0)).max(axis=1) > 1e-9) + 2
        windows = [(m.first, m.last) for m in t.manipulations if obj in movers_of(m)]
        assert all(any(a <= f <= b for a, b in windows) for f in moved), (seed, obj)
    for m in t.manipulations:
        h, o = objects.index(m.agent), objects.index(m.object)
        span = slice(m.first - 1, m.last)
        if m.kind != "held":
            rel = c[span, o] - c[span, h]
            assert np.abs(rel - rel[0]).max() < 5e-6, (seed, m.id)  # truth kept to 1 µm
        for other in m.carried:  # what stands on it rides along
            rel = c[span, objects.index(other)] - c[span, o]
            assert np.abs(rel - rel[0]).max() < 5e-6, (seed, m.id)  # truth kept to 1 µm
        travel = np.linalg.norm(c[m.last, o] - c[m.first - 2, o])
        if m.kind == "moved":
            assert travel > 0.05 and m.before != m.after, (seed, m.id)
        else:  # put back where it was: no relation changes
            assert travel < 1e-9 and m.before == m.after, (seed, m.id)


def check_one_at_a_time(t) -> None:
    for a in t.manipulations:
        for b in t.manipulations:
            if a.id < b.id and a.first <= b.last and b.first <= a.last:
                assert a.agent != b.agent  # a hand does one thing at a time
                assert not movers_of(a) & movers_of(b)  # one hand per object


def check_no_unexplained_contact(t) -> None:
    """A hand comes within 5 mm of an object only around a manipulation of it by that hand
    (hovering 3-6 cm away is not contact)."""
    objects = t.truth.objects
    frames = t.truth.frames
    for hand in HANDS:
        for k, obj in enumerate(objects):
            if obj in HANDS:
                continue
            close = box_gaps(t.truth, objects.index(hand), k) < 0.005
            for m in t.manipulations:
                if m.agent == hand and obj in movers_of(m):
                    close &= (frames < m.first - 8) | (frames > m.last + 8)
            assert not close.any(), (t.seed, hand, obj, frames[close][:5])


CHECKS = (check_shape, check_noise_events, check_contact, check_motion, check_one_at_a_time,
          check_no_unexplained_contact)


@pytest.mark.parametrize("check", CHECKS, ids=lambda c: c.__name__)
def test_takes_are_consistent(check):
    for seed in SEEDS:
        check(take(seed))


@settings(max_examples=8, deadline=None)
@given(st.integers(0, 10 ** 6))
def test_any_seed_gives_a_consistent_take(seed):
    t = generate_take(seed)
    for check in CHECKS:
        check(t)


def test_manipulations_of_the_corpus():
    kinds, overlap, hover = [], False, False
    for seed in SEEDS:
        t = take(seed)
        ms = t.manipulations
        kinds += [m.kind for m in ms]
        for a in ms:
            for b in ms:
                if a.id < b.id and a.first <= b.last and b.first <= a.last:
                    assert a.agent != b.agent  # a hand does one thing at a time
                    assert not movers_of(a) & movers_of(b)  # one hand per object
                    overlap = True
        objects = t.truth.objects
        for hand in HANDS:
            h = objects.index(hand)
            for k, obj in enumerate(objects):
                if obj in HANDS:
                    continue
                gaps = np.array([box_distance(t.truth.boxes[f, h], t.truth.boxes[f, k])
                                 for f in range(0, t.truth.n_frames, 3)])
                touched = [(m.first, m.last) for m in ms if m.agent == hand and m.object == obj]
                frames = np.arange(0, t.truth.n_frames, 3) + 1
                untouched = ~np.any([(frames >= a - 30) & (frames <= b + 30)
                                     for a, b in touched] or [np.zeros_like(frames, bool)],
                                    axis=0)
                hover |= bool(((gaps >= 0.03) & (gaps <= 0.06) & untouched).any())
    assert overlap and hover
    assert set(kinds) == {"held", "moved_and_put_back", "moved"}
    assert 0.3 <= kinds.count("moved") / len(kinds) <= 0.7  # about half change no relation


def test_truth_relations_mean_what_the_miners_terms_mean():
    """The truth's before/after are the miner's pair and empty terms on the noise-free boxes,
    restricted to the moved objects."""
    ontology = parse_ontology(ONTOLOGY_TEXT)
    for seed in (1, 2, 3, 4):
        t = take(seed)
        signals = spatial_terms(t.truth, ontology, general=False)
        types = t.objects
        for m in t.manipulations:
            movers = {types[o] for o in movers_of(m)}
            for frame, truth in ((m.first - 1, m.before), (m.last + 1, m.after)):
                seen = set()
                for name in signals.at(frame, ("pair", "empty")):
                    shape = describe(signals.terms[signals.index[name]].formula)
                    triple = (shape.subject, shape.direction, shape.obj or "empty")
                    if triple[0] in movers or (shape.obj in movers):
                        seen.add(triple)
                assert seen == typed(truth, types), (seed, m.id, frame)


# --------------------------------------------------------------------------- files and command


def shipped_truths() -> list[dict]:
    return [read_truth(p) for p in sorted(SHIPPED.glob("*.truth.json"))]


def test_shipped_tables_load_and_agree_with_their_truth():
    truths = shipped_truths()
    assert len(truths) == 8
    assert sum(p.stat().st_size for p in SHIPPED.iterdir()) < 3_000_000
    for truth in truths:
        table = read_frame_table(SHIPPED / truth["table"])
        assert dict(zip(table.objects, table.types, strict=True)) == truth["objects"]
        assert [table.first_frame, table.first_frame + table.n_frames - 1] == truth["frames"]
        assert np.isnan(table.boxes[:, :, 0]).any()  # dropped rows are absent, not zeros
        assert str(truth["seed"]) in (SHIPPED / "README.md").read_text()


def test_the_shipped_set_is_what_the_command_generates(tmp_path, capsys):
    assert main(["-q", "corpus", "--takes", "1", "--seed", "3", "-o", str(tmp_path)]) == 0
    for name in ("take_3.csv", "take_3.truth.json", "ontology.txt"):
        assert (tmp_path / name).read_bytes() == (SHIPPED / name).read_bytes(), name


def test_command_errors_are_one_line(tmp_path, capsys):
    assert main(["corpus", "--takes", "0", "-o", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--takes" in err
    afile = tmp_path / "file"
    afile.write_text("x")
    assert main(["corpus", "-o", str(afile)]) == 2
    assert "not a folder" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["corpus", "--help"])
    assert "Example:" in capsys.readouterr().out


def test_read_truth_names_the_file(tmp_path):
    bad = tmp_path / "t.truth.json"
    bad.write_text("{")
    with pytest.raises(GstlError, match="t.truth.json"):
        read_truth(bad)
    bad.write_text(json.dumps({"manipulations": [{"id": "m1", "kind": "tossed"}]}))
    with pytest.raises(GstlError, match="manipulation 0"):
        read_truth(bad)


# --------------------------------------------------------------------------- scoring


def test_truth_scored_against_itself_is_perfect():
    for truth in shipped_truths():
        report = truth_report(truth)
        episodes = report_episodes(report, truth["take"])
        found = [Span(e["agent"], e["object"], e["first"], e["last"]) for e in episodes]
        score = episode_score(found, truth_spans(truth))
        assert score.recall == 1 and score.precision == 1
        right, total, lines = action_score(report, truth)
        assert right == total == sum(m["kind"] == "moved" for m in truth["manipulations"])
        assert all(line.endswith(": right") for line in lines)


def test_a_wrong_effect_is_not_the_right_action():
    truth = next(t for t in shipped_truths() if any(m["kind"] == "moved"
                                                    for m in t["manipulations"]))
    report = truth_report(truth)
    m = next(m for m in truth["manipulations"] if m["kind"] == "moved")
    action = next(a for a in report["actions"] if a["name"] == f"truth_{m['id']}")
    ok, _ = right_action(action, m, report["terms"], truth["objects"])
    assert ok
    for key in ("add", "del"):
        if action[key]:
            wrong = {**action, key: action[key][1:]}
            assert not right_action(wrong, m, report["terms"], truth["objects"])[0]
    other = next(o for o in truth["objects"] if o not in (m["object"], *HANDS))
    assert not right_action({**action, "object": other}, m, report["terms"],
                            truth["objects"])[0]


def test_episode_matching_rule():
    truth = [Span("left_hand_1", "cup_1", 100, 199)]
    assert episode_score([Span("left_hand_1", "cup_1", 150, 400)], truth).recall == 1
    assert episode_score([Span("left_hand_1", "cup_1", 151, 400)], truth).recall == 0
    assert episode_score([Span("right_hand_1", "cup_1", 100, 199)], truth).recall == 0
    split = episode_score([Span("left_hand_1", "cup_1", 100, 150),
                           Span("left_hand_1", "cup_1", 151, 199)], truth)
    assert (split.recall, split.precision) == (1, 0.5)
    assert match([Span(None, "cup_1", 100, 199)], truth) == [(0, 0)]  # agent not reported
    # nothing found is no precision at all, and no truth no recall: n/a, not 1.00
    nothing = episode_score([], truth)
    assert (nothing.recall, nothing.precision) == (0, None)
    assert episode_score([Span("left_hand_1", "cup_1", 1, 9)], []).recall is None


@settings(max_examples=200, deadline=None)
@given(st.lists(st.booleans(), max_size=60))
def test_runs_against_a_loop(mask):
    expected, start = [], None
    for i, v in enumerate([*mask, False]):
        if v and start is None:
            start = i
        elif not v and start is not None:
            expected.append((start, i - 1))
            start = None
    assert runs(np.array(mask, dtype=bool)) == expected


def test_naive_rule_against_a_frame_by_frame_loop():
    truth = shipped_truths()[0]
    table = read_frame_table(SHIPPED / truth["table"])
    expected = []
    for h, hand in enumerate(table.objects):
        if table.types[h] != "hand":
            continue
        for o, obj in enumerate(table.objects):
            if table.types[o] == "hand":
                continue
            run = []
            for t in range(table.n_frames + 1):
                a = table.boxes[t, h] if t < table.n_frames else None
                b = table.boxes[t, o] if t < table.n_frames else None
                near = a is not None and not np.isnan(a[0]) and not np.isnan(b[0]) \
                    and box_distance(a, b) <= 0.01
                if near:
                    run.append(t)
                elif run:
                    if len(run) >= 15:
                        expected.append({"agent": hand, "object": obj,
                                         "first": run[0] + 1, "last": run[-1] + 1})
                    run = []
    found = naive_episodes(table)
    key = lambda e: (e["first"], e["agent"], e["object"])  # noqa: E731
    assert sorted(found, key=key) == sorted(expected, key=key) and found
    score = episode_score([Span(e["agent"], e["object"], e["first"], e["last"]) for e in found],
                          truth_spans(truth))
    assert 0 < score.recall <= 1 and 0 < score.precision < 1


def test_the_miner_meets_a_realistic_take_without_a_traceback(capsys):
    """Whatever it finds, ``gstl mine`` answers a realistic take with a report (exit 0) or a
    one-line error (exit 2)."""
    code = main(["-q", "mine", str(SHIPPED / "take_1.csv"), "--json",
                 "--ontology", str(SHIPPED / "ontology.txt")])
    out, err = capsys.readouterr()
    assert code in (0, 2)
    if code == 0:  # the bench can score it, with or without episodes
        report = json.loads(out)
        assert report["demos"][0]["name"] == "take_1"
        truth = read_truth(SHIPPED / "take_1.truth.json")
        right, total, lines = action_score(report, truth)
        assert 0 <= right <= total == len(lines)
        assert total == sum(m["kind"] == "moved" for m in truth["manipulations"])
        episodes = report_episodes(report, "take_1")
        assert episodes is None or isinstance(episodes, list)
    else:
        assert err.count("\n") == 1


def test_every_verb_occurs_and_what_is_carried_rides_along():
    verbs, carried = set(), 0
    for seed in range(1, 41):
        t = take(seed)
        verbs |= {m.verb for m in t.manipulations}
        if any(m.carried for m in t.manipulations):
            carried += 1
            check_motion(t)
    assert verbs == {"hold", "stir", "pour", "lift", "move", "carry_by"}
    assert carried >= 2


# --------------------------------------------------------------------------- held-out settings


def static_spread(t) -> np.ndarray:
    """Per axis, the median over scene objects that never move of the std of the measured
    box centre (what the noise scale acts on)."""
    c = centres(t.measured.boxes)
    truth = centres(t.truth.boxes)
    still = [k for k, typ in enumerate(t.truth.types)
             if typ != "hand" and np.ptp(truth[:, k], axis=0).max() < 1e-9]
    return np.median([np.nanstd(c[:, k], axis=0) for k in still], axis=0)


def test_a_variation_scales_the_noise_and_the_object_count():
    from gstl.video.corpus import Variation

    base = take(3)
    loud = generate_take(3, variation=Variation(noise=2.0))
    assert loud.truth_dict()["variation"] == {"noise": 2.0, "objects": [5, 7], "sizes": 0.0}
    assert "variation" not in base.truth_dict()
    ratio = static_spread(loud) / static_spread(base)
    assert np.all(ratio > 1.5) and np.all(ratio < 2.5)
    many = generate_take(4, variation=Variation(objects=(8, 8), sizes=0.2))
    assert sum(typ != "hand" for typ in many.truth.types) == 8
    check_truth_relations(many)


def check_truth_relations(t) -> None:
    """Every manipulation's relations and eps_margin follow from the noise-free boxes."""
    from gstl.video.corpus import relations

    scene = [k for k, typ in enumerate(t.truth.types) if typ != "hand"]
    for m in t.manipulations:
        movers = {m.object, *m.carried}
        margins = []
        for frame, rel in ((m.first - 1, m.before), (m.last + 1, m.after)):
            boxes = {t.truth.objects[k]: t.truth.boxes[frame - 1, k] for k in scene}
            assert relations(boxes, movers) == set(rel)
            margins += [abs(box_distance(boxes[x], boxes[y]) - 0.05)
                        for x in movers for y in boxes if y not in movers]
        assert m.eps_margin == round(min([1.0, *margins]), 4)


def test_the_eps_margin_is_the_distance_of_a_gap_to_eps():
    check_truth_relations(take(2))


def test_the_tol_margin_of_a_cup_on_a_plate():
    """A cup standing on a plate: 1 cm (δ) of lift in z makes it overlap the plate, not stand on
    it; sideways the plate must slide 15 cm before the cup leaves its top."""
    boxes = {"cup_1": (0.0, 0.08, 0.0, 0.08, 0.02, 0.12),
             "plate_1": (-0.08, 0.16, -0.08, 0.16, 0.0, 0.02)}
    assert ("cup_1", "top", "plate_1") in relations(boxes, {"cup_1"})
    assert tol_margins(boxes, {"cup_1"}) == pytest.approx([0.15, 0.15, 0.01])
    far = {**boxes, "plate_1": (0.5, 0.6, 0.5, 0.6, 0.0, 0.02)}  # no neighbour: no margin
    assert tol_margins(far, {"cup_1"}) == [1.0, 1.0, 1.0]


@pytest.mark.parametrize("seed", [3, 5])
def test_no_shift_below_the_margins_changes_the_truth(seed):
    """Reference check of tol_margin: shifting any scene box along one axis by less than both
    margins leaves every manipulation's relations as they are."""
    t = take(seed)
    scene = [k for k, typ in enumerate(t.truth.types) if typ != "hand"]
    for m in t.manipulations:
        for frame, rel in ((m.first - 1, m.before), (m.last + 1, m.after)):
            boxes = {t.truth.objects[k]: t.truth.boxes[frame - 1, k] for k in scene}
            for k in range(3):
                # rounding of the margins in the truth: stay 0.1 mm inside
                limit = min(m.eps_margin, m.tol_margin[k]) - 2e-4
                for name in boxes:
                    for s in np.linspace(-limit, limit, 9) if limit > 0 else ():
                        moved = {**boxes, name: boxes[name].copy()}
                        moved[name][2 * k:2 * k + 2] += s
                        assert relations(moved, movers_of(m)) == set(rel), (m.id, name, k, s)


def test_undecidable_reasons_scale_with_the_noise():
    m = {"eps_margin": 0.03, "tol_margin": [1.0, 1.0, 0.005]}
    assert "along z" in undecidable_reason(m)  # below √2 × 0.5 cm
    assert undecidable_reason(m, noise=0.5) is None
    assert "of eps" in undecidable_reason({"eps_margin": 0.01})
    assert undecidable_reason({}) is None  # truth files without margins: decidable


@pytest.mark.parametrize("option", [["--objects", "9-3"], ["--objects", "many"],
                                    ["--noise", "-1"], ["--sizes", "0.7"]])
def test_bad_corpus_settings_are_one_line_and_exit_2(option, tmp_path, capsys):
    code = main(["corpus", "--takes", "1", "-o", str(tmp_path / "c"), *option])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "c").exists() or not any((tmp_path / "c").iterdir())


def test_the_refused_size_spread_is_outside_the_range_the_message_states(tmp_path, capsys):
    """--sizes 0.5 was refused with 'must lie in 0..0.5', which states 0.5 allowed."""
    assert main(["corpus", "--takes", "1", "-o", str(tmp_path / "c"), "--sizes", "0.5"]) == 2
    assert "[0, 0.5)" in capsys.readouterr().err


def test_the_carried_object_may_name_the_action():
    """A carry-by manipulation (the hand holds the cup, the plate under it moves): an action
    about the plate is right, and wrong when only the touched object counts."""
    truth = next(t for t in shipped_truths()
                 if any(m["kind"] == "moved" and m["carried"] for m in t["manipulations"]))
    report = truth_report(truth)
    m = next(m for m in truth["manipulations"] if m["kind"] == "moved" and m["carried"])
    action = next(a for a in report["actions"] if a["name"] == f"truth_{m['id']}")
    carried = {**action, "object": m["carried"][0]}
    assert right_action(carried, m, report["terms"], truth["objects"])[0]
    ok, why = right_action(carried, m, report["terms"], truth["objects"], carried_ok=False)
    assert not ok and why.startswith("object")
