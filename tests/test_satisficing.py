"""The anytime satisficing search: every plan valid, each shorter than the one before, the
last one optimal when the search says it proved so (against the breadth-first reference);
action elimination; the CLI flags."""

from __future__ import annotations

import json
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.planning.reference import minimal_horizon
from gstl.planning.satisficing import (
    SCHEDULES,
    SLICE_TICKS,
    Satisficer,
    _Run,
    _State,
    eliminate,
    next_horizon,
)
from gstl.planning.simulator import simulate_sequence
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.satisficing_checks import check
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=30, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(tasks(), st.sampled_from(["relaxed", "exists", "forall"]), st.booleans(),
       st.sampled_from(SCHEDULES))
def test_plans_valid_shorter_and_optimal_when_proved(task, semantics, inertia, schedule):
    # with and without inertia.lp's decision preference: it must never change which plans exist
    check(*task, semantics, inertia, schedule=schedule)


class _LightOnly(Satisficer):
    """The whole graph's base predicted never to fit: the light program searches alone."""

    def _base_ratio(self) -> float:
        return float("inf")


@SETTINGS
@given(tasks())
def test_the_light_program_alone_finds_and_proves(task):
    # the whole graph is set up only when its base fits in a slice; without it the light
    # program must still find every plan length and prove the optimum
    check(*task, "exists", search_class=_LightOnly)


def test_inertia_only_orders_decisions():
    # inertia.lp holds #heuristic statements only (no rule, constraint or choice), so the
    # answer sets, the plans, are those of the program without it
    import clingo.ast

    from gstl.resources import encodings_dir

    kinds = []
    clingo.ast.parse_string((encodings_dir() / "inertia.lp").read_text(),
                            lambda s: kinds.append(s.ast_type))
    assert clingo.ast.ASTType.Heuristic in kinds
    assert set(kinds) <= {clingo.ast.ASTType.Program, clingo.ast.ASTType.Heuristic,
                          clingo.ast.ASTType.Comment}


@SETTINGS
@given(tasks())
def test_base_ratio_counts_the_conflicting_pairs(task):
    # the prediction counts, per term, each action that may delete it against each one that
    # needs or may add it: the (A, B, T) triples exists_step.lp's base joins, by brute force
    from gstl.planning.satisficing import PAIR_COST

    theory, problem = task
    search = Satisficer(theory, problem, time_limit=5)
    acts = list(theory.actions.values())
    triples = sum(1 for a in acts for b in acts for t in a.may_delete
                  if t in b.pre) + sum(1 for a in acts for b in acts for t in a.may_delete
                                       if t in b.may_add)
    facts = sum(1 + len(a.pre) + len(a.may_add) + len(a.may_delete) for a in acts)
    assert search._base_ratio() == pytest.approx((facts + PAIR_COST * triples) / facts)
    assert Satisficer(theory, problem, time_limit=5, semantics="forall")._base_ratio() == 1.0


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_plans_with_conditional_effects(task):
    check(*task, "exists")


class _OtherRefutes(_State):
    """The shared state as the other program leaves it: after the stage's first look, every
    horizon up to 2 is refuted (true for the task below)."""

    def __init__(self) -> None:
        self.reads, self.refuted = 0, -1
        super().__init__()

    def _read(self) -> int:
        self.reads += 1
        return self.refuted if self.reads == 1 else max(self.refuted, 2)

    def _write(self, value: int) -> None:
        self.refuted = max(getattr(self, "refuted", -1), value)

    # the horizons of exists-steps and of relaxed ones are kept apart: the stage reads one
    closed = property(_read, _write)
    closed_relaxed = property(_read, _write)


