"""The online monitor against the offline monitor and the brute-force reference, on prefixes."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gstl
from gstl.errors import GstlError
from gstl.frames import FrameTable, from_rows, read_frame_table
from gstl.logic.ast import Always, And, Atom, Bound, Eventually, Interval, Not, Or, Until, UntilLink
from gstl.monitor import Monitor
from gstl.monitor_online import OnlineMonitor, Verdict, _FrameTerms
from gstl.resources import data_dir
from gstl.space.allen import Allen, relation
from gstl.space.graph import build_signal
from tests.helpers.reference_monitor import ReferenceMonitor
from tests.helpers.strategies import formulas, numeric_intervals, spatial_terms
from tests.helpers.tables import ONTOLOGY, tables

SETTINGS = settings(max_examples=100, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


#: Three propositions made of boxes: "some cup / plate / fork is seen".
PROPS = [gstl.parse(f"C_E^2 {name}") for name in ("cup", "plate", "fork")]


@st.composite
def presence_tables(draw):
    """Cup, plate and fork each seen during one or two runs of frames: Boolean signals for PROPS
    with the interval structure the Allen-until relates, so untils hold often enough."""
    n = draw(st.integers(3, 14))
    rows = [(t, "hand_0", "hand", 5, 6, 5, 6, 5, 6) for t in range(n)]
    for obj, typ in (("cup_1", "cup"), ("plate_2", "plate"), ("fork_1", "fork")):
        seen: set[int] = set()
        for _ in range(draw(st.integers(1, 2))):
            a = draw(st.integers(0, n - 1))
            seen |= set(range(a, draw(st.integers(a, n - 1)) + 1))
        rows += [(t, obj, typ, 0, 1, 0, 1, 0, 1) for t in sorted(seen)]
    return from_rows(sorted(rows, key=lambda r: r[0]))


@st.composite
def anchored_chains(draw, terms=None):
    """Until chains whose operands are often ``□_[a,b] τ`` (τ from ``terms``, or small random
    spatial terms)."""
    n = draw(st.integers(2, 3)) if terms is None else draw(st.sampled_from([2, 2, 3]))
    ops = []
    for _ in range(n):
        term = draw(st.sampled_from(terms) if terms else spatial_terms(2, node_sets=False))
        ops.append(Always(draw(numeric_intervals(4)), term) if draw(st.booleans()) else term)
    links = [UntilLink(draw(st.sampled_from(list(Allen))), draw(numeric_intervals(4)))
             for _ in range(n - 1)]
    return Until(tuple(ops), tuple(links))


def _over_props(f):
    """Replace the bare atoms cup/plate/fork of a random formula by PROPS (seen or not)."""
    def go(node):
        if isinstance(node, Atom):
            return PROPS[("cup", "plate", "fork").index(node.name)]
        if isinstance(node, Not):
            return Not(go(node.arg))
        if isinstance(node, And | Or):
            return type(node)(go(node.left), go(node.right))
        if isinstance(node, Always | Eventually):
            return type(node)(node.interval, go(node.arg))
        if isinstance(node, Until):
            return Until(tuple(go(op) for op in node.operands), node.links)
        return node
    return go(f)


def _check_prefixes(table, eps, tol, named, block):
    """Feed the table ``block`` frames at a time; after each update every verdict so far must
    equal the offline monitor on that prefix and the reference, and each time is decided once,
    in order, exactly when its horizon is in."""
    online = OnlineMonitor(ONTOLOGY, named, eps=eps, tol=tol)
    full_ref = ReferenceMonitor(table, ONTOLOGY, eps, tol)
    seen: dict[str, list[bool]] = {name: [] for name in named}
    fed = 0
    for start in range(0, table.n_frames, block):
        part = table.slice(start, start + block)
        verdicts = online.update(part)
        fed += part.n_frames
        prefix = table.slice(0, fed)
        offline = Monitor(build_signal(prefix, ONTOLOGY, eps, tol))
        for v in verdicts:
            assert v.t == len(seen[v.name])
            seen[v.name].append(v.value)
        for name, formula in named.items():
            horizon = online.horizons[name]
            assert len(seen[name]) == max(0, fed - horizon)
            truth = offline.holds(formula)
            for t, value in enumerate(seen[name]):
                assert value == bool(truth[t]), (name, t, fed)
                assert value == full_ref.holds(formula, t), (name, t)


@SETTINGS
@given(tables(max_frames=10), formulas(max_leaves=4, parametric=False, max_time=4,
                                       term_leaves=3, optional_windows=False),
       st.integers(1, 4))
def test_online_verdicts_equal_offline_on_every_prefix(data, formula, block):
    table, eps, tol = data
    _check_prefixes(table, eps, tol, {"phi": formula}, block)


@SETTINGS
@given(tables(max_frames=12), anchored_chains(), anchored_chains())
def test_anchored_until_chains_online(data, first, second):
    table, eps, tol = data
    _check_prefixes(table, eps, tol, {"first": first, "second": second}, 1)


@st.composite
def modelled_chains(draw):
    """A mined-style chain over PROPS and a table that nearly models it: operand k is seen on
    t0 + I_k (then a few frames flipped), each link relates I_k to I_k+1 with the window the
    relation names (their shared part; for b/bi the gap's end points), and an operand is
    anchored (□_{I_k}) or plain at random."""
    n_ops = draw(st.integers(2, 3))
    spans = []
    for _ in range(n_ops):
        a = draw(st.integers(0, 6))
        spans.append((a, draw(st.integers(a, a + 5))))
    links, ops = [], []
    for k, (a, b) in enumerate(spans):
        ops.append(Always(Interval(Bound.of(a), Bound.of(b)), PROPS[k]) if draw(st.booleans())
                   else PROPS[k])
        if k + 1 < n_ops:
            c, d = spans[k + 1]
            rel = relation((a, b), (c, d))
            if rel is Allen.BEFORE:
                lo, hi = b, c
            elif rel is Allen.AFTER:
                lo, hi = d, a
            else:
                lo, hi = max(a, c), min(b, d)
            links.append(UntilLink(rel, Interval(Bound.of(lo), Bound.of(hi))))
    t0 = draw(st.integers(0, 3))
    n = t0 + max(b for _, b in spans) + draw(st.integers(1, 3))
    rows = [(t, "hand_0", "hand", 5, 6, 5, 6, 5, 6) for t in range(n)]
    objects = (("cup_1", "cup"), ("plate_2", "plate"), ("fork_1", "fork"))
    for k, (a, b) in enumerate(spans):
        seen = set(range(t0 + a, t0 + b + 1))
        seen ^= set(draw(st.lists(st.integers(0, n - 1), max_size=2)))
        rows += [(t, *objects[k], 0, 1, 0, 1, 0, 1) for t in sorted(seen)]
    table = from_rows(sorted(rows, key=lambda r: r[0]))
    return table, Until(tuple(ops), tuple(links))


@SETTINGS
@given(modelled_chains(), st.integers(1, 3))
def test_modelled_chains_online(data, block):
    table, formula = data
    _check_prefixes(table, 0.05, 0.0, {"chain": formula}, block)


@SETTINGS
@given(presence_tables(), anchored_chains(PROPS), st.integers(1, 3))
def test_until_chains_over_propositions_online(table, formula, block):
    _check_prefixes(table, 0.05, 0.0, {"chain": formula}, block)


@SETTINGS
@given(presence_tables(), formulas(max_leaves=4, parametric=False, max_time=4,
                                   optional_windows=False, term_leaves=1,
                                   atoms=("cup", "plate", "fork")).map(_over_props))
def test_nested_formulas_over_propositions_online(table, formula):
    _check_prefixes(table, 0.05, 0.0, {"phi": formula}, 1)


def test_demo_action_formula_frame_by_frame_and_in_blocks():
    """The paper's mined-style action on a bundled demo: one frame at a time (as a mapping of
    object → (type, box)) and in blocks give the same verdicts as the offline monitor."""
    table = read_frame_table(data_dir() / "table_setting" / "demo1_truth.csv")
    formula = gstl.parse(
        "[]_[0,40] C_E^2 (cup & N_E^back plate) U^o_[30,40] "
        "[]_[30,80] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[70,80] "
        "[]_[70,200] C_E^2 (cup & N_E^top plate)")
    eventually = gstl.parse("<>_[0,30] C_E^2 (fork & N_E^left plate)")
    named = {"act": formula, "ev": eventually}
    offline = Monitor(build_signal(table, ONTOLOGY))
    want = {name: [bool(v) for v in offline.holds(f)] for name, f in named.items()}
    by_block = OnlineMonitor(ONTOLOGY, named)
    got = list(by_block.feed(table, block=97))
    by_frame = OnlineMonitor(ONTOLOGY, named)
    single = []
    present = table.present
    for t in range(min(table.n_frames, 260)):
        frame = {obj: (typ, table.boxes[t, k].tolist())
                 for k, (obj, typ) in enumerate(zip(table.objects, table.types, strict=True))
                 if present[t, k]}
        single += by_frame.update(frame)
    for verdicts in (got, single):
        for v in verdicts:
            assert v.value == want[v.name][v.t]
    assert {v for v in got if v.t + by_block.horizons[v.name] < 260} == set(single)
    assert any(v.value for v in got if v.name == "act") == any(want["act"])
    assert max(v.t for v in got if v.name == "act") == table.n_frames - 1 - by_block.horizons["act"]


def test_memory_is_a_window_not_the_history():
    formula = gstl.parse("[]_[0,20] C_E^2 cup | <>_[5,9] C_E^2 plate")
    online = OnlineMonitor(ONTOLOGY, {"f": formula})
    caps = [n.stream.cap for n in online._nodes]
    table = read_frame_table(data_dir() / "table_setting" / "demo1_truth.csv")
    list(online.feed(table, block=50))
    assert [n.stream.cap for n in online._nodes] == caps
    assert max(caps) <= 30 and all(len(n.stream.values) == n.stream.cap for n in online._nodes)


def test_refusals():
    with pytest.raises(GstlError, match="without an interval"):
        OnlineMonitor(ONTOLOGY, {"f": gstl.parse("C_E^2 cup U^o C_E^2 plate")})
    with pytest.raises(GstlError, match="instantiate parameters"):
        OnlineMonitor(ONTOLOGY, {"f": gstl.parse("[]_[0,t1] C_E^2 cup")})
    with pytest.raises(GstlError, match="defined through itself"):
        OnlineMonitor(ONTOLOGY, {"f": gstl.parse("[]_[0,3] s1")},
                      terms={"s1": gstl.parse("[]_[0,1] s1")})


def test_named_terms_expand():
    terms = {"s1": gstl.parse("C_E^2 (cup & N_E^back plate)")}
    online = OnlineMonitor(ONTOLOGY, {"f": gstl.parse("<>_[0,3] s1")}, terms=terms)
    table = read_frame_table(data_dir() / "examples" / "table.csv")
    got = list(online.feed(table, block=2))
    want = Monitor(build_signal(table, ONTOLOGY), terms).holds(gstl.parse("<>_[0,3] s1"))
    assert got == [Verdict("f", t, bool(want[t])) for t in range(table.n_frames - 3)]


def _at_every_node(evaluator: _FrameTerms, term) -> dict[str, bool]:
    """The term at every node of the evaluator's current frame (its one-frame graph)."""
    out = {}
    for v, name in enumerate(evaluator.layout.names):
        evaluator._reading, evaluator._memo = set(), {}
        out[name] = evaluator.holds(term, v)
    return out


