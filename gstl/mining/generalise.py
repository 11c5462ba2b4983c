"""From demonstrations to a parametric domain theory (Algorithm 1, then beyond the paper).

Per demonstration: template terms (:mod:`~gstl.mining.terms`), noise-filtered "Always" runs
(:mod:`~gstl.mining.always`), action-template instances (:mod:`~gstl.mining.until`). Then:

**One action per hand occurrence.** A hand run usually matches the template several ways (both
orders of a relation, ``empty`` terms). The instance kept names the action: τ1 and τ3 with the
same subject, in figure/ground order (the smaller object is located relative to the larger one,
as in every term of the paper: cup on plate, fork left of cup, spoon left of fork), with the
fewest ``empty`` terms, the hand's object as subject; then by name. A hand run that lies mostly
(more than half) inside a longer run of the same agent is incidental contact — the hand brushing
the fork while it grips the spoon — and is not an action.

**Side effects.** An action's delete and add effects are the scene terms (pair and empty terms)
that differ between the first and the last frame of its hand run: ``del = before − after``,
``add = after − before``. Terms that appear and vanish while the object is carried are in
neither state and are ignored.

**Effects seen only in some demonstrations** (the paper's a1 ends "fork left of cup" and starts
"fork left of empty" only where the fork was left of the cup). Conditional effects are not in
the fact schema, so an action whose demonstrations disagree is split into *variants with the
context as precondition*: each distinct effect set becomes a variant whose precondition is τ1
plus the terms it deletes that were true before every one of its occurrences but not before all
occurrences of the others (``fork_left_cup``). Every variant also deletes what the others delete
when that term was false before all of its own occurrences (a no-op there), so no variant keeps a
term true that the action may end. The variant without context keeps the base name; the others
are named ``<base>_if_<context term>``. When contexts cannot tell variants apart the action is
merged conservatively (add = what every occurrence added, del = what any deleted) and flagged.
Replaying a demonstration picks, at each step, the most specific applicable variant.

**Parameters and bounds.** Time stamps become the paper's parameters t1…t6, α1, β1, α2, β2; the
observed durations of the hand term and of both overlap windows are kept as (min, max) bounds in
seconds through each demonstration's fps. ``support`` counts the demonstrations an action (each
variant) was seen in; ``min_support`` filters.
"""

from __future__ import annotations

import json
import logging
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable
from gstl.logic.ast import Always, Formula, Until, UntilLink, interval
from gstl.mining import paper
from gstl.mining.always import (
    DEFAULT_MAX_GAP,
    DEFAULT_MIN_RUN,
    AlwaysRun,
    always_runs,
    check_filter,
    denoise,
)
from gstl.mining.terms import (
    DEFAULT_EPS,
    DEFAULT_TOL,
    STATE_KINDS,
    MinedTerm,
    Shape,
    TermSignals,
    agent_types,
    spatial_terms,
)
from gstl.mining.until import Primitive, primitives, scene_shape
from gstl.ontology import Ontology
from gstl.space.allen import Allen
from gstl.theory import Action, DomainTheory

log = logging.getLogger("gstl.mining")

DEFAULT_FPS = 30.0
PARAMETERS = ("t1", "t2", "t3", "t4", "t5", "t6", "alpha1", "beta1", "alpha2", "beta2")


@dataclass(frozen=True)
class Settings:
    eps: float = DEFAULT_EPS
    tol: float = DEFAULT_TOL
    min_run: int = DEFAULT_MIN_RUN
    max_gap: int = DEFAULT_MAX_GAP
    min_support: int = 1
    general: bool = True
    agents: frozenset[str] | None = None  # None: hand + children of body_part


# --------------------------------------------------------------------------- one demonstration


