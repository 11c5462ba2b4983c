"""The mined theory as text: fact-file header, GSTL formula file and JSON for tools."""

from __future__ import annotations

import json
from fractions import Fraction

from gstl.mining import paper
from gstl.mining.generalise import PARAMETERS, MiningResult, replay


def _num(value) -> float | int:
    return float(value) if isinstance(value, Fraction) else value


def header(result: MiningResult) -> str:
    """Comment lines for the fact file: how it was mined, the legend, the checks."""
    s = result.settings
    lines = [
        "Domain theory mined by `gstl mine` (Algorithm 1 of the GSTL paper, generalised).",
        f"eps={s.eps} tol={s.tol} min_run={s.min_run} max_gap={s.max_gap} "
        f"min_support={s.min_support}; durations in seconds.",
        "demonstrations: " + ", ".join(f"{d.name} ({d.fps:g} fps)" for d in result.demos),
        f"parameters of every action formula: {', '.join(PARAMETERS)}",
        "overlap(A, pre|effect, Min, Max): learned bounds of the two overlap windows (seconds).",
    ]
    names = paper.mined_names()
    legend = ", ".join(f"{p}={names[p]}" for p in paper.TERMS)
    lines.append(f"paper terms: {legend}")
    for a in result.actions:
        if a.paper is not None:
            ctx = f" (variant, context {', '.join(sorted(a.context))})" if a.context else ""
            lines.append(f"legend: {a.name} = paper {a.paper}{ctx}")
    for a in result.actions:
        if not a.exact:
            lines.append(f"note: {a.name} merges demonstrations whose effects differ "
                         "(add = common adds)")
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


def to_json(result: MiningResult) -> dict:
    s = result.settings
    actions = []
    for a in result.actions:
        act = a.action
        actions.append({
            "name": act.name, "paper": a.paper, "agent": act.agent, "hand_term": act.hand_term,
            "pre": sorted(act.pre), "add": sorted(act.add), "del": sorted(act.delete),
            "context": sorted(a.context), "exact": a.exact,
            "duration": [_num(v) for v in act.duration] if act.duration else None,
            "overlap_pre": [_num(v) for v in a.overlaps[0]] if a.overlaps else None,
            "overlap_effect": [_num(v) for v in a.overlaps[1]] if a.overlaps else None,
            "support": act.support, "demos": a.demos, "formula": act.formula,
            "observed": [{"demo": o.demo, **o.frames} for o in a.occurrences],
        })
    demos = []
    for demo in result.demos:
        steps = replay(result, demo)
        demos.append({
            "name": demo.name, "source": demo.source, "fps": demo.fps,
            "frames": [demo.signals.first_frame, demo.signals.last_frame],
            "always": [{"term": r.term.name, "first": r.first, "last": r.last}
                       for r in demo.runs if r.term.kind in ("pair", "empty", "hand")],
            "until": [str(p.formula) for p in demo.primitives],
            "actions": [{"key": list(o.key), **o.frames} for o in demo.occurrences],
            "replay": {"ok": all(st.ok for st in steps),
                       "steps": [{"action": st.action, "ok": st.ok,
                                  "missing": sorted(st.observed - st.predicted),
                                  "unexpected": sorted(st.predicted - st.observed)}
                                 for st in steps]},
        })
    return {
        "settings": {"eps": s.eps, "tol": s.tol, "min_run": s.min_run, "max_gap": s.max_gap,
                     "min_support": s.min_support},
        "terms": dict(result.theory.terms),
        "actions": actions,
        "legend": result.legend,
        "paper_terms": paper.mined_names(),
        "inconsistent": [{"pair": [x, y], "dropped": gone} for x, y, gone in result.inconsistent],
        "dropped_support": [a.name for a in result.dropped],
        "demos": demos,
    }


def json_text(result: MiningResult) -> str:
    return json.dumps(to_json(result), indent=2, sort_keys=False) + "\n"