@SETTINGS
@given(tables(), spatial_terms(max_leaves=6))
def test_one_frame_terms_equal_the_offline_monitor_at_every_node(data, term):
    """The per-frame path (incremental, one evaluator over all frames), node by node, against
    gstl.monitor."""
    table, eps, tol = data
    signal = build_signal(table, ONTOLOGY, eps, tol)
    want = Monitor(signal).spatial(term)
    online = OnlineMonitor(ONTOLOGY, {}, eps=eps, tol=tol)
    evaluator = _FrameTerms(ONTOLOGY, eps, tol, {}, [term])
    for t in range(table.n_frames):
        evaluator.update(*online._frame(table.slice(t, t + 1)))
        got = _at_every_node(evaluator, term)
        for n, node in enumerate(signal.nodes):
            if signal.present[t, n]:
                assert got[node] == want[t, n], (t, node)


@st.composite
def resting_tables(draw):
    """Objects that mostly rest: each frame repeats the last one, or moves one object a little
    (by less than, about, or more than ε and δ), or hides or shows one: the incremental path's
    reuse of unchanged bits must not hide a change."""
    table, eps, tol = draw(tables(max_frames=3))
    boxes = [table.boxes[0].copy()]
    for _ in range(draw(st.integers(2, 14))):
        frame = boxes[-1].copy()
        k = draw(st.integers(0, frame.shape[0] - 1))
        what = draw(st.sampled_from(["rest", "rest", "move", "move", "toggle"]))
        if what == "move":
            step = draw(st.sampled_from([0.01, 0.1, 0.25, 0.3, 0.5, 0.75, 1.5]))
            axis = draw(st.integers(0, 2))
            sign = draw(st.sampled_from([-1.0, 1.0]))
            if not np.isnan(frame[k, 0]):
                frame[k, 2 * axis:2 * axis + 2] += sign * step
        elif what == "toggle":
            frame[k] = np.nan if not np.isnan(frame[k, 0]) else table.boxes[-1, k]
            if np.isnan(frame[:, 0]).all():
                frame[k] = table.boxes[0, k] if not np.isnan(table.boxes[0, k, 0]) else 0.5
        boxes.append(frame)
    return FrameTable(0, table.objects, table.types, np.array(boxes)), eps, tol


