"""The verifier's spatial check (Section 6.2.2, eq. "sat"): can the layout a schedule demands exist?

For each stretch of time between consecutive events of the schedule (an occurrence starts or
ends), the spatial terms that hold there become CNF (design brief, "Spatial SAT check") solved by
PySAT (CaDiCaL by default). "Hold" means every term occurrence of the schedule over its whole
interval — the initial scene, main and side effects, hand terms, persisting ones to the end of
the plan — not only the windows the action formulas read; every window lies inside its
occurrence, so this is the stronger check. The encoding:

* Boolean variables "pair (u, v) stands in basic relation R on axis k", exactly one per pair and
  axis; only pairs u < v get variables, (v, u) reads the converse, so converses agree by
  construction;
* the Allen composition table (:func:`gstl.space.allen.composition_table`) as clauses over every
  triple: r(u,v) = R₁ ∧ r(v,w) = R₂ → r(u,w) ∈ R₁∘R₂ — for basic relations this path consistency
  is exactly realisability, axis by axis;
* domain closure: the objects are one per type named by an atom of the theory's terms (``cup``,
  ``plate``, …), each of exactly that type; ``adj(u, v)`` says u and v are neighbours (within ε),
  free otherwise;
* a required term is its GSTL read over these objects: ``C_E^2 (fork & N_E^left plate)`` is
  adj(fork, plate) ∧ r(fork, plate) ∈ left (a disjunction over the relation triples the direction
  admits, from :data:`gstl.space.directions.DIRECTIONS`); ``N_E^dir empty`` says no neighbour in
  that direction; the hand terms' ⟨*,*,*⟩ only need adjacency.

Each required term is one assumption literal, so UNSAT names the terms in conflict (the core).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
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
    Quant,
    atoms,
)
from gstl.planning.schedule import Schedule
from gstl.space.allen import ALL, Allen, composition_table

DEFAULT_SAT = "cadical153"
_RELS: tuple[Allen, ...] = tuple(Allen)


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
    unchecked: tuple[str, ...] = ()


class SpatialChecker:
    """One SAT instance per domain: the relation algebra once, one literal per term."""

    def __init__(self, terms: dict[str, Formula | None], solver: str = DEFAULT_SAT) -> None:
        from pysat.solvers import Solver

        check_sat_solver(solver)
        self.solver_name = solver
        self.terms = {k: v for k, v in terms.items() if v is not None}
        types: set[str] = set()
        for f in self.terms.values():
            types |= atoms(f)
        self.objects: tuple[str, ...] = tuple(sorted(types))
        self.index = {o: i for i, o in enumerate(self.objects)}
        self._top = 0
        self.clauses: list[list[int]] = []
        self.rel: dict[tuple[int, int, int, Allen], int] = {}
        self.adj: dict[tuple[int, int], int] = {}
        self._algebra()
        self.solver = Solver(name=solver, bootstrap_with=self.clauses)
        self.clauses = []
        self.literal: dict[str, int | bool | None] = {}
        self._known: dict[frozenset[str], tuple[bool, tuple[str, ...]]] = {}
        self.unchecked: set[str] = set()

    # ------------------------------------------------------------------ variables

    def _new(self) -> int:
        self._top += 1
        return self._top

    def r(self, u: int, v: int, k: int, rel: Allen) -> int:
        if u < v:
            return self.rel[u, v, k, rel]
        return self.rel[v, u, k, rel.converse]

    def a(self, u: int, v: int) -> int:
        return self.adj[min(u, v), max(u, v)]

    def _algebra(self) -> None:
        n = len(self.objects)
        for u, v in itertools.combinations(range(n), 2):
            self.adj[u, v] = self._new()
            for k in range(3):
                lits = []
                for rel in _RELS:
                    self.rel[u, v, k, rel] = lit = self._new()
                    lits.append(lit)
                self.clauses.append(lits)
                self.clauses.extend([-x, -y] for x, y in itertools.combinations(lits, 2))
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
                        self.clauses.append([-self.r(u, v, k, r1), -self.r(v, w, k, r2)]
                                            + [self.r(u, w, k, r3) for r3 in comp])

    # ------------------------------------------------------------------ Tseitin over terms

    def _and(self, lits: Iterable[int | bool]) -> int | bool:
        out: list[int] = []
        for x in lits:
            if x is False:
                return False
            if x is not True:
                out.append(x)
        if not out:
            return True
        if len(out) == 1:
            return out[0]
        g = self._new()
        self.clauses.extend([-g, x] for x in out)
        self.clauses.append([g] + [-x for x in out])
        return g

    def _or(self, lits: Iterable[int | bool]) -> int | bool:
        out: list[int] = []
        for x in lits:
            if x is True:
                return True
            if x is not False:
                out.append(x)
        if not out:
            return False
        if len(out) == 1:
            return out[0]
        g = self._new()
        self.clauses.extend([g, -x] for x in out)
        self.clauses.append([-g] + out)
        return g

    @staticmethod
    def _not(x: int | bool) -> int | bool:
        return (not x) if isinstance(x, bool) else -x

    def _in_dir(self, v: int, u: int, direction) -> int | bool:
        axes = []
        for k, allowed in enumerate(direction):
            if frozenset(allowed) == ALL:
                continue
            axes.append(self._or(self.r(v, u, k, rel) for rel in allowed))
        return self._and(axes)

    def _enc(self, f: Formula, v: int) -> int | bool:
        if isinstance(f, Atom):
            return self.objects[v] == f.name
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return self._not(self._enc(f.arg, v))
        if isinstance(f, And):
            return self._and([self._enc(f.left, v), self._enc(f.right, v)])
        if isinstance(f, Or):
            return self._or([self._enc(f.left, v), self._enc(f.right, v)])
        if isinstance(f, Neighbor):
            others = [u for u in range(len(self.objects)) if u != v]
            if isinstance(f.scope, NodeSet):
                others = [u for u in others if self.objects[u] in f.scope.nodes]
            near = {u: self._and([self.a(v, u), self._in_dir(v, u, f.direction.relations)])
                    for u in others}
            if isinstance(f.arg, Empty):
                return self._and(self._not(near[u]) for u in others)
            if f.scope is Quant.EXISTS:
                return self._or(self._and([near[u], self._enc(f.arg, u)]) for u in others)
            return self._and(self._or([self._not(near[u]), self._enc(f.arg, u)])
                             for u in others)
        raise _Unsupported(type(f).__name__)

    def term_literal(self, name: str) -> int | bool | None:
        """The literal that is true iff term ``name`` holds (None: not checkable here)."""
        if name in self.literal:
            return self.literal[name]
        f = self.terms.get(name)
        lit: int | bool | None
        if f is None:
            lit = None
        else:
            inner = f
            while isinstance(inner, Child) and inner.scope is Quant.EXISTS:
                inner = inner.arg
            try:
                lit = self._or(self._enc(inner, v) for v in range(len(self.objects)))
            except _Unsupported:
                lit = None
        if lit is None:
            self.unchecked.add(name)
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
            if isinstance(lit, int) and not isinstance(lit, bool):
                lits.setdefault(lit, name)
        if self.solver.solve(assumptions=list(lits)):
            return True, ()
        core = self.solver.get_core() or list(lits)
        return False, tuple(sorted({lits[x] for x in core if x in lits}))

    def check(self, schedule: Schedule, goals: Iterable[str] = ()) -> SpatialOutcome:
        """Every stretch between consecutive events of the schedule: all term occurrences that
        hold there (hand terms included) must be satisfiable together."""
        reqs = requirements(schedule, goals)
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
                return SpatialOutcome(False, stretches, conflict, (t, end), [reason], refs,
                                      tuple(sorted(self.unchecked)))
        return SpatialOutcome(True, stretches, unchecked=tuple(sorted(self.unchecked)))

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


class _Unsupported(Exception):
    pass


def _fmt(x) -> str:
    if x is None:
        return "…"
    return str(int(x)) if float(x).is_integer() else f"{float(x):g}"


def checker_for(theory, solver: str = DEFAULT_SAT) -> SpatialChecker:
    """A checker over the theory's terms (parsed from their GSTL text; unparsed ones skipped)."""
    from gstl.planning.temporal import TermIndex

    index = TermIndex(theory)
    return SpatialChecker(dict(index.ast), solver)
