"""The A* bound (gstl/planning/search_bound.py) against breadth-first search on random small
tasks, conditional effects included: after any amount of work the bound never exceeds the
optimal sequential length; a plan it finds is valid and optimal; an empty open list only when
no plan exists. Sequential mode with the bound keeps the optimal lengths."""

from __future__ import annotations

import itertools
import math
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning import proposer
from gstl.planning.proposer import Proposer
from gstl.planning.reference import executable_steps, minimal_plans, prune
from gstl.planning.search_bound import BoundSearch
from gstl.planning.simulator import apply_step, simulate_sequence
from gstl.theory import DomainTheory, Problem
from tests.helpers.hash_seed import outputs_under_hash_seeds
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.tasks import optimal_length, strips_tasks, tasks

SETTINGS = settings(max_examples=120, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def check_search(theory, problem, slices):
    best = optimal_length(theory, problem)
    search = BoundSearch(theory, problem)
    for work in slices:
        search.run(work)
        if best is None:
            assert search.plan is None
        else:
            assert search.bound <= best        # admissible after every slice
    search.run(math.inf)                       # to the end: a plan, or none exists
    if best is None:
        assert search.exhausted and search.bound == math.inf
    else:
        assert search.plan is not None and len(search.plan) == best == search.bound
        assert simulate_sequence(theory, problem, search.plan).valid


@SETTINGS
@given(strips_tasks(), st.lists(st.integers(0, 200), max_size=4))
def test_bound_admissible_and_plan_optimal(task, slices):
    check_search(*task, slices)


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.lists(st.integers(0, 200), max_size=4))
def test_conditional_effects_are_exact(task, slices):
    check_search(*task, slices)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_tasks(), st.sampled_from([1e-9, 1e6]))
def test_sequential_mode_with_the_search_bound_keeps_the_optimum(task, share):
    # every horizon the bound rules out has no plan, and the plan it confirms is optimal:
    # the first candidate is as long as the optimum. One conflict per first solve and one
    # expansion per slice (or the whole search at once), so that on these small tasks the
    # solver and the search alternate (without them no solve would run into its limit)
    theory, problem = task
    best = optimal_length(theory, problem)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(proposer, "SEQUENTIAL_CONFLICTS", 1)
        p = Proposer(theory, problem, max_horizon=12, sequential=True, search_bound=True,
                     _search_share=share)
        found = p.first()
    if best is None or best > 12:
        assert found is None
    else:
        assert found is not None and len(found.actions()) == best
        assert simulate_sequence(theory, problem, found.actions()).valid


def test_the_search_bound_is_opt_in_and_sequential_only(tmp_path, capsys):
    from gstl.cli import main
    from gstl.errors import GstlError
    from gstl.theory import Action, DomainTheory, Problem

    theory = DomainTheory({"p": None}, {"a": Action("a", frozenset(), frozenset({"p"}),
                                                    frozenset())})
    problem = Problem(frozenset(), frozenset({"p"}))
    assert Proposer(theory, problem, sequential=True)._search_share is None
    with pytest.raises(GstlError, match="sequential"):
        Proposer(theory, problem, search_bound=True)
    facts = tmp_path / "task.lp"
    facts.write_text("term(p). action(a). add(a, p). goal(p).\n")
    assert main(["propose", str(facts), "--search-bound"]) == 2
    assert "--search-bound needs --sequential" in capsys.readouterr().err
    assert main(["propose", str(facts), "--sequential", "--search-bound"]) == 0


@needs_pddl
@needs_bench
def test_the_search_decides_horizons_on_an_ipc_task():
    # gripper task01 (optimum 11, LM-cut 9): with a solve limit of one conflict and the search
    # given all the work it needs at once, its bound refutes horizons 9 and 10 and its plan,
    # confirmed by the solver, is the witness of 11
    from gstl.pddl.importer import import_pddl

    grounded = import_pddl(BENCH / "gripper" / "domain.pddl", BENCH / "gripper" / "task01.pddl")
    theory, problem = grounded.theory, grounded.problem
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(proposer, "SEQUENTIAL_CONFLICTS", 1)
        p = Proposer(theory, problem, max_horizon=20, sequential=True, search_bound=True,
                     _search_share=1e6)
        found = p.first()
    search = p._bound_search
    assert search is not None and search.plan is not None and p._lower == 11
    assert found is not None and len(found.actions()) == 11
    assert simulate_sequence(theory, problem, found.actions()).valid


# ---- review of issue 16: each risk against the breadth-first reference, the A* path forced

