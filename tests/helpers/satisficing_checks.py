"""The satisficing search's contract on a tiny task, shared by its test modules: plans strictly
shorter each time, each valid by the simulator, and optimal whenever the search says it proved so
(against the breadth-first reference)."""

from __future__ import annotations

from gstl.planning.reference import minimal_horizon
from gstl.planning.satisficing import Satisficer
from gstl.planning.simulator import simulate_sequence


def check(theory, problem, semantics, inertia=True, search_class=Satisficer,
          schedule="work"):
    # tiny tasks: the search ends long before the (generous) limit, by proof or exhaustion
    search = search_class(theory, problem, time_limit=120, max_horizon=6, semantics=semantics,
                          inertia=inertia, schedule=schedule)
    found = search.run()
    lengths = [p.length for p in found]
    assert lengths == sorted(set(lengths), reverse=True)      # strictly shorter each time
    for plan in found:
        assert simulate_sequence(theory, problem, plan.actions).valid, plan
    optimum = minimal_horizon(theory, problem, max_horizon=6, sequential=True)
    if search.proved_optimal:
        assert found and found[-1].length == optimum
    if optimum is not None and optimum <= 6:
        assert found, "a plan of at most 6 actions fits in 6 steps"
        assert search.stopped == "optimal"
    if not found:
        assert optimum is None or optimum > 6


def first_horizon(run, top: int) -> tuple[int | None, tuple[str, ...]]:
    """The smallest horizon up to ``top`` one program of the search (a ``_Run``) solves, with
    its plan (empty steps allowed: a plan of h steps is one of every larger horizon)."""
    for h in range(0, top + 1):
        outcome, plan = run.solve(h, 10**9)
        assert outcome in ("sat", "unsat"), outcome
        if outcome == "sat":
            return h, plan
    return None, ()