@SETTINGS
@given(resting_tables(), st.lists(spatial_terms(max_leaves=5), min_size=1, max_size=3))
def test_incremental_terms_equal_the_offline_monitor(data, terms):
    table, eps, tol = data
    named = {f"t{i}": term for i, term in enumerate(terms)}
    online = OnlineMonitor(ONTOLOGY, named, eps=eps, tol=tol)
    want = Monitor(build_signal(table, ONTOLOGY, eps, tol))
    got = list(online.feed(table, block=1))
    assert got == [Verdict(name, t, bool(want.holds(term)[t]))
                   for t in range(table.n_frames) for name, term in named.items()]


def test_one_frame_node_set_empties_and_layers():
    """``N_A^dir empty`` looks only at neighbours in A; cup left of plate within eps."""
    frame = {"cup_1": ("cup", (0, 1, 0, 1, 0, 1)), "plate_2": ("plate", (1.02, 2, 0, 1, 0, 1))}
    table = from_rows([(0, obj, typ, *box) for obj, (typ, box) in frame.items()])
    signal = build_signal(table, ONTOLOGY, 0.05, 0.01)
    for text, want in (("N_{plate_2}^left empty", False), ("N_{fork_1}^left empty", True),
                       ("N_E^left plate", True), ("N_A^right plate", True),
                       ("N_E^right plate", False)):
        term = gstl.parse(text)
        online = OnlineMonitor(ONTOLOGY, {}, eps=0.05, tol=0.01)
        evaluator = _FrameTerms(ONTOLOGY, 0.05, 0.01, {}, [term])
        evaluator.update(*online._frame(frame))
        assert _at_every_node(evaluator, term)["cup_1"] is want, text
        assert Monitor(signal).spatial(term)[0, signal.index("cup_1")] == want, text
