"""The mined theory as text: fact-file header, GSTL formula file and JSON for tools."""

from __future__ import annotations

import json
from fractions import Fraction

from gstl.mining import paper
from gstl.mining.generalise import PARAMETERS, TEMPLATE_RULE, MiningResult, replay


def _num(value) -> float | int:
    return float(value) if isinstance(value, Fraction) else value


def _tied(occurrence) -> dict:
    """``tied``: the (precondition, effect) pairs of the hand run that the template rule ranks
    as high as the one kept, and the rule (``TEMPLATE_RULE``); nothing when there are none."""
    if not occurrence.tied:
        return {}
    return {"tied": [list(t) for t in occurrence.tied], "rule": TEMPLATE_RULE}


def header(result: MiningResult) -> str:
    """Comment lines for the fact file: how it was mined, the legend, the checks."""
    s = result.settings
    lines = [
        "Domain theory mined by `gstl mine` (Algorithm 1 of the GSTL paper, generalised).",
        f"eps={s.eps} tol={s.tol} margin={s.margin} tol_margin={s.tol_margin} "
        f"contact={s.contact} contact_margin={s.contact_margin} speed={s.speed} "
        f"window={s.window} min_motion={s.min_motion} min_run={s.min_run} "
        f"max_gap={s.max_gap} min_support={s.min_support} rest={s.rest}; times in seconds.",
        "demonstrations: " + ", ".join(f"{d.name} ({d.fps:g} fps, noise scale "
                                       f"{d.noise_scale:.3g})" for d in result.demos),
        "margin, tol_margin, speed and rest are multiplied by each demonstration's noise scale "
        "(its jitter over the measured figures, at least 1) unless given; relations of still "
        "objects are read from their still stretches' median boxes"
        + ("" if s.still else " (off: --per-frame)") + ".",
        f"parameters of every action formula: {', '.join(PARAMETERS)}",
        "overlap(A, pre|effect, Min, Max): learned bounds of the two overlap windows; "
        "hand_duration(A, Min, Max): of the hand term (seconds). No duration/3: how long a "
        "planned move takes is the planner's input (--durations).",
        "add_if/del_if(A, T, C): T is added/deleted when C held just before A (demonstrations "
        "disagreed); a moved object's relations are deleted unless seen surviving the move.",
    ]
    names = paper.mined_names()
    legend = ", ".join(f"{p}={names[p]}" for p in paper.TERMS)
    lines.append(f"paper terms: {legend}")
    for a in result.actions:
        if a.paper is not None:
            lines.append(f"legend: {a.name} = paper {a.paper}")
    for a in result.actions:
        if not a.exact:
            lines.append(f"note: {a.name}: no condition separates the demonstrations of some "
                         "effect (such adds are left out, such deletes are unconditional)")
        for term, chosen, others in a.ties:
            lines.append(f"note: {a.name}: condition of {term} is {chosen}; "
                         f"{', '.join(others)} would do as well (rule: a relation between two "
                         "objects first, figure/ground order, then the name)")
    for demo in result.demos:
        for o in (*demo.occurrences, *demo.put_back):
            if o.tied:
                f = o.frames
                others = "; ".join(f"{p} -> {e}" for p, e in o.tied)
                lines.append(f"tie: {demo.name}, hand run {f['t3']}-{f['t4']} of {o.agent}: "
                             f"kept {o.pre} -> {o.effect}; as good: {others} (rule: "
                             f"{TEMPLATE_RULE})")
    for x, y, gone in result.inconsistent:
        lines.append(f"inconsistent (Definition 4): {x}, {y} -> dropped {gone}")
    for a in result.dropped:
        lines.append(f"dropped {a.name}: support {a.action.support} < {s.min_support}")
    return "\n".join(lines)


def gstl_text(result: MiningResult) -> str:
    """The formulas in the GSTL text syntax, one per line, with ``#`` comments."""
    out = ["# Mined by `gstl mine`: parametric action formulas, then each demonstration's",
           "# Always and Until formulas (frames).", ""]
    for a in result.actions:
        tag = f", paper {a.paper}" if a.paper else ""
        out.append(f"# {a.name}: support {a.action.support}{tag}")
        out.append(a.action.formula or "")
    for demo in result.demos:
        out += ["", f"# demonstration {demo.name}: Always formulas"]
        out += [str(r.formula) for r in demo.runs if r.term.kind in ("pair", "empty", "hand")]
        out += [f"# demonstration {demo.name}: action instances kept"]
        out += [str(o.primitive.formula) for o in demo.occurrences]
    return "\n".join(out) + "\n"


