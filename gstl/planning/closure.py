"""The domain closure of the spatial check: which nodes a layout has (Assumption "Domain closure").

The paper's assumption: the only objects are those the symbols can name, and they do not change
over time. Here that is the hierarchical graph of Definition 1 over an ontology:

* layer 0 is the ontology's root, the next layers its categories; every category node exists;
* every leaf type of the ontology has ``count`` instance nodes ``<type>_1 … <type>_count``
  (one by default), each present in every layout, each a child of its type's parent, and of
  exactly that type (so it satisfies its type and the categories above it, as in the monitor);
* a node set of a term may name an instance ``cup_3``: then the type has at least that many;
  a node-set id that is neither a category nor such an instance id is an error, not "no node";
* parthood is fixed by the ontology (a tree), so it needs no variables; neighbours are the
  instances of one layer, as in :func:`gstl.space.graph.build_signal`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

from gstl.errors import GstlError
from gstl.logic.ast import Formula, NodeSet
from gstl.ontology import Ontology, read_ontology


@dataclass(frozen=True)
class Closure:
    """The nodes of every layout: root, categories, then instances (as a signal orders them)."""

    ontology: Ontology
    nodes: tuple[str, ...]
    node_types: tuple[str, ...]  # a category's own name; an instance's type
    parent: tuple[int, ...]  # -1 for the root
    n_categories: int  # node n_categories + k is instance k

    @property
    def instances(self) -> tuple[str, ...]:
        return self.nodes[self.n_categories:]

    def children(self, v: int) -> list[int]:
        return [c for c, p in enumerate(self.parent) if p == v]

    def layer(self, v: int) -> int:
        return self.ontology.depth(self.node_types[v])

    def is_instance(self, v: int) -> bool:
        return v >= self.n_categories

    def is_a(self, v: int, name: str) -> bool:
        return self.ontology.is_a(self.node_types[v], name)


def leaf_types(ontology: Ontology) -> list[str]:
    inner = set(ontology.parent.values())
    return sorted(ontology.names - inner)


def instance_type(node: str, leaves: Iterable[str]) -> tuple[str, int] | None:
    """``cup_3`` → (``cup``, 3) when ``cup`` is a leaf type; None otherwise."""
    typ, _, k = node.rpartition("_")
    if typ in set(leaves) and k.isdigit() and int(k) >= 1 and k == str(int(k)):
        return typ, int(k)
    return None


def closure_for(ontology: Ontology, terms: Mapping[str, Formula],
                instances: int | Mapping[str, int] = 1) -> Closure:
    """The closure over ``ontology``: ``instances`` per leaf type (a number, or per type with 1
    for the rest), raised to the highest instance id a node set of ``terms`` names."""
    leaves = leaf_types(ontology)
    inner = sorted(set(ontology.parent.values()), key=lambda n: (ontology.depth(n), n))
    if isinstance(instances, int):
        count = dict.fromkeys(leaves, instances)
    else:
        unknown = sorted(set(instances) - set(leaves))
        if unknown:
            raise GstlError(f"instance count for {', '.join(unknown)}, which are not leaf types "
                            f"of the ontology (expected one of {', '.join(leaves)})")
        count = {t: instances.get(t, 1) for t in leaves}
    for typ, n in count.items():
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            raise GstlError(f"instances of {typ}: expected a whole number >= 1, got {n!r}")
    for name, f in sorted(terms.items()):
        for node in f.walk():
            scope = getattr(node, "scope", None)
            if not isinstance(scope, NodeSet):
                continue
            for nid in sorted(scope.nodes):
                if nid in inner:
                    continue
                hit = instance_type(nid, leaves)
                if hit is None:
                    raise GstlError(
                        f"term {name}: node {nid!r} of a node set names no node of the domain "
                        f"(expected a category, {', '.join(inner)}, or an instance "
                        f"<type>_<k> of a leaf type, e.g. {leaves[0]}_1)")
                count[hit[0]] = max(count[hit[0]], hit[1])
    ids = [f"{t}_{k}" for t in leaves for k in range(1, count[t] + 1)]
    clash = sorted(set(ids) & ontology.names)
    if clash:
        raise GstlError(f"instance id(s) {', '.join(clash)} clash with ontology names")
    nodes = (*inner, *ids)
    types = (*inner, *(t for t in leaves for _ in range(count[t])))
    index = {n: i for i, n in enumerate(nodes)}
    parent = tuple(index[ontology.parent[t]] if t in ontology.parent else -1 for t in types)
    return Closure(ontology, nodes, types, parent, len(inner))


def theory_ontology(theory) -> Ontology | None:
    """The ontology a theory states itself (``part_of/2`` facts, as mined theories carry it),
    or None when it states none."""
    import clingo

    parent: dict[str, str] = {}
    for fact in theory.extra:
        try:
            sym = clingo.parse_term(fact.rstrip().rstrip("."))
        except RuntimeError:
            continue
        if sym.type == clingo.SymbolType.Function and sym.name == "part_of" \
                and len(sym.arguments) == 2:
            child, up = (a.string if a.type == clingo.SymbolType.String else str(a)
                         for a in sym.arguments)
            parent[child] = up
    if not parent:
        return None
    roots = {p for p in parent.values() if p not in parent}
    if len(roots) != 1:
        raise GstlError("part_of/2 facts must form one tree (roots found: "
                        f"{', '.join(sorted(roots))})", file=theory.source)
    return Ontology(parent, roots.pop())


def default_ontology(source: str | None) -> Ontology:
    """The ontology of a domain: ``ontology.txt`` beside its domain file when there is one
    (``asp/clearing_table/``), else the bundled ``data/ontology.txt`` (as ``gstl mine``)."""
    if source is not None:  # a theory's source is "domain.lp, problem.lp": the domain first
        domain = Path(source) if Path(source).is_file() else Path(source.split(", ")[0])
        beside = domain.parent / "ontology.txt"
        if beside.is_file():
            return read_ontology(beside)
    from gstl.resources import data_dir

    return read_ontology(data_dir() / "ontology.txt")
