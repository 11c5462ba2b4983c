"""The main job: ``gstl demo`` on the bundled data tells the paper's whole story."""

from __future__ import annotations

import itertools
import json

import pytest

from gstl.cli import main
from gstl.mining.generalise import apply
from gstl.planning.proposer import Proposer
from gstl.planning.simulator import simulate
from gstl.theory import load

pytestmark = pytest.mark.slow  # pixels to plan: the demo fixture preprocesses six videos


@pytest.fixture
def demo(demo_run):
    return demo_run


def test_demo_plans_the_papers_order_from_pixels(demo, capsys):
    code, report, out = demo
    assert code == 0
    assert report["status"] == "feasible"
    names = [report["legend"].get(step["action"]) for step in report["plan"]]
    assert names == ["a3", "a2", "a1"]
    # 5 s per move (durations.lp) on the verifier's timing model; the mined overlap and hand
    # term bounds are in domain.lp for a verifier that reads them
    assert report["makespan"] == 38
    assert all({"action", "start", "end"} <= set(step) for step in report["plan"])
    assert report["candidates_tried"] >= 1
    # the learned goal is the paper's s*1, s*2, s*3 (and their converses)
    assert {"cup_top_plate", "fork_left_plate", "spoon_right_plate"} <= set(report["goal"])
    assert {"cup_back_plate", "fork_left_cup", "spoon_left_fork"} <= set(report["init"])
    assert set(report["legend"].values()) == {"a1", "a2", "a3", "a4"}
    for name in ("domain.lp", "domain.gstl", "problem.lp", "durations.lp", "plan.json",
                 "gantt.png", "timeline.png", "overlay_demo1.webm", "frames/unset.csv"):
        assert (out / name).stat().st_size > 0, name
    # the written files are ordinary fact files: gstl plan reads them again, with the durations
    # the demo planned with
    assert main(["plan", str(out / "domain.lp"), str(out / "problem.lp"), "--durations",
                 str(out / "durations.lp"), "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["status"] == "feasible" and again["makespan"] == report["makespan"]


def _run(theory, state, actions):
    """The states a sequence passes through with conditional effects (None: not applicable)."""
    states = [state]
    for name in actions:
        action = theory.actions[name]
        if not action.pre <= state:
            return None
        state = apply(action, state)
        states.append(state)
    return states


def test_no_plan_moves_the_fork_before_the_spoon(demo):
    """Moving the fork ends 'the spoon is left of the fork', so no candidate at the minimal
    horizon moves the spoon (precondition spoon_left_fork) after the fork; every candidate
    is executable in the simulator, and each state it passes through has the pair relations of
    some demonstration's state."""
    _, report, out = demo
    theory, problem = load(out / "domain.lp", out / "problem.lp")
    legend = report["legend"]
    paper = {v: k for k, v in legend.items()}
    candidates = Proposer(theory, problem).all_minimal()
    assert candidates
    from gstl.frames import read_frame_table
    from gstl.mining.generalise import mine
    from gstl.ontology import read_ontology
    from gstl.resources import data_dir

    tables = [read_frame_table(out / "frames" / f"demo{k}.csv") for k in range(1, 7)]
    mining = mine(tables, read_ontology(data_dir() / "ontology.txt"), fps=[15.0] * 6)
    pairs = [t for t in theory.terms if t in mining.terms and mining.terms[t].kind == "pair"]
    seen = {frozenset(d.state(f) & set(pairs)) for d in mining.demos
            for f in range(d.signals.first_frame, d.signals.last_frame + 1)}
    for cand in candidates:
        order = cand.actions()
        assert simulate(theory, problem, cand.steps).valid, str(cand)
        if paper["a2"] in order:
            assert paper["a3"] in order[:order.index(paper["a2"])], str(cand)
        states = _run(theory, problem.init, order)
        assert states is not None and problem.goal <= states[-1]
        assert all(frozenset(s & set(pairs)) in seen for s in states), str(cand)
    # with conditional effects, the plans of up to four moves are exactly the two orders people
    # showed (spoon, fork, cup and cup, plate, spoon)
    plans = []
    for n in range(1, 5):
        for seq in itertools.product(sorted(theory.actions), repeat=n):
            states = _run(theory, problem.init, seq)
            if states is not None and problem.goal <= states[-1]:
                plans.append([legend.get(a) for a in seq])
    assert sorted(plans) == [["a1", "a4", "a3"], ["a3", "a2", "a1"]]


def test_demo_reports_an_impossible_deadline(tmp_path, capsys):
    assert main(["demo", "-o", str(tmp_path), "--deadline", "-1"]) == 2
    assert "must be positive" in capsys.readouterr().err


def test_every_plan_of_the_mined_theory_passes_the_metric_replay(demo):
    """The metric replay as an oracle: every plan the proposer offers on the written files, and
    every plan of up to four moves the simulator accepts, is replayable on the scene's boxes
    with the learned placements; the order the theory once admitted wrongly (the fork before the
    spoon) is not, so the check can fail."""
    from gstl.planning.metric import metric_model, replay

    _, report, out = demo
    theory, problem = load(out / "domain.lp", out / "problem.lp")
    model = metric_model(theory, problem)
    assert model is not None and set(model.placements) == set(theory.actions)
    for cand in Proposer(theory, problem).all_minimal():
        outcome = replay(model, theory, problem, cand.steps)
        assert outcome.feasible, (str(cand), outcome.reasons)
    for n in range(1, 5):
        for seq in itertools.product(sorted(theory.actions), repeat=n):
            states = _run(theory, problem.init, seq)
            if states is not None and problem.goal <= states[-1]:
                assert replay(model, theory, problem, [[a] for a in seq]).feasible, seq
    paper = {v: k for k, v in report["legend"].items()}
    fork_first = [[paper["a2"]], [paper["a3"]], [paper["a1"]]]
    outcome = replay(model, theory, problem, fork_first)
    assert not outcome.feasible
    assert [(f.step, f.term) for f in outcome.failures] == [(2, "spoon_left_fork")]


def test_the_tie_set_and_makespans_come_from_the_files(demo):
    """The demo's tied candidates are computed from the written files, independently: the
    minimal plans of the BFS reference, verified one by one with the written durations; the
    rule picks the one a demonstration performed, read from demonstrated/3 in domain.lp."""
    from gstl.planning.loop import Planner, demonstrated_orders
    from gstl.planning.reference import minimal_plans
    from gstl.theory import load_durations

    _, report, out = demo
    theory, problem = load(out / "domain.lp", out / "problem.lp")
    _, plans = minimal_plans(theory, problem, max_horizon=4, sequential=True)
    # the verifier exactly as gstl plan --durations builds it
    verifier = Planner(theory, problem, durations=load_durations(out / "durations.lp")).verifier
    spans = {}
    for plan in plans:
        verdict = verifier.verify(plan)
        if verdict.feasible:
            spans[tuple(a for step in plan for a in sorted(step))] = verdict.schedule.makespan
    best = min(spans.values())
    tied = {order for order, span in spans.items() if span == best}
    assert best == report["makespan"]
    assert {tuple(a for step in t for a in step) for t in report["ties"]} == tied
    shown = demonstrated_orders(theory)
    performed = sorted(name for name, seq in shown.items() if seq in tied)
    chosen = tuple(step["action"] for step in report["plan"])
    assert chosen == shown[performed[0]]
    assert report["tie_rule"] and report["tie_choice"].endswith(f"demonstration {performed[0]}")