@dataclass(frozen=True)
class Occurrence:
    """One observed action: the template instance kept for a hand run, and its states."""

    demo: str
    primitive: Primitive
    pre: str
    hand: str
    effect: str
    before: frozenset[str]
    after: frozenset[str]
    fps: float

    @property
    def key(self) -> tuple[str, str, str]:
        return (self.hand, self.pre, self.effect)

    @property
    def deleted(self) -> frozenset[str]:
        return self.before - self.after

    @property
    def added(self) -> frozenset[str]:
        return self.after - self.before

    @property
    def frames(self) -> dict[str, int]:
        """The paper's parameters as observed (frames)."""
        p = self.primitive
        (a1, b1), (a2, b2) = p.windows
        lo = [int(f.interval.lo.value()) for f in (p.pre, p.hand, p.effect)]
        hi = [int(f.interval.hi.value()) for f in (p.pre, p.hand, p.effect)]
        return {"t1": lo[0], "t2": hi[0], "t3": lo[1], "t4": hi[1], "t5": lo[2], "t6": hi[2],
                "alpha1": a1, "beta1": b1, "alpha2": a2, "beta2": b2}

    def seconds(self) -> tuple[float, float, float]:
        """Durations of the hand term and of the two overlap windows, in seconds."""
        f = self.frames
        return ((f["t4"] - f["t3"]) / self.fps, (f["beta1"] - f["alpha1"]) / self.fps,
                (f["beta2"] - f["alpha2"]) / self.fps)


@dataclass
class DemoMining:
    name: str
    source: str | None
    fps: float
    signals: TermSignals  # noise-filtered
    runs: list[AlwaysRun]
    primitives: list[Primitive]
    occurrences: list[Occurrence]

    @property
    def terms(self) -> dict[str, MinedTerm]:
        return {t.name: t for t in self.signals.terms}

    def state(self, frame: int) -> frozenset[str]:
        return self.signals.at(frame, STATE_KINDS)


def object_sizes(tables: Iterable[FrameTable]) -> dict[str, float]:
    """Median box volume per type over all frames of all tables (figure/ground order)."""
    volumes: dict[str, list[np.ndarray]] = {}
    for table in tables:
        b = table.boxes
        vol = (b[..., 1] - b[..., 0]) * (b[..., 3] - b[..., 2]) * (b[..., 5] - b[..., 4])
        for k, typ in enumerate(table.types):
            v = vol[:, k]
            volumes.setdefault(typ, []).append(v[~np.isnan(v)])
    return {t: float(np.median(np.concatenate(v))) if sum(map(len, v)) else 0.0
            for t, v in volumes.items()}


def _canonical(shape: Shape, sizes: Mapping[str, float]) -> bool:
    """Figure/ground order: the subject is not larger than the object it is located by."""
    if shape.obj is None:
        return True
    return (sizes.get(shape.subject, 0.0), shape.subject) <= (sizes.get(shape.obj, 0.0),
                                                               shape.obj)


def preference(p: Primitive, names: Mapping[Formula, str], agents: Iterable[str],
               sizes: Mapping[str, float]) -> tuple:
    """Sort key among the template instances of one hand run (smallest is kept)."""
    s1, s3 = scene_shape(p.pre.arg, agents), scene_shape(p.effect.arg, agents)
    assert s1 is not None and s3 is not None
    nu1 = p.hand_object
    return (s1.subject != s3.subject,
            (not _canonical(s1, sizes)) + (not _canonical(s3, sizes)),
            (s1.obj is None) + (s3.obj is None),
            s1.subject != nu1,
            names[p.pre.arg], names[p.effect.arg])


