"""From demonstrations to a parametric domain theory (Algorithm 1, then beyond the paper).

Per demonstration: template terms (:mod:`~gstl.mining.terms`), noise-filtered "Always" runs
(:mod:`~gstl.mining.always`), action-template instances (:mod:`~gstl.mining.until`). Then:

**Hand runs per agent instance.** Hand terms are read per hand instance (contact or carrying,
:mod:`~gstl.mining.hands`), so two hands working over one table are two agents: each instance's
hand runs meet the scene runs in the Until template on their own.

**One action per hand occurrence.** A hand run usually matches the template several ways (both
orders of a relation, ``empty`` terms). The instance kept names the action: first one whose
τ1 holds in the scene state just before the hand run and whose τ3 holds just after it (a
relation held only for a moment at the grasp, or on the way, is no precondition or effect of
the move), then τ1 and τ3 with the same subject, in figure/ground order (the smaller object is
located relative to the larger one, as in every term of the paper: cup on plate, fork left of
cup, spoon left of fork), with the fewest ``empty`` terms, the hand's object as subject; then
by name. A hand run of an object that does not move, lying mostly (more than half) inside a
longer run of the same agent instance, is
incidental contact — the hand brushing the fork while it grips the spoon — and is not an action.

**Effects** (:mod:`~gstl.mining.effects`): from the scene states just before and after each
hand run, with conditional effects (``add_if``/``del_if``) where demonstrations disagree, and
every relation of a moved object deleted unless a demonstration shows it surviving the move.

**Agents.** An action carries the agent type (``agent_type``) and the instance that performed
it (``agent``). When the demonstrations' tables hold one agent instance, actions are named
``move_<object>_<n>``; with several, one action per instance that performed it,
``move_<object>_<n>_by_<instance>`` (effects learned from all instances' occurrences, timing and
support from the instance's own).

**Parameters and bounds.** Time stamps become the paper's parameters t1…t6, α1, β1, α2, β2; the
observed lengths of the hand term (``hand_duration``) and of both overlap windows
(``overlap(A, pre|effect, …)``) are kept as (min, max) bounds in seconds through each
demonstration's fps. Mined theories state no ``duration``: how long a move takes when planned is
the planner's input (``--durations``). ``support`` counts the demonstrations an action was seen
in; ``min_support`` filters.
"""

from __future__ import annotations

import itertools
import logging
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

