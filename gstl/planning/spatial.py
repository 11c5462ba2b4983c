"""The verifier's spatial check (Section 6.2.2, eq. "sat"): can the layout a schedule demands exist?

For each stretch of time between consecutive events of the schedule (an occurrence starts or
ends), the spatial terms that hold there become CNF (design brief, "Spatial SAT check"; the
paper's hierarchical encoding, eq. CNF2) solved by PySAT (CaDiCaL by default). "Hold" means every
term occurrence of the schedule over its whole interval — the initial scene, main and side
effects, hand terms, persisting ones to the end of the plan — not only the windows the action
formulas read; every window lies inside its occurrence, so this is the stronger check.

**Domain closure** (:mod:`gstl.planning.closure`): the nodes of a layout are the hierarchical
graph of Definition 1 over the domain's ontology (``ontology.txt`` beside the domain file, else
the bundled ``data/ontology.txt``, or one passed in): the root, every category, and ``instances``
nodes per leaf type (one by default, more when a node set names ``cup_2`` or the caller asks),
all present, each of exactly its type, each the child of its type's parent. Parthood is therefore
fixed and needs no variables.

**Variables and clauses**, over the instances:

* "pair (u, v) stands in basic relation R on axis k", exactly one per pair and axis; only pairs
  u < v get variables, (v, u) reads the converse, so converses agree by construction; the Allen
  composition table (:func:`gstl.space.allen.composition_table`) over every triple — for basic
  relations this path consistency is exactly realisability, axis by axis;
* "u and v are neighbours" for instances of one layer (never across layers, as in
  :func:`gstl.space.graph.build_signal`); boxes that share a point on every axis are at
  distance 0 < ε, so they are neighbours (a clause); the rest of the ε rule is below.

**Terms** are read at the root, operator by operator, exactly as the monitor reads Definition 3
(:mod:`gstl.monitor`): an atom is a constant per node (its type or a category above it; a term
name stands for that term's text), ∧ ∨ ¬ are Tseitin gates, ``P``/``C`` with ∃ / ∀ / a node set
range over the node's parent / children, ``N`` over the instances of its layer that are
neighbours and that the node stands in the direction to (categories have no neighbours), and
``N^dir empty`` says there is none, whatever the quantifier. Nesting is free (C inside N inside
C …). Each term is one literal, used as an assumption, so UNSAT names the terms in conflict (the
core). A term that cannot be read this way — an unknown atom, a temporal operator, a node id the
closure lacks, a text that does not parse — is a :class:`GstlError`, never skipped; a term with
no GSTL text says nothing about the layout and constrains nothing.

**Distances** (:mod:`gstl.planning.layout`): a SAT model fixes relations and neighbours but not
distances, and not every such model has boxes (u before v before w on x, level on y and z, u
within ε of w but not of v). So every model is placed as real boxes by z3 (nonlinear real
arithmetic, complete): neighbours exactly the pairs at Euclidean distance below ε. A model with
no boxes yields z3's core, a set of facts no scene has together; its negation is added as a
clause and the SAT solver goes on. Scenes scale, so the answer does not depend on ε. Two
linear passes answer most placements; the exact one may use :data:`~gstl.planning.layout.RLIMIT`
of z3's resource units (a count, not a time: the same answer on any machine): a model it cannot
decide is set aside for that question only, and a "no" that needed such a set-aside is a
:class:`GstlError` (undecided), never a guess.

**Why the answers hold.** Every real scene of the closure (boxes, neighbours by distance < ε)
satisfies all clauses with its own relations and neighbours — the learnt ones too — so UNSAT
means no scene has all the terms: the reasons are true. SAT comes with a scene, real boxes; with
``self_check`` (or ``GSTL_SPATIAL_SELF_CHECK=1``) the scene is written as a one-frame frame
table, built into a graph by :func:`gstl.space.graph.build_signal` and every term re-read by the
monitor, an independent check of every SAT answer. Relations are exact (no tolerance δ).
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from gstl.errors import GstlError
from gstl.logic.ast import (
    And,
    Atom,
    Child,
    Empty,
    Formula,
    Neighbor,
    NodeSet,
    Not,
    Or,
    Parent,
    Quant,
    atoms,
    is_spatial,
)
from gstl.ontology import Ontology
from gstl.planning.closure import closure_for, default_ontology, theory_ontology
from gstl.planning.layout import RLIMIT, Scene, Undecided, place
from gstl.planning.schedule import Schedule
from gstl.planning.witness import falsified
from gstl.space.allen import ALL, Allen, composition_table
from gstl.space.directions import Direction

DEFAULT_SAT = "cadical153"
_RELS: tuple[Allen, ...] = tuple(Allen)
#: Relations with a gap between the intervals: boxes apart on that axis.
_APART = (Allen.BEFORE, Allen.AFTER)


def available_sat_solvers() -> list[str]:
    from pysat.solvers import SolverNames

    return sorted(k for k in vars(SolverNames) if not k.startswith("_"))


def check_sat_solver(name: str) -> None:
    names = available_sat_solvers()
    if name not in names:
        raise GstlError(f"SAT solver {name!r} is not a PySAT solver "
                        f"(available: {', '.join(names)})")


@dataclass
class Stretch:
    start: float
    end: float | None  # None: to the end of the plan
    terms: tuple[str, ...]
    satisfiable: bool
    conflict: tuple[str, ...] = ()


@dataclass
class SpatialOutcome:
    feasible: bool
    stretches: list[Stretch] = field(default_factory=list)
    conflict: tuple[str, ...] = ()  # terms
    at: tuple[float, float | None] | None = None
    reasons: list[str] = field(default_factory=list)
    refs: tuple[str, ...] = ()  # the requirements in the conflict (Requirement.ref)
    #: Always empty (kept for callers): a term that cannot be encoded is a GstlError.
    unchecked: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        assert not self.unchecked, "the spatial check never skips a term"


class SpatialChecker:
    """One SAT instance per domain: the closure's layout variables once, one literal per term.

    ``ontology`` gives the layers (default: the bundled ``data/ontology.txt``); ``instances``
    the instance nodes per leaf type (:func:`gstl.planning.closure.closure_for`). With
    ``self_check`` (or ``GSTL_SPATIAL_SELF_CHECK=1``) every satisfiable answer is re-read by the
    monitor on the model's scene, and a disagreement is an internal error."""

    def __init__(self, terms: Mapping[str, Formula | None], solver: str = DEFAULT_SAT, *,
                 ontology: Ontology | None = None, instances: int | Mapping[str, int] = 1,
                 self_check: bool | None = None, source: str | None = None) -> None:
        from pysat.solvers import Solver

        check_sat_solver(solver)
        self.solver_name = solver
        self.source = source
        #: Terms without GSTL text say nothing about the layout: no constraint (not a skip).
        self.textless = frozenset(k for k, v in terms.items() if v is None)
        self.terms = {k: v for k, v in terms.items() if v is not None}
        self.ontology = ontology if ontology is not None else default_ontology(None)
        self._validate()
        self.closure = closure_for(self.ontology, self.terms, instances)
        self.objects: tuple[str, ...] = self.closure.instances
        if self_check is None:
            self_check = os.environ.get("GSTL_SPATIAL_SELF_CHECK") == "1"
        self.self_check = self_check
        self._top = 0
        self.clauses: list[list[int]] = []
        self.rel: dict[tuple[int, int, int, Allen], int] = {}
        self.adj: dict[tuple[int, int], int] = {}
        self._algebra()
        self.solver = Solver(name=solver, bootstrap_with=self.clauses)
        self.clauses = []
        self.literal: dict[str, int | bool] = {}
        self._memo: dict[tuple[Formula, int], int | bool] = {}
        self._near_memo: dict[tuple[int, int, object], int | bool] = {}
        self._expanding: set[str] = set()
        # The answers depend only on the terms, the ontology and the instances: one table per
        # such domain for the process, so every verifier of a theory shares what was decided.
        self._known = _answers(solver, self.terms, self.textless, self.ontology, instances,
                               self.self_check)
        #: Clauses learnt from models no boxes realise (the ε rule), for reports and tests.
        self.metric_clauses = 0
        #: Always empty: a term the checker cannot encode is a GstlError, never skipped.
        self.unchecked: frozenset[str] = frozenset()

    def _validate(self) -> None:
        """Refuse what has no reading as a layout: temporal operators, unknown atoms."""
        known = self.ontology.names | set(self.terms) | self.textless
        for name, f in sorted(self.terms.items()):
            if not is_spatial(f):
                raise GstlError(f"term {name}: {f} is not a spatial term (it has a temporal "
                                "operator), so no layout can be checked for it",
                                file=self.source)
            for atom in sorted(atoms(f) - known):
                raise GstlError(
                    f"term {name}: unknown atomic predicate {atom!r} (expected a name of the "
                    f"ontology, {', '.join(sorted(self.ontology.names))}, or a term)",
                    file=self.source)
            for atom in sorted(atoms(f) & self.textless):
                raise GstlError(f"term {name}: it names term {atom}, which has no GSTL text to "
                                "read as a layout", file=self.source)

    # ------------------------------------------------------------------ variables

    def _new(self) -> int:
        self._top += 1
        return self._top

    def r(self, u: int, v: int, k: int, rel: Allen) -> int:
        """Instance u stands in ``rel`` to instance v on axis k (instance indices)."""
        if u < v:
            return self.rel[u, v, k, rel]
        return self.rel[v, u, k, rel.converse]

    def a(self, u: int, v: int) -> int | bool:
        """Instances u and v are neighbours (False across layers: never neighbours)."""
        return self.adj.get((min(u, v), max(u, v)), False)

    def _algebra(self) -> None:
        n = len(self.objects)
        c = self.closure.n_categories
        for u, v in itertools.combinations(range(n), 2):
            for k in range(3):
                lits = []
                for rel in _RELS:
                    self.rel[u, v, k, rel] = lit = self._new()
                    lits.append(lit)
                self.clauses.append(lits)
                self.clauses.extend([-x, -y] for x, y in itertools.combinations(lits, 2))
            if self.closure.layer(c + u) == self.closure.layer(c + v):
                self.adj[u, v] = adj = self._new()
                # boxes that share a point on every axis are at distance 0 < ε: neighbours
                self.clauses.append([adj] + [self.rel[u, v, k, rel] for k in range(3)
                                             for rel in _APART])
        table = composition_table()
        for u, v, w in itertools.permutations(range(n), 3):
            if u > w:
                continue  # (w, v, u) is the converse of the same constraint
            for k in range(3):
                for r1 in _RELS:
                    for r2 in _RELS:
                        comp = table[r1, r2]
                        if comp == ALL:
                            continue
                        # r3 in the table's fixed order: a frozenset of Allen (a StrEnum)
                        # iterates in string-hash order, which PYTHONHASHSEED changes, and
                        # with it the SAT models, the layouts z3 is asked and the time (the
                        # demo's plan: 2 to 26 s from run to run, the same answers)
                        self.clauses.append([-self.r(u, v, k, r1), -self.r(v, w, k, r2)]
                                            + [self.r(u, w, k, r3) for r3 in _RELS
                                               if r3 in comp])
    # ------------------------------------------------------------------ Tseitin over terms

    def _and(self, lits: Iterable[int | bool]) -> int | bool:
        out: list[int] = []
        for x in lits:
            if x is False:
                return False
            if x is not True:
                out.append(x)
        out = sorted(set(out))
        if not out:
            return True
        if len(out) == 1:
            return out[0]
        if any(-x in out for x in out):
            return False
        g = self._new()
        self.clauses.extend([-g, x] for x in out)
        self.clauses.append([g] + [-x for x in out])
        return g

    def _or(self, lits: Iterable[int | bool]) -> int | bool:
        return self._not(self._and(self._not(x) for x in lits))

    @staticmethod
    def _not(x: int | bool) -> int | bool:
        return (not x) if isinstance(x, bool) else -x

    def near(self, v: int, u: int, direction: Direction) -> int | bool:
        """Instance u is a neighbour of instance v and v stands in ``direction`` to u."""
        key = (v, u, direction)
        if key not in self._near_memo:
            axes = [self.a(v, u)]
            for k, allowed in enumerate(direction):
                if frozenset(allowed) != ALL:
                    axes.append(self._or(self.r(v, u, k, rel) for rel in allowed))
            self._near_memo[key] = self._and(axes)
        return self._near_memo[key]

    def enc(self, f: Formula, v: int) -> int | bool:
        """The literal that is true iff ``f`` holds at node v (closure index) of the layout:
        Definition 3 as the monitor reads it (module docstring of :mod:`gstl.monitor`)."""
        key = (f, v)
        if key not in self._memo:
            self._memo[key] = self._enc(f, v)
        return self._memo[key]

    def _enc(self, f: Formula, v: int) -> int | bool:
        cl = self.closure
        if isinstance(f, Atom):
            if f.name in self.terms and f.name not in cl.ontology.names:
                if f.name in self._expanding:
                    raise GstlError(f"term {f.name} is defined through itself")
                self._expanding.add(f.name)
                try:
                    return self.enc(self.terms[f.name], v)
                finally:
                    self._expanding.discard(f.name)
            return cl.is_a(v, f.name)
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return self._not(self.enc(f.arg, v))
        if isinstance(f, And):
            return self._and([self.enc(f.left, v), self.enc(f.right, v)])
        if isinstance(f, Or):
            return self._or([self.enc(f.left, v), self.enc(f.right, v)])
        if isinstance(f, Child | Parent):
            if isinstance(f, Child):
                related = cl.children(v)
            else:
                related = [cl.parent[v]] if cl.parent[v] >= 0 else []
            return self._quantify(f.scope, related, lambda u: self.enc(f.arg, u))
        if isinstance(f, Neighbor):
            if not cl.is_instance(v):
                # categories have no neighbours: ∃ fails, ∀, node sets and empty hold vacuously
                return f.scope is not Quant.EXISTS or isinstance(f.arg, Empty)
            c = cl.n_categories
            others = [u for u in range(c, len(cl.nodes))
                      if u != v and cl.layer(u) == cl.layer(v)]
            direction = f.direction.relations
            if isinstance(f.scope, NodeSet):
                others = [u for u in others if cl.nodes[u] in f.scope.nodes]
            near = {u: self.near(v - c, u - c, direction) for u in others}
            if isinstance(f.arg, Empty):  # no such neighbour, whatever the quantifier
                return self._and(self._not(near[u]) for u in others)
            if f.scope is Quant.EXISTS:
                return self._or(self._and([near[u], self.enc(f.arg, u)]) for u in others)
            return self._and(self._or([self._not(near[u]), self.enc(f.arg, u)])
                             for u in others)
        raise GstlError(f"{f} is not a spatial term: temporal operators cannot appear inside "
                        "P, C or N")

    def _quantify(self, scope, related: list[int], holds) -> int | bool:
        """P_A / C_A over the related nodes: some (∃), every (∀), every one in the node set."""
        if isinstance(scope, NodeSet):
            related = [u for u in related if self.closure.nodes[u] in scope.nodes]
        if scope is Quant.EXISTS:
            return self._or(holds(u) for u in related)
        return self._and(holds(u) for u in related)

    def term_literal(self, name: str) -> int | bool:
        """The literal that is true iff term ``name`` holds at the root of the layout."""
        if name in self.literal:
            return self.literal[name]
        if name in self.textless:
            lit: int | bool = True
        elif name in self.terms:
            lit = self.enc(self.terms[name], 0)
        else:
            raise GstlError(f"spatial check: unknown term {name!r} (expected one of "
                            f"{', '.join(sorted(set(self.terms) | self.textless))})")
        if self.clauses:
            for clause in self.clauses:
                self.solver.add_clause(clause)
            self.clauses = []
        self.literal[name] = lit
        return lit

    # ------------------------------------------------------------------ checking

    def check_terms(self, names: Sequence[str]) -> tuple[bool, tuple[str, ...]]:
        """Can all these terms hold at once? (ok, conflicting terms)."""
        key = frozenset(names)
        if key not in self._known:
            self._known[key] = self._check_terms(names)
        return self._known[key]

    def _check_terms(self, names: Sequence[str]) -> tuple[bool, tuple[str, ...]]:
        lits: dict[int, str] = {}
        for name in names:
            lit = self.term_literal(name)
            if lit is False:
                return False, (name,)
            if lit is not True:
                lits.setdefault(lit, name)
        scene = self._solve(list(lits))
        if scene is not None:
            if self.self_check:
                wrong = falsified(self.closure, scene, self.terms, names)
                if wrong:
                    raise AssertionError("spatial self-check: the scene of the SAT model "
                                         f"falsifies {', '.join(wrong)}")
            return True, ()
        core = self.solver.get_core() or list(lits)
        return False, tuple(sorted({lits[x] for x in core if x in lits}))

    def scene(self, names: Sequence[str]) -> Scene | None:
        """Boxes where all these terms hold (units of ε), or None if there are none."""
        lits = [lit for lit in map(self.term_literal, names) if lit is not True]
        return None if False in lits else self._solve(lits)

    def _solve(self, assumptions: list[int]) -> Scene | None:
        """A model whose relations and neighbours real boxes have: a model that has none
        (:func:`gstl.planning.layout.place`) gets the facts of z3's core excluded, a clause
        true of every scene, and the solver goes on. A model z3 cannot decide within its limit
        is set aside for this question only (a guarded clause); if the answer is then "no" and
        the core needs a guard, the question is undecided: a GstlError, never a guess."""
        guards: list[int] = []
        while self.solver.solve(assumptions=assumptions + guards):
            true = {x for x in self.solver.get_model() if x > 0}
            rel = {(u, v, k): r for (u, v, k, r), x in self.rel.items() if x in true}
            adj = [pair for pair, x in self.adj.items() if x in true]
            try:
                placed = place(len(self.objects), rel, adj, self.adj)
            except Undecided:
                guard = self._new()
                model = [self.rel[(*key, r)] for key, r in rel.items()]
                model += [x if x in true else -x for x in self.adj.values()]
                self.solver.add_clause([-guard] + [-x for x in model])
                guards.append(guard)
                continue
            if isinstance(placed, Scene):
                return placed
            clause = []
            for fact in placed:
                if fact[0] == "rel":
                    clause.append(-self.rel[(*fact[1:], rel[fact[1:]])])
                else:
                    x = self.adj[fact[1:]]
                    clause.append(-x if x in true else x)
            self.solver.add_clause(clause)
            self.metric_clauses += 1
        core = self.solver.get_core()
        if guards and (core is None or set(core) & set(guards)):
            terms = ", ".join(sorted(n for n, x in self.literal.items() if x in assumptions))
            raise GstlError(f"spatial check undecided: z3 could neither place boxes nor show "
                            f"that none exist within {RLIMIT:,} resource units for {len(guards)} "
                            f"model(s) of the layout of {terms}", file=self.source)
        return None

    def check(self, schedule: Schedule, goals: Iterable[str] = ()) -> SpatialOutcome:
        """Every stretch between consecutive events of the schedule: all term occurrences that
        hold there (hand terms included) must be satisfiable together."""
        # the hand occurrence of an action whose theory names no hand term (the verifier's
        # stand-in) says nothing about the layout, as a term without GSTL text
        stand_ins = {f"occ:{o.id}" for o in schedule.occurrences
                     if o.hand and o.term not in self.terms and o.term not in self.textless}
        reqs = [r for r in requirements(schedule, goals) if r.ref not in stand_ins]
        events = sorted({r.lo for r in reqs}
                        | {r.hi + 1 for r in reqs if r.hi is not None})
        stretches: list[Stretch] = []
        spans = []
        for i, t in enumerate(events):
            end = events[i + 1] - 1 if i + 1 < len(events) else None
            active = [r for r in reqs if r.lo <= t and (r.hi is None or t <= r.hi)]
            if active:
                spans.append((t, end, active, frozenset(r.term for r in active)))
        seen = self._verdicts({key for *_, key in spans})
        for t, end, active, key in spans:
            ok, conflict = seen[key]
            stretches.append(Stretch(t, end, tuple(sorted(key)), ok, conflict))
            if not ok:
                refs = tuple(r.ref for r in active if r.term in conflict)
                texts = "; ".join(f"{c} = {self.terms[c]}" for c in conflict if c in self.terms)
                whence = "; ".join(r.describe() for r in active if r.term in conflict)
                reason = (f"spatial: at [{_fmt(t)}, {_fmt(end)}] no layout satisfies "
                          f"{' and '.join(conflict)} together ({texts}; {whence})")
                return SpatialOutcome(False, stretches, conflict, (t, end), [reason], refs)
        return SpatialOutcome(True, stretches)

    def _verdicts(self, keys: Iterable[frozenset[str]]
                  ) -> dict[frozenset[str], tuple[bool, tuple[str, ...]]]:
        """check_terms for each set; a subset of a satisfiable set is satisfiable unsolved, so
        the largest sets go first."""
        out: dict[frozenset[str], tuple[bool, tuple[str, ...]]] = {}
        sat: list[frozenset[str]] = []
        for key in sorted(keys, key=lambda k: (-len(k), sorted(k))):
            if any(key <= big for big in sat):
                out[key] = (True, ())
                continue
            out[key] = self.check_terms(sorted(key))
            if out[key][0]:
                sat.append(key)
        return out

    def close(self) -> None:
        self.solver.delete()


