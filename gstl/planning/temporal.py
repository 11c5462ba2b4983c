"""The verifier's temporal check (Section 6.2.2, Algorithm 4): an ordered plan → timed schedule.

The plan formula φ = a′₁ ⊔ᵇ a′₂ ⊔ᵇ … (one agent's hand terms strictly ordered), every action's
parametric formula (precondition ⊔ᵒ hand ⊔ᵒ effect) and the task ψ (◇[0,deadline] ∧ goals) are
rewritten into ∧(∨π) with the linear predicates of eq. (smt pi), corrected as the design brief
says, and solved with pySMT (z3 by default, any installed pySMT solver by name):

    π = τ at t          ⇔  α ≤ t ≤ β
    π = ¬τ at t         ⇔  t < α ∨ t > β
    π = □[t1,t2] τ      ⇔  α ≤ t1 ∧ t2 ≤ β
    π = □[t1,t2] ¬τ     ⇔  t2 < α ∨ t1 > β

where [α, β] is the interval of one *occurrence* of τ; each occurrence has its own variables.
◇ becomes ¬□¬ (a witness time); each Allen-until becomes its two □ windows, the Allen relation of
the windows as endpoint inequalities and the boundary conditions of Algorithm 4 (the term that
hands over is false just after the overlap, the one taking over false just before it).

Conventions (they reproduce the paper's worked result exactly, makespan 38):

* Time is discrete (strict ``<`` means a gap of one time step). The origin is 1, the first step
  of a mined signal: the initial scene's terms hold from 1. Allen ``o`` needs strictly earlier
  starts, so the first hand term starts at 2.
* Timing model: the precondition's window overlaps the hand term by the move duration d, the
  hand term overlaps the effect's window by d, the effect starts after the precondition ends, the
  effect's window extends ε = 1 beyond the hand term, and one agent's hand terms are ⊔ᵇ-ordered
  (next start ≥ previous end + 1). d is fixed by ``duration(A, D, D)`` or free in [min, max].
* Causal soundness: every precondition is bound to the occurrence that holds when its step
  starts (from the initial scene or the latest earlier effect), and a deleting action's hand term
  ends that occurrence, so nothing uses it after.
* Effects after deletes: every add effect of an action — the main effect (the effect window of
  its formula) and every side effect (an add with no window, which starts inside the hand term)
  — starts at least one step after each occurrence the same action deletes has ended, and a
  deleted occurrence ends inside the hand term. This is "the effect starts after the
  precondition ends" applied to everything the action changes: without it cup_to_table's side
  effect c_behind_plate could start while c_on_plate still holds (asp/clearing_table), a layout
  no scene has.
* Side effects and the frame axiom: a term the action does not delete persists through it. A
  side effect that contradicts such a standing term (no layout has both; the spatial checker
  decides, pairwise, at encoding time) is *not added*: the older, standing fact wins, and the
  schedule's notes say so, naming both terms. Side effects describe what a move does to the
  neighbours in the context of the demonstrations, and the fact schema has no conditional
  effects to say which context; a standing contrary term is proof that the context is absent.
  The table-setting domain needs this: a1 (cup onto plate) has the side effect s4 = "fork left
  of empty", true where the fork stood beside the cup alone (a1 first, approach B); in a3,a2,a1
  the fork already stands left of the plate (s2star, not deleted by a1), so s4 is false and is
  not added, and the paper's schedule with makespan 38 stands. The other readings were
  rejected: "the newer fact wins" would end s2star, which a1 does not delete (moving the cup
  does not move the fork), and would lose the goal; rejecting the order would contradict the
  paper. Main effects are never defeated: a main effect that contradicts a standing term is a
  spatial conflict of the verifier, reported with both terms. A defeated side effect that a
  later action needs leaves that precondition unsupported, with the defeat as the reason.
  Without a spatial checker (``contradicts=None``) nothing is defeated.
* The deadline bounds both ψ's ◇ and the makespan: the task "set the table within 40 s" is
  done when the goals hold *and* the hand has let go (``finish_by_deadline=False`` keeps ψ only).
* The makespan is the end of the last action window (the effect's ε-window of the last action);
  it is minimised by a search on its bound, starting from a lower bound of the difference
  constraints, and the reported schedule is the earliest one (least solution) at that makespan.

An infeasible order comes back with a minimal unsat core of named constraints (the deadline, a
move's duration, the hand order, …) and the actions they involve, for the proposer's nogood.
"""

from __future__ import annotations

import itertools
import time
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache

from gstl.errors import GstlError
from gstl.logic.ast import (
    Always,
    And,
    Atom,
    Bound,
    Eventually,
    Formula,
    Not,
    Or,
    Until,
    is_spatial,
)
from gstl.planning.schedule import ActionTiming, Link, Occurrence, Schedule, Window
from gstl.smt import z3_section
from gstl.space.allen import Allen, relation
from gstl.theory import Action, DomainTheory, Number, Problem

ORIGIN = 1
EPSILON = 1
DEFAULT_SMT = "z3"

# --------------------------------------------------------------------------- linear constraints


class Lin:
    """``const + Σ coef·var``: a linear expression over the schedule's time variables."""

    __slots__ = ("coefs", "const")

    def __init__(self, coefs: Mapping[str, Number] | None = None, const: Number = 0) -> None:
        self.coefs = {k: v for k, v in (coefs or {}).items() if v != 0}
        self.const = const

    @staticmethod
    def of(x: Lin | str | Number) -> Lin:
        if isinstance(x, Lin):
            return x
        if isinstance(x, str):
            return Lin({x: 1})
        return Lin({}, x)

    def __add__(self, other: Lin | str | Number) -> Lin:
        o = Lin.of(other)
        coefs = dict(self.coefs)
        for k, v in o.coefs.items():
            coefs[k] = coefs.get(k, 0) + v
        return Lin(coefs, self.const + o.const)

    def __neg__(self) -> Lin:
        return Lin({k: -v for k, v in self.coefs.items()}, -self.const)

    def __sub__(self, other: Lin | str | Number) -> Lin:
        return self + (-Lin.of(other))

    def value(self, values: Mapping[str, Number]) -> Number:
        return self.const + sum(v * values[k] for k, v in self.coefs.items())


@dataclass(frozen=True)
class Atom_:
    """``lin ≥ 0`` (or ``lin = 0`` when ``eq``)."""

    lin: Lin
    eq: bool = False


@dataclass(frozen=True)
class Conj:
    parts: tuple

@dataclass(frozen=True)
class Disj:
    parts: tuple


