"""Watching a plan being carried out: follow each action, catch deviations, replan.

A plan is a promise about the world; a recording (or a live stream) of frames says what the world
did. Everything temporal is the online monitor's (:mod:`gstl.monitor_online`, one semantics with
the offline monitor): the theory's spatial terms are monitored frame by frame
(:class:`SceneTerms`, incremental: a term is evaluated again only when a neighbour bit it read
changed), through a noise filter (a term changes only after the new value has held ``min_run``
frames in a row, the miner's flicker rule, dated to the run's first frame), and each theory
action is followed by its formulas over the filtered terms (:class:`ActionFormulas`): it
*starts* when its hand term begins with its precondition holding (up to the miner's ``max_gap``
frames before), and is *done* when every term it adds holds. The plan is followed by what
happens, not by the clock; the schedule bounds how late: a started action must be done within
its scheduled length plus ``slack``, and the remaining plan, laid out as scheduled from now,
must end by the deadline.

Deviations (each names the terms involved):

* ``effect_late``: an action's effect not reached within its window;
* ``term_broken``: a term the remaining plan needs (a goal, or a precondition of a step still
  waiting) stops holding while no running action may delete it;
* ``unplanned_action``: the effects of a theory action, started by its hand term with its
  precondition holding, that is not one of the next planned steps;
* ``deadline_unreachable``: the remaining plan's makespan from now exceeds the time left.

Warnings (``warning``, kind ``low_margin``): a term the remaining plan needs still holds, but its
robustness margin (:mod:`gstl.robustness`: how far a box would have to move to break it) stays
below ``warn_margin`` for ``min_run`` frames, e.g. the fork drifting away from the plate. The
default is :data:`WARN_FRACTION` of the theory's δ.

With ``replan``, a deviation makes the watcher plan again (:class:`gstl.Planner`) from the
observed scene, with the same goal and the time left, as soon as the scene is at rest (no hand
term holds and no object's centre moves faster than the miner's motion threshold, averaged over
its window: an object on its way has no place yet), and go on watching the new plan.
"""

from __future__ import annotations

import math
import time as _time
from collections import deque
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

import clingo
import numpy as np

from gstl.errors import GstlError, NoPlan
from gstl.frames import FrameTable
from gstl.logic import parse
from gstl.logic.ast import Always, And, Atom, Eventually, Formula, Not, interval
from gstl.mining.always import DEFAULT_MAX_GAP, DEFAULT_MIN_RUN
from gstl.mining.hands import DEFAULT_SPEED, DEFAULT_WINDOW
from gstl.monitor_online import OnlineMonitor
from gstl.ontology import Ontology
from gstl.robustness import FrameMargins
from gstl.theory import DomainTheory, Number, Problem

EVENTS = ("started", "done", "deviation", "warning", "replanned", "goal_reached",
          "deadline_missed")
DEVIATIONS = ("effect_late", "term_broken", "unplanned_action", "deadline_unreachable")


@dataclass(frozen=True)
class Event:
    """One thing the watcher decided, dated to the frame where it began."""

    event: str
    frame: int
    time: float
    action: str | None = None
    kind: str | None = None  # the deviation's kind (DEVIATIONS)
    terms: tuple[str, ...] = ()
    reason: str = ""
    plan: tuple[dict, ...] | None = None  # replanned: the new plan's steps, in watch time
    margin: float | None = None  # warning: the term's margin (metres) when it is decided

    def to_json(self) -> dict:
        out: dict = {"event": self.event, "frame": self.frame, "time": round(self.time, 4),
                     "action": self.action}
        if self.event == "deviation":
            out.update({"kind": self.kind, "terms": list(self.terms)})
        if self.event == "warning":
            out.update({"kind": self.kind, "terms": list(self.terms),
                        "margin": round(self.margin, 5)})
        if self.reason:
            out["reason"] = self.reason
        if self.plan is not None:
            out["plan"] = list(self.plan)
        return out

    def text(self) -> str:
        head = f"frame {self.frame} ({self.time:.2f} s): {self.event}"
        if self.action:
            head += f" {self.action}"
        if self.kind:
            head += f" [{self.kind}]"
        if self.terms:
            head += f" {', '.join(self.terms)}"
        if self.reason:
            head += f": {self.reason}"
        return head


# --------------------------------------------------------------------------- the scene's terms


