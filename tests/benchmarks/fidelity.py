"""Scoring of mined episodes and actions against a corpus's ground truth.

**Episodes.** A found episode matches a truth manipulation when the agent and the object agree
and their frame spans overlap by at least half of the shorter span. Matching is one-to-one:
candidate pairs are taken by decreasing overlap (ties: earlier truth, then earlier episode), so a
manipulation split into two episodes counts one of them as a false positive. Recall = matched
truth / all truth, precision = matched episodes / all episodes.

**Actions.** A relation-changing manipulation (kind ``moved``) "became the right action" when
some action instance of its take overlaps it by the same rule (agent compared when the report
names instance agents), the action's object is the manipulated object (instance or type) or one
carried with it (the plate under the cup the hand holds: issue 12 calls that "one move of the
plate (and the cup)"; ``carried_ok=False`` asks for the touched object only), and,
reading each pre/add/del term through its GSTL text as a triple ``(subject, direction,
reference)`` over types, restricted to triples about the moved objects (as the truth is):
the action's effects applied to the state before give the state after (add − before =
after − before and del ∩ before = before − after, with no add missing from after and no
delete in after: deleting a relation that did not hold, or adding one that did, changes
nothing), every precondition triple held before, and the action has a precondition. Terms
about other objects (side effects on neighbours) are neither rewarded nor penalised; a term
that is not a pair or empty term about the moved objects cannot be checked and is ignored in
that comparison.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from gstl.errors import GstlError
from gstl.logic import parse
from gstl.logic.ast import And, Atom, Child, Empty, Formula, Neighbor, Quant
from gstl.video.corpus import CENTRE_STD

Triple = tuple[str, str, str]
GOALS = {"episode_recall": 0.9, "episode_precision": 0.8, "right_actions": 0.9}
#: A manipulation whose moved objects stand closer than this to the neighbour distance ε from
#: another object (``eps_margin`` in the truth) has no measurable truth: the std of a gap
#: between two boxes along y, the noisiest axis, is √2 × 0.9 cm (the measured centre std).
DECIDABLE = 2 ** 0.5 * 0.009
#: The same per axis x, y, z for an endpoint comparison that decides a direction
#: (``tol_margin``: the smallest shift of a box along the axis that changes the relations):
#: √2 × the measured centre std of that axis.
DECIDABLE_AXIS = tuple(2 ** 0.5 * s / 100 for s in CENTRE_STD)


def undecidable_reason(manipulation: Mapping, noise: float = 1.0) -> str | None:
    """Why noise of the measured size (``noise`` times the measured figures: a held-out set's
    scale) cannot decide the manipulation's relations, or None."""
    eps_margin = manipulation.get("eps_margin", 1.0)
    if eps_margin < DECIDABLE * noise:
        return f"a gap within {100 * eps_margin:.1f} cm of eps"
    tol_margin = manipulation.get("tol_margin", (1.0, 1.0, 1.0))
    for axis, margin, limit in zip("xyz", tol_margin, DECIDABLE_AXIS, strict=True):
        if margin < limit * noise:
            return f"a {100 * margin:.1f} cm shift along {axis} flips a direction (tol)"
    return None


def decidable(manipulation: Mapping, noise: float = 1.0) -> bool:
    """Whether noise of the measured size can decide the manipulation's relations."""
    return undecidable_reason(manipulation, noise) is None


@dataclass(frozen=True)
class Span:
    agent: str | None   # None: the report does not say which hand
    object: str
    first: int
    last: int

    @property
    def length(self) -> int:
        return self.last - self.first + 1


def overlaps_enough(a: Span, b: Span) -> int:
    """The overlap of two spans in frames when it is at least half the shorter span, else 0."""
    shared = min(a.last, b.last) - max(a.first, b.first) + 1
    return shared if shared > 0 and 2 * shared >= min(a.length, b.length) else 0


def _same(a: str | None, b: str | None) -> bool:
    return a is None or b is None or a == b


def match(found: Sequence[Span], truth: Sequence[Span]) -> list[tuple[int, int]]:
    """One-to-one (found index, truth index) pairs by decreasing overlap."""
    pairs = []
    for i, f in enumerate(found):
        for j, t in enumerate(truth):
            if _same(f.agent, t.agent) and f.object == t.object:
                shared = overlaps_enough(f, t)
                if shared:
                    pairs.append((-shared, j, i))
    used_f, used_t, out = set(), set(), []
    for _, j, i in sorted(pairs):
        if i not in used_f and j not in used_t:
            used_f.add(i)
            used_t.add(j)
            out.append((i, j))
    return out


