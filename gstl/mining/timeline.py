"""A timeline of the mined "Always" intervals per demonstration (PNG, matplotlib Agg).

One panel per demonstration (two columns, so six demonstrations fit on one screen), one row per
term, one bar per run, in seconds (each demonstration's own fps). Hand terms in one colour,
scene terms in another; each kept action occurrence is a shaded band named by its action (and
the paper's name when it matches one). Only terms that the theory uses are drawn (plus every
hand term), and terms ending in ``_empty`` only when asked (``show_empty``): they outnumber the
others and say "nothing there"; the title counts what was hidden. Below the terms, one row per
hand instance and object with its episodes (held, moved and put back, moved), whether or not an
action explains them.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass

from gstl.errors import atomic_path
from gstl.mining.generalise import DemoMining, MiningResult

EPISODE_COLOURS = {"held": "tab:gray", "moved and put back": "tab:purple", "moved": "tab:green"}
TERM_COLOURS = {"hand": "tab:orange", "scene": "tab:blue"}
BAND_COLOUR = "gold"
ROW_INCHES = 0.2
DPI = 100


@dataclass(frozen=True)
class Panel:
    """What one demonstration's panel draws: its rows (in order), its action bands (label,
    first second, last second) and how many ``*_empty`` rows it hid."""

    demo: str
    rows: tuple[str, ...]
    bands: tuple[tuple[str, float, float], ...]
    hidden: int


def _seconds(frame: int, fps: float) -> float:
    """Frame ``k`` (origin 1) starts at (k - 1) / fps seconds."""
    return (frame - 1) / fps


def timeline_panels(result: MiningResult, terms: Iterable[str] | None = None, *,
                    show_empty: bool = False) -> list[Panel]:
    """The rows and bands of every panel, in the order drawn."""
    wanted = set(terms) if terms is not None else set(result.theory.terms)
    legend = result.legend
    panels = []
    for demo in result.demos or []:
        agents = tuple(a + "_" for a in _agents(demo))
        names = {r.term.name for r in demo.runs
                 if r.term.name in wanted or r.term.kind == "hand"}
        hidden = {n for n in names if n.endswith("_empty")} if not show_empty else set()
        rows = sorted(names - hidden, key=lambda n: (not n.startswith(agents), n))
        rows += sorted({f"{e.agent} · {e.object}" for e in demo.episodes})
        bands = []
        for occ in demo.occurrences:
            f = occ.frames
            name = result.action_of(occ)
            label = "unkept" if name is None else (
                f"{name} = {legend[name]}" if name in legend else name)
            bands.append((label, _seconds(f["t3"], demo.fps), _seconds(f["t4"] + 1, demo.fps)))
        panels.append(Panel(demo.name, tuple(rows), tuple(bands), len(hidden)))
    return panels


def plot_timeline(result: MiningResult, path: str | os.PathLike[str],
                  terms: Iterable[str] | None = None, *, show_empty: bool = False) -> list[Panel]:
    """Write the PNG whole or not at all; return the panels drawn."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, panels = timeline_figure(result, terms, show_empty=show_empty)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=DPI, format="png")
    finally:
        plt.close(fig)
    return panels


def timeline_figure(result: MiningResult, terms: Iterable[str] | None = None, *,
                    show_empty: bool = False):
    """The figure (the caller closes it) and its panels."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch

    panels = timeline_panels(result, terms, show_empty=show_empty)
    demos = {d.name: d for d in result.demos or []}
    columns = 2 if len(panels) > 1 else 1
    lines = (len(panels) + columns - 1) // columns or 1
    heights = [max((len(p.rows) for p in panels[r * columns:(r + 1) * columns]), default=1)
               * ROW_INCHES + 0.9 for r in range(lines)]
    fig, axes = plt.subplots(lines, columns, figsize=(8 * columns, sum(heights) + 1.3),
                             gridspec_kw={"height_ratios": heights}, squeeze=False)
    for ax in axes.flat[len(panels):]:
        ax.axis("off")
    for ax, panel in zip(axes.flat, panels, strict=False):
        _draw_panel(ax, demos[panel.demo], panel)
    for ax in axes[-1, :]:
        ax.set_xlabel("time (s)", fontsize=9)
    handles = [Patch(color=TERM_COLOURS["hand"], label="hand term holds"),
               Patch(color=TERM_COLOURS["scene"], label="scene term holds"),
               *(Patch(color=c, label=f"episode: {k}") for k, c in EPISODE_COLOURS.items()),
               Patch(color=BAND_COLOUR, alpha=0.25, label="kept action (named above)")]
    hidden = sum(p.hidden for p in panels)
    title = "mined Always intervals per demonstration"
    if hidden:
        title += f" ({hidden} *_empty term rows hidden)"
    fig.suptitle(title, fontsize=11)
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8,
               frameon=False, bbox_to_anchor=(0.5, 1 - 0.35 / fig.get_figheight()))
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.75 / fig.get_figheight()))
    return fig, panels


def _draw_panel(ax, demo: DemoMining, panel: Panel) -> None:
    row = {n: i for i, n in enumerate(panel.rows)}
    fps = demo.fps
    for run in demo.runs:
        if run.term.name not in row:
            continue
        colour = TERM_COLOURS["hand" if run.term.kind == "hand" else "scene"]
        ax.broken_barh([(_seconds(run.first, fps), (run.last - run.first + 1) / fps)],
                       (row[run.term.name] - 0.35, 0.7), facecolors=colour)
    for e in demo.episodes:
        ax.broken_barh([(_seconds(e.first, fps), (e.last - e.first + 1) / fps)],
                       (row[f"{e.agent} · {e.object}"] - 0.35, 0.7),
                       facecolors=EPISODE_COLOURS[e.kind])
    for label, lo, hi in panel.bands:
        ax.axvspan(lo, hi, color=BAND_COLOUR, alpha=0.25, zorder=0)
        ax.text((lo + hi) / 2, -0.75, label, ha="center", va="bottom", fontsize=7.5,
                clip_on=False)
    ax.set_yticks(range(len(panel.rows)))
    ax.set_yticklabels(panel.rows, fontsize=7.5)
    ax.set_ylim(max(len(panel.rows), 1) - 0.4, -0.6)
    ax.set_xlim(_seconds(demo.signals.first_frame, fps), _seconds(demo.signals.last_frame + 1,
                                                                  fps))
    ax.tick_params(axis="x", labelsize=8)
    ax.set_title(f"{demo.name} ({fps:g} fps)", fontsize=9, loc="left", pad=12)
    ax.grid(axis="x", alpha=0.3)


def _agents(demo) -> set[str]:
    return {t.shape.subject for t in demo.signals.terms if t.kind == "hand"}
