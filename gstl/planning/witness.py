"""A scene of the spatial check as a frame, so the project's monitor can read it independently.

:func:`witness_signal` writes the boxes of a :class:`~gstl.planning.layout.Scene` as a one-frame
frame table and builds its hierarchical graph with :func:`gstl.space.graph.build_signal` (ε = 1,
the scene's unit; no tolerance), so relations and neighbours come from the boxes, not from the
SAT model. :func:`falsified` lists the terms the monitor reads as false at the root there.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from gstl.frames import FrameTable
from gstl.logic.ast import Formula
from gstl.planning.closure import Closure
from gstl.planning.layout import Scene
from gstl.space.graph import SpatialSignal, build_signal


def witness_signal(closure: Closure, scene: Scene) -> SpatialSignal:
    """The scene as a one-frame signal over the closure's nodes."""
    K = len(closure.instances)
    types = closure.node_types[closure.n_categories:]
    boxes = np.array([[float(c) for c in box] for box in scene.boxes], dtype=float)
    table = FrameTable(0, closure.instances, types, boxes.reshape(1, K, 6),
                       source="spatial witness")
    signal = build_signal(table, closure.ontology, eps=1.0, tol=0.0)
    edges = {(int(k), int(l)) for k, l in zip(*np.nonzero(signal.neighbour[0]), strict=True)
             if k < l}
    if edges != set(scene.neighbours):
        raise AssertionError(f"the witness frame has neighbours {sorted(edges)}, the scene "
                             f"{sorted(scene.neighbours)}")
    return signal


def falsified(closure: Closure, scene: Scene, terms: Mapping[str, Formula],
              names: Iterable[str]) -> list[str]:
    """The terms among ``names`` that do not hold at the root of the scene (monitor's reading)."""
    from gstl.monitor import Monitor

    monitor = Monitor(witness_signal(closure, scene), terms)
    return [n for n in names if n in terms and not monitor.spatial(terms[n])[0, 0]]
