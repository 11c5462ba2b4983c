"""Random frame tables for monitor tests (shared by the offline, online and robustness tests)."""

from __future__ import annotations

from hypothesis import strategies as st

from gstl.frames import from_rows
from gstl.ontology import read_ontology
from gstl.resources import data_dir

ONTOLOGY = read_ontology(data_dir() / "ontology.txt")
OBJECTS = {"cup_1": "cup", "plate_2": "plate", "fork_1": "fork", "hand_0": "hand",
           "spoon_1": "spoon"}


# --------------------------------------------------------------------------- random signals


@st.composite
def tables(draw, max_frames: int = 12):
    """2–5 objects over a few frames, boxes on a half-unit grid (so meets and equalities occur),
    sometimes absent; eps and tol drawn so that neighbours and tolerance both matter."""
    objs = draw(st.lists(st.sampled_from(sorted(OBJECTS)), min_size=2, max_size=5, unique=True))
    n = draw(st.integers(2, max_frames))
    coord = st.integers(0, 8).map(lambda v: v / 2)
    rows = []
    for t in range(n):
        for obj in objs:
            if draw(st.integers(0, 9)) == 0:
                continue
            box = []
            for _ in range(3):
                a, b = draw(coord), draw(coord)
                box += [min(a, b), max(a, b)]
            rows.append((t, obj, OBJECTS[obj], *box))
    present = {r[0] for r in rows}
    for t in range(n):
        if t not in present:
            rows.append((t, objs[0], OBJECTS[objs[0]], 0, 1, 0, 1, 0, 1))
    rows.sort(key=lambda r: r[0])
    eps = draw(st.sampled_from([0.25, 0.75, 1.5]))
    tol = draw(st.sampled_from([0.0, 0.3]))
    return from_rows(rows), eps, tol
