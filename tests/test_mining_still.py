"""Relations of still objects read from their still stretch's box (gstl.mining.stillness)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.mining.hands import Motion
from gstl.mining.stillness import still_boxes, still_frames, stretches
from gstl.mining.terms import spatial_terms
from tests.helpers.takes import CUP, FAR, FPS, ONTOLOGY, N, Take, carry


def reference_still(moving: list[bool], guard: int) -> list[bool]:
    return [not any(moving[max(0, t - guard):t + guard + 1]) for t in range(len(moving))]


def reference_boxes(boxes: np.ndarray, still: np.ndarray) -> np.ndarray:
    """Frame by frame: walk to both ends of the frame's stretch and take the median there."""
    out = boxes.copy()
    n = boxes.shape[0]
    for k in range(boxes.shape[1]):
        for t in range(n):
            if not still[t, k] or np.isnan(boxes[t, k, 0]):
                continue
            a = t
            while a > 0 and still[a - 1, k]:
                a -= 1
            b = t
            while b + 1 < n and still[b + 1, k]:
                b += 1
            rows = boxes[a:b + 1, k]
            rows = rows[~np.isnan(rows[:, 0])]
            out[t, k] = np.median(rows, axis=0)
    return out


@settings(max_examples=60, deadline=None)
@given(st.lists(st.booleans(), min_size=1, max_size=30), st.integers(0, 4))
def test_still_frames_match_a_loop(moving, guard):
    got = still_frames(np.array(moving)[:, None], guard)[:, 0]
    assert got.tolist() == reference_still(moving, guard)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 25), st.integers(1, 3), st.integers(0, 2 ** 32 - 1))
def test_still_boxes_match_a_per_frame_median(n, objects, seed):
    rng = np.random.default_rng(seed)
    boxes = rng.normal(size=(n, objects, 6))
    boxes[rng.random((n, objects)) < 0.2] = np.nan  # unseen rows
    still = rng.random((n, objects)) < 0.7
    got = still_boxes(boxes, still)
    np.testing.assert_allclose(got, reference_boxes(boxes, still), equal_nan=True)
    starts, ends = stretches(still[:, 0])
    assert sum(e - s + 1 for s, e in zip(starts, ends, strict=True)) == still[:, 0].sum()


def near_eps(gap_cm: float) -> Take:
    """A spoon behind the cup at a gap of ``gap_cm`` along y (the noisiest axis, 0.9 cm of
    jitter) for the whole take, and a hand far away."""
    y0 = CUP[3] + gap_cm / 100
    spoon = (CUP[0], CUP[0] + 0.02, y0, y0 + 0.12, 0.0, 0.02)
    return Take({"cup_1": ("cup", CUP), "spoon_1": ("spoon", spoon),
                 "right_hand_1": ("hand", FAR)})


def held(table, name: str, still: bool) -> np.ndarray:
    signals = spatial_terms(table, ONTOLOGY, general=False, still=still,
                            motion=Motion(fps=FPS))
    return signals.signals[:, signals.index[name]] if name in signals.index \
        else np.zeros(signals.n_frames, dtype=bool)


def test_a_gap_near_eps_is_read_from_the_stretch_not_frame_by_frame():
    """ε = 5 cm. At 5.6 cm the jitter dips below ε now and then: frame by frame the hysteresis
    then holds the relation for most of the take; from the stretch's median box, never. At
    4.4 cm it holds at every frame."""
    for seed in (1, 2, 3):
        far = near_eps(5.6).table(seed)
        assert held(far, "spoon_back_cup", still=False).mean() > 0.3, seed  # the old reading
        assert not held(far, "spoon_back_cup", still=True).any(), seed
        near = near_eps(4.4).table(seed)
        assert held(near, "spoon_back_cup", still=True).all(), seed
        assert not held(near, "spoon_back_empty", still=True).any(), seed


def test_a_relation_changes_where_the_object_moves():
    """The hand carries the spoon from 5.6 cm behind the cup to 3 cm behind it: the relation
    changes only while the spoon moves (frame by frame there, lifted above the cup and back),
    and holds from the release to the end."""
    take = near_eps(5.6)
    start = tuple(take.boxes["spoon_1"][0])
    end = (start[0], start[1], start[2] - 0.026, start[3] - 0.026, start[4], start[5])
    last = carry(take, "right_hand_1", "spoon_1", 200, start, end)
    for seed in (4, 5):
        signal = held(take.table(seed), "spoon_back_cup", still=True)
        changes = np.flatnonzero(np.diff(signal.astype(int)))
        assert len(changes) and 200 <= changes[0] and changes[-1] <= last, (seed, changes)
        assert signal[last:].all() and not signal[:200].any() and len(signal) == N
        old = held(take.table(seed), "spoon_back_cup", still=False)
        assert old[:200].any(), seed  # frame by frame it held before the move


