"""The hierarchical graph of Definition 1 and its arrays over time."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.frames import from_rows, read_frame_table
from gstl.ontology import parse_ontology, read_ontology
from gstl.resources import data_dir
from gstl.space.allen import Allen, relation
from gstl.space.directions import DIRECTIONS, box_distance, relation3
from gstl.space.graph import ALLEN_CODES, build_signal, relations

ONTOLOGY = read_ontology(data_dir() / "ontology.txt")
EXAMPLE = data_dir() / "examples" / "table.csv"


def test_layers_and_parents_of_the_example_scene():
    signal = build_signal(read_frame_table(EXAMPLE), ONTOLOGY)
    assert signal.nodes[:4] == ("scene", "body_part", "furniture", "tool")
    assert set(signal.nodes[4:]) == {"cup_1", "fork_1", "hand_1", "plate_1", "spoon_1",
                                     "table_1"}
    parent = {signal.nodes[n]: signal.nodes[p] for n, p in enumerate(signal.parent) if p >= 0}
    assert parent["cup_1"] == "tool" and parent["hand_1"] == "body_part"
    assert parent["tool"] == "scene" and "scene" not in parent
    assert signal.layer[signal.index("cup_1")] == 2 and signal.layer[signal.index("tool")] == 1
    assert signal.present.all()  # every object seen in every frame


def test_frame_graph_neighbours_and_relations():
    signal = build_signal(read_frame_table(EXAMPLE), ONTOLOGY)
    g = signal.frame_graph(0)
    assert g.frame == 0 and "cup_1" in g.nodes
    # the cup stands behind the plate: y after, x during, z started-by (within tolerance)
    assert g.neighbours["cup_1", "plate_1"] == (Allen.DURING, Allen.AFTER, Allen.STARTED_BY)
    assert g.neighbours["plate_1", "cup_1"] == (Allen.CONTAINS, Allen.BEFORE, Allen.STARTS)
    assert ("hand_1", "cup_1") not in g.neighbours  # far away at the start
    last = signal.frame_graph(signal.n_frames - 1)
    assert last.neighbours["cup_1", "plate_1"][2] is Allen.MET_BY  # resting on it


def test_categories_exist_always_instances_only_when_seen():
    rows = [(5, "cup_1", "cup", 0, 1, 0, 1, 0, 1), (5, "hand_1", "hand", 1, 2, 0, 1, 0, 1),
            (6, "hand_1", "hand", 1, 2, 0, 1, 0, 1)]
    signal = build_signal(from_rows(rows), ONTOLOGY, eps=0.5, tol=0.0)
    assert signal.first_frame == 5
    assert signal.present[:, signal.index("tool")].all()
    assert signal.present[:, signal.index("cup_1")].tolist() == [True, False]
    k, h = signal.index("cup_1") - signal.n_categories, signal.index("hand_1") - \
        signal.n_categories
    assert signal.neighbour[:, k, h].tolist() == [True, False]  # touching; then cup gone
    assert not signal.neighbour[:, k, k].any()
    assert signal.frame_graph(1).nodes == ("scene", "body_part", "furniture", "tool", "hand_1")


def test_only_same_layer_nodes_are_neighbours():
    ontology = parse_ontology("tool : scene\ncutlery : tool\nfork : cutlery\ncup : tool\n")
    rows = [(0, "fork_1", "fork", 0, 1, 0, 1, 0, 1), (0, "cup_1", "cup", 1, 2, 0, 1, 0, 1)]
    signal = build_signal(from_rows(rows), ontology)
    assert not signal.neighbour.any()
    assert signal.layer[signal.index("fork_1")] == 3


def test_unknown_and_category_types_are_errors(tmp_path):
    path = tmp_path / "t.csv"
    path.write_text("frame,object,type,x0,x1,y0,y1,z0,z1\n0,mug_1,mug,0,1,0,1,0,1\n")
    with pytest.raises(GstlError, match="mug") as info:
        build_signal(read_frame_table(path), ONTOLOGY)
    assert str(path) in str(info.value)
    path.write_text("frame,object,type,x0,x1,y0,y1,z0,z1\n0,t_1,tool,0,1,0,1,0,1\n")
    with pytest.raises(GstlError, match="category"):
        build_signal(read_frame_table(path), ONTOLOGY)
    with pytest.raises(GstlError, match="eps"):
        build_signal(read_frame_table(EXAMPLE), ONTOLOGY, eps=0)


coords = st.one_of(st.integers(0, 6).map(float),
                   st.floats(0, 3, allow_nan=False, allow_subnormal=False))


@st.composite
def box_arrays(draw):
    t, k = draw(st.integers(1, 3)), draw(st.integers(1, 4))
    boxes = np.empty((t, k, 6))
    for i in range(t):
        for j in range(k):
            for a in range(3):
                p, q = draw(coords), draw(coords)
                boxes[i, j, 2 * a: 2 * a + 2] = (min(p, q), max(p, q))
    return boxes


@settings(max_examples=150, deadline=None)
@given(box_arrays(), st.sampled_from([0.0, 0.01, 0.5, 1.0, 2.5]))
def test_vectorised_relations_match_the_allen_table(boxes, tol):
    codes = relations(boxes, tol)
    for t, k, l, a in np.ndindex(codes.shape):
        x = (boxes[t, k, 2 * a], boxes[t, k, 2 * a + 1])
        y = (boxes[t, l, 2 * a], boxes[t, l, 2 * a + 1])
        assert ALLEN_CODES[codes[t, k, l, a]] is relation(x, y, tol)


@settings(max_examples=150, deadline=None)
@given(box_arrays(), st.sampled_from([0.1, 0.5, 1.0, 4.0]), st.sampled_from([0.0, 0.5, 2.0]))
def test_neighbours_and_their_relations_match_the_tables(boxes, eps, tol):
    rows = [(t, f"cup_{k}", "cup", *map(float, boxes[t, k]))
            for t in range(boxes.shape[0]) for k in range(boxes.shape[1])]
    table = from_rows(rows)
    signal = build_signal(table, ONTOLOGY, eps=eps, tol=tol)
    order = [int(name.split("_")[1]) for name in table.objects]
    for t in range(boxes.shape[0]):
        graph = signal.frame_graph(t)
        for i, k in enumerate(order):
            for j, l in enumerate(order):
                expected = k != l and box_distance(boxes[t, k], boxes[t, l]) < eps
                assert signal.neighbour[t, i, j] == expected
                if expected:
                    assert graph.neighbours[table.objects[i], table.objects[j]] == relation3(
                        boxes[t, k], boxes[t, l], tol)


def test_admitted_reads_the_direction_table():
    signal = build_signal(read_frame_table(EXAMPLE), ONTOLOGY)
    c = signal.n_categories
    cup, plate = signal.index("cup_1") - c, signal.index("plate_1") - c
    back = signal.admitted(DIRECTIONS["back"])
    front = signal.admitted(DIRECTIONS["front"])
    assert back[0, cup, plate] and front[0, plate, cup]
    assert not back[0, plate, cup]
