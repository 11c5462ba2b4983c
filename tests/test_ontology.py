"""Parthood: the layers of the hierarchical graph."""

from __future__ import annotations

import pytest

from gstl.errors import GstlError
from gstl.ontology import parse_ontology, read_ontology


def test_bundled_ontology(root):
    onto = read_ontology(root / "data" / "ontology.txt")
    assert onto.root == "scene"
    assert onto.ancestors("cup") == ["tool", "scene"]
    assert onto.category_of("hand") == "body_part"
    assert onto.is_a("fork", "tool") and not onto.is_a("fork", "body_part")
    assert onto.children("tool") == ["cup", "fork", "plate", "spoon"]


@pytest.mark.parametrize(
    ("text", "needle", "line"),
    [
        ("a : b\nb : c\nc : a\n", "cycle", 1),
        ("a : b\na : c\n", "already has parent", 2),
        ("a b\n", "expected 'child : parent'", 1),
        ("Cup : tool\n", "lower-case", 1),
        ("a : a\n", "own parent", 1),
    ],
)
def test_bad_ontologies(text, needle, line):
    with pytest.raises(GstlError) as info:
        parse_ontology(text, source="o.txt")
    assert needle in str(info.value)
    assert info.value.line == line


def test_two_roots_and_empty():
    with pytest.raises(GstlError, match="one root"):
        parse_ontology("a : r1\nb : r2\n")
    with pytest.raises(GstlError, match="empty ontology"):
        parse_ontology("# nothing\n")
