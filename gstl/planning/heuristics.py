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