@dataclass(frozen=True)
class Requirement:
    """A term that holds throughout [lo, hi] (``hi`` None: to the end of the plan); ``ref``
    says which: ``"occ:s2#1"`` (a term occurrence of the schedule) or ``"goal"`` (ψ's
    witness time)."""

    term: str
    lo: float
    hi: float | None
    ref: str
    source: str = ""
    ended_by: str | None = None

    def describe(self) -> str:
        if self.ref == "goal":
            return f"{self.term} a goal at ψ's witness time"
        until = f", ended by {self.ended_by}" if self.ended_by else ", never deleted"
        return f"{self.ref[4:]} from {self.source}{until}"


#: check_terms answers per domain signature (bounded: the oldest domain's table goes first)
_ANSWERS: dict[tuple, dict[frozenset[str], tuple[bool, tuple[str, ...]]]] = {}
_MAX_DOMAINS = 64


def _answers(solver: str, terms: Mapping[str, Formula], textless: frozenset[str],
             ontology: Ontology, instances: int | Mapping[str, int], self_check: bool,
             ) -> dict[frozenset[str], tuple[bool, tuple[str, ...]]]:
    if self_check:  # a self-checking checker decides every question itself
        return {}
    key = (solver, tuple(sorted(terms.items(), key=lambda kv: kv[0])), textless,
           tuple(sorted(ontology.parent.items())), ontology.root,
           instances if isinstance(instances, int) else tuple(sorted(instances.items())))
    table = _ANSWERS.pop(key, None)
    if table is None:
        table = {}
        while len(_ANSWERS) >= _MAX_DOMAINS:
            _ANSWERS.pop(next(iter(_ANSWERS)))
    _ANSWERS[key] = table
    return table