@dataclass(frozen=True)
class Score:
    matched: int
    found: int
    truth: int

    @property
    def recall(self) -> float | None:
        """None with no truth: 0/0 is no evidence of a perfect score."""
        return self.matched / self.truth if self.truth else None

    @property
    def precision(self) -> float | None:
        """None when nothing was found (0/0)."""
        return self.matched / self.found if self.found else None

    def __add__(self, other: Score) -> Score:
        return Score(self.matched + other.matched, self.found + other.found,
                     self.truth + other.truth)


def episode_score(found: Sequence[Span], truth: Sequence[Span]) -> Score:
    return Score(len(match(found, truth)), len(found), len(truth))


def truth_spans(truth: Mapping) -> list[Span]:
    return [Span(m["agent"], m["object"], m["first"], m["last"]) for m in truth["manipulations"]]


# --------------------------------------------------------------------------- terms as triples


def term_triple(text: str) -> Triple | None:
    """``(subject, direction, reference)`` of a mined pair or empty term, read from its GSTL
    text (``C_E^2 (cup & N_E^top plate)`` → ``("cup", "top", "plate")``); None for any other."""
    term: Formula = parse(text)
    while isinstance(term, Child) and term.scope == Quant.EXISTS:
        term = term.arg
    if not (isinstance(term, And) and isinstance(term.left, Atom)
            and isinstance(term.right, Neighbor) and term.right.scope == Quant.EXISTS):
        return None
    direction = term.right.direction.name
    if direction is None or direction == "any":
        return None
    ref = term.right.arg
    if isinstance(ref, Empty):
        return (term.left.name, direction, "empty")
    if isinstance(ref, Atom):
        return (term.left.name, direction, ref.name)
    return None


def typed(triples: Iterable[Sequence[str]], types: Mapping[str, str]) -> frozenset[Triple]:
    """Instance triples of the truth as type triples (the miner's atoms are types)."""
    return frozenset((types[s], d, "empty" if r == "empty" else types[r]) for s, d, r in triples)


def _about(triples: Iterable[Triple], movers: frozenset[str]) -> frozenset[Triple]:
    return frozenset(t for t in triples if t[0] in movers or t[2] in movers)


def right_action(action: Mapping, manipulation: Mapping, texts: Mapping[str, str],
                 types: Mapping[str, str], carried_ok: bool = True) -> tuple[bool, str]:
    """Whether a mined action says what the manipulation did; the reason when not."""
    movers = frozenset(types[o] for o in [manipulation["object"], *manipulation["carried"]])
    before = typed(manipulation["changes"]["before"], types)
    after = typed(manipulation["changes"]["after"], types)
    obj = action.get("object")
    allowed = [manipulation["object"], *(manipulation["carried"] if carried_ok else [])]
    if obj not in {*allowed, *(types[o] for o in allowed)}:
        return False, f"object {obj}, expected {' or '.join(allowed)}"

    def triples(names: Iterable[str]) -> frozenset[Triple] | None:
        out = set()
        for name in names:
            if name not in texts:
                return None
            triple = term_triple(texts[name])
            if triple is not None:
                out.add(triple)
        return _about(out, movers)

    pre, add, delete = (triples(action.get(k, [])) for k in ("pre", "add", "del"))
    if pre is None or add is None or delete is None:
        return False, "a term without GSTL text"
    if not action.get("pre"):
        return False, "no precondition"
    # the action's effects applied to the state before must give the state after: a delete of
    # a term that did not hold (the miner ends every relation of a moved object it has seen)
    # changes nothing here, and neither does an add of one that held; no effect may contradict
    # the state after
    if add - before != after - before or add - after:
        return False, f"add {sorted(add)}, expected {sorted(after - before)}"
    if delete & before != before - after or delete & after:
        return False, f"del {sorted(delete)}, expected {sorted(before - after)}"
    if not pre <= before:
        return False, f"precondition {sorted(pre - before)} did not hold before"
    return True, "right"


# --------------------------------------------------------------------------- reading a report


def _hand_object(action: Mapping, texts: Mapping[str, str]) -> str | None:
    """The object of today's actions: the reference of their hand term."""
    text = texts.get(action.get("hand_term") or "")
    if not text:
        return None
    term = parse(text)
    while isinstance(term, Child):
        term = term.arg
    if isinstance(term, And) and isinstance(term.right, Neighbor) \
            and isinstance(term.right.arg, Atom):
        return term.right.arg.name
    return None