def ge(a: Lin | str | Number, b: Lin | str | Number, c: Number = 0) -> Atom_:
    """a ≥ b + c."""
    return Atom_(Lin.of(a) - Lin.of(b) - c)


def eq(a: Lin | str | Number, b: Lin | str | Number, c: Number = 0) -> Atom_:
    """a = b + c."""
    return Atom_(Lin.of(a) - Lin.of(b) - c, eq=True)


def conj(*parts) -> Conj:
    return Conj(tuple(parts))


def disj(*parts) -> Disj:
    return Disj(tuple(parts))


# --------------------------------------------------------------------------- eq. (smt pi)


def holds_at(alpha: Lin, beta: Lin | None, t: Lin) -> Conj:
    """π = τ at t ⇔ α ≤ t ≤ β (β None: the occurrence persists)."""
    return conj(ge(t, alpha)) if beta is None else conj(ge(t, alpha), ge(beta, t))


def not_at(alpha: Lin, beta: Lin | None, t: Lin) -> Disj:
    """π = ¬τ at t ⇔ t < α ∨ t > β (corrected form; strict = one time step)."""
    if beta is None:
        return disj(ge(alpha, t, 1))
    return disj(ge(alpha, t, 1), ge(t, beta, 1))


def always(alpha: Lin, beta: Lin | None, t1: Lin, t2: Lin) -> Conj:
    """π = □[t1,t2] τ ⇔ α ≤ t1 ∧ t2 ≤ β."""
    return conj(ge(t1, alpha)) if beta is None else conj(ge(t1, alpha), ge(beta, t2))


def always_not(alpha: Lin, beta: Lin | None, t1: Lin, t2: Lin) -> Disj:
    """π = □[t1,t2] ¬τ ⇔ t2 < α ∨ t1 > β (corrected form)."""
    if beta is None:
        return disj(ge(alpha, t2, 1))
    return disj(ge(alpha, t2, 1), ge(t1, beta, 1))


# --------------------------------------------------------------------------- Allen as inequalities


@cache
def _sample(rel: Allen) -> tuple[tuple[int, int], tuple[int, int]]:
    """Two proper intervals standing in ``rel`` (read off the one Allen table)."""
    spans = [(s, e) for s in range(6) for e in range(s + 1, 6)]
    for x, y in itertools.product(spans, repeat=2):
        if relation(x, y) is rel:
            return x, y
    raise AssertionError(rel)


def _sign(a: int, b: int) -> int:
    return (a > b) - (a < b)


def allen_constraints(rel: Allen, w1: tuple[Lin, Lin], w2: tuple[Lin, Lin]) -> list[Atom_]:
    """The endpoint (in)equalities of ``w1 rel w2`` in discrete time (< means one step)."""
    (l1, h1), (l2, h2) = _sample(rel)
    out: list[Atom_] = []
    for (p, q), (sp, sq) in (((w1[0], w2[0]), (l1, l2)), ((w1[0], w2[1]), (l1, h2)),
                             ((w1[1], w2[0]), (h1, l2)), ((w1[1], w2[1]), (h1, h2))):
        s = _sign(sp, sq)
        out.append(eq(p, q) if s == 0 else ge(q, p, 1) if s < 0 else ge(p, q, 1))
    return out


def until_window(rel: Allen, w1: tuple[Lin, Lin], w2: tuple[Lin, Lin]) -> tuple[Lin, Lin]:
    """[α, β] of ``w1 ⊔^rel_[α,β] w2``: the windows' common part, or for b/b⁻¹ the gap's ends
    (the paper's a′₃ ⊔ᵇ_[13,14] a′₂ for a′₃ = [2,13], a′₂ = [14,25])."""
    (l1, h1), (l2, h2) = _sample(rel)
    ends = {l1: w1[0], h1: w1[1], l2: w2[0], h2: w2[1]}
    if rel is Allen.BEFORE:
        return w1[1], w2[0]
    if rel is Allen.AFTER:
        return w2[1], w1[0]
    return ends[max(l1, l2)], ends[min(h1, h2)]


def boundary_points(rel: Allen) -> tuple[tuple[bool, bool], tuple[bool, bool]]:
    """Per window, whether its (start, end) lies inside the other window: there the term must
    change exactly (¬τ just before its start / just after its end), Algorithm 4's boundary
    conditions generalised to every relation."""
    (l1, h1), (l2, h2) = _sample(rel)

    def inside(lo: int, hi: int, ol: int, oh: int) -> tuple[bool, bool]:
        return ol < lo <= oh, ol <= hi < oh

    return inside(l1, h1, l2, h2), inside(l2, h2, l1, h1)


# --------------------------------------------------------------------------- the encoding


@dataclass
class _Occ:
    id: str
    term: str
    alpha: Lin
    beta: Lin | None  # None: persists
    source: str
    ended_by: str | None = None
    hand: bool = False


@dataclass
class _Win:
    term: str
    role: str
    lo: Lin
    hi: Lin
    occ: _Occ
    late: str | None = None  # a free start variable the report pushes to its latest value


@dataclass
class _Inst:
    action: Action
    step: int
    label: str
    agent: str
    duration: Lin
    windows: list[_Win] = field(default_factory=list)
    links: list[tuple[int, Allen, int, Bound | None, Bound | None]] = field(default_factory=list)
    params: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Defeated:
    """A side effect that did not happen: ``term`` of instance ``label`` contradicts the
    standing occurrence ``occurrence`` of ``by``, which the action does not delete."""

    label: str
    term: str
    by: str
    occurrence: str

    def note(self) -> str:
        return (f"side effect {self.term} of {self.label} not added: no layout has it together "
                f"with {self.by} (occurrence {self.occurrence}), which {self.label} does not "
                f"delete; {self.by} persists (frame axiom)")


@dataclass(frozen=True)
class Group:
    """One named constraint of the encoding; the unit of unsat cores."""

    name: str
    formula: object
    labels: frozenset[str]
    kind: str


@dataclass
class TemporalOutcome:
    feasible: bool
    schedule: Schedule | None = None
    reasons: list[str] = field(default_factory=list)
    conflict: frozenset[str] = frozenset()  # instance labels "a1@1" in the conflict
    core: list[str] = field(default_factory=list)
    kinds: frozenset[str] = frozenset()
    timings: dict[str, float] = field(default_factory=dict)


def _label(action: str, step: int) -> str:
    return f"{action}@{step}"


