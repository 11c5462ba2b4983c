"""Search settings of sequential mode: clasp options and the facts ``encodings/heuristic.lp``
reads. They steer the order of decisions only, never which plans exist, so optimal lengths and
the "every shorter horizon refuted" proof stay as they are.

``SEQUENTIAL_OPTIONS`` is the setting chosen by measuring every variant on every shared domain
(``tests/benchmarks/bench_clasp.py``): a setting is kept only where it helps across domains,
else clasp's default stays. Measured (13 tasks of 9 domains, 20 s each; geometric-mean time
ratio to clasp's default over all tasks, a timeout counted as 20 s; solved of 13, default 12):
trendy 1.40, crafty 1.16, jumpy 1.23, handy 1.17 (11), frumpy 1.20 (11), and with
``--heuristic=Domain``: actions false first 1.66 (11), goals latest first 1.80 (10), the relaxed
plan first 1.86 (11). Each configuration lost on most domains (gripper: every domain heuristic
timed out where the default took 5 s; transport: the domain heuristics 4-12x slower); the few
wins (jumpy and handy on miconic, the domain heuristics on blocks and psr-small) were within
30 %. So the default stays: no options, and heuristic.lp is not loaded.
"""

from __future__ import annotations

from collections.abc import Callable

from gstl.planning.bounds import _Indexed, relaxation
from gstl.theory import DomainTheory, Problem

#: clasp options added to every sequential-mode Control (see the module docstring)
SEQUENTIAL_OPTIONS: tuple[str, ...] = ()


def _domain_heuristic() -> bool:
    return "--heuristic=Domain" in SEQUENTIAL_OPTIONS


def phases() -> tuple[str, ...]:
    """The encodings sequential mode adds: heuristic.lp only where clasp reads #heuristic."""
    return ("heuristic",) if _domain_heuristic() else ()


def relaxed_plan(theory: DomainTheory, problem: Problem) -> dict[str, int]:
    """A relaxed plan (delete relaxation, as FF extracts it from the h^max levels): action →
    the level it serves at. Backward from the goals: each open term at level k is served by an
    achiever of cost k whose preconditions all have lower levels (ties: by name). Empty when the
    goals are unreachable."""
    units = relaxation(theory)
    task = _Indexed(units, problem.init)
    value, _ = task.hmax([1] * len(units))
    level = {t: value[i] for t, i in task.id.items()}
    if any(level.get(g, float("inf")) == float("inf") for g in problem.goal):
        return {}
    chosen: dict[str, int] = {}
    open_terms = sorted((int(level[g]), g) for g in problem.goal if level[g] > 0)
    seen = {g for _, g in open_terms}
    while open_terms:
        k, term = open_terms.pop()
        adders = [units[i] for i in task.adders[task.id[term]]]
        if any(u.name in chosen for u in adders):
            continue   # an action already chosen adds it too
        best = min((u for u in adders if all(level[p] < k for p in u.pre)),
                   key=lambda u: u.name)
        chosen[best.name] = k
        for p in sorted(best.pre):
            if level[p] > 0 and p not in seen:
                seen.add(p)
                open_terms.append((int(level[p]), p))
        open_terms.sort()
    return chosen


def facts(theory: DomainTheory, problem: Problem, quote: Callable[[str], str]) -> str:
    """``relaxed_plan(A)`` and ``relaxed_level(A, K)`` for ``heuristic.lp`` (nothing while it
    is not loaded)."""
    if not _domain_heuristic():
        return ""
    lines = []
    for name, k in sorted(relaxed_plan(theory, problem).items()):
        lines += [f"relaxed_plan({quote(name)}).", f"relaxed_level({quote(name)}, {k})."]
    return "\n".join(lines) + ("\n" if lines else "")