from gstl.errors import GstlError, loads_json, read_user_text
from gstl.frames import FrameTable
from gstl.logic.ast import Always, Formula, Until, UntilLink, interval
from gstl.mining import paper
from gstl.mining.always import (
    DEFAULT_MAX_GAP,
    DEFAULT_MIN_RUN,
    AlwaysRun,
    always_runs,
    check_filter,
    clean,
    denoise,
    runs_of,
)
from gstl.mining.effects import Effects, Observed, sound_effects
from gstl.mining.episodes import Episode, episodes
from gstl.mining.glitches import without_glitches
from gstl.mining.hands import (
    DEFAULT_CONTACT,
    DEFAULT_CONTACT_MARGIN,
    DEFAULT_MIN_MOTION,
    DEFAULT_REACH,
    DEFAULT_SPEED,
    DEFAULT_WINDOW,
    HandSignals,
    Motion,
)
from gstl.mining.noise import SCALED, check_measurable, noise_scale
from gstl.mining.terms import (
    DEFAULT_BRIDGE,
    DEFAULT_EPS,
    DEFAULT_MARGIN,
    DEFAULT_REST,
    DEFAULT_TOL,
    DEFAULT_TOL_MARGIN,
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
from gstl.theory import Action, DomainTheory, Number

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
    margin: float = DEFAULT_MARGIN
    tol_margin: float = DEFAULT_TOL_MARGIN
    rest: float = DEFAULT_REST
    contact: float = DEFAULT_CONTACT
    contact_margin: float = DEFAULT_CONTACT_MARGIN
    speed: float = DEFAULT_SPEED
    window: float = DEFAULT_WINDOW
    min_motion: float = DEFAULT_MIN_MOTION
    reach: float = DEFAULT_REACH
    bridge: float = DEFAULT_BRIDGE  # seconds
    still: bool = True  # relations of still objects from their still stretch's box
    #: the jitter-derived thresholds (noise.SCALED) are multiplied by this; None: each take's
    #: own noise scale (:mod:`~gstl.mining.noise`)
    noise: float | None = None
    fixed: frozenset[str] = frozenset()  # of noise.SCALED: given explicitly, never scaled

    def bridge_frames(self, fps: float) -> int:
        return max(0, int(round(self.bridge * fps)))

    def scaled(self, scale: float) -> Settings:
        """The settings with the jitter-derived thresholds ``scale`` times wider (those in
        ``fixed`` as given)."""
        from dataclasses import replace

        return replace(self, **{n: getattr(self, n) * scale for n in SCALED
                                if n not in self.fixed})

    def for_table(self, table: FrameTable, agents: frozenset[str]) -> tuple[Settings, float]:
        """The settings a table is mined with, and its noise scale; a table too noisy for ε
        (:func:`~gstl.mining.noise.check_measurable`) is refused."""
        check_measurable(table, agents, self.eps)
        scale = noise_scale(table, agents) if self.noise is None else self.noise
        return self.scaled(scale), scale

    def motion(self, fps: float) -> Motion:
        return Motion(self.contact, self.contact_margin, self.speed, self.window,
                      self.min_motion, fps, reach=self.reach)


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
    agent: str = "hand"  # the agent instance (an object of the frame table)
    agent_type: str = "hand"
    moved: frozenset[str] = frozenset()  # object types moved by (or with) the hand
    #: the other (precondition, effect) pairs of this hand run that only the names set apart
    #: from the one kept (:data:`TEMPLATE_RULE`)
    tied: tuple[tuple[str, str], ...] = ()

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
        """Lengths of the hand term and of the two overlap windows, in seconds."""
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
    hand_runs: list[tuple[str, AlwaysRun]] = field(default_factory=list)  # (agent, run)
    episodes: list[Episode] = field(default_factory=list)
    agents: list[str] = field(default_factory=list)  # the agent instances of the table
    noise_scale: float = 1.0  # the jitter-derived thresholds were this many times the defaults
    #: hand runs whose template instance changed no relation of what they moved (put backs):
    #: episodes, not actions (reported in --json with no action)
    put_back: list[Occurrence] = field(default_factory=list)

    @property
    def terms(self) -> dict[str, MinedTerm]:
        return {t.name: t for t in self.signals.terms}

    def state(self, frame: int) -> frozenset[str]:
        return self.signals.at(frame, STATE_KINDS)


#: Seconds over which the scene state just before and just after a hand run is read.
SETTLE = 1.0


def settled(signals: TermSignals, lo: int, hi: int) -> frozenset[str]:
    """The state terms holding in most frames ``lo..hi`` (clipped to the table; the nearest
    frame when nothing is left). At a grasp or a release the hand is at the object: its pixels
    enter the object's depth for about ten frames (the box jumps towards the camera) and
    relations near their thresholds flicker frame to frame. The state the move started from,
    and the one it left, is what the scene shows over a second beside the hand run, not one
    frame of it."""
    first, last = signals.first_frame, signals.first_frame + signals.n_frames - 1
    a, b = max(lo, first), min(hi, last)
    if a > b:
        return signals.at(min(max(lo, first), last), STATE_KINDS)
    rows = signals.signals[a - first:b - first + 1]
    held = 2 * rows.sum(axis=0) > len(rows)
    return frozenset(t.name for j, t in enumerate(signals.terms)
                     if held[j] and t.kind in STATE_KINDS)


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


#: How one template instance of a hand run is kept (the key below, smallest first); the
#: instances equal but for the last step are reported as tied (``Occurrence.tied``).
TEMPLATE_RULE = ("precondition settled just before the hand run, effect settled just after it, "
                 "precondition and effect about one subject, figure/ground order (a subject "
                 "not larger than its reference), relations between two objects before "
                 "relations to empty, the moved object as subject, then the names")


def preference(p: Primitive, names: Mapping[Formula, str], agents: Iterable[str],
               sizes: Mapping[str, float]) -> tuple:
    """Sort key among the template instances of one hand run (smallest is kept); its last two
    entries are the names, the rule's last step (ties: ``Occurrence.tied``)."""
    s1, s3 = scene_shape(p.pre.arg, agents), scene_shape(p.effect.arg, agents)
    assert s1 is not None and s3 is not None
    nu1 = p.hand_object
    return (s1.subject != s3.subject,
            (not _canonical(s1, sizes)) + (not _canonical(s3, sizes)),
            (s1.obj is None) + (s3.obj is None),
            s1.subject != nu1,
            names[p.pre.arg], names[p.effect.arg])


def _incidental(hand_runs: Sequence[tuple[str, AlwaysRun]], first: int, n: int,
                still: set[tuple[str, AlwaysRun]]) -> set[tuple[str, AlwaysRun]]:
    """Hand runs of an object that does not move (``still``) lying more than half inside a
    longer run of the same agent instance."""
    out: set[tuple[str, AlwaysRun]] = set()
    by_agent: dict[str, list[AlwaysRun]] = {}
    for agent, run in hand_runs:
        by_agent.setdefault(agent, []).append(run)
    for agent, runs in by_agent.items():
        ranked = sorted(runs, key=lambda r: (r.last - r.first, r.term.name, r.first))
        top = np.full(n, -1, dtype=np.int64)  # per frame: the highest rank covering it
        for rank, run in enumerate(ranked):
            view = top[run.first - first:run.last - first + 1]
            np.maximum(view, rank, out=view)
        for rank, run in enumerate(ranked):
            view = top[run.first - first:run.last - first + 1]
            if (agent, run) in still and 2 * int(np.count_nonzero(view > rank)) > len(view):
                out.add((agent, run))
    return out


def clean_hands(hands: HandSignals, min_run: int, max_gap: int) -> HandSignals:
    """The per-instance contact signals noise-filtered as the term signals are."""
    engaged = hands.engaged.copy()
    for q in range(engaged.shape[1]):
        engaged[:, q] = clean(engaged[:, q], min_run, max_gap)
    return hands.with_engaged(engaged)


def agent_runs(signals: TermSignals, hands: HandSignals, types: Sequence[str]
               ) -> list[tuple[str, AlwaysRun, frozenset[str]]]:
    """(agent instance, hand-term run, object types moved by that hand during the run)."""
    hand_terms = {(t.shape.subject, t.shape.obj): t for t in signals.terms if t.kind == "hand"}
    columns: dict[tuple[int, str], list[int]] = {}
    for q, (h, k) in enumerate(hands.pairs):
        columns.setdefault((h, types[k]), []).append(q)
    moving = hands.engaged & hands.moving[:, [k for _, k in hands.pairs]]
    out = []
    for (h, obj_type), qs in sorted(columns.items()):
        term = hand_terms.get((types[h], obj_type))
        if term is None:
            continue
        signal = hands.engaged[:, qs].any(axis=1)
        starts, ends = runs_of(signal)
        for a, b in zip(starts, ends, strict=True):
            window = moving[a:b + 1]
            moved = frozenset(types[k] for q, (hh, k) in enumerate(hands.pairs)
                              if hh == h and window[:, q].any())
            run = AlwaysRun(term, int(a) + signals.first_frame, int(b) + signals.first_frame)
            out.append((hands.objects[h], run, moved))
    return out


def mine_demo(table: FrameTable, ontology: Ontology, *, name: str, fps: float,
              settings: Settings = Settings(), sizes: Mapping[str, float] | None = None
              ) -> DemoMining:
    """Terms, Always runs, template instances, observed actions and hand–object episodes of
    one demonstration."""
    agents = agent_types(ontology) if settings.agents is None else settings.agents
    table = without_glitches(table, settings.bridge_frames(fps), agents)
    settings, scale = settings.for_table(table, agents)
    raw = spatial_terms(table, ontology, eps=settings.eps, tol=settings.tol, agents=agents,
                        general=settings.general, margin=settings.margin,
                        tol_margin=settings.tol_margin, motion=settings.motion(fps),
                        bridge=settings.bridge_frames(fps), still=settings.still,
                        rest=settings.rest)
    signals = denoise(raw, settings.min_run, settings.max_gap, single_instance_types([table]))
    assert raw.hands is not None
    hands = clean_hands(raw.hands, settings.min_run, settings.max_gap)
    runs = always_runs(signals)
    sizes = object_sizes([table]) if sizes is None else sizes
    names = {t.formula: t.name for t in signals.terms}
    scene_runs = [r.formula for r in runs if r.term.kind in STATE_KINDS]
    per_agent = agent_runs(signals, hands, table.types)
    still = {(agent, run) for agent, run, moved in per_agent
             if run.term.shape.obj not in moved}
    skip = _incidental([(a, r) for a, r, _ in per_agent], signals.first_frame, signals.n_frames,
                       still)
    moved_of = {(a, r): m for a, r, m in per_agent}
    prims: list[Primitive] = []
    occurrences = []
    put_back: list[Occurrence] = []
    terms = {t.name: t for t in signals.terms}
    w = max(1, int(round(SETTLE * fps)))
    agent_names = sorted({a for a, _, _ in per_agent})
    type_of = dict(zip(table.objects, table.types, strict=True))
    for agent in agent_names:
        mine_runs = [r for a, r, _ in per_agent if a == agent]
        found = primitives(scene_runs + [r.formula for r in mine_runs], agents)
        prims += found
        run_of = {r.formula: r for r in mine_runs}
        by_hand: dict[Always, list[Primitive]] = {}
        for p in found:
            if (agent, run_of[p.hand]) not in skip:
                by_hand.setdefault(p.hand, []).append(p)
        for hand, options in by_hand.items():
            h0, h1 = int(hand.interval.lo.value()), int(hand.interval.hi.value())
            before = settled(signals, h0 - w, h0 - 1)
            after = settled(signals, h1 + 1, h1 + w)
            ranks = [(names[p.pre.arg] not in before, names[p.effect.arg] not in after,
                      *preference(p, names, agents, sizes)) for p in options]
            top = min(range(len(options)), key=ranks.__getitem__)
            best = options[top]
            tied = tuple(sorted({(names[p.pre.arg], names[p.effect.arg])
                                 for p, r in zip(options, ranks, strict=True)
                                 if p is not best and r[:-2] == ranks[top][:-2]}))
            run = run_of[hand]
            occ = Occurrence(
                name, best, names[best.pre.arg], names[hand.arg], names[best.effect.arg],
                before, after, fps, agent,
                type_of[agent], moved_of[(agent, run)] | {run.term.shape.obj}, tied)
            if not scope(occ, before ^ after, terms):
                # a put back: the relations it broke came back within the hand run (the
                # template matched the relation ending and starting again); an episode, no
                # action
                put_back.append(occ)
                log.info("%s: the hand run %d-%d of %s on %s changed no relation of what it "
                         "moved (a put back): an episode, no action", name, h0, h1, agent,
                         run.term.shape.obj)
                continue
            occurrences.append(occ)
    occurrences.sort(key=lambda o: (o.frames["t3"], o.hand, o.agent))
    found_episodes = episodes(table, hands, settings.eps, fps)
    seen_agents = sorted({hands.objects[h] for h, _ in hands.pairs})
    return DemoMining(name, table.source, fps, signals, runs, prims, occurrences,
                      [(a, r) for a, r, _ in per_agent], found_episodes, seen_agents, scale,
                      sorted(put_back, key=lambda o: (o.frames["t3"], o.hand, o.agent)))


# --------------------------------------------------------------------------- across demonstrations


@dataclass
class MinedAction:
    action: Action
    key: tuple[str, str, str]  # (hand term, precondition τ1, effect τ3)
    occurrences: list[Occurrence]
    exact: bool = True
    paper: str | None = None
    #: conditional effects whose condition was one of several terms that would do as well:
    #: (term, chosen condition, the others)
    ties: tuple[tuple[str, str, tuple[str, ...]], ...] = ()

    @property
    def name(self) -> str:
        return self.action.name

    @property
    def demos(self) -> list[str]:
        return sorted({o.demo for o in self.occurrences})

    @property
    def overlaps(self) -> tuple[tuple[Number, Number] | None, tuple[Number, Number] | None]:
        return (self.action.overlap_pre, self.action.overlap_effect)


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

    def action_of(self, occurrence: Occurrence) -> str | None:
        """The name of the kept action an observed occurrence is an instance of."""
        for a in self.actions:
            if any(o is occurrence for o in a.occurrences):
                return a.name
        return None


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


def vocabulary(demos: Sequence[DemoMining]) -> frozenset[str]:
    """The scene terms that hold at some frame of some demonstration."""
    out: set[str] = set()
    for demo in demos:
        held = demo.signals.signals.any(axis=0)
        out |= {t.name for j, t in enumerate(demo.signals.terms)
                if t.kind in STATE_KINDS and held[j]}
    return frozenset(out)


def learn_effects(occs: Sequence[Occurrence], terms: Mapping[str, MinedTerm],
                  seen: Iterable[str], sizes: Mapping[str, float]) -> Effects:
    """The effects of the action these occurrences are instances of (:mod:`effects`)."""

    def rank(name: str) -> tuple:
        shape = terms[name].shape
        return (shape.obj is None, not _canonical(shape, sizes), name)

    mentions = {n: terms[n].shape.objects for n in seen if n in terms}
    observed = []
    for o in occs:
        others = (o.before ^ o.after) - scope(o, o.before | o.after, terms)
        observed.append(Observed(o.before - others, o.after - others, o.moved))
    return sound_effects(observed, seen, mentions, rank)


def scope(occ: Occurrence, names: Iterable[str], terms: Mapping[str, MinedTerm]
          ) -> frozenset[str]:
    """The terms among ``names`` that the occurrence's move can change: those about an object
    it moved, and the ``empty`` terms of an object next to one (before or after). A change of
    any other term — two objects that both stood still — is another agent's doing (or noise)
    and is no evidence about this action: it is left out of both states."""
    moved = occ.moved
    near_moved = {x for n in occ.before | occ.after if n in terms
                  for x in terms[n].shape.objects if terms[n].shape.objects & moved}
    out = set()
    for n in names:
        shape = terms[n].shape if n in terms else None
        if shape is None or shape.objects & moved or (shape.obj is None
                                                      and shape.subject in near_moved):
            out.add(n)
    return frozenset(out)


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
    seen = vocabulary(demos)
    by_key: dict[tuple[str, str, str], list[Occurrence]] = {}
    for demo in demos:
        for o in demo.occurrences:
            by_key.setdefault(o.key, []).append(o)
    instances = sorted({a for demo in demos for a in demo.agents}
                       | {o.agent for occs in by_key.values() for o in occs})
    numbering: dict[str, int] = {}
    mined: list[MinedAction] = []
    for key in sorted(by_key, key=lambda k: (terms[k[0]].shape.obj or "", k[1], k[2], k[0])):
        hand, pre, effect = key
        obj = terms[hand].shape.obj
        numbering[obj] = numbering.get(obj, 0) + 1
        base = f"move_{obj}_{numbering[obj]}"
        occs = by_key[key]
        effects = learn_effects(occs, terms, seen, sizes)
        formula = str(parametric_formula(terms[pre].formula, terms[hand].formula,
                                         terms[effect].formula))
        for agent in sorted({o.agent for o in occs}):
            own = [o for o in occs if o.agent == agent]
            name = base if len(instances) == 1 else f"{base}_by_{agent}"
            seconds = [o.seconds() for o in own]
            action = Action(
                name=name, pre=frozenset({pre}), add=effects.add,
                delete=effects.delete - effects.add, agent=agent, hand_term=hand,
                support=len({o.demo for o in own}), formula=formula,
                conditional=effects.conditional,
                overlap_pre=_bounds(s[1] for s in seconds),
                overlap_effect=_bounds(s[2] for s in seconds),
                hand_duration=_bounds(s[0] for s in seconds), agent_type=own[0].agent_type)
            mined.append(MinedAction(action, key, own, effects.exact,
                                     paper.paper_action(pre, hand, effect), effects.ties))
    kept = [a for a in mined if (a.action.support or 0) >= settings.min_support]
    dropped = [a for a in mined if a not in kept]
    kept, inconsistent = check_consistency(kept, terms, single)
    return MiningResult(build_theory(kept, terms), kept, list(demos), settings, terms, dropped,
                        inconsistent)


#: Parameters two actions with the same precondition, hand term and agent share in Definition 4:
#: from one situation (the precondition's run, the hand's run) both must be able to follow.
SHARED = frozenset({"t1", "t2", "t3", "t4", "alpha1", "beta1"})


def check_consistency(actions: list[MinedAction], terms: Mapping[str, MinedTerm],
                      single: Iterable[str]) -> tuple[list[MinedAction],
                                                      list[tuple[str, str, str]]]:
    """Definition 4 over the action formulas instantiated with their learned bounds (hand-term
    length, both overlap windows); two actions of one agent with the same precondition and hand
    term share the parameters of that situation (:data:`SHARED`). Of an inconsistent pair the
    action with less support (then the later name) is dropped and the pair reported as
    (a, b, dropped)."""
    from gstl.mining.consistency import Bounds, inconsistent_pairs

    formulas, bounds = {}, {}
    for a in actions:
        hand, pre, effect = a.key
        formulas[a.name] = parametric_formula(terms[pre].formula, terms[hand].formula,
                                              terms[effect].formula)
        bounds[a.name] = Bounds(a.action.hand_duration, a.overlaps)
    shared = {}
    for x, y in itertools.combinations(actions, 2):
        if x.key[:2] == y.key[:2] and x.action.agent == y.action.agent:
            shared[(x.name, y.name)] = shared[(y.name, x.name)] = SHARED
    report = []
    gone: set[str] = set()
    by_name = {a.name: a for a in actions}
    for x, y in inconsistent_pairs(formulas, bounds, single, shared):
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
        for c in act.conditional:
            used |= {c.term} | c.condition
    return DomainTheory({n: terms[n].text for n in sorted(used)},
                        {a.name: a.action for a in sorted(actions, key=lambda a: a.name)})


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
    result = generalise(demos, settings, sizes, single_instance_types(tables))
    result = with_demonstrated_orders(result)
    return with_metric_model(result, tables, ontology)


def with_demonstrated_orders(result: MiningResult) -> MiningResult:
    """``demonstrated(D, K, A)`` facts: demonstration D performed A as its K-th action. The
    planner's tie rule reads them (among plans of equal makespan, prefer one a person did)."""
    from dataclasses import replace

    facts = []
    for demo in result.demos:
        k = 0
        for step in replay(result, demo):
            if step.occurrence is not None and step.action is not None:
                k += 1
                facts.append(f'demonstrated("{demo.name}", {k}, {step.action}).')
    if facts:
        result.theory = replace(result.theory, extra=tuple(result.theory.extra) + tuple(facts))
    return result


def with_metric_model(result: MiningResult, tables: Sequence[FrameTable],
                      ontology: Ontology) -> MiningResult:
    """The theory with its ontology (``part_of/2``, which the spatial check reads) and, when
    every action has a learned placement, its metric model (:mod:`gstl.mining.placement`);
    otherwise a warning names the actions without one."""
    from dataclasses import replace

    from gstl.mining.placement import learn_placements, metric_facts, ontology_facts

    if not result.actions:
        return result
    facts = ontology_facts(ontology, result.settings.eps, result.settings.tol)
    placements = learn_placements(result, tables)
    missing = sorted(a.name for a in result.actions if a.name not in placements)
    if missing:
        log.warning("no metric model: no placement learned for %s (each needs a demonstration "
                    "where its object and reference have one instance)", ", ".join(missing))
    else:
        facts += metric_facts(placements)
    result.theory = replace(result.theory, extra=tuple(result.theory.extra) + tuple(facts))
    return result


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
            data = loads_json(read_user_text(path, "fps file"), path)
        except GstlError:
            if path == own:
                raise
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
    #: the terms the step is judged on: those the move can change (:func:`scope`) and every
    #: term at the last frame (None); other hands may be changing the rest meanwhile
    judged: frozenset[str] | None = None

    @property
    def ok(self) -> bool:
        if self.action is None:
            return False
        if self.judged is None:
            return self.predicted == self.observed
        return self.predicted & self.judged == self.observed & self.judged


def apply(action: Action, state: frozenset[str]) -> frozenset[str]:
    """The state after ``action`` starts in ``state`` (conditional effects included)."""
    adds, deletes = action.effects_in(state)
    return (state - deletes) | adds


def choose(actions: Iterable[Action], state: frozenset[str], agent: str | None = None
           ) -> Action | None:
    """The applicable action of ``agent`` (any agent when None) with the largest precondition,
    then the first name."""
    applicable = [a for a in actions if a.pre <= state and (agent is None or a.agent == agent)]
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
        action = choose(by_key.get(occ.key, []), state, occ.agent)
        if action is not None:
            state = apply(action, state)
        judged = scope(occ, state | occ.after, result.terms)
        steps.append(ReplayStep(occ, None if action is None else action.name, state, occ.after,
                                judged))
    steps.append(ReplayStep(None, "end", state, demo.state(demo.signals.last_frame)))
    return steps