class TermIndex:
    """Parsed GSTL text of every term, to map a formula's operands and ψ's atoms to terms."""

    def __init__(self, theory: DomainTheory) -> None:
        from gstl.logic import parse

        self.names = set(theory.terms)
        self.by_ast: dict[Formula, str] = {}
        self.ast: dict[str, Formula] = {}
        for name, text in theory.terms.items():
            if text is None:
                continue
            try:
                f = parse(text)
            except GstlError:
                continue
            self.ast[name] = f
            self.by_ast.setdefault(f, name)

    def name_of(self, f: Formula, prefer: Iterable[str] = ()) -> str | None:
        if isinstance(f, Atom) and f.name in self.names:
            return f.name
        for name in prefer:
            if self.ast.get(name) == f:
                return name
        return self.by_ast.get(f)


def _number_of(value: Number | float) -> Number:
    if isinstance(value, float):
        value = Fraction(str(value))
    if isinstance(value, Fraction) and value.denominator == 1:
        return int(value)
    return value


def _bound_lin(b: Bound, params: dict[str, str], label: str) -> Lin:
    coefs: dict[str, Number] = {}
    for name, coef in b.terms:
        var = params.setdefault(name, f"{label}.{name}")
        coefs[var] = coefs.get(var, 0) + coef
    return Lin(coefs, b.const)


