"""An independent plan simulator: apply actions to sets of terms.

It shares nothing with the encodings, so it can check what the proposer returns. A step is a
set of actions run in parallel; it is executable in a state when every action's preconditions
hold there and no two of its actions interfere: same agent, or one may delete a precondition or
a possible add of the other, or may change a term of the condition of one of the other's
conditional effects ("may": whatever the conditions, ``Action.may_add``/``may_delete``). Then
every order of the step gives the same state, ``(state - deletes) | adds``, with each action's
effects as they fire in the state before the step (``Action.effects_in``) and its deletes
excluding what it also adds. Over-approximating only forbids parallel steps; sequential plans
are unaffected.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from gstl.theory import Action, DomainTheory, Problem

State = frozenset[str]


def deletes(action: Action) -> frozenset[str]:
    """What the action removes unconditionally: adding wins over deleting."""
    return action.delete - action.add


def conditions(action: Action) -> frozenset[str]:
    """The terms some conditional effect of the action reads."""
    return frozenset().union(*(e.condition for e in action.conditional))


def ordered_conflict(x: Action, y: Action) -> str | None:
    """Why ``x`` must not run before ``y`` in one step, or None: the one table of how two
    actions disturb each other (``exists_step.lp``'s ``exists_conflict/3``; ``action_mutex.lp``
    is it in both directions)."""
    hit = x.may_delete & y.pre
    if hit:
        return f"{x.name} may delete {', '.join(sorted(hit))}, a precondition of {y.name}"
    hit = x.may_add & y.may_delete
    if hit:
        return f"{x.name} may add {', '.join(sorted(hit))}, which {y.name} may delete"
    hit = (x.may_add | x.may_delete) & conditions(y)
    if hit:
        return (f"{x.name} may change {', '.join(sorted(hit))}, a condition of an effect of "
                f"{y.name}")
    return None


def interference(a: Action, b: Action) -> str | None:
    """Why ``a`` and ``b`` cannot share a step, or None (``encodings/action_mutex.lp`` has the
    same rules, apart from competing needs, which no state holding both preconditions meets):
    one agent, or a conflict in either order."""
    if a.agent is not None and a.agent == b.agent:
        return f"{a.name} and {b.name} both occupy agent {a.agent}"
    return ordered_conflict(a, b) or ordered_conflict(b, a)


@dataclass(frozen=True)
class Simulation:
    """The states a plan passes through (``states[0]`` the initial one) and what went wrong."""

    states: tuple[State, ...]
    problems: tuple[str, ...]
    reached: bool  # the goals hold in the last state

    @property
    def valid(self) -> bool:
        return not self.problems and self.reached


def step_problems(theory: DomainTheory, state: State, step: Iterable[str], level: int) -> list[str]:
    """Why ``step`` cannot run in ``state`` (empty when it can)."""
    out: list[str] = []
    names = sorted(step)
    for name in names:
        if name not in theory.actions:
            out.append(f"step {level}: unknown action {name}")
            continue
        missing = theory.actions[name].pre - state
        if missing:
            out.append(f"step {level}: {name} needs {', '.join(sorted(missing))}, "
                       "which does not hold")
    known = [theory.actions[n] for n in names if n in theory.actions]
    for i, a in enumerate(known):
        for b in known[i + 1:]:
            why = interference(a, b)
            if why:
                out.append(f"step {level}: {why}")
    return out


def apply_step(theory: DomainTheory, state: State, step: Iterable[str]) -> State:
    """The state after a step (no checks: see ``step_problems``); every action's effects are
    those that fire in ``state``."""
    effects = [theory.actions[n].effects_in(state) for n in step]
    added = frozenset().union(*(adds for adds, _ in effects))
    removed = frozenset().union(*(dels for _, dels in effects))
    return frozenset((state - removed) | added)


def simulate(theory: DomainTheory, problem: Problem,
             steps: Sequence[Iterable[str]]) -> Simulation:
    """Run a parallel plan from the problem's initial terms, step by step."""
    state: State = frozenset(problem.init)
    states = [state]
    problems: list[str] = []
    for level, step in enumerate(steps, start=1):
        step = list(step)
        problems += step_problems(theory, state, step, level)
        state = apply_step(theory, state, [n for n in step if n in theory.actions])
        states.append(state)
    missing = problem.goal - state
    if missing:
        problems.append(f"goal(s) {', '.join(sorted(missing))} do not hold at the end")
    return Simulation(tuple(states), tuple(problems), not missing)


def simulate_sequence(theory: DomainTheory, problem: Problem,
                      actions: Sequence[str]) -> Simulation:
    """Run a totally ordered plan, one action per step."""
    return simulate(theory, problem, [[a] for a in actions])


def is_valid(theory: DomainTheory, problem: Problem, steps: Sequence[Iterable[str]]) -> bool:
    return simulate(theory, problem, steps).valid