class SceneTerms:
    """The theory's spatial terms frame by frame, by the online monitor (one frame at a time,
    incrementally: a term is evaluated again only when a neighbour bit it read changed).

    The ontology, ε and δ are the theory's own (``part_of``, ``neighbour_distance``,
    ``allen_tolerance`` facts, as ``gstl mine`` writes them); a theory without them is refused,
    since terms evaluated with other thresholds would not be the terms the plan speaks of.
    """

    def __init__(self, theory: DomainTheory) -> None:
        from gstl.planning.metric import metric_facts

        facts = metric_facts(theory.extra)
        parent = {_text(c): _text(p) for c, p in facts["part_of"]}
        roots = {p for p in parent.values() if p not in parent}
        if len(roots) != 1 or len(facts["neighbour_distance"]) != 1 \
                or len(facts["allen_tolerance"]) != 1:
            raise GstlError("watching needs the theory's ontology and thresholds: part_of/2 "
                            "facts forming one tree, one neighbour_distance/1 and one "
                            "allen_tolerance/1 fact (as gstl mine writes them)",
                            file=theory.source)
        self.ontology = Ontology(parent, next(iter(roots)))
        self.eps = float(_text(facts["neighbour_distance"][0][0]))
        self.tol = float(_text(facts["allen_tolerance"][0][0]))
        self.formulas: dict[str, Formula] = {}
        for name, text in sorted(theory.terms.items()):
            if text is None:
                continue
            try:
                self.formulas[name] = parse(text)
            except GstlError as error:
                raise GstlError(f"term {name}: {error}", file=theory.source) from None
        try:
            self.monitor = OnlineMonitor(self.ontology, self.formulas, self.eps, self.tol)
        except GstlError as error:
            raise GstlError(error.message, file=theory.source) from None
        self.names = tuple(self.formulas)

    def update(self, frame: FrameTable) -> frozenset[str]:
        """The terms that hold at the next frame (a one-frame table)."""
        try:
            self.monitor.advance(frame)
        except GstlError as error:
            raise GstlError(error.message, file=frame.source, frame=frame.first_frame) from None
        t = self.monitor.n_frames - 1
        value = self.monitor.value
        return frozenset(name for name in self.names if value(name, t))

    def holds(self, table: FrameTable) -> list[frozenset[str]]:
        """The terms that hold at each frame of ``table`` (fed one frame at a time)."""
        return [self.update(table.slice(t, t + 1)) for t in range(table.n_frames)]


