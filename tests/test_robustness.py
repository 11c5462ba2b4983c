"""Robustness: its sign agrees with the monitor's verdict, and |ρ| is a true bound on moves."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import gstl
from gstl.cli import main
from gstl.frames import FrameTable, from_rows, read_frame_table
from gstl.logic.ast import (
    And,
    Atom,
    Empty,
    Neighbor,
    Neighbourhood,
    Not,
    Or,
    Quant,
    child2,
)
from gstl.monitor import Monitor
from gstl.resources import data_dir
from gstl.robustness import FrameMargins, Robustness, axis_margin, comparison_slack
from gstl.space.allen import relation
from gstl.space.directions import DIRECTIONS
from gstl.space.graph import build_signal
from tests.helpers.strategies import formulas, spatial_terms
from tests.helpers.tables import OBJECTS, ONTOLOGY, tables

SETTINGS = settings(max_examples=100, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


def _agree(rho: np.ndarray, truth: np.ndarray) -> None:
    assert not ((rho > 0) & ~truth).any(), "positive robustness where the term fails"
    assert not ((rho < 0) & truth).any(), "negative robustness where the term holds"


@SETTINGS
@given(tables(max_frames=5), spatial_terms(max_leaves=5))
def test_spatial_sign_agrees_with_the_verdict_at_every_node(data, term):
    table, eps, tol = data
    signal = build_signal(table, ONTOLOGY, eps, tol)
    _agree(Robustness(signal).spatial(term), Monitor(signal).spatial(term))


@SETTINGS
@given(tables(max_frames=8), formulas(max_leaves=4, parametric=False, max_time=4,
                                      term_leaves=3))
def test_formula_sign_agrees_with_the_verdict(data, formula):
    table, eps, tol = data
    signal = build_signal(table, ONTOLOGY, eps, tol)
    _agree(Robustness(signal).robustness(formula), Monitor(signal).holds(formula))


def _moved(table: FrameTable, shifts: np.ndarray) -> FrameTable:
    boxes = table.boxes.copy()
    boxes[..., 0::2] += shifts
    boxes[..., 1::2] += shifts
    return FrameTable(table.first_frame, table.objects, table.types, boxes)


@st.composite
def scenes(draw):
    """One to three frames of 2–5 boxes at real-valued positions (no ties, so margins are
    rarely 0), eps and tol of the scale of the gaps."""
    objs = draw(st.lists(st.sampled_from(sorted(OBJECTS)), min_size=2, max_size=5, unique=True))
    n = draw(st.integers(1, 3))
    rows = []
    for t in range(n):
        for obj in objs:
            box = []
            for _ in range(3):
                lo = draw(st.floats(0, 1))
                box += [lo, lo + draw(st.floats(0.05, 0.4))]
            rows.append((t, obj, OBJECTS[obj], *box))
    return from_rows(rows), draw(st.sampled_from([0.1, 0.3])), draw(st.sampled_from([0, 0.03]))


def relation_terms():
    """``C²∃`` of Boolean combinations of "x stands in dir to some/every/no y": terms whose
    margin comes from boxes (random terms are mostly decided by types alone)."""
    kinds = st.sampled_from(sorted(set(OBJECTS.values())))
    neighbour = st.builds(
        lambda scope, d, obj: Neighbor(scope, Neighbourhood(name=d), obj),
        st.sampled_from(list(Quant)), st.sampled_from(sorted(DIRECTIONS)),
        st.one_of(st.builds(Atom, kinds), st.just(Empty())))
    leaf = st.builds(And, st.builds(Atom, kinds), neighbour)
    term = st.recursive(leaf, lambda inner: st.one_of(
        st.builds(Not, inner), st.builds(And, inner, inner), st.builds(Or, inner, inner)),
        max_leaves=3)
    return term.map(child2)


@SETTINGS
@given(scenes(), st.one_of(relation_terms(), spatial_terms(4).map(child2)),
       st.integers(0, 2**32 - 1), st.floats(0.8, 0.99))
def test_moves_shorter_than_the_margin_keep_the_verdict(data, term, seed, fraction):
    """Every box translated by a vector shorter than |ρ| (at that frame) keeps the verdict. The
    moves are the worst kind: all along one axis, each box by nearly |ρ| one way or the other,
    so two boxes approach or part by nearly 2|ρ|; several random ones per frame."""
    table, eps, tol = data
    signal = build_signal(table, ONTOLOGY, eps, tol)
    rho = Robustness(signal).spatial(term)[:, signal.root]
    truth = Monitor(signal).spatial(term)[:, signal.root]
    rng = np.random.default_rng(seed)
    K = len(table.objects)
    for t in range(table.n_frames):
        r = abs(rho[t])
        if r == 0 or math.isinf(r):
            continue
        one = table.slice(t, t + 1)
        for _ in range(16):
            vectors = np.zeros((1, K, 3))
            vectors[0, :, rng.integers(0, 3)] = rng.choice([-1, 1], K)
            moved = _moved(one, vectors * fraction * r)
            after = Monitor(build_signal(moved, ONTOLOGY, eps, tol)).spatial(term)
            assert after[0, signal.root] == truth[t], (t, rho[t])


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(0, 1), st.floats(-3, 3),
       st.floats(0, 1))
@example(1.0, -2.220446049250313e-16, 1.0, -0.0, 1.0)  # a difference one ulp past tol
@example(1.0 + 2 ** -52, 1e-17, 1.0, -1.0, 1.0)  # float p − q rounds above the exact one
def test_comparison_slack_is_the_distance_to_the_outcome_change(p, q, tol, move, frac):
    """Moving p − q by less than the slack keeps ``relation``'s comparison outcome."""
    slack = comparison_slack(p, q, tol)
    # the slack is computed in floats: it is exact up to a few units in the last place of p, q
    rounding = 4 * math.ulp(abs(p) + abs(q) + tol)
    step = math.copysign(frac * max(0.0, slack * 0.999 - rounding), move)

    def outcome(d: Fraction) -> int:  # exact: the claim is about the numbers, not float sums
        return 0 if abs(d) <= Fraction(tol) else (1 if d > 0 else -1)

    d = Fraction(p) - Fraction(q)
    assert outcome(d + Fraction(step)) == outcome(d)