@pytest.mark.parametrize("semantics", ["exists", "relaxed"])
def test_horizons_the_other_program_refuted_do_not_end_the_search(semantics):
    # the goals appear at level 2 of the graph, but both consume p, which only "make" gives:
    # make, use1, make, use2 (at least 3 steps). The stage starts at horizon 2 while the other
    # program has refuted it: the next horizon it opens must be beyond (it stopped at once,
    # "max horizon", with no plan)
    acts = {"make": Action("make", frozenset(), frozenset({"p"}), frozenset()),
            "use1": Action("use1", frozenset({"p"}), frozenset({"g1"}), frozenset({"p"})),
            "use2": Action("use2", frozenset({"p"}), frozenset({"g2"}), frozenset({"p"}))}
    theory = DomainTheory({t: None for t in ("p", "g1", "g2")}, acts)
    problem = Problem(frozenset(), frozenset({"g1", "g2"}))
    assert minimal_horizon(theory, problem, max_horizon=6, sequential=True) == 4
    search = Satisficer(theory, problem, time_limit=60, max_horizon=12, semantics=semantics)
    search._deadline = time.monotonic() + 60
    run = _Run(search._program(mutexes=False), search._deadline, time.monotonic)
    assert run.first_ready() == 2
    state = _OtherRefutes()
    found = [p for p in search._stage(run, state, time.monotonic(), first_only=True)
             if p is not None]
    assert state.reads > 1 and found and found[0].length == 4
    assert simulate_sequence(theory, problem, found[0].actions).valid


def test_a_level_is_not_begun_when_its_seconds_would_pass_the_time_limit():
    # grounding cannot be interrupted, so a level is begun only when it would end before the
    # time limit had it grown as the last one did. The whole graph's seconds grow faster than
    # its atoms (transport task07: 0.7, 7.2, then 50 s a level): the seconds' growth counts
    # too, not only the ticks'. The clock here is a number the test sets, not a measurement.
    acts = {"a": Action("a", frozenset(), frozenset({"p"}), frozenset())}
    theory = DomainTheory({"p": None}, acts)
    problem = Problem(frozenset(), frozenset({"p"}))
    now = [0.0]
    search = Satisficer(theory, problem, time_limit=60, clock=lambda: now[0])
    run = _Run(search._program(mutexes=False), 60.0, lambda: now[0])
    run.slice_end = float("inf")
    run.before_cost = run.level_cost = 100.0       # the atoms did not grow
    run.before_seconds, run.level_seconds = 0.7, 7.2
    now[0] = 57.0          # 7.2 s more would fit in the 3 s left, 10x that would not
    assert not run._room()
    now[0] = 0.0           # 74 s predicted: not in 60 s either
    assert not run._room()
    run.before_seconds = 7.2                       # no growth: 7.2 s fits in 60
    assert run._room()


def test_elimination_drops_idle_actions_and_their_followers():
    actions = {
        "make_p": Action("make_p", frozenset(), frozenset({"p"}), frozenset()),
        "detour": Action("detour", frozenset(), frozenset({"d"}), frozenset()),
        "use_d": Action("use_d", frozenset({"d"}), frozenset({"e"}), frozenset()),
        "make_q": Action("make_q", frozenset({"p"}), frozenset({"q"}), frozenset()),
    }
    theory = DomainTheory({t: None for t in "pqde"}, actions)
    problem = Problem(frozenset(), frozenset({"q"}))
    plan = ("detour", "make_p", "use_d", "make_q")
    assert simulate_sequence(theory, problem, plan).valid
    assert eliminate(theory, problem, plan) == ("make_p", "make_q")


def test_geometric_horizons():
    h, seen = 5, [5]
    while h < 40:
        h = next_horizon(h)
        seen.append(h)
    assert seen == [5, 7, 10, 14, 20, 28, 40]
    assert [next_horizon(k) for k in (0, 1, 2)] == [1, 2, 3]


def test_bad_limits_refused():
    theory = DomainTheory({"p": None}, {"a": Action("a", frozenset(), frozenset({"p"}),
                                                    frozenset())})
    problem = Problem(frozenset(), frozenset({"p"}))
    for limit in (0, -1.0, float("nan")):
        with pytest.raises(GstlError, match="time limit"):
            Satisficer(theory, problem, time_limit=limit)
    with pytest.raises(GstlError, match="schedule"):
        Satisficer(theory, problem, schedule="seconds")