class ActionFormulas:
    """The GSTL formulas the watcher follows each theory action by, over the debounced terms,
    monitored online (:class:`OnlineMonitor` over propositions).

    A mined action is ``□ pre ⊔^o □ hand ⊔^o □ effect``: the precondition overlaps the hand
    term, the hand term overlaps the effect. The watcher follows the two openings, with
    windows that the schedule bounds instead of fixed ones:

    * ``start A`` = ``□_[g,g] ¬h ∧ □_[g+1,g+1] h ∧ ◇_[0,g] p₁ ∧ … ∧ ◇_[0,g] pₖ`` at t: the
      hand term h begins at t + g + 1 (the action's start) and each precondition term held
      in the g + 1 frames before, g being the miner's ``max_gap`` (a gap of that many frames
      is noise to the miner; sensing can end a precondition, e.g. the cup's relation to the
      plate when the hand hides it, a frame before the hand term begins);
    * ``done A i`` = ``a₁ ∧ … ∧ aₘ`` at t: every term the action adds holds, one formula per
      add set the action can have (its conditional effects decide which, by the scene at its
      start; :meth:`done`).

    The watcher reads the verdicts; that a started action must be done within its scheduled
    length (plus slack) is the schedule's bound, checked on times.
    """

    MAX_VARIANTS = 256

    def __init__(self, theory: DomainTheory, terms: Sequence[str],
                 max_gap: int = DEFAULT_MAX_GAP) -> None:
        if max_gap < 0:
            raise GstlError(f"--max-gap must not be negative, found {max_gap}")
        self.gap = max_gap
        formulas: dict[str, Formula] = {}
        self.variants: dict[tuple[str, frozenset[str]], str | None] = {}
        for name, action in sorted(theory.actions.items()):
            if action.hand_term:
                hand = Atom(action.hand_term)
                body: Formula = And(Always(interval(max_gap, max_gap), Not(hand)),
                                    Always(interval(max_gap + 1, max_gap + 1), hand))
                for term in sorted(action.pre, reverse=True):
                    body = And(Eventually(interval(0, max_gap), Atom(term)), body)
                formulas[f"start {name}"] = body
            for i, adds in enumerate(self._add_sets(action)):
                key = f"done {name} {i}"
                self.variants[name, adds] = key if adds else None
                if adds:
                    body = Atom(min(adds))
                    for term in sorted(adds - {min(adds)}):
                        body = And(body, Atom(term))
                    formulas[key] = body
        missing = sorted({a.name for f in formulas.values() for a in f.walk()
                          if isinstance(a, Atom)} - set(terms))
        if missing:
            raise GstlError("watching needs the GSTL text of every term an action uses; none "
                            f"for {', '.join(missing)} (add gstl/2 facts)", file=theory.source)
        self.formulas = formulas
        self.terms = tuple(terms)
        self.monitor = OnlineMonitor(None, formulas, propositions=terms)

    def _add_sets(self, action) -> list[frozenset[str]]:  # noqa: ANN001
        conditions = sorted({e.condition for e in action.conditional if e.positive},
                            key=sorted)
        if 2 ** len(conditions) > self.MAX_VARIANTS:
            raise GstlError(f"action {action.name}: {len(conditions)} conditions of its "
                            "effects, too many add sets to follow online")
        out: list[frozenset[str]] = []
        for mask in range(2 ** len(conditions)):
            state = frozenset().union(*(c for k, c in enumerate(conditions) if mask >> k & 1))
            adds, _ = action.effects_in(state)
            if adds not in out:
                out.append(adds)
        return out

    def update(self, state: frozenset[str]) -> int:
        """Feed the debounced state at the next time; returns that time (from 0)."""
        self.monitor.advance({term: term in state for term in self.terms})
        return self.monitor.n_frames - 1

    def started(self, action: str, t: int) -> bool:
        """``start action`` holds at t − g − 1: the hand term begins at t, the precondition
        held within the g + 1 frames before."""
        s = t - self.gap - 1
        return bool(self.monitor.value(f"start {action}", s)) if s >= 0 else False

    def done(self, action: str, adds: frozenset[str], t: int) -> bool:
        """Every term of ``adds`` (the action's add set in its start scene) holds at t."""
        key = self.variants.get((action, adds))
        if key is None:
            if not adds:
                return True
            raise GstlError(f"action {action}: add set {sorted(adds)} is not one it can have")
        return bool(self.monitor.value(key, t))


def _stored_fps(frame: FrameTable) -> float:
    from pathlib import Path

    from gstl.mining.generalise import read_fps

    fps = read_fps(frame.source) if frame.source and Path(frame.source).is_file() else None
    if fps is None:
        raise GstlError("no fps stored beside the frames; pass fps", file=frame.source)
    return fps


def _text(sym: clingo.Symbol) -> str:
    return sym.string if sym.type == clingo.SymbolType.String else str(sym)


class Debounce:
    """A term changes only once its new value has held ``min_run`` frames in a row; the change
    is dated to the first of them (the miner's rule against flicker, applied online)."""

    def __init__(self, min_run: int = DEFAULT_MIN_RUN,
                 initial: frozenset[str] | None = None) -> None:
        if min_run < 1:
            raise GstlError(f"--min-run must be at least 1 frame, found {min_run}")
        self.min_run = min_run
        #: None: the first frame's values are taken as they are (no change at frame 0)
        self.state: frozenset[str] | None = initial
        self.pending: dict[str, tuple[int, int]] = {}  # term → (onset frame, frames seen)

    def update(self, frame: int, raw: frozenset[str]) -> list[tuple[int, str, bool]]:
        """``(onset frame, term, now holds)`` for each change confirmed at this frame."""
        if self.state is None:
            self.state = raw
            return []
        changes = []
        flipped = self.state ^ raw
        for term in list(self.pending):
            if term not in flipped:
                del self.pending[term]
        for term in sorted(flipped):
            onset, seen = self.pending.get(term, (frame, 0))
            seen += 1
            if seen >= self.min_run:
                self.pending.pop(term, None)
                changes.append((onset, term, term in raw))
            else:
                self.pending[term] = (onset, seen)
        if changes:
            state = set(self.state)
            for _, term, holds in changes:
                (state.add if holds else state.discard)(term)
            self.state = frozenset(state)
        return changes


# --------------------------------------------------------------------------- the plan


@dataclass(frozen=True)
class Step:
    """One action of the plan, its scheduled window in watch time."""

    action: str
    start: float
    end: float
    step: int

    def to_json(self) -> dict:
        return {"action": self.action, "start": round(self.start, 4), "end": round(self.end, 4),
                "step": self.step}


