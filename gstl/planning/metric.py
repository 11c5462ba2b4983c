"""The verifier's metric check: replay a plan on the scene's boxes and recompute its terms.

The symbolic theory says what an action adds and deletes; whether the world agrees depends on
where things end up. A mined action knows that from its demonstrations: where its object comes to
rest relative to a reference object (``placement``), and what rides along with it (``carries``).
Starting from the boxes of the initial scene (``box`` facts, what ``gstl scene`` saw), each step
moves its objects there, and every precondition of the next step, and the goals at the end, are
evaluated on the moved boxes by the project's own monitor (the same graph and GSTL semantics the
miner used, with the theory's ε and δ). A precondition that the geometry does not support is a
metric failure: the plan would ask the robot to act in a situation that cannot arise.

This is the third check beside the temporal (pySMT) and spatial (PySAT) ones: the SAT check asks
whether *some* layout has the required terms; this one asks whether *the* layout the plan
produces has them. Facts (metres as decimal strings)::

    part_of(cup, tool).                          % the ontology (child, parent)
    neighbour_distance("0.06").  allen_tolerance("0.01").
    moves(a1, cup).  placement(a1, cup, plate, "0.0", "0.01", "0.02").  carries(a4, cup).
    box(cup_1, cup, "-0.04", "0.04", "0.68", "0.76", "0.75", "0.85").   % the problem's scene

``placement(A, X, R, DX, DY, DZ)``: after A, X's box centre is R's box centre plus (DX, DY, DZ);
X keeps its size; what A carries shifts with X. X and R are instances of the scene or types with
exactly one instance there. A theory without placements has no metric model (hand-written
domains); one with placements must have one for every action.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import clingo
import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.logic import parse
from gstl.logic.ast import Formula, atoms
from gstl.monitor import Monitor
from gstl.ontology import Ontology
from gstl.space.graph import build_signal
from gstl.theory import DomainTheory, Problem

Box = tuple[float, float, float, float, float, float]  # x0, x1, y0, y1, z0, z1


@dataclass(frozen=True)
class Placement:
    """Where an action leaves its object: relative to ``reference``, by ``offset``."""

    obj: str
    reference: str
    offset: tuple[float, float, float]
    carries: frozenset[str] = frozenset()


@dataclass(frozen=True)
class MetricModel:
    ontology: Ontology
    eps: float
    tol: float
    placements: Mapping[str, Placement]
    boxes: Mapping[str, Box]  # instance → box in the initial scene
    types: Mapping[str, str]  # instance → type


@dataclass(frozen=True)
class MetricFailure:
    step: int  # 1-based step of the plan; len(steps) + 1 for the goals
    action: str | None  # None for the goals
    term: str
    rule: str  # "precondition" or "goal"
    where: str = ""  # the centres of the objects the term names, on the replayed boxes

    def text(self) -> str:
        at = f" ({self.where})" if self.where else ""
        if self.action is None:
            return (f"after the last step the goal {self.term} does not hold on the replayed "
                    f"boxes{at}")
        return (f"step {self.step} ({self.action}): precondition {self.term} does not hold on "
                f"the replayed boxes{at}")


@dataclass(frozen=True)
class MetricOutcome:
    feasible: bool
    failures: tuple[MetricFailure, ...]
    states: tuple[frozenset[str], ...]  # terms that hold before step 1, after step 1, …
    boxes: tuple[Mapping[str, Box], ...]
    notes: tuple[str, ...] = field(default=())

    @property
    def reasons(self) -> list[str]:
        return [f"metric: {f.text()}" for f in self.failures]


# --------------------------------------------------------------------------- reading the facts


class NoScene(GstlError):
    """A metric model without the scene to replay it on (the problem states no boxes)."""


def _args(fact: str) -> tuple[str, list[clingo.Symbol]] | None:
    try:
        sym = clingo.parse_term(fact.rstrip().rstrip("."))
    except RuntimeError:
        return None
    if sym.type != clingo.SymbolType.Function:
        return None
    return sym.name, list(sym.arguments)


def _text(sym: clingo.Symbol) -> str:
    return sym.string if sym.type == clingo.SymbolType.String else str(sym)


def _metres(sym: clingo.Symbol, what: str, source: str | None) -> float:
    try:
        value = float(_text(sym)) if sym.type != clingo.SymbolType.Number else float(sym.number)
    except ValueError:
        raise GstlError(f"{what} must be a number in metres, found {sym}", file=source) from None
    if not np.isfinite(value):
        raise GstlError(f"{what} must be finite, found {sym}", file=source)
    return value


_SIGNATURES = {"part_of": 2, "neighbour_distance": 1, "allen_tolerance": 1, "moves": 2,
               "placement": 6, "carries": 2, "box": 8}


def metric_facts(facts: Iterable[str]) -> dict[str, list[list[clingo.Symbol]]]:
    """The metric model's facts among ``facts`` (fact texts), by predicate."""
    out: dict[str, list[list[clingo.Symbol]]] = {name: [] for name in _SIGNATURES}
    for fact in facts:
        parsed = _args(fact)
        if parsed is not None and _SIGNATURES.get(parsed[0]) == len(parsed[1]):
            out[parsed[0]].append(parsed[1])
    return out