class GoalSupport:
    """Rintanen's planning heuristic for SAT ("Planning as satisfiability: heuristics", AIJ
    2012; Madagascar's Mp), as a clingo propagator's ``decide``: the satisficing search's
    decision, whenever the partial assignment leaves a goal or subgoal unsupported, is an action
    that supports it, found backward from the goals at the horizon.

    For each open (term, t), from the goals at the horizon ``horizon``: walk down the steps
    s = t, t-1, ...: if an action of step s that adds the term is true, the term is supported
    and that action's preconditions at s-1 are open in turn; else if the term is false after
    step s-1 (``holds`` false or not in that level), the first free adder of step s is the
    decision; else (true or unassigned) go on below. When no open term needs an action, clasp's
    own choice stands. Ties: goals in name order, depth first, adders in name order.

    It orders decisions only (never which plans exist), so every plan it leads to is one the
    program has. ``stale`` must be set after grounding (new atoms), ``horizon`` before each
    solve.

    Off by default (``Satisficer(heuristic=False)``), by measurement: the first satisficing
    plan, 30 s limit, one task of each of 9 domains, default / with it (seconds/length):
    blocks05 0.43/10, 0.47/10; gripper03 0.27/23, 0.51/23; logistics04 0.25/32, 0.18/27;
    miconic05 1.99/19, 0.80/17; psr-small05 0.37/11, 0.43/11; rovers08 0.56/29, 1.04/29;
    satellite06 1.37/26, 1.14/23; sokoban02 27/35, none; transport03 4.8/19, 4.7/19.
    One solve, sokoban01 with term mutexes at horizon 49: 1488 conflicts in 2.0 s by clasp,
    6255 in 18 s with it (every decision its own, about 2 ms each in Python); transport04
    without term mutexes at horizon 10: 5.4 s, and over 60 s with it. Shorter first plans on
    three domains, slower on two and sokoban lost: not kept. (A propagator in Python pays the
    walk over goals and steps at every decision; Madagascar does it in C, incrementally.)"""

    def __init__(self, theory: DomainTheory, problem: Problem) -> None:
        self.goals = sorted(problem.goal)
        adders: dict[str, list[str]] = {}
        for action in theory.actions.values():
            for term in action.may_add:
                adders.setdefault(term, []).append(action.name)
        self.adders = {t: tuple(sorted(names)) for t, names in adders.items()}
        self.pre = {a.name: tuple(sorted(a.pre)) for a in theory.actions.values()}
        self.horizon = 0
        self.stale = True
        self.do_at: dict[int, dict[str, int]] = {}
        self.holds_at: dict[int, dict[str, int]] = {}
        #: decisions made here (the rest are clasp's)
        self.decisions = 0

    def init(self, init) -> None:  # clingo.PropagateInit
        if not self.stale:
            return
        self.stale = False
        for table, name in ((self.do_at, "do"), (self.holds_at, "holds")):
            table.clear()
            for atom in init.symbolic_atoms.by_signature(name, 2):
                sym = atom.symbol
                table.setdefault(sym.arguments[1].number, {})[_text(sym.arguments[0])] = (
                    init.solver_literal(atom.literal))

    def decide(self, thread_id: int, assignment, fallback: int) -> int:
        value = assignment.value
        empty: dict[str, int] = {}
        seen: set[tuple[str, int]] = set()
        stack = [(g, self.horizon) for g in reversed(self.goals)]
        while stack:
            term, t = stack.pop()
            if (term, t) in seen:
                continue
            seen.add((term, t))
            adders = self.adders.get(term, ())
            while t >= 1:
                lits = self.do_at.get(t, empty)
                free = 0
                support = None
                for a in adders:
                    lit = lits.get(a)
                    if lit is None:
                        continue
                    v = value(lit)
                    if v is True:
                        support = a
                        break
                    if v is None and not free:
                        free = lit
                if support is not None:
                    stack += [(p, t - 1) for p in reversed(self.pre[support])
                              if (p, t - 1) not in seen]
                    break
                below = self.holds_at.get(t - 1, empty).get(term)
                if below is None or value(below) is False:
                    if free:
                        self.decisions += 1
                        return free
                    break
                t -= 1
        return fallback


def _text(sym) -> str:
    return sym.string if sym.type.name == "String" else str(sym)