class TemporalEncoder:
    """Builds the named constraint groups of one candidate (steps of parallel actions)."""

    def __init__(self, theory: DomainTheory, problem: Problem, steps: Sequence[Iterable[str]], *,
                 deadline: Number | None = None, task: Formula | None = None,
                 origin: Number = ORIGIN, epsilon: Number = EPSILON,
                 terms: TermIndex | None = None, finish_by_deadline: bool = True,
                 contradicts: Callable[[str, str], bool] | None = None) -> None:
        self.theory = theory
        self.contradicts = contradicts
        self.defeated: list[Defeated] = []
        self.finish_by_deadline = finish_by_deadline
        self.problem = problem
        self.steps = [sorted(s) for s in steps]
        self.deadline = problem.deadline if deadline is None else deadline
        if self.deadline is not None:
            self.deadline = _number_of(self.deadline)
        self.task = task
        self.origin = origin
        self.epsilon = epsilon
        self.terms = terms or TermIndex(theory)
        self.groups: list[Group] = []
        self.vars: set[str] = set()
        self.window_ends: list[Lin] = []
        self.occs: list[_Occ] = []
        self.insts: list[_Inst] = []
        self.unsupported: list[tuple[str, str, frozenset[str]]] = []
        self.goal_var: str | None = None
        self.notes: list[str] = []
        self.constants: list[Number] = [origin, epsilon]
        if self.deadline is not None:
            self.constants.append(self.deadline)
        self._build()

    # ---------------------------------------------------------------- helpers

    def var(self, name: str) -> str:
        self.vars.add(name)
        return name

    def add(self, name: str, formula, labels: Iterable[str] = (), kind: str = "model") -> None:
        self.groups.append(Group(name, formula, frozenset(labels), kind))

    def _lin(self, lin: Lin) -> Lin:
        for k in lin.coefs:
            self.vars.add(k)
        return lin

    # ---------------------------------------------------------------- build

    def _build(self) -> None:
        current: dict[str, _Occ] = {}
        last: dict[str, _Occ] = {}
        for term in sorted(self.problem.init):
            occ = self._new_occ(term, "init")
            self.add(f"initial scene: {term} holds from time {_show(self.origin)}",
                     conj(eq(occ.alpha, self.origin)), kind="init")
            current[term] = occ
            last[term] = occ
        deleted_by: dict[str, str] = {}
        defeated_by: dict[str, Defeated] = {}
        for k, names in enumerate(self.steps, start=1):
            made: list[tuple[_Inst, list[tuple[str, _Occ | None]]]] = []
            for name in names:
                if name not in self.theory.actions:
                    raise GstlError(f"candidate step {k} names unknown action {name}")
                inst = self._instance(self.theory.actions[name], k)
                bound: list[tuple[str, _Occ | None]] = []
                for term in sorted(inst.action.pre):
                    occ = current.get(term)
                    if occ is None:
                        why = (f"deleted by {deleted_by[term]}" if term in deleted_by
                               else f"the side effect of {defeated_by[term].label} was "
                               f"defeated by {defeated_by[term].by}" if term in defeated_by
                               else "not in the initial scene and added by no earlier step")
                        culprit = deleted_by.get(term) or (
                            defeated_by[term].label if term in defeated_by else None)
                        labels = {inst.label} | ({culprit} if culprit else set())
                        self.unsupported.append((
                            f"precondition {term} of {inst.label} is not supported ({why})",
                            term, frozenset(labels)))
                    bound.append((term, occ))
                made.append((inst, bound))
            # bind windows to occurrences, then apply deletes and adds after the step
            for inst, bound in made:
                self._bind(inst, dict(bound), current)
            for inst, _ in made:
                for term in sorted(inst.action.delete):
                    occ = current.pop(term, None)
                    if occ is not None:
                        occ.ended_by = inst.label
                        deleted_by[term] = inst.label
                        self._end_occ(occ, inst)
            standing = dict(current)  # what holds once the step's deletes are done
            for inst, _ in made:
                ended = [o for o in self.occs if o.ended_by == inst.label and not o.hand]
                for term in sorted(inst.action.add):
                    if term in current:
                        continue  # already holds: the add keeps the occurrence
                    clash = self._defeater(inst, term, standing)
                    if clash is not None:
                        d = Defeated(inst.label, term, clash.term, clash.id)
                        self.defeated.append(d)
                        defeated_by[term] = d
                        self.notes.append(d.note())
                        continue
                    occ = inst_effect = self._effect_occ(inst, term)
                    for gone in ended:  # the effect starts after what the action ends
                        self.add(f"{inst.label}: {term} starts after {gone.term} ends "
                                 f"({inst.label} deletes it)", conj(ge(occ.alpha, gone.beta, 1)),
                                 {inst.label}, kind="causal")
                    prev = last.get(term)
                    if prev is not None and prev.beta is not None:
                        self.add(f"occurrences of {term} do not overlap",
                                 conj(ge(occ.alpha, prev.beta, 1)),
                                 {inst.label} | ({prev.ended_by} if prev.ended_by else set()),
                                 kind="causal")
                    current[term] = inst_effect
                    last[term] = inst_effect
            self.insts.extend(inst for inst, _ in made)
        for inst in self.insts:
            self._encode_instance(inst)
        self._agents()
        self._task()

    def _defeater(self, inst: _Inst, term: str, standing: Mapping[str, _Occ]) -> _Occ | None:
        """The standing occurrence that defeats the side effect ``term`` of ``inst``, if any.

        A side effect (an add without an effect window of the action's formula) that no layout
        can satisfy together with a term the action leaves standing is not added: the frame axiom
        keeps what the action does not delete, and the side effect belongs to a context that
        does not hold here (module docstring). Main effects are never defeated."""
        if self.contradicts is None or any(w.term == term and w.role == "effect"
                                           for w in inst.windows):
            return None
        for name in sorted(standing):
            if name != term and self.contradicts(term, name):
                return standing[name]
        return None

    def _new_occ(self, term: str, source: str, hand: bool = False) -> _Occ:
        idx = len(self.occs)
        oid = f"{term}#{sum(o.term == term for o in self.occs) + 1}"
        a = self.var(f"occ{idx}.start")
        occ = _Occ(oid, term, Lin.of(a), None, source, hand=hand)
        self.occs.append(occ)
        return occ

    def _end_occ(self, occ: _Occ, inst: _Inst) -> None:
        """A deleting action's hand term ends the occurrence."""
        idx = self.occs.index(occ)
        occ.beta = Lin.of(self.var(f"occ{idx}.end"))
        hand = inst.windows[self._hand_index(inst)]
        self.add(f"{inst.label} deletes {occ.term} during its hand term",
                 conj(ge(occ.beta, hand.lo), ge(hand.hi, occ.beta)),
                 {inst.label} | ({occ.source} if occ.source != "init" else set()), kind="causal")
        self.add(f"occurrence {occ.id} of {occ.term} is an interval", conj(ge(occ.beta, occ.alpha)),
                 kind="causal")

    def _effect_occ(self, inst: _Inst, term: str) -> _Occ:
        occ = self._new_occ(term, inst.label)
        for w in inst.windows:
            if w.term == term and w.role == "effect":
                w.occ = occ
        if not any(w.term == term and w.role == "effect" for w in inst.windows):
            hand = inst.windows[self._hand_index(inst)]
            self.add(f"{inst.label} adds {term} during its hand term (side effect)",
                     conj(ge(occ.alpha, hand.lo), ge(hand.hi, occ.alpha)), {inst.label},
                     kind="causal")
        return occ

    @staticmethod
    def _hand_index(inst: _Inst) -> int:
        return next(i for i, w in enumerate(inst.windows) if w.role == "hand")

    # ---------------------------------------------------------------- one action

    def _instance(self, action: Action, step: int) -> _Inst:
        label = _label(action.name, step)
        if action.duration is not None:
            lo, hi = (_number_of(x) for x in action.duration)
            self.constants += [lo, hi]
            d = Lin.of(self.var(f"{label}.d"))
            self.add(f"duration of {action.name}: {_show(lo)}"
                     + ("" if lo == hi else f"..{_show(hi)}") + " per move",
                     conj(eq(d, lo)) if lo == hi else conj(ge(d, lo), ge(hi, d)), {label},
                     kind="duration")
        else:
            d = Lin.of(self.var(f"{label}.d"))
        inst = _Inst(action, step, label, action.agent or label, d)
        chain = self._chain(action)
        if chain is None:
            chain = self._default_chain(action)
        windows, links = chain
        for term, role, lo_b, hi_b in windows:
            lo = self._lin(_bound_lin(lo_b, inst.params, label))
            hi = self._lin(_bound_lin(hi_b, inst.params, label))
            late = None
            if role in ("pre", "cond") and len(lo.coefs) == 1 and lo.const == 0:
                late = next(iter(lo.coefs))
            inst.windows.append(_Win(term, role, lo, hi, None, late))  # type: ignore[arg-type]
        inst.links = links
        if not any(w.role == "hand" for w in inst.windows):
            hand = action.hand_term or f"{action.name}'"
            lo, hi = Lin.of(self.var(f"{label}.hand.lo")), Lin.of(self.var(f"{label}.hand.hi"))
            inst.windows.append(_Win(hand, "hand", lo, hi, None))  # type: ignore[arg-type]
        hw = inst.windows[self._hand_index(inst)]
        hw.occ = self._new_occ(hw.term, label, hand=True)
        hw.occ.beta = Lin.of(self.var(f"occ{self.occs.index(hw.occ)}.end"))
        hw.occ.ended_by = label
        return inst

    def _chain(self, action: Action):
        """The action's formula as □ windows and until links, or None to use the default."""
        if not action.formula:
            return None
        from gstl.logic import parse

        try:
            f = parse(action.formula)
        except GstlError as error:
            self.notes.append(f"formula of {action.name} unparseable ({error}); "
                              "using precondition ⊔ᵒ hand ⊔ᵒ effect")
            return None
        if not isinstance(f, Until) or not all(
                isinstance(op, Always) and is_spatial(op.arg) for op in f.operands):
            self.notes.append(f"formula of {action.name} is not a chain of □ windows; "
                              "using precondition ⊔ᵒ hand ⊔ᵒ effect")
            return None
        windows = []
        prefer = [action.hand_term or "", *sorted(action.pre), *sorted(action.add),
                  *sorted(action.delete)]
        for op in f.operands:
            name = self.terms.name_of(op.arg, prefer)
            if name is None:
                raise GstlError(f"formula of action {action.name}: the spatial term {op.arg} is "
                                "no declared term (add term/1 and gstl/2 facts for it)",
                                file=self.theory.source)
            windows.append((name, self._role(action, name), op.interval.lo, op.interval.hi))
        links = [(k, link.relation, k + 1,
                  None if link.interval is None else link.interval.lo,
                  None if link.interval is None else link.interval.hi)
                 for k, link in enumerate(f.links)]
        return windows, links

    @staticmethod
    def _role(action: Action, term: str) -> str:
        if term == action.hand_term:
            return "hand"
        if term in action.pre:
            return "pre"
        if term in action.add:
            return "effect"
        return "cond"

    def _default_chain(self, action: Action):
        """precondition ⊔ᵒ hand ⊔ᵒ effect, one window per precondition and per added term."""
        windows: list[tuple[str, str, Bound, Bound]] = []
        hand = action.hand_term or f"{action.name}'"
        for t in sorted(action.pre):
            windows.append((t, "pre", Bound.of(f"{t}.lo"), Bound.of(f"{t}.hi")))
        h = len(windows)
        windows.append((hand, "hand", Bound.of("hand.lo"), Bound.of("hand.hi")))
        for t in sorted(action.add - action.pre):
            windows.append((t, "effect", Bound.of(f"{t}.lo"), Bound.of(f"{t}.hi")))
        links = [(i, Allen.OVERLAPS, h, None, None) for i in range(h)]
        links += [(h, Allen.OVERLAPS, j, None, None) for j in range(h + 1, len(windows))]
        return windows, links

    def _bind(self, inst: _Inst, pre: dict[str, _Occ | None], current: dict[str, _Occ]) -> None:
        for w in inst.windows:
            if w.role in ("pre", "cond"):
                w.occ = pre.get(w.term) or current.get(w.term)  # type: ignore[assignment]
                if w.occ is None and w.role == "cond":
                    self.unsupported.append((f"{inst.label} needs {w.term}, which does not hold "
                                             "when its step starts", w.term,
                                             frozenset({inst.label})))
            elif w.role == "effect" and w.term in current and w.term not in inst.action.delete:
                w.occ = current[w.term]  # already holds; the add keeps it

    def _encode_instance(self, inst: _Inst) -> None:
        L = inst.label
        hand_i = self._hand_index(inst)
        hand = inst.windows[hand_i]
        fresh = {id(w.occ) for w in inst.windows
                 if w.occ is not None and (w.occ.source == L)}
        ends_here = {id(w.occ) for w in inst.windows
                     if w.occ is not None and w.occ.ended_by == L}
        for w in inst.windows:
            self.window_ends.append(w.hi)
            self.add(f"{L}: the window [{_show_lin(w.lo)}, {_show_lin(w.hi)}] of {w.term} is an "
                     "interval", conj(ge(w.hi, w.lo), ge(w.lo, self.origin)), {L}, kind="window")
            if w.occ is None:
                continue
            if w.role == "hand":
                self.add(f"{L}: hand term {w.term} holds exactly during the action",
                         conj(eq(w.occ.alpha, w.lo), eq(w.occ.beta, w.hi)), {L}, kind="window")
            else:
                src = {w.occ.source} - {"init"}
                self.add(f"{L}: □ {w.term} throughout its window (occurrence {w.occ.id} "
                         f"from {w.occ.source})",
                         always(w.occ.alpha, w.occ.beta, w.lo, w.hi), {L} | src, kind="window")
        pre = [w for w in inst.windows if w.role == "pre"]
        eff = [w for w in inst.windows if w.role == "effect"]
        for i, rel, j, alo, ahi in inst.links:
            w1, w2 = inst.windows[i], inst.windows[j]
            self.add(f"{L}: window of {w1.term} {rel.value} window of {w2.term} (⊔{rel.value})",
                     conj(*allen_constraints(rel, (w1.lo, w1.hi), (w2.lo, w2.hi))), {L},
                     kind="allen")
            ulo, uhi = until_window(rel, (w1.lo, w1.hi), (w2.lo, w2.hi))
            for b, target in ((alo, ulo), (ahi, uhi)):
                if b is not None:
                    self.add(f"{L}: until window of ⊔{rel.value}",
                             conj(eq(self._lin(_bound_lin(b, inst.params, L)), target)), {L},
                             kind="allen")
            (s1, e1), (s2, e2) = boundary_points(rel)
            for w, starts, ends in ((w1, s1, e1), (w2, s2, e2)):
                if w.occ is None:
                    continue
                if starts and id(w.occ) in fresh:
                    self.add(f"{L}: {w.term} starts with its window (boundary of ⊔{rel.value}: "
                             f"¬{w.term} just before)",
                             not_at(w.occ.alpha, w.occ.beta, w.lo - 1), {L}, kind="boundary")
                if ends and id(w.occ) in ends_here:
                    self.add(f"{L}: {w.term} ends with its window (boundary of ⊔{rel.value}: "
                             f"¬{w.term} just after)",
                             not_at(w.occ.alpha, w.occ.beta, w.hi + 1), {L}, kind="boundary")
            if rel is Allen.OVERLAPS and (w1.role == "hand" or w2.role == "hand"):
                what = (f"precondition {w1.term} overlaps hand term {w2.term}" if w2.role == "hand"
                        else f"hand term {w1.term} overlaps effect {w2.term}")
                self.add(f"{L}: {what} by the move duration of {inst.action.name}",
                         conj(eq(w1.hi - w2.lo, inst.duration)), {L}, kind="duration")
            if w1.role == "hand" and w2.role == "effect":
                self.add(f"{L}: effect {w2.term} lasts ε={_show(self.epsilon)} beyond the hand "
                         "term", conj(eq(w2.hi, w1.hi, self.epsilon)), {L}, kind="model")
        for p in pre:
            for e in eff:
                self.add(f"{L}: effect {e.term} starts after precondition {p.term} ends",
                         conj(ge(e.lo, p.hi, 1)), {L}, kind="model")
        del hand

    def _agents(self) -> None:
        """φ: one agent's hand terms in step order, each ⊔ᵇ the next."""
        by_agent: dict[str, list[_Inst]] = {}
        for inst in self.insts:
            by_agent.setdefault(inst.agent, []).append(inst)
        for agent, insts in by_agent.items():
            for x, y in zip(insts, insts[1:], strict=False):
                hx = x.windows[self._hand_index(x)]
                hy = y.windows[self._hand_index(y)]
                self.add(f"agent {agent}: {x.label} ⊔ᵇ {y.label} (one hand does one thing at a "
                         "time)", conj(*allen_constraints(Allen.BEFORE, (hx.lo, hx.hi),
                                                          (hy.lo, hy.hi))),
                         {x.label, y.label}, kind="agent")

    # ---------------------------------------------------------------- the task ψ

    def task_text(self) -> str:
        if self.task is not None:
            return str(self.task)
        goals = " & ".join(sorted(self.problem.goal))
        if self.deadline is None:
            return f"<> ({goals})"
        return f"<>_[0,{_show(self.deadline)}] ({goals})"

    def _task(self) -> None:
        labels = {i.label for i in self.insts}
        if self.deadline is not None and self.finish_by_deadline and self.window_ends:
            self.add(f"every action completes by the deadline {_show(self.deadline)} "
                     "(makespan ≤ deadline)",
                     conj(*(ge(self.deadline, hi) for hi in self.window_ends)), labels,
                     kind="task")
        if self.task is None:
            goals = [Atom(g) for g in sorted(self.problem.goal)]
            if not goals:
                return
            body: Formula = goals[0]
            for g in goals[1:]:
                body = And(body, g)
            if self.deadline is None:
                w = self.var("task.witness")
                self.goal_var = w
                self.add(f"task ψ = {self.task_text()} (no deadline)",
                         conj(self._enc(body, Lin.of(w), labels)), labels, kind="task")
                return
            from gstl.logic.ast import interval

            formula: Formula = Eventually(interval(0, self.deadline), body)
        else:
            formula = self.task
        name = f"task ψ = {self.task_text()}"
        if self.deadline is not None:
            name += f" (deadline {_show(self.deadline)})"
        self.add(name, self._enc(formula, Lin.of(0), labels, top=True), labels, kind="task")

    def _occs_of(self, term: str) -> list[_Occ]:
        return [o for o in self.occs if o.term == term and not o.hand]

    def _term_name(self, f: Formula) -> str | None:
        return self.terms.name_of(f)

    def _enc(self, f: Formula, t: Lin, labels, top: bool = False, neg: bool = False):
        """ψ in ∧(∨π) at time t; ◇ (= ¬□¬) gets a witness time (only outside □)."""
        name = self._term_name(f) if is_spatial(f) else None
        if name is not None:
            occs = self._occs_of(name)
            if neg:
                return conj(*(not_at(o.alpha, o.beta, t) for o in occs))
            return disj(*(holds_at(o.alpha, o.beta, t) for o in occs))
        if isinstance(f, Not):
            return self._enc(f.arg, t, labels, top, not neg)
        if isinstance(f, And | Or):
            parts = (self._enc(f.left, t, labels, top, neg),
                     self._enc(f.right, t, labels, top, neg))
            return conj(*parts) if isinstance(f, And) != neg else disj(*parts)
        if isinstance(f, Eventually | Always) and (isinstance(f, Eventually) != neg):
            lo, hi = (_number_of(f.interval.lo.value()), _number_of(f.interval.hi.value()))
            w = self.var(f"task.witness{len([v for v in self.vars if v.startswith('task.')])}")
            if self.goal_var is None:
                self.goal_var = w
            return conj(ge(w, t, lo), ge(t + hi, w), self._enc(f.arg, Lin.of(w), labels, top, neg))
        if isinstance(f, Always | Eventually):
            lo, hi = (_number_of(f.interval.lo.value()), _number_of(f.interval.hi.value()))
            # □[lo,hi] over a term (or a conjunction of terms / negated terms)
            return self._always(f.arg, t + lo, t + hi, neg)
        raise GstlError(f"task formula: cannot encode {f} (use ◇/□ over terms, ∧, ∨, ¬)")

    def _always(self, f: Formula, t1: Lin, t2: Lin, neg: bool):
        name = self._term_name(f) if is_spatial(f) else None
        if name is not None:
            occs = self._occs_of(name)
            if neg:
                return conj(*(always_not(o.alpha, o.beta, t1, t2) for o in occs))
            return disj(*(always(o.alpha, o.beta, t1, t2) for o in occs))
        if isinstance(f, Not):
            return self._always(f.arg, t1, t2, not neg)
        if isinstance(f, And) and not neg:
            return conj(self._always(f.left, t1, t2, neg), self._always(f.right, t1, t2, neg))
        if isinstance(f, Or) and neg:
            return conj(self._always(f.left, t1, t2, neg), self._always(f.right, t1, t2, neg))
        raise GstlError(f"task formula: □ over {f} is not supported (□ over terms and their "
                        "conjunction only)")


