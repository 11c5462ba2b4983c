"""Solving the temporal encoding with pySMT: feasibility, the minimal makespan, the earliest
schedule, minimal unsat cores, and which rule of the task decided an infeasible order.

The groups are assertions guarded by selector literals, so any subset of them can be solved
with assumptions in one solver. The makespan (the end of the last action window) is minimised
by a search on its bound, starting from a lower bound of the difference constraints; the
reported schedule is the earliest one (least solution) at that makespan.

An infeasible order is read in three layers: without the task (the actions' own formulas,
durations and agent order, plus spatial separations), then with ψ, then with the makespan rule.
The first layer that has no schedule decided, and the minimal core is taken over it, so it cites
that rule.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cache

from gstl.errors import GstlError
from gstl.planning.schedule import ActionTiming, Link, Occurrence, Schedule, Window
from gstl.planning.temporal.constraints import (
    Atom_,
    Conj,
    Disj,
    Group,
    Kind,
    Lin,
    ge,
    number_of,
    show,
    until_window,
)
from gstl.planning.temporal.encoder import TemporalEncoder
from gstl.smt import z3_section
from gstl.theory import Number

DEFAULT_SMT = "z3"


@dataclass
class TemporalOutcome:
    feasible: bool
    schedule: Schedule | None = None
    reasons: list[str] = field(default_factory=list)
    conflict: frozenset[str] = frozenset()  # instance labels "a1@1" in the conflict
    core: list[str] = field(default_factory=list)
    kinds: frozenset[Kind] = frozenset()
    #: the task rule that decided an infeasible order: Kind.PSI, Kind.MAKESPAN, or None when
    #: no schedule exists even without the task
    decided_by: Kind | None = None
    timings: dict[str, float] = field(default_factory=dict)


@cache
def available_smt_solvers() -> tuple[str, ...]:
    from pysmt.environment import Environment

    return tuple(sorted(Environment().factory.all_solvers()))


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
            out[v] = number_of(Fraction(c))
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
                out[v] = number_of(Fraction(val.as_fraction()))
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


TASK_KINDS = (Kind.PSI, Kind.MAKESPAN)


def _solve_temporal(enc: TemporalEncoder, solver_name: str, minimise: bool,
                    extra: Sequence[Group]) -> TemporalOutcome:
    if enc.unsupported:
        labels = frozenset().union(*(u[2] for u in enc.unsupported))
        return TemporalOutcome(False, reasons=[u[0] for u in enc.unsupported], conflict=labels,
                               core=[u[0] for u in enc.unsupported],
                               kinds=frozenset({Kind.CAUSAL}))
    groups = list(enc.groups) + list(extra)
    real = any(isinstance(c, Fraction) for c in enc.constants)
    started = time.perf_counter()
    smt = _Smt(enc, groups, solver_name, real)
    active = list(range(len(groups)))
    if not smt.solve(active):
        return _infeasible(enc, smt, groups)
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
        step = 1 if not real else min(Fraction(1, 1000), Fraction(enc.tick))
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


def _infeasible(enc: TemporalEncoder, smt: _Smt, groups: Sequence[Group]) -> TemporalOutcome:
    """Which layer has no schedule first (module docstring), and a minimal core over it."""
    base = [i for i, g in enumerate(groups) if g.kind not in TASK_KINDS]
    with_psi = [i for i, g in enumerate(groups) if g.kind is not Kind.MAKESPAN]
    if not smt.solve(base):
        decided, active = None, base
    elif not smt.solve(with_psi):
        decided, active = Kind.PSI, with_psi
    else:
        decided, active = Kind.MAKESPAN, list(range(len(groups)))
    core = smt.core(active)
    names = [groups[i].name for i in core]
    labels = frozenset().union(*(groups[i].labels for i in core)) if core else frozenset()
    kinds = frozenset(groups[i].kind for i in core)
    return TemporalOutcome(False, reasons=[_conflict_reason(names, decided, enc)],
                           conflict=labels, core=names, kinds=kinds, decided_by=decided)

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
            values[v] = number_of(Fraction(best)) if not isinstance(best, int) else best


def _schedule(enc: TemporalEncoder, values: Mapping[str, Number]) -> Schedule:
    def v(lin: Lin | None) -> Number | None:
        return None if lin is None else number_of(Fraction(lin.value(values)))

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
                                    v(hand.hi), v(inst.duration), windows, tuple(links), params,
                                    tuple(sorted(inst.adds)), tuple(sorted(inst.deletes))))
    return Schedule(tuple(actions), occs, values["makespan"], enc.origin, enc.deadline,
                    values.get(enc.goal_var) if enc.goal_var else None, tuple(enc.notes))


def _conflict_reason(names: Sequence[str], decided: Kind | None, enc: TemporalEncoder) -> str:
    head = "no schedule"
    if decided is Kind.PSI:
        head = f"no schedule satisfies the task ψ = {enc.task_text()}"
    elif decided is Kind.MAKESPAN and enc.deadline is not None:
        head = (f"no schedule lets every action complete by the deadline {show(enc.deadline)} "
                "(makespan ≤ deadline)")
    return f"{head}; constraints in conflict: " + "; ".join(names)