def metric_model(theory: DomainTheory, problem: Problem) -> MetricModel | None:
    """The metric model stated by the theory and the problem, or None if it states none."""
    source = problem.source or theory.source
    facts = metric_facts([*theory.extra, *getattr(problem, "extra", ())])
    if not facts["placement"]:
        return None
    parent = {_text(c): _text(p) for c, p in facts["part_of"]}
    roots = {p for p in parent.values() if p not in parent}
    if len(roots) != 1:
        raise GstlError("the metric model needs part_of/2 facts forming one ontology tree "
                        f"(found roots: {', '.join(sorted(roots)) or 'none'})", file=source)
    ontology = Ontology(parent, next(iter(roots)))

    def one(name: str) -> float:
        values = {_metres(a[0], name, source) for a in facts[name]}
        if len(values) != 1:
            raise GstlError(f"the metric model needs exactly one {name}(…) fact, found "
                            f"{len(values)}", file=source)
        return values.pop()

    eps, tol = one("neighbour_distance"), one("allen_tolerance")
    boxes: dict[str, Box] = {}
    types: dict[str, str] = {}
    for obj, typ, *coords in facts["box"]:
        name = _text(obj)
        box = tuple(_metres(c, f"box of {name}", source) for c in coords)
        if name in boxes and boxes[name] != box:
            raise GstlError(f"object {name} has two different boxes", file=source)
        if box[0] > box[1] or box[2] > box[3] or box[4] > box[5]:
            raise GstlError(f"box of {name}: each lower bound must not exceed its upper bound",
                            file=source)
        boxes[name], types[name] = box, _text(typ)  # type: ignore[assignment]
    if not boxes:
        raise NoScene("the theory has placement facts but the problem has no box/8 facts "
                      "(the initial scene's boxes, as gstl scene writes them)")
    carried: dict[str, set[str]] = {}
    for action, obj in facts["carries"]:
        carried.setdefault(_text(action), set()).add(_text(obj))
    placements: dict[str, Placement] = {}
    for action, obj, ref, *delta in facts["placement"]:
        name = _text(action)
        if name in placements:
            raise GstlError(f"action {name} has two placement facts", file=source)
        placements[name] = Placement(
            _text(obj), _text(ref), tuple(_metres(d, f"placement of {name}", source)
                                          for d in delta),  # type: ignore[arg-type]
            frozenset(carried.get(name, ())))
    missing = sorted(set(theory.actions) - set(placements))
    if missing:
        raise GstlError("the metric model has no placement for action(s) "
                        f"{', '.join(missing)}: every action needs one", file=source)
    unknown = sorted(set(placements) - set(theory.actions))
    if unknown:
        raise GstlError(f"placement for unknown action(s) {', '.join(unknown)}", file=source)
    return MetricModel(ontology, eps, tol, placements, boxes, types)


# --------------------------------------------------------------------------- the replay


def _instance(model: MetricModel, name: str) -> str:
    if name in model.boxes:
        return name
    matches = sorted(o for o, t in model.types.items() if t == name)
    if len(matches) != 1:
        what = "no object" if not matches else f"{len(matches)} objects"
        raise GstlError(f"the metric model names {name}, but the scene has {what} of that "
                        "name or type")
    return matches[0]


