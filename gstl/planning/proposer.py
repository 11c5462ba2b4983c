"""The proposer (Section 6.2.1): planning-graph expansion and backward extraction in clingo.

The logic lives in ``encodings/*.lp``; this driver only grounds, solves and adds program parts,
in clingo's incremental style: ``base``, then ``step(t)`` and ``check(t)`` for t = 1, 2, ... with
``#external query(t)`` switched on for the current horizon only. Horizons below the first plan
are first refuted with relevance off (``#external any_plan``) and, when the task has
interchangeable objects and nothing names them (no feedback, no extra encodings), with their
symmetry broken (``#external break_symmetry``). Feedback (a candidate to forbid, a partial nogood)
becomes facts in a fresh part plus an instance of ``forbid(p, h)`` or ``nogood(p)`` from
``feedback.lp``, so every later candidate respects it.

    p = Proposer(theory, problem)
    for cand in p.candidates():        # minimal horizon first, then larger ones
        ...
        p.forbid(cand)                 # or p.add_nogood([("a1", 1), ("a4", 2)])
    p.all_minimal()                    # every candidate at the minimal horizon
    p.explain()                        # why there is no plan, naming the terms
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo

from gstl.errors import GstlError
from gstl.planning import heuristics
from gstl.planning.bounds import h_max, lm_cut_landmarks
from gstl.planning.landmarks import landmarks as find_landmarks
from gstl.planning.structure import term_predicates
from gstl.planning.symmetry import ObjectSymmetry, object_symmetry
from gstl.planning.work import SEARCH_UNIT_TICKS, SEQUENTIAL_CONFLICT_TICKS, conflict_ticks
from gstl.resources import encodings_dir
from gstl.theory import (
    DomainTheory,
    Problem,
    check_clingo_text,
    clingo_error,
    effect_key,
    load,
    symbol_text,
)
from gstl.theory import planning_facts as theory_planning_facts
from gstl.theory import validate as theory_validate

#: The phases, in the order they are loaded: parallel plans (the paper's GRAPHPLAN), and
#: sequential plans, where ``sequential`` (one action per step) replaces ``action_mutex``.
PHASES = ("levels", "mutex", "action_mutex", "level_off", "frozen", "extraction", "symmetry",
          "feedback")
#: Sequential mode: conflicts before a horizon's search makes way for a parallel plan within the
#: action budget, and conflicts per solve of that parallel search (both deterministic limits).
SEQUENTIAL_CONFLICTS = 2000
PARALLEL_CONFLICTS = 2000
PARALLEL_HORIZONS = 3
SEQUENTIAL_PHASES = ("levels", "mutex", "level_off", "frozen", "extraction", "sequential",
                     "landmarks", "symmetry", "feedback")
#: Sequential mode, off by default: LM-cut's cuts as action landmarks (action_landmarks.lp).
#: Measured (CPU seconds, one run each): rovers task05 refutes h=18 in 10.5 s instead of over
#: 88 s, but satellite task06 takes over 60 s instead of 23.6 s (bench_pddl, 60 s limit:
#: 46 s against main's 21 s); a technique kept must not make a domain worse, so it is opt-in
#: (``_action_landmarks=True``).
ACTION_LANDMARKS = False
#: Off by default: levels past level-off copied from the level-off level (frozen.lp). The graph
#: and the plans are the same (tests/test_frozen_levels.py), and satellite task07 grounds its 21
#: levels in 2.8 s instead of 4.5 s, but the ground program's order changes and with it clasp's
#: search: gripper task04 took 15 s against main's 5.7 s (bench_pddl, three runs alike; CPU
#: alone 9.6 s against 3.3 s), so it is opt-in (``_freeze=True``).
FREEZE = False
#: Parallel plans with exists-step semantics (``semantics="exists"``): ``exists_step`` replaces
#: ``action_mutex``; candidates are ``gstl.planning.exists_step.ExistsStepCandidate``.
EXISTS_PHASES = ("levels", "mutex", "exists_step", "level_off", "extraction", "symmetry",
                 "feedback")
SEMANTICS = ("forall", "exists")
#: Sequential mode, opt-in (``search_bound=True``, ``gstl propose --search-bound``): the A*
#: bound (gstl/planning/search_bound.py) gets SEARCH_SHARE of the work of each solve of a
#: horizon the solver has not decided, before the next solve with twice the conflicts (so
#: neither starves: the solver finds plans the bound cannot, the search refutes horizons clasp
#: cannot; 1 = equal work). Off by default, by measurement (bench_pddl --tasks 10 --limit 60,
#: the same run against main, loaded): zenotravel 8/10 against 6/10 (task07 timeout -> 14.4 s,
#: task08 31.7 s in an earlier run -> 6.7 s), satellite, rovers, transport, sokoban 1-3 the
#: same coverage; but where the search decides nothing its share is lost: satellite task06
#: 16.7 -> 26.1 s, transport task03 31.5 -> 45.3 s, gripper task04 2.5 -> 4.7 s and task05
#: 11.3 -> 43.4 s; a domain may not get worse. (Stopping the search at a horizon after a slice
#: that left its bound as it was lost zenotravel task07 again.) Still off with LM-cut 1.1-2.9x
#: faster an expansion (issue 16, bounds.py ``_Explorer``; SEARCH_UNIT_TICKS 0.035): bench_pddl
#: --limit 60 against main in one run, heavily loaded (load 4-6 on 2 cores), coverage
#: gstl-main / gstl-seq / gstl-seq-search: zenotravel 6/6/8, satellite 6/6/6, rovers 4/4/4,
#: transport 2/2/2, sokoban 3/3/3, gripper 5/5/4 (task05 27.3 s / 35.1 s / timeout); geo-mean
#: time search/seq zenotravel 1.10, satellite 1.09 (task06 38.4 -> 46.4 s), rovers 0.89,
#: transport 0.89, sokoban 0.90, gripper 1.15: gripper got worse.
SEARCH_BOUND = False
SEARCH_SHARE = 1.0


@dataclass(frozen=True)
class Candidate:
    """A proposed plan: the actions of each parallel step, level 1 first."""

    steps: tuple[frozenset[str], ...]
    horizon: int

    def actions(self) -> tuple[str, ...]:
        """A linearisation in step order (names sorted inside a step)."""
        return tuple(a for step in self.steps for a in sorted(step))

    def __str__(self) -> str:
        return " ; ".join(" | ".join(sorted(step)) for step in self.steps) or "(empty plan)"


@dataclass(frozen=True)
class PlanningGraph:
    """The expanded graph up to ``horizon``, read back from the grounder's facts (for drawing)."""

    horizon: int
    terms: tuple[frozenset[str], ...]                    # term levels 0..horizon
    actions: tuple[frozenset[str], ...]                  # action levels 1..horizon (index 0 = 1)
    term_mutexes: tuple[frozenset[tuple[str, str]], ...]    # per term level, pairs (a, b), a < b
    action_mutexes: tuple[frozenset[tuple[str, str]], ...]  # per action level, pairs a < b
    theory: DomainTheory
    problem: Problem


