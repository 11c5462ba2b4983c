"""Exists-step parallel plans: the fixed order of actions, the conflicts, the linearisation.

An exists-step (Rintanen, Heljanko, Niemelä 2006) may hold two actions that interfere in one
order as long as they do not in the fixed order the step is run in (``encodings/exists_step.lp``
argues why the step's state is then the state of that sequence). Such steps are not parallel in
the simulator's sense, so a plan of them is consumed as its linearisation: the actions of each
step in ``step_order``. This module computes that order, says in Python which ordered pairs
conflict (the rules of the encoding, written a second time for the references and checks), and
carries the linearisation with the candidate.

The order: action x conflicts with y when x run before y could disturb y (x may delete a
precondition of y, may add a term y may delete, or may change a term of the condition of one of
y's effects). Running y first is then harmless, so y should come first. The strongly connected
components of the conflict graph are listed sinks first (Tarjan's algorithm lists a component
after every component it reaches), which puts y before x whenever x conflicts with y and not
the other way round. Inside a component, and between components the graph leaves unordered,
the rule is the depth-first search from the actions in name order (ties: no other criterion).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from gstl.planning.bounds import hmax_costs, relaxation
from gstl.planning.proposer import Candidate
from gstl.planning.simulator import State, apply_step, conditions, ordered_conflict
from gstl.theory import Action, DomainTheory


def conflict(x: Action, y: Action) -> str | None:
    """Why ``x`` must not run before ``y`` in one step, or None (``exists_step.lp``,
    ``exists_conflict/3``, rule for rule): the simulator's table, one action never against
    itself."""
    return None if x.name == y.name else ordered_conflict(x, y)


def step_order(theory: DomainTheory) -> dict[str, int]:
    """Each action's place in the fixed order (0, 1, ...), see the module docstring.

    The conflict graph is built through term nodes (x -> (kind, term) -> y), so it stays
    linear in the size of the task; paths between actions are exactly the conflicts."""
    graph: dict[object, list[object]] = {}

    def edge(a: object, b: object) -> None:
        graph.setdefault(a, []).append(b)

    actions = sorted(theory.actions.values(), key=lambda a: a.name)
    for a in actions:
        graph.setdefault(a.name, [])
        for term in sorted(a.may_delete):
            edge(a.name, ("pre", term))        # a may delete what others need
            edge(("add", term), a.name)        # adders of the term must not precede a
        for term in sorted(a.may_add):
            edge(a.name, ("add", term))
        for term in sorted(a.may_add | a.may_delete):
            edge(a.name, ("cond", term))
        for term in sorted(a.pre):
            edge(("pre", term), a.name)
        for term in sorted(conditions(a)):
            edge(("cond", term), a.name)
    order: list[str] = []
    for component in _components(graph, [a.name for a in actions]):
        order += sorted(n for n in component if isinstance(n, str))
    return {name: k for k, name in enumerate(order)}


def graph_levels(theory: DomainTheory, init: Iterable[str]) -> dict[str, int]:
    """Each action's first level in the planning graph from ``init`` without mutexes: one more
    than the h^max (unit costs, ``gstl.planning.bounds``) of its costliest precondition, 1 for
    an action applicable in ``init``; actions never reached are left out."""
    cost = hmax_costs(relaxation(theory), init)
    return {a.name: 1 + max((cost[t] for t in a.pre), default=0)
            for a in theory.actions.values() if all(t in cost for t in a.pre)}


def relaxed_order(theory: DomainTheory, init: Iterable[str],
                  order: Mapping[str, int]) -> dict[str, int]:
    """The fixed order of relaxed exists-steps (``encodings/relaxed_step.lp``): enablers first,
    by a domain-independent rule, each action's first level in the planning graph from the
    initial state (``graph_levels``; never reached: last), ties by ``order`` (``step_order``),
    then by name. An action whose precondition some action of a lower level adds can then
    follow it inside one step (a walk away from where it starts, a truck's drive then its
    load), which ``step_order`` (conflicts first, enablers last) forbids."""
    levels = graph_levels(theory, init)
    never = len(theory.actions) + 1
    ranked = sorted(theory.actions, key=lambda n: (levels.get(n, never), order[n], n))
    return {name: k for k, name in enumerate(ranked)}


def relaxed_step_runs(theory: DomainTheory, state: State, step: Iterable[str],
                      order: Mapping[str, int]) -> State | None:
    """The reference meaning of one relaxed exists-step (for tests): the actions run one by
    one in ``order``, each from the state the ones before it left; the state after, or None
    when an action's preconditions do not hold just before it."""
    current = state
    for name in sorted(step, key=lambda n: (order[n], n)):
        action = theory.actions[name]
        if not action.pre <= current:
            return None
        current = apply_step(theory, current, [name])
    return current


