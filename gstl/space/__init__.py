"""The spatial model: Allen algebra, directions between boxes, the hierarchical graph."""

from gstl.space.allen import Allen, compose, composition_table, relation
from gstl.space.directions import DIRECTIONS, Box, box_distance, directions_of, relation3

__all__ = [
    "Allen", "compose", "composition_table", "relation",
    "DIRECTIONS", "Box", "box_distance", "directions_of", "relation3",
]