def reachable_states(theory, problem):
    """Every state reachable from the initial one by sequential steps (the simulator's)."""
    start = frozenset(problem.init)
    seen, stack = {start}, [start]
    while stack:
        state = stack.pop()
        for step in executable_steps(theory, state, sequential=True):
            after = apply_step(theory, state, step)
            if after not in seen:
                seen.add(after)
                stack.append(after)
    return seen


@SETTINGS
@given(st.one_of(strips_tasks(), tasks(max_actions=5, conditional=True)))
def test_lmcut_is_admissible_in_every_reachable_state(task):
    # the A* bound needs LM-cut admissible in every state it evaluates, not only the initial
    # one (test_bounds checks that); None exactly when no plan exists from the state
    theory, problem = task
    cutter = BoundSearch(theory, problem).lmcut
    for state in reachable_states(theory, problem):
        best = optimal_length(theory, Problem(state, problem.goal))
        h = cutter.value(cutter.ids(state))
        if h is None:
            assert best is None, sorted(state)        # a dead end only where there is no plan
        elif best is not None:
            assert h <= best, (sorted(state), h, best)


@SETTINGS
@given(st.one_of(strips_tasks(), tasks(max_actions=5, conditional=True)))
def test_successors_are_the_simulators(task):
    # every edge the search took is the simulator's step (adding wins over deleting,
    # conditional effects firing in the state before the step), and its g is a true distance
    theory, problem = task
    search = BoundSearch(theory, problem)
    search.run(math.inf)
    names = search.names
    for child, (state, action) in search.parent.items():
        before = frozenset(names[i] for i in state)
        assert theory.actions[action].pre <= before
        assert apply_step(theory, before, [action]) == frozenset(names[i] for i in child)
    for state, g in search.g.items():
        path = search._path(state)
        assert len(path) <= g
        run = simulate_sequence(theory, Problem(frozenset(problem.init), frozenset()), path)
        assert run.valid and run.states[-1] == frozenset(names[i] for i in state)


def forced(patch, conflicts: int) -> None:
    """Make the solver's limited solves (nearly) useless, and the parallel detour too, so the
    A* bound decides the horizons: with 0 conflicts every limited solve is undecided (clasp
    gives up at once) unless the grounding decides it."""
    patch.setattr(proposer, "SEQUENTIAL_CONFLICTS", conflicts)
    patch.setattr(proposer, "PARALLEL_CONFLICTS", 0)


FORCED = st.tuples(st.sampled_from([0, 1]), st.sampled_from([1e-9, 1.0, 1e6]))


@SETTINGS
@given(st.one_of(strips_tasks(), tasks(max_actions=5, conditional=True)), FORCED,
       st.sampled_from([1, 2]))
def test_forced_search_all_minimal_and_explain_match_the_reference(task, how, threads):
    # --all: every candidate of the minimal horizon, exactly the reference's (idle actions
    # dropped); the first candidate optimal; explain() as without the search; a second pass
    # (the search and the raised lower bound shared) the same
    theory, problem = task
    conflicts, share = how
    horizon, reference = minimal_plans(theory, problem, max_horizon=6, sequential=True)
    with pytest.MonkeyPatch.context() as patch:
        forced(patch, conflicts)
        p = Proposer(theory, problem, max_horizon=6, sequential=True, search_bound=True,
                     _search_share=share, threads=threads)
        first = p.first()
        # no feedback, no extra rules: the solver's program has every plan the search finds
        assert not p._last.search_spent
        found = p.all_minimal()
        again = p.first()
        reasons = p.explain()
    if horizon is None:
        assert first is None and found == [] and again is None
        plain = Proposer(theory, problem, max_horizon=6, sequential=True, search_bound=False)
        assert reasons == plain.explain() and reasons
        return
    assert first is not None and len(first.actions()) == horizon
    assert again is not None and len(again.actions()) == horizon
    assert reasons == []
    assert {c.steps for c in found} == {prune(theory, problem, plan) for plan in reference}


@SETTINGS
@given(tasks(max_actions=5, conditional=True), FORCED,
       st.lists(st.sampled_from(["forbid", "nogood"]), min_size=1, max_size=4))