def _incidental(hand_runs: Sequence[AlwaysRun], first: int, n: int) -> set[AlwaysRun]:
    """Hand runs lying more than half inside a longer run of the same agent."""
    out: set[AlwaysRun] = set()
    by_agent: dict[str, list[AlwaysRun]] = {}
    for run in hand_runs:
        by_agent.setdefault(run.term.shape.subject, []).append(run)
    for runs in by_agent.values():
        ranked = sorted(runs, key=lambda r: (r.last - r.first, r.term.name, r.first))
        top = np.full(n, -1, dtype=np.int64)  # per frame: the highest rank covering it
        for rank, run in enumerate(ranked):
            view = top[run.first - first:run.last - first + 1]
            np.maximum(view, rank, out=view)
        for rank, run in enumerate(ranked):
            view = top[run.first - first:run.last - first + 1]
            if 2 * int(np.count_nonzero(view > rank)) > len(view):
                out.add(run)
    return out


def mine_demo(table: FrameTable, ontology: Ontology, *, name: str, fps: float,
              settings: Settings = Settings(), sizes: Mapping[str, float] | None = None
              ) -> DemoMining:
    """Terms, Always runs, template instances and observed actions of one demonstration."""
    agents = agent_types(ontology) if settings.agents is None else settings.agents
    raw = spatial_terms(table, ontology, eps=settings.eps, tol=settings.tol, agents=agents,
                        general=settings.general)
    signals = denoise(raw, settings.min_run, settings.max_gap)
    runs = always_runs(signals)
    sizes = object_sizes([table]) if sizes is None else sizes
    formulas = [r.formula for r in runs]
    prims = primitives(formulas, agents)
    names = {t.formula: t.name for t in signals.terms}
    run_of = {r.formula: r for r in runs}
    hand_runs = [r for r in runs if r.term.kind == "hand"]
    skip = _incidental(hand_runs, signals.first_frame, signals.n_frames)
    by_hand: dict[Always, list[Primitive]] = {}
    for p in prims:
        if run_of[p.hand] not in skip:
            by_hand.setdefault(p.hand, []).append(p)
    occurrences = []
    for hand, options in by_hand.items():
        best = min(options, key=lambda p: preference(p, names, agents, sizes))
        h0, h1 = int(hand.interval.lo.value()), int(hand.interval.hi.value())
        occurrences.append(Occurrence(
            name, best, names[best.pre.arg], names[hand.arg], names[best.effect.arg],
            signals.at(h0, STATE_KINDS), signals.at(h1, STATE_KINDS), fps))
    occurrences.sort(key=lambda o: (o.frames["t3"], o.hand))
    return DemoMining(name, table.source, fps, signals, runs, prims, occurrences)


# --------------------------------------------------------------------------- across demonstrations


@dataclass
class MinedAction:
    action: Action
    key: tuple[str, str, str]  # (hand term, precondition τ1, effect τ3)
    context: frozenset[str]
    occurrences: list[Occurrence]
    exact: bool = True
    paper: str | None = None
    overlaps: tuple[tuple[Fraction | int, Fraction | int], tuple[Fraction | int, Fraction | int]] \
        | None = None

    @property
    def name(self) -> str:
        return self.action.name

    @property
    def demos(self) -> list[str]:
        return sorted({o.demo for o in self.occurrences})


@dataclass
class MiningResult:
    theory: DomainTheory
    actions: list[MinedAction]
    demos: list[DemoMining]
    settings: Settings
    terms: dict[str, MinedTerm]
    dropped: list[MinedAction] = field(default_factory=list)  # below min_support
    inconsistent: list[tuple[str, str, str]] = field(default_factory=list)

    @property
    def legend(self) -> dict[str, str]:
        """Mined action → the paper's action it matches."""
        return {a.name: a.paper for a in self.actions if a.paper is not None}


def parametric_formula(pre: Formula, hand: Formula, effect: Formula) -> Until:
    """The paper's action primitive with temporal parameters."""
    return Until(
        (Always(interval("t1", "t2"), pre), Always(interval("t3", "t4"), hand),
         Always(interval("t5", "t6"), effect)),
        (UntilLink(Allen.OVERLAPS, interval("alpha1", "beta1")),
         UntilLink(Allen.OVERLAPS, interval("alpha2", "beta2"))))