def test_axis_margins_of_left_of():
    """cup [0, 0.1] left of plate [0.12, 0.3] (tol 0.01): x in {b, m}. Shifting the cup right
    by 1 cm makes it meet the plate (still left of it); only past 3 cm, its end 1 cm into the
    plate, does it overlap: half of 0.03 per box. Moving apart never breaks it."""
    lower = DIRECTIONS["left"][0]
    assert relation((0, 0.1), (0.12, 0.3), 0.01) in lower
    assert math.isclose(axis_margin((0, 0.1), (0.12, 0.3), lower, 0.01), 0.015)
    assert relation((0.03 + 1e-9, 0.13 + 1e-9), (0.12, 0.3), 0.01) not in lower
    assert axis_margin((0.2, 0.3), (0.12, 0.3), lower, 0.01) < 0
    # "shared" (the y and z of left): ends 6 mm apart (within tol) may drift past tol into
    # "overlapped by" without leaving it; it is left when the start comes within tol of the
    # other's end (met by): 9.4 cm − 1 cm of shift, halved
    shared = DIRECTIONS["left"][1]
    assert math.isclose(axis_margin((0.1, 0.2), (0.0, 0.194), shared, 0.01), (0.094 - 0.01) / 2)


@given(st.floats(-1, 1), st.floats(0.01, 1), st.floats(-1, 1), st.floats(0.01, 1),
       st.sampled_from([0.0, 0.01, 0.1]), st.sampled_from(sorted(DIRECTIONS)),
       st.integers(0, 2), st.floats(-0.999, 0.999))
def test_axis_margin_is_the_shift_that_changes_membership(lo_a, len_a, lo_b, len_b, tol,
                                                          name, axis, fraction):
    """Shifting a against b by less than twice |margin| keeps membership; the reference is the
    relation itself on the shifted interval (no comparison outcomes)."""
    a, b = (lo_a, lo_a + len_a), (lo_b, lo_b + len_b)
    allowed = DIRECTIONS[name][axis]
    margin = axis_margin(a, b, allowed, tol)
    holds = relation(a, b, tol) in allowed
    assert (margin > 0) <= holds and (margin < 0) <= (not holds)
    if math.isinf(margin) or margin == 0:
        return
    delta = fraction * 2 * abs(margin)
    assert (relation((a[0] + delta, a[1] + delta), b, tol) in allowed) == holds


def test_margin_on_the_example_table_and_the_cli_flag(capsys):
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    term = gstl.parse("C_E^2 (cup & N_E^back plate)")
    signal = build_signal(table, ONTOLOGY)
    rho = Robustness(signal).robustness(term)
    _agree(rho, Monitor(signal).holds(term))
    code = main(["check", str(term), "--frames",
                          str(data_dir() / "examples" / "table.csv"), "--robustness"])
    out = capsys.readouterr().out
    assert "robustness" in out and code in (0, 1)
    assert f"{rho[0]:+.4f}" in out


@st.composite
def drifting_scenes(draw):
    """A few boxes over frames where each frame moves one box a little (a translation or one
    end, by about a tenth of the scale, or nothing), as objects at rest and drifting do."""
    table, eps, tol = draw(scenes())
    boxes = [table.boxes[0].copy()]
    for _ in range(draw(st.integers(2, 10))):
        frame = boxes[-1].copy()
        k = draw(st.integers(0, frame.shape[0] - 1))
        step = draw(st.sampled_from([0.0, 0.001, 0.01, 0.03, 0.1]))
        axis = draw(st.integers(0, 2))
        ends = draw(st.sampled_from([(0, 1), (0,), (1,)]))
        for end in ends:
            frame[k, 2 * axis + end] += draw(st.sampled_from([-1, 1])) * step
        if frame[k, 2 * axis] > frame[k, 2 * axis + 1]:
            frame[k, 2 * axis:2 * axis + 2] = frame[k, 2 * axis:2 * axis + 2][::-1]
        boxes.append(frame)
    return FrameTable(0, table.objects, table.types, np.array(boxes)), eps, tol


@SETTINGS
@given(drifting_scenes(), st.lists(st.one_of(relation_terms(), spatial_terms(3).map(child2)),
                                   min_size=1, max_size=3),
       st.sampled_from([0.0, 0.005, 0.02, 0.1]))
def test_frame_margins_are_on_the_true_side_of_the_floor(data, terms, floor):
    """FrameMargins reuses a margin only when the current one is on the same side of the
    floor: against Robustness on every frame, from scratch."""
    table, eps, tol = data
    named = {f"t{i}": term for i, term in enumerate(terms)}
    margins = FrameMargins(ONTOLOGY, eps, tol, named)
    for t in range(table.n_frames):
        one = table.slice(t, t + 1)
        got = margins.margins(one, sorted(named), floor)
        exact = Robustness(build_signal(one, ONTOLOGY, eps, tol))
        for name, term in named.items():
            rho = float(exact.robustness(term)[0])
            assert (got[name] < floor) == (rho < floor), (t, name, got[name], rho)
