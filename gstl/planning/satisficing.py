"""Anytime satisficing plans: a first valid plan fast, then shorter ones, within a time limit.

NOT OPTIMAL. The plans come in order of decreasing length (number of actions, the sequential
plan's length); a plan is marked ``optimal`` only when the search has proved that no plan has
fewer actions (rare within a time limit). Use ``Proposer(..., sequential=True)`` for optimal
plans.

How (Rintanen's Madagascar scheme, on the proposer's encodings):

* **Exists-step plans** by default (``encodings/exists_step.lp``): far fewer steps than
  GRAPHPLAN's forall-steps, hence smaller horizons. Every plan is consumed as its linearisation.
  Measured (first plan, 30 s, a loaded machine; seconds/length/horizon, exists then forall):
  blocks05 1.2/10/11, 3.4/10/11; gripper03 0.9/23/8, 25/23/18; logistics04 1.2/32/6,
  3.0/27/11; miconic05 6.3/20/16, none; psr-small05 0.9/11/8, 2.1/11/8; rovers08 13/29/4,
  6.5/28/6; satellite06 18/26/6, 19/29/11; transport03 10/19/7, none; sokoban02 none, none.
* **Horizons out of order, on one grounding.** Empty steps are allowed (``empty_steps`` of
  ``extraction.lp``), so a plan of h steps is one of every longer horizon; the horizon solved is
  chosen by ``query(h)`` and ``cut(k)`` for the levels above it (``encodings/satisficing.lp``).
  The horizons grow geometrically from the first one where the goals appear (h, round(h*√2),
  ...: 5, 7, 10, 14, 20, ...). Each round solves every open horizon, smallest first, for at
  most ``conflicts`` conflicts, and a round that opens no horizon doubles the limit. The next
  horizon opens only once the solver has done, since the last one opened, as much work as
  grounding that one took (so neither grounding nor search starves the other: on sokoban,
  levels cost more than the search at the right horizon). An unsatisfiable horizon closes
  every horizon up to it. Relevance is off (``any_plan``) and interchangeable objects are
  ordered (``break_symmetry``): both keep every plan length possible.
* **Two programs, sliced by work.** Plans are searched both on the planning graph without term
  mutexes (``mutex.lp`` left out: fewer mutexes are sound, since extraction tracks the state
  exactly), whose levels are far cheaper to ground (transport task03: first plan 2 s instead of 15
  s), and on the whole graph, whose mutexes the search needs where the task is tight (sokoban: the
  light program finds nothing in 30 s); they alternate in slices of 1, 2, 4, ... times
  ``SLICE_TICKS`` of work each, every slice resuming where the last one stopped. The light
  program's exists-steps are in Rintanen's chain encoding (``exists_chain.lp``): no pair of
  actions is grounded (transport task04, level 7: 0.2 s instead of 7 s; satellite task07 solved in
  2-5 s, not in 60). Both go on after the first plan (satellite task07: 29, 28, 27 actions from
  the light one while the whole graph was still grounding; ``light_after=False`` stops it); the
  bound and the horizons refuted are shared (both hold whatever the program). A level is begun
  only when it would fit in the slice if it grew as the last one did (transport's whole graph grew
  1, 8, 48 s a level before exists_step.lp joined competing needs only for the pairs it asks
  about), and a slice whose horizon cannot be grounded in it ends there.
* **Relaxed exists-steps** (``semantics="relaxed"``, Wehrle and Rintanen 2007) in the light
  program only (``encodings/relaxed_step.lp`` instead of ``exists_chain.lp``): a step's actions
  run in a fixed order and each needs its preconditions in the state the ones before it in the
  step left, so a walk or a drive-then-load is one step. The order
  (``exists_step.relaxed_order``) is domain-independent: each action's first level in the
  planning graph from the initial state, ties by ``step_order``. The levels stay the standard
  graph's (a restriction only); the term mutexes do not hold for such steps, so the whole graph
  keeps exists-steps, and the horizons one refutes are not the other's (``_State``); the bound
  holds for both (a plan of n actions has at most n steps in any semantics). Tasks with
  conditional effects keep ``exists_chain.lp``. The plan is its linearisation in that order,
  re-checked as a sequence (below). An option, not the default (``DEFAULT_SEMANTICS``).
* **Invariants** (``invariants=True``, off by default: ``INVARIANTS``). The light program
  states the task's at-most-one invariants
  (``gstl/planning/invariants.py``, ``encodings/invariants.lp``: sets of one PDDL predicate's
  terms no reachable state holds two of, proved by induction over the actions, so sound for
  every kind of step), as Madagascar does; they prune as the whole graph's mutexes do (sokoban
  task02, light program, relaxed: horizons 18 and 20 refuted in 1.4 and 1.6 s and 24 solved in
  8.6 s, against unknown after 100,000 conflicts without).
* **Decisions.** The light program decides with clasp's domain heuristic and
  ``encodings/inertia.lp``: a term true after step t is first assumed true before it (Rintanen's
  backward persistence; transport task04, horizons 10/12/16: 2759/1795/1788 conflicts instead of
  5654/22287/37628). Not on the whole graph (sokoban task02, horizon 44: 7718 conflicts instead
  of 77). ``inertia=False`` switches it off.
* **The whole graph starts when its base fits.** Its base grounds the exists-step conflicts of
  every pair of actions at once (transport task07: 12-28 s); it is set up at the first slice
  it is predicted to fit in (``_base_ratio``, in ticks), so the light program never waits for
  it.
* **Greedy best-first search, a third member** (``greedy=True``, ``GREEDY``;
  ``gstl/planning/greedy.py``: h^FF, preferred operators, deferred evaluation, as LAMA's first
  iteration). A SAT planner must ground and refute horizons up to a plan's; sokoban's and
  transport's plans are long and their graphs large, so both programs exhaust the limit there,
  while the greedy search alone solved the first ten tasks of every shared domain (11 s at most,
  sokoban task08). It runs first in every round, for as many ticks as each program
  (``GREEDY_UNIT_TICKS`` a unit of its work), until its first plan, which is re-checked and
  shortened like the solver's and sets the bound the programs then shorten it from. Its search
  is complete, so running out of states proves that no plan exists. It models the theory only
  (STRIPS with conditional effects): where the program has more (extra encodings, the task's
  whole-plan conditions, other encodings, feedback) it stays off (``greedy_sound``).
* **Then shorter.** After a plan of n actions, ``bound`` asks for at most n-1 and the search
  goes on, from the plan's horizon up to n-1 (a plan of n-1 actions has at most n-1 steps, so
  refuting that horizon proves the last plan optimal).
* **Action elimination** (Nakhost and Müller 2010): every plan the solver returns is shortened
  by dropping an action together with the later actions that can no longer run, as long as the
  goals still hold at the end, until no action can go.
* **Every plan is re-checked** by ``gstl.planning.validation.simulate_steps`` (the validator's
  state simulation, independent of the encodings), one action after the other: the solver's
  linearisation, then the shortened plan, before it is reported.

**The work, not the clock** (``schedule="work"``, the default). Which program runs, when a horizon
opens and when the whole graph starts depend on ticks (the constants below): the ground atoms of
each level (``len(symbolic_atoms)``), each weighted for the whole graph while it grows, and for
each solve its conflicts times clasp's variables up to the horizon, plus the atoms clasp takes in.
A slice ends between solves, never inside one. So the same task and settings give the same plans,
in the same order, on any machine and under any load (with one thread: clasp's parallel portfolio
is not deterministic); only ``time_limit`` reads the clock, as a cut-off (when the plans come, and
how many within the limit, still depend on the machine). The ticks only approximate seconds (per
atom, levels of the whole graph cost 3-10 us over the shared domains). ``schedule="clock"`` is the
old scheme: the same rules on measured seconds (slices of ``SLICE`` seconds, solves cut at the
slice's end), load-dependent.
"""