def test_forced_search_with_feedback_keeps_the_minimal_horizon(task, how, feedback):
    # feedback between passes (the plan the search confirms may be forbidden): each pass's
    # first candidate lies at the same horizon as the solver alone finds under the same
    # feedback, and honours it
    theory, problem = task
    conflicts, share = how
    with pytest.MonkeyPatch.context() as patch:
        forced(patch, conflicts)
        p = Proposer(theory, problem, max_horizon=6, sequential=True, search_bound=True,
                     _search_share=share)
        q = Proposer(theory, problem, max_horizon=6, sequential=True, search_bound=False)
        forbidden, nogoods = [], []
        for what in feedback:
            mine, plain = p.first(), q.first()
            assert (mine is None) == (plain is None)
            if plain is None:
                break
            assert mine.horizon == plain.horizon
            assert simulate_sequence(theory, problem, mine.actions()).valid
            atoms = {(a, k) for k, step in enumerate(mine.steps, start=1) for a in step}
            assert mine not in forbidden and not any(ng <= atoms for ng in nogoods)
            if what == "forbid":
                for r in (p, q):
                    r.forbid(plain)
                forbidden.append(plain)
            else:
                ng = frozenset(sorted((a, k) for k, s in enumerate(plain.steps, start=1)
                                      for a in s)[:1])
                for r in (p, q):
                    r.add_nogood(ng)
                nogoods.append(ng)


@SETTINGS
@given(strips_tasks(), FORCED, st.integers(0, 8))
def test_forced_search_under_an_extra_encoding(task, how, banned):
    # an extra encoding that rules an action out: the optimum is the reference's without it
    # (the search's plan may use it: the solver refuses to confirm it and goes on alone)
    theory, problem = task
    name = f"a{banned}"
    if name not in theory.actions:
        return
    conflicts, share = how
    rest = DomainTheory(theory.terms, {n: a for n, a in theory.actions.items() if n != name})
    best = optimal_length(rest, problem)
    with tempfile.TemporaryDirectory() as folder:
        rule = Path(folder) / "ban.lp"
        rule.write_text(f"#program step(t).\n:- do({name}, t).\n")
        with pytest.MonkeyPatch.context() as patch:
            forced(patch, conflicts)
            p = Proposer(theory, problem, max_horizon=8, sequential=True,
                         extra_encodings=[rule], search_bound=True, _search_share=share)
            found = p.first()
    if best is None or best > 8:
        assert found is None
    else:
        assert found is not None and len(found.actions()) == best
        assert name not in found.actions()


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tasks(max_actions=5, conditional=True), st.sampled_from([1e-9, 1.0, 1e6]))
def test_the_same_task_gives_the_same_plans(task, share):
    # work is counted, not timed: two proposers give the same candidates in the same order
    theory, problem = task
    with pytest.MonkeyPatch.context() as patch:
        forced(patch, 1)
        runs = [list(itertools.islice(Proposer(theory, problem, max_horizon=6, sequential=True,
                                               search_bound=True,
                                               _search_share=share).candidates(), 6))
                for _ in range(2)]
    assert runs[0] == runs[1]


def test_the_search_plan_is_confirmed_whatever_the_solve_limit(table_setting):
    # the confirming solve runs without the limit of the solve it interrupts: with a limit of
    # 0 conflicts it would be undecided, the search's plan lost and the search given up
    from gstl.theory import load

    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    with pytest.MonkeyPatch.context() as patch:
        forced(patch, 0)
        p = Proposer(theory, problem, max_horizon=8, sequential=True, search_bound=True,
                     _search_share=1e6)
        found = p.first()
    assert p._bound_search is not None and p._bound_search.plan is not None
    assert not p._last.search_spent
    assert found is not None and len(found.actions()) == optimal_length(theory, problem)


@needs_pddl
@needs_bench
def test_the_plan_and_the_work_do_not_depend_on_the_hash_seed():
    # sets of strings iterate in another order under another PYTHONHASHSEED: the search's
    # expansions, its work and the plan must not follow them (gripper task01, the search and
    # the solver alternating from one conflict)
    script = """if True:
        from gstl.planning import proposer
        from gstl.planning.proposer import Proposer
        from gstl.pddl.importer import import_pddl
        from tests.helpers.pddl import BENCH
        proposer.SEQUENTIAL_CONFLICTS = 1
        g = import_pddl(BENCH / "gripper" / "domain.pddl", BENCH / "gripper" / "task01.pddl")
        p = Proposer(g.theory, g.problem, max_horizon=20, sequential=True, search_bound=True)
        print(p.first().actions(), p._bound_search.expanded, p._bound_search.work)
    """
    outputs = outputs_under_hash_seeds(script)
    assert len(outputs) == 1 and " 0 " not in outputs.pop()