def check_task(task: Formula, theory: DomainTheory, terms: TermIndex | None = None) -> None:
    """Every atom of ψ must name a term (or be a term's GSTL text): else a clear error."""
    index = terms or TermIndex(theory)
    unknown: list[str] = []

    def go(f: Formula) -> None:
        if is_spatial(f) and index.name_of(f) is not None:
            return
        if isinstance(f, Atom):
            unknown.append(f.name)
            return
        if is_spatial(f) and not isinstance(f, Not | And | Or):
            unknown.append(str(f))
            return
        for child in f.children():
            go(child)

    go(task)
    if unknown:
        raise GstlError(f"task formula mentions unknown term(s) {', '.join(sorted(set(unknown)))} "
                        f"(known terms: {', '.join(sorted(index.names))})")


def _show(x: Number) -> str:
    if isinstance(x, Fraction):
        return str(int(x)) if x.denominator == 1 else f"{float(x):g}"
    return str(x)


def _show_lin(lin: Lin) -> str:
    parts = [k.split(".", 1)[-1] if c == 1 else f"{_show(c)}·{k.split('.', 1)[-1]}"
             for k, c in lin.coefs.items()]
    if lin.const or not parts:
        parts.append(_show(lin.const))
    return "+".join(parts)


# --------------------------------------------------------------------------- solving with pySMT