from __future__ import annotations

import copy
import itertools
import math
import os
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import clingo

from gstl.errors import GstlError
from gstl.planning.exists_step import relaxed_order
from gstl.planning.greedy import GreedySearch
from gstl.planning.heuristics import GoalSupport
from gstl.planning.invariants import at_most_one_groups, invariant_facts
from gstl.planning.proposer import Proposer, _name, _Search, _symbol_text
from gstl.planning.simulator import State, apply_step
from gstl.planning.validation import simulate_steps
from gstl.planning.work import CONFLICT_TICKS, conflict_ticks
from gstl.resources import encodings_dir
from gstl.theory import DomainTheory, Problem

#: Conflicts per solve in the first round; doubled after every round that opens no horizon.
FIRST_CONFLICTS = 1000
#: Horizons grow by this factor (Madagascar's geometric schedule).
GROWTH = math.sqrt(2)
#: The schedule counts work, not seconds (so the same task and settings give the same plans on
#: any machine, up to the time limit): one unit ("tick") is grounding one atom of a level of
#: the program without term mutexes, about 5 us here. Measured (seconds per atom / conflict,
#: transport04, sokoban02, gripper09, satellite08; the light program's levels 5-12 us an atom,
#: its base 4 us) the other costs in ticks are below.
#: An atom of a level of the whole graph while it still grows: its term mutexes join pairs of
#: supporters for each candidate pair of terms, far more work than the atoms it outputs (45-90
#: us an atom on transport, gripper, satellite; sokoban 20 us).
WHOLE_ATOM_TICKS = 2
#: One clasp conflict costs gstl.planning.work.CONFLICT_TICKS per thousand variables.
#: Ticks of the first slice of each program (about 1 s of the light program's work here); each
#: round doubles it.
SLICE_TICKS = 200_000
#: Seconds of the first time slice of each program in the "clock" schedule; each round doubles.
SLICE = 1.0
#: What the schedule counts: "clock" (measured seconds: the plans found depend on the
#: machine's speed and load) or "work" (ticks: deterministic, but see WHOLE_ATOM_TICKS).
SCHEDULES = ("clock", "work")
#: The steps of the satisficing search (Satisficer's ``semantics``): "relaxed" is exists-steps
#: for the whole graph and relaxed exists-steps (encodings/relaxed_step.lp) for the light one.
SATISFICING_SEMANTICS = ("exists", "forall", "relaxed")
#: The light program states at-most-one invariants (gstl/planning/invariants.py). Off by
#: default: with exists-steps, sokoban got worse (bench_pddl, 30 s, same run: 3/10 against
#: main's 5/10; task01 first plan 6.6 s against 15.7 s, but task05 and task06 lost), though the
#: light program alone gains (sokoban task02, relaxed: horizons 18/20 refuted in 1.4/1.6 s,
#: 24 solved in 8.6 s, against unknown after 100,000 conflicts each without).
INVARIANTS = False
#: The default of SATISFICING_SEMANTICS (Satisficer, Proposer(satisficing=True), the CLI).
#: Not "relaxed": its first plans come sooner (bench_pddl, same run: transport 7/10 against 6/10,
#: first plans 0.60x; gripper06-10 0.1-0.3x) but the plans it then shortens stay long (miconic
#: task09, 20 s: 43 actions against 31, task10 40 against 33; the bound is hard to meet when a
#: step may hold a whole trip of the lift), and a domain may not get worse.
DEFAULT_SEMANTICS = "exists"
#: Grounding one pair of actions in exists_step.lp's base, against reading and grounding one
#: fact of the task: the prediction of the whole graph's base (Satisficer._base_ratio), measured
#: (predicted / grounded seconds: transport04 1.2/0.7, transport07 13/12, sokoban05 1.6/0.9,
#: satellite08 0.5/0.3, rovers08 0.1/0.1; an over-estimate only starts it one slice later).
PAIR_COST = 0.25
#: One unit of the greedy search's work (gstl/planning/greedy.py: h^add's edges and arrays, the
#: successor tests) in ticks: 0.10-0.22 us a unit, median about 0.15 (the tasks it took more
#: than 0.1 s on: sokoban task04-10, transport task06-10, gripper task10, satellite task08-10,
#: rovers task09-10), against about 5 us a tick.
GREEDY_UNIT_TICKS = 0.03
#: The same in seconds, for the "clock" schedule.
GREEDY_UNIT_SECONDS = 0.15e-6
#: The greedy search (greedy.GreedySearch) runs as a third member of the portfolio, first in
#: every round, until its first plan. On by default: bench_pddl, first 10 tasks, against main
#: in the same run (machine at load 4-5): coverage sokoban 8/10 against 2/10 and transport
#: 10/10 against 6/10 (60 s), 10/10 for both on the other eight domains (15 s); first plan
#: 0.02-0.98x main's (geometric means per domain); best length over the optimal no worse per
#: domain (satellite mean 1.03 against 1.05; one task longer, satellite07 23 against 21).
GREEDY = True


