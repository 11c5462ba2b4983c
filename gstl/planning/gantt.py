"""The schedule as a Gantt chart (matplotlib, Agg): one row per agent, one per term.

Rows come in sections a reader can tell apart by colour: what each agent does, then the goal
terms, then the terms of the initial scene, then the terms the actions make. A persisting
occurrence is drawn to the right edge, hatched (it holds to the end). The deadline and the
makespan are vertical lines named in the legend; the axis is in seconds (the domain's unit).
Terms ending in ``_empty`` ("nothing there") usually outnumber the rest two to one, so they are
hidden unless asked for (a goal term never is), and the chart says how many it hid.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass

from gstl.errors import atomic_path
from gstl.planning.schedule import Schedule

#: section → bar colour; the order is the order of the rows
SECTIONS = {"agent": "tab:blue", "goal": "tab:green", "initial": "tab:orange",
            "made by an action": "tab:purple"}


@dataclass(frozen=True)
class Bar:
    start: float
    end: float
    label: str = ""
    open_end: bool = False  # the occurrence persists past the plan's end


@dataclass(frozen=True)
class Row:
    name: str
    section: str  # a key of SECTIONS
    bars: tuple[Bar, ...]


def is_empty_term(term: str) -> bool:
    """``cup_top_empty``: the relation holds with nothing (the mined "no object there")."""
    return term.endswith("_empty")


def gantt_rows(schedule: Schedule, goal: Iterable[str] = (), *, show_empty: bool = False,
               end: float | None = None) -> tuple[list[Row], list[str]]:
    """The rows the chart draws, in order, and the names of the rows it hides.

    A term is in the goal section when it is one of ``goal``, else initial when an occurrence
    comes from the initial scene, else made by an action."""
    right = _right_edge(schedule) if end is None else end
    agents: dict[str, list[Bar]] = {}
    for a in schedule.ordered():
        agents.setdefault(a.agent or a.label, []).append(
            Bar(float(a.start), float(a.end), a.action))
    rows = [Row(f"agent {name}", "agent", tuple(bars)) for name, bars in agents.items()]
    bars: dict[str, list[Bar]] = {}
    initial: set[str] = set()
    for occ in schedule.occurrences:
        if occ.hand:
            continue
        hi = right if occ.end is None else float(occ.end)
        bars.setdefault(occ.term, []).append(Bar(float(occ.start), hi, "", occ.end is None))
        if occ.source == "init":
            initial.add(occ.term)
    goals = set(goal)
    hidden = sorted(t for t in bars if is_empty_term(t) and not show_empty and t not in goals)

    def section(term: str) -> str:
        return "goal" if term in goals else "initial" if term in initial else "made by an action"

    order = list(SECTIONS)
    terms = sorted((t for t in bars if t not in hidden),
                   key=lambda t: (order.index(section(t)), t))
    rows += [Row(t, section(t), tuple(sorted(bars[t], key=lambda b: b.start))) for t in terms]
    return rows, hidden


def _right_edge(schedule: Schedule) -> float:
    return float(max(schedule.makespan, schedule.deadline or 0)) + 2


def gantt_figure(schedule: Schedule, title: str | None = None, goal: Iterable[str] = (), *,
                 show_empty: bool = False):
    """The chart as a matplotlib Figure (the caller closes it)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    end = _right_edge(schedule)
    rows, hidden = gantt_rows(schedule, goal, show_empty=show_empty, end=end)
    fig, ax = plt.subplots(figsize=(11, 0.42 * len(rows) + 2.4))
    for y, row in enumerate(rows):
        colour = SECTIONS[row.section]
        for bar in row.bars:
            ax.barh(y, bar.end - bar.start, left=bar.start, height=0.62, color=colour,
                    alpha=0.45 if bar.open_end else 0.85, edgecolor="black", linewidth=0.5,
                    hatch="//" if bar.open_end else None)
            if bar.label:
                ax.text((bar.start + bar.end) / 2, y, bar.label, ha="center", va="center",
                        fontsize=9, color="white", fontweight="bold")
    for y in range(1, len(rows)):
        if rows[y].section != rows[y - 1].section:
            ax.axhline(y - 0.5, color="0.4", linewidth=0.8)
    handles = [Patch(facecolor=c, alpha=0.85, edgecolor="black", linewidth=0.5,
                     label="agent: its actions" if s == "agent" else f"{s} terms")
               for s, c in SECTIONS.items() if any(r.section == s for r in rows)]
    handles.append(Patch(facecolor="white", edgecolor="black", hatch="//", linewidth=0.5,
                         label="holds to the end"))
    if schedule.deadline is not None:
        handles.append(ax.axvline(float(schedule.deadline), color="red", linestyle="--",
                                  linewidth=1.5,
                                  label=f"deadline {float(schedule.deadline):g} s"))
    handles.append(ax.axvline(float(schedule.makespan), color="black", linestyle=":",
                              linewidth=1.5, label=f"makespan {float(schedule.makespan):g} s"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9,
              frameon=False)
    ax.set_yticks(range(len(rows)), [r.name for r in rows], fontsize=9)
    ax.set_ylim(len(rows) - 0.5, -0.5)
    ax.set_xlim(0, end)
    ax.set_xlabel("time (s)")
    ax.grid(axis="x", alpha=0.3)
    text = title or f"makespan {float(schedule.makespan):g} s"
    if hidden:
        text += f"\n({len(hidden)} *_empty term rows hidden)"
    ax.set_title(text, fontsize=10)
    fig.tight_layout()
    return fig


def draw_gantt(schedule: Schedule, path: str | os.PathLike[str], title: str | None = None,
               goal: Iterable[str] = (), *, show_empty: bool = False) -> list[Row]:
    """Write the chart to ``path`` (PNG, SVG or PDF by its suffix), whole or not at all; return
    the rows drawn."""
    import matplotlib.pyplot as plt

    fig = gantt_figure(schedule, title, goal, show_empty=show_empty)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=100)
    finally:
        plt.close(fig)
    return gantt_rows(schedule, goal, show_empty=show_empty)[0]
