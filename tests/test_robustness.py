"""Robustness: its sign agrees with the monitor's verdict, and |ρ| is a true bound on moves."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gstl
from gstl.cli import main
from gstl.frames import FrameTable, read_frame_table
from gstl.monitor import Monitor
from gstl.resources import data_dir
from gstl.robustness import Robustness, axis_margin, comparison_slack
from gstl.space.allen import relation
from gstl.space.directions import DIRECTIONS
from gstl.space.graph import build_signal
from tests.strategies import formulas, spatial_terms
from tests.test_monitor import ONTOLOGY, tables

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


@SETTINGS
@given(tables(max_frames=3), spatial_terms(max_leaves=5, named_directions_only=True),
       st.integers(0, 2**32 - 1), st.floats(0.05, 0.95))
def test_moves_shorter_than_the_margin_keep_the_verdict(data, term, seed, fraction):
    """Every box translated by a random vector shorter than |ρ| (at that frame): no flip."""
    table, eps, tol = data
    signal = build_signal(table, ONTOLOGY, eps, tol)
    rho = Robustness(signal).spatial(term)[:, signal.root]
    truth = Monitor(signal).spatial(term)[:, signal.root]
    rng = np.random.default_rng(seed)
    for t in range(table.n_frames):
        r = abs(rho[t])
        if r == 0 or math.isinf(r):
            continue
        one = table.slice(t, t + 1)
        vectors = rng.normal(size=(1, len(table.objects), 3))
        vectors /= np.linalg.norm(vectors, axis=2, keepdims=True)
        vectors *= fraction * r * rng.uniform(0, 1, (1, len(table.objects), 1))
        moved = _moved(one, vectors)
        after = Monitor(build_signal(moved, ONTOLOGY, eps, tol)).spatial(term)[0, signal.root]
        assert after == truth[t], (t, rho[t])


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(0, 1), st.floats(-3, 3),
       st.floats(0, 1))
def test_comparison_slack_is_the_distance_to_the_outcome_change(p, q, tol, move, frac):
    """Moving p − q by less than the slack keeps ``relation``'s comparison outcome."""
    slack = comparison_slack(p, q, tol)
    step = math.copysign(frac * slack * 0.999, move)

    def outcome(d: float) -> int:
        return 0 if abs(d) <= tol else (1 if d > 0 else -1)

    assert outcome(p - q + step) == outcome(p - q)


def test_axis_margins_of_left_of():
    """cup [0, 0.1] left of plate [0.12, 0.3] (tol 0.01): x in {b, m}; the binding comparison
    is the cup's end against the plate's start, 0.02 − 0.01 apart, halved for two boxes."""
    lower = DIRECTIONS["left"][0]
    assert relation((0, 0.1), (0.12, 0.3), 0.01) in lower
    assert math.isclose(axis_margin((0, 0.1), (0.12, 0.3), lower, 0.01), 0.005)
    assert axis_margin((0.2, 0.3), (0.12, 0.3), lower, 0.01) < 0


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