@dataclass(frozen=True)
class SatisficingPlan:
    """One plan of the anytime search: the sequence to run (validated), when it was found
    (seconds since the search started), the horizon of the solver's plan it came from and that
    plan's length before action elimination. Whether the last one is optimal is the search's
    business (``Satisficer.proved_optimal``), never assumed."""

    actions: tuple[str, ...]
    seconds: float
    horizon: int
    solver_length: int
    #: who found it: "solver" (a clingo program) or "greedy" (greedy.GreedySearch, whose
    #: sequential plan has as many steps as actions)
    source: str = "solver"

    @property
    def length(self) -> int:
        return len(self.actions)

    def to_json(self) -> dict:
        return {"length": self.length, "seconds": round(self.seconds, 3),
                "horizon": self.horizon, "solver_length": self.solver_length,
                "source": self.source, "actions": list(self.actions)}


def next_horizon(h: int) -> int:
    """The horizon after ``h`` in the geometric schedule (at least one more)."""
    return max(h + 1, round(h * GROWTH))


def chain_facts(theory: DomainTheory, order: dict[str, int], ends: bool = False) -> str:
    """``chain_next(T, X, Y)`` for ``encodings/exists_chain.lp``: for each term, the actions
    that need, may add or may delete it, in ``order`` (the exists-step order), each with the
    next one; with ``ends`` also ``chain_first(T, X)`` and ``chain_last(T, X)``
    (``encodings/relaxed_step.lp``)."""
    touching: dict[str, list[str]] = {}
    for action in theory.actions.values():
        for term in action.pre | action.may_add | action.may_delete:
            touching.setdefault(term, []).append(action.name)
    lines = []
    for term in sorted(touching):
        chain = sorted(touching[term], key=lambda n: (order[n], n))
        q = _symbol_text(term)
        lines += [f"chain_next({q}, {_symbol_text(x)}, {_symbol_text(y)})."
                  for x, y in itertools.pairwise(chain)]
        if ends:
            lines += [f"chain_first({q}, {_symbol_text(chain[0])}).",
                      f"chain_last({q}, {_symbol_text(chain[-1])})."]
    return "\n".join(lines) + ("\n" if lines else "")


def eliminate(theory: DomainTheory, problem: Problem, actions: Sequence[str]) -> tuple[str, ...]:
    """Greedy action elimination: drop action i and every later action that can no longer run,
    keep the result when the goals still hold at the end; repeat until nothing can go. The
    input must be a valid sequential plan; so is the output (every kept action runs)."""
    plan = list(actions)
    changed = True
    while changed:
        changed = False
        states = _states(theory, problem, plan)
        i = 0
        while i < len(plan):
            trial = _without(theory, problem, plan, i, states[i])
            if trial is None:
                i += 1
                continue
            plan, changed = trial, True
            states = _states(theory, problem, plan)
    return tuple(plan)