@dataclass
class _Progress:
    step: Step
    state: str = "waiting"  # waiting, started, done, failed
    started: float | None = None
    before: frozenset[str] = frozenset()  # the terms that held when it started
    late: bool = False


def plan_steps(plan: Mapping | Sequence[Mapping], theory: DomainTheory,
               source: str | None = None) -> tuple[list[Step], float, float | None]:
    """The steps of ``gstl plan --json`` output (or its ``plan`` list), each shifted so that the
    schedule's origin is time 0; with the makespan and the deadline it states."""
    if isinstance(plan, Mapping):
        if plan.get("status") not in (None, "feasible"):
            raise GstlError(f"the plan's status is {plan.get('status')!r}, not 'feasible': "
                            "there is nothing to watch", file=source)
        entries = plan.get("plan")
        origin = plan.get("origin", 1)
        makespan = plan.get("makespan")
        deadline = plan.get("deadline")
    else:
        entries, origin, makespan, deadline = plan, 1, None, None
    if not isinstance(entries, list) or not entries:
        raise GstlError("expected a non-empty 'plan' list of steps (gstl plan --json output)",
                        file=source)
    steps = []
    for i, entry in enumerate(entries):
        where = f"plan step {i + 1}"
        if not isinstance(entry, Mapping):
            raise GstlError(f"{where}: expected an object with action, start, end, step",
                            file=source)
        name = entry.get("action")
        if name not in theory.actions:
            raise GstlError(f"{where}: unknown action {name!r}", file=source)
        values = []
        for key in ("start", "end", "step"):
            value = entry.get(key)
            if isinstance(value, bool) or not isinstance(value, int | float) \
                    or not math.isfinite(value):
                raise GstlError(f"{where}: {key} must be a number, found {value!r}",
                                file=source)
            values.append(value)
        start, end, number = values
        if end < start:
            raise GstlError(f"{where}: end {end} before start {start}", file=source)
        steps.append(Step(name, float(start - origin), float(end - origin), int(number)))
    for key, value in (("origin", origin), ("makespan", makespan), ("deadline", deadline)):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int | float)):
            raise GstlError(f"{key} must be a number, found {value!r}", file=source)
    last = max(s.end for s in steps)
    span = float(makespan - origin) if makespan is not None else last
    return sorted(steps, key=lambda s: (s.step, s.start, s.action)), max(span, last), (
        None if deadline is None else float(deadline - origin))


# --------------------------------------------------------------------------- the watcher


@dataclass(frozen=True)
class Settings:
    fps: float | None  # None: read beside the first frame table's file (read_fps)
    min_run: int = DEFAULT_MIN_RUN
    slack: float = 0.0  # seconds a started action may overrun its scheduled window
    replan: bool = False
    durations: Mapping[str, tuple[Number, Number]] | None = None
    all_candidates: bool = False
    warn_margin: float = 0.0  # metres; 0: no warnings


#: The default warning margin, as a fraction of the theory's δ (``allen_tolerance``). Objects
#: that stand on one surface relate through endpoint equalities (their bottoms within δ), whose
#: margin is at most δ/2; a quarter of δ warns once half of that band is used up (δ = 1 cm:
#: 2.5 mm), and a distance margin (ε − d)/2 below it means the gap is within δ/2 of ε.
WARN_FRACTION = 0.25


