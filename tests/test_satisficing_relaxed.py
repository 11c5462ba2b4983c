"""Relaxed exists-steps (encodings/relaxed_step.lp) in the satisficing search's program without
term mutexes: real clingo, a walk that must chain inside one step, and tiny random tasks against
a breadth-first reference over relaxed steps (each action's preconditions checked in the state
the actions before it in the step left, gstl.planning.exists_step.relaxed_step_runs)."""

from __future__ import annotations

import json
import time
from itertools import combinations

import pytest
from hypothesis import HealthCheck, given, settings

from gstl.cli import main
from gstl.errors import GstlError
from gstl.planning.exists_step import graph_levels, relaxed_order, relaxed_step_runs
from gstl.planning.proposer import Proposer
from gstl.planning.satisficing import Satisficer, _Run
from gstl.planning.simulator import simulate_sequence
from gstl.theory import Action, DomainTheory, Problem, load
from tests.helpers.satisficing_checks import check, first_horizon
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=30, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
HORIZON = 6


def reference_horizon(theory: DomainTheory, problem: Problem, order: dict[str, int],
                      max_horizon: int) -> int | None:
    """The fewest relaxed steps to the goals: step t holds actions of graph level <= t (the
    standard levels the program keeps), at most one per agent, run in ``order``."""
    levels = graph_levels(theory, problem.init)
    frontier = {frozenset(problem.init)}
    seen = set(frontier)
    for t in range(max_horizon + 1):
        if any(problem.goal <= s for s in frontier):
            return t
        present = sorted(n for n, k in levels.items() if k <= t + 1)
        nxt = set()
        for state in frontier:
            for size in range(1, len(present) + 1):
                for names in combinations(present, size):
                    agents = [theory.actions[n].agent for n in names
                              if theory.actions[n].agent is not None]
                    if len(agents) != len(set(agents)):
                        continue
                    after = relaxed_step_runs(theory, state, names, order)
                    if after is not None and after not in seen:
                        seen.add(after)
                        nxt.add(after)
        frontier = nxt
    return None


def light_run(theory: DomainTheory, problem: Problem, semantics: str = "relaxed") -> _Run:
    search = Satisficer(theory, problem, time_limit=60, max_horizon=HORIZON + 6,
                        semantics=semantics)
    return _Run(search._program(mutexes=False), time.monotonic() + 600, time.monotonic)


def corridor() -> tuple[DomainTheory, Problem]:
    """Fetch the item at c3, bring it to c0, end at c3: the last walk, c0 to c3, runs in the
    relaxed order (graph levels 1, 2, 3) and is one step; exists-steps need one a move."""
    cells = ["c0", "c1", "c2", "c3"]
    acts = {}
    for a, b in zip(cells, cells[1:], strict=False):
        for x, y in ((a, b), (b, a)):
            name = f"move_{x}_{y}"
            acts[name] = Action(name, frozenset({f"at_{x}"}), frozenset({f"at_{y}"}),
                                frozenset({f"at_{x}"}))
    acts["pick"] = Action("pick", frozenset({"at_c3", "item_c3"}), frozenset({"held"}),
                          frozenset({"item_c3"}))
    acts["drop"] = Action("drop", frozenset({"at_c0", "held"}), frozenset({"item_c0"}),
                          frozenset({"held"}))
    terms = [f"at_{c}" for c in cells] + ["item_c3", "item_c0", "held"]
    theory = DomainTheory({t: None for t in terms}, acts)
    return theory, Problem(frozenset({"at_c0", "item_c3"}), frozenset({"item_c0", "at_c3"}))


def test_a_walk_of_three_moves_is_one_relaxed_step():
    theory, problem = corridor()
    run = light_run(theory, problem)
    assert "relaxed_step" in [e.stem for e in run.p.encodings]
    h, plan = first_horizon(run, 12)
    assert h == reference_horizon(theory, problem, run.p.step_order, 12)
    assert simulate_sequence(theory, problem, plan).valid, plan
    walk = {"move_c0_c1", "move_c1_c2", "move_c2_c3"}
    assert any(walk <= set(step) for step in run.steps), run.steps
    # exists-steps (the chain encoding, the default light program) need more steps
    other, _ = first_horizon(light_run(theory, problem, "exists"), 12)
    assert other is not None and other > h


def test_relaxed_order_puts_enablers_first():
    theory, problem = corridor()
    order = relaxed_order(theory, problem.init, {n: 0 for n in theory.actions})
    assert order["move_c0_c1"] < order["move_c1_c2"] < order["move_c2_c3"] < order["pick"]


@SETTINGS
@given(tasks())
def test_relaxed_horizon_matches_the_reference(task):
    theory, problem = task
    run = light_run(theory, problem)
    h, plan = first_horizon(run, HORIZON)
    assert h == reference_horizon(theory, problem, run.p.step_order, HORIZON)
    if h is not None:
        assert simulate_sequence(theory, problem, plan).valid, plan


@SETTINGS
@given(tasks())
def test_relaxed_search_plans_valid_and_found(task):
    # every plan valid and shorter than the last; a task solvable in 6 actions is solved and
    # proved optimal (tests/helpers/satisficing_checks.check)
    check(*task, "relaxed")


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_conditional_effects_keep_exists_steps(task):
    theory, problem = task
    search = Satisficer(theory, problem, time_limit=60, semantics="relaxed")
    conditional = any(a.conditional for a in theory.actions.values())
    assert search.relaxed is not conditional
    stems = [e.stem for e in search._program(mutexes=False).encodings]
    assert ("exists_chain" in stems) is conditional
    assert ("relaxed_step" in stems) is not conditional
    check(theory, problem, "relaxed")


def test_cli_relaxed_semantics(table_setting, capsys):
    files = [str(table_setting / "domain.lp"), str(table_setting / "problem.lp")]
    assert main(["propose", *files, "--satisficing", "--semantics", "relaxed", "--invariants",
                 "--time-limit", "30", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert summary["proved_optimal"] and summary["best"] == 3
    assert main(["propose", *files, "--semantics", "relaxed"]) == 2   # satisficing only
    assert "--semantics relaxed" in capsys.readouterr().err      # the flag, not Python's name
    assert main(["propose", *files, "--invariants"]) == 2
    theory, problem = load(*files)
    with pytest.raises(GstlError, match="satisficing"):
        Proposer(theory, problem, semantics="relaxed")
    found = list(Proposer(theory, problem, satisficing=True, semantics="relaxed",
                          time_limit=30).candidates())
    assert found and len(found[-1].actions()) == 3