def thin_plate_carry(seed: int, sink: float):
    """The hand carries a 2 cm plate with the cup on it 30 cm to the right; after the
    put-down the cup's measured box sits ``sink`` metres lower (a drift of the measurement)."""
    plate = (0.60, 0.80, 0.36, 0.52, 0.0, 0.02)
    cup = (0.66, 0.74, 0.40, 0.48, 0.02, 0.12)
    take = Take({"plate_1": ("plate", plate), "cup_1": ("cup", cup),
                 "right_hand_1": ("hand", FAR)})
    moved = (plate[0] - 0.30, plate[1] - 0.30, *plate[2:])
    last = carry(take, "right_hand_1", "plate_1", 100, plate, moved, riders=("cup_1",))
    take.boxes["cup_1"][last - 40:, 4:6] -= sink
    return take.table(seed), last


def test_a_rider_keeps_its_relation_to_the_carrier_through_the_carry():
    """Read from its own still stretch after the put-down, the sunk cup's bottom lies within δ
    of both faces of the thin plate: not "top". Moving together with the plate, the pair's
    joint stretch spans before, during and after the carry: "top" throughout."""
    from dataclasses import replace

    from gstl.mining.hands import hand_signals

    for seed in (1, 2):
        table, last = thin_plate_carry(seed, 0.014)
        hands = hand_signals(table, {"hand"}, Motion(fps=FPS))
        joint = spatial_terms(table, ONTOLOGY, general=False, hands=hands,
                              motion=Motion(fps=FPS))
        top = joint.signals[:, joint.index["cup_top_plate"]]
        assert top.all(), (seed, np.flatnonzero(~top))
        own = spatial_terms(table, ONTOLOGY, general=False, hands=replace(hands, velocity=None),
                            motion=Motion(fps=FPS))
        assert not own.signals[last + 20:, own.index["cup_top_plate"]].any(), seed


def reference_joint(boxes, moving, velocity, pair, speed, guard, min_run):
    """joint_stretches for one pair, frame by frame with loops."""
    i, j = pair
    n = len(boxes)
    rel = [float(np.linalg.norm(velocity[t, i] - velocity[t, j])) for t in range(n)]
    together = [bool(moving[t, i] and moving[t, j] and rel[t] < speed) for t in range(n)]
    if not any(together):
        return None
    apart, state = [], False
    for r in rel:
        state = True if r > speed else False if r < speed / 2 else state
        apart.append(state)
    t = 0
    while t < n:  # runs of relative motion shorter than min_run go
        if apart[t]:
            e = t
            while e + 1 < n and apart[e + 1]:
                e += 1
            if e - t + 1 < min_run:
                apart[t:e + 1] = [False] * (e - t + 1)
            t = e + 1
        else:
            t += 1
    calm = reference_still(apart, guard)
    mask = np.zeros(n, dtype=bool)
    a, b = np.full((n, 6), np.nan), np.full((n, 6), np.nan)
    seen = [not (np.isnan(boxes[t, i, 0]) or np.isnan(boxes[t, j, 0])) for t in range(n)]
    t = 0
    while t < n:
        if not calm[t]:
            t += 1
            continue
        e = t
        while e + 1 < n and calm[e + 1]:
            e += 1
        rows = [u for u in range(t, e + 1) if seen[u]]
        if any(together[t:e + 1]) and rows:
            shift = [np.repeat((boxes[u, j, 0::2] + boxes[u, j, 1::2]) / 2, 2) for u in rows]
            a[rows] = np.median([boxes[u, i] - s for u, s in zip(rows, shift, strict=True)], axis=0)
            b[rows] = np.median([boxes[u, j] - s for u, s in zip(rows, shift, strict=True)], axis=0)
            mask[rows] = True
        t = e + 1
    return (mask, a, b) if mask.any() else None


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 30), st.integers(0, 3), st.integers(1, 4), st.sampled_from([0.3, 0.5]),
       st.integers(0, 2 ** 32 - 1))