def _seconds(value: float) -> Fraction | int:
    q = Fraction(round(value * 100), 100)
    return int(q) if q.denominator == 1 else q


def _bounds(values: Iterable[float]) -> tuple[Fraction | int, Fraction | int]:
    values = list(values)
    return (_seconds(min(values)), _seconds(max(values)))


def _variants(occs: list[Occurrence]) -> tuple[list[tuple[frozenset[str], frozenset[str],
                                                          frozenset[str], list[Occurrence]]],
                                               bool]:
    """Split the occurrences of one action into (context, del, add, occurrences) variants."""
    groups: dict[tuple[frozenset[str], frozenset[str]], list[Occurrence]] = {}
    for o in occs:
        groups.setdefault((o.deleted, o.added), []).append(o)
    if len(groups) == 1:
        (dele, add), members = next(iter(groups.items()))
        return [(frozenset(), dele, add, members)], True
    order = sorted(groups.items(), key=lambda kv: (-len({o.demo for o in kv[1]}), -len(kv[1]),
                                                   sorted(kv[0][0]), sorted(kv[0][1])))
    all_dels = frozenset().union(*(d for d, _ in groups))
    variants = []
    for (dele, add), members in order:
        own_before = frozenset.intersection(*(o.before for o in members))
        others = [o for o in occs if o not in members]
        common_other = frozenset.intersection(*(o.before for o in others))
        context = (own_before & dele) - common_other
        noop = frozenset(x for x in all_dels if all(x not in o.before for o in members))
        variants.append((context, dele | noop, add, members))
    contexts = [v[0] for v in variants]
    separable = sum(1 for c in contexts if not c) <= 1 and all(
        not (c <= o.before) for c, _, _, members in variants for o in occs
        if c and o not in members)
    if separable:
        return variants, True
    persisted = frozenset(x for o in occs for x in o.before & o.after)
    add = frozenset.intersection(*(o.added for o in occs))
    dele = frozenset().union(*(o.deleted for o in occs)) - persisted
    return [(frozenset(), dele, add, occs)], False


def generalise(demos: Sequence[DemoMining], settings: Settings = Settings(),
               sizes: Mapping[str, float] | None = None,
               single: Iterable[str] = ()) -> MiningResult:
    """The parametric domain theory explaining every demonstration.

    ``single``: types with one instance per demonstration, for the consistency check.
    """
    sizes = sizes or {}
    terms: dict[str, MinedTerm] = {}
    for demo in demos:
        for t in demo.signals.terms:
            terms.setdefault(t.name, t)
    by_key: dict[tuple[str, str, str], list[Occurrence]] = {}
    for demo in demos:
        for o in demo.occurrences:
            by_key.setdefault(o.key, []).append(o)
    numbering: dict[str, int] = {}
    mined: list[MinedAction] = []
    for key in sorted(by_key, key=lambda k: (terms[k[0]].shape.obj or "", k[1], k[2], k[0])):
        hand, pre, effect = key
        obj = terms[hand].shape.obj
        numbering[obj] = numbering.get(obj, 0) + 1
        base = f"move_{obj}_{numbering[obj]}"
        variants, exact = _variants(by_key[key])
        used: set[str] = set()
        formula = str(parametric_formula(terms[pre].formula, terms[hand].formula,
                                         terms[effect].formula))
        for context, dele, add, occs in variants:
            name = base
            if context:
                first = sorted(context, key=lambda n: (terms[n].shape.obj is None,
                                                       not _canonical(terms[n].shape, sizes),
                                                       n))[0]
                name = f"{base}_if_{first}"
            while name in used:
                name += "_"
            used.add(name)
            seconds = [o.seconds() for o in occs]
            action = Action(
                name=name, pre=frozenset({pre}) | context, add=add, delete=dele,
                agent=terms[hand].shape.subject,
                hand_term=hand, duration=_bounds(s[0] for s in seconds),
                support=len({o.demo for o in occs}), formula=formula)
            mined.append(MinedAction(
                action, key, context, list(occs), exact, paper.paper_action(pre, hand, effect),
                (_bounds(s[1] for s in seconds), _bounds(s[2] for s in seconds))))
    kept = [a for a in mined if (a.action.support or 0) >= settings.min_support]
    dropped = [a for a in mined if a not in kept]
    kept, inconsistent = check_consistency(kept, terms, single)
    return MiningResult(build_theory(kept, terms), kept, list(demos), settings, terms, dropped,
                        inconsistent)