def _components(graph: Mapping[object, list[object]], roots: Sequence[object]) -> list[list]:
    """Tarjan's strongly connected components, iteratively, sinks first; the search starts from
    ``roots`` in their order and follows edges in the order they were added."""
    index: dict[object, int] = {}
    low: dict[object, int] = {}
    on_stack: set[object] = set()
    stack: list[object] = []
    out: list[list] = []
    counter = 0
    for root in roots:
        if root in index:
            continue
        work = [(root, iter(graph.get(root, ())))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            advanced = False
            for child in children:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(graph.get(child, ()))))
                    advanced = True
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            if advanced:
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                out.append(component)
    return out


def order_facts(order: Mapping[str, int], quote) -> str:
    """``step_order(A, N).`` facts for ``exists_step.lp``."""
    return "".join(f"step_order({quote(a)}, {n}).\n" for a, n in sorted(order.items()))


def linearise(steps: Iterable[Iterable[str]], order: Mapping[str, int]) -> tuple[str, ...]:
    """The sequence an exists-step plan stands for: each step's actions in ``order``."""
    return tuple(a for step in steps for a in sorted(step, key=lambda n: (order[n], n)))


@dataclass(frozen=True)
class ExistsStepCandidate(Candidate):
    """A plan of exists-steps: ``steps`` as the solver chose them (``horizon`` of them), and
    ``sequence``, their linearisation in the fixed order, which is the plan to run and check
    (the steps themselves need not be parallel in the simulator's sense)."""

    sequence: tuple[str, ...] = ()

    def actions(self) -> tuple[str, ...]:
        """The linearisation (not the steps' names sorted, as for forall-step candidates)."""
        return self.sequence

    def linear_steps(self) -> tuple[frozenset[str], ...]:
        """The linearisation as one-action steps, for the simulator and plan files."""
        return tuple(frozenset([a]) for a in self.sequence)

    def __str__(self) -> str:
        out, k = [], 0
        for step in self.steps:
            out.append(", ".join(self.sequence[k:k + len(step)]))
            k += len(step)
        return " ; ".join(out) or "(empty plan)"


def step_runs(theory: DomainTheory, state: State, step: Iterable[str],
              order: Mapping[str, int]) -> bool:
    """The reference meaning of one exists-step (for tests): every action's preconditions hold
    in ``state``, no ordered pair conflicts, and running the actions one by one in ``order``
    gives ``apply_step``'s state."""
    names = sorted(step, key=lambda n: (order[n], n))
    acts = [theory.actions[n] for n in names]
    if any(not a.pre <= state for a in acts):
        return False
    if any(conflict(x, y) for i, x in enumerate(acts) for y in acts[i + 1:]):
        return False
    current = state
    for a in acts:
        if not a.pre <= current:
            return False
        current = apply_step(theory, current, [a.name])
    return current == apply_step(theory, state, names)


__all__ = ["ExistsStepCandidate", "conflict", "graph_levels", "linearise", "order_facts",
           "relaxed_order", "relaxed_step_runs", "step_order", "step_runs"]
