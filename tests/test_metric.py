"""The metric check: plans replayed on the scene's boxes (gstl/planning/metric.py).

The expected verdicts follow from the geometry of tests/data/metric: moving the fork before the
spoon leaves "spoon left of fork" false, and moving the plate after the spoon was placed beside
it takes the plate away from the spoon. The replayed states are checked against the
brute-force reference monitor, which shares no code with the monitor the check uses.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.logic import parse
from gstl.planning.metric import metric_model, move, replay
from gstl.theory import load
from tests.helpers.reference_monitor import ReferenceMonitor

DATA = Path(__file__).parent / "data" / "metric"


@pytest.fixture(scope="module")
def paper():
    theory, problem = load(DATA / "paper_metric.lp", DATA / "unset_table.lp")
    return theory, problem, metric_model(theory, problem)


@pytest.mark.parametrize("order, failing", [
    (("a3", "a2", "a1"), []),
    (("a1", "a4", "a3"), []),
    (("a2", "a3", "a1"), [(2, "a3", "s3")]),          # the fork left: spoon no longer left of it
    (("a1", "a3", "a4"), [(4, None, "s3star")]),      # the plate left the spoon behind
    (("a3", "a1", "a4"), [(4, None, "s3star")]),
])
def test_paper_orders(paper, order, failing):
    theory, problem, model = paper
    outcome = replay(model, theory, problem, [[a] for a in order])
    assert [(f.step, f.action, f.term) for f in outcome.failures] == failing
    assert outcome.feasible == (not failing)
    for reason in outcome.reasons:
        assert reason.startswith("metric: ") and " at (" in reason


def test_placement_moves_object_and_riders(paper):
    theory, problem, model = paper
    before = dict(model.boxes)
    after = move(model, before, ["a4"])
    def centre(b):
        return np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])
    offset = centre(after["plate_1"]) - centre(before["fork_1"])
    assert np.allclose(offset, model.placements["a4"].offset)
    # the carried cup moved by the plate's displacement; the spoon stayed
    shift = centre(after["plate_1"]) - centre(before["plate_1"])
    assert np.allclose(centre(after["cup_1"]) - centre(before["cup_1"]), shift)
    assert after["spoon_1"] == before["spoon_1"]


def _reference_states(model, theory, trail):
    objects = tuple(sorted(model.boxes))
    array = np.array([[boxes[o] for o in objects] for boxes in trail], dtype=float)
    table = FrameTable(0, objects, tuple(model.types[o] for o in objects), array, "ref")
    ref = ReferenceMonitor(table, model.ontology, model.eps, model.tol)
    return [frozenset(n for n, text in theory.terms.items()
                      if text and ref.holds(parse(text), t)) for t in range(len(trail))]


offsets = st.tuples(*[st.floats(-0.25, 0.25, allow_nan=False).map(lambda v: round(v, 3))] * 3)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(["a1", "a2", "a3", "a4"]), min_size=1, max_size=4),
       st.dictionaries(st.sampled_from(["a1", "a2", "a3", "a4"]), offsets))
def test_replayed_terms_match_reference_monitor(paper, plan, changed):
    from dataclasses import replace

    theory, problem, model = paper
    placements = {a: replace(p, offset=changed.get(a, p.offset))
                  for a, p in model.placements.items()}
    model = replace(model, placements=placements)
    outcome = replay(model, theory, problem, [[a] for a in plan])
    expected = _reference_states(model, theory, outcome.boxes)
    watched = set(problem.goal).union(*(a.pre for a in theory.actions.values()))
    assert [s for s in outcome.states] == [e & watched for e in expected]
    # a failure is exactly a precondition (or goal) missing from the reference's state
    want = [(i + 1, a, t) for i, a in enumerate(plan)
            for t in sorted(theory.actions[a].pre - expected[i])]
    want += [(len(plan) + 1, None, t) for t in sorted(problem.goal - expected[-1])]
    assert [(f.step, f.action, f.term) for f in outcome.failures] == want


def test_no_placements_no_model():
    theory, problem = load(Path(__file__).parents[1] / "asp/table_setting/domain.lp",
                           Path(__file__).parents[1] / "asp/table_setting/problem.lp")
    assert metric_model(theory, problem) is None


def test_missing_placement_and_boxes_are_errors(tmp_path):
    text = (DATA / "paper_metric.lp").read_text()
    partial = tmp_path / "partial.lp"
    partial.write_text(text.replace('placement(a4, plate, fork, "0.155", "0.01", "0.005").', ""))
    theory, problem = load(partial, DATA / "unset_table.lp")
    with pytest.raises(GstlError, match="no placement for action.*a4"):
        metric_model(theory, problem)
    no_boxes = tmp_path / "p.lp"
    no_boxes.write_text("init(s1). init(s2). init(s3). goal(s1star).\n")
    theory, problem = load(DATA / "paper_metric.lp", no_boxes)
    with pytest.raises(GstlError, match="no box/8 facts"):
        metric_model(theory, problem)
    # the verifier says so in every verdict rather than checking nothing in silence
    from gstl.planning.verifier import Verifier

    verdict = Verifier(theory, problem, spatial=False).verify([["a1"]])
    assert any(n.startswith("metric check not run") for n in verdict.notes)


def test_ambiguous_type_is_an_error(tmp_path):
    scene = tmp_path / "two_cups.lp"
    scene.write_text((DATA / "unset_table.lp").read_text()
                     + 'box(cup_2, cup, "0.3", "0.4", "0.66", "0.74", "0.75", "0.85").\n')
    theory, problem = load(DATA / "paper_metric.lp", scene)
    model = metric_model(theory, problem)
    with pytest.raises(GstlError, match="2 objects"):
        replay(model, theory, problem, [["a1"]])


def test_verifier_rejects_with_the_metric_rule():
    from gstl.planning.verifier import Rule, Status, Verifier

    theory, problem = load(DATA / "paper_metric.lp", DATA / "unset_table.lp")
    verifier = Verifier(theory, problem, spatial=False)
    bad = verifier.verify([["a2"], ["a3"], ["a1"]])
    assert bad.status is Status.METRIC and bad.rule is Rule.METRIC
    assert bad.reasons and "precondition s3" in bad.reasons[0]
    assert verifier.verify([["a3"], ["a2"], ["a1"]]).feasible


def test_planner_skips_metric_failures_to_a_replayable_plan():
    from gstl.planning.loop import Planner

    theory, problem = load(DATA / "paper_metric.lp", DATA / "unset_table.lp")
    result = Planner(theory, problem, all_candidates=True).plan()
    feasible = {v.order for v in result.verdicts if v.feasible}
    metric = {v.order for v in result.verdicts if v.status == "metric"}
    model = metric_model(theory, problem)
    for verdict in result.verdicts:
        outcome = replay(model, theory, problem, verdict.steps)
        assert (verdict.order in metric) == (not outcome.feasible)
    assert feasible and "a2,a3,a1" not in feasible
