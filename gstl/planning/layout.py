"""Boxes at real distances for a model of the spatial check: the ε rule of Definition 1, by z3.

The SAT encoding knows the Allen relations of every pair of boxes and which pairs are neighbours,
but not distances. :func:`place` asks z3 (nonlinear real arithmetic, a decision procedure) for
boxes with exactly those relations per axis whose neighbours by the ε rule — minimal Euclidean
distance below ε — are exactly the chosen pairs. Scenes scale, so ε = 1 without loss. When there
are none, z3's unsat core names a set of relation and neighbour facts that no scene has together:
a clause that is true of every scene, which the checker adds before it asks again.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from functools import cache, lru_cache

from gstl.smt import z3_section
from gstl.space.allen import Allen, relation

#: ``("rel", u, v, axis)``: u stands in its model relation to v on that axis;
#: ``("adj", u, v)``: u and v are neighbours, or not, as the model says.
Fact = tuple


@cache
def endpoint_order(rel: Allen) -> tuple[int, int, int, int]:
    """Signs (−1, 0, 1) of xs−ys, xs−ye, xe−ys, xe−ye when x stands in ``rel`` to y, read off
    :func:`allen.relation` on small intervals."""
    for xs in range(12):
        for xe in range(xs + 1, 13):
            if relation((xs, xe), (4, 8)) is rel:
                return tuple(  # type: ignore[return-value]
                    (a > b) - (a < b) for a, b in ((xs, 4), (xs, 8), (xe, 4), (xe, 8)))
    raise AssertionError(f"no sample intervals for {rel}")


#: z3's resource units one placement pass may use; past them it is undecided. A count, not a
#: time: each pass runs in a fresh z3 context, so the same placement gets the same answer in any
#: process, on any machine and under any load (for one z3 version: the count is z3's). In the
#: shared z3 context, with a 5 s timeout, a placement answered in 0.1 s in a fresh process was
#: undecided after 225 others (nlsat's order follows the context's history). The largest pass of
#: the verifier, demo and metric tests uses about 220,000 units; nlsat spends 0.6-4 million a
#: second on hard ones.
RLIMIT = 5_000_000
#: A wall-clock guard (milliseconds) only for single nlsat steps the resource count does not see;
#: a placement that reaches it is undecided like one past RLIMIT.
GUARD_MS = 60_000


class Undecided(Exception):
    """z3 gave no answer within its limit: neither boxes nor a core."""


@dataclass(frozen=True)
class Scene:
    """Boxes ``(x0, x1, y0, y1, z0, z1)`` in units of ε, one per instance, and the neighbour
    pairs (u < v) they have by the ε rule."""

    boxes: tuple[tuple[Fraction, ...], ...]
    neighbours: frozenset[tuple[int, int]]


def gap(box_u: tuple, box_v: tuple, axis: int):
    """The distance of the two boxes along one axis (0 where they overlap or touch)."""
    lo_u, hi_u = box_u[2 * axis], box_u[2 * axis + 1]
    lo_v, hi_v = box_v[2 * axis], box_v[2 * axis + 1]
    return max(lo_v - hi_u, lo_u - hi_v, 0)


def distance2(box_u: tuple, box_v: tuple):
    return sum(gap(box_u, box_v, k) ** 2 for k in range(3))


def place(n: int, rel: Mapping[tuple[int, int, int], Allen], adj: Iterable[tuple[int, int]],
          pairs: Iterable[tuple[int, int]]) -> Scene | list[Fact]:
    """Boxes for instances 0..n-1 with ``rel[u, v, axis]`` (u < v) and, among ``pairs``,
    neighbours exactly ``adj``; or the facts of an unsat core when no such boxes exist.

    Two fast linear passes first: stronger demands (each gap of a neighbour pair at most 1/2,
    so its distance is below 1; some gap of any other pair at least 1), whose boxes are boxes;
    weaker ones (every gap of a neighbour pair below 1; the gaps of any other pair summing to
    at least 1), whose core is a core. Only when neither answers does the exact nonlinear
    query decide.

    The answer depends on nothing but the arguments, so it is remembered for the process: every
    verifier of a theory asks about the same few layouts, candidate after candidate."""
    answer = _remembered(n, frozenset(rel.items()), frozenset(adj), tuple(sorted(pairs)))
    return answer if isinstance(answer, Scene) else list(answer)


@lru_cache(maxsize=8192)
def _remembered(n: int, rel: frozenset, adj: frozenset, pairs: tuple
                ) -> Scene | tuple[Fact, ...]:
    answer = z3_section(_place, n, dict(rel), adj, list(pairs))
    return answer if isinstance(answer, Scene) else tuple(answer)


def _place(n: int, rel: dict, adj: frozenset, pairs: list) -> Scene | list[Fact]:
    import z3

    for mode in ("inner", "outer", "exact"):
        exact = mode == "exact"
        ctx = z3.Context()  # a fresh one: no earlier query steers nlsat (see RLIMIT)
        solver = z3.SolverFor("QF_NRA" if exact else "QF_LRA", ctx=ctx)
        solver.set("rlimit", RLIMIT)
        solver.set("timeout", GUARD_MS)
        lo = [[z3.Real(f"lo_{u}_{k}", ctx) for k in range(3)] for u in range(n)]
        hi = [[z3.Real(f"hi_{u}_{k}", ctx) for k in range(3)] for u in range(n)]
        for u in range(n):
            for k in range(3):
                solver.add(lo[u][k] < hi[u][k])
        track: dict[str, Fact] = {}

        def tracked(fact: Fact, condition, solver=solver, track=track, ctx=ctx) -> None:
            name = "_".join(map(str, fact))
            track[name] = fact
            solver.assert_and_track(condition, z3.Bool(name, ctx))

        for (u, v, k), r in sorted(rel.items()):
            ends = ((lo[u][k], lo[v][k]), (lo[u][k], hi[v][k]), (hi[u][k], lo[v][k]),
                    (hi[u][k], hi[v][k]))
            order = [a < b if s < 0 else (a == b if s == 0 else a > b)
                     for (a, b), s in zip(ends, endpoint_order(r), strict=True)]
            tracked(("rel", u, v, k), z3.And(*order, ctx))
        for u, v in pairs:
            gaps = []
            for k in range(3):
                if rel[u, v, k] is Allen.BEFORE:
                    gaps.append(lo[v][k] - hi[u][k])
                elif rel[u, v, k] is Allen.AFTER:
                    gaps.append(lo[u][k] - hi[v][k])
            near = (u, v) in adj
            if exact:
                d2 = z3.Sum([g * g for g in gaps]) if gaps else z3.RealVal(0, ctx)
                condition = d2 < 1 if near else d2 >= 1
            elif mode == "inner":  # stronger than the ε rule: boxes found are boxes
                condition = (z3.And(*[g <= z3.RealVal("1/2", ctx) for g in gaps], ctx)
                             if near else z3.Or(*[g >= 1 for g in gaps], ctx))
            else:  # weaker (each gap ≤ distance ≤ sum of gaps): no boxes, no scene
                condition = (z3.And(*[g < 1 for g in gaps], ctx) if near
                             else z3.Sum(gaps) >= 1 if gaps else z3.BoolVal(False, ctx))
            tracked(("adj", u, v), condition)
        answer = solver.check()
        if answer == z3.sat and mode != "outer":
            break
        if answer == z3.unsat and mode != "inner":
            return sorted(track[str(b)] for b in solver.unsat_core())
        if answer == z3.unknown and mode != "inner":
            raise Undecided(solver.reason_unknown())
    model = solver.model()

    def value(x) -> Fraction:
        v = model.eval(x, model_completion=True)
        if z3.is_algebraic_value(v):
            v = v.approx(40)
        return Fraction(v.numerator_as_long(), v.denominator_as_long())

    boxes = [tuple(value(b[u][k]) for k in range(3) for b in (lo, hi)) for u in range(n)]
    return _checked(_separated(boxes, adj, pairs), rel, adj, pairs)


def _separated(boxes: list[tuple[Fraction, ...]], adj: frozenset, pairs: list
               ) -> list[tuple[Fraction, ...]]:
    """The boxes scaled so that no distance is within rounding of ε (floats read them too)."""
    near = [distance2(boxes[u], boxes[v]) for u, v in pairs if (u, v) in adj]
    far = [distance2(boxes[u], boxes[v]) for u, v in pairs if (u, v) not in adj]
    top = max(near, default=Fraction(0))
    low = min(far, default=None)
    if low is None:
        target = Fraction(1, 2) / top if top else Fraction(1)
    elif top == 0:
        target = 2 / low
    else:
        target = (1 / top + 1 / low) / 2  # between the two bounds on the squared scale
    scale = Fraction(math.sqrt(target)).limit_denominator(10 ** 6)
    if not (top * scale ** 2 < 1 and (low is None or low * scale ** 2 >= 1)):
        return boxes
    return [tuple(c * scale for c in box) for box in boxes]


def _checked(boxes: list[tuple[Fraction, ...]], rel: dict, adj: frozenset, pairs: list) -> Scene:
    """Exact arithmetic: the boxes have the relations and neighbours asked for."""
    for (u, v, k), r in rel.items():
        got = relation((boxes[u][2 * k], boxes[u][2 * k + 1]),
                       (boxes[v][2 * k], boxes[v][2 * k + 1]))
        if got is not r:
            raise AssertionError(f"placed boxes {u}, {v} stand in {got}, not {r}, on axis {k}")
    for u, v in pairs:
        if (distance2(boxes[u], boxes[v]) < 1) != ((u, v) in adj):
            raise AssertionError(f"placed boxes {u}, {v} break the neighbour rule")
    return Scene(tuple(boxes), adj)
