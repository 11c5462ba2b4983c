"""Draw the planning graph with its mutex links, like the paper's Fig. 7 (matplotlib, Agg).

Columns alternate term levels and action levels, left to right; thin grey lines are
preconditions and add effects, dotted grey lines no-ops, red dashed arcs mutexes within a
level. Candidate plans are drawn over the graph in colour (green, purple, ...). Mutexes can be
left out (``no_mutex``); beyond ``max_mutex`` pairs none are drawn, since thousands of arcs hide
everything else (4 blocks: ~2800), and the title says how many were left out. A legend names
every line and box style.
clingraph would draw from the same facts, but it needs the Graphviz binaries, which a robot
or CI image rarely has; matplotlib needs nothing else.
"""

from __future__ import annotations

import os
from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch  # noqa: E402

from gstl.errors import GstlError, atomic_path  # noqa: E402
from gstl.planning.proposer import Candidate, PlanningGraph  # noqa: E402

#: beyond this many mutex pairs the drawing shows none (and says so)
MAX_MUTEX = 300
#: beyond this many precondition/effect lines they are drawn fainter, so plans stay visible
MANY_EDGES = 400
PLAN_COLOURS = ("tab:green", "tab:purple", "tab:orange", "tab:blue", "tab:brown", "tab:pink")


def _positions(graph: PlanningGraph) -> dict[tuple[str, int, str], tuple[float, float]]:
    """(kind, level, name) → (x, y); terms keep one row each across levels."""
    rows = {t: i for i, t in enumerate(sorted(set().union(*graph.terms)))}
    pos: dict[tuple[str, int, str], tuple[float, float]] = {}
    for k, level in enumerate(graph.terms):
        for t in level:
            pos[("term", k, t)] = (2.0 * k, -float(rows[t]))
    span = max(len(rows) - 1, 1)
    for k, level in enumerate(graph.actions, start=1):
        names = sorted(level)
        for i, a in enumerate(names):
            y = -span * (i + 0.5) / len(names) if names else 0.0
            pos[("action", k, a)] = (2.0 * k - 1, y)
    return pos


def _line(ax, p: tuple[float, float], q: tuple[float, float], **style) -> None:
    ax.plot([p[0], q[0]], [p[1], q[1]], **style)


def _mutex_arc(ax, p: tuple[float, float], q: tuple[float, float]) -> None:
    ax.add_patch(FancyArrowPatch(p, q, arrowstyle="-", connectionstyle="arc3,rad=0.35",
                                 linestyle=(0, (3, 2)), color="tab:red", linewidth=0.9,
                                 alpha=0.8, zorder=1))


def mutex_count(graph: PlanningGraph) -> int:
    return sum(map(len, graph.term_mutexes)) + sum(map(len, graph.action_mutexes))


def draw_planning_graph(graph: PlanningGraph, path: str | os.PathLike[str],
                        plans: Sequence[Candidate] = (), title: str | None = None, *,
                        no_mutex: bool = False, max_mutex: int = MAX_MUTEX) -> int:
    """Write the drawing to ``path`` (PNG, SVG or PDF by its suffix), whole or not at all;
    return the number of mutex arcs drawn."""
    fig, drawn = graph_figure(graph, plans, title, no_mutex=no_mutex, max_mutex=max_mutex)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp)
    except (OSError, ValueError) as error:
        raise GstlError(f"cannot write the graph drawing ({error})", file=path) from None
    finally:
        plt.close(fig)
    return drawn


