"""Where each mined action leaves its object: the metric model of a mined theory.

The verifier's metric check (:mod:`gstl.planning.metric`) replays a plan on the initial scene's
boxes; for that every action must know, from its demonstrations, where its object comes to rest.
The object is the one of the effect term the hand moved (the plate in "fork left of plate" when
the hand moved the plate); the reference is the effect term's other object, or, for an effect
about ``empty``, the object's own place before the move (a displacement). The offset is the
median, over the frames of the effect window after the hand let go, of the object's box centre
minus the reference's, averaged over the action's occurrences. What else the hand moved (the cup
standing on the carried plate) is carried.

An occurrence whose object or reference has several instances in its table cannot say which
instance it moved and is not used; an action left without a usable occurrence has no placement,
and then the theory gets no metric model at all (the check needs one for every action): the
header says so rather than checking half a plan.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from gstl.frames import FrameTable
from gstl.ontology import Ontology


class Placement(NamedTuple):
    """After the action, ``obj``'s box centre is ``reference``'s plus ``offset`` (metres)."""

    obj: str
    reference: str
    offset: tuple[float, float, float]
    carries: frozenset[str]

__all__ = ["Placement", "learn_placements", "metric_facts", "ontology_facts", "scene_box_facts"]


def _instance(table: FrameTable, typ: str) -> int | None:
    found = [k for k, t in enumerate(table.types) if t == typ]
    return found[0] if len(found) == 1 else None


def _centres(table: FrameTable, k: int, lo: int, hi: int) -> np.ndarray:
    a, b = lo - table.first_frame, hi - table.first_frame + 1
    boxes = table.boxes[max(a, 0):max(b, 0), k]
    return np.stack([(boxes[:, 0] + boxes[:, 1]) / 2, (boxes[:, 2] + boxes[:, 3]) / 2,
                     (boxes[:, 4] + boxes[:, 5]) / 2], axis=1)


def learn_placements(result, tables: Sequence[FrameTable]) -> dict[str, Placement]:
    """Action name → its learned placement (actions without a usable occurrence are absent).
    ``tables`` are the demonstrations' frame tables, in the order they were mined."""
    by_demo = {d.name: t for d, t in zip(result.demos, tables, strict=True)}
    out: dict[str, Placement] = {}
    for mined in result.actions:
        _, _, effect = mined.key
        shape = result.terms[effect].shape
        offsets: list[np.ndarray] = []
        obj_type = ref_type = None
        carried: set[str] = set()
        for occ in mined.occurrences:
            moved = set(occ.moved) | {result.terms[mined.key[0]].shape.obj}
            if shape.subject in moved and shape.obj not in moved:
                obj, ref = shape.subject, shape.obj
            elif shape.obj in moved and shape.subject not in moved:
                obj, ref = shape.obj, shape.subject
            else:
                continue
            table = by_demo[occ.demo]
            k = _instance(table, obj)
            f = occ.frames
            lo, hi = max(f["t4"] + 1, f["t5"]), f["t6"]
            if k is None or hi < lo:
                continue
            here = _centres(table, k, lo, hi)
            if ref is None:  # an effect about "empty": where the object went from its place
                there = _centres(table, k, f["t3"], f["t3"])
                ref_name = obj
            else:
                r = _instance(table, ref)
                if r is None:
                    continue
                there = _centres(table, r, lo, hi)
                ref_name = ref
            delta = here - (there if len(there) == len(here) else there[:1])
            delta = delta[~np.isnan(delta).any(axis=1)]
            if not len(delta):
                continue
            offsets.append(np.median(delta, axis=0))
            obj_type, ref_type = obj, ref_name
            carried |= moved - {obj}
        if offsets and obj_type is not None and ref_type is not None:
            mean = np.mean(offsets, axis=0)
            out[mined.name] = Placement(obj_type, ref_type,
                                        tuple(round(float(v), 4) for v in mean),  # type: ignore
                                        frozenset(carried))
    return out


def _metres(value: float) -> str:
    return f'"{value:.4f}"'


def ontology_facts(ontology: Ontology, eps: float, tol: float) -> list[str]:
    """The ontology and the ε, δ a mined theory's terms were read with (``asp/README.md``)."""
    lines = [f"part_of({c}, {p})." for c, p in sorted(ontology.parent.items())]
    return lines + [f"neighbour_distance({_metres(eps)}).", f"allen_tolerance({_metres(tol)})."]


def metric_facts(placements: dict[str, Placement]) -> list[str]:
    """The learned placements of the metric model (``asp/README.md``)."""
    lines: list[str] = []
    for name, p in sorted(placements.items()):
        lines.append(f"moves({name}, {p.obj}).")
        lines.append(f"placement({name}, {p.obj}, {p.reference}, "
                     + ", ".join(_metres(v) for v in p.offset) + ").")
        lines += [f"carries({name}, {c})." for c in sorted(p.carries)]
    return lines


def scene_box_facts(table: FrameTable, frame: int) -> list[str]:
    """``box/8`` facts of every object seen at ``frame`` (the initial scene's boxes)."""
    t = frame - table.first_frame
    lines = []
    for k, (obj, typ) in enumerate(zip(table.objects, table.types, strict=True)):
        box = table.boxes[t, k]
        if np.isnan(box).any():
            continue
        lines.append(f"box({obj}, {typ}, " + ", ".join(_metres(float(v)) for v in box) + ").")
    return lines
