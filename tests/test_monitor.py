"""The vectorised monitor against the literal reference, and the readings it documents."""

from __future__ import annotations

from unittest.mock import patch

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gstl
import gstl.monitor as monitor_module
from gstl.errors import GstlError
from gstl.frames import from_rows, read_frame_table
from gstl.logic.ast import (
    Always,
    Atom,
    Formula,
    Interval,
    Until,
    UntilLink,
    interval,
)
from gstl.monitor import Monitor, intervals, window_all, window_any
from gstl.resources import data_dir
from gstl.space.allen import Allen
from gstl.space.graph import build_signal
from tests.helpers.reference_monitor import ReferenceMonitor
from tests.helpers.strategies import formulas, numeric_intervals, spatial_terms
from tests.helpers.tables import ONTOLOGY, tables


def _pair(table, eps, tol, props=None):
    signal = build_signal(table, ONTOLOGY, eps, tol)
    return Monitor(signal, props), ReferenceMonitor(table, ONTOLOGY, eps, tol, props), signal


SETTINGS = settings(max_examples=120, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@SETTINGS
@given(tables(), spatial_terms(max_leaves=6))
def test_spatial_terms_agree_with_reference_at_every_node(data, term):
    table, eps, tol = data
    fast, ref, signal = _pair(table, eps, tol)
    got = fast.spatial(term)
    for t in range(signal.n_frames):
        for n, node in enumerate(signal.nodes):
            assert got[t, n] == ref.eval(term, node, t), (t, node)


@SETTINGS
@given(tables(max_frames=10), formulas(max_leaves=4, parametric=False, max_time=5,
                                       term_leaves=3))
def test_formulas_agree_with_reference_at_every_time(data, formula):
    table, eps, tol = data
    fast, ref, signal = _pair(table, eps, tol)
    got = fast.holds(formula)
    assert [bool(v) for v in got] == [ref.holds(formula, t) for t in range(signal.n_frames)]


@st.composite
def anchored_chains(draw):
    """Until chains whose operands are often ``□_[a,b] p`` over random propositions."""
    n = draw(st.integers(2, 3))
    ops = []
    for _ in range(n):
        prop = Atom(draw(st.sampled_from(["p", "q", "r"])))
        if draw(st.booleans()):
            ops.append(Always(draw(numeric_intervals(8)), prop))
        else:
            ops.append(prop)
    links = [UntilLink(draw(st.sampled_from(list(Allen))),
                       draw(st.one_of(st.none(), numeric_intervals(8)))) for _ in range(n - 1)]
    return Until(tuple(ops), tuple(links))


@SETTINGS
@given(st.integers(4, 14).flatmap(
    lambda n: st.tuples(*[st.lists(st.booleans(), min_size=n, max_size=n)] * 3)),
    anchored_chains())
def test_until_chains_with_anchored_operands_agree_with_reference(props, formula):
    n = len(props[0])
    table = from_rows([(t, "cup_1", "cup", 0, 1, 0, 1, 0, 1) for t in range(n)])
    named = dict(zip("pqr", (np.array(p) for p in props), strict=True))
    fast, ref, _ = _pair(table, 0.05, 0.0, named)
    assert [bool(v) for v in fast.holds(formula)] == [ref.holds(formula, t) for t in range(n)]


# --------------------------------------------------------------------------- readings


def _props(n: int, **runs: tuple[int, int]) -> tuple[Monitor, dict]:
    table = from_rows([(t, "cup_1", "cup", 0, 1, 0, 1, 0, 1) for t in range(n)])
    arrays = {}
    for name, (lo, hi) in runs.items():
        a = np.zeros(n, dtype=bool)
        a[lo:hi + 1] = True
        arrays[name] = a
    return Monitor(build_signal(table, ONTOLOGY), arrays), arrays


def test_mined_action_holds_on_its_demonstration():
    m, _ = _props(700, s1=(1, 117), a1p=(75, 183), s1star=(126, 669))
    action = gstl.parse(
        "[]_[1,117] s1 U^o_[75,117] []_[75,183] a1p U^o_[126,183] []_[126,669] s1star")
    truth = m.holds(action)
    assert truth[0]
    assert intervals(truth) == [(0, 0)]
    shifted = gstl.parse(
        "[]_[1,117] s1 U^o_[75,118] []_[75,183] a1p U^o_[126,183] []_[126,669] s1star")
    assert not m.holds(shifted)[0]


@pytest.mark.parametrize(("text", "expected"), [
    ("p U^o_[75,117] q", True),      # [1,117] o [75,183]
    ("q U^oi_[75,117] p", True),     # inverse swaps the operands
    ("p U^b_[117,119] r", True),     # [1,117] b [119,200]: W spans 117..119, 118 is the gap
    ("p U^b_[118,118] r", False),    # W must run from φ's last point to ψ's first
    ("p U^b_[117,118] y", True),     # [1,117] b [118,200]: the brief's gap of one time step
    ("p U^b y", True),
    ("p U^m y", False),              # ... and no shared frame, so they do not meet
    ("p U^m_[117,117] q", False),
    ("w U^m_[75,75] q", True),       # [1,75] m [75,183]: one shared point
    ("w U^m q", True),
    ("w U^m_[70,80] q", True),       # some meeting point inside the window
    ("w U^b_[75,77] x", True),
    ("w U^b_[75,184] z", True),
    ("w U^b_[76,184] z", False),
    ("w U^b_[75,183] z", False),
])
def test_allen_until_relations_on_intervals(text, expected):
    m, _ = _props(300, p=(1, 117), q=(75, 183), r=(119, 200), w=(1, 75), x=(77, 183),
                  y=(118, 200), z=(184, 200))
    assert bool(m.holds(gstl.parse(text))[0]) is expected


def test_every_until_relation_on_its_model_pair():
    # φ = [10,20]; ψ per relation; W = the stretch the definition names
    cases = {
        "b": ((10, 20), (25, 30), (20, 25)),
        "o": ((10, 20), (15, 30), (15, 20)),
        "d": ((12, 18), (10, 20), (12, 18)),
        "e": ((10, 20), (10, 20), (10, 20)),
        "s": ((10, 15), (10, 20), (10, 15)),
        "f": ((15, 20), (10, 20), (15, 20)),
        "m": ((10, 20), (20, 30), (20, 20)),
    }
    for rel, (phi, psi, (lo, hi)) in cases.items():
        m, _ = _props(40, phi=phi, psi=psi)
        assert m.holds(gstl.parse(f"phi U^{rel}_[{lo},{hi}] psi"))[0], rel
        assert m.holds(gstl.parse(f"phi U^{rel} psi"))[0], rel
        if rel != "e":
            assert m.holds(gstl.parse(f"psi U^{rel}i_[{lo},{hi}] phi"))[0], rel
        # one shared frame is both a meeting point and a one-frame overlap
        others = [r for r in cases if r != rel and (rel, r) != ("m", "o")]
        for other in others:
            assert not m.holds(gstl.parse(f"phi U^{other}_[{lo},{hi}] psi"))[0], (rel, other)


def test_strong_semantics_at_the_end_of_the_signal():
    x = np.ones(10, dtype=bool)
    assert list(window_all(x, 0, 3)) == [True] * 7 + [False] * 3
    assert list(window_any(x, 0, 3)) == [True] * 10
    assert list(window_any(x, 12, 13)) == [False] * 10


def test_spatial_terms_on_the_example_table():
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    m = Monitor(build_signal(table, ONTOLOGY))
    behind = m.holds(gstl.parse("C_E^2 (cup & N_E^back plate)"))
    on = m.holds(gstl.parse("C_E^2 (cup & N_E^top plate)"))
    assert behind[0] and on[-1] and not (behind & on).any()
    assert intervals(behind)[0][0] == 0
    hand = m.holds(gstl.parse("C_E^2 (hand & N_E^<*,*,*> cup)"))
    assert hand.any() and not hand[0]
    # atoms hold at categories too; the fork is left of the plate, so its right is not free
    assert m.holds(gstl.parse("C_E tool"))[0]
    assert m.holds(gstl.parse("C_E^2 (P_E tool)")).all()
    assert not m.holds(gstl.parse("C_E^2 (fork & N_E^left empty)")).any()
    assert m.holds(gstl.parse("C_E^2 (fork & N_E^right empty)")).all()
    assert not m.holds(gstl.parse("C_E^2 (N_E^left empty & !N_A^left empty)")).any()


def test_node_sets_read_literally():
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    m = Monitor(build_signal(table, ONTOLOGY))
    assert m.holds(gstl.parse("C_{tool} C_{cup_1} cup")).all()
    assert not m.holds(gstl.parse("C_{tool} C_{cup_1} plate")).any()
    assert m.holds(gstl.parse("C_{nobody} cup")).all()  # nothing related: vacuous


def test_atoms_at_nodes_and_absent_objects():
    rows = [(0, "cup_1", "cup", 0, 1, 0, 1, 0, 1), (0, "hand_1", "hand", 2, 3, 0, 1, 0, 1),
            (1, "hand_1", "hand", 2, 3, 0, 1, 0, 1)]
    signal = build_signal(from_rows(rows), ONTOLOGY)
    m = Monitor(signal)
    cup = signal.index("cup_1")
    assert m.spatial(Atom("cup"))[:, cup].tolist() == [True, False]
    assert m.spatial(gstl.parse("!cup"))[:, cup].tolist() == [False, False]  # not there
    assert m.spatial(Atom("tool"))[:, signal.index("tool")].all()
    assert not m.spatial(gstl.parse("empty")).any()


def test_errors():
    m, _ = _props(5, p=(0, 2))
    with pytest.raises(GstlError, match="instantiate parameters first: t1"):
        m.holds(gstl.parse("[]_[t1,4] p"))
    with pytest.raises(GstlError, match="unknown atomic predicate 'mug'"):
        m.holds(gstl.parse("C_E mug"))
    with pytest.raises(GstlError, match="not a spatial term"):
        m.spatial(gstl.parse("[]_[0,1] p"))
    with pytest.raises(GstlError, match="temporal operators cannot appear"):
        m.holds(gstl.parse("C_E ([]_[0,1] cup)"))
    with pytest.raises(GstlError, match="whole frames"):
        m.holds(Always(Interval(interval(0, 1).lo, gstl.logic.Bound.of(1.5)), Atom("p")))


def test_named_terms():
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    s1: Formula = gstl.parse("C_E^2 (cup & N_E^back plate)")
    m = Monitor(build_signal(table, ONTOLOGY), {"s1": s1})
    assert (m.holds(Atom("s1")) == m.holds(s1)).all()


def test_intervals_of_runs():
    assert intervals(np.array([1, 1, 0, 1, 0, 0, 1], dtype=bool)) == [(0, 1), (3, 3), (6, 6)]
    assert intervals(np.zeros(4, dtype=bool)) == []


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(tables(max_frames=10), formulas(max_leaves=3, parametric=False, max_time=4,
                                       term_leaves=4))
def test_chunked_evaluation_agrees_with_reference(data, formula):
    """Long signals evaluate spatial terms in chunks of frames; force tiny chunks here."""
    table, eps, tol = data
    fast, ref, signal = _pair(table, eps, tol)
    with patch.object(monitor_module, "CHUNK", 2):
        got = fast.holds(formula)
    assert [bool(v) for v in got] == [ref.holds(formula, t) for t in range(signal.n_frames)]


def test_chunked_evaluation_with_named_terms():
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    signal = build_signal(table, ONTOLOGY)
    s1 = gstl.parse("C_E^2 (cup & N_E^back plate)")
    moving = np.arange(signal.n_frames) % 3 == 0
    terms = {"s1": s1, "late": gstl.parse("<>_[0,5] C_E^2 (cup & N_E^top plate)"),
             "moving": moving}
    formula = gstl.parse("C_E^2 (s1 | late) & moving")
    whole = Monitor(signal, terms).holds(formula)
    with patch.object(monitor_module, "CHUNK", 7):
        chunked = Monitor(signal, terms).holds(formula)
    assert (whole == chunked).all() and whole.any()
