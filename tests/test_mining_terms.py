"""Per-frame template terms: the vectorised miner against a per-frame reference and the monitor."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.frames import from_rows, read_frame_table
from gstl.logic.ast import Child, Empty, Quant
from gstl.mining.hands import Motion
from gstl.mining.paper import TERMS, mined_names
from gstl.mining.terms import (
    DEFAULT_EPS,
    allen_codes,
    describe,
    shape_formula,
    spatial_terms,
    term_name,
)
from gstl.monitor import Monitor
from gstl.ontology import read_ontology
from gstl.space.allen import Allen, relation
from gstl.space.directions import box_distance, directions_of, relation3
from gstl.space.graph import build_signal

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "mining"
ONTOLOGY = read_ontology(ROOT / "data" / "ontology.txt")

def plain(eps: float) -> dict:
    """The per-frame terms of the monitor: no hysteresis, no still-stretch boxes, hand terms
    at ε, nothing carried."""
    return {"margin": 0.0, "tol_margin": 0.0, "still": False,
            "motion": Motion(contact=eps, contact_margin=0.0, speed=1e9)}


coord = st.integers(0, 12).map(lambda v: v / 4)


@st.composite
def interval_pair(draw):
    a, b, c, d = (draw(coord) for _ in range(4))
    return (min(a, b), max(a, b)), (min(c, d), max(c, d)), draw(st.sampled_from([0, 0.25, 0.6]))


@given(st.lists(interval_pair(), min_size=1, max_size=30))
def test_vectorised_allen_matches_relation(cases):
    xs = np.array([c[0][0] for c in cases])
    xe = np.array([c[0][1] for c in cases])
    ys = np.array([c[1][0] for c in cases])
    ye = np.array([c[1][1] for c in cases])
    for tol in {c[2] for c in cases}:
        codes = allen_codes(xs, xe, ys, ye, tol)
        order = list(Allen)
        assert [order[c] for c in codes] == [relation(c[0], c[1], tol) for c in cases]


def reference_terms(table, eps, tol, agents=("hand",)) -> list[set[str]]:
    """Per frame, straight from relation3 / directions_of / box_distance."""
    out = []
    for t in range(table.n_frames):
        seen = {k: table.boxes[t, k] for k in range(len(table.objects))
                if not np.isnan(table.boxes[t, k, 0])}
        names = set()
        for k, box in seen.items():
            a = table.types[k]
            if a in agents:
                for m, other in seen.items():
                    if table.types[m] not in agents and box_distance(box, other) < eps:
                        names.add(f"{a}_{table.types[m]}")
                continue
            taken = set()
            for m, other in seen.items():
                b = table.types[m]
                if m == k or b in agents or not box_distance(box, other) < eps:
                    continue
                for d in directions_of(relation3(box, other, tol)):
                    names.add(f"{a}_{d}_{b}")
                    taken.add(d)
            names |= {f"{a}_{d}_empty" for d in ("left", "right", "front", "back", "below", "top")
                      if d not in taken}
        out.append(names)
    return out


box_strategy = st.tuples(*(st.integers(0, 8) for _ in range(6))).map(
    lambda v: (min(v[0], v[1]) / 10, max(v[0], v[1]) / 10 + 0.05, min(v[2], v[3]) / 10,
               max(v[2], v[3]) / 10 + 0.05, min(v[4], v[5]) / 10, max(v[4], v[5]) / 10 + 0.05))


@settings(max_examples=60, deadline=None)
@given(st.lists(st.lists(st.one_of(st.none(), box_strategy), min_size=5, max_size=5),
                min_size=1, max_size=6),
       st.sampled_from([0.0, 0.05]), st.sampled_from([0.06, 0.2]))
def test_signals_match_the_per_frame_reference(frames, tol, eps):
    objects = [("cup_1", "cup"), ("cup_2", "cup"), ("plate_1", "plate"), ("fork_1", "fork"),
               ("hand_1", "hand")]
    rows = [(t + 1, o, typ, *box) for t, boxes in enumerate(frames)
            for (o, typ), box in zip(objects, boxes, strict=True) if box is not None]
    if not rows or rows[0][0] != 1 or len({r[0] for r in rows}) != len(frames):
        return  # frame tables have no gaps
    table = from_rows(rows)
    signals = spatial_terms(table, ONTOLOGY, eps=eps, tol=tol, general=False, **plain(eps))
    ref = reference_terms(table, eps, tol)
    for t in range(table.n_frames):
        got = signals.at(table.first_frame + t, ("pair", "empty", "hand"))
        assert got == ref[t]


def test_paper_terms_have_readable_names_and_round_trip():
    names = mined_names()
    assert names["s1"] == "cup_back_plate" and names["s4"] == "fork_left_empty"
    assert names["a1p"] == "hand_cup"
    for term in TERMS.values():
        assert shape_formula(describe(term)) == term
        assert term_name(term) == term_name(term)
    assert term_name(Child(Quant.EXISTS, Empty())).startswith("term_")


def test_both_orders_of_a_relation_appear():
    table = read_frame_table(DATA / "approach_a.csv")
    first = spatial_terms(table, ONTOLOGY).at(1)
    assert {"fork_left_cup", "cup_right_fork", "cup_back_plate", "plate_front_cup",
            "spoon_left_fork", "some_tool", "fork_left_any_tool",
            "any_tool_left_any_tool"} <= first
    assert "fork_left_empty" not in first and "cup_left_empty" in first


def test_generalised_hand_terms():
    table = read_frame_table(DATA / "approach_b.csv")
    signals = spatial_terms(table, ONTOLOGY)
    frame = 30  # the hand holds the cup
    assert {"hand_cup", "hand_any_tool", "any_body_part_any_tool", "some_body_part"} <= \
        signals.at(frame)


def test_terms_agree_with_the_monitor():
    """Pair and hand terms against the monitor (gstl.monitor) on the hand-made demos; the
    'empty' terms on the same tables without the hand (the monitor counts the hand as a
    neighbour, mining does not)."""
    for name in ("approach_a.csv", "approach_b.csv"):
        table = read_frame_table(DATA / name)
        for drop_hand in (False, True):
            if drop_hand:
                rows = [r for r in table.rows() if r[2] != "hand"]
                table = from_rows(rows)
            signals = spatial_terms(table, ONTOLOGY, **plain(DEFAULT_EPS))
            monitor = Monitor(build_signal(table, ONTOLOGY))  # the same default ε and δ
            kinds = ("empty",) if drop_hand else ("pair", "hand", "parthood", "general")
            for j, term in enumerate(signals.terms):
                if term.kind not in kinds or (not drop_hand and "empty" in term.name):
                    continue
                truth = np.asarray(monitor.holds(term.formula), dtype=bool)
                assert np.array_equal(truth, signals.signals[:, j]), term.name