def _states(theory: DomainTheory, problem: Problem, plan: Sequence[str]) -> list[State]:
    states = [frozenset(problem.init)]
    for name in plan:
        states.append(apply_step(theory, states[-1], [name]))
    return states


def _without(theory: DomainTheory, problem: Problem, plan: list[str], i: int,
             before: State) -> list[str] | None:
    state, kept = before, plan[:i]
    for name in plan[i + 1:]:
        if theory.actions[name].pre <= state:
            state = apply_step(theory, state, [name])
            kept.append(name)
    return kept if problem.goal <= state else None


class Satisficer:
    """The anytime search (module docstring). ``plans()`` yields each better plan as it is
    found; ``run()`` returns them all, the best last. Not optimal.

        s = Satisficer(theory, problem, time_limit=60)
        for plan in s.plans():
            print(plan.length, plan.seconds)

    ``semantics`` is "exists" (``DEFAULT_SEMANTICS``), "relaxed" (relaxed exists-steps in the
    light program, exists-steps in the whole graph) or "forall" (GRAPHPLAN's steps, more
    horizons); ``invariants`` states the at-most-one invariants in the light program;
    ``max_horizon`` caps the steps of the solver's plans (not the plan length); ``schedule``
    is "work" (default: deterministic) or "clock" (measured seconds, as before); ``clock`` is
    read for the time limit (and, with "clock", for the schedule).
    """

    def __init__(self, theory: DomainTheory | str | os.PathLike[str],
                 problem: Problem | str | os.PathLike[str], *, time_limit: float = 60.0,
                 max_horizon: int = 200, semantics: str = DEFAULT_SEMANTICS, threads: int = 1,
                 trust: bool = False, extra_encodings: Sequence[str | os.PathLike[str]] = (),
                 first_conflicts: int = FIRST_CONFLICTS, chain: bool = True,
                 heuristic: bool = False, inertia: bool = True, light_after: bool = True,
                 invariants: bool = INVARIANTS, greedy: bool = GREEDY,
                 clock: Callable[[], float] = time.monotonic, schedule: str = "work",
                 _proposer: Proposer | None = None) -> None:
        if not time_limit > 0:  # nan too
            raise GstlError(f"the time limit must be more than 0 seconds, found {time_limit}")
        if schedule not in SCHEDULES:
            raise GstlError(f"the schedule is one of {', '.join(SCHEDULES)}, found {schedule!r}")
        if first_conflicts < 1:
            raise GstlError(f"the conflict limit must be at least 1, found {first_conflicts}")
        if semantics not in SATISFICING_SEMANTICS:
            raise GstlError(f"the satisficing semantics is one of "
                            f"{', '.join(SATISFICING_SEMANTICS)}, found {semantics!r}")
        #: the light program's steps: "relaxed" (relaxed_step.lp) where no action has
        #: conditional effects; the whole graph and the rest keep exists-steps
        self.semantics = semantics
        #: the program to solve (``Proposer(satisficing=True)`` passes itself: set up once)
        self.proposer = _proposer or Proposer(theory, problem, max_horizon=max_horizon,
                                              extra_encodings=extra_encodings, trust=trust,
                                              threads=threads,
                                              semantics="exists" if semantics == "relaxed"
                                              else semantics)
        self.theory, self.problem = self.proposer.theory, self.proposer.problem
        self.relaxed = (semantics == "relaxed" and self.proposer.step_order is not None
                        and not any(a.conditional for a in self.theory.actions.values()))
        self.time_limit = time_limit
        self.max_horizon = max_horizon
        self.first_conflicts = first_conflicts
        #: exists-steps in the chain encoding (exists_chain.lp) rather than action pairs
        self.chain = chain
        #: decisions by Rintanen's planning heuristic (heuristics.GoalSupport)
        self.heuristic = heuristic
        #: clasp's domain heuristic with encodings/inertia.lp (true terms persist backwards)
        self.inertia = inertia
        #: the program without term mutexes states the at-most-one invariants (invariants.lp)
        self.invariants = invariants
        #: the program without term mutexes goes on after the first plan (with the bound)
        self.light_after = light_after
        #: greedy best-first search in the driver (greedy.GreedySearch) as a third member:
        #: only where the program is the task's theory alone (``greedy_sound``)
        self.greedy = greedy and self.greedy_sound()
        #: the greedy search of the last ``plans()`` (None: off)
        self.greedy_search: GreedySearch | None = None
        self.clock = clock
        #: what the slices and the horizons' opening count (SCHEDULES): "work" is
        #: deterministic (the same plans on any machine, up to the time limit)
        self.schedule = schedule
        #: set after a search: why it stopped ("time limit", "optimal", "no plan", "max horizon")
        self.stopped: str | None = None
        #: True once the search has refuted every plan shorter than its last one
        self.proved_optimal = False
        self._runs: list[_Run | None] = []

    def greedy_sound(self) -> bool:
        """Does every plan of the task's theory satisfy the proposer's program? The greedy
        search models the STRIPS theory with conditional effects only; extra encodings
        (``--encoding``, the task's whole-plan conditions of ``task.lp``), encodings of another
        folder, and feedback may rule plans out, and then the search stays off (its plans
        could break them; it would also prove "no plan" wrongly). Agents only forbid parallel
        steps, and symmetry breaking only orders the solver's plans: neither bans a
        sequential plan."""
        p = self.proposer
        return (not p.extra_encodings and not p._forbidden and not p._nogoods
                and all(e.parent == encodings_dir() for e in p.encodings))

    @property
    def work(self) -> list[float]:
        """Ticks of work of each program set up so far (light, then whole graph): the "work"
        schedule's measure, the same on any machine."""
        return [run.ticks for run in self._runs if run is not None]

    def run(self) -> list[SatisficingPlan]:
        return list(self.plans())

    def best(self) -> SatisficingPlan | None:
        found = self.run()
        return found[-1] if found else None

    # ---- the search

    def plans(self) -> Iterator[SatisficingPlan]:
        start = self.clock()
        self._deadline = start + self.time_limit
        state = _State()
        # Two programs, sliced by work (slices of SLICE_TICKS, doubled each round, each): the
        # graph without term mutexes (cheap levels) and the whole graph (its mutexes prune the
        # search and refute horizons, so the bound bites). The first plan from either; after it
        # the light one stops (first_only) or goes on (light_after) with the bound.
        # The whole graph's program is set up at its first slice, and only once its base
        # (the exists-step conflicts of every pair of actions, grounded at once and beyond
        # interruption) is predicted to fit in that slice (base_cost: transport task07's took
        # 28 s before the light program could start). Only the time limit reads the clock.
        light = self._program(mutexes=False)
        timed = self.schedule == "clock"
        runs: list[_Run | None] = [
            _Run(light, self._deadline, self.clock, self.heuristic, self.inertia, timed=timed),
            None]
        self._runs = runs
        stages: list[Iterator[SatisficingPlan | None] | None] = [
            self._stage(runs[0], state, start, first_only=not self.light_after), None]
        ratio = self._base_ratio()
        base_cost = runs[0].base_cost * ratio
        base_seconds = runs[0].base_seconds * ratio      # for the time limit
        alive = [True, True]
        length = SLICE if timed else float(SLICE_TICKS)
        greedy = self.greedy_search = (GreedySearch(self.theory, self.problem) if self.greedy
                                       else None)
        while self.clock() < self._deadline and any(alive):
            if greedy is not None and greedy.plan is None and self.greedy_sound():
                # the third member: its slice first in each round, until its first plan (and
                # while no feedback given meanwhile rules plans out: greedy_sound)
                began = self.clock()
                end = min(self._deadline, began + length) if timed else self._deadline
                greedy.run(math.inf if timed else length / GREEDY_UNIT_TICKS,
                           stop=lambda end=end: self.clock() >= end)
                if greedy.exhausted:
                    self.stopped = "no plan"        # complete: no plan exists at all
                    return
                if greedy.plan is not None:
                    found = self._report(greedy.plan, len(greedy.plan), start, "greedy")
                    if state.bound is None or found.length <= state.bound:
                        state.bound = found.length - 1
                        yield found
            for k in (0, 1):
                if not alive[k]:
                    continue
                if runs[k] is None:
                    if alive[0] and (base_cost > length
                                     or self.clock() + base_seconds >= self._deadline):
                        continue     # its base would not fit in this slice: the next, longer
                    runs[k] = _Run(self._program(mutexes=True), self._deadline, self.clock,
                                   self.heuristic, atom_ticks=WHOLE_ATOM_TICKS, timed=timed)
                    runs[k].ticks = base_cost
                    stages[k] = self._stage(runs[k], state, start, first_only=False)
                runs[k].slice_end = runs[k].work + length
                for item in stages[k]:
                    if item is None:          # paused at the end of its slice
                        break
                    yield item
                else:
                    alive[k] = False
                    if self.stopped is not None:   # a proof or a limit: both programs agree
                        return
            length *= 2
        self.stopped = self.stopped or "time limit"

    def _base_ratio(self) -> float:
        """How much larger the whole graph's base is than the light program's: with exists-steps
        exists_step.lp grounds a conflict for every ordered pair of actions sharing a term (one
        deleting what the other needs or adds), the light program only the facts; both counted
        here per term, as the grounder joins them. 1 for forall-steps (no pairs in the base)."""
        if self.proposer.step_order is None:
            return 1.0
        pre: dict[str, int] = {}
        add: dict[str, int] = {}
        delete: dict[str, int] = {}
        facts = 0
        for action in self.theory.actions.values():
            facts += 1 + len(action.pre) + len(action.may_add) + len(action.may_delete)
            for term in action.pre:
                pre[term] = pre.get(term, 0) + 1
            for term in action.may_add:
                add[term] = add.get(term, 0) + 1
            for term in action.may_delete:
                delete[term] = delete.get(term, 0) + 1
        pairs = sum(n * (pre.get(t, 0) + add.get(t, 0)) for t, n in delete.items())
        return (facts + PAIR_COST * pairs) / max(facts, 1)

    def _program(self, mutexes: bool) -> Proposer:
        """The proposer's program, with or without the term mutexes (mutex.lp). Without them,
        exists-steps come in the chain encoding (``exists_chain.lp``: no pair of actions is
        grounded; transport task04, level 7: 0.2 s instead of 7 s) unless ``chain`` is off.
        With them the pairs stay (``exists_step.lp``): the term mutexes examine pairs of
        supporters, and deciding their conflicts only for those pairs was measured no faster
        (transport task03, the same mutexes)."""
        program = copy.copy(self.proposer)
        encodings = [e for e in self.proposer.encodings if mutexes or e.stem != "mutex"]
        facts = self.proposer._facts
        if not mutexes and self.invariants:
            groups = at_most_one_groups(self.theory, self.problem)
            if groups:
                encodings.append(encodings_dir() / "invariants.lp")
                facts += invariant_facts(groups, _symbol_text)
        if self.relaxed and not mutexes:
            program.step_order = relaxed_order(self.theory, self.problem.init,
                                               self.proposer.step_order)
            encodings = [e.with_stem("relaxed_step") if e.stem == "exists_step" else e
                         for e in encodings]
            facts += chain_facts(self.theory, program.step_order, ends=True)
        elif self.proposer.step_order is not None and self.chain and not mutexes:
            encodings = [e.with_stem("exists_chain") if e.stem == "exists_step" else e
                         for e in encodings]
            facts += chain_facts(self.theory, self.proposer.step_order)
        program._facts = facts
        program.encodings = tuple(encodings)
        return program

    def _stage(self, run: _Run, state: _State, start: float,
               first_only: bool) -> Iterator[SatisficingPlan | None]:
        """Solve horizons on one grounding (the module docstring) until the time limit, a
        proof, or (``first_only``) the first plan. Yields each plan, and None when its slice
        (``run.slice_end``, in the run's work) is over: it resumes where it was. ``state`` is
        shared with the other program: the bound and the horizons refuted hold whatever the
        program (it is sound)."""
        while True:
            lower = run.first_ready()
            if lower is not None:
                break
            if run.why != "time limit" or self.clock() >= self._deadline:
                self.stopped = run.why
                return
            yield None
        bound: int | None = None
        key = run.closed_key     # the horizons refuted hold for programs of one semantics
        closed = max(getattr(state, key), lower - 1)   # every horizon up to here refuted
        active: list[int] = []
        upcoming = closed + 1
        conflicts = self.first_conflicts
        grounding = solving = 0.0    # work: the last horizon's grounding, solving since
        while True:
            if self.clock() >= self._deadline:
                self.stopped = "time limit"
                return
            if run.work >= run.slice_end:
                yield None
                continue
            closed = max(closed, getattr(state, key))
            active = [k for k in active if k > closed]
            # the other program may have refuted horizons past this one's next: open beyond them
            # (else no horizon is left to open and the search would stop, "max horizon")
            upcoming = max(upcoming, closed + 1)
            if state.bound is not None and (bound is None or state.bound < bound):
                if first_only:
                    return                       # the other program found the first plan
                bound = state.bound              # shorter plans: from the last plan's horizon
                run.set_bound(bound)
                active = [k for k in active if k <= bound]
                h = state.horizon if state.horizon is not None else closed + 1
                if closed < h <= bound and h not in active:
                    active.append(h)
                upcoming = max(upcoming, next_horizon(max(active, default=h)), closed + 1)
            limit = self.max_horizon if bound is None else min(self.max_horizon, bound)
            opened = False
            top = max(active, default=closed)
            if upcoming > limit and top < limit:
                upcoming = limit        # the largest horizon holds every smaller one
            if closed < upcoming <= limit and (not active or solving >= grounding):
                active.append(upcoming)
                began = run.work
                run.ground_to(upcoming)
                grounding, solving = run.work - began, 0.0
                upcoming = next_horizon(upcoming)
                opened = True
            if not active:
                self.proved_optimal = bound is not None and closed >= bound
                self.stopped = "optimal" if self.proved_optimal else "max horizon"
                return
            paused = False
            for h in sorted(active):
                began = run.work
                outcome, plan = run.solve(h, conflicts)
                solving += run.work - began
                if outcome == "later":
                    yield None                   # the rest of the slice could not ground it
                    paused = True
                    break
                if outcome == "timeout":
                    paused = True
                    break
                if outcome == "unsat":
                    closed = max(closed, h)
                    setattr(state, key, closed)
                    active = [k for k in active if k > h]
                    continue
                if outcome == "sat":
                    found = self._report(plan, h, start)
                    state.bound, state.horizon = found.length - 1, h
                    yield found
                    if first_only:
                        return
                    break
            else:
                if not opened:
                    conflicts *= 2
            if paused:
                continue

    def _report(self, sequence: tuple[str, ...], horizon: int, start: float,
                source: str = "solver") -> SatisficingPlan:
        # the solver's plan as the sequence it stands for (its linearisation: exact for every
        # semantics, relaxed steps included), then the shortened one
        self._recheck(sequence, "the solver's plan")
        shorter = eliminate(self.theory, self.problem, sequence)
        self._recheck(shorter, "the shortened plan")
        return SatisficingPlan(shorter, self.clock() - start, horizon, len(sequence), source)

    def _recheck(self, sequence: Sequence[str], what: str) -> None:
        """The validator's state simulation, one action after the other (independent of the
        encodings): any failure is a bug, never a plan to report."""
        _, failures = simulate_steps(self.theory, self.problem, [[a] for a in sequence])
        if failures:
            raise RuntimeError(f"internal error: {what} failed its re-check: "
                               + "; ".join(f.text() for f in failures[:3]))


