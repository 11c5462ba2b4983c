"""One observed frame as the initial scene or the goal of a planning problem.

"The camera shows the current table" becomes ``init`` facts (and the agents seen,
``agent_instance(I, Type)``); "what a set table looks like" (the
terms that hold in the last frames of every demonstration) becomes ``goal`` facts. Terms are
named as the miner names them, so they meet the mined theory's terms.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

from gstl.frames import FrameTable
from gstl.mining.always import denoise
from gstl.mining.generalise import Settings, single_instance_types
from gstl.mining.glitches import without_glitches
from gstl.mining.terms import TermSignals, agent_types, spatial_terms
from gstl.ontology import Ontology

#: What a scene states per role: the initial state includes what is absent ("empty" terms),
#: a goal only the relations that must hold.
KINDS = {"init": ("pair", "empty"), "goal": ("pair",)}


def term_signals(table: FrameTable, ontology: Ontology,
                 settings: Settings | None = None, fps: float = 30.0) -> TermSignals:
    """The noise-filtered term signals of a table, as mining sees them."""
    settings = settings or Settings()
    agents = agent_types(ontology) if settings.agents is None else settings.agents
    table = without_glitches(table, settings.bridge_frames(fps), agents)
    settings, _ = settings.for_table(table, agents)
    return denoise(spatial_terms(table, ontology, eps=settings.eps, tol=settings.tol,
                                 agents=settings.agents, margin=settings.margin,
                                 tol_margin=settings.tol_margin,
                                 motion=settings.motion(fps),
                                 bridge=settings.bridge_frames(fps), still=settings.still,
                                 rest=settings.rest),
                   settings.min_run, settings.max_gap, single_instance_types([table]))


def scene_agents(table: FrameTable, ontology: Ontology, settings: Settings | None = None,
                 frame: int | None = None) -> dict[str, str]:
    """Agent instance → agent type, for the agents seen in the table (at ``frame`` if given):
    the hands that could carry out a plan from this scene."""
    settings = settings or Settings()
    agents = agent_types(ontology) if settings.agents is None else settings.agents
    rows = table.present if frame is None else table.present[[frame - table.first_frame]]
    return {obj: typ for k, (obj, typ) in enumerate(zip(table.objects, table.types,
                                                           strict=True))
            if typ in agents and rows[:, k].any()}


def scene_terms(signals: TermSignals, frame: int, role: str,
                known: Iterable[str] | None = None) -> dict[str, str]:
    """Term name → GSTL text of the terms that hold at ``frame`` (only ``known`` ones if given)."""
    names = signals.at(frame, KINDS[role])
    if known is not None:
        names = names & frozenset(known)
    texts = {t.name: t.text for t in signals.terms}
    return {name: texts[name] for name in sorted(names)}


def common_goal(signals: Sequence[TermSignals]) -> dict[str, str]:
    """The terms that hold at the last frame of every demonstration: the learned goal."""
    scenes = [scene_terms(s, s.last_frame, "goal") for s in signals]
    shared = set(scenes[0]).intersection(*scenes[1:]) if scenes else set()
    return {name: scenes[0][name] for name in sorted(shared)}


def scene_facts(terms: Mapping[str, str], role: str, comment: str | None = None,
                deadline: float | None = None, agents: Mapping[str, str] | None = None) -> str:
    """Fact text of a scene; ``agents`` (instance → type) become a comment line and
    ``agent_instance(I, Type)`` facts."""
    lines = [f"% {comment}"] if comment else []
    if agents:
        lines.append("% agents seen: " + ", ".join(f"{i} ({t})" for i, t in sorted(
            agents.items())))
        lines += [f"agent_instance({i}, {t})." for i, t in sorted(agents.items())]
    for name, text in terms.items():
        lines.append(f'term({name}).  gstl({name}, "{text}").')
    lines += [f"{role}({name})." for name in terms]
    if deadline is not None:
        value = str(int(deadline)) if deadline == int(deadline) else f'"{deadline}"'
        lines.append(f"deadline({value}).")
    return "\n".join(lines) + "\n"
