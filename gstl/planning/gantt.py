"""The schedule as a Gantt chart (matplotlib, Agg): one row per agent, one per term.

Hand terms (what each agent does) come first, then every term occurrence; a persisting
occurrence is drawn to the end of the plan with an open end. The deadline is a dashed line.
"""

from __future__ import annotations

import os

from gstl.errors import atomic_path
from gstl.planning.schedule import Schedule


def draw_gantt(schedule: Schedule, path: str | os.PathLike[str], title: str | None = None) -> None:
    """Write the chart to ``path`` (PNG, SVG or PDF by its suffix), whole or not at all."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    end = float(max(schedule.makespan, schedule.deadline or 0)) + 2
    rows: list[tuple[str, list[tuple[float, float, str, bool]]]] = []
    agents: dict[str, list] = {}
    for a in schedule.ordered():
        agents.setdefault(a.agent or a.label, []).append(
            (float(a.start), float(a.end), a.action, False))
    rows += [(f"agent {name}", bars) for name, bars in agents.items()]
    terms: dict[str, list] = {}
    for occ in schedule.occurrences:
        if occ.hand:
            continue
        hi = end if occ.end is None else float(occ.end)
        terms.setdefault(occ.term, []).append((float(occ.start), hi, "", occ.end is None))
    rows += sorted(terms.items())
    fig, ax = plt.subplots(figsize=(10, 0.45 * len(rows) + 1.5))
    try:
        colours = plt.get_cmap("tab10")
        for y, (_name, bars) in enumerate(rows):
            for lo, hi, label, open_end in bars:
                colour = colours(y % 10)
                ax.barh(y, hi - lo, left=lo, height=0.6, color=colour,
                        alpha=0.5 if open_end else 0.9, edgecolor="black", linewidth=0.5)
                if label:
                    ax.text((lo + hi) / 2, y, label, ha="center", va="center", fontsize=8)
        if schedule.deadline is not None:
            ax.axvline(float(schedule.deadline), color="red", linestyle="--", linewidth=1)
        ax.axvline(float(schedule.makespan), color="black", linestyle=":", linewidth=1)
        ax.set_yticks(range(len(rows)), [name for name, _ in rows])
        ax.invert_yaxis()
        ax.set_xlim(0, end)
        ax.set_xlabel("time")
        ax.set_title(title or f"makespan {schedule.makespan}")
        fig.tight_layout()
        with atomic_path(path) as tmp:
            fig.savefig(tmp)
    finally:
        plt.close(fig)
