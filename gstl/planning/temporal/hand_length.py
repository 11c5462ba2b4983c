"""The hand-term lengths the verifier admits for one action: what a PDDL 2.1 duration means here.

A timed plan line ``start: (a) [duration]`` (``--plan-format pddl21``, ``gstl validate``) gives
the action's hand term: it starts at ``start`` and lasts ``duration``. So the durative domain
that ``export-pddl --durative`` writes must bound ``?duration`` by the same thing, the hand
term's length, and not by the move duration d of ``duration/3`` (the paper's model makes a
d-second move occupy the hand for d + ε + d, see the README's timing model).

The bounds are computed, not derived by hand from one formula shape: the action alone is
encoded by :class:`~gstl.planning.temporal.encoder.TemporalEncoder` (its formula, duration,
overlap and hand-duration groups; no task groups), and z3's optimiser minimises and maximises
the hand window's length over that encoding. A maximum z3 reports as unbounded is None (PDDL:
only a lower bound). The action is encoded in two states, its preconditions alone and its
preconditions with every condition of its conditional effects, and the union of the two ranges
is returned: PDDL cannot make a duration depend on the state, and the validator checks the
exact constraints of the state a plan reaches.
"""

from __future__ import annotations

from fractions import Fraction

from gstl.errors import GstlError
from gstl.planning.task import Task
from gstl.planning.temporal.encoder import EPSILON, ORIGIN, TemporalEncoder
from gstl.planning.temporal.solve import TASK_KINDS, _Smt
from gstl.smt import z3_section
from gstl.theory import Action, DomainTheory, Number, Problem


def hand_term_bounds(theory: DomainTheory, action: Action, *, time_step: Number = 1,
                     ) -> tuple[Number, Number | None]:
    """(least, greatest or None when unbounded) length of ``action``'s hand term."""
    states = {frozenset(action.pre)}
    conditions = frozenset().union(*(e.condition for e in action.conditional))
    if conditions - action.pre:
        states.add(frozenset(action.pre) | conditions)
    ranges = [z3_section(_bounds_in, theory, action, state, time_step)
              for state in sorted(states, key=sorted)]
    lo = min(r[0] for r in ranges)
    his = [r[1] for r in ranges]
    return lo, None if any(h is None for h in his) else max(his)


def _bounds_in(theory: DomainTheory, action: Action, state: frozenset[str],
               time_step: Number) -> tuple[Number, Number | None]:
    import z3

    problem = Problem(init=state, goal=frozenset())
    enc = TemporalEncoder(theory, problem, [[action.name]], task=Task(frozenset(), 0, None),
                          origin=ORIGIN, epsilon=EPSILON * time_step, tick=time_step)
    if enc.unsupported:
        raise GstlError(f"action {action.name}: {enc.unsupported[0][0]}",
                        file=theory.source)
    groups = [g for g in enc.groups if g.kind not in TASK_KINDS]
    real = any(isinstance(c, Fraction) for c in enc.constants)
    smt = _Smt(enc, groups, "z3", real)
    convert = smt.solver.converter.convert
    inst = enc.insts[0]
    hand = inst.windows[enc._hand_index(inst)]  # noqa: SLF001 - the encoder's own window
    expr, const = smt.lin(hand.hi - hand.lo)
    length = convert(smt.mgr.Plus(expr, smt.num(const)))
    facts = [*smt.solver.z3.assertions(), *(convert(s) for s in smt.sels)]
    out: list[Number | None] = []
    for sense in ("minimize", "maximize"):
        opt = z3.Optimize()
        opt.add(*facts)
        goal = getattr(opt, sense)(length)
        if opt.check() != z3.sat:
            raise GstlError(f"action {action.name} has no schedule of its own (its formula, "
                            "duration, overlap and hand-duration bounds contradict)",
                            file=theory.source)
        value = goal.value()
        if z3.is_rational_value(value) or z3.is_int_value(value):
            number = (Fraction(value.as_long()) if z3.is_int_value(value)
                      else Fraction(value.as_fraction()))
            out.append(int(number) if number.denominator == 1 else number)
        else:  # ±oo or an epsilon term: the optimum is not attained
            out.append(None)
    lo, hi = out
    if lo is None:
        raise GstlError(f"action {action.name}: its hand term has no least length",
                        file=theory.source)
    return lo, hi