def available_smt_solvers() -> list[str]:
    from pysmt.shortcuts import get_env

    return sorted(get_env().factory.all_solvers())


def check_smt_solver(name: str) -> None:
    names = available_smt_solvers()
    if name not in names:
        raise GstlError(f"SMT solver {name!r} is not installed for pySMT "
                        f"(available: {', '.join(names) or 'none'})")


class _Smt:
    """The groups as pySMT assertions guarded by selector literals (assumptions)."""

    def __init__(self, enc: TemporalEncoder, groups: Sequence[Group], solver_name: str,
                 real: bool) -> None:
        from pysmt.environment import Environment
        from pysmt.typing import BOOL, INT, REAL

        check_smt_solver(solver_name)
        # A private environment per check: the global one accumulates every formula the process
        # ever built, and the solver's choices then depend on what ran before (test order).
        self.env = Environment()
        self.mgr = self.env.formula_manager
        self.real = real
        typ = REAL if real else INT
        prefix = "r!" if real else "i!"  # one pySMT environment: one type per symbol name
        self.syms = {v: self.mgr.Symbol(prefix + v, typ) for v in sorted(enc.vars | {"makespan"})}
        self.solver = self.env.factory.Solver(name=solver_name,
                                              logic="QF_LRA" if real else "QF_LIA")
        self.solver_name = solver_name
        self.sels = []
        self.group_of = {}
        m = self.mgr
        self.solver.add_assertion(m.And([m.GE(s, self.num(0)) for s in self.syms.values()]))
        mk = self.syms["makespan"]
        hard = [self.atom(ge(Lin.of("makespan"), hi)) for hi in enc.window_ends]
        for i, g in enumerate(groups):
            sel = m.Symbol(f"g!{i}", BOOL)
            self.sels.append(sel)
            self.group_of[sel] = i
            hard.append(m.Implies(sel, self.tree(g.formula)))
        self.solver.add_assertion(m.And(hard))  # one conversion walk for the whole encoding
        self.mk = mk

    def num(self, x: Number):
        if self.real:
            return self.mgr.Real(Fraction(x))
        return self.mgr.Int(int(x))

    def lin(self, lin: Lin):
        m = self.mgr
        terms = [m.Times(self.num(c), self.syms[k]) if c != 1 else self.syms[k]
                 for k, c in lin.coefs.items()]
        return m.Plus(terms) if terms else self.num(0), lin.const

    def atom(self, a: Atom_):
        expr, const = self.lin(a.lin)
        rhs = self.num(-const)
        return self.mgr.Equals(expr, rhs) if a.eq else self.mgr.GE(expr, rhs)

    def tree(self, f):
        m = self.mgr
        if isinstance(f, Atom_):
            return self.atom(f)
        if isinstance(f, Conj):
            return m.And([self.tree(p) for p in f.parts]) if f.parts else m.TRUE()
        return m.Or([self.tree(p) for p in f.parts]) if f.parts else m.FALSE()

    def solve(self, active: Sequence[int], bound: Number | None = None) -> bool:
        assumptions = [self.sels[i] for i in active]
        if bound is None:
            return self.solver.solve(assumptions)
        self.solver.push()
        try:
            self.solver.add_assertion(self.mgr.LE(self.mk, self.num(bound)))
            ok = self.solver.solve(assumptions)
            if ok:
                self.last = self.values()
            return ok
        finally:
            self.solver.pop()

    def values(self) -> dict[str, Number]:
        native = getattr(self.solver, "z3", None)
        if native is not None:  # one model, read natively: pySMT's get_value per symbol is slow
            try:
                return self._native_values(native)
            except Exception:  # pragma: no cover - fall back to the portable path
                pass
        out: dict[str, Number] = {}
        for v, s in self.syms.items():
            c = self.solver.get_value(s).constant_value()
            out[v] = _number_of(Fraction(c))
        return out

    def _native_values(self, native) -> dict[str, Number]:
        model = native.model()
        if not hasattr(self, "_z3vars"):
            convert = self.solver.converter.convert
            self._z3vars = {v: convert(s) for v, s in self.syms.items()}
        out: dict[str, Number] = {}
        for v, z in self._z3vars.items():
            val = model.eval(z, model_completion=True)
            if self.real:
                out[v] = _number_of(Fraction(val.as_fraction()))
            else:
                out[v] = val.as_long()
        return out

    def core(self, active: Sequence[int]) -> list[int]:
        """A minimal unsat core over the active groups (solver core, then deletion)."""
        core = list(active)
        native = getattr(self.solver, "z3", None)
        if native is not None:
            try:
                names = {str(c) for c in native.unsat_core()}
                found = [i for i in active if f"g!{i}" in names]
                if found and not self.solve(found):
                    core = found
            except Exception:  # pragma: no cover - solver without cores
                pass
        k = 0
        while k < len(core):
            trial = core[:k] + core[k + 1:]
            if not self.solve(trial):
                core = trial
            else:
                k += 1
        return core