def _bounds(value) -> list | None:
    return None if value is None else [_num(v) for v in value]


def to_json(result: MiningResult) -> dict:
    s = result.settings
    actions = []
    for a in result.actions:
        act = a.action
        actions.append({
            "name": act.name, "paper": a.paper, "object": result.terms[a.key[0]].shape.obj,
            "agent": act.agent, "agent_type": act.agent_type, "hand_term": act.hand_term,
            "pre": sorted(act.pre), "add": sorted(act.add), "del": sorted(act.delete),
            "conditional": [{"term": c.term, "condition": sorted(c.condition),
                             "effect": "add" if c.positive else "del"}
                            for c in sorted(act.conditional,
                                            key=lambda c: (c.term, sorted(c.condition)))],
            "exact": a.exact,
            "hand_duration": _bounds(act.hand_duration),
            "overlap_pre": _bounds(act.overlap_pre),
            "overlap_effect": _bounds(act.overlap_effect),
            "support": act.support, "demos": a.demos, "formula": act.formula,
            "instances": [{"demo": o.demo, "agent": o.agent, "first": o.frames["t3"],
                           "last": o.frames["t4"]} for o in a.occurrences],
            "observed": [{"demo": o.demo, **o.frames} for o in a.occurrences],
        })
    demos = []
    for demo in result.demos:
        steps = replay(result, demo)
        demos.append({
            "name": demo.name, "source": demo.source, "fps": demo.fps,
            "frames": [demo.signals.first_frame, demo.signals.last_frame],
            "noise_scale": round(demo.noise_scale, 3),
            "agents": sorted({e.agent for e in demo.episodes} | {a for a, _ in demo.hand_runs}),
            "always": [{"term": r.term.name, "first": r.first, "last": r.last}
                       for r in demo.runs if r.term.kind in ("pair", "empty", "hand")],
            "until": [str(p.formula) for p in demo.primitives],
            "actions": [{"key": list(o.key), "agent": o.agent, "action": result.action_of(o),
                         **o.frames, **_tied(o)} for o in demo.occurrences]
            + [{"key": list(o.key), "agent": o.agent, "action": None,
                "why": "put back: no relation of what it moved changed", **o.frames,
                **_tied(o)}
               for o in demo.put_back],
            "episodes": [{"agent": e.agent, "object": e.object, "first": e.first,
                          "last": e.last, "kind": e.kind, "carried": list(e.carried),
                          "action": episode_action(result, demo, e)}
                         for e in demo.episodes],
            "replay": {"ok": all(st.ok for st in steps),
                       "steps": [{"action": st.action, "ok": st.ok,
                                  "missing": sorted(_judged(st, st.observed - st.predicted)),
                                  "unexpected": sorted(_judged(st, st.predicted - st.observed))}
                                 for st in steps]},
        })
    return {
        "settings": {"eps": s.eps, "tol": s.tol, "margin": s.margin, "tol_margin": s.tol_margin,
                     "contact": s.contact, "contact_margin": s.contact_margin,
                     "speed": s.speed, "window": s.window, "min_motion": s.min_motion,
                     "min_run": s.min_run, "max_gap": s.max_gap,
                     "min_support": s.min_support, "rest": s.rest},
        "terms": dict(result.theory.terms),
        "actions": actions,
        "legend": result.legend,
        "paper_terms": paper.mined_names(),
        "inconsistent": [{"pair": [x, y], "dropped": gone} for x, y, gone in result.inconsistent],
        "dropped_support": [a.name for a in result.dropped],
        "demos": demos,
    }


def _judged(step, names: frozenset[str]) -> frozenset[str]:
    return names if step.judged is None else names & step.judged


def episode_action(result: MiningResult, demo, episode) -> str | None:
    """The kept action whose occurrence explains this episode: the same agent, a move of the
    episode's object type (the hand's object, or one carried with it), and the longest overlap
    in frames (then the name)."""
    best: tuple[int, str] | None = None
    for occ in demo.occurrences:
        if occ.agent != episode.agent or episode.object_type not in occ.moved:
            continue
        f = occ.frames
        overlap = min(f["t4"], episode.last) - max(f["t3"], episode.first) + 1
        name = result.action_of(occ)
        if overlap > 0 and name is not None and (best is None or (-overlap, name) < best):
            best = (-overlap, name)
    return None if best is None else best[1]


def json_text(result: MiningResult) -> str:
    return json.dumps(to_json(result), indent=2, sort_keys=False) + "\n"
