"""Write a domain theory and a problem (the fact schema) as one propositional PDDL domain + task.

Every term becomes a 0-ary predicate, every action a parameterless action with its preconditions,
add and delete effects, so any STRIPS planner can take a mined or hand-written theory; a
conditional effect becomes ``(when (and C...) T)`` (and the domain requires
``:conditional-effects``). What PDDL
has no word for (agents, hand terms, durations, supports, GSTL texts and formulas, the deadline)
is written as comment lines ``; gstl: FACT.``: planners ignore them, and
:func:`gstl.pddl.importer.import_pddl` reads them back, so an exported theory re-imports whole
(agents matter: they make two actions of one hand mutex in parallel plans).

With ``durative=True`` (``gstl export-pddl --durative``) every action is a PDDL 2.1
``:durative-action`` whose ``?duration`` is the length of its hand term, the same quantity a
PDDL 2.1 plan line's ``[duration]`` is for ``--plan-format pddl21`` and ``gstl validate``. The
bounds are the least and greatest hand-term lengths the verifier admits for the action
(:func:`gstl.planning.temporal.hand_length.hand_term_bounds`, at the verifier's time step): a
move of duration d (``duration/3``) occupies the hand for d + ε + d, so ``duration(a3, 5, 5)``
is ``(= ?duration 11)``. Where the verifier has no greatest length (the hand may be held longer
unless ``hand_duration/3`` bounds it) the least is written alone: unified-planning's reader and
most temporal planners need a bounded duration, and the narrower action only removes plans, so
every plan of the durative domain is still one the verifier admits. The timing
model puts the precondition's end and the effect's start strictly inside the action (the
precondition overlaps the hand term, the effect starts after the precondition ends), which PDDL
2.1's two time points can only bound from outside: preconditions and effect conditions are
``at start``, deletes ``at start`` (nothing else may use a term the action is consuming), adds
``at end`` (the effect is sure only once the hand has let go). A plan of the durative domain is
therefore a plan of the theory's steps, but its times are the planner's, not the verifier's:
``gstl plan`` schedules them.

Names that are already lower-case PDDL names (``s1star``, ``a1``) are kept, so plans read the
same in both worlds; any other name is rewritten to a unique safe one and the rewrite is noted in
a comment.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from pathlib import Path

from gstl.errors import GstlError, atomic_output
from gstl.theory import DomainTheory, Number, Problem, _num_text, _quote, effect_key

#: key prefix of the agents' free-predicates in the renaming (no term name has a colon)
AGENT = "agent:"
PENDING = "pending:"
_PDDL_NAME = re.compile(r"^[a-z][a-z0-9_-]*$")
_RESERVED = {"and", "not", "or", "either", "object", "number", "at", "over", "start", "end",
             "all", "when", "forall", "exists", "imply", "define", "domain", "problem"}


def _names(names: Iterable[str], taken: set[str]) -> dict[str, str]:
    out: dict[str, str] = {}
    for name in names:
        if _PDDL_NAME.match(name) and name not in _RESERVED and name not in taken:
            safe = name
        else:
            base = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "x"
            base = base if base[0].isalpha() else "g_" + base
            safe, n = base, 1
            while safe in taken or safe in _RESERVED:
                n += 1
                safe = f"{base}_{n}"
        taken.add(safe)
        out[name] = safe
    return out


def _pddl_name(text: str) -> str:
    name = re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")
    return name if name and name[0].isalpha() else "gstl-" + (name or "domain")


def _annotation(fact: str) -> str:
    return f"; gstl: {fact}"


def _duration(theory: DomainTheory, action, name: str, time_step: Number) -> str:
    from gstl.planning.temporal.hand_length import hand_term_bounds

    if action.duration is None and action.hand_duration is None and (
            action.overlap_pre is None or action.overlap_effect is None):
        raise GstlError(f"action {action.name} has no duration/3 fact (nor hand_duration/3 or "
                        "both overlap/4 bounds): a durative PDDL action needs its timing "
                        "(export without --durative, or add duration facts)", file=name)
    lo, hi = hand_term_bounds(theory, action, time_step=time_step)
    low = _pddl_number(lo, action.name)
    if hi is None or lo == hi:
        return f"(= ?duration {low})"
    return f"(and (>= ?duration {low}) (<= ?duration {_pddl_number(hi, action.name)}))"


def _pddl_number(value, action: str) -> str:
    from gstl.planning.planfile import decimal

    text = decimal(value, f"a duration bound of {action}", "export without --durative")
    return text.rstrip("0").rstrip(".") if "." in text else text


def _timed(kind: str, items: list[str]) -> str:
    return " ".join(f"({kind} {item})" for item in items)


def domain_text(theory: DomainTheory, name: str = "gstl", durative: bool = False,
                time_step: Number = 1) -> tuple[str, dict[str, str], dict[str, str]]:
    """The PDDL domain; also the term and action renamings (identity for safe names)."""
    taken: set[str] = set()
    terms = _names(theory.terms, taken)
    actions = _names(theory.actions, taken)
    if durative:  # one agent does one thing at a time: a free-<agent> predicate says so
        agents = sorted({a.agent for a in theory.actions.values() if a.agent is not None})
        free = _names([f"free_{agent}" for agent in agents], taken)
        terms.update({f"{AGENT}{agent}": free[f"free_{agent}"] for agent in agents})
        for action in theory.actions.values():  # a conditional add waits for the end
            for effect in sorted(action.conditional, key=effect_key):
                if effect.positive:
                    key = _pending(action.name, effect.term)
                    terms[key] = _names([f"{action.name}_{effect.term}_pending"], taken)[
                        f"{action.name}_{effect.term}_pending"]
    lines = [f"; Exported by gstl export-pddl from {theory.source or 'a domain theory'}.",
             "; Terms are 0-ary predicates; '; gstl:' lines carry facts PDDL cannot express."]
    for original, safe in [*terms.items(), *actions.items()]:
        if original.startswith(AGENT):
            lines.append(f"; ({safe}): agent {original[len(AGENT):]} is not busy with an action")
        elif original.startswith(PENDING):
            action, term = original[len(PENDING):].split(":")
            lines.append(f"; ({safe}): {action} started when its add_if condition for {term} "
                         "held")
        elif original != safe:
            lines.append(f"; renamed: {original} -> {safe}")
    for term, text in theory.terms.items():
        if text is not None:
            lines.append(_annotation(f"gstl({terms[term]}, {_quote(text)})."))
    conditional = any(a.conditional for a in theory.actions.values())
    requirements = ":strips :conditional-effects" if conditional else ":strips"
    if durative:
        requirements += " :durative-actions"
    lines += [f"(define (domain {_pddl_name(name)})", f"  (:requirements {requirements})",
              "  (:predicates"]
    lines += [f"    ({safe})" for t, safe in terms.items()
              if t in theory.terms or t.startswith((AGENT, PENDING))]
    lines.append("  )")
    for action in theory.actions.values():
        a = actions[action.name]
        lines.append("")
        if action.agent is not None:
            lines.append(_annotation(f"agent({a}, {action.agent})."))
        if action.hand_term is not None:
            lines.append(_annotation(f"hand_term({a}, {terms[action.hand_term]})."))
        if action.duration is not None:
            lo, hi = action.duration
            lines.append(_annotation(f"duration({a}, {_num_text(lo)}, {_num_text(hi)})."))
        if action.support is not None:
            lines.append(_annotation(f"support({a}, {action.support})."))
        if action.formula is not None:
            lines.append(_annotation(f"formula({a}, {_quote(action.formula)})."))
        if durative:
            lines += _durative_action(theory, action, a, terms, theory.source or "the domain",
                                      time_step)
            continue
        pre = " ".join(f"({terms[t]})" for t in sorted(action.pre))
        # PDDL deletes before it adds; the schema's "adding wins" is the same rule.
        effects = [f"({terms[t]})" for t in sorted(action.add)]
        effects += [f"(not ({terms[t]}))" for t in sorted(action.delete - action.add)]
        for effect in sorted(action.conditional, key=effect_key):
            condition = " ".join(f"({terms[t]})" for t in sorted(effect.condition))
            term = f"({terms[effect.term]})" if effect.positive else f"(not ({terms[effect.term]}))"
            effects.append(f"(when (and {condition}) {term})".replace("(and )", "(and)"))
        lines += [f"  (:action {a}",
                  "    :parameters ()",
                  f"    :precondition (and {pre})".replace("(and )", "(and)"),
                  f"    :effect (and {' '.join(effects)}))".replace("(and )", "(and)")]
    lines.append(")")
    return "\n".join(lines) + "\n", terms, actions


def _pending(action: str, term: str) -> str:
    return f"{PENDING}{action}:{term}"


def _durative_action(theory: DomainTheory, action, a: str, terms: dict[str, str], source: str,
                     time_step: Number) -> list[str]:
    """One ``:durative-action``: conditions at start, deletes at start, adds at end."""
    pre = _timed("at start", [f"({terms[t]})" for t in sorted(action.pre)])
    effects = [f"(at start (not ({terms[t]})))" for t in sorted(action.delete - action.add)]
    effects += [f"(at end ({terms[t]}))" for t in sorted(action.add)]
    if action.agent is not None:  # the agent is busy from start to end
        free = terms[f"{AGENT}{action.agent}"]
        pre = f"{pre} (at start ({free}))".strip()
        effects += [f"(at start (not ({free})))", f"(at end ({free}))"]
    for effect in sorted(action.conditional, key=effect_key):
        condition = " ".join(f"({terms[t]})" for t in sorted(effect.condition))
        if effect.positive:  # condition at start, effect at end: through a pending flag
            flag = terms[_pending(action.name, effect.term)]
            effects.append(f"(when (at start (and {condition})) (at start ({flag})))"
                           .replace("(and )", "(and)"))
            effects.append(f"(when (at end ({flag})) (at end ({terms[effect.term]})))")
            effects.append(f"(at end (not ({flag})))")
        else:
            effects.append(f"(when (at start (and {condition})) "
                           f"(at start (not ({terms[effect.term]}))))".replace("(and )", "(and)"))
    return [f"  (:durative-action {a}",
            "    :parameters ()",
            f"    :duration {_duration(theory, action, source, time_step)}",
            f"    :condition (and {pre})".replace("(and )", "(and)"),
            f"    :effect (and {' '.join(effects)}))".replace("(and )", "(and)")]


def problem_text(problem: Problem, terms: dict[str, str], domain: str = "gstl",
                 name: str = "task") -> str:
    lines = [f"; Exported by gstl export-pddl from {problem.source or 'a problem'}."]
    if problem.deadline is not None:
        lines.append(_annotation(f"deadline({_num_text(problem.deadline)})."))
    lines += [f"(define (problem {_pddl_name(name)})", f"  (:domain {_pddl_name(domain)})",
              "  (:init"]
    lines += [f"    ({terms[t]})" for t in sorted(problem.init)]
    lines += [f"    ({safe})" for key, safe in sorted(terms.items()) if key.startswith(AGENT)]
    lines.append("  )")
    goals = " ".join(f"({terms[t]})" for t in sorted(problem.goal))
    lines += [f"  (:goal (and {goals}))", ")"]
    return "\n".join(lines) + "\n"


def export_pddl(theory: DomainTheory, problem: Problem, directory: str | os.PathLike[str],
                name: str = "gstl", durative: bool = False, time_step: Number = 1,
                ) -> tuple[Path, Path]:
    """Write ``domain.pddl`` and ``problem.pddl`` into ``directory`` (whole or not at all)."""
    out = Path(directory)
    domain, terms, _ = domain_text(theory, name, durative, time_step)
    task = problem_text(problem, terms, name)
    with atomic_output(out / "domain.pddl") as handle:
        handle.write(domain)
    with atomic_output(out / "problem.pddl") as handle:
        handle.write(task)
    return out / "domain.pddl", out / "problem.pddl"