def check_consistency(actions: list[MinedAction], terms: Mapping[str, MinedTerm],
                      single: Iterable[str]) -> tuple[list[MinedAction],
                                                      list[tuple[str, str, str]]]:
    """Definition 4 over the action formulas; of an inconsistent pair the action with less
    support (then the later name) is dropped and the pair reported as (a, b, dropped)."""
    from gstl.mining.consistency import Bounds, inconsistent_pairs

    formulas, bounds = {}, {}
    for a in actions:
        hand, pre, effect = a.key
        formulas[a.name] = parametric_formula(terms[pre].formula, terms[hand].formula,
                                              terms[effect].formula)
        bounds[a.name] = Bounds(a.action.duration, a.overlaps or (None, None))
    report = []
    gone: set[str] = set()
    by_name = {a.name: a for a in actions}
    for x, y in inconsistent_pairs(formulas, bounds, single):
        if x in gone or y in gone:
            continue
        worse = max((by_name[x], by_name[y]), key=lambda a: (-(a.action.support or 0), a.name))
        gone.add(worse.name)
        report.append((x, y, worse.name))
        log.warning("inconsistent pair %s, %s (Definition 4): dropped %s", x, y, worse.name)
    return [a for a in actions if a.name not in gone], report


def build_theory(actions: Sequence[MinedAction], terms: Mapping[str, MinedTerm]) -> DomainTheory:
    used: set[str] = set()
    for a in actions:
        act = a.action
        used |= act.pre | act.add | act.delete | {act.hand_term}
    extra = []
    for a in actions:
        if a.overlaps is not None:
            for part, (lo, hi) in zip(("pre", "effect"), a.overlaps, strict=True):
                extra.append(f"overlap({a.name}, {part}, {_num(lo)}, {_num(hi)}).")
    return DomainTheory({n: terms[n].text for n in sorted(used)},
                        {a.name: a.action for a in sorted(actions, key=lambda a: a.name)},
                        None, tuple(sorted(extra)))


def _num(value: Fraction | int) -> str:
    return str(value) if isinstance(value, int) else f'"{float(value)}"'


def _mine_demo_job(job: tuple) -> DemoMining:
    """Module-level, so local processes and Dask workers can run it."""
    table, ontology, name, rate, settings, sizes = job
    return mine_demo(table, ontology, name=name, fps=rate, settings=settings, sizes=sizes)


def mine(tables: Sequence[FrameTable], ontology: Ontology, *, fps: Sequence[float] | None = None,
         names: Sequence[str] | None = None, settings: Settings = Settings(), jobs: int = 1,
         scheduler: str | None = None) -> MiningResult:
    """Algorithm 1 over several demonstrations, then generalisation (the whole pipeline).

    Each demonstration is mined on its own (in parallel with ``jobs`` or on a Dask
    ``scheduler``); generalisation then reads them in input order, so the result is the serial
    one."""
    from gstl.parallel import run_all

    if not tables:
        raise GstlError("no frame tables to mine")
    check_filter(settings.min_run, settings.max_gap)
    if settings.min_support < 1:
        raise GstlError(f"--min-support must be at least 1, found {settings.min_support}")
    fps = list(fps) if fps is not None else [DEFAULT_FPS] * len(tables)
    for rate, table in zip(fps, tables, strict=True):
        if not (rate > 0 and math.isfinite(rate)):
            raise GstlError(f"fps must be a positive number, found {rate}", file=table.source)
    names = list(names) if names is not None else demo_names([t.source for t in tables])
    sizes = object_sizes(tables)
    work = [(t, ontology, n, r, settings, sizes)
            for t, n, r in zip(tables, names, fps, strict=True)]
    demos = run_all(_mine_demo_job, work, jobs=jobs, scheduler=scheduler)
    return generalise(demos, settings, sizes, single_instance_types(tables))