def report_episodes(report: Mapping, take: str) -> list[dict] | None:
    """The episodes the report gives for a take, or None when it has no episodes at all."""
    demos = [d for d in report.get("demos", []) if d.get("name") == take]
    if not demos or "episodes" not in demos[0]:
        return None
    return list(demos[0]["episodes"])


def report_instances(report: Mapping, take: str) -> list[tuple[dict, Span]]:
    """(action, span) per action instance of a take: the ``instances`` of the report contract,
    else (today's report) the ``observed`` occurrences, spanning the hand term, agent unknown."""
    texts = report.get("terms", {})
    out = []
    for action in report.get("actions", []):
        action = dict(action)
        if "object" not in action:
            action["object"] = _hand_object(action, texts)
        if "instances" in action:
            for inst in action["instances"]:
                if inst.get("demo") == take:
                    out.append((action, Span(inst.get("agent"), str(action["object"]),
                                             inst["first"], inst["last"])))
        else:
            for occ in action.get("observed", []):
                if occ.get("demo") == take:
                    out.append((action, Span(None, str(action["object"]), occ["t3"],
                                             occ["t4"])))
    return out


def action_score(report: Mapping | None, truth: Mapping, carried_ok: bool = True
                 ) -> tuple[int, int, list[str]]:
    """(right, relation-changing manipulations, one line per manipulation) for one take."""
    types = dict(truth["objects"])
    texts = report.get("terms", {}) if report else {}
    instances = report_instances(report, truth["take"]) if report else []
    moved = [m for m in truth["manipulations"] if m["kind"] == "moved"]
    right, lines = 0, []
    for m in moved:
        span = Span(m["agent"], m["object"], m["first"], m["last"])
        verdict = "no action instance overlaps it"
        candidates = [(action, inst) for action, inst in instances
                      if _same(inst.agent, span.agent) and overlaps_enough(inst, span)]
        # the verdict reported: a right one, else one about the same object, else the most
        # overlapping
        movers = [m["object"], *(m["carried"] if carried_ok else [])]
        names = {*movers, *(types[o] for o in movers)}
        candidates.sort(key=lambda c: (c[0].get("object") not in names,
                                       -overlaps_enough(c[1], span)))
        for action, _ in candidates:
            ok, why = right_action(action, m, texts, types, carried_ok)
            if ok:
                verdict = f"{action['name']}: {why}"
                break
            if verdict.startswith("no action"):
                verdict = f"{action['name']}: {why}"
        right += verdict.endswith(": right")
        lines.append(f"{truth['take']} {m['id']} {m['agent']} {m['object']}: {verdict}")
    return right, len(moved), lines


# --------------------------------------------------------------------------- the truth as report


def truth_report(truth: Mapping, depth: int = 2) -> dict:
    """A mining report that says exactly the truth (episodes, one action per moved
    manipulation): scoring it must give recall 1, precision 1 and every action right."""
    types = truth["objects"]
    terms: dict[str, str] = {}

    def name(triple: Triple) -> str:
        s, d, r = triple
        body = f"{s} & N_E^{d} {r}"
        text = body
        for _ in range(depth):
            text = f"C_E ({text})"
        key = f"{s}_{d}_{r}"
        terms[key] = text
        return key

    episodes, actions = [], []
    for m in truth["manipulations"]:
        action_name = None
        if m["kind"] == "moved":
            before = typed(m["changes"]["before"], types)
            after = typed(m["changes"]["after"], types)
            action_name = f"truth_{m['id']}"
            actions.append({
                "name": action_name, "object": m["object"],
                "pre": sorted(name(t) for t in before - after),
                "add": sorted(name(t) for t in after - before),
                "del": sorted(name(t) for t in before - after),
                "instances": [{"demo": truth["take"], "agent": m["agent"],
                               "first": m["first"], "last": m["last"]}]})
        episodes.append({"agent": m["agent"], "object": m["object"], "first": m["first"],
                         "last": m["last"], "kind": m["kind"].replace("_", " "),
                         "action": action_name})
    return {"terms": terms, "actions": actions,
            "demos": [{"name": truth["take"], "episodes": episodes}]}


def load_report(text: str, source: str) -> dict:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise GstlError(f"the mining report is not JSON ({error})", file=source) from None
    if not isinstance(data, dict):
        raise GstlError("the mining report is not a JSON object", file=source)
    return data
