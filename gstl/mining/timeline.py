"""A timeline of the mined "Always" intervals per demonstration (PNG, matplotlib Agg).

One panel per demonstration, one row per term, one bar per run; hand terms in one colour, scene
terms in another, and the kept action occurrences shaded. Only terms that the theory uses are
drawn (plus every hand term), so the picture stays readable. Below them, one row per hand
instance and object with its episodes (held, moved and put back, moved), whether or not an
action explains them.
"""

from __future__ import annotations

import os
from collections.abc import Iterable

from gstl.errors import atomic_path
from gstl.mining.generalise import MiningResult

EPISODE_COLOURS = {"held": "tab:gray", "moved and put back": "tab:purple", "moved": "tab:green"}


def plot_timeline(result: MiningResult, path: str | os.PathLike[str],
                  terms: Iterable[str] | None = None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    wanted = set(terms) if terms is not None else set(result.theory.terms)
    demos = result.demos or []
    rows_per_demo = []
    for demo in demos:
        names = sorted({r.term.name for r in demo.runs
                        if r.term.name in wanted or r.term.kind == "hand"},
                       key=lambda n: (not n.startswith(tuple(a + "_" for a in _agents(demo))),
                                      n))
        names += sorted({f"{e.agent} · {e.object}" for e in demo.episodes})
        rows_per_demo.append(names)
    heights = [max(1, len(r)) * 0.28 + 0.9 for r in rows_per_demo] or [1.0]
    fig, axes = plt.subplots(len(heights), 1, figsize=(11, sum(heights)),
                             gridspec_kw={"height_ratios": heights}, squeeze=False)
    for ax, demo, names in zip(axes[:, 0], demos, rows_per_demo, strict=False):
        row = {n: i for i, n in enumerate(names)}
        for run in demo.runs:
            if run.term.name not in row:
                continue
            colour = "tab:orange" if run.term.kind == "hand" else "tab:blue"
            ax.broken_barh([(run.first, run.last - run.first + 1)],
                           (row[run.term.name] - 0.35, 0.7), facecolors=colour)
        for e in demo.episodes:
            ax.broken_barh([(e.first, e.last - e.first + 1)],
                           (row[f"{e.agent} · {e.object}"] - 0.35, 0.7),
                           facecolors=EPISODE_COLOURS[e.kind])
        for occ in demo.occurrences:
            f = occ.frames
            ax.axvspan(f["t3"], f["t4"] + 1, color="tab:orange", alpha=0.08)
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names, fontsize=7)
        ax.set_ylim(-0.7, max(len(names), 1) - 0.3)
        ax.invert_yaxis()
        ax.set_xlim(demo.signals.first_frame, demo.signals.last_frame + 1)
        ax.set_title(f"{demo.name} ({demo.fps:g} fps)", fontsize=9, loc="left")
        ax.grid(axis="x", alpha=0.3)
    axes[-1, 0].set_xlabel("frame")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def _agents(demo) -> set[str]:
    return {t.shape.subject for t in demo.signals.terms if t.kind == "hand"}