def _difference(a: Atom_):
    """(x, y, c) for x - y ≥ c ... normalised; None when not a difference constraint."""
    items = list(a.lin.coefs.items())
    if len(items) == 1 and abs(items[0][1]) == 1:
        return items
    if len(items) == 2 and sorted(c for _, c in items) == [-1, 1]:
        return items
    return None


def _chosen(f, values: Mapping[str, Number], out: list[Atom_]) -> None:
    if isinstance(f, Atom_):
        out.append(f)
    elif isinstance(f, Conj):
        for p in f.parts:
            _chosen(p, values, out)
    else:
        for p in f.parts:
            if _true(p, values):
                _chosen(p, values, out)
                return
        raise AssertionError("model satisfies no disjunct")


def _true(f, values) -> bool:
    if isinstance(f, Atom_):
        v = f.lin.value(values)
        return v == 0 if f.eq else v >= 0
    if isinstance(f, Conj):
        return all(_true(p, values) for p in f.parts)
    return any(_true(p, values) for p in f.parts)


def least_solution(atoms: Sequence[Atom_], variables: Iterable[str]) -> dict[str, Number] | None:
    """The pointwise least solution ≥ 0 of difference constraints (longest paths), or None if
    some constraint is not a difference constraint or the system has a positive cycle."""
    edges: dict[str, list[tuple[str, Number]]] = {}
    val: dict[str, Number] = {v: 0 for v in variables}
    uppers: list[Atom_] = []
    fixed: dict[str, Number] = {}
    for a in atoms:  # x = c fixes x (a move's duration): substitute it first
        if a.eq and len(a.lin.coefs) == 1:
            (k, c), = a.lin.coefs.items()
            fixed[k] = Fraction(-a.lin.const, c) if not isinstance(c, int) or c not in (1, -1) \
                else -a.lin.const * c
    if fixed:
        original = atoms
        atoms = []
        for a in original:
            const = a.lin.const + sum(c * fixed[k] for k, c in a.lin.coefs.items() if k in fixed)
            rest = {k: c for k, c in a.lin.coefs.items() if k not in fixed}
            atoms.append(Atom_(Lin(rest, const), a.eq))
        val.update(fixed)

    def edge(src: str, dst: str, w: Number) -> None:  # dst ≥ src + w
        edges.setdefault(src, []).append((dst, w))

    for a in atoms:
        if not a.lin.coefs:
            if not _true(a, {}):
                return None
            continue
        items = _difference(a)
        if items is None:
            return None
        forms = [a.lin] + ([-a.lin] if a.eq else [])
        for lin in forms:
            pos = [k for k, c in lin.coefs.items() if c > 0]
            negs = [k for k, c in lin.coefs.items() if c < 0]
            if pos and negs:
                edge(negs[0], pos[0], -lin.const)  # x - y + c ≥ 0 → x ≥ y - c
            elif pos:
                val[pos[0]] = max(val.get(pos[0], 0), -lin.const)
            else:
                uppers.append(Atom_(lin))
    queue = deque(val)
    inq = set(val)
    budget = (len(val) + 1) * (sum(len(e) for e in edges.values()) + 1) + 10
    while queue:
        budget -= 1
        if budget < 0:
            return None
        y = queue.popleft()
        inq.discard(y)
        for x, w in edges.get(y, ()):
            if val[y] + w > val.get(x, 0):
                val[x] = val[y] + w
                if x not in inq:
                    queue.append(x)
                    inq.add(x)
    if not all(_true(a, val) for a in atoms):
        return None
    if fixed and not all(_true(a, val) for a in original):
        return None
    return val


