"""The online monitor against the offline monitor and the brute-force reference, on prefixes."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gstl
from gstl.errors import GstlError
from gstl.frames import read_frame_table
from gstl.logic.ast import Always, Until, UntilLink
from gstl.monitor import Monitor
from gstl.monitor_online import OnlineMonitor, Verdict
from gstl.resources import data_dir
from gstl.space.allen import Allen
from gstl.space.graph import build_signal
from tests.reference_monitor import ReferenceMonitor
from tests.strategies import formulas, numeric_intervals, spatial_terms
from tests.test_monitor import ONTOLOGY, tables

SETTINGS = settings(max_examples=100, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@st.composite
def anchored_chains(draw):
    """Until chains whose operands are often ``□_[a,b] τ`` over small spatial terms."""
    n = draw(st.integers(2, 3))
    ops = []
    for _ in range(n):
        term = draw(spatial_terms(2, node_sets=False))
        ops.append(Always(draw(numeric_intervals(4)), term) if draw(st.booleans()) else term)
    links = [UntilLink(draw(st.sampled_from(list(Allen))), draw(numeric_intervals(4)))
             for _ in range(n - 1)]
    return Until(tuple(ops), tuple(links))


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
    for t in range(min(table.n_frames, 260)):
        frame = {obj: (typ, table.boxes[t, k].tolist())
                 for k, (obj, typ) in enumerate(zip(table.objects, table.types, strict=True))
                 if table.present[t, k]}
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