def _centre(box: Box) -> np.ndarray:
    b = np.asarray(box, dtype=float)
    return np.array([(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2])


def _shift(box: Box, delta: np.ndarray) -> Box:
    x0, x1, y0, y1, z0, z1 = box
    dx, dy, dz = (float(d) for d in delta)
    return (x0 + dx, x1 + dx, y0 + dy, y1 + dy, z0 + dz, z1 + dz)


def move(model: MetricModel, boxes: Mapping[str, Box], step: Iterable[str]) -> dict[str, Box]:
    """The boxes after one step: every action places its object relative to the boxes *before*
    the step (actions of one step run in parallel, on different objects)."""
    out = dict(boxes)
    for action in sorted(step):
        p = model.placements[action]
        obj, ref = _instance(model, p.obj), _instance(model, p.reference)
        target = _centre(boxes[ref]) + np.asarray(p.offset)
        delta = target - _centre(boxes[obj])
        for rider in {obj, *(_instance(model, c) for c in p.carries)}:
            out[rider] = _shift(boxes[rider], delta)
    return out


class TermEvaluator:
    """The theory's terms on one set of boxes, through the monitor."""

    def __init__(self, model: MetricModel, theory: DomainTheory) -> None:
        self.model = model
        self.objects = tuple(sorted(model.boxes))
        self.formulas: dict[str, Formula] = {}
        for name, text in theory.terms.items():
            if text is None:
                continue
            try:
                self.formulas[name] = parse(text)
            except GstlError as error:
                raise GstlError(f"term {name}: {error}", file=theory.source) from None

    def where(self, boxes: Mapping[str, Box], term: str) -> str:
        """The centres of the scene's objects whose types the term names."""
        named = atoms(self.formulas[term]) if term in self.formulas else set()
        parts = []
        for obj in self.objects:
            if self.model.types[obj] in named:
                c = _centre(boxes[obj])
                parts.append(f"{obj} at ({c[0]:.3f}, {c[1]:.3f}, {c[2]:.3f})")
        return ", ".join(parts)

    def holds(self, boxes: Mapping[str, Box], names: Iterable[str]) -> frozenset[str]:
        names = [n for n in names if n in self.formulas]
        if not names:
            return frozenset()
        array = np.array([[boxes[o] for o in self.objects]], dtype=float)
        table = FrameTable(0, self.objects, tuple(self.model.types[o] for o in self.objects),
                           array, "metric replay")
        monitor = Monitor(build_signal(table, self.model.ontology, eps=self.model.eps,
                                       tol=self.model.tol))
        return frozenset(n for n in names if bool(monitor.holds(self.formulas[n])[0]))


def replay(model: MetricModel, theory: DomainTheory, problem: Problem,
           steps: Sequence[Iterable[str]]) -> MetricOutcome:
    """Replay ``steps`` from the scene's boxes; each step's preconditions, and the goals at the
    end, must hold on the boxes the earlier steps produced."""
    evaluator = TermEvaluator(model, theory)
    watched = set(problem.goal)
    for action in theory.actions.values():
        watched |= action.pre
    boxes: dict[str, Box] = dict(model.boxes)
    states = [evaluator.holds(boxes, watched)]
    trail = [dict(boxes)]
    failures: list[MetricFailure] = []
    notes: list[str] = []
    untextual = sorted(t for t in watched if t not in evaluator.formulas)
    if untextual:
        raise GstlError("the metric check needs the GSTL text of term(s) "
                        f"{', '.join(untextual)} (add gstl/2 facts)", file=theory.source)
    for number, step in enumerate(steps, start=1):
        step = sorted(step)
        for action in step:
            for term in sorted(theory.actions[action].pre - states[-1]):
                failures.append(MetricFailure(number, action, term, "precondition",
                                              evaluator.where(boxes, term)))
        boxes = move(model, boxes, step)
        trail.append(dict(boxes))
        states.append(evaluator.holds(boxes, watched))
    for term in sorted(problem.goal - states[-1]):
        failures.append(MetricFailure(len(trail), None, term, "goal",
                                      evaluator.where(boxes, term)))
    return MetricOutcome(not failures, tuple(failures), tuple(states), tuple(trail), tuple(notes))


__all__ = ["MetricFailure", "NoScene", "MetricModel", "MetricOutcome", "Placement", "metric_facts",
           "metric_model", "move", "replay"]