# --------------------------------------------------------------------------- facts


def _symbol_text(name: str) -> str:
    """A term or action name as clingo text (the schema's one writer decides)."""
    return symbol_text(name)


def _name(sym: clingo.Symbol) -> str:
    return sym.string if sym.type == clingo.SymbolType.String else str(sym)


def planning_facts(theory: DomainTheory, problem: Problem) -> str:
    """The part of the fact schema the proposer reads, written by ``gstl.theory`` (the one
    writer of the schema)."""
    return theory_planning_facts(theory, problem)


def conditional_facts(theory: DomainTheory) -> str:
    """The conditional effects, normalised for the encodings (``levels.lp``): effect E of action
    A adds (deletes) T when every C of ``condition(E, C)`` holds, ``cond_effect(E, A, T, add)``.
    The schema's ``add_if(A, T, (c1, c2))`` has a tuple whose members a rule cannot list without
    knowing its length, so the driver writes one ``condition/2`` per member."""
    q = _symbol_text
    lines: list[str] = []
    number = 0
    for action in theory.actions.values():
        for effect in sorted(action.conditional, key=effect_key):
            number += 1
            kind = "add" if effect.positive else "del"
            lines.append(f"cond_effect({number}, {q(action.name)}, {q(effect.term)}, {kind}).")
            lines += [f"condition({number}, {q(c)})." for c in sorted(effect.condition)]
    return "\n".join(lines) + ("\n" if lines else "")


def cut_facts(families: Sequence[Sequence[frozenset[str]]]) -> str:
    """LM-cut's action landmarks for ``action_landmarks.lp``, one family per tie order:
    ``cut(F, I, A)`` (action A is in cut I of family F), ``cut_count(F, K)``."""
    q = _symbol_text
    lines = []
    for f, cuts in enumerate(families, start=1):
        lines += [f"cut({f}, {i}, {q(a)})." for i, cut in enumerate(cuts, start=1)
                  for a in sorted(cut)]
        lines.append(f"cut_count({f}, {len(cuts)}).")
    return "\n".join(lines) + "\n"


def validate(theory: DomainTheory, problem: Problem) -> None:
    """What ``theory.load`` checks, for theories built in Python (``gstl.theory.validate``)."""
    theory_validate(theory, problem)


# --------------------------------------------------------------------------- the driver


