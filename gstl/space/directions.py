"""Directions and 3D relations between boxes: the one direction table of the design brief.

A 3D relation is a triple ``(Rx, Ry, Rz)`` of basic Allen relations, one per axis, with x
left→right, y front→back (away from the camera) and z down→up. "X is left of Y" reads
``relation3(X, Y) ∈ left``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

from gstl.space.allen import Allen, relation

A = Allen

#: Intervals that share more than a point (the brief widens the paper's {d, ≡, o}).
SHARED: frozenset[Allen] = frozenset(
    {A.OVERLAPS, A.OVERLAPPED_BY, A.STARTS, A.STARTED_BY, A.DURING, A.CONTAINS,
     A.FINISHES, A.FINISHED_BY, A.EQUAL}
)
_LOWER = frozenset({A.BEFORE, A.MEETS})
_UPPER = frozenset({A.AFTER, A.MET_BY})

Direction = tuple[frozenset[Allen], frozenset[Allen], frozenset[Allen]]

#: name → admitted relation sets per axis (x, y, z).
DIRECTIONS: dict[str, Direction] = {
    "left": (_LOWER, SHARED, SHARED),
    "right": (_UPPER, SHARED, SHARED),
    "front": (SHARED, _LOWER, SHARED),
    "back": (SHARED, _UPPER, SHARED),
    "below": (SHARED, SHARED, _LOWER),
    "top": (SHARED, SHARED, _UPPER),
}

#: Other spellings accepted by the text syntax.
DIRECTION_ALIASES: dict[str, str] = {
    **{name: name for name in DIRECTIONS},
    "behind": "back",
    "down": "below",
    "above": "top",
    "on": "top",
}

OPPOSITE: dict[str, str] = {
    "left": "right", "right": "left", "front": "back", "back": "front",
    "below": "top", "top": "below",
}

#: Every triple; the ``<*,*,*>`` of the paper's hand terms (any neighbour).
ANY: Direction = (frozenset(Allen), frozenset(Allen), frozenset(Allen))


class Box(NamedTuple):
    """An axis-aligned 3D box in the frame table's units."""

    x0: float
    x1: float
    y0: float
    y1: float
    z0: float
    z1: float

    def axis(self, k: int) -> tuple[float, float]:
        return (self[2 * k], self[2 * k + 1])


Relation3 = tuple[Allen, Allen, Allen]


def relation3(a: Sequence[float], b: Sequence[float], tol: float = 0.0) -> Relation3:
    """The triple of basic relations of box ``a`` to box ``b``."""
    return tuple(  # type: ignore[return-value]
        relation((a[2 * k], a[2 * k + 1]), (b[2 * k], b[2 * k + 1]), tol) for k in range(3)
    )


def admits(direction: Direction, rel: Relation3) -> bool:
    return all(r in allowed for r, allowed in zip(rel, direction, strict=True))


def directions_of(rel: Relation3) -> list[str]:
    """Names of the six directions that admit ``rel`` (at most one per axis, so at most three)."""
    return [name for name, direction in DIRECTIONS.items() if admits(direction, rel)]


def box_distance(a: Sequence[float], b: Sequence[float]) -> float:
    """Minimal Euclidean distance between two boxes (0 when they touch or intersect)."""
    total = 0.0
    for k in range(3):
        gap = max(a[2 * k] - b[2 * k + 1], b[2 * k] - a[2 * k + 1], 0.0)
        total += gap * gap
    return total ** 0.5