def solve_temporal(enc: TemporalEncoder, solver_name: str = DEFAULT_SMT, *,
                   minimise: bool = True, extra: Sequence[Group] = ()) -> TemporalOutcome:
    """Solve the encoding; minimal makespan and earliest schedule, or a minimal conflict."""
    return z3_section(_solve_temporal, enc, solver_name, minimise, extra)


def _solve_temporal(enc: TemporalEncoder, solver_name: str, minimise: bool,
                    extra: Sequence[Group]) -> TemporalOutcome:
    if enc.unsupported:
        labels = frozenset().union(*(u[2] for u in enc.unsupported))
        return TemporalOutcome(False, reasons=[u[0] for u in enc.unsupported], conflict=labels,
                               core=[u[0] for u in enc.unsupported], kinds=frozenset({"causal"}))
    groups = list(enc.groups) + list(extra)
    real = any(isinstance(c, Fraction) for c in enc.constants)
    started = time.perf_counter()
    smt = _Smt(enc, groups, solver_name, real)
    active = list(range(len(groups)))
    if not smt.solve(active):
        core = smt.core(active)
        names = [groups[i].name for i in core]
        labels = frozenset().union(*(groups[i].labels for i in core)) if core else frozenset()
        kinds = frozenset(groups[i].kind for i in core)
        return TemporalOutcome(False, reasons=[_conflict_reason(names, kinds, enc)],
                               conflict=labels, core=names, kinds=kinds)
    values = smt.values()
    solved = time.perf_counter()
    # The conjunctive difference constraints give a lower bound on the makespan.
    makespan_atoms = [ge(Lin.of("makespan"), hi) for hi in enc.window_ends]
    conj_atoms: list[Atom_] = list(makespan_atoms)
    for g in groups:
        _conjunctive(g.formula, conj_atoms)
    allvars = set(smt.syms)
    lower = least_solution(conj_atoms, allvars)
    best = values
    if minimise:
        chosen = _choose(groups, makespan_atoms, values)
        least = least_solution(chosen, allvars)
        if least is not None:
            best = least
        hi = best["makespan"]
        lo = lower["makespan"] if lower is not None else 0
        step = 1 if not real else Fraction(1, 1000)
        while hi - lo >= step and hi > lo:
            mid = lo + (hi - lo) / 2 if real else (lo + hi) // 2
            if smt.solve(active, mid):
                cand = smt.last
                least = least_solution(_choose(groups, makespan_atoms, cand), allvars)
                best = least if least is not None else cand
                hi = best["makespan"]
            else:
                lo = mid + (0 if real else 1)
    else:
        least = least_solution(_choose(groups, makespan_atoms, values), allvars)
        best = least if least is not None else values
    chosen = _choose(groups, makespan_atoms, best)
    _push_late(enc, chosen, best)
    done = time.perf_counter()
    return TemporalOutcome(True, schedule=_schedule(enc, best),
                           timings={"solve": solved - started, "optimise": done - solved})


def _conjunctive(f, out: list[Atom_]) -> None:
    if isinstance(f, Atom_):
        out.append(f)
    elif isinstance(f, Conj):
        for p in f.parts:
            _conjunctive(p, out)
    elif isinstance(f, Disj) and len(f.parts) == 1:
        _conjunctive(f.parts[0], out)


def _choose(groups: Sequence[Group], base: Sequence[Atom_], values) -> list[Atom_]:
    out = list(base)
    for g in groups:
        _chosen(g.formula, values, out)
    return out


def _push_late(enc: TemporalEncoder, atoms: Sequence[Atom_], values: dict[str, Number]) -> None:
    """Report each precondition window from one step before its hand term, the paper's
    □[t_i0, …] with c_i = 1, instead of from the start of the occurrence: any start between the
    two satisfies every constraint, the latest reads best (s2 [13,19] beside a′₂ [14,25])."""
    late = {w.late for inst in enc.insts for w in inst.windows if w.late}
    for v in late:
        best: Number | None = None
        for a in atoms:
            c = a.lin.coefs.get(v)
            if c is None:
                continue
            forms = [a.lin, -a.lin] if a.eq else [a.lin]
            for lin in forms:
                c = lin.coefs[v]
                if c < 0:  # c·v + rest ≥ 0 → v ≤ rest / -c
                    rest = lin.value({**values, v: 0})
                    cap = rest / -c
                    best = cap if best is None else min(best, cap)
        if best is not None and best > values[v]:
            values[v] = _number_of(Fraction(best)) if not isinstance(best, int) else best


def _schedule(enc: TemporalEncoder, values: Mapping[str, Number]) -> Schedule:
    def v(lin: Lin | None) -> Number | None:
        return None if lin is None else _number_of(Fraction(lin.value(values)))

    occs = tuple(Occurrence(o.id, o.term, v(o.alpha), v(o.beta), o.source, o.ended_by, o.hand)
                 for o in enc.occs)
    actions = []
    for inst in enc.insts:
        windows = tuple(Window(w.term, w.role, v(w.lo), v(w.hi),
                               w.occ.id if w.occ is not None else "")
                        for w in inst.windows)
        links = []
        for i, rel, j, _, _ in inst.links:
            w1, w2 = inst.windows[i], inst.windows[j]
            ulo, uhi = until_window(rel, (w1.lo, w1.hi), (w2.lo, w2.hi))
            links.append(Link(i, rel, j, v(ulo), v(uhi)))
        params = {p: values[var] for p, var in inst.params.items() if var in values}
        hand = inst.windows[TemporalEncoder._hand_index(inst)]
        actions.append(ActionTiming(inst.action.name, inst.step, inst.action.agent, v(hand.lo),
                                    v(hand.hi), v(inst.duration), windows, tuple(links), params))
    return Schedule(tuple(actions), occs, values["makespan"], enc.origin, enc.deadline,
                    values.get(enc.goal_var) if enc.goal_var else None,
                    tuple(d.note() for d in enc.defeated))


def _conflict_reason(names: Sequence[str], kinds: frozenset[str], enc: TemporalEncoder) -> str:
    head = "no schedule"
    if "task" in kinds and enc.deadline is not None:
        head = f"no schedule meets the deadline {_show(enc.deadline)}"
    return f"{head}; constraints in conflict: " + "; ".join(names)