class Watcher:
    """Follow ``plan`` (``gstl plan --json`` output, or a :class:`PlanResult`) frame by frame;
    ``update`` returns the events each frame decides. Time 0 is the first frame, the schedule's
    origin. Without ``fps`` it is read beside the first frame table's file (``read_fps``)."""

    def __init__(self, theory: DomainTheory, problem: Problem, plan: Mapping | Sequence[Mapping],
                 *, fps: float | None = None, min_run: int = DEFAULT_MIN_RUN, slack: float = 0.0,
                 replan: bool = False, durations: Mapping[str, tuple[Number, Number]] | None = None,
                 all_candidates: bool = False, source: str | None = None,
                 deadline: float | None = None, warn_margin: float | None = None,
                 max_gap: int = DEFAULT_MAX_GAP) -> None:
        if fps is not None and not (fps > 0 and math.isfinite(fps)):
            raise GstlError(f"--fps must be a positive number, found {fps}")
        if hasattr(plan, "to_json"):
            plan = plan.to_json()
        if not slack >= 0:
            raise GstlError(f"--slack must not be negative, found {slack}")
        self.theory, self.problem = theory, problem
        self.scene = SceneTerms(theory)
        if warn_margin is None:
            warn_margin = WARN_FRACTION * self.scene.tol
        if not (warn_margin >= 0 and math.isfinite(warn_margin)):
            raise GstlError(f"--warn-margin must be a number >= 0, found {warn_margin}")
        self.settings = Settings(fps, min_run, slack, replan, durations, all_candidates,
                                 float(warn_margin))
        self.margins = FrameMargins(self.scene.ontology, self.scene.eps, self.scene.tol,
                                    self.scene.formulas)
        #: needed terms whose margin is below warn_margin (none before the first frame)
        self.low = Debounce(min_run, initial=frozenset())
        self.follow = ActionFormulas(theory, self.scene.names, max_gap)
        #: the scenes of the last max_gap + 1 judged times (an action starts in the last one
        #: where its precondition held)
        self.history: deque[frozenset[str]] = deque(maxlen=max_gap + 1)
        self.falls: list[tuple[int, str]] = []  # (onset frame, term) not judged yet
        unknown = sorted((problem.goal | problem.init) - set(self.scene.formulas))
        if unknown:
            raise GstlError("watching needs the GSTL text of every term of the problem; none "
                            f"for {', '.join(unknown)} (add gstl/2 facts)", file=problem.source)
        steps, span, plan_deadline = plan_steps(plan, theory, source)
        if deadline is None:
            deadline = plan_deadline
        if deadline is None and problem.deadline is not None:
            deadline = float(problem.deadline) - 1.0  # the schedule's origin is time 1
        self.deadline = deadline
        self._adopt(steps, span, offset=0.0)
        self.hand_terms = {a.hand_term for a in theory.actions.values() if a.hand_term}
        self.debounce = Debounce(min_run)
        self.observed: frozenset[str] = frozenset()
        self.first_frame: int | None = None
        self.last_frame: int | None = None
        self.last_boxes: FrameTable | None = None
        self.unplanned: dict[str, tuple[float, int, frozenset[str]]] = {}
        self.goal_time: float | None = None
        self.missed = False
        self.replan_wanted = False
        self.replan_seconds: list[float] = []  # wall time of each replan
        self.replan_cpu: list[float] = []  # and its process time (robust to a busy machine)
        self.agent_types = {a.agent_type for a in theory.actions.values() if a.agent_type}
        self.centres: list[dict[str, np.ndarray]] = []  # the last window's object centres

    # ------------------------------------------------------------------ plan bookkeeping

    def _adopt(self, steps: Sequence[Step], span: float, offset: float) -> None:
        self.progress = [_Progress(replace(s, start=s.start + offset, end=s.end + offset))
                         for s in steps]
        self.tail = max(0.0, span - max(s.end for s in steps)) if steps else 0.0
        self.unreachable_told = False

    def _waiting(self) -> list[_Progress]:
        return [p for p in self.progress if p.state == "waiting"]

    def _next(self) -> list[_Progress]:
        waiting = self._waiting()
        if not waiting:
            return []
        first = min(p.step.step for p in waiting)
        return [p for p in waiting if p.step.step == first]

    def _needed(self) -> set[str]:
        needed = set(self.problem.goal)
        for p in self._waiting():
            needed |= self.theory.actions[p.step.action].pre
        return needed

    def _running_deletes(self) -> set[str]:
        out: set[str] = set()
        for p in self.progress:
            if p.state == "started":
                out |= self.theory.actions[p.step.action].may_delete
        for name in self.unplanned:
            out |= self.theory.actions[name].may_delete
        return out

    def finish_estimate(self, now: float) -> float:
        """When the remaining plan ends if it runs as scheduled from now on: a started action
        takes its scheduled length from its start; the waiting ones keep their places in the
        schedule, shifted by the delay so far (now against the first waiting start, or a
        started action's estimated end against its scheduled end, whichever is later)."""
        started = [p for p in self.progress if p.state == "started"]
        waiting = self._waiting()
        ends = [max(now, p.started + (p.step.end - p.step.start)) for p in started]
        if waiting:
            shift = max([now - min(p.step.start for p in waiting)]
                        + [end - p.step.end for p, end in zip(started, ends, strict=True)])
            ends += [p.step.end + shift for p in waiting]
        return max(ends) + self.tail if ends else now

    # ------------------------------------------------------------------ frames

    def time_of(self, frame: int) -> float:
        return (frame - (self.first_frame or 0)) / self.settings.fps

    def update(self, frame: FrameTable) -> list[Event]:
        """The events decided by the frames of ``frame`` (usually one)."""
        events: list[Event] = []
        for t in range(frame.n_frames):
            one = frame if frame.n_frames == 1 else frame.slice(t, t + 1)
            number = one.first_frame
            if self.last_frame is not None and number != self.last_frame + 1:
                raise GstlError(f"expected frame {self.last_frame + 1}, found {number}",
                                file=frame.source, frame=number)
            if self.first_frame is None:
                self.first_frame = number
                if self.settings.fps is None:
                    self.settings = replace(self.settings, fps=_stored_fps(frame))
            raw = self.scene.update(one)
            self.last_frame = number
            self.last_boxes = one
            self._remember_centres(one)
            events += self._frame(number, raw)
            events += self._warnings(number, one, raw)
        return events

    def _warnings(self, number: int, frame: FrameTable, raw: frozenset[str]) -> list[Event]:
        """A term the remaining plan needs still holds but its margin fell below
        ``warn_margin`` (for ``min_run`` frames, the terms' own noise rule): warned once, at
        the first of those frames, until it is back above. Terms a running action may delete
        are expected to go and are not watched."""
        floor = self.settings.warn_margin
        if floor <= 0 or self.goal_time is not None:
            return []
        watched = sorted((self._needed() & self.observed & raw) - self._running_deletes())
        margins = self.margins.margins(frame, watched, floor)
        low = frozenset(name for name, rho in margins.items() if rho < floor)
        events = []
        for onset, term, now_low in self.low.update(number, low):
            if now_low and term in self._needed() and term in self.observed:
                rho = margins.get(term, float("nan"))
                users = sorted(p.step.action for p in self._waiting()
                               if term in self.theory.actions[p.step.action].pre)
                what = "a goal" if term in self.problem.goal else ""
                if users:
                    what += (" and " if what else "") + f"needed by {', '.join(users)}"
                events.append(Event("warning", onset, self.time_of(onset), None, "low_margin",
                                    (term,), f"{term} still holds ({what}) but a move of "
                                    f"{1000 * rho:.1f} mm could break it (margin below "
                                    f"{1000 * floor:.1f} mm)", margin=rho))
        return events

    def _frame(self, number: int, raw: frozenset[str]) -> list[Event]:
        events: list[Event] = []
        if self.goal_time is not None:
            return events
        changes = self.debounce.update(number, raw)
        self.observed = self.debounce.state or frozenset()
        # every term is decided up to min_run - 1 frames back: time is judged there, and the
        # action formulas are fed the scene of that time
        judged = number - self.settings.min_run + 1
        if judged >= self.first_frame:
            t = self.follow.update(self.observed)
            events += self._started(judged, t)  # first: a started action may delete terms
            self.falls += sorted((onset, term) for onset, term, holds in changes
                                 if not holds and term not in self.hand_terms)
            # a fall is judged once a hand term beginning up to max_gap frames after it (an
            # action that deletes it) would be known
            due = judged - self.follow.gap
            while self.falls and self.falls[0][0] <= due:
                onset, term = self.falls.pop(0)
                events += self._broken(onset, self.time_of(onset), term)
            events += self._effects(judged, t)
            self.history.append(self.observed)
        number = max(self.first_frame, judged)
        now = self.time_of(number)
        events += self._windows(number, now)
        if self.problem.goal <= self.observed:
            self.goal_time = now
            events.append(Event("goal_reached", number, now,
                                reason="every goal term holds: "
                                       + ", ".join(sorted(self.problem.goal))))
            return events
        if self.deadline is not None and now > self.deadline and not self.missed:
            self.missed = True
            events.append(Event("deadline_missed", number, now,
                                reason=f"the goal does not hold by the deadline "
                                       f"{self.deadline:g} s"))
        if any(e.event == "deviation" for e in events) and self.settings.replan:
            self.replan_wanted = True
        if self.replan_wanted and self.at_rest() and not self.missed:
            events += self._replan(number, now)
        return events

    def _started(self, onset: int, t: int) -> list[Event]:
        """Actions whose ``start`` formula held at t − 1 (their hand term begins at t): per hand
        term, the first next planned step among them starts; if none, each is unplanned."""
        when = self.time_of(onset)
        by_hand: dict[str, list[str]] = {}
        for name, action in sorted(self.theory.actions.items()):
            if action.hand_term and self.follow.started(name, t):
                by_hand.setdefault(action.hand_term, []).append(name)
        events = []
        for names in by_hand.values():
            step = next((p for p in self._next() if p.step.action in names), None)
            if step is not None:
                step.state, step.started = "started", when
                step.before = self._start_scene(step.step.action)
                events.append(Event("started", onset, when, step.step.action))
                continue
            for name in names:
                self.unplanned[name] = (when, onset, self._start_scene(name))
        return events

    def _start_scene(self, action: str) -> frozenset[str]:
        """The scene an action started in: the last of the recent ones with its precondition
        (its conditional effects are decided there)."""
        pre = self.theory.actions[action].pre
        return next((s for s in reversed(self.history) if pre <= s),
                    self.history[-1] if self.history else frozenset())

    def _broken(self, onset: int, when: float, term: str) -> list[Event]:
        if term not in self._needed() or term in self._running_deletes():
            return []
        users = sorted(p.step.action for p in self._waiting()
                       if term in self.theory.actions[p.step.action].pre)
        what = (f"needed by {', '.join(users)}" if users else "a goal") + \
            ", and no running action deletes it"
        if term in self.problem.goal and users:
            what = f"a goal, and needed by {', '.join(users)}; no running action deletes it"
        return [Event("deviation", onset, when, None, "term_broken", (term,),
                      f"{term} stopped holding: {what}")]

    def _effects(self, number: int, t: int) -> list[Event]:
        """Started actions whose ``done`` formula holds now; unplanned actions that finished."""
        events = []
        done = self.follow.done
        for p in self.progress:
            if p.state != "started":
                continue
            adds, _ = self.theory.actions[p.step.action].effects_in(p.before)
            if done(p.step.action, adds, t):
                p.state = "done"
                events.append(Event("done", number, self.time_of(number), p.step.action,
                                    terms=tuple(sorted(adds))))
        for name in sorted(self.unplanned):
            started, onset, before = self.unplanned[name]
            action = self.theory.actions[name]
            adds, dels = action.effects_in(before)
            if not done(name, adds, t):
                if action.hand_term not in self.observed:
                    del self.unplanned[name]  # the hand let go without the effect
                continue
            del self.unplanned[name]
            later = [p for p in self._waiting() if p.step.action == name]
            if later:
                later[0].state = "done"
            unnecessary = sorted(
                p.step.action for p in self._waiting()
                if done(p.step.action, self.theory.actions[p.step.action].effects_in(
                    self.observed)[0], t))
            reason = (f"{name} was not the next planned step "
                      f"({', '.join(sorted(p.step.action for p in self._next())) or 'none'})")
            if later:
                reason += "; it was planned later, now done early"
            if unnecessary:
                reason += f"; the effects of planned {', '.join(unnecessary)} already hold"
            events.append(Event("deviation", number, self.time_of(number), name,
                                "unplanned_action", tuple(sorted(adds | dels)), reason))
        return events

    def _windows(self, number: int, now: float) -> list[Event]:
        events = []
        for p in self.progress:
            if p.state == "started" and not p.late:
                limit = p.started + (p.step.end - p.step.start) + self.settings.slack
                if now > limit:
                    p.late = True
                    adds, _ = self.theory.actions[p.step.action].effects_in(p.before)
                    missing = tuple(sorted(adds - self.observed))
                    events.append(Event("deviation", number, now, p.step.action, "effect_late",
                                        missing, f"not done {limit:g} s after its start "
                                        f"(scheduled length + slack); missing "
                                        f"{', '.join(missing)}"))
        if self.deadline is not None and not self.unreachable_told and (
                self._waiting() or any(p.state == "started" for p in self.progress)):
            finish = self.finish_estimate(now)
            if finish > self.deadline + 1e-9:
                self.unreachable_told = True
                left = [p.step.action for p in self.progress if p.state in ("waiting", "started")]
                events.append(Event("deviation", number, now, None, "deadline_unreachable",
                                    tuple(sorted(self.problem.goal - self.observed)),
                                    f"the remaining plan ({', '.join(left)}) ends at "
                                    f"{finish:.2f} s as scheduled from now, after the deadline "
                                    f"{self.deadline:g} s"))
        return events

    # ------------------------------------------------------------------ replanning

    def _remember_centres(self, table: FrameTable) -> None:
        box = table.boxes[0]
        centres = {obj: np.array([(box[k, 0] + box[k, 1]) / 2, (box[k, 2] + box[k, 3]) / 2,
                                  (box[k, 4] + box[k, 5]) / 2])
                   for k, obj in enumerate(table.objects)
                   if table.types[k] not in self.agent_types and not np.isnan(box[k, 0])}
        self.centres.append(centres)
        keep = max(2, round(DEFAULT_WINDOW * self.settings.fps) + 1)
        del self.centres[:-keep]

    def at_rest(self) -> bool:
        """No hand term holds, and no object moved faster than the miner's motion threshold
        (``DEFAULT_SPEED``) over its averaging window (``DEFAULT_WINDOW``)."""
        if self.observed & self.hand_terms or len(self.centres) < 2:
            return False
        first, last = self.centres[0], self.centres[-1]
        span = (len(self.centres) - 1) / self.settings.fps
        return all(float(np.linalg.norm(last[o] - first[o])) / span <= DEFAULT_SPEED
                   for o in last.keys() & first.keys())

    def observed_problem(self, now: float) -> Problem:
        """The task from here: the observed terms as init, the same goal, the time left."""
        init = frozenset(self.observed - self.hand_terms)
        deadline = None
        if self.deadline is not None:
            deadline = max(0, math.floor(self.deadline - now + 1e-9) + 1)
        return replace(self.problem, init=init, deadline=deadline)

    def observed_theory(self) -> DomainTheory:
        """The theory with the scene's boxes replaced by the last frame's (the metric check
        replays from where things are now)."""
        if self.last_boxes is None or not any(f.startswith("box(") for f in self.theory.extra):
            return self.theory
        kept = []
        types: set[str] = set()
        for fact in self.theory.extra:
            try:
                sym = clingo.parse_term(fact.rstrip().rstrip("."))
            except RuntimeError:
                kept.append(fact)
                continue
            if sym.type == clingo.SymbolType.Function and sym.name == "box" \
                    and len(sym.arguments) == 8:
                types.add(_text(sym.arguments[1]))
            else:
                kept.append(fact)
        table = self.last_boxes
        for k, obj in enumerate(table.objects):
            box = table.boxes[0, k]
            if table.types[k] in types and not np.isnan(box[0]):
                cells = ", ".join(f'"{v:.4f}"' for v in box)
                kept.append(f"box({obj}, {table.types[k]}, {cells}).")
        return replace(self.theory, extra=tuple(kept))

    def _replan(self, number: int, now: float) -> list[Event]:
        from gstl.planning.loop import Planner

        self.replan_wanted = False
        problem = self.observed_problem(now)
        clock, cpu = _time.perf_counter(), _time.process_time()
        try:
            result = Planner(self.observed_theory(), problem, durations=self.settings.durations,
                             all_candidates=self.settings.all_candidates).plan()
        except NoPlan as failure:
            result, reason = None, str(failure)
        self.replan_seconds.append(_time.perf_counter() - clock)
        self.replan_cpu.append(_time.process_time() - cpu)
        if result is None or result.schedule is None:
            reason = reason if result is None else result.summary()
            self.progress = []
            return [Event("replanned", number, now, reason=f"no new plan: {reason}", plan=())]
        data = result.to_json()
        steps, span, _ = plan_steps(data, self.theory)
        self._adopt(steps, span, offset=now)
        self.unplanned.clear()
        return [Event("replanned", number, now,
                      reason=f"from the observed scene with {problem.deadline} s left: "
                             + result.summary(),
                      plan=tuple(p.step.to_json() for p in self.progress))]

    # ------------------------------------------------------------------ the outcome

    @property
    def succeeded(self) -> bool:
        """The goal was reached, by the deadline when there is one."""
        return self.goal_time is not None and (
            self.deadline is None or self.goal_time <= self.deadline + 1e-9)

    def states(self) -> list[tuple[str, str]]:
        return [(p.step.action, p.state) for p in self.progress]


def watch(watcher: Watcher, frames: Iterable[FrameTable],
          emit: Callable[[Event], None] | None = None) -> list[Event]:
    """Feed every frame to ``watcher``; each event goes to ``emit`` as soon as it is decided."""
    events = []
    for frame in frames:
        for event in watcher.update(frame):
            events.append(event)
            if emit is not None:
                emit(event)
    return events


__all__ = ["DEVIATIONS", "EVENTS", "Debounce", "Event", "SceneTerms", "Step", "Watcher",
           "plan_steps", "watch"]
