"""The ontology: parthood between types and categories, given by the user.

It builds the layers of the hierarchical graph (Definition 1). Text format, one edge a line::

    # child : parent
    tool : scene
    body_part : scene
    cup : tool
    hand : body_part

Exactly one root (a name with no parent). Object types of the frame table are the leaves.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass

from gstl.errors import GstlError, read_user_text


@dataclass(frozen=True)
class Ontology:
    parent: Mapping[str, str]  # child name → parent name
    root: str

    def ancestors(self, name: str) -> list[str]:
        """Parent, grandparent, … up to the root."""
        out = []
        while name in self.parent:
            name = self.parent[name]
            out.append(name)
        return out

    def depth(self, name: str) -> int:
        return len(self.ancestors(name))

    def children(self, name: str) -> list[str]:
        return sorted(c for c, p in self.parent.items() if p == name)

    @property
    def names(self) -> frozenset[str]:
        return frozenset(self.parent) | {self.root}

    def is_a(self, name: str, category: str) -> bool:
        return name == category or category in self.ancestors(name)

    def category_of(self, typ: str) -> str:
        """The layer-2 category of an object type (``cup`` → ``tool``)."""
        chain = [typ, *self.ancestors(typ)]
        return chain[-2] if len(chain) >= 2 else typ


def parse_ontology(text: str, source: str | None = None) -> Ontology:
    parent: dict[str, str] = {}
    lines: dict[str, int] = {}
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.count(":") != 1:
            raise GstlError(f"expected 'child : parent', found {raw.strip()!r}",
                            file=source, line=number)
        child, par = (part.strip() for part in line.split(":"))
        for name in (child, par):
            if not name.replace("_", "").isalnum() or not name[0].isalpha() or name != name.lower():
                raise GstlError(f"{name!r} is not a lower-case identifier",
                                file=source, line=number)
        if child in parent and parent[child] != par:
            raise GstlError(f"{child} already has parent {parent[child]} (line {lines[child]})",
                            file=source, line=number)
        if child == par:
            raise GstlError(f"{child} cannot be its own parent", file=source, line=number)
        parent[child] = par
        lines[child] = number
    if not parent:
        raise GstlError("empty ontology (expected 'child : parent' lines)", file=source)
    for start in parent:
        seen = [start]
        name = start
        while name in parent:
            name = parent[name]
            if name in seen:
                cycle = " -> ".join([*seen[seen.index(name):], name])
                raise GstlError(f"cycle in parthood: {cycle}", file=source, line=lines[start])
            seen.append(name)
    roots = sorted({p for p in parent.values() if p not in parent})
    if len(roots) != 1:
        raise GstlError(f"expected one root, found {', '.join(roots)}", file=source)
    return Ontology(parent, roots[0])


def read_ontology(path: str | os.PathLike[str]) -> Ontology:
    return parse_ontology(read_user_text(path, "ontology"), source=str(path))