class Proposer:
    """Candidate plans for ``problem`` under ``theory``, minimal parallel horizon first.

    ``theory`` and ``problem`` may also be paths of fact files (read with ``theory.load``;
    ``trust`` lets them ``#include`` files inside their own folder, nothing more).
    ``extra_encodings`` are rule files loaded as they are (domain rules such as
    ``asp/table_setting/plate_first.lp``).
    ``sequential=True`` allows one action per step (``encodings/sequential.lp``): the
    minimal horizon is the optimal plan length, every shorter one refuted by the solver or
    below an admissible bound (h^max and LM-cut of the initial state; with
    ``search_bound=True`` also the A* bound of ``gstl/planning/search_bound.py`` on the
    horizons the solver leaves undecided, SEARCH_BOUND).
    ``symmetry=False`` never breaks object symmetry (``encodings/symmetry.lp``; it is off anyway
    with extra encodings). ``threads=N`` runs N clasp solvers in competition (each with its own
    configuration): faster on the hard horizons, but which candidate comes first may then vary
    from run to run. ``mode="regrounding"`` grounds from scratch at every horizon (the
    baseline of the benchmark); the default is multi-shot.
    ``satisficing=True`` (``time_limit`` seconds, default 60): ``candidates()`` yields the plans
    of the anytime search (``gstl.planning.satisficing.Satisficer``), each shorter than the one
    before and validated, as one-action steps; NOT optimal. Its semantics defaults to
    ``satisficing.DEFAULT_SEMANTICS`` ("exists"; "relaxed": relaxed exists-steps in its program
    without term mutexes).
    ``semantics="exists"`` (parallel mode only) lets a step hold actions that interfere in one
    order but not in a fixed order of all actions (``encodings/exists_step.lp``): far fewer
    steps; each candidate is then an ``ExistsStepCandidate`` whose ``actions()`` is the
    linearisation to run and check (its steps are not parallel in the simulator's sense, so the
    verifier's loop keeps the default ``"forall"``, GRAPHPLAN's mutexes).
    """

    def __init__(self, theory: DomainTheory | str | os.PathLike[str],
                 problem: Problem | str | os.PathLike[str], max_horizon: int = 20,
                 extra_encodings: Sequence[str | os.PathLike[str]] = (),
                 sequential: bool = False, trust: bool = False, *,
                 mode: str = "multishot", encodings: str | os.PathLike[str] | None = None,
                 symmetry: bool = True, threads: int = 1, semantics: str | None = None,
                 satisficing: bool = False, time_limit: float | None = None,
                 _budget: int | None = None, _conflicts: int | None = None,
                 _action_landmarks: bool = ACTION_LANDMARKS, _freeze: bool = FREEZE,
                 search_bound: bool = SEARCH_BOUND, _search_share: float = SEARCH_SHARE
                 ) -> None:
        if not isinstance(theory, DomainTheory) or not isinstance(problem, Problem):
            if isinstance(theory, DomainTheory) or isinstance(problem, Problem):
                raise TypeError("pass theory and problem both as objects or both as paths")
            theory, problem = load(theory, problem, trust=trust)
        validate(theory, problem)
        if max_horizon < 0:
            raise GstlError(f"the maximum horizon must be at least 0, found {max_horizon}")
        if threads < 1:
            raise GstlError(f"the number of threads must be at least 1, found {threads}")
        if mode not in ("multishot", "regrounding"):
            raise ValueError(f"mode must be 'multishot' or 'regrounding', not {mode!r}")
        if satisficing and sequential:
            raise GstlError("the satisficing search is parallel; sequential mode is optimal")
        if time_limit is not None and not satisficing:
            raise GstlError("a time limit is for the satisficing search (satisficing=True)")
        #: the anytime satisficing search (gstl.planning.satisficing): candidates() yields its
        #: plans, each shorter than the one before, not optimal
        self.satisficing, self.time_limit = satisficing, time_limit
        #: the last satisficing search run by candidates() (gstl.planning.satisficing)
        self.satisficer = None
        #: the satisficing search's steps (gstl.planning.satisficing.SATISFICING_SEMANTICS):
        #: "relaxed" is exists-steps here and relaxed ones in its program without term mutexes
        self.satisficing_semantics: str | None = None
        if satisficing:
            from gstl.planning.satisficing import DEFAULT_SEMANTICS

            self.satisficing_semantics = semantics or DEFAULT_SEMANTICS
            if semantics in (None, "relaxed"):
                semantics = "exists"
        elif semantics == "relaxed":
            raise GstlError("semantics 'relaxed' (relaxed exists-steps) is for the satisficing "
                            "search (satisficing=True)")
        if semantics is None:
            semantics = "forall"
        if semantics not in SEMANTICS:
            raise GstlError(f"semantics must be one of {', '.join(SEMANTICS)}, not {semantics!r}")
        if sequential and semantics != "forall":
            raise GstlError("exists-step semantics is for parallel plans; sequential plans "
                            "have one action per step")
        self.semantics = semantics
        self.theory = theory
        self.problem = problem
        self.max_horizon = max_horizon
        self.sequential = sequential
        self.trust = trust
        self.mode = mode
        self.threads = threads
        #: internal: a parallel search for at most _budget actions, each solve stopped after
        #: _conflicts conflicts (used by sequential mode to find an optimal plan, see budget.lp)
        self._budget, self._conflicts = _budget, _conflicts
        folder = Path(encodings) if encodings is not None else encodings_dir()
        phases = (SEQUENTIAL_PHASES + heuristics.phases() if sequential
                  else EXISTS_PHASES if semantics == "exists" else PHASES)
        phases += ("budget",) if _budget is not None else ()
        phases += ("action_landmarks",) if sequential and _action_landmarks else ()
        self.encodings = tuple(folder / f"{p}.lp" for p in phases)
        #: levels past level-off are copied, not re-derived (encodings/frozen.lp, FREEZE):
        #: GRAPHPLAN graphs only, whose every derivation rule carries expand(t)
        self._freeze = _freeze and "frozen" in phases
        self.extra_encodings = tuple(Path(e) for e in extra_encodings)
        for path in self.encodings + self.extra_encodings:
            if not path.is_file():
                raise GstlError("encoding file not found", file=path)
        for path in self.extra_encodings:
            check_clingo_text(path)
        self._facts = planning_facts(theory, problem) + conditional_facts(theory)
        #: interchangeable objects (none with extra encodings: their rules may name objects)
        self.symmetry = (object_symmetry(theory, problem) if symmetry and not extra_encodings
                         else ObjectSymmetry())
        self._facts += self.symmetry.facts(_symbol_text)
        if sequential:
            self._facts += find_landmarks(theory, problem, term_predicates(theory)).facts(
                _symbol_text)
            self._facts += heuristics.facts(theory, problem, _symbol_text)
        if _budget is not None:
            self._facts += f"action_budget({_budget}).\n"
        #: sequential mode: no plan is shorter than this admissible bound (h^max, LM-cut with
        #: both tie orders; gstl/planning/bounds.py), so shorter horizons are grounded but never
        #: searched; with _action_landmarks, LM-cut's cuts too (action_landmarks.lp)
        self._lower = 0
        if sequential:
            families = [lm_cut_landmarks(theory, problem, reverse) for reverse in (False, True)]
            low = h_max(theory, problem)
            if low is not None and None not in families:
                distinct = list(dict.fromkeys(frozenset(f) for f in families))
                self._lower = max([low] + [len(f) for f in distinct])
                if _action_landmarks:
                    self._facts += cut_facts([sorted(f, key=sorted) for f in distinct])
        #: sequential mode: the A* bound's share of the work (SEARCH_SHARE), and the search,
        #: set up at the first horizon the solver leaves undecided (its bound holds whatever
        #: the feedback: feedback and extra encodings only rule plans out)
        if search_bound and not sequential:
            raise GstlError("the A* bound (search_bound) is for sequential mode")
        self._search_share = (_search_share if search_bound and _budget is None else None)
        self._bound_search = None
        #: exists-step semantics: each action's place in the fixed order of a step
        self.step_order: dict[str, int] | None = None
        if semantics == "exists":
            from gstl.planning.exists_step import order_facts, step_order

            self.step_order = step_order(theory)
            self._facts += order_facts(self.step_order, _symbol_text)
        self._ids = itertools.count(1)
        #: (id, candidate) forbidden and (id, atoms) nogoods, in the order they were given
        self._forbidden: list[tuple[int, Candidate]] = []
        self._nogoods: list[tuple[int, tuple[tuple[str, int], ...]]] = []
        self._last: _Search | None = None

    # ---- feedback

    def forbid(self, cand: Candidate) -> None:
        """Never propose this exact plan again (nor its padded versions: steps are non-empty)."""
        self._forbidden.append((next(self._ids), cand))

    def add_nogood(self, atoms: Iterable[tuple[str, int]]) -> None:
        """No plan may contain all of these (action, step) atoms; steps are 1-based."""
        atoms = tuple((str(a), int(k)) for a, k in atoms)
        if not atoms:
            raise ValueError("a nogood needs at least one (action, step) atom")
        for action, step in atoms:
            if action not in self.theory.actions:
                raise GstlError(f"nogood mentions unknown action {action}")
            if step < 1:
                raise GstlError(f"nogood step must be 1 or more, found {step} for {action}")
        self._nogoods.append((next(self._ids), atoms))

    # ---- queries

    def candidates(self) -> Iterator[Candidate]:
        """Candidates one by one: all of the minimal horizon, then those of larger horizons.

        Feedback given while the generator is suspended holds for every later candidate.
        With ``satisficing=True``: the anytime search's plans, shorter each time (no feedback)."""
        if self.satisficing:
            yield from self._satisficing()
            return
        search = self._last = _Search(self)
        for _ in search.horizons():
            if search.goals_ready() and not search.refuted():
                yield from search.enumerate()

    def _satisficing(self) -> Iterator[Candidate]:
        from gstl.planning.satisficing import Satisficer

        search = Satisficer(self.theory, self.problem, max_horizon=self.max_horizon,
                            time_limit=60.0 if self.time_limit is None else self.time_limit,
                            semantics=self.satisficing_semantics or self.semantics,
                            threads=self.threads,
                            extra_encodings=self.extra_encodings, _proposer=self)
        self.satisficer = search   # its ``stopped``: "time limit" is no proof, "no plan" is
        for plan in search.plans():
            yield Candidate(tuple(frozenset([a]) for a in plan.actions), plan.length)

    def all_minimal(self) -> list[Candidate]:
        """Every candidate at the minimal horizon (respecting the feedback given so far)."""
        if self.satisficing:
            raise GstlError("the satisficing search has no minimal horizon; use candidates()")
        search = self._last = _Search(self)
        for _ in search.horizons():
            if search.goals_ready() and not search.refuted():
                found = search.solve_all()
                if found:
                    return sorted(found, key=_order)
        return []

    def first(self) -> Candidate | None:
        return next(iter(self.candidates()), None)

    def explain(self) -> list[str]:
        """Why there is no plan, naming the terms; empty when a candidate exists."""
        search = self._last = _Search(self)
        for _ in search.horizons():
            if search.goals_ready() and not search.refuted() and search.solve_one() is not None:
                return []
        return search.reasons()

    def graph(self, horizon: int | None = None) -> PlanningGraph:
        """The planning graph up to ``horizon`` (default: the minimal horizon of a plan, else
        where the graph levels off or the maximum horizon)."""
        search = _Search(self)
        for h in search.horizons(stop_at_level_off=horizon is None):
            if horizon is not None:
                if h == horizon:
                    break
            elif (search.goals_ready() and not search.refuted()
                  and search.solve_one() is not None):
                break
        return search.read_graph()