def test_joint_stretches_match_a_loop(n, guard, min_run, spread, seed):
    from gstl.mining.stillness import joint_stretches

    rng = np.random.default_rng(seed)
    boxes = rng.normal(size=(n, 3, 6))
    boxes[rng.random((n, 3)) < 0.15] = np.nan
    moving = rng.random((n, 3)) < 0.6
    velocity = rng.normal(0, spread, (n, 3, 3))  # relative speeds on both sides of 1.2
    pairs = [(0, 1), (0, 2), (1, 2)]
    got = joint_stretches(boxes, moving, velocity, pairs, 1.2, guard, min_run)
    for p, pair in enumerate(pairs):
        want = reference_joint(boxes, moving, velocity, pair, 1.2, guard, min_run)
        assert (p in got) == (want is not None), (p, pair)
        if want is not None:
            for x, y in zip(got[p], want, strict=True):
                np.testing.assert_allclose(x, y, equal_nan=True)


def stack_terms(cup: tuple, support: tuple, rest: float | None = None, seed: int = 1):
    """Terms of a still take: a cup and a support (a 3 cm plate, or a spoon), a hand far away."""
    take = Take({"cup_1": ("cup", cup), "plate_1": ("plate", support),
                 "right_hand_1": ("hand", FAR)})
    extra = {} if rest is None else {"rest": rest}
    return spatial_terms(take.table(seed), ONTOLOGY, general=False, motion=Motion(fps=FPS),
                         **extra)


def test_a_cup_whose_measured_bottom_sinks_into_its_plate_is_set_down_on_it():
    """The cup's measured bottom 1.3 cm inside a 3 cm plate (its height drifted): beyond δ the
    boxes overlap in z, so as measured the cup is not on the plate; set down, it is."""
    plate = (0.60, 0.80, 0.36, 0.52, 0.0, 0.03)
    cup = (0.66, 0.74, 0.40, 0.48, 0.017, 0.13)
    for seed in (1, 2):
        as_measured = stack_terms(cup, plate, rest=0.0, seed=seed)
        assert "cup_top_plate" not in as_measured.index or not as_measured.signals[
            :, as_measured.index["cup_top_plate"]].any()
        set_down = stack_terms(cup, plate, seed=seed)
        assert set_down.signals[:, set_down.index["cup_top_plate"]].all(), seed


def test_objects_side_by_side_are_no_stack():
    """A cup beside a 2 cm plate whose measured footprint overlaps the cup's by 1.5 cm: the
    cup's bottom is as near the plate's bottom as its top, so it is not lifted onto it."""
    plate = (0.465, 0.60, 0.40, 0.52, 0.0, 0.02)
    for seed in (1, 2):
        terms = stack_terms(CUP, plate, seed=seed)
        assert "cup_top_plate" not in terms.index or not terms.signals[
            :, terms.index["cup_top_plate"]].any(), seed


def reference_rest(boxes, still, objects, tol, band):
    """rest_on_supports frame by frame, object by object, with loops."""
    out = boxes.copy()
    for t in range(boxes.shape[0]):
        for x in objects:
            best = None
            for y in objects:
                bx, by = boxes[t, x], boxes[t, y]
                if y == x or not (still[t, x] and still[t, y]) or np.isnan(bx[0] + by[0]):
                    continue
                shared = all(min(bx[2 * k + 1], by[2 * k + 1]) - max(bx[2 * k], by[2 * k]) > tol
                             for k in (0, 1))
                d = bx[4] - by[5]
                if shared and abs(d) < band and abs(d) < abs(bx[4] - by[4]) and (
                        best is None or abs(d) < abs(best)):
                    best = d
            if best is not None:
                out[t, x, 4:6] -= best
    return out


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 12), st.integers(2, 4), st.integers(0, 2 ** 32 - 1))
def test_rest_on_supports_matches_a_loop(n, objects, seed):
    from gstl.mining.stillness import rest_on_supports

    rng = np.random.default_rng(seed)
    lo = rng.uniform(0, 0.1, (n, objects, 3)).round(3)
    lo[..., 2] = rng.choice([0.0, 0.02, 0.03], (n, objects)) + rng.normal(0, 0.01, (n, objects))
    boxes = np.empty((n, objects, 6))
    boxes[..., 0::2] = lo
    boxes[..., 1::2] = lo + rng.uniform(0.01, 0.1, (n, objects, 3))
    boxes[rng.random((n, objects)) < 0.1] = np.nan
    still = rng.random((n, objects)) < 0.8
    boxes = still_boxes(boxes, still)  # what the miner passes: constant over each stretch
    got = rest_on_supports(boxes, still, list(range(objects)), 0.01, 0.02)
    want = reference_rest(boxes, still, list(range(objects)), 0.01, 0.02)
    assert np.allclose(got, want, equal_nan=True)