@dataclass
class _State:
    """What one stage hands the next: the action bound, the horizons refuted, the last plan's
    horizon. The bound holds whatever the program; the horizons refuted only for programs of
    the same steps (``closed``: exists- or forall-steps, with or without term mutexes;
    ``closed_relaxed``: relaxed exists-steps, whose other order admits other steps)."""

    bound: int | None = None
    closed: int = -1
    closed_relaxed: int = -1
    horizon: int | None = None


class _Run:
    """One grounding of the proposer's program plus ``satisficing.lp``, horizons solved in any
    order (the module docstring)."""

    def __init__(self, proposer: Proposer, deadline: float, clock: Callable[[], float],
                 heuristic: bool = False, inertia: bool = False, atom_ticks: float = 1,
                 timed: bool = False) -> None:
        self.p = proposer
        #: where the horizons this program refutes are kept (_State): relaxed steps apart
        self.closed_key = ("closed_relaxed" if any(e.stem == "relaxed_step"
                                                   for e in proposer.encodings) else "closed")
        #: the time limit (clock seconds)
        self.deadline, self.clock = deadline, clock
        #: the work is measured in seconds (schedule "clock") rather than ticks ("work")
        self.timed = timed
        #: ticks of work done (module constants): the "work" schedule's measure
        self.ticks = 0.0
        #: the end of the current slice, in the measure of ``work`` (Satisficer.plans sets it)
        self.slice_end = math.inf
        #: ticks per atom of a level while the graph grows (1 after it levels off)
        self.atom_ticks = atom_ticks
        self.search = _Search(proposer)
        began = clock()
        self.ctl = self.search._control()
        #: seconds to set up the control and ground its base (for the time limit only)
        self.base_seconds = clock() - began
        self.atoms = len(self.ctl.symbolic_atoms)
        #: the atoms after each level (index: the level); the base's are facts to clasp
        self.level_atoms = [self.atoms]
        #: the base's work: one tick an atom, or its seconds (the prediction of the whole
        #: graph's: times _base_ratio)
        self.base_cost = self.base_seconds if timed else float(self.atoms)
        self.loaded = self.atoms    # atoms handed to clasp (by a solve) so far
        self.search.ctl = self.ctl
        path = encodings_dir() / "satisficing.lp"
        self.ctl.load(str(path))
        if inertia:
            self.ctl.load(str(encodings_dir() / "inertia.lp"))
            self.ctl.configuration.solver.heuristic = "Domain"
        self.ctl.configuration.solve.models = "1"
        self.goal_support: GoalSupport | None = None
        if heuristic:
            self.goal_support = GoalSupport(proposer.theory, proposer.problem)
            self.ctl.register_propagator(self.goal_support)
        self.grounded = 0
        self.level_cost = 0.0       # the work of the last level (ticks or seconds)
        self.before_cost = 0.0      # and of the one before
        self.level_seconds = 0.0    # how long the last level took (for the time limit)
        self.before_seconds = 0.0   # and the one before
        self.why = "no plan"        # why first_ready found no horizon
        self.bound: int | None = None
        self.bound_parts = 0
        switches = ["any_plan", "empty_steps"]
        if proposer.symmetry:
            switches.append("break_symmetry")
        for name in switches:
            self.ctl.assign_external(clingo.Function(name), True)

    def _level(self) -> None:
        began = self.clock()
        grown = self.grounded == 0 or not self.search._fact("level_off", self.grounded)
        self.grounded += 1
        self.search._level(self.ctl, self.grounded)
        self.search.horizon = self.grounded
        if self.goal_support is not None:
            self.goal_support.stale = True
        atoms = len(self.ctl.symbolic_atoms)
        # a level after the graph levelled off copies the last one: no new pairs to join
        ticks = (atoms - self.atoms) * (self.atom_ticks if grown else 1)
        self.atoms = atoms
        self.level_atoms.append(atoms)
        self.ticks += ticks
        self.before_seconds, self.level_seconds = self.level_seconds, self.clock() - began
        self.before_cost, self.level_cost = (self.level_cost,
                                             self.level_seconds if self.timed else ticks)

    @property
    def work(self) -> float:
        """The schedule's measure: the clock (schedule "clock") or the ticks ("work")."""
        return self.clock() if self.timed else self.ticks

    def _room(self) -> bool:
        """Is there room for one more level in the slice? Grounding cannot be interrupted, and
        levels only grow, so one is begun only when it would fit in the slice if it grew as the
        last one did (its ticks times the last ratio, at least 1: transport's levels with term
        mutexes take 1, 8, 48 s). The time limit likewise, in seconds (the only clock read),
        with the larger of the two growths: the whole graph's seconds grow faster than its
        atoms (transport task07, levels 3-5: 0.7, 7.2, 50 s, so a level begun at 57 s of a
        90 s limit ended at 107 s)."""
        def growth(last: float, before: float, small: float) -> float:
            return max(1.0, last / before if before > small else 1.0)

        small = 0.05                  # seconds too short to measure a growth
        work = growth(self.level_cost, self.before_cost, small if self.timed else 0.0)
        seconds = max(work, growth(self.level_seconds, self.before_seconds, small))
        return (self.work + self.level_cost * work < self.slice_end
                and self.clock() + self.level_seconds * seconds < self.deadline)

    def first_ready(self) -> int | None:
        """The first horizon where the goals appear (and the counting bound allows them); None
        when the graph levels off before, or the maximum horizon comes first."""
        while self.grounded < self.p.max_horizon and self._room():
            if self.search._fact("goals_ready", self.grounded):
                return self.grounded
            if (self.grounded > 0 and self.search._fact("level_off", self.grounded)
                    and not self.search._fact("goals_nonmutex", self.grounded)):
                # (the counting bound still grows with the horizon: not a reason to stop)
                self.why = "no plan"
                return None
            self._level()
        if self.search._fact("goals_ready", self.grounded):
            return self.grounded
        self.why = "max horizon" if self.grounded >= self.p.max_horizon else "time limit"
        return None

    def ground_to(self, h: int) -> None:
        added = self.grounded < h
        while self.grounded < h and self._room():
            self._level()
        if added and self.bound is not None:
            self._ground_bound()

    def set_bound(self, n: int) -> None:
        self.bound = n
        self._ground_bound()

    def _ground_bound(self) -> None:
        self.bound_parts += 1
        if self.goal_support is not None:
            self.goal_support.stale = True
        self.search._ground(self.ctl, [("bound", [clingo.Number(self.bound_parts),
                                                  clingo.Number(self.bound)])])

    def solve(self, h: int, conflicts: int) -> tuple[str, tuple[str, ...]]:
        """Solve horizon ``h`` for at most ``conflicts`` conflicts: "sat" with the linearised
        plan, "unsat", "unknown" (the limit), "timeout" (the time limit, or the slice of the
        "clock" schedule), or "later" (its levels do not fit in the slice). In the "work"
        schedule only the time limit interrupts a solve: a slice ends between solves, so the
        work done, and what is found, does not depend on the machine's speed."""
        self.ground_to(h)
        # schedule "clock": a solve also ends with its slice (it is resumed by the next one)
        remaining = (min(self.deadline, self.slice_end) if self.timed
                     else self.deadline) - self.clock()
        if remaining <= 0:
            return "timeout", ()
        if h > self.grounded:
            return "later", ()        # its levels do not fit in this slice
        for k in range(0, self.grounded + 1):
            self.ctl.assign_external(clingo.Function("query", [clingo.Number(k)]), k == h)
            if k >= 1:
                self.ctl.assign_external(clingo.Function("cut", [clingo.Number(k)]), k > h)
        self.ctl.configuration.solve.solve_limit = str(conflicts)
        if self.goal_support is not None:
            self.goal_support.horizon = h
        found: list[frozenset[clingo.Symbol]] = []

        def on_model(model: clingo.Model) -> None:
            found.append(frozenset(s for s in model.symbols(shown=True) if s.name == "do"))

        with self.ctl.solve(on_model=on_model, async_=True) as handle:
            if not handle.wait(remaining):
                handle.cancel()
                handle.get()
                return "timeout", ()
            result = handle.get()
        self._charge(h)
        if found:
            return "sat", self._sequence(found[0], h)
        if result.unsatisfiable:
            return "unsat", ()
        return "unknown", ()

    def _charge(self, h: int) -> None:
        """The work of the last solve: its conflicts, each on the variables of the levels up to
        ``h`` (clasp's, shared out among the levels by their atoms), and the atoms clasp took
        in since the last solve."""
        stats = self.ctl.statistics
        conflicts = stats["solving"]["solvers"]["conflicts"]
        variables = stats["problem"]["generator"]["vars"]
        base = self.level_atoms[0]
        share = ((self.level_atoms[h] - base) / (self.atoms - base) if self.atoms > base
                 else 1.0)
        self.ticks += (conflict_ticks(conflicts, variables) * share
                       + self.atoms - self.loaded)
        self.loaded = self.atoms

    def _sequence(self, atoms: frozenset[clingo.Symbol], h: int) -> tuple[str, ...]:
        steps: list[list[str]] = [[] for _ in range(h)]
        for sym in atoms:
            k = sym.arguments[1].number
            if k <= h:
                steps[k - 1].append(_name(sym.arguments[0]))
        #: the last plan's steps as the solver chose them (for tests and inspection)
        self.steps = [sorted(step) for step in steps]
        order = self.p.step_order
        if order is None:       # forall-steps: any order of a step runs
            return tuple(a for step in steps for a in sorted(step))
        return tuple(a for step in steps for a in sorted(step, key=lambda n: (order[n], n)))


__all__ = ["CONFLICT_TICKS", "DEFAULT_SEMANTICS", "FIRST_CONFLICTS", "GREEDY",
           "GREEDY_UNIT_SECONDS", "GREEDY_UNIT_TICKS", "GROWTH", "PAIR_COST",
           "SATISFICING_SEMANTICS", "SCHEDULES", "SLICE",
           "SLICE_TICKS", "WHOLE_ATOM_TICKS", "SatisficingPlan", "Satisficer", "eliminate",
           "next_horizon"]