def requirements(schedule: Schedule, goals: Iterable[str] = ()) -> list[Requirement]:
    """The terms that hold, with their times (eq. "sat": τ_k on [a_k, b_k]): every term
    occurrence of the schedule — initial scene, effects, side effects, hand terms — over its
    whole interval, not only the windows the action formulas read (each window lies inside its
    occurrence), and the goals at ψ's witness time."""
    out = [Requirement(o.term, o.start, o.end, f"occ:{o.id}", o.source, o.ended_by)
           for o in schedule.occurrences]
    if schedule.goal_time is not None:
        for g in sorted(goals):
            out.append(Requirement(g, schedule.goal_time, schedule.goal_time, "goal"))
    return out


def _fmt(x) -> str:
    if x is None:
        return "…"
    return str(int(x)) if float(x).is_integer() else f"{float(x):g}"


def checker_for(theory, solver: str = DEFAULT_SAT, *, ontology: Ontology | None = None,
                instances: int | Mapping[str, int] = 1,
                self_check: bool | None = None) -> SpatialChecker:
    """A checker over the theory's terms, read from their GSTL text; a text that does not
    parse is an error here (the temporal check may not need it, the layout does). The
    ontology defaults to the one the theory states (part_of/2), else the domain's
    (:func:`gstl.planning.closure.default_ontology`)."""
    from gstl.logic import parse

    terms: dict[str, Formula | None] = {}
    for name, text in sorted(theory.terms.items()):
        if text is None:
            terms[name] = None
            continue
        try:
            terms[name] = parse(text)
        except GstlError as error:
            raise GstlError(f"term {name}: its GSTL text does not parse ({error.message})",
                            file=theory.source) from None
    if ontology is None:
        ontology = theory_ontology(theory) or default_ontology(theory.source)
    return SpatialChecker(terms, solver, ontology=ontology, instances=instances,
                          self_check=self_check, source=theory.source)