def graph_figure(graph: PlanningGraph, plans: Sequence[Candidate] = (),
                 title: str | None = None, *, no_mutex: bool = False,
                 max_mutex: int = MAX_MUTEX):
    """The drawing as a matplotlib Figure (the caller closes it) and the mutex arcs drawn."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    pos = _positions(graph)
    rows = max(len(set().union(*graph.terms)), 1)
    fig, ax = plt.subplots(figsize=(2.2 + 1.6 * (2 * graph.horizon + 1), 1.2 + 0.55 * rows))
    actions = graph.theory.actions
    edges = sum(len(actions[a].pre) + len(actions[a].add) for level in graph.actions
                for a in level)
    faint = dict(color="0.6", lw=0.7) if edges <= MANY_EDGES else dict(color="0.8", lw=0.4)
    for k, level in enumerate(graph.actions, start=1):
        for a in level:
            x, y = pos[("action", k, a)]
            for t in actions[a].pre:
                if ("term", k - 1, t) in pos:
                    _line(ax, pos[("term", k - 1, t)], (x, y), zorder=0, **faint)
            for t in actions[a].add:
                _line(ax, (x, y), pos[("term", k, t)], zorder=0, **faint)
        for t in graph.terms[k - 1]:
            _line(ax, pos[("term", k - 1, t)], pos[("term", k, t)], color="0.75", lw=0.7,
                    linestyle=":", zorder=0)
    for number, plan in enumerate(plans):
        colour = PLAN_COLOURS[number % len(PLAN_COLOURS)]
        for k, step in enumerate(plan.steps, start=1):
            for a in step:
                if ("action", k, a) not in pos:
                    continue
                x, y = pos[("action", k, a)]
                for t in actions[a].pre:
                    if ("term", k - 1, t) in pos:
                        _line(ax, pos[("term", k - 1, t)], (x, y), color=colour, lw=2.2,
                                alpha=0.7, zorder=2)
                for t in actions[a].add:
                    _line(ax, (x, y), pos[("term", k, t)], color=colour, lw=2.2, alpha=0.7,
                            zorder=2)
    total = mutex_count(graph)
    drawn = 0 if no_mutex or total > max_mutex else total
    if drawn:
        for k, pairs in enumerate(graph.term_mutexes):
            for a, b in pairs:
                _mutex_arc(ax, pos[("term", k, a)], pos[("term", k, b)])
        for k, pairs in enumerate(graph.action_mutexes, start=1):
            for a, b in pairs:
                _mutex_arc(ax, pos[("action", k, a)], pos[("action", k, b)])
    goals, init = graph.problem.goal, graph.problem.init
    for (kind, k, name), (x, y) in pos.items():
        if kind == "term":
            start = k == 0 and name in init
            face = "#ffe9a8" if name in goals else "#d8ecff" if start else "white"
            box = dict(boxstyle="round,pad=0.25", fc=face, ec="0.3", lw=0.8)
        else:
            box = dict(boxstyle="square,pad=0.25", fc="#e8e8e8", ec="0.3", lw=0.8)
        ax.text(x, y, name, ha="center", va="center", fontsize=9, bbox=box, zorder=3)
    for k in range(graph.horizon + 1):
        ax.text(2.0 * k, 1.0, f"terms {k}", ha="center", fontsize=10, color="0.3")
        if k:
            ax.text(2.0 * k - 1, 1.0, f"actions {k}", ha="center", fontsize=10, color="0.3")
    ax.set_xlim(-0.8, 2.0 * graph.horizon + 0.8)
    ax.set_ylim(-rows - 0.2, 1.6)
    ax.axis("off")
    handles = [Patch(fc="#d8ecff", ec="0.3", label="initial term"),
               Patch(fc="#ffe9a8", ec="0.3", label="goal term"),
               Patch(fc="white", ec="0.3", label="term"),
               Patch(fc="#e8e8e8", ec="0.3", label="action"),
               Line2D([], [], color="0.6", lw=0.7, label="precondition / add effect"),
               Line2D([], [], color="0.75", lw=0.7, linestyle=":", label="no-op (term persists)")]
    if drawn:
        handles.append(Line2D([], [], color="tab:red", lw=0.9, linestyle=(0, (3, 2)),
                              label="mutex"))
    handles += [Line2D([], [], color=PLAN_COLOURS[n % len(PLAN_COLOURS)], lw=2.2,
                       label=f"plan {n + 1}: " + ", ".join(plan.actions()))
                for n, plan in enumerate(plans)]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=4,
              fontsize=9, frameon=False)
    if no_mutex:
        note = f"mutexes hidden ({total} pairs)"
    elif drawn < total:
        note = f"{total} mutex pairs not drawn (more than {max_mutex})"
    else:
        note = f"{total} mutex pairs, red dashed"
    head = title or f"planning graph, {graph.horizon} action level(s)"
    ax.set_title(f"{head}; {note}", fontsize=11)
    fig.tight_layout()
    return fig, drawn