def single_instance_types(tables: Iterable[FrameTable]) -> frozenset[str]:
    """Types with at most one object in every table."""
    counts: dict[str, int] = {}
    for table in tables:
        for typ in set(table.types):
            counts[typ] = max(counts.get(typ, 0), table.types.count(typ))
    return frozenset(t for t, c in counts.items() if c == 1)


def demo_names(sources: Sequence[str | None]) -> list[str]:
    """Short, unique names for demonstrations: file stems, numbered when they repeat."""
    stems = [Path(s).stem if s else f"demo{i + 1}" for i, s in enumerate(sources)]
    out = []
    for i, stem in enumerate(stems):
        out.append(stem if stems.count(stem) == 1 else f"{stem}_{stems[:i + 1].count(stem)}")
    return out


def read_fps(frames_path: str | os.PathLike[str]) -> float | None:
    """The fps stored beside a frame table: ``FRAMES.json`` with a top-level ``fps`` key, else a
    JSON file in the same folder with ``fps`` that names the table's file (as the rendered
    demonstrations' ``demo1.json`` names ``"truth": "demo1_truth.csv"``)."""
    frames = Path(frames_path)
    own = frames.with_suffix(".json")
    candidates = [own] + sorted(p for p in frames.parent.glob("*.json") if p != own)
    for path in candidates:
        if not path.is_file():
            continue
        try:
            data = json.loads(path.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
            if path == own:
                raise GstlError(f"cannot read fps ({error})", file=path) from None
            continue
        if not isinstance(data, dict) or "fps" not in data:
            continue
        if path != own and frames.name not in {v for v in data.values() if isinstance(v, str)}:
            continue
        value = data["fps"]
        if isinstance(value, bool) or not isinstance(value, int | float) or not value > 0:
            raise GstlError(f"fps must be a positive number, found {value!r}", file=path)
        return float(value)
    return None


# --------------------------------------------------------------------------- replay


@dataclass(frozen=True)
class ReplayStep:
    occurrence: Occurrence | None  # None: the demonstration's last frame
    action: str | None
    predicted: frozenset[str]
    observed: frozenset[str]

    @property
    def ok(self) -> bool:
        return self.action is not None and self.predicted == self.observed


def apply(action: Action, state: frozenset[str]) -> frozenset[str]:
    return (state - action.delete) | action.add


def choose(actions: Iterable[Action], state: frozenset[str]) -> Action | None:
    """The most specific applicable action (largest precondition, then name)."""
    applicable = [a for a in actions if a.pre <= state]
    if not applicable:
        return None
    return min(applicable, key=lambda a: (-len(a.pre), a.name))


def replay(result: MiningResult, demo: DemoMining) -> list[ReplayStep]:
    """Run the demonstration's observed actions on the theory from its first frame."""
    by_key: dict[tuple[str, str, str], list[Action]] = {}
    for a in result.actions:
        by_key.setdefault(a.key, []).append(a.action)
    state = demo.state(demo.signals.first_frame)
    steps = []
    for occ in demo.occurrences:
        action = choose(by_key.get(occ.key, []), state)
        if action is not None:
            state = apply(action, state)
        steps.append(ReplayStep(occ, None if action is None else action.name, state, occ.after))
    steps.append(ReplayStep(None, "end", state, demo.state(demo.signals.last_frame)))
    return steps