@needs_bench
def test_work_schedule_gives_the_same_plans_on_a_slower_machine(tmp_path):
    # the "work" schedule counts ticks (atoms, conflicts), never seconds: a clock running ten
    # times faster (every measured duration ten times longer: a machine ten times slower, with
    # the limit scaled alike) must give the same plans and the same work, over several slices
    from gstl.pddl.importer import import_pddl, write_facts
    from gstl.theory import load

    facts = tmp_path / "task.lp"
    write_facts(import_pddl(BENCH / "satellite" / "domain.pddl",
                            BENCH / "satellite" / "task01.pddl"), facts)
    theory, problem = load(facts)
    runs = []
    for speed in (1, 10):
        search = Satisficer(theory, problem, time_limit=120 * speed, schedule="work",
                            clock=lambda speed=speed: speed * time.monotonic())
        found = search.run()
        runs.append(([(p.actions, p.horizon, p.solver_length) for p in found], search.stopped,
                     search.work))
    assert runs[0] == runs[1]
    assert runs[0][1] == "optimal" and runs[0][0]
    # both programs ran, the light one for more than its first slice
    assert len(runs[0][2]) == 2 and runs[0][2][0] > SLICE_TICKS


# ---- CLI


def propose(*args):
    return main(["propose", *map(str, args)])


def test_cli_json_lines(table_setting, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp", "--satisficing",
                   "--time-limit", "30", "--json") == 0
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    plans, summary = lines[:-1], lines[-1]
    assert plans and summary["summary"] and summary["best"] == plans[-1]["length"]
    assert [p["plan"] for p in plans] == list(range(1, len(plans) + 1))
    assert all(a["length"] > b["length"] for a, b in zip(plans, plans[1:], strict=False))
    assert summary["proved_optimal"] and summary["best"] == 3     # one hand, three moves


def test_cli_text_and_plan_file(table_setting, tmp_path, capsys):
    out = tmp_path / "plan.ipc"
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp", "--satisficing",
                   "--plan-file", out) == 0
    text = capsys.readouterr().out
    assert "plan 1:" in text and "proved optimal" in text
    assert len([line for line in out.read_text().splitlines()
                if line.startswith("(")]) == 3


@pytest.mark.parametrize("extra", [["--time-limit", "5"], ["--satisficing", "--all"],
                                   ["--satisficing", "--sequential"],
                                   ["--semantics", "exists", "--sequential"],
                                   ["--satisficing", "--time-limit", "0"],
                                   ["--satisficing", "--time-limit", "nan"]])
def test_cli_refuses_bad_combinations(table_setting, extra, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp", *extra) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_cli_exists_semantics(table_setting, capsys):
    assert propose(table_setting / "domain.lp", table_setting / "problem.lp",
                   "--semantics", "exists", "--json") == 0
    data = json.loads(capsys.readouterr().out)
    assert data["semantics"] == "exists-step" and data["horizon"] == 3


@needs_bench
@needs_pddl
@pytest.mark.parametrize(("domain", "task"), [("blocks", "task01"), ("miconic", "task01"),
                                              ("logistics", "task01")])
def test_imported_tasks_checked_by_unified_planning(domain, task, tmp_path, capsys):
    facts = tmp_path / "task.lp"
    assert main(["import-pddl", str(BENCH / domain / "domain.pddl"),
                 str(BENCH / domain / f"{task}.pddl"), "-o", str(facts)]) == 0
    capsys.readouterr()
    # a generous limit (the search ends at its optimality proof): with 1 s a loaded machine
    # found no plan of logistics task01 at all, a timing the test must not depend on
    assert propose(facts, "--satisficing", "--time-limit", "20", "--json") == 0
    summary = json.loads(capsys.readouterr().out.splitlines()[-1])
    assert summary["pddl_valid"] is True


def test_proposer_api(table_setting):
    """``Proposer(..., satisficing=True)``: the same search through the proposer's API."""
    from gstl.planning.proposer import Proposer
    from gstl.theory import load

    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    found = list(Proposer(theory, problem, satisficing=True, time_limit=30).candidates())
    assert found and all(len(step) == 1 for c in found for step in c.steps)
    assert simulate_sequence(theory, problem, found[-1].actions()).valid
    with pytest.raises(GstlError):
        Proposer(theory, problem, time_limit=5)
    with pytest.raises(GstlError):
        Proposer(theory, problem, satisficing=True, sequential=True)