def _order(cand: Candidate) -> tuple:
    return (cand.horizon, [sorted(s) for s in cand.steps])


class _Search:
    """One pass over growing horizons on one clingo Control (a fresh one per horizon when
    regrounding)."""

    def __init__(self, proposer: Proposer) -> None:
        self.p = proposer
        self.ctl: clingo.Control | None = None
        self.horizon = -1
        self.applied: set[int] = set()
        self.local: list[tuple[int, Candidate]] = []   # yielded here, to skip after a re-solve
        self.level_off_at: int | None = None
        self.ready_from: int | None = None
        self.messages: list[str] = []
        self.found = False          # a candidate was found at some horizon of this pass
        self.witness: frozenset[clingo.Symbol] | None = None  # do/2 of refuted()'s valid plan
        self.tried_parallel = False  # sequential mode: _parallel_plan is tried once per pass
        self.conflicts = SEQUENTIAL_CONFLICTS  # sequential mode: the next limited solve's
        self.search_spent = False    # the A* bound's plan was not this program's: no more use

    # ---- grounding

    def _control(self) -> clingo.Control:
        def logger(_code: clingo.MessageCode, message: str) -> None:
            self.messages.append(message)

        options = ["-Wno-atom-undefined", "--models=0"]
        if self.p.threads > 1:
            options.append(f"--parallel-mode={self.p.threads},compete")
        if self.p._conflicts is not None:
            options.append(f"--solve-limit={self.p._conflicts}")
        if self.p.sequential:
            options += heuristics.SEQUENTIAL_OPTIONS
        ctl = clingo.Control(options, logger=logger)
        ctl.add("base", [], self.p._facts)
        for path in self.p.encodings + self.p.extra_encodings:
            try:
                ctl.load(str(path))
            except RuntimeError as error:
                raise clingo_error(self.messages + [str(error)], f"{path}: cannot parse") from None
        self._ground(ctl, [("base", [])])
        self._ground(ctl, [("check", [clingo.Number(0)])])
        return ctl

    def _ground(self, ctl: clingo.Control, parts: list[tuple[str, list[clingo.Symbol]]]) -> None:
        try:
            ctl.ground(parts)
        except RuntimeError as error:
            raise clingo_error(self.messages + [str(error)], "grounding failed") from None

    def _level(self, ctl: clingo.Control, h: int) -> None:
        # step(h) and check(h) in separate calls: check(h) hands level h over to step(h+1).
        # Past level-off, level h is a copy of the level-off level (frozen.lp), grounded first
        # so that step(h) knows not to derive it.
        if self.p._freeze and self.level_off_at is not None and h > self.level_off_at:
            self._ground(ctl, [("frozen", [clingo.Number(h), clingo.Number(self.level_off_at)])])
        self._ground(ctl, [("step", [clingo.Number(h)])])
        self._ground(ctl, [("check", [clingo.Number(h)])])

    def _advance(self) -> None:
        h = self.horizon + 1
        if self.ctl is None or self.p.mode == "regrounding":
            self.ctl = self._control()
            self.applied = set()
            for level in range(1, h + 1):
                self._level(self.ctl, level)
        else:
            self._level(self.ctl, h)
            self.ctl.release_external(clingo.Function("query", [clingo.Number(h - 1)]))
        self.ctl.assign_external(clingo.Function("query", [clingo.Number(h)]), True)
        self.horizon = h
        self.local = []
        self.witness = None

    def horizons(self, stop_at_level_off: bool = True) -> Iterator[int]:
        """Ground horizon 0, 1, ... up to the maximum; stop early once the graph has levelled
        off with a goal missing or two goals mutex (no plan can ever exist)."""
        while self.horizon < self.p.max_horizon:
            self._advance()
            h = self.horizon
            if self.ready_from is None and self._fact("goals_nonmutex", h):
                self.ready_from = h
            if self.level_off_at is None and self._fact("level_off", h):
                self.level_off_at = h
            yield h
            if stop_at_level_off and self.level_off_at is not None and self.ready_from is None:
                return

    def _fact(self, name: str, *args: int | str) -> bool:
        assert self.ctl is not None
        symbol = clingo.Function(name, [clingo.Number(a) if isinstance(a, int)
                                        else clingo.Function(a) for a in args])
        atom = self.ctl.symbolic_atoms[symbol]
        return atom is not None and atom.is_fact

    def _facts_of(self, name: str, arity: int) -> list[tuple]:
        assert self.ctl is not None
        out = []
        for atom in self.ctl.symbolic_atoms.by_signature(name, arity):
            if atom.is_fact:
                out.append(tuple(a.number if a.type == clingo.SymbolType.Number else _name(a)
                                 for a in atom.symbol.arguments))
        return out

    def goals_ready(self) -> bool:
        return self.horizon >= self.p._lower and self._fact("goals_ready", self.horizon)

    # ---- feedback

    def _sync_feedback(self) -> None:
        assert self.ctl is not None
        h = self.horizon
        q = _symbol_text
        for pid, cand in self.p._forbidden + self.local:
            if pid in self.applied or cand.horizon > h:
                continue
            facts = " ".join(f"forbidden({pid}, {q(a)}, {k})."
                             for k, step in enumerate(cand.steps, start=1) for a in sorted(step))
            self.ctl.add(f"feedback_{pid}", [], facts)
            self._ground(self.ctl, [(f"feedback_{pid}", []),
                                    ("forbid", [clingo.Number(pid), clingo.Number(cand.horizon)])])
            self.applied.add(pid)
        for pid, atoms in self.p._nogoods:
            if pid in self.applied or max(k for _, k in atoms) > h:
                continue
            facts = " ".join(f"nogood_atom({pid}, {q(a)}, {k})." for a, k in atoms)
            self.ctl.add(f"feedback_{pid}", [], facts)
            self._ground(self.ctl, [(f"feedback_{pid}", []), ("nogood", [clingo.Number(pid)])])
            self.applied.add(pid)

    def _feedback_count(self) -> int:
        return len(self.p._forbidden) + len(self.p._nogoods)

    # ---- solving

    def _candidate(self, model: clingo.Model) -> Candidate:
        steps: list[set[str]] = [set() for _ in range(self.horizon)]
        for sym in model.symbols(shown=True):
            if sym.name == "do" and len(sym.arguments) == 2:
                steps[sym.arguments[1].number - 1].add(_name(sym.arguments[0]))
        frozen = tuple(frozenset(s) for s in steps)
        if self.p.step_order is not None:
            from gstl.planning.exists_step import ExistsStepCandidate, linearise

            return ExistsStepCandidate(frozen, self.horizon,
                                       linearise(frozen, self.p.step_order))
        return Candidate(frozen, self.horizon)

    def refuted(self) -> bool:
        """Before the first candidate: True when no valid plan at all has this many steps, so
        the horizon is skipped without the slower relevant search (``any_plan`` switches
        relevance off, see ``extraction.lp``; ``break_symmetry`` orders interchangeable objects,
        see ``symmetry.lp``, and is used only while no feedback names actions). In sequential
        mode a search that runs long first makes way for a parallel plan (``_parallel_plan``),
        then alternates with the A* bound (``_search_bound``): solves of twice the conflicts
        each time, and between them as much work for the search, until one decides."""
        assert self.ctl is not None
        if self.found:
            return False
        self._sync_feedback()
        switches = [clingo.Function("any_plan")]
        if self.p.symmetry and not self._feedback_count():
            switches.append(clingo.Function("break_symmetry"))
        for switch in switches:
            self.ctl.assign_external(switch, True)
        hybrid = self.p.sequential and self.p._budget is None and not self.tried_parallel
        searching = self.p._search_share is not None and not self.search_spent
        # a search begun at an earlier horizon may already decide this one
        begun = searching and self.p._bound_search is not None
        model = self._search_bound(None, switches[1:]) if begun else None
        refuted = model is None and begun and self.horizon < self.p._lower
        if not refuted and model is None:
            if hybrid or searching:
                self.ctl.configuration.solve.solve_limit = str(self.conflicts)
            result, model = self._solve_once()
            ticks = self._solve_ticks()
            if result.unknown and hybrid:
                self.tried_parallel = True
                model = self._parallel_plan(switches[1:])
            while model is None and result.unknown:
                searching = searching and not self.search_spent
                if searching:
                    model = self._search_bound(ticks, switches[1:])
                    if model is not None or self.horizon < self.p._lower:
                        break
                    self.conflicts *= 2
                    self.ctl.configuration.solve.solve_limit = str(self.conflicts)
                else:
                    self.ctl.configuration.solve.solve_limit = "umax,umax"
                result, model = self._solve_once()
                ticks = self._solve_ticks()
            self.ctl.configuration.solve.solve_limit = "umax,umax"
            refuted = model is None
        if model is not None and (len(switches) > 1 or hybrid or searching):
            self.witness = model
        for switch in switches:
            self.ctl.assign_external(switch, False)
        return refuted

    def _solve_ticks(self) -> float:
        """The last solve's work in ticks (``gstl.planning.work``): its conflicts on clasp's
        variables."""
        assert self.ctl is not None
        stats = self.ctl.statistics
        return conflict_ticks(stats["solving"]["solvers"]["conflicts"],
                              stats["problem"]["generator"]["vars"], SEQUENTIAL_CONFLICT_TICKS)

    def _search_bound(self, ticks: float | None,
                      symmetry: list[clingo.Symbol]) -> frozenset[clingo.Symbol] | None:
        """Sequential mode: the A* bound (``gstl/planning/search_bound.py``) gets its share of
        ``ticks`` of work (at least one expansion, even for a solve that counted no conflicts,
        so that the alternation always ends; none for None) and raises the proposer's lower
        bound, so that this horizon and the ones below it are skipped once it exceeds them.
        When the search has an optimal plan of this horizon's length, the plan confirmed here,
        under this program's rules and feedback, is returned as the witness; not confirmed
        (feedback or extra rules forbid it), the search can tell nothing more
        (``search_spent``) and the solver goes on alone. ``symmetry``: the switches that
        ``refuted`` set, off while confirming."""
        from gstl.planning.search_bound import BoundSearch

        p = self.p
        assert p._search_share is not None
        if p._bound_search is None:
            p._bound_search = BoundSearch(p.theory, p.problem)
        search = p._bound_search
        if ticks is not None:
            search.run(max(1.0, p._search_share * ticks / SEARCH_UNIT_TICKS))
        if search.bound > p._lower:
            p._lower = search.bound
        if search.plan is not None and len(search.plan) < self.horizon:
            self.search_spent = True   # its plan was refused at its own horizon: no more use
        if search.plan is None or len(search.plan) != self.horizon:
            return None
        confirmed = self._confirm(search.plan, symmetry)
        if confirmed is None:
            self.search_spent = True
        return confirmed

    def _confirm(self, plan: Sequence[str],
                 symmetry: list[clingo.Symbol]) -> frozenset[clingo.Symbol] | None:
        """The do/2 atoms of this sequential plan, if this program has it (with symmetry
        breaking off: a plan found elsewhere need not be in symmetric order). Solved without
        the conflict limit of the solve it interrupts: under it, an undecided check would
        count as a refusal (the witness lost, the search given up for the pass)."""
        assert self.ctl is not None
        atoms = [clingo.Function("do", [clingo.parse_term(_symbol_text(a)), clingo.Number(k)])
                 for k, a in enumerate(plan, start=1)]
        for switch in symmetry:
            self.ctl.assign_external(switch, False)
        solve = self.ctl.configuration.solve
        limit, solve.solve_limit = solve.solve_limit, "umax,umax"
        with self.ctl.solve(yield_=True, assumptions=[(a, True) for a in atoms]) as handle:
            confirmed = handle.model() is not None
        solve.solve_limit = limit
        for switch in symmetry:
            self.ctl.assign_external(switch, True)
        return frozenset(atoms) if confirmed else None

    def _solve_once(self) -> tuple[clingo.SolveResult, frozenset[clingo.Symbol] | None]:
        """One solve; the do/2 atoms of its first model, if any."""
        assert self.ctl is not None
        with self.ctl.solve(yield_=True) as handle:
            model = handle.model()
            plan = None if model is None else frozenset(
                sym for sym in model.symbols(shown=True) if sym.name == "do")
            return handle.get(), plan

    def _parallel_plan(self, symmetry: list[clingo.Symbol]) -> frozenset[clingo.Symbol] | None:
        """Sequential mode, horizon h, every shorter horizon refuted: a parallel plan with at
        most h actions (``budget.lp``), one action per step, is an optimal sequential plan, and
        parallel plans are found much faster (logistics task04: 0.1 s instead of 40 s). Tried
        once per pass, on the first PARALLEL_HORIZONS horizons where the goals appear, each solve
        stopped after PARALLEL_CONFLICTS conflicts (on gripper such plans are as hard to find);
        the plan is confirmed here, under this program's rules and feedback, before it counts.
        The detour is a shortcut only while its program is smaller than this one: it is
        abandoned once its grounding holds more atoms (transport task03: the parallel graph's
        action mutexes reach 5x the sequential program's atoms by level 5, and grounding it
        to the plan's 9 parallel steps took 19 s, the sequential program's 13 levels 2.7 s;
        logistics task04: 25,000 atoms against 39,000, a plan found in 0.4 s). Grounding a
        level cannot be interrupted, so the check comes after each one, and a level is not
        begun when, growing by the factor the last one grew, it would already be larger
        (transport task03 at h=12: levels 3 and 4 of 18,000 and 61,000 atoms against the
        sequential program's 190,000; level 5 took longer to ground than levels 1-4)."""
        assert self.ctl is not None
        h = self.horizon
        helper = Proposer(self.p.theory, self.p.problem, max_horizon=h,
                          symmetry=self.p.symmetry, encodings=self.p.encodings[0].parent,
                          _budget=h, _conflicts=PARALLEL_CONFLICTS)
        search, tries, cand = _Search(helper), 0, None
        size = len(self.ctl.symbolic_atoms)
        before = None
        for _ in search.horizons():
            assert search.ctl is not None
            atoms = len(search.ctl.symbolic_atoms)
            if atoms > size:
                return None    # no longer a shortcut: larger than the program it would spare
            if search.goals_ready():
                if not search.refuted():
                    cand = search.solve_one()
                tries += 1
                if cand is not None or tries == PARALLEL_HORIZONS:
                    break
            if before is not None and before > 0 and atoms * atoms > size * before:
                return None    # the next level, growing as this one did, would not fit
            before = atoms
        if cand is None or len(cand.actions()) != h:
            return None
        return self._confirm(cand.actions(), symmetry)

    def _from_witness(self) -> Candidate | None:
        """The relevant part of the valid plan that ``refuted()`` found (with symmetry broken, in
        sequential mode, or from ``_parallel_plan``): solving with every other do/2 atom assumed
        false leaves only its idle actions to drop. The relevant search does not break symmetry
        (every candidate must come), and on a symmetric task it can take longer to find its
        first plan than refuting took (gripper task05: 24 s against 8 s). In parallel mode
        without symmetry it is as fast, and its first plan is kept."""
        assert self.ctl is not None
        witness, self.witness = self.witness, None
        if witness is None:
            return None
        self._sync_feedback()
        atoms = self.ctl.symbolic_atoms.by_signature("do", 2)
        assumptions = [(atom.symbol, False) for atom in atoms if atom.symbol not in witness]
        with self.ctl.solve(yield_=True, assumptions=assumptions) as handle:
            model = handle.model()
            if model is None:
                return None
            cand = self._candidate(model)
        self.found = True
        self.local.append((next(self.p._ids), cand))
        return cand

    def enumerate(self) -> Iterator[Candidate]:
        """Every candidate of the current horizon; re-solves when feedback arrives."""
        assert self.ctl is not None
        first = self._from_witness()
        if first is not None:
            yield first
        while True:
            self._sync_feedback()
            seen = self._feedback_count()
            interrupted = False
            with self.ctl.solve(yield_=True) as handle:
                for model in handle:
                    cand = self._candidate(model)
                    self.found = True
                    self.local.append((next(self.p._ids), cand))
                    yield cand
                    if self._feedback_count() != seen:
                        interrupted = True
                        break
            if not interrupted:
                return

    def solve_all(self) -> list[Candidate]:
        assert self.ctl is not None
        self._sync_feedback()
        found: list[Candidate] = []
        self.ctl.solve(on_model=lambda m: found.append(self._candidate(m)))
        self.found = self.found or bool(found)
        return found

    def solve_one(self) -> Candidate | None:
        assert self.ctl is not None
        first = self._from_witness()
        if first is not None:
            return first
        self._sync_feedback()
        with self.ctl.solve(yield_=True) as handle:
            for model in handle:
                self.found = True
                return self._candidate(model)
        return None

    # ---- explanation and drawing

    def reasons(self) -> list[str]:
        h = self.horizon
        goals = ", ".join(sorted(self.p.problem.goal))
        if self.ready_from is not None and self._fact("short_of_capacity", h):
            (capacity,), = self._facts_of("capacity", 1)
            open_goals = sorted(g for (g,) in self._facts_of("open_goal", 1))
            agents = ", ".join(sorted({g for g, _ in self._facts_of("agent_gain", 2)}))
            return [f"{len(open_goals)} goal(s) ({', '.join(open_goals)}) must be made true, but "
                    f"the agents ({agents}) make at most {capacity} per level: {h} level(s) "
                    "are too few (the maximum horizon)"]
        if self.ready_from is not None:
            out = [f"the goals ({goals}) all appear pairwise non-mutex from level "
                   f"{self.ready_from}, but backward extraction finds no plan up to the maximum "
                   f"horizon {self.p.max_horizon}"]
            if self._feedback_count():
                out.append(f"{self._feedback_count()} forbidden candidate(s) and nogood(s) "
                           "given as feedback rule plans out")
            if self.p.extra_encodings:
                out.append("extra encodings constrain the plans: "
                           + ", ".join(str(e) for e in self.p.extra_encodings))
            return out
        when = (f"when the graph levels off at level {self.level_off_at}"
                if self.level_off_at is not None
                else f"by the maximum horizon {self.p.max_horizon}")
        top = max((k for _, k in self._facts_of("term_at", 2)), default=0)
        present = {t for t, k in self._facts_of("term_at", 2) if k == top}
        out = [f"goal {g} never appears ({when})"
               for g in sorted(self.p.problem.goal) if g not in present]
        out += [f"goals {a} and {b} are still mutex {when}"
                for (a, b, level) in sorted(self._facts_of("goal_mutex", 3)) if level == h]
        return out or [f"no plan {when}"]

    def read_graph(self) -> PlanningGraph:
        h = self.horizon
        terms = [set() for _ in range(h + 1)]
        for t, k in self._facts_of("term_at", 2):
            terms[k].add(t)
        actions = [set() for _ in range(h)]
        for a, k in self._facts_of("action_at", 2):
            actions[k - 1].add(a)
        tm = [set() for _ in range(h + 1)]
        for a, b, k in self._facts_of("term_mutex", 3):
            tm[k].add((a, b))
        am = [set() for _ in range(h)]
        for a, b, k in self._facts_of("action_mutex", 3):
            if a < b:
                am[k - 1].add((a, b))
        return PlanningGraph(h, tuple(map(frozenset, terms)), tuple(map(frozenset, actions)),
                             tuple(map(frozenset, tm)), tuple(map(frozenset, am)),
                             self.p.theory, self.p.problem)
